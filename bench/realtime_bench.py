#!/usr/bin/python3
"""The realtime plant loop against the machine's own floor, side by side in one run, one JSON line.

usage: /usr/bin/python3 bench/realtime_bench.py BUILD_DIR [--seconds S] [--set KEY=VALUE]...

In turn, on this machine: cyclictest at 1 kHz (Debian's rt-tests; the default scheduler, then
SCHED_FIFO 80), the simulated plant's realtime run of simulation 2 over DDS with every topic
recorded, and the same through the example driver (examples/udp_arm). Then, for the plant and
the driver, the controller stopped (SIGSTOP) for 2 s over the default shared-memory profile:
when the watchdog tripped (the silence it saw) and the longest period around it. Beside each
run, cyclictest on SCHED_FIFO 99 (above the run's threads; where the process may not, the
default scheduler): its longest wake-up delay, *_beside_max_us, is what the kernel and the host
held up during that run. Keys ending in _us are microseconds; lateness is the p99 period less
the 1 ms period; max_error_mm is the worst axis's tracking error. --set applies to every run
(plant.answer_window=0, say)."""
import argparse
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIG = os.path.join(SOURCE, "configs", "paper_sim2.json")
LINE = re.compile(r"realtime period p50 ([0-9.]+) us, p99 ([0-9.]+) us, max ([0-9.]+) us; ([0-9]+) stale commands of ([0-9]+)")
TRIP = re.compile(r"no new joint_torque for ([0-9.]+) ms")


def start_cyclictest(hist, priority, loops=None):
    """cyclictest at 1 kHz into the histogram file `hist`, SCHED_FIFO at `priority` (0: the
    default scheduler), for `loops` wake-ups (None: until SIGINT)."""
    args = ["cyclictest", "-m", "-i", "1000", "-q", "-h", "20000", "--histfile=" + hist]
    args += (["-l", str(loops)] if loops else []) + (["-p", str(priority)] if priority else [])
    return subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def histogram(hist):
    """p50, p99 and max wake-up latency [us] from cyclictest's histogram file."""
    counts, overflows, maximum = [], 0, 0
    for line in open(hist):
        if line.startswith("# Histogram Overflows:"):
            overflows = int(line.split(":")[1])
        elif line.startswith("# Max Latencies:"):
            maximum = int(line.split(":")[1])
        elif not line.startswith("#") and line.strip():
            us, n = line.split()[:2]
            counts.append((int(us), int(n)))
    total = sum(n for _, n in counts) + overflows

    def pct(p):
        seen = 0
        for us, n in counts:
            seen += n
            if seen >= p * total:
                return us
        return maximum

    return pct(0.5), pct(0.99), maximum


def cyclictest(seconds, fifo):
    """p50, p99 and max wake-up latency [us] alone for `seconds`, on SCHED_FIFO 80 or the
    default scheduler; None for SCHED_FIFO where the process may not have it (no CAP_SYS_NICE)."""
    with tempfile.NamedTemporaryFile("r", suffix=".hist") as hist:
        proc = start_cyclictest(hist.name, 80 if fifo else 0, int(seconds * 1000))
        _, err = proc.communicate(timeout=seconds + 60)
        if proc.returncode != 0:
            if fifo:
                return None, None, None
            sys.exit(f"realtime_bench: cyclictest failed: {err}")
        return histogram(hist.name)


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def pause_controller(launcher, out):
    """Stops the run's controller (SIGSTOP) for 2 s once the run records; False if it ended first."""
    deadline = time.time() + 60
    while launcher.poll() is None and time.time() < deadline:
        time.sleep(0.1)
        found = subprocess.run(["pgrep", "-P", str(launcher.pid), "-f", "controller_node"], capture_output=True,
                               text=True).stdout.split()
        if found and os.path.exists(os.path.join(out, "run.mcap")) and os.path.getsize(os.path.join(out, "run.mcap")) > 300000:
            os.kill(int(found[0]), signal.SIGSTOP)
            time.sleep(2.0)
            os.kill(int(found[0]), signal.SIGCONT)
            return True
    return False


# cyclictest beside a run: SCHED_FIFO 99, above the run's threads, where the process may have it.
BESIDE_PRIORITY = 99 if subprocess.run(["chrt", "-f", "99", "true"], capture_output=True).returncode == 0 else 0


def run(build, seconds, domain, driver, sets, pause=False):
    """One realtime run under `subtask run`; the plant's last line, its tracking, and the trip
    when paused."""
    env = dict(os.environ)
    device = None
    args = [os.path.join(build, "bin", "subtask"), "run", CONFIG, "--set", "mode=realtime",
            "--set", f"duration={seconds}", "--set", "trajectory.duration=15", "--set", f"dds.domain={domain}"]
    for s in sets:
        args += ["--set", s]
    if not pause:
        args += ["--set", "plant.command_timeout=1"]
    if driver:
        port = free_port()
        env["SUBTASK_UDP_ARM_PORT"] = str(port)
        device_args = [os.path.join(build, "bin", "udp_arm_device"), "--config", CONFIG, "--port", str(port),
                       "--lifetime", str(seconds + 120)]
        for s in sets:  # the device's servo loop takes the plant's scheduling keys too
            device_args += ["--set", s]
        device = subprocess.Popen(device_args, stderr=subprocess.DEVNULL)
        args += ["--plant", os.path.join(build, "bin", "udp_arm_node")]
    with tempfile.TemporaryDirectory() as out, tempfile.NamedTemporaryFile("r", suffix=".hist") as beside:
        # Beside the run, cyclictest above every thread of it: what the host alone delays.
        watch = None if pause else start_cyclictest(beside.name, BESIDE_PRIORITY)  # a paused run reports none
        launcher = subprocess.Popen(args + ["--out", out, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                    text=True, env=env)
        missed_pause = pause and not pause_controller(launcher, out)
        if missed_pause:
            launcher.terminate()  # it stops its nodes
        summary, err = launcher.communicate(timeout=seconds + 120)
        beside_max_us = None
        if watch:
            watch.send_signal(signal.SIGINT)  # it writes its histogram as it ends
            watch.communicate(timeout=30)
            beside_max_us = histogram(beside.name)[2] if watch.returncode == 0 else None
    if device:
        device.terminate()
        device.wait(timeout=30)
    if missed_pause:
        sys.exit(f"realtime_bench: the paused run ended, or recorded nothing, before its controller could be stopped:\n{err}")
    line = LINE.search(err)
    if not line:
        sys.exit(f"realtime_bench: no realtime line from the plant:\n{err}")
    p50, p99, mx, stale, ticks = (float(x) for x in line.groups())
    trip = TRIP.search(err)
    try:
        error_mm = round(max(json.loads(summary)["max_abs_error_mm"]), 3)
    except (ValueError, KeyError):  # a run that ended in its safe state prints no summary
        error_mm = None
    return {"p50_us": p50, "p99_us": p99, "max_us": mx, "stale_fraction": stale / ticks, "error_mm": error_mm,
            "trip_ms": float(trip.group(1)) if trip else None, "beside_max_us": beside_max_us}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build")
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--domain", type=int, default=90)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = parser.parse_args()
    other = cyclictest(a.seconds, False)
    fifo = cyclictest(a.seconds, True)
    out = {"cores": os.cpu_count(), "seconds": a.seconds,
           "cyclictest_p50_us": other[0], "cyclictest_p99_us": other[1], "cyclictest_max_us": other[2],
           "cyclictest_fifo_p50_us": fifo[0], "cyclictest_fifo_p99_us": fifo[1], "cyclictest_fifo_max_us": fifo[2]}
    for name, driver in (("plant", False), ("driver", True)):
        r = run(a.build, a.seconds, a.domain, driver, a.set)
        # The trip ends a paused run: its duration only leaves a loaded machine time to start it.
        paused = run(a.build, 30.0, a.domain, driver, a.set, pause=True)
        out.update({f"{name}_period_p50_us": r["p50_us"], f"{name}_period_p99_us": r["p99_us"],
                    f"{name}_period_max_us": r["max_us"], f"{name}_beside_max_us": r["beside_max_us"],
                    f"{name}_lateness_p99_us": round(r["p99_us"] - 1000.0, 1),
                    f"{name}_stale_fraction": round(r["stale_fraction"], 4), f"{name}_max_error_mm": r["error_mm"],
                    f"{name}_paused_trip_ms": paused["trip_ms"], f"{name}_paused_max_period_us": paused["max_us"]})
    print(json.dumps(out))


if __name__ == "__main__":
    main()
