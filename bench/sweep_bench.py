#!/usr/bin/python3
"""Sweep throughput: the same grid as `subtask sweep` on threads, as subtask.sweep() on threads
and on a Dask cluster of worker processes on this machine, side by side in one run; prints one
JSON line.

    PYTHONPATH=build/python /usr/bin/python3 bench/sweep_bench.py [BUILD_DIR] [--points N]
        [--duration S] [--workers W] [--repeats R]

The grid: simulation 3 (configs/paper_sim3.json) with N values of the null-space gain k, each
run S simulated seconds. Each way runs the whole sweep R times in turn into a new folder; its
figure is the median points per second over the points alone (the sweep's wall time less that
of the same command on the finished folder, which only loads the configs and writes the tables
and figures). W workers (default: one per core): W threads, or W worker processes of one thread.
Every way must give the same sweep.csv, or the bench fails. The Dask cluster's start (worker
processes importing the package) is reported apart, as it is paid once per cluster.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import distributed

import subtask

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIM3 = os.path.join(ROOT, "configs", "paper_sim3.json")


def timed(run):
    start = time.monotonic()
    run()
    return time.monotonic() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default=os.path.join(ROOT, "build"))
    parser.add_argument("--points", type=int, default=16)
    parser.add_argument("--duration", type=float, default=4.0)
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    parser.add_argument("--repeats", type=int, default=3)
    a = parser.parse_args()
    cli = os.path.join(a.build, "bin", "subtask")
    sets = [f"duration={a.duration:g}", "controller.k=" + ",".join(str(10 * (i + 1)) for i in range(a.points))]

    def cli_sweep(out):
        subprocess.run([cli, "sweep", SIM3, "--out", out, "--jobs", str(a.workers), "--quiet"]
                       + [x for s in sets for x in ("--set", s)], check=True, capture_output=True, timeout=3600)

    start = time.monotonic()
    with distributed.LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0") as c, \
            distributed.Client(c, timeout=60) as client:
        client.wait_for_workers(a.workers, timeout=120)
        client.run(lambda: __import__("subtask") and None)  # each worker has imported the package
        cluster_start_s = time.monotonic() - start
        ways = {
            "cli_threads": cli_sweep,
            "python_threads": lambda out: subtask.sweep(SIM3, sets, out=out, jobs=a.workers, quiet=True),
            "dask": lambda out: subtask.sweep(SIM3, sets, out=out, client=client, quiet=True),
        }
        rates = {way: [] for way in ways}
        tables = {}
        with tempfile.TemporaryDirectory(prefix="sweep_bench_") as tmp:
            for r in range(a.repeats):
                for way, run in ways.items():
                    out = os.path.join(tmp, f"{way}{r}")
                    wall = timed(lambda: run(out))
                    fixed = timed(lambda: run(out))  # every point finished: the configs and the tables
                    rates[way].append(a.points / max(wall - fixed, 1e-9))
                    with open(os.path.join(out, "sweep.csv")) as f:
                        tables.setdefault(f.read(), []).append(f"{way}{r}")
    if len(tables) != 1:
        sys.exit(f"sweep_bench: the ways gave different tables: {list(tables.values())}")
    medians = {way: statistics.median(v) for way, v in rates.items()}
    print(json.dumps({
        "points": a.points, "duration_s": a.duration, "workers": a.workers, "repeats": a.repeats,
        **{f"{way}_points_per_s": round(m, 3) for way, m in medians.items()},
        **{f"{way}_runs_points_per_s": [round(x, 3) for x in v] for way, v in rates.items()},
        "dask_vs_cli_threads": round(medians["dask"] / medians["cli_threads"], 3),
        "dask_cluster_start_s": round(cluster_start_s, 2),
    }))


if __name__ == "__main__":
    main()
