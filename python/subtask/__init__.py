"""subtask: the general subtask controller for redundant arms, from Python.

Model (a URDF chain with its kinematics and dynamics), Controller (Eq. 9 with Eq. 14),
simulate() (a whole run in this process, as `subtask sim`), sweep() (a grid of them, as
`subtask sweep`, on threads or a Dask cluster), Recording (an MCAP recording as
numpy arrays) and Participant (DDS with the C++ nodes' QoS and start handshake, to take any
node's role), and the node kits: run_plant_node() around a driver's arm (docs/drivers.md),
run_controller_node() around a control law and run_trajectory_node() around a curve of your
own, come from the C++ core underneath. Arrays are numpy float64, expressed in the
arm's base frame B, SI units (m, rad, s, N m). Bad input raises ValueError with the core's
message; a run or DDS failure raises RuntimeError, and PeersNotFound (a RuntimeError) when
Participant.announce() finds no peers within dds.peer_timeout.
"""
from ._core import __version__
from ._core import (ConfigError, Controller, DdsError, DecodeError, Model, ModelError, Participant, PeersNotFound,
                    Reader, Recording, RecordingError, UnknownTopic, Writer, run_controller_node,
                    run_plant_node, run_trajectory_node, simulate, subtasks)
from ._sweep import sweep

__all__ = ["__version__", "ConfigError", "Controller", "DdsError", "DecodeError", "Model", "ModelError", "Participant",
           "PeersNotFound", "Reader", "Recording", "RecordingError", "UnknownTopic", "Writer",
           "run_controller_node", "run_plant_node", "run_trajectory_node", "simulate", "subtasks", "sweep"]
