"""Issue 11 point 6: the switched reference of the FEL and OTC scenarios (PartialArmLearning).

Reference: the NumPy pick-and-place of ``pyharness.reference.trajectory`` (written from the
formula, not from the Modelica function) for each pattern, and the same FMU's run with the
default switch time (never) for everything before the switch.
"""

import fmpy
import numpy as np
import pytest

from pyharness.reference.trajectory import PickAndPlace

OUT = ["qm1_ref", "qm2_ref", "qm1", "qm2", "v1", "v2", "u_pd1", "nn_y1"]
FIRST = PickAndPlace(offset=0, amplitude=10, startTime=0, holdTime=1, moveTime=1.5, blendTime=0.3)


@pytest.mark.parametrize("key", ["fel_online", "otc_online"])
def test_switched_reference_equals_unswitched_before_the_switch(neural_fmus, key):
    """Switch at t = 5 s (one period of the first pattern): before it, every output equals the run
    with the default switch time (never) to 1e-12 (the same arithmetic: the second pattern only
    enters after the switch); the reference is the first pattern there and the second pattern
    (amplitude 14, hold 0.8 s, move 1.2 s, started at 5 s) after, to 1e-12 rad against NumPy;
    and the runs differ after the switch (the override reaches the model)."""
    fmu = str(neural_fmus[key])
    kw = dict(stop_time=7.0, output_interval=1e-3, output=OUT)
    plain = fmpy.simulate_fmu(fmu, **kw)
    switched = fmpy.simulate_fmu(fmu, start_values={"ref_switchTime": 5.0}, **kw)
    t = plain["time"]
    np.testing.assert_array_equal(switched["time"], t)
    before, after = t < 5.0 - 1e-9, t >= 5.0
    for name in OUT:
        np.testing.assert_allclose(switched[name][before], plain[name][before], rtol=0,
                                   atol=1e-12 * max(1.0, np.abs(plain[name]).max()))
    np.testing.assert_allclose(plain["qm1_ref"], FIRST(t)[0], rtol=0, atol=1e-12)
    second = PickAndPlace(offset=0, amplitude=14, startTime=5.0, holdTime=0.8, moveTime=1.2,
                          blendTime=0.3)
    np.testing.assert_allclose(switched["qm1_ref"][after], second(t[after])[0], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(switched["qm2_ref"], switched["qm1_ref"])
    assert np.abs(switched["qm1_ref"][after] - plain["qm1_ref"][after]).max() > 1.0
