#!/usr/bin/python3
"""A controller_node written in Python over the C++ controller (subtask.Controller): for every
joint_state it takes the task_setpoint of the same step and answers with joint_torque and
controller_status, in lockstep. The same C++ update runs underneath, so a run gives the same
state stream (state_sha256) as with the C++ controller_node.

    subtask run configs/paper_sim1.json --local plant_node,trajectory_node --session py &
    PYTHONPATH=build/python /usr/bin/python3 examples/python/controller_node.py configs/paper_sim1.json \\
        --session py --set dds.recorders=1

It does not take run-time commands (controller_command); the C++ node does.
"""
import time

import numpy as np

import subtask
from subtask.node import PeerError, parse_args, run, take_step


def main():
    args = parse_args("A controller_node in Python over the C++ controller.")
    model, controller = subtask.Controller.from_config(args.config, args.set)
    with subtask.Participant(args.config, session=args.session, set=args.set, name="controller_node.py") as p:
        states = p.reader("joint_state")
        setpoints = p.reader("task_setpoint")
        torques = p.writer("joint_torque")
        status = p.writer("controller_status")
        p.announce("controller_node")
        zero = np.zeros(model.dof)
        answered = {}  # the torque sent for the last state: a repeated state gets it again

        def answer_again(old):
            if old["k"] == answered.get("k"):
                torques.write(**answered)

        for k in range(p.run["steps"] + 1):
            state = take_step(states, k, "plant_node", on_older=answer_again)
            if state["last"]:
                return
            sp = take_step(setpoints, k, "trajectory_node")
            start = time.perf_counter()
            try:
                tau, s = controller.update(state["q"], state["qd"], sp["x"], sp["xd"], sp["xdd"],
                                           sp["orientation"] if controller.task == "pose" else None)
            except ValueError as e:  # a state or setpoint that is not finite: zero torque, then stop
                answered = dict(k=k, t=state["t"], tau=zero)
                torques.write(**answered)
                status.write(k=k, t=state["t"], subtask=controller.subtask, fault=True)
                raise PeerError(f"step {k}: {e}")
            compute_us = 1e6 * (time.perf_counter() - start)
            answered = dict(k=k, t=state["t"], tau=tau)
            torques.write(**answered)
            status.write(k=k, t=state["t"], subtask=controller.subtask, e=s["e"], ed=s["ed"], eN_dot=s["eN_dot"],
                         manipulability=s["manipulability"], sigma_min=s["sigma_min"], damped=s["damped"],
                         compute_us=compute_us)
        raise PeerError("plant_node sent more states than the run has steps")


if __name__ == "__main__":
    run(main, "controller_node.py")
