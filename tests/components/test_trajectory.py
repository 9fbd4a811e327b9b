"""Trajectory sources against ``pyharness.reference.trajectory`` and the
inverse kinematics of ``pyharness.reference.arm`` (eqs 2.4-2.5)."""

import numpy as np
import pytest

from pyharness.reference import arm as ra
from pyharness.reference.params import ARM_NOMINAL
from pyharness.reference.trajectory import PickAndPlace

from components_helpers import max_abs

PNP = "ArmTracking_Examples_PickAndPlaceReference"
CART = "ArmTracking_Examples_CartesianPathIK"
DEFAULTS = dict(offset=0.0, amplitude=10.0, startTime=0.0, holdTime=1.0, moveTime=1.5,
                blendTime=0.3)


@pytest.mark.parametrize("params", [
    DEFAULTS,
    # non-default timing and levels, incl. a negative amplitude and a late start,
    # so that every parameter is exercised
    dict(offset=-2.0, amplitude=-4.0, startTime=0.7, holdTime=0.4, moveTime=1.1, blendTime=0.5),
], ids=["defaults", "custom"])
def test_pick_and_place_matches_reference(sim, params):
    r = sim(PNP, ("y", "dy", "d2y", "d3y"),
            start_values={f"ref.{k}": v for k, v in params.items()})
    t = r["time"]
    ref = np.array([PickAndPlace(**params)(tk) for tk in t]).T
    # Both sides evaluate the same closed-form polynomial in double precision:
    # the only difference is round-off, amplified by 1/blendTime^k in the k-th
    # derivative (blendTime >= 0.3 s, jerk up to ~1e3 rad/s3): 1e-9 relative
    # to each signal's range.
    for k, name in enumerate(("y", "dy", "d2y", "d3y")):
        scale = max(max_abs(ref[k]), 1.0)
        assert max_abs(r[name] - ref[k]) < 1e-9 * scale, name
    # and the profile is really exercised: cruise speed dA/(T - Tb)
    p = PickAndPlace(**params)
    assert max_abs(r["dy"]) == pytest.approx(abs(p.cruise_velocity), rel=1e-9)


@pytest.fixture(scope="module")
def cart(sim):
    return sim(CART, ("x", "y", "q1", "q2", "x_err", "y_err", "qm1", "dqm1"))


def test_cartesian_path_round_trip(cart):
    # FK(IK(path)) - path: both are closed-form trigonometry, so only
    # round-off (1e-15 m on a 0.4 m arm); 1e-12 m leaves margin.
    assert max_abs(cart["x_err"]) < 1e-12
    assert max_abs(cart["y_err"]) < 1e-12
    # the path itself: straight line A (0.30, 0.10) -> B (0.15, 0.30) with the
    # pick-and-place timing law s(t) in [0, 1]
    t = cart["time"]
    s = np.array([PickAndPlace(0.0, 1.0, 0.0, 1.0, 1.5, 0.3)(tk)[0] for tk in t])
    assert max_abs(cart["x"] - (0.30 - 0.15 * s)) < 1e-12
    assert max_abs(cart["y"] - (0.10 + 0.20 * s)) < 1e-12
    # IK against the reference's eqs 2.4-2.5 (q2 >= 0 branch = 'down'): round-off only
    q1, q2 = ra.inverse_kinematics(cart["x"], cart["y"], ARM_NOMINAL, elbow="down")
    assert max_abs(cart["q1"] - q1) < 1e-10
    assert max_abs(cart["q2"] - q2) < 1e-10
    # motor reference = r1 q1 and its derivative from the Jacobian:
    # qd = J^-1 (xd, yd), with the path velocity from the timing law
    assert max_abs(cart["qm1"] - 90.0 * q1) < 1e-9
    sd = np.array([PickAndPlace(0.0, 1.0, 0.0, 1.0, 1.5, 0.3)(tk)[1] for tk in t])
    qd1 = np.array([np.linalg.solve(ra.jacobian([a, b], ARM_NOMINAL), [-0.15 * v, 0.20 * v])[0]
                    for a, b, v in zip(q1, q2, sd)])
    assert max_abs(cart["dqm1"] - 90.0 * qd1) < 1e-8 * max(max_abs(90 * qd1), 1.0)
    assert max_abs(qd1) > 0.1  # the joint actually moves
