"""Independent NumPy/SciPy reference models written from the thesis equations.

Submodules
----------
params
    Thesis parameter sets (nominal = "inaccurate", accurate).
motor
    DC motor ODE, steady states and transfer-function step responses.
arm
    2-DOF arm kinematics and dynamics (eqs. 2.4-2.5, 2.28-2.29).
trajectory
    Pick-and-place reference and its phase masks.
closed_loop
    PD / computed-torque / feed-forward closed loops as scipy ODEs.
"""


from importlib import import_module

from . import params
from .params import (ARM_ACCURATE, ARM_NOMINAL, DISTURBANCE, GEAR_RATIOS, GRAVITY,
                     MOTOR_ACCURATE, MOTOR_NOMINAL, PARAMETER_SETS, ArmParams,
                     MotorParams)

# numpy and scipy load with the submodules that need them, on first use, so that the
# parameter sets (read by every scenario file) come without them
_SUBMODULES = ("arm", "closed_loop", "motor", "trajectory")
_FROM_TRAJECTORY = ("PickAndPlace", "phase_masks", "pick_and_place")


def __getattr__(name):
    if name in _SUBMODULES:
        return import_module(f".{name}", __name__)
    if name in _FROM_TRAJECTORY:
        return getattr(import_module(".trajectory", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = [
    "arm", "closed_loop", "motor", "params", "trajectory",
    "ArmParams", "MotorParams", "ARM_NOMINAL", "ARM_ACCURATE", "MOTOR_NOMINAL",
    "MOTOR_ACCURATE", "GEAR_RATIOS", "DISTURBANCE", "GRAVITY", "PARAMETER_SETS",
    "PickAndPlace", "phase_masks", "pick_and_place",
]
