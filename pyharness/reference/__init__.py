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

from . import arm, closed_loop, motor, params, trajectory
from .params import (ARM_ACCURATE, ARM_NOMINAL, DISTURBANCE, GEAR_RATIOS, GRAVITY,
                     MOTOR_ACCURATE, MOTOR_NOMINAL, PARAMETER_SETS, ArmParams,
                     MotorParams)
from .trajectory import PickAndPlace, phase_masks, pick_and_place

__all__ = [
    "arm", "closed_loop", "motor", "params", "trajectory",
    "ArmParams", "MotorParams", "ARM_NOMINAL", "ARM_ACCURATE", "MOTOR_NOMINAL",
    "MOTOR_ACCURATE", "GEAR_RATIOS", "DISTURBANCE", "GRAVITY", "PARAMETER_SETS",
    "PickAndPlace", "phase_masks", "pick_and_place",
]
