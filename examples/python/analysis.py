#!/usr/bin/python3
"""Compares recorded runs the way the paper's Section 6 does: tracking error, joint motion and
manipulability per subtask, and one figure of |qd| and manipulability over time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/analysis.py \\
        out/sim1/run.mcap out/sim2/run.mcap out/sim3/run.mcap --figure out/comparison.png

Everything comes from the recordings (subtask.Recording), not from the runs' summaries.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)
import numpy as np  # noqa: E402

import subtask  # noqa: E402


def figures_of(path):
    """The comparison's figures of one recording."""
    rec = subtask.Recording(path)
    states, status = rec["joint_state"], rec["controller_status"]
    steps = status["k"].size
    qd_norm = np.linalg.norm(states["qd"][:steps], axis=1)  # the states the steps acted on
    e_mm = 1e3 * status["e"]
    return {"path": path, "subtask": status["subtask"][0], "steps": steps, "t": status["t"],
            "max_abs_error_mm": np.abs(e_mm).max(axis=0), "rms_error_mm": np.sqrt((e_mm**2).sum(axis=1).mean()),
            "qd_norm": qd_norm, "manipulability": status["manipulability"],
            "final_eN_norm": np.linalg.norm(status["eN_dot"][-1])}


def table(runs):
    lines = ["| subtask | steps | max abs error x / y / z [mm] | rms error [mm] | mean |qd| [rad/s] "
             "| mean / min manipulability [m^3] | final |eN_dot| [rad/s] |",
             "|---|---|---|---|---|---|---|"]
    for r in runs:
        lines.append(f"| {r['subtask']} | {r['steps']} | " + " / ".join(f"{v:.4f}" for v in r["max_abs_error_mm"])
                     + f" | {r['rms_error_mm']:.4f} | {r['qd_norm'].mean():.4f} | "
                     f"{r['manipulability'].mean():.5f} / {r['manipulability'].min():.5f} | {r['final_eN_norm']:.3g} |")
    by = {r["subtask"]: r for r in runs}
    if "none" in by and "min_motion" in by:
        lines.append(f"\nmin_motion / none, mean |qd|: {by['min_motion']['qd_norm'].mean() / by['none']['qd_norm'].mean():.3f}")
    if "none" in by and "manipulability" in by:
        lines.append(f"manipulability / none, mean manipulability: "
                     f"{by['manipulability']['manipulability'].mean() / by['none']['manipulability'].mean():.3f}")
    return "\n".join(lines)


def figure(runs, path):
    fig, (motion, manip) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for r in runs:
        motion.plot(r["t"], r["qd_norm"], label=r["subtask"])
        manip.plot(r["t"], r["manipulability"], label=r["subtask"])
    motion.set(title="joint motion |qd|", ylabel="[rad/s]")
    manip.set(title="manipulability sqrt(det(J J^T))", xlabel="t [s]", ylabel="[m^3]")
    motion.legend(), manip.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("recordings", nargs="+", help="run.mcap files (subtask run --out)")
    parser.add_argument("--figure", default="comparison.png", help="where to draw the figure (PNG)")
    args = parser.parse_args()
    runs = [figures_of(p) for p in args.recordings]
    print(table(runs))
    figure(runs, args.figure)
    print(f"figure: {args.figure}")


if __name__ == "__main__":
    main()
