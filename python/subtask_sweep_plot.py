#!/usr/bin/python3
"""Draws a parameter sweep's metrics against its first swept key.

usage: subtask_sweep_plot.py SWEEP_CSV OUT AXES

SWEEP_CSV is what `subtask sweep` writes: the AXES swept keys' columns first, then one column
per metric, then `safe` and `state_sha256`. Writes OUT/sweep_METRIC.png for each metric: the
metric against the first key's values, a line per combination of the other keys' values, and
points that left their limits marked. Called by `subtask sweep`.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)


def as_numbers(values):
    try:
        return [float(v) for v in values]
    except ValueError:
        return None


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    path, out, axes = argv[1], argv[2], int(argv[3])
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    keys = list(rows[0].keys())
    swept, metrics = keys[:axes], keys[axes:-2]
    x_key, others = swept[0], swept[1:]
    x_values = list(dict.fromkeys(r[x_key] for r in rows))  # in sweep order
    numeric = as_numbers(x_values)
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in others), []).append(r)
    for metric in metrics:
        fig, ax = plt.subplots(figsize=(6.4, 3.6))
        for group, members in groups.items():
            xs = [float(r[x_key]) if numeric else x_values.index(r[x_key]) for r in members]
            ys = [float(r[metric]) for r in members]
            label = ", ".join(f"{k} = {v}" for k, v in zip(others, group)) or None
            line, = ax.plot(xs, ys, "-o", ms=4, label=label)
            unsafe = [(x, y) for x, y, r in zip(xs, ys, members) if r["safe"] != "yes"]
            if unsafe:
                ax.plot(*zip(*unsafe), "x", color=line.get_color(), ms=9, mew=2)
        if numeric:
            positive = [v for v in numeric if v > 0]
            if positive and max(positive) / min(positive) >= 100:  # decades apart: a log axis
                if min(numeric) <= 0:
                    ax.set_xscale("symlog", linthresh=min(positive))
                else:
                    ax.set_xscale("log")
        else:
            ax.set_xticks(range(len(x_values)), x_values)
        ax.set(xlabel=x_key, ylabel=metric, title=f"{metric} against {x_key}" + (" (x: left its limits)" if any(
            r["safe"] != "yes" for r in rows) else ""))
        ax.grid(alpha=0.3)
        if others:
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"sweep_{metric}.png"), dpi=110)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
