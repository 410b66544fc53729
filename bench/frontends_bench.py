#!/usr/bin/python3
"""The front ends (Python, the C ABI, Rust) against the C++ they call, side by side in one run;
prints one JSON line.

    PYTHONPATH=build/python /usr/bin/python3 bench/frontends_bench.py [BUILD_DIR]

- Controller.update from Python, and subtask_controller_update through the C ABI, vs the C++
  call (controller_bench, same config, state and subtask) (goals: overhead <= 5 us, <= 0.1 us);
- Model.mass_matrix from Python vs the core's FK, J and M (model_bench core_fk_jacobian + core_mass);
- loading a recorded 12 s run with subtask.Recording, every topic to arrays (goal <= 0.3 s);
- lockstep steps/s of simulation 1 with the C++ controller_node, examples/python/controller_node.py
  and the Rust example controller_node (rust/, built with cargo --release), both on the
  controller node kit, three runs each, in turn (goals: within 10 % of C++);
- the same with the C++ trajectory_node and examples/python/trajectory_node.py on the
  trajectory node kit (its own curve, the same number of steps; goal: within 10 %).
Runs in DDS domain 90 with topics of its own (loopback profile).
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

import subtask

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
BIN = os.path.join(BUILD, "bin")
SIM1 = os.path.join(ROOT, "configs", "paper_sim1.json")
DDS = ["--set", "dds.domain=90", "--set", "dds.prefix=bench_python/"]


def per_call_us(fn, calls=20000, repeats=7):
    """Median over `repeats` of the mean time of one call [us]."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            fn()
        times.append((time.perf_counter() - start) / calls * 1e6)
    return float(np.median(times))


def google_benchmark_medians_ns(program, pattern):
    """{benchmark: median of 7 repetitions [ns]} of the benchmarks `pattern` matches, from the
    JSON line the project's benchmarks print last."""
    out = subprocess.run([os.path.join(BIN, program), f"--benchmark_filter=^{pattern}$", "--benchmark_repetitions=7",
                          "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    last = out.strip().splitlines()[-1]
    medians = json.loads(last[last.index("{"):])  # after the table's colour codes
    if "median_ns" in medians:  # model_bench's layout
        return medians["median_ns"]
    return {name: entry["ns"] for name, entry in medians.items()}


RUST_NODE = os.path.join(BUILD, "rust-target", "release", "examples", "controller_node")
# Each role's nodes: None, the launcher starts the C++ one; else the command before CONFIG.
NODES = {
    "controller_node": {
        "cpp": None,
        "python": [sys.executable, os.path.join(ROOT, "examples", "python", "controller_node.py"), "--config"],
        "rust": [RUST_NODE, "--config"],
    },
    "trajectory_node": {
        "cpp": None,
        "python": [sys.executable, os.path.join(ROOT, "examples", "python", "trajectory_node.py"), "--config"],
    },
}
ROLES = ("plant_node", "controller_node", "trajectory_node")


def build_rust_node():
    env = dict(os.environ, RUSTC="/usr/bin/rustc", CARGO_TARGET_DIR=os.path.join(BUILD, "rust-target"),
               SUBTASK_BUILD_DIR=BUILD)
    subprocess.run(["/usr/bin/cargo", "build", "--offline", "--release", "--example", "controller_node",
                    "--manifest-path", os.path.join(ROOT, "rust", "Cargo.toml")], check=True, env=env,
                   capture_output=True)


def lockstep_rate(role, node, session):
    """steps/s of a 12 s lockstep run of simulation 1 with `node` (a NODES[role] key) in
    `role`, as plant_node reports it."""
    command = NODES[role][node]
    local = ",".join(r for r in ROLES if r != role or not command)
    run = subprocess.Popen([os.path.join(BIN, "subtask"), "run", SIM1, "--local", local, "--session", session] + DDS,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        if command:
            subprocess.run(command + [SIM1, "--session", session, "--set", "dds.recorders=1"] + DDS, check=True,
                           timeout=300)
        _, err = run.communicate(timeout=300)
    finally:
        run.kill()
    if run.returncode != 0:
        raise SystemExit(f"frontends_bench: the run failed: {err}")
    return float(re.search(r"lockstep \d+ steps in [0-9.]+ s \(([0-9.]+) steps/s", err).group(1))


def main():
    result = {}
    # Controller.update: the state and setpoint controller_bench uses (q0, qd = 0.1, step 3000).
    _, controller = subtask.Controller.from_config(SIM1, {"controller.subtask": "manipulability"})
    r = subtask.simulate(SIM1, set={"duration": 3.001})
    q0 = r.q[0]
    qd = np.full(7, 0.1)
    x, xd, xdd = r.x_d[3000], r.xd_d[3000], r.xdd_d[3000]
    py_update = per_call_us(lambda: controller.update(q0, qd, x, xd, xdd))
    medians = google_benchmark_medians_ns("controller_bench", "(c_abi_)?controller_update/manipulability")
    cpp_update = medians["controller_update/manipulability"] / 1e3
    c_update = medians["c_abi_controller_update/manipulability"] / 1e3
    result["controller_update_us"] = {"python": round(py_update, 3), "c_abi": round(c_update, 3), "cpp": round(cpp_update, 3),
                                      "python_overhead": round(py_update - cpp_update, 3),
                                      "c_abi_overhead": round(c_update - cpp_update, 3)}
    model = subtask.Model.from_config(SIM1)
    py_mass = per_call_us(lambda: model.mass_matrix(q0))
    # The Python call updates the kinematics (FK and J) first, then the dynamics.
    cpp_mass = sum(google_benchmark_medians_ns("model_bench", "core_(fk_jacobian|mass)").values()) / 1e3
    result["mass_matrix_us"] = {"python": round(py_mass, 3), "cpp": round(cpp_mass, 3),
                                "overhead": round(py_mass - cpp_mass, 3)}
    # A recorded 12 s run of simulation 3.
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([os.path.join(BIN, "subtask"), "run", os.path.join(ROOT, "configs", "paper_sim3.json"),
                        "--out", out] + DDS, check=True, capture_output=True, timeout=300)
        loads = []
        for _ in range(3):
            start = time.perf_counter()
            rec = subtask.Recording(os.path.join(out, "run.mcap"))
            for topic in rec.topics:
                rec[topic]
            loads.append(time.perf_counter() - start)
        result["recording_load"] = {"messages": int(sum(rec.topics.values())), "median_s": round(float(np.median(loads)), 4)}
    build_rust_node()
    for role, key in (("controller_node", "lockstep_steps_per_s"), ("trajectory_node", "trajectory_lockstep_steps_per_s")):
        rates = {name: [] for name in NODES[role]}
        for i in range(3):
            for name in NODES[role]:
                rates[name].append(lockstep_rate(role, name, f"{role}-{name}{i}-{os.getpid()}"))
        median = {name: float(np.median(r)) for name, r in rates.items()}
        kind = role.split("_")[0]
        result[key] = {**{f"{name}_{kind}": r for name, r in rates.items()},
                       **{f"{name}_vs_cpp": round(median[name] / median["cpp"], 3) for name in rates if name != "cpp"}}
    print(json.dumps(result))


if __name__ == "__main__":
    main()
