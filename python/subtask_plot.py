#!/usr/bin/python3
"""Draws the paper's figures from recorded runs and writes a report comparing them.

usage: subtask_plot.py OUT RUN_DIR:CSV_DIR [RUN_DIR:CSV_DIR ...]

Each RUN_DIR holds a run's summary.json; CSV_DIR holds its recording exported by
`subtask export` (one CSV per topic). Called by `subtask plot`, which checks the recordings
and exports them first. Uses Debian's numpy and matplotlib (Agg backend, no display).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)
import numpy as np  # noqa: E402

PAPER_LABEL = {"none": "simulation 1 (none)", "min_motion": "simulation 2 (min_motion)",
               "manipulability": "simulation 3 (manipulability)"}


class Run:
    """One run: its summary and its topics as structured arrays."""

    def __init__(self, run_dir, csv_dir):
        with open(os.path.join(run_dir, "summary.json")) as f:
            self.summary = json.load(f)
        self.name = os.path.basename(os.path.normpath(run_dir))
        self.law = self.summary.get("null_space_law", "paper")  # older summaries: the paper's
        self.task = self.summary.get("task", "position")
        self.subtask = self.summary["subtask"] + (" (exact law)" if self.law == "exact" else "")
        self.label = f"{self.name}: {self.subtask}"
        self.topics = {}
        for file in os.listdir(csv_dir):
            path = os.path.join(csv_dir, file)
            with open(path) as f:
                rows = sum(1 for _ in f) - 1
            if file.endswith(".csv") and rows > 0:  # file names are topic names, "/" as "_"
                data = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
                self.topics[file[:-4]] = np.atleast_1d(data)

    def topic(self, name):
        for key, data in self.topics.items():
            if key.endswith(name):
                return data
        raise KeyError(f"{self.name}: the recording has no {name} topic")

    def arm(self):
        """The arm's poses (`subtask plot` writes arm_frames.csv), or None: {t: points (n+2, 3)}."""
        data = self.topics.get("arm_frames")
        if data is None:
            return None
        return {t: np.column_stack([data[a][data["t"] == t] for a in "xyz"]) for t in np.unique(data["t"])}

    def columns(self, topic, field, count):
        data = self.topic(topic)
        return np.column_stack([data[f"{field}_{i}"] for i in range(count)])


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return name


def fig_trajectory(runs, out):
    sp = runs[0].topic("task_setpoint")
    x, xd = runs[0].columns("task_setpoint", "x", 3), runs[0].columns("task_setpoint", "xd", 3)
    fig = plt.figure(figsize=(12, 4))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    ax.plot(x[:, 0], x[:, 1], x[:, 2])
    ax.set_xlabel("x [m]"), ax.set_ylabel("y [m]"), ax.set_zlabel("z [m]")
    ax.set_title("(a) desired path, base frame")
    position, velocity = fig.add_subplot(1, 3, 2), fig.add_subplot(1, 3, 3)
    for i, axis in enumerate("xyz"):
        position.plot(sp["t"], x[:, i] - x[0, i], label=axis)
        velocity.plot(sp["t"], xd[:, i], label=axis)
    position.set(title="(b) desired position - start", xlabel="t [s]", ylabel="[m]")
    velocity.set(title="(c) desired velocity", xlabel="t [s]", ylabel="[m/s]")
    position.legend(), velocity.legend()
    return save(fig, out, "fig2_trajectory.png")


def per_run(runs, out, name, title, draw):
    fig, axes = plt.subplots(len(runs), 1, figsize=(9, 2.6 * len(runs)), sharex=True, squeeze=False)
    for ax, run in zip(axes[:, 0], runs):
        draw(ax, run)
        ax.set_title(run.label)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(title)
    return save(fig, out, name)


def draw_errors(ax, run):
    cs = run.topic("controller_status")
    e = run.columns("controller_status", "e", 3) * 1e3
    for i, axis in enumerate("xyz"):
        ax.plot(cs["t"], e[:, i], label=f"e_{axis}")
    ax.axhline(0.5, color="k", ls=":", lw=0.8), ax.axhline(-0.5, color="k", ls=":", lw=0.8)
    ax.set_ylabel("[mm]"), ax.legend(loc="upper right", fontsize=7)


def draw_orientation_error(ax, run):
    """The pose task's orientation error as its angle theta (|e_o| = 2 sin(theta / 2))."""
    cs = run.topic("controller_status")
    e_o = run.columns("controller_status", "e", 6)[:, 3:]
    theta = np.degrees(2 * np.arcsin(np.minimum(1.0, np.linalg.norm(e_o, axis=1) / 2)))
    ax.plot(cs["t"], theta, label="theta")
    ax.axhline(0.1, color="k", ls=":", lw=0.8)
    ax.set_ylabel("[deg]"), ax.legend(loc="upper right", fontsize=7)


def draw_joint_signal(field, limits_key):
    """Each joint's signal as a fraction of its own limit (the limits differ by 15x)."""
    def draw(ax, run):
        topic = "joint_state" if field == "qd" else "joint_torque"
        data = run.topic(topic)
        limits = np.asarray(run.summary[limits_key])
        values = run.columns(topic, field, len(limits)) / limits
        for i in range(len(limits)):
            ax.plot(data["t"], values[:, i], lw=0.9, label=f"joint {i + 1} ({limits[i]:g})")
        ax.axhline(1.0, color="k", ls=":", lw=0.8), ax.axhline(-1.0, color="k", ls=":", lw=0.8)
        ax.set_ylim(-1.15, 1.15)
        ax.set_ylabel("fraction of limit"), ax.legend(loc="lower left", fontsize=6, ncol=4)
    return draw


def compare(runs, out, name, title, subtasks, series, ylabel):
    chosen = [r for r in runs if r.summary["subtask"] in subtasks]
    if not chosen:
        return None
    fig, ax = plt.subplots(figsize=(8, 3.4))
    for run in chosen:
        t, y = series(run)
        ax.plot(t, y, label=PAPER_LABEL.get(run.summary["subtask"], run.label) if run.law == "paper" else run.label)
    ax.set(title=title, xlabel="t [s]", ylabel=ylabel)
    ax.grid(alpha=0.3), ax.legend()
    return save(fig, out, name)


def qd_norm(run):
    js = run.topic("joint_state")
    return js["t"], np.linalg.norm(run.columns("joint_state", "qd", len(run.summary["velocity_limits"])), axis=1)


def manipulability(run):
    cs = run.topic("controller_status")
    return cs["t"], cs["manipulability"]


def en_norm(run):
    cs = run.topic("controller_status")
    return cs["t"], np.linalg.norm(run.columns("controller_status", "eN_dot", len(run.summary["velocity_limits"])), axis=1)


def fig_null_space_law(runs, out):
    """|eN_dot| of runs with the paper's and the exact null-space law (docs/null_space_law.md),
    on a log scale: the paper's law leaves the residual of the term its proof drops."""
    fig, ax = plt.subplots(figsize=(8, 3.4))
    for run in runs:
        t, y = en_norm(run)
        ax.semilogy(t, np.maximum(y, 1e-12), label=f"{run.label}, dt = {run.summary['dt']:g} s")
    ax.set(title="|eN_dot|: the paper's null-space law (Eq. 14) and the exact law", xlabel="t [s]", ylabel="[rad/s]")
    ax.grid(alpha=0.3), ax.legend()
    return save(fig, out, "fig_null_space_law.png")


def fig_arm(runs, out):
    """The kinematic chain (base, joint origins, end effector) at a few instants of each run, over
    the desired path: what the self-motion does with the joints the task leaves free."""
    drawn = [run for run in runs if run.arm() is not None]
    if not drawn:
        return None
    fig = plt.figure(figsize=(4.2 * len(drawn), 4.4))
    for i, run in enumerate(drawn):
        ax = fig.add_subplot(1, len(drawn), i + 1, projection="3d")
        poses = run.arm()
        shades = plt.cm.viridis(np.linspace(0.0, 0.9, len(poses)))
        for (t, points), shade in zip(sorted(poses.items()), shades):
            ax.plot(points[:, 0], points[:, 1], points[:, 2], "-o", color=shade, ms=2.5, lw=1.5, label=f"t = {t:.1f} s")
        x = run.columns("task_setpoint", "x", 3)
        ax.plot(x[:, 0], x[:, 1], x[:, 2], "k", lw=0.8, label="desired path")
        every = np.vstack([x, *poses.values()])  # equal scales on all axes: the arm's true shape
        center, half = (every.max(0) + every.min(0)) / 2, (every.max(0) - every.min(0)).max() / 2
        ax.set_xlim(center[0] - half, center[0] + half), ax.set_ylim(center[1] - half, center[1] + half)
        ax.set_zlim(center[2] - half, center[2] + half), ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x [m]"), ax.set_ylabel("y [m]"), ax.set_zlabel("z [m]")
        ax.set_title(run.label, fontsize=9)
        if i == 0:
            ax.legend(fontsize=6, loc="upper left")
    fig.suptitle("The arm at six instants (base frame B)")
    return save(fig, out, "fig10_arm.png")


def report(runs, figures, out):
    rows = ["| run | subtask | dt [s] | steps | max abs error x / y / z [mm] | rms error [mm] | mean \\|qd\\| [rad/s] "
            "| max \\|qd\\| [rad/s] | mean / min manipulability | final \\|eN_dot\\| | clamped steps | state_sha256 |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for run in runs:
        s = run.summary
        rows.append(f"| {run.name} | {run.subtask} | {s['dt']:g} | {s['steps']} | "
                    + " / ".join(f"{v:.4f}" for v in s["max_abs_error_mm"])
                    + f" | {s['rms_error_mm']:.4f} | {s['mean_qd_norm']:.4f} | {s['max_qd_norm']:.4f} | "
                    f"{s['mean_manipulability']:.5f} / {s['min_manipulability']:.5f} | {s['final_eN_norm']:.3g} | "
                    f"{s['clamped_steps']} | `{s['state_sha256'][:12]}` |")
    lines = ["# subtask: the paper's figures", "",
             "Runs compared (from each run's `summary.json`):", "", *rows, ""]
    for title, name in figures:
        lines += [f"## {title}", "", f"![{title}]({name})" if name else "(not drawn: none of the runs has what it needs)", ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    os.makedirs(out, exist_ok=True)
    runs = [Run(*pair.split(":", 1)) for pair in argv[2:]]
    figures = [
        ("Fig. 2: desired trajectory", fig_trajectory(runs, out)),
        ("Fig. 3: end-effector position error", per_run(runs, out, "fig3_errors.png", "End-effector position error", draw_errors)),
        ("Fig. 4: joint velocities", per_run(runs, out, "fig4_joint_velocities.png",
                                              "Joint velocities / speed limits [rad/s]", draw_joint_signal("qd", "velocity_limits"))),
        ("Fig. 5: control torques", per_run(runs, out, "fig5_torques.png", "Control torques / effort limits [N m]",
                                             draw_joint_signal("tau", "effort_limits"))),
        ("Fig. 6: joint motion norm", compare(runs, out, "fig6_qd_norm.png", "|qd|: simulations 1 and 2",
                                               ("none", "min_motion"), qd_norm, "[rad/s]")),
        ("Fig. 7: manipulability", compare(runs, out, "fig7_manipulability.png", "sqrt(det(J J^T)): simulations 1 and 3",
                                            ("none", "manipulability"), manipulability, "[m^3]")),
        ("Fig. 8: |eN_dot|, simulation 2", compare(runs, out, "fig8_eN_min_motion.png", "|eN_dot|: simulation 2",
                                                    ("min_motion",), en_norm, "[rad/s]")),
        ("Fig. 9: |eN_dot|, simulation 3", compare(runs, out, "fig9_eN_manipulability.png", "|eN_dot|: simulation 3",
                                                    ("manipulability",), en_norm, "[rad/s]")),
        ("The arm at six instants of each run", fig_arm(runs, out)),
    ]
    if len({run.law for run in runs}) > 1:
        figures.append(("The null-space laws: |eN_dot|", fig_null_space_law(runs, out)))
    pose_runs = [run for run in runs if run.task == "pose"]
    if pose_runs:
        figures.append(("The pose task: orientation error", per_run(pose_runs, out, "fig_orientation_error.png",
                                                                    "Orientation error angle", draw_orientation_error)))
    report(runs, figures, out)
    print(os.path.join(out, "report.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
