"""Root-locus PD design (Appendix B) against the thesis and python-control."""

import math

import numpy as np
import pytest

from pyharness.design import PDDesign, design_pd, motor_transfer_function

try:
    import control
except ImportError:                      # only the python-control cross-checks need it
    control = None
needs_control = pytest.mark.skipif(control is None, reason="python-control not installed")

NOMINAL = dict(R=3.5, L=1.3e-3, Kb=0.047, Km=0.047, Jm=3.3e-6, Bm=1e-4)


@pytest.fixture(scope="module")
def thesis_design():
    # The thesis rounds zeta to 0.95 (eq. B.7) before computing S_D.
    return design_pd(**NOMINAL, damping_ratio=0.95)


def _loop(d: PDDesign):
    """python-control open loop K (s + a) L(s) built from the same num/den."""
    plant = control.tf(d.num, d.den)
    return d.K * control.tf([1.0, d.zero], [1.0]) * plant


def test_transfer_function_matches_eq_3_2():
    num, den = motor_transfer_function(**NOMINAL)
    # Eq. (3.2) prints the exact products of the parameters, so only
    # floating-point round-off (1e-12 relative) is allowed.
    np.testing.assert_allclose(num, [0.047], rtol=1e-12)
    np.testing.assert_allclose(den, [429e-11, 1168e-8, 0.002559, 0.0], rtol=1e-12)


def test_design_point_matches_eq_b9(thesis_design):
    d = thesis_design
    # S_D = -200 + j65.74 is printed with two decimals: allow 0.005.
    assert abs(d.design_point - complex(-200.0, 65.74)) < 5e-3
    assert d.natural_frequency == pytest.approx(210.53, abs=5e-3)   # eq. (B.8)
    assert d.damping_ratio == 0.95


def test_thesis_gains(thesis_design):
    d = thesis_design
    # a = 273.14 in the thesis; it follows from the rounded S_D, we get
    # 273.153 (5e-5 relative), so 1e-4 relative.
    assert d.zero == pytest.approx(273.14, rel=1e-4)
    # K = 0.0345 was read from the MATLAB root locus; the magnitude condition
    # gives 0.034399 (0.29 % lower) and Kp = K a = 9.396 versus the thesis's
    # 0.0345 * 273.14 = 9.42 (0.26 %). Tolerance 0.5 % covers that rounding
    # but not a wrong formula (e.g. exact zeta moves Kp by +0.75 %).
    assert d.Kd == pytest.approx(0.0345, rel=5e-3)
    assert d.K == d.Kd
    assert d.Kp == pytest.approx(9.42, rel=5e-3)
    assert d.Kp == pytest.approx(d.K * d.zero, rel=1e-14)
    # Our own values, tight, to catch regressions.
    assert d.zero == pytest.approx(273.1535, abs=1e-3)
    assert d.Kd == pytest.approx(0.0343987, rel=1e-5)
    assert d.Kp == pytest.approx(9.39612, rel=1e-5)


def test_open_loop_poles_with_sign_slip(thesis_design):
    # The thesis prints s3 = +2.4823e3; the real pole is negative.
    p = thesis_design.open_loop_poles
    assert abs(p[0]) < 1e-9
    assert p[1].real == pytest.approx(-240.3, rel=1e-4)
    assert p[2].real == pytest.approx(-2482.3, rel=1e-4)
    assert np.all(np.abs(p.imag) < 1e-9)


def test_closed_loop_poles(thesis_design):
    d = thesis_design
    cl = d.closed_loop_poles
    # The dominant pair is the design point by construction (root-finding
    # round-off only) and matches the printed S_D to its two decimals.
    assert cl[0] == pytest.approx(d.design_point, abs=1e-6)
    assert cl[1] == pytest.approx(np.conj(d.design_point), abs=1e-6)
    assert abs(cl[0] - complex(-200.0, 65.74)) < 5e-3
    assert cl[2].real == pytest.approx(-2322.61, abs=1e-2)
    # Independent check: roots of den + K (s + a) num.
    char = np.polyadd(d.den, d.K * np.polymul([1.0, d.zero], d.num))
    np.testing.assert_allclose(np.sort_complex(np.roots(char)), np.sort_complex(cl),
                               rtol=1e-9)


def test_root_locus_conditions(thesis_design):
    d = thesis_design
    s = d.design_point
    Ls = np.polyval(d.num, s) / np.polyval(d.den, s)
    # 1 + K (s + a) L(s) = 0 at S_D (angle and magnitude conditions, B.2);
    # the residual is pure round-off.
    assert abs(1.0 + d.K * (s + d.zero) * Ls) < 1e-10


@needs_control
def test_python_control_closed_loop(thesis_design):
    d = thesis_design
    T = control.feedback(_loop(d), 1)
    poles = np.sort_complex(control.poles(T))
    np.testing.assert_allclose(poles, np.sort_complex(d.closed_loop_poles), rtol=1e-6)


@needs_control
def test_python_control_root_locus_passes_design_point(thesis_design):
    d = thesis_design
    base = control.tf([1.0, d.zero], [1.0]) * control.tf(d.num, d.den)
    rl = control.root_locus_map(base, gains=[d.K])
    loci = np.asarray(rl.loci).ravel()
    assert np.min(np.abs(loci - d.design_point)) < 1e-6


@needs_control
def test_python_control_step_info(thesis_design):
    d = thesis_design
    T = control.feedback(_loop(d), 1)
    t = np.linspace(0.0, 0.1, 20001)
    info = control.step_info(T, T=t, SettlingTimeThreshold=0.02)
    # Section 3.1: ts ~ 20 ms. The dominant pair gives exactly 4/200 s only
    # asymptotically; the zero and the third pole shift it to 19.3 ms, so
    # +/- 2 ms.
    assert 0.018 < info["SettlingTime"] < 0.022
    # "no overshoot": the zero causes 0.019 %; a 0.1 % bound (step_info
    # reports percent) rejects underdamped designs.
    assert info["Overshoot"] < 0.1
    assert info["SteadyStateValue"] == pytest.approx(1.0, abs=1e-9)   # type-1 loop


def test_exact_damping_ratio_default():
    d = design_pd(**NOMINAL)
    lnpo = math.log(1e-4)
    assert d.damping_ratio == pytest.approx(-lnpo / math.sqrt(math.pi ** 2 + lnpo ** 2),
                                            rel=1e-14)
    # Overshoot formula (B.4) recovers the requirement.
    z = d.damping_ratio
    assert math.exp(-math.pi * z / math.sqrt(1 - z * z)) == pytest.approx(1e-4, rel=1e-10)
    assert d.damping_ratio * d.natural_frequency == pytest.approx(200.0, rel=1e-14)
    assert d.design_point.imag == pytest.approx(68.2188, abs=1e-3)
    assert d.zero == pytest.approx(274.960, abs=1e-2)
    assert d.Kp == pytest.approx(9.4666, abs=1e-3)


def test_settling_time_scales_design_point():
    d = design_pd(**NOMINAL, settling_time=0.01, damping_ratio=0.95)
    assert d.design_point.real == pytest.approx(-400.0, rel=1e-14)
    assert d.closed_loop_poles[0] == pytest.approx(d.design_point, abs=1e-6)
    # Relative degree 2: the sum of the closed-loop poles equals the sum of
    # the open-loop poles for every K (round-off only).
    assert d.closed_loop_poles.sum().real == pytest.approx(d.open_loop_poles.sum().real,
                                                           rel=1e-10)


@pytest.mark.parametrize("name", ["R", "L", "Kb", "Km", "Jm", "Bm"])
@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_motor_parameter(name, bad):
    kw = dict(NOMINAL, **{name: bad})
    with pytest.raises(ValueError, match=rf"^{name} must be"):
        design_pd(**kw)
    with pytest.raises(ValueError, match=rf"^{name} must be"):
        motor_transfer_function(**kw)


@pytest.mark.parametrize("bad", [0.0, 1.0, -0.1, 1.5, float("nan")])
def test_bad_overshoot(bad):
    with pytest.raises(ValueError, match="overshoot"):
        design_pd(**NOMINAL, overshoot=bad)


@pytest.mark.parametrize("bad", [0.0, 1.0, -0.5, 2.0])
def test_bad_damping_ratio(bad):
    with pytest.raises(ValueError, match="damping_ratio"):
        design_pd(**NOMINAL, damping_ratio=bad)


@pytest.mark.parametrize("bad", [0.0, -0.02])
def test_bad_settling_time(bad):
    with pytest.raises(ValueError, match="settling_time"):
        design_pd(**NOMINAL, settling_time=bad)


def test_unreachable_design_point():
    # For ts = 40 ms the poles alone already contribute more than -180 deg at
    # S_D = -100 + j32.9 (a lag would be needed); no real zero can fix that.
    with pytest.raises(ValueError, match="zero"):
        design_pd(**NOMINAL, settling_time=0.04, damping_ratio=0.95)


def test_result_is_frozen(thesis_design):
    with pytest.raises(AttributeError):
        thesis_design.Kp = 1.0
