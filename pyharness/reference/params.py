"""Parameter sets of the thesis, kept in one place for references and harness.

Naming follows Table 3.1: the *nominal* set is the one the thesis calls
"inaccurate" (it is the set used for the controller design, the computed
torque estimate and the feed-forward path); the *accurate* set is the "true"
plant of the structured-uncertainty study.

Notes
-----
Table 2.1 prints the link-2 inertia as 0.980 kg m^2, ten times the link-1
value, while Appendix C uses ``I = 0.0980`` for both links. The value 0.980
is taken as a slip; both links use 0.098 kg m^2 here. Table 3.1 gives no
inertias for the accurate arm, so the accurate set keeps 0.098 kg m^2.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

__all__ = [
    "MotorParams",
    "ArmParams",
    "MOTOR_NOMINAL",
    "MOTOR_ACCURATE",
    "ARM_NOMINAL",
    "ARM_ACCURATE",
    "GEAR_RATIOS",
    "DISTURBANCE",
    "GRAVITY",
    "PARAMETER_SETS",
]

GRAVITY = 9.81
"""Gravitational acceleration used by the thesis (Appendix C) [m/s^2]."""


@dataclass(frozen=True)
class MotorParams:
    """Permanent-magnet DC motor parameters (section 2.5, Table 3.1).

    Attributes
    ----------
    R : float
        Armature resistance [Ohm].
    L : float
        Armature inductance [H].
    Kb : float
        Back-EMF constant [V s/rad].
    Km : float
        Torque constant [N m/A].
    Jm : float
        Rotor inertia [kg m^2].
    Bm : float
        Rotor viscous damping [N m s/rad].
    """

    R: float
    L: float
    Kb: float
    Km: float
    Jm: float
    Bm: float

    def as_dict(self) -> dict:
        """Return the parameters as a plain ``dict`` (e.g. for ``design_pd(**p)``)."""
        return asdict(self)


@dataclass(frozen=True)
class ArmParams:
    """Two-link planar arm parameters (Tables 2.1 and 3.1).

    Attributes
    ----------
    a1, a2 : float
        Link lengths [m]; centres of mass at the link middles.
    m1, m2 : float
        Link masses [kg].
    I1, I2 : float
        Link inertia about the axis normal to the arm plane through the
        link's own centre of mass [kg m^2].
    g : float
        Gravitational acceleration, acting along the negative arm-plane
        y axis (potential energy ``m g y``, eqs. 2.19, 2.25) [m/s^2].
    """

    a1: float
    a2: float
    m1: float
    m2: float
    I1: float
    I2: float
    g: float = GRAVITY

    def as_dict(self) -> dict:
        """Return the parameters as a plain ``dict``."""
        return asdict(self)


MOTOR_NOMINAL = MotorParams(R=3.5, L=1.3e-3, Kb=0.047, Km=0.047, Jm=3.3e-6, Bm=1e-4)
MOTOR_ACCURATE = MotorParams(R=4.0, L=2.4e-3, Kb=0.053, Km=0.053, Jm=4.2e-6, Bm=1e-3)
ARM_NOMINAL = ArmParams(a1=0.25, a2=0.15, m1=1.95, m2=0.93, I1=0.098, I2=0.098)
ARM_ACCURATE = ArmParams(a1=0.35, a2=0.30, m1=2.3, m2=1.2, I1=0.098, I2=0.098)

GEAR_RATIOS = (90.0, 220.0)
"""Gear reductions ``(r1, r2)`` of shoulder and elbow (section 2.6)."""

DISTURBANCE = {"start_time": 5.0, "tau": (2.5, 2.0)}
"""Unstructured-uncertainty joint disturbance of section 3.2 [s], [N m]."""

PARAMETER_SETS = {
    "motor": {"nominal": MOTOR_NOMINAL, "inaccurate": MOTOR_NOMINAL,
              "accurate": MOTOR_ACCURATE},
    "arm": {"nominal": ARM_NOMINAL, "inaccurate": ARM_NOMINAL,
            "accurate": ARM_ACCURATE},
}
"""Lookup ``PARAMETER_SETS[kind][name]`` with the thesis's names as aliases."""
