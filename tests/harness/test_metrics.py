"""Tracking metrics on synthetic signals with known answers."""
import math

import numpy as np
import pytest

from pyharness import metrics as mx
from pyharness.reference.trajectory import PickAndPlace, phase_masks

PARAMS = {"ref_offset": 0.0, "ref_amplitude": 10.0, "ref_startTime": 0.0,
          "ref_holdTime": 1.0, "ref_moveTime": 1.5, "ref_blendTime": 0.3}
REF = mx.trajectory_from_parameters(PARAMS)
T = np.arange(0.0, 10.0 + 5e-4, 1e-3)


def synthetic_error(t, hold_err, move_err, transient=0.5, tau=0.02):
    """Error constant per phase kind, plus a decaying transient after each phase change."""
    masks = phase_masks(t, REF)
    e = np.where(masks["hold"], hold_err, move_err).astype(float)
    seg = masks["segment"]
    starts = np.r_[0, np.flatnonzero(np.diff(seg)) + 1]
    since = np.empty_like(t)
    for a, b in zip(starts, np.r_[starts[1:], len(t)]):
        since[a:b] = t[a:b] - t[a]
    return e + transient * np.exp(-since / tau)


def test_trajectory_from_parameters_needs_every_ref_parameter():
    with pytest.raises(KeyError, match="ref_blendTime"):
        mx.trajectory_from_parameters({k: v for k, v in PARAMS.items() if k != "ref_blendTime"})
    assert REF == PickAndPlace(0.0, 10.0, 0.0, 1.0, 1.5, 0.3)


def test_phases_follow_the_reference():
    ph = mx.phases(T, REF)
    kinds = [(p.kind, p.start, p.end) for p, _ in ph]
    assert kinds[:4] == [("hold", 0.0, 1.0), ("move", 1.0, 2.5), ("hold", 2.5, 3.5),
                         ("move", 3.5, 5.0)]
    # 8 complete phases; the sample at t = 10 s opens a ninth, cut off by the record's end
    assert [p.complete for p, _ in ph] == [True] * 8 + [False]
    hold, move = ph[0][0], ph[1][0]
    assert hold.window == (0.5, 1.0)
    assert move.window == pytest.approx((1.75, 2.2))   # last half of the 1.3-2.2 s cruise


def test_steady_state_errors_ignore_the_transients():
    e = synthetic_error(T, hold_err=0.04, move_err=0.03)
    ss_h, ss_m, hp, mp = mx.steady_state_errors(T, e, REF)
    assert ss_h == pytest.approx(0.04, abs=1e-6)
    assert ss_m == pytest.approx(0.03, abs=1e-6)
    assert len(hp) == 4 and len(mp) == 4
    # over the whole phase the transient would show: the window matters
    ss_full = mx.steady_state_errors(T, e, REF, fraction=1.0)[0]
    assert ss_full > 0.04 + 0.01


def test_sign_of_the_error_does_not_matter():
    e = synthetic_error(T, 0.04, 0.03)
    assert mx.steady_state_errors(T, -e, REF)[:2] == mx.steady_state_errors(T, e, REF)[:2]


def test_truncated_phase_is_not_used():
    t = T[T <= 6.0]          # the hold from 5 to 6 s ends within the record
    ph = mx.phases(t, REF)
    assert (ph[-2][0].kind, ph[-2][0].end, ph[-2][0].complete) == ("hold", 6.0, True)
    t2 = T[T < 5.8]          # now it is cut off: not used even with a huge error in it
    assert mx.phases(t2, REF)[-1][0].complete is False
    e = np.where(t2 > 5.0, 9.0, synthetic_error(t2, 0.04, 0.03))
    ss_h, _, hp, _ = mx.steady_state_errors(t2, e, REF)
    assert ss_h == pytest.approx(0.04, abs=1e-6)
    assert [p["start"] for p in hp] == [0.0, 2.5]


def test_rms_of_known_signals():
    assert mx.rms_error(T, np.full_like(T, 0.2)) == pytest.approx(0.2)
    s = np.sin(2 * np.pi * T)
    assert mx.rms_error(T, s) == pytest.approx(1 / math.sqrt(2), rel=1e-4)


def test_peak_and_recovery_after_a_disturbance():
    td, a, tau, band = 5.0, 0.3, 0.1, 0.01
    e = np.where(T >= td, a * np.exp(-(T - td) / tau), 0.0)
    assert mx.peak_after(T, e, td) == pytest.approx(a)
    assert mx.recovery_time(T, e, td, band) == pytest.approx(tau * math.log(a / band), abs=2e-3)
    # never leaves the band -> 0; still outside at the end -> None
    assert mx.recovery_time(T, 0.001 * np.ones_like(T), td, band) == 0.0
    assert mx.recovery_time(T, np.where(T >= td, 0.5, 0.0), td, band) is None
    assert mx.peak_after(T, e, 20.0) is None
    with pytest.raises(ValueError):
        mx.recovery_time(T, e, td, 0.0)


def test_tracking_metrics_per_motor():
    y = REF(T)[0]
    e1 = synthetic_error(T, 0.5, 0.4)
    d = np.where(T >= 5.0, 0.3 * np.exp(-(T - 5.0) / 0.1), 0.0)
    e2 = synthetic_error(T, 0.005, 0.001, transient=0.0) + d
    params = dict(PARAMS, dist_tau1=2.5, dist_tau2=2.0, dist_startTime=5.0)
    m = mx.tracking_metrics(T, {"qm1_ref": y, "qm1": y - e1, "qm2_ref": y, "qm2": y - e2},
                            params, band=0.05)
    assert m.disturbance_start == 5.0
    assert m.motors["qm1"].ss_hold == pytest.approx(0.5, abs=1e-6)
    assert m.motors["qm1"].ss_move == pytest.approx(0.4, abs=1e-6)
    assert m.motors["qm2"].peak_after_disturbance == pytest.approx(0.305, abs=1e-9)
    rec = m.motors["qm2"].recovery_time
    assert rec == pytest.approx(0.1 * math.log(0.3 / 0.045), abs=0.01)
    assert m.motors["qm1"].recovery_time is None      # 0.5 rad hold error stays outside
    d_ = m.as_dict()
    assert set(d_["motors"]) == {"qm1", "qm2"} and d_["motors"]["qm1"]["band"] == 0.05


def test_no_disturbance_gives_no_peak():
    y = REF(T)[0]
    m = mx.tracking_metrics(T, {"qm1_ref": y, "qm1": y}, dict(PARAMS, dist_tau1=0.0,
                                                              dist_startTime=5.0))
    assert m.disturbance_start is None
    assert m.motors["qm1"].peak_after_disturbance is None
    assert m.motors["qm1"].ss_hold == 0.0
    assert m.motors["qm1"].band == pytest.approx(0.2)   # 2 % of the 10 rad amplitude


def test_up_and_down_moves_are_reported_apart():
    # a PD arm lags by +0.105 rad on the way up and -0.026 rad on the way down: the mean of
    # the two (0.0655) hides the gravity offset, the per-direction figures show it
    y = REF(T)[0]
    err = np.zeros_like(T)
    ups = downs = 0
    for ph, mask in mx.phases(T, REF):
        if ph.kind == "move":
            err[mask] = 0.105 if ph.direction == "up" else -0.026
            ups += ph.complete and ph.direction == "up"
            downs += ph.complete and ph.direction == "down"
    assert (ups, downs) == (2, 2)  # 0-10 s: up at 1 s and 6 s, down at 3.5 s and 8.5 s
    m = mx.tracking_metrics(T, {"qm1_ref": y, "qm1": y - err}, PARAMS).motors["qm1"]
    assert m.ss_move_up == pytest.approx(0.105, abs=1e-12)
    assert m.ss_move_down == pytest.approx(0.026, abs=1e-12)
    assert m.ss_move == pytest.approx((0.105 + 0.026) / 2, abs=1e-12)
    signs = {p["direction"]: np.sign(p["signed_error"]) for p in m.move_phases}
    assert signs == {"up": 1.0, "down": -1.0}
    d = m.as_dict()
    assert d["ss_move_up"] == m.ss_move_up and d["ss_move_down"] == m.ss_move_down


def test_a_negative_amplitude_swaps_the_directions():
    params = dict(PARAMS, ref_amplitude=-10.0)
    ref = mx.trajectory_from_parameters(params)
    first_move = next(p for p, _ in mx.phases(T, ref) if p.kind == "move")
    assert first_move.direction == "down"
