"""subtask: the general subtask controller for redundant arms, from Python.

Model (a URDF chain with its kinematics and dynamics), Controller (Eq. 9 with Eq. 14) and
subtasks() come from the C++ core underneath; arrays are numpy float64, expressed in the
arm's base frame B, SI units (m, rad, s, N m). Bad input raises ValueError with the core's
message.
"""
from ._core import Controller, Model, ModelError, subtasks

__all__ = ["Controller", "Model", "ModelError", "subtasks"]
