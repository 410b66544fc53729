#!/usr/bin/python3
"""The live view's cost to a run: lockstep steps/s of `subtask run` without and with `--live`
and a Foxglove WebSocket client subscribed to every channel, side by side in one run; prints one
JSON line.

    /usr/bin/python3 bench/live_bench.py [BUILD_DIR] [--rounds N] [--duration S]

Each round runs simulation 1 (configs/paper_sim1.json, S simulated seconds, not recorded) once
without and once with the live view, in turn; the client is tests/foxglove/live_client.mjs
(Foxglove's own client, which decodes every message), joined before the run's first step. The
rate is the run's steps over its summary's wall time; the figure is the median of the rounds'
ratios (goal: within 5 %). --client count: a client that only counts the messages, so that the
figure is the server's cost alone, without the decoding's on the same cores. Runs in DDS domain 91 (--domain) with topics of its own (loopback profile), the
server on a free port of 127.0.0.1. Needs Node.js and the npm packages of tests/foxglove
(installed into BUILD_DIR/foxglove, as the tests do).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIM1 = os.path.join(ROOT, "configs", "paper_sim1.json")
PREFIX = f"bench_live_{os.getpid()}/"  # topics of its own: two benches on one host never meet


def client_folder(build):
    """The tests' install of tests/foxglove's packages (tests/common.sh), shared with them."""
    subprocess.run(["bash", "-c", '. "$0/tests/common.sh" && foxglove_packages "$1" "$0"', ROOT, build], check=True,
                   stdout=subprocess.DEVNULL, timeout=900)
    return os.path.join(build, "foxglove")


def summary_session(err_path):
    """The session `subtask run` printed ("subtask run: session run-4242 ...")."""
    return open(err_path).read().split("subtask run: session ", 1)[1].split()[0]


def steps_per_s(out):
    summary = json.load(open(os.path.join(out, "summary.json")))
    return summary["steps"] / summary["wall_s"], summary


def run(cli, tmp, name, duration, dds, live_client=None, client_mode="normal"):
    out = os.path.join(tmp, name)
    args = [cli, "run", SIM1, "--set", f"duration={duration:g}", "--out", out, "--no-record", "--quiet"] + dds
    if live_client is None:
        subprocess.run(args, check=True, capture_output=True, timeout=600)
        return steps_per_s(out)[0], None
    err_path = os.path.join(tmp, f"{name}.err")
    with open(err_path, "w") as err:
        launcher = subprocess.Popen(args + ["--live", "127.0.0.1:0"], stdout=subprocess.DEVNULL, stderr=err)
    deadline = time.monotonic() + 60
    while "live at ws://" not in open(err_path).read():
        if launcher.poll() is not None or time.monotonic() > deadline:
            sys.exit(f"live_bench: run --live did not start: {open(err_path).read()}")
        time.sleep(0.05)
    url = "ws://" + open(err_path).read().split("live at ws://", 1)[1].split()[0]
    got = os.path.join(tmp, f"{name}.json")
    client = subprocess.Popen(["node", os.path.join(live_client, "live_client.mjs"), url, got,
                               client_mode], stderr=subprocess.DEVNULL)
    if launcher.wait(timeout=600) != 0:
        sys.exit(f"live_bench: run --live failed: {open(err_path).read()}")
    client.wait(timeout=60)
    rate, summary = steps_per_s(out)
    states = json.load(open(got))["topics"].get(f"{PREFIX}{summary_session(err_path)}/joint_state", 0)
    return rate, states / (summary["steps"] + 1)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("build", nargs="?", default=os.path.join(ROOT, "build"))
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--duration", type=float, default=12.0)
    p.add_argument("--domain", type=int, default=91)
    p.add_argument("--client", choices=("normal", "count"), default="normal",
                   help="the client decodes every message (Foxglove's way), or only counts them")
    a = p.parse_args()
    cli = os.path.join(a.build, "bin", "subtask")
    js = client_folder(a.build)
    dds = ["--set", f"dds.domain={a.domain}", "--set", f"dds.prefix={PREFIX}"]
    without, with_live, ratios, delivered = [], [], [], []
    with tempfile.TemporaryDirectory(prefix="live_bench_") as tmp:
        for r in range(a.rounds):
            base, _ = run(cli, tmp, f"plain{r}", a.duration, dds)
            live, share = run(cli, tmp, f"live{r}", a.duration, dds, js, a.client)
            without.append(base)
            with_live.append(live)
            ratios.append(live / base)
            delivered.append(share)
    print(json.dumps({
        "rounds": a.rounds, "duration_s": a.duration, "client": a.client,
        "steps_per_s_without": [round(x) for x in without], "steps_per_s_live": [round(x) for x in with_live],
        "live_over_without_median": round(statistics.median(ratios), 3),
        "states_delivered": [round(x, 4) for x in delivered],
    }))


if __name__ == "__main__":
    main()
