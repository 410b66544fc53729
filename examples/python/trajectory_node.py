#!/usr/bin/python3
"""A trajectory_node written in Python: a figure eight in the vertical plane through the start
position, one loop over the run, with zero velocity and acceleration at both ends.

    subtask run configs/paper_sim1.json --local plant_node,controller_node --session fig8 &
    PYTHONPATH=build/python /usr/bin/python3 examples/python/trajectory_node.py configs/paper_sim1.json \
        --session fig8 --set dds.recorders=1      # the launcher's collector counts as a recorder

It keeps task_setpoint up to WINDOW steps ahead of the newest joint_state, as the C++ node does,
and stops after the final state (joint_state.last).
"""
import math

import numpy as np

import subtask
from subtask.node import PeerError, parse_args, run

WINDOW = 64        # steps written ahead; below the step topics' 1024-sample history
WIDTH = 0.05       # half the eight's width, along y_B [m]
HEIGHT = 0.03      # half its height, along z_B [m]


def figure_eight(p0, t, duration):
    """x_d [m], xd_d [m/s], xdd_d [m/s^2] in B at time t [s]: y = W sin(phi), z = H sin(2 phi) / 2,
    with phi = 2 pi s(t / duration) and s the quintic 10 u^3 - 15 u^4 + 6 u^5 (rest to rest)."""
    u = min(max(t / duration, 0.0), 1.0)
    s, ds, dds = 10 * u**3 - 15 * u**4 + 6 * u**5, 30 * u**2 - 60 * u**3 + 30 * u**4, 60 * u - 180 * u**2 + 120 * u**3
    phi, dphi, ddphi = 2 * math.pi * s, 2 * math.pi * ds / duration, 2 * math.pi * dds / duration**2
    y, yd = WIDTH * math.sin(phi), WIDTH * math.cos(phi) * dphi
    ydd = -WIDTH * math.sin(phi) * dphi**2 + WIDTH * math.cos(phi) * ddphi
    z, zd = HEIGHT / 2 * math.sin(2 * phi), HEIGHT * math.cos(2 * phi) * dphi
    zdd = -2 * HEIGHT * math.sin(2 * phi) * dphi**2 + HEIGHT * math.cos(2 * phi) * ddphi
    return p0 + np.array([0.0, y, z]), np.array([0.0, yd, zd]), np.array([0.0, ydd, zdd])


def main():
    args = parse_args("A trajectory_node in Python: a figure eight in a vertical plane.")
    model = subtask.Model.from_config(args.config, args.set)
    with subtask.Participant(args.config, session=args.session, set=args.set, name="trajectory_node.py") as p:
        run = p.run
        p0 = model.ee_position(run["q0"])
        states = p.reader("joint_state")
        setpoints = p.writer("task_setpoint")
        p.announce("trajectory_node")
        written = 0

        def write_until(end):
            nonlocal written
            for k in range(written, min(end, run["steps"])):
                t = k * run["dt"]
                x, xd, xdd = figure_eight(p0, t, run["duration"])
                setpoints.write(k=k, t=t, x=x, xd=xd, xdd=xdd)
            written = max(written, min(end, run["steps"]))

        write_until(WINDOW)
        while True:
            state = states.take()
            if state is None:
                raise PeerError(f"plant_node sent no joint_state within {run['peer_timeout']} s")
            if state["last"]:
                break
            if written <= state["k"] + WINDOW // 2:
                write_until(state["k"] + WINDOW)


if __name__ == "__main__":
    run(main, "trajectory_node.py")
