"""Specification section 8.3.7: assert(condition, message, level). With level error (the
default) a false condition aborts the evaluation and, if the simulation stops, the message
says why; with level warning the message is reported and the simulation goes on. The
reference is the closed-form time at which the condition becomes false."""
import re

import fmpy
import numpy as np
import pytest

from conformance_helpers import BOTH, simulate

MO = "Asserts.mo"


def run_failing(path, fmi_type, stop=1.0):
    """Simulate and return (exception text, log lines)."""
    log = []

    def logger(*args):
        log.append(args[-1].decode() if isinstance(args[-1], bytes) else str(args[-1]))
    with pytest.raises(Exception) as info:
        fmpy.simulate_fmu(path, stop_time=stop, output_interval=0.01, fmi_type=fmi_type,
                          logger=logger, relative_tolerance=1e-8
                          if fmi_type == "ModelExchange" else None)
    return str(info.value), log


@BOTH
@pytest.mark.parametrize("cls, message, t_fail", [
    ("ErrorInEquation", "x exceeded its limit", 0.5),
    ("InAlgorithm", "x too large in the algorithm", 0.5),
    ("InFunction", "checkedSqrt of a negative number", 0.5),
    ("InWhen", "too many ticks", 0.3),
])
def test_error_level_stops_with_the_message(cfmu, fmi_type, cls, message, t_fail):
    text, log = run_failing(cfmu(MO, f"Asserts.{cls}"), fmi_type)
    joined = " ".join(log)
    assert message in joined, joined
    assert "assert failed" in joined
    # the message carries the time of the failed evaluation: at the crossing, or within
    # the last step before it that the solver tried
    times = [float(t) for t in re.findall(r"t = ([0-9.e+-]+): assert failed", joined)]
    assert times and min(times) == pytest.approx(t_fail, abs=0.02), joined


@BOTH
def test_holding_assert_changes_nothing(cfmu, fmi_type):
    r = simulate(cfmu(MO, "Asserts.HoldsEverywhere"), ["x"], stop=1.0, dt=0.1,
                 fmi_type=fmi_type)
    np.testing.assert_allclose(r["x"], r["time"], atol=1e-12)


@BOTH
def test_warning_level_goes_on(cfmu, fmi_type):
    log = []
    r = fmpy.simulate_fmu(cfmu(MO, "Asserts.Warning"), stop_time=1.0, output_interval=0.1,
                          fmi_type=fmi_type, output=["x"],
                          logger=lambda *a: log.append(a[-1].decode() if isinstance(a[-1], bytes)
                                                       else str(a[-1])))
    assert r["time"][-1] == pytest.approx(1.0)
    np.testing.assert_allclose(r["x"], r["time"], atol=1e-9)
    warned = [w for w in log if "x above the accurate range" in w]
    assert len(warned) == 1, log                   # reported once, not at every evaluation


@BOTH
def test_initial_assert(cfmu, fmi_type):
    text, log = run_failing(cfmu(MO, "Asserts.Initial"), fmi_type)
    assert "p must be positive" in " ".join(log) + text
