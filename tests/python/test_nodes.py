"""Python DDS nodes in real runs: the example nodes replace the C++ trajectory_node and
controller_node in a `subtask run` lockstep run, a Python node that dies mid-run ends the run
with a message naming its role, and Participant refuses bad input. Run by ctest as
python_nodes."""
import json
import os
import re
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

import subtask
from conftest import BIN, CLI, SOURCE, config, set_args

EXAMPLES = os.path.join(SOURCE, "examples", "python")
DEADLINE = 300  # [s] for any one process: generous for a loaded two-core machine


# The node kits' command line: --config CONFIG.
TRAJECTORY = [os.path.join(EXAMPLES, "trajectory_node.py"), "--config"]
CONTROLLER = [os.path.join(EXAMPLES, "controller_node.py"), "--config"]


def run_with(node_command, cfg, local, overrides, session, recorders=1, run_args=()):
    """`subtask run CFG --local LOCAL --session SESSION [RUN_ARGS]` with a Python node in its
    missing role, started as `NODE_COMMAND CFG --session SESSION` (a command ending in --config,
    as the kits and subtask.node.parse_args take it) with dds.recorders =
    `recorders`. Returns (the run's exit code, its summary or None, its stderr, the node's
    CompletedProcess)."""
    run = subprocess.Popen([CLI, "run", cfg, "--local", local, "--session", session, *run_args] + set_args(overrides),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # The launcher counts its own step collector as a recorder; a joining node must too.
        node = subprocess.run([sys.executable] + node_command + [cfg, "--session", session] +
                              set_args({**overrides, "dds.recorders": recorders}),
                              capture_output=True, text=True, timeout=DEADLINE)
        out, err = run.communicate(timeout=DEADLINE)
    finally:
        run.kill()
    return run.returncode, json.loads(out) if run.returncode == 0 else None, err, node


def said(node, err):
    """What the Python node and `subtask run` wrote on stderr, for a failed assertion."""
    return f"the node:\n{node.stderr}\nsubtask run:\n{err}"


def sim_summary(cfg, overrides):
    return json.loads(subprocess.run([CLI, "sim", cfg, "--quiet"] + set_args(overrides), check=True,
                                     capture_output=True, text=True).stdout)


def test_python_trajectory_node_replaces_the_cpp_one(dds):
    code, summary, err, node = run_with(TRAJECTORY, config(1), "plant_node,controller_node", dds, "fig8")
    assert node.returncode == 0, said(node, err)
    assert code == 0, err
    assert summary["steps"] == 12000
    assert max(summary["max_abs_error_mm"]) < 0.5, summary["max_abs_error_mm"]
    # Its own curve, not the paper's: the state stream differs from the C++ trajectory's.
    assert summary["state_sha256"] != sim_summary(config(1), {})["state_sha256"]


@pytest.mark.parametrize("name", ["paper_sim2", "paper_sim3", "pose_sim3"])
def test_python_controller_node_gives_the_cpp_bits(dds, name):
    cfg = os.path.join(SOURCE, "configs", f"{name}.json")
    overrides = {**dds, "duration": 4.0}
    code, summary, err, node = run_with(CONTROLLER, cfg, "plant_node,trajectory_node", overrides, f"ctl_{name}")
    assert node.returncode == 0, said(node, err)
    assert code == 0, err
    assert summary["steps"] == 4000
    assert summary["state_sha256"] == sim_summary(cfg, {"duration": 4.0})["state_sha256"]


def test_the_python_controller_takes_commands_and_a_law_without_command_refuses_them(dds):
    """The controller kit hands controller_commands to the law's command(): the example switches
    its subtask at the step named; a law without command() refuses one by name and runs on."""
    overrides = {**dds, "duration": 4.0}
    no_commands = ["-c", "import sys, subtask\n"
                   "sys.exit(subtask.run_controller_node(sys.argv, lambda run: lambda s, sp: run['controller'].update("
                   "s['q'], s['qd'], sp['x'], sp['xd'], sp['xdd'])))", "--config"]
    for name, command, said_by_set in (("commands", CONTROLLER, "controller_node runs subtask min_motion since step 2000"),
                                       ("nocommands", no_commands, None)):
        run = subprocess.Popen([CLI, "run", config(1), "--local", "plant_node,trajectory_node", "--session", name] +
                               set_args(overrides), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        node = subprocess.Popen([sys.executable] + command + [config(1), "--session", name] +
                                set_args({**overrides, "dds.recorders": 1}), stderr=subprocess.PIPE, text=True)
        switch = subprocess.Popen([CLI, "set-subtask", "min_motion", "--at-step", "2000", "--config", config(1),
                                   "--session", name] + set_args(overrides), stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True)
        try:
            _, node_err = node.communicate(timeout=DEADLINE)
            out, err = run.communicate(timeout=DEADLINE)
            # A refused command is never applied: set-subtask would wait for the run's silence.
            answer = switch.communicate(timeout=DEADLINE) if said_by_set else None
        finally:
            for process in (run, node, switch):
                process.kill()
        assert node.returncode == 0 and run.returncode == 0, f"{node_err}\n{err}"
        if said_by_set:
            assert switch.returncode == 0 and said_by_set in answer[0] + answer[1], answer
        else:
            assert "refused command" in node_err and "this controller's law takes no commands" in node_err, node_err


LOSSY_CONTROLLER = """
import subtask
from subtask.node import parse_args, take_step
args = parse_args("a controller whose samples are lost now and then")
model, controller = subtask.Controller.from_config(args.config, args.set)
with subtask.Participant(args.config, session=args.session, set=args.set) as p:
    states, setpoints, torques = p.reader("joint_state"), p.reader("task_setpoint"), p.writer("joint_torque")
    status = p.writer("controller_status")
    p.announce("controller_node")
    answered, dropped = {}, set()
    def answer_again(old):
        if old["k"] == answered.get("k"):
            torques.write(**answered)
    k = 0
    while True:
        state = take_step(states, k, "plant_node", on_older=answer_again)
        if state["last"]:
            break
        if k in (100, 2000) and k not in dropped:  # as if this state never arrived
            dropped.add(k)
            continue
        sp = take_step(setpoints, k, "trajectory_node")
        tau, s = controller.update(state["q"], state["qd"], sp["x"], sp["xd"], sp["xdd"])
        answered = dict(k=k, t=state["t"], tau=tau)
        torques.write(**answered)
        if k == 300:
            torques.write(**answered)  # as if sent twice
        status.write(k=k, t=state["t"], subtask=controller.subtask, e=s["e"], ed=s["ed"], eN_dot=s["eN_dot"],
                     manipulability=s["manipulability"], sigma_min=s["sigma_min"], damped=s["damped"])
        k += 1
"""


def test_lost_and_repeated_step_samples_are_repaired_without_a_trace(dds, tmp_path):
    """The lockstep's repair (docs/topics.md): a state the controller never answered is sent
    again by the plant, a torque sent twice is taken once, the run gives the bits of `sim`,
    and the recording has every step once."""
    overrides = {**dds, "duration": 3.0}
    code, summary, err, node = run_with(["-c", LOSSY_CONTROLLER, "--config"], config(2), "plant_node,trajectory_node",
                                        overrides, "lossy", run_args=("--out", str(tmp_path)))
    assert node.returncode == 0, said(node, err)
    assert code == 0, err
    resent = re.search(r"(\d+) states sent again", err)
    assert resent and int(resent.group(1)) >= 2, err
    assert summary["state_sha256"] == sim_summary(config(2), {"duration": 3.0})["state_sha256"]
    rec = subtask.Recording(str(tmp_path / "run.mcap"))
    assert np.array_equal(rec["joint_state"]["k"], np.arange(3001))
    for name in ("joint_torque", "controller_status", "plant_status", "task_setpoint"):
        assert np.array_equal(rec[name]["k"], np.arange(3000)), name


DYING_TRAJECTORY = """
import os, sys
import subtask
from subtask.node import parse_args
args = parse_args("a trajectory node that dies at step 200")
with subtask.Participant(args.config, session=args.session, set=args.set) as p:
    states, setpoints = p.reader("joint_state"), p.writer("task_setpoint")
    p.announce("trajectory_node")
    x = subtask.Model.from_config(args.config).ee_position(p.run["q0"])
    for k in range(p.run["steps"]):
        state = states.take()
        if state["k"] == 200:
            os._exit(0)  # gone without a word, as a killed process
        setpoints.write(k=state["k"], t=state["t"], x=x, xd=[0, 0, 0], xdd=[0, 0, 0])
"""


def test_a_node_that_counts_other_recorders_is_refused_by_name(dds):
    """A joining node that waits for fewer recorders than the run has could publish step 0
    before a recorder matched; the handshake refuses it before step 0, naming the field."""
    code, _, err, node = run_with(TRAJECTORY, config(1), "plant_node,controller_node", dds, "count", recorders=0)
    assert code == 1 and node.returncode == 1, said(node, err)
    assert "dds.recorders 0, plant_node" in node.stderr and "dds.recorders 1" in node.stderr, node.stderr


def test_a_python_node_without_peers_exits_4(dds):
    """As the C++ nodes do: a node whose peers never show up names what it waited for and exits
    4 (nothing has moved), which tells a launcher to start it again."""
    node = subprocess.run([sys.executable] + TRAJECTORY + [config(1), "--session", "alone"] +
                          set_args({**dds, "dds.peer_timeout": 1.0}), capture_output=True, text=True, timeout=DEADLINE)
    assert node.returncode == 4, node.stderr
    assert node.stderr.startswith("trajectory_node: timed out after 1.0"), node.stderr


BAD_TRAJECTORY = """
import sys
import numpy as np
import subtask
def make_setpoint(run):
    x = run["model"].ee_position(run["q0"])
    def setpoint(k, t):
        if k == 200:
            return x, [np.nan, 0, 0], [0, 0, 0]
        return x, [0, 0, 0], [0, 0, 0]
    return setpoint
sys.exit(subtask.run_trajectory_node(sys.argv, make_setpoint))
"""


def test_a_set_point_that_is_not_finite_never_leaves_the_trajectory_kit(dds):
    """The kit checks what a trajectory of one's own gives before it goes out: the node ends
    naming the step and what was wrong (exit 1), the controller never sees it, and the plant,
    left without set points, holds the arm (the run exits 3)."""
    overrides = {**dds, "dds.peer_timeout": 3.0}
    code, _, err, node = run_with(["-c", BAD_TRAJECTORY, "--config"], config(1), "plant_node,controller_node",
                                  overrides, "nan")
    assert node.returncode == 1, said(node, err)
    assert "trajectory_node: setpoint(200, t) returned xd_d is not finite" in node.stderr, node.stderr
    assert code == 3, err
    assert "the plant went to its safe state (hold)" in err, err


def test_a_python_node_that_dies_ends_the_run_naming_its_role(dds):
    """The controller names the silent trajectory; the plant, left without torques, holds the
    arm, and the run exits 3 (the safe state)."""
    overrides = {**dds, "dds.peer_timeout": 3.0}
    code, _, err, node = run_with(["-c", DYING_TRAJECTORY, "--config"], config(1), "plant_node,controller_node", overrides,
                                  "dies")
    assert node.returncode == 0, said(node, err)
    assert code == 3, err
    assert "trajectory_node" in err and "task_setpoint for step 200" in err, err
    assert "the plant went to its safe state (hold)" in err, err


DEAF_PLANT = """
import time
import numpy as np
import subtask
from subtask.node import parse_args, take_step
args = parse_args("a plant_node that hears no joint_torque from step 5 on and sends state 5 again")
with subtask.Participant(args.config, session=args.session, set=args.set) as p:
    run = p.run
    states, status, torques = p.writer("joint_state"), p.writer("plant_status"), p.reader("joint_torque")
    p.announce("plant_node")
    q, qd = run["q0"], np.zeros(run["q0"].shape)
    for k in range(6):
        send = lambda: states.write(k=k, t=k * run["dt"], q=q, qd=qd)
        send()
        if k < 5:
            take_step(torques, k, "controller_node", timeout=run["peer_timeout"], ask_again=send,
                      resend_period=run["resend_period"])
            status.write(k=k, t=k * run["dt"])
    give_up = time.monotonic() + 120
    while torques.matched > 0 and time.monotonic() < give_up:  # until the controller gives up
        send()
        until = time.monotonic() + run["resend_period"]
        while until > time.monotonic():
            torques.take(until - time.monotonic())  # every torque 5 is lost on the way, as it were
"""


def test_a_plant_that_hears_no_torque_is_named_by_the_controller(dds):
    """The plant sends state 5 again and again (the lockstep's repair) because torque 5 never
    reaches it: the controller answers every repeat and, after dds.peer_timeout without a newer
    state (3 s here), exits 1 saying so, rather than that the plant sent nothing."""
    code, _, err, node = run_with(["-c", DEAF_PLANT, "--config"], config(1), "controller_node,trajectory_node",
                                  {**dds, "dds.peer_timeout": 3}, "deaf")
    assert node.returncode == 0, said(node, err)
    assert code != 0, err
    said = re.search(r"plant_node sent joint_state 5 (\d+) times more and no newer one within 3\.0+ s: "
                     r"joint_torque 5 does not reach it", err)
    assert said and int(said.group(1)) >= 10, err


def test_participant_refuses_bad_input(dds):
    with subtask.Participant(config(1), session="bad", set=dds) as p:
        for make in (p.reader, p.writer, p.topic_name):  # bad input, and a name no mapping holds
            with pytest.raises(subtask.UnknownTopic, match="unknown topic 'joint_stat'") as raised:
                make("joint_stat")
            assert isinstance(raised.value, ValueError) and isinstance(raised.value, KeyError)
        with pytest.raises(ValueError, match="start handshake"):
            p.writer("announce")
        w = p.writer("task_setpoint")
        with pytest.raises(ValueError, match="task_setpoint has no field 'y'"):
            w.write(k=0, y=[1.0])
        with pytest.raises(ValueError, match=r"task_setpoint.k takes an int, got float"):
            w.write(k=0.5)
        with pytest.raises(ValueError, match="field 'x': a sequence of 7 exceeds its bound 6"):
            w.write(x=np.zeros(7))
        with pytest.raises(ValueError, match="unknown role 'planner'"):
            p.announce("planner")
        r = p.reader("joint_state")
        assert r.take(timeout=0.05) is None and r.matched == 0
        assert p.topic_name("joint_state") == dds["dds.prefix"] + "bad/joint_state"
        assert p.run["steps"] == 12000 and p.run["q0"].shape == (7,)
    with pytest.raises(RuntimeError, match="closed"):
        r.take(timeout=0.05)
    with pytest.raises(ValueError, match="dds.peer_timeout"):
        subtask.Participant(config(1), set={"dds.peer_timeout": -1})
    # A session is held to the config's rule, however it is given.
    for session in ("two words", "x" * 65, "a/b"):
        with pytest.raises(ValueError, match="session '.*' must be at most 64 letters, digits, '_' or '-'"):
            subtask.Participant(config(1), session=session, set=dds)


def test_participants_talk_in_both_directions(dds):
    """A Python writer and reader on one topic: the fields come back as written."""
    with subtask.Participant(config(1), session="pair", set=dds) as a, \
            subtask.Participant(config(1), session="pair", set=dds) as b:
        w, r = a.writer("controller_status"), b.reader("controller_status")
        assert w.wait_matched(1, 30) and r.wait_matched(1, 30)
        w.write(k=5, t=0.005, subtask="min_motion", e=[1e-4, 2e-4, 3e-4], damped=True, command_id=-2,
                manipulability=np.float64(0.25))
        got = r.take(timeout=30)
        assert got["k"] == 5 and got["subtask"] == "min_motion" and got["damped"] and got["command_id"] == -2
        assert np.array_equal(got["e"], [1e-4, 2e-4, 3e-4]) and got["eN_dot"].shape == (0,)
        assert got["manipulability"] == 0.25 and not got["fault"]
        assert w.wait_acknowledged(30)


PYTHON_PLANT = """
import numpy as np
import subtask
from subtask.node import parse_args, take_step
args = parse_args("a plant_node in Python: semi-implicit Euler on the model's own dynamics")
model = subtask.Model.from_config(args.config, args.set)
with subtask.Participant(args.config, session=args.session, set=args.set) as p:
    run = p.run
    states, status, torques = p.writer("joint_state"), p.writer("plant_status"), p.reader("joint_torque")
    p.announce("plant_node")
    q, qd, dt = run["q0"].copy(), np.zeros(model.dof), run["dt"]
    for k in range(run["steps"]):
        states.write(k=k, t=k * dt, q=q, qd=qd)
        resend = lambda: states.write(k=k, t=k * dt, q=q, qd=qd)
        take = lambda: take_step(torques, k, "controller_node", timeout=run["peer_timeout"], ask_again=resend,
                                 resend_period=run["resend_period"])["tau"]
        tau = take()
        if k == 50:  # as if torque 50 were lost: the controller answers the state sent again
            tau = take()
        qdd = np.linalg.solve(model.mass_matrix(q), tau - model.gravity(q) - model.coriolis(q, qd))
        qd = qd + dt * qdd
        q = q + dt * qd
        status.write(k=k, t=k * dt)
    states.write(k=run["steps"], t=run["steps"] * dt, q=q, qd=qd, last=True)
"""


def test_python_plant_node_takes_the_plant_role(dds):
    """Any role: a Python plant (the model's dynamics, Euler) runs the C++ controller and
    trajectory through the start handshake and a whole lockstep run. It ignores the first
    torque 50 (as if lost): the C++ controller answers the repeated state 50 again."""
    overrides = {**dds, "duration": 1.0}
    code, summary, err, node = run_with(["-c", PYTHON_PLANT, "--config"], config(3), "controller_node,trajectory_node",
                                        overrides, "plant")
    assert node.returncode == 0, said(node, err)
    assert code == 0, err
    assert summary["steps"] == 1000 and max(summary["max_abs_error_mm"]) < 0.5, summary["max_abs_error_mm"]


def test_a_python_driver_is_the_runs_plant_and_a_lost_arm_ends_the_run(dds, tmp_path):
    """examples/udp_arm/udp_arm_driver.py on subtask.run_plant_node as the plant of realtime
    runs of the example arm: one completes; in the other the device process is killed mid-run
    and the kit ends the run in its safe state, exit 3, naming the Python driver's arm."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {**os.environ, "SUBTASK_UDP_ARM_PORT": str(port)}
    driver = os.path.join(SOURCE, "examples", "udp_arm", "udp_arm_driver.py")
    cfg = config(2)
    realtime = {**dds, "mode": "realtime", "trajectory.duration": 15, "plant.command_timeout": 1}

    def device():
        return subprocess.Popen([os.path.join(BIN, "udp_arm_device"), "--config", cfg, "--port", str(port),
                                 "--lifetime", "300"], stderr=subprocess.DEVNULL)

    arm = device()
    try:
        run = subprocess.run([CLI, "run", cfg, "--plant", driver] + set_args({**realtime, "duration": 2}),
                             capture_output=True, text=True, env=env, timeout=DEADLINE)
    finally:
        arm.kill()
        arm.wait()
    assert run.returncode in (0, 3), run.stderr  # 3: a starved machine's limit, named
    assert json.loads(run.stdout)["steps"] > 0, run.stderr

    arm = device()
    run = subprocess.Popen([CLI, "run", cfg, "--plant", driver, "--out", str(tmp_path)] +
                           set_args({**realtime, "duration": 600}),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        recording = tmp_path / "run.mcap"
        deadline = time.monotonic() + DEADLINE
        while run.poll() is None and time.monotonic() < deadline and \
                not (recording.exists() and recording.stat().st_size > 300000):
            time.sleep(0.1)
        arm.kill()
        out, err = run.communicate(timeout=DEADLINE)
    finally:
        run.kill()
        arm.kill()
        arm.wait()
    assert run.returncode == 3, err
    assert "the udp arm (Python driver) began no cycle" in json.loads(out)["safety"]["reason"], err
