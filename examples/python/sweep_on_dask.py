#!/usr/bin/python3
"""A sweep on a Dask cluster (docs/sweeps.md): the points of `subtask sweep CONFIG --set ...` as
tasks of the cluster's workers, the same folder and table as the CLI's.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_on_dask.py CONFIG --set KEY=V1,V2,... \\
        [--out DIR] [--scheduler tcp://HOST:8786] [--workers N]

Without --scheduler it starts a cluster of N worker processes on this machine, every port on
loopback; with one, it uses the workers of a cluster started by hand (`dask scheduler`, then
`dask worker tcp://HOST:8786` on each host). Prints the table's path and its safest point of
highest mean manipulability.
"""
import argparse
import os
import sys

import distributed

import subtask


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config")
    p.add_argument("--set", action="append", required=True, dest="sets", metavar="KEY=V1,V2,...")
    p.add_argument("--out", default="sweep")
    p.add_argument("--scheduler", help="a running scheduler's address (default: a cluster on this machine)")
    p.add_argument("--workers", type=int, default=os.cpu_count(), help="worker processes of a cluster started here")
    a = p.parse_args()
    if a.scheduler:
        client = distributed.Client(a.scheduler, timeout=60)
    else:
        cluster = distributed.LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                                           host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                           worker_dashboard_address="127.0.0.1:0")
        client = distributed.Client(cluster, timeout=60)
    with client:
        try:
            rows = subtask.sweep(a.config, a.sets, out=a.out, client=client)
        except (ValueError, RuntimeError) as e:
            sys.exit(f"sweep_on_dask: {e}")
    safe = [r for r in rows if r["safe"] == "yes"]
    print(os.path.join(a.out, "sweep.md"))
    if safe:
        best = max(safe, key=lambda r: float(r["mean_manipulability"]))
        axes = list(best)[:-10]  # sweep.csv: the swept keys, then 8 metrics, safe and state_sha256
        swept = ", ".join(f"{k}={best[k]}" for k in axes)
        print(f"highest mean manipulability in the limits: {swept} ({float(best['mean_manipulability']):.4g} m^3)")


if __name__ == "__main__":
    main()
