#!/usr/bin/python3
"""A controller_node written in Python on the controller node kit: the law is the config's C++
controller (subtask.Controller), called from Python for every step, so a run gives the same
state stream (state_sha256) as with the C++ controller_node.

    subtask run configs/paper_sim1.json --local plant_node,trajectory_node --session py &
    PYTHONPATH=build/python /usr/bin/python3 examples/python/controller_node.py --config configs/paper_sim1.json \\
        --session py --set dds.recorders=1

The law is the only thing written here: the kit (subtask.run_controller_node) pairs each
joint_state with the task_setpoint of its step, repairs the lockstep's lost samples, holds the
arm when realtime set points stop, names a silent peer, and hands controller_commands to
command() below.
"""
import sys

import subtask


class Law:
    """tau for a state and set point, through the config's controller; run-time commands switch
    its subtask and gains."""

    def __init__(self, run):
        self.controller = run["controller"]
        self.pose = run["task"] == "pose"

    def __call__(self, state, sp):
        return self.controller.update(state["q"], state["qd"], sp["x"], sp["xd"], sp["xdd"],
                                      sp["orientation"] if self.pose else None)

    def command(self, subtask_name, kp, kv):
        """A controller_command: "" and negative gains leave a part unchanged. The subtask first:
        an unknown name raises, which refuses the command before anything changed; the kit has
        held the gains to the config's ranges."""
        if subtask_name:
            self.controller.set_subtask(subtask_name)
        if kp >= 0:
            self.controller.set_gain("kp", kp)
        if kv >= 0:
            self.controller.set_gain("kv", kv)

if __name__ == "__main__":
    sys.exit(subtask.run_controller_node(sys.argv, Law))
