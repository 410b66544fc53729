#!/usr/bin/python3
"""A trajectory_node written in Python: a figure eight in the vertical plane through the start
position, one loop over the run, with zero velocity and acceleration at both ends.

    subtask run configs/paper_sim1.json --local plant_node,controller_node --session fig8 &
    PYTHONPATH=build/python /usr/bin/python3 examples/python/trajectory_node.py --config configs/paper_sim1.json \\
        --set dds.session=fig8 --set dds.recorders=1   # the launcher's collector counts as a recorder

The curve is the only thing written here: the trajectory node kit (subtask.run_trajectory_node)
keeps task_setpoint a window ahead of the plant as the C++ node does, with its QoS, handshake
and shutdown, and stops after the final state.
"""
import math
import sys

import numpy as np

import subtask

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


def make_setpoint(run):
    """The figure eight through the run's start position (the end effector at q0)."""
    if run["task"] != "position":
        raise ValueError("the figure eight is a position task; this run's task is " + run["task"])
    p0 = run["model"].ee_position(run["q0"])
    return lambda k, t: figure_eight(p0, t, run["duration"])


if __name__ == "__main__":
    sys.exit(subtask.run_trajectory_node(sys.argv, make_setpoint))
