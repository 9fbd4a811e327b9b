"""Pick-and-place reference: derivatives, continuity, periodicity, phases."""

import numpy as np
import pytest

from pyharness.reference.trajectory import PickAndPlace, phase_masks, pick_and_place

REF = PickAndPlace(offset=0.3, amplitude=1.7, startTime=0.2, holdTime=0.4,
                   moveTime=0.5, blendTime=0.12)


def _breakpoints(ref, n_periods=2):
    """Instants where a phase or a blend starts or ends."""
    H, T, b = ref.holdTime, ref.moveTime, ref.blendTime
    local = [0.0, H, H + b, H + T - b, H + T, 2 * H + T, 2 * H + T + b,
             2 * H + 2 * T - b]
    return np.array([ref.startTime + k * ref.period + x
                     for k in range(n_periods) for x in local])


def _scales(ref):
    v = ref.amplitude / (ref.moveTime - ref.blendTime)
    b = ref.blendTime
    # Peak magnitudes: |y| range, v, v*max s'/b (=1.875 v/b), v*max s''/b^2.
    return (abs(ref.amplitude), abs(v), 1.875 * abs(v) / b, 5.78 * abs(v) / b ** 2)


def test_levels_and_midpoint():
    y, dy, _, _ = REF([0.0, 0.1, 0.3, 0.2 + 0.4 + 0.5 + 0.2, 0.2 + 0.4 + 0.25])
    assert y[0] == y[1] == 0.3                      # before start
    assert y[2] == 0.3                              # low hold
    assert y[3] == pytest.approx(2.0, abs=1e-15)   # high hold
    # By symmetry of the profile the midpoint of a move is half way.
    assert y[4] == pytest.approx(0.3 + 1.7 / 2, abs=1e-12)
    assert dy[4] == pytest.approx(REF.cruise_velocity, rel=1e-14)
    assert REF.cruise_velocity == pytest.approx(1.7 / (0.5 - 0.12), rel=1e-15)


def test_blend_in_formula():
    b, v = REF.blendTime, REF.cruise_velocity
    tau = 0.37
    t = REF.startTime + REF.holdTime + tau * b
    y, dy, _, _ = REF(t)
    assert y == pytest.approx(0.3 + v * b * (tau ** 6 - 3 * tau ** 5 + 2.5 * tau ** 4), rel=1e-14)
    assert dy == pytest.approx(v * (6 * tau ** 5 - 15 * tau ** 4 + 10 * tau ** 3), rel=1e-14)


def test_derivatives_match_finite_differences():
    ref = REF
    h = 1e-5
    t = np.linspace(0.0, ref.startTime + 2 * ref.period, 20001)
    # Away from breakpoints (where the 4th derivative jumps) the central
    # difference error is h^2/6 * max|next derivative| plus round-off.
    dist = np.min(np.abs(t[:, None] - _breakpoints(ref, 3)[None, :]), axis=1)
    t = t[dist > 3 * h]
    vals = [ref(t + k * h) for k in (-1, 0, 1)]
    scales = _scales(ref)
    for k in range(3):
        fd = (vals[2][k] - vals[0][k]) / (2 * h)
        # Relative 1e-5 of each derivative's range: truncation ~1e-8,
        # round-off ~1e-10 here; a wrong factor or sign is O(1).
        np.testing.assert_allclose(fd, vals[1][k + 1], atol=1e-5 * scales[k + 1], rtol=0)


def test_continuity_at_breakpoints():
    eps = 1e-9
    scales = _scales(REF)
    for tb in _breakpoints(REF):
        left, right = REF(tb - eps), REF(tb + eps)
        for k in range(4):
            # Smooth signals move by ~2 eps * |next derivative| <= 1e-5 of
            # scale here; a genuine jump would be O(scale).
            assert abs(right[k] - left[k]) < 1e-5 * scales[k], (tb, k)


def test_periodicity():
    t = np.linspace(REF.startTime, REF.startTime + REF.period, 997)
    a = REF(t)
    b = REF(t + 3 * REF.period)
    scales = _scales(REF)
    for k in range(4):
        # fmod round-off at t ~ 10 s is ~1e-15 s: negligible vs 1e-10.
        np.testing.assert_allclose(b[k], a[k], atol=1e-10 * scales[k], rtol=0)


def test_scalar_and_vector_paths_agree():
    t = np.linspace(-0.3, REF.startTime + 2.3 * REF.period, 3001)
    vec = REF(t)
    for k, tk in enumerate(t[::7]):
        sc = REF(float(tk))
        assert all(isinstance(s, float) for s in sc)
        for j in range(4):
            assert sc[j] == pytest.approx(vec[j][7 * k], rel=1e-12, abs=1e-12)


def test_functional_form_and_negative_amplitude():
    t = np.linspace(0, 3, 301)
    f = pick_and_place(t, 1.0, -0.5, 0.0, 0.2, 0.3, 0.1)
    r = PickAndPlace(1.0, -0.5, 0.0, 0.2, 0.3, 0.1)(t)
    for a, b in zip(f, r):
        np.testing.assert_array_equal(a, b)
    assert f[0].min() == pytest.approx(0.5, abs=1e-12)
    assert f[0].max() == pytest.approx(1.0, abs=1e-12)


def test_phase_masks():
    t = np.linspace(0.0, REF.startTime + 4 * REF.period, 40001)
    m = phase_masks(t, REF)
    assert np.array_equal(m["hold"], ~m["move"])
    assert np.array_equal(m["hold"], m["hold_low"] | m["hold_high"])
    assert np.array_equal(m["move"], m["move_up"] | m["move_down"])
    assert np.all(m["hold_low"][m["before_start"]])
    y, dy, _, _ = REF(t)
    assert np.all(dy[m["hold"]] == 0.0)
    assert np.all(dy[m["move_up"]] >= 0.0) and np.all(dy[m["move_down"]] <= 0.0)
    # Moving strictly inside the move phases.
    inner = m["move"] & (np.abs(dy) > 0)
    assert inner.sum() >= m["move"].sum() - 8       # only the segment start points
    after = t >= REF.startTime
    frac = m["hold"][after].mean()
    # Uniform grid over whole periods: hold fraction H/(H+T) to grid resolution.
    assert frac == pytest.approx(REF.holdTime / (REF.holdTime + REF.moveTime), abs=1e-3)
    assert np.array_equal(REF.phases(t)["segment"], m["segment"])


@pytest.mark.parametrize("kw,match", [
    (dict(blendTime=0.25), "blendTime"),
    (dict(blendTime=0.0), "blendTime"),
    (dict(moveTime=0.0), "moveTime"),
    (dict(holdTime=-1.0), "holdTime"),
    (dict(amplitude=float("nan")), "amplitude"),
])
def test_invalid_parameters(kw, match):
    base = dict(offset=0.0, amplitude=1.0, startTime=0.0, holdTime=0.2, moveTime=0.5,
                blendTime=0.1)
    base.update(kw)
    with pytest.raises(ValueError, match=match):
        PickAndPlace(**base)
