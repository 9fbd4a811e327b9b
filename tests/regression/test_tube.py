"""The tube comparison on synthetic signals, and the tolerance file's rules."""
import numpy as np
import pytest

from pyharness import regression as rg

TOL = rg.Tolerance(atol=1e-3, rtol=1e-2, dt=0.02)
T_REF = np.linspace(0.0, 2.0, 201)          # 10 ms reference grid
T_ACT = np.linspace(0.0, 2.0, 1001)         # 2 ms actual grid: the grids differ


def ramp_step(t, t0=1.0, width=0.05):
    """0 -> 1 ramp of `width` s at t0 (a steep edge)."""
    return np.clip((t - t0) / width, 0.0, 1.0)


def test_identical_signal_passes_on_another_grid():
    y = np.sin(2 * np.pi * T_REF)
    c = rg.compare_signal("s", T_REF, y, T_ACT, np.sin(2 * np.pi * T_ACT), TOL)
    assert c.passed, c.message
    assert c.n_failed == 0 and c.max_violation == 0.0


def slow(t):
    """A slowly varying signal: over +-dt it moves by < 1e-3, so dt cannot absorb an
    offset."""
    return 1.0 + 0.1 * np.sin(0.5 * t)


def test_value_error_beyond_atol_plus_rtol_fails():
    y = slow(T_ACT) + 0.02                   # 0.02 > 1e-3 + 1e-2 * 1.1 + dt * slope
    c = rg.compare_signal("s", T_REF, slow(T_REF), T_ACT, y, TOL)
    assert not c.passed
    assert c.n_failed > 0.9 * len(T_ACT)
    assert "outside the tube" in c.message


def test_value_error_within_tube_passes():
    y = slow(T_ACT) * (1 + 0.005) + 0.0004
    c = rg.compare_signal("s", T_REF, slow(T_REF), T_ACT, y, TOL)
    assert c.passed, c.message


def test_time_shift_within_dt_passes_on_a_steep_edge():
    # a 15 ms shift moves the edge by 30 % of its height: only the time tolerance saves it
    y = ramp_step(T_ACT, t0=1.015)
    no_dt = rg.Tolerance(TOL.atol, TOL.rtol, 0.0)
    assert not rg.compare_signal("s", T_REF, ramp_step(T_REF), T_ACT, y, no_dt).passed
    c = rg.compare_signal("s", T_REF, ramp_step(T_REF), T_ACT, y, TOL)
    assert c.passed, c.message


def test_time_shift_beyond_dt_fails_at_the_edge():
    y = ramp_step(T_ACT, t0=1.04)            # 40 ms > dt = 20 ms
    c = rg.compare_signal("s", T_REF, ramp_step(T_REF), T_ACT, y, TOL)
    assert not c.passed
    assert 1.0 < c.first_failure < 1.1 and 1.0 < c.worst_time < 1.1


def test_single_spike_is_located():
    y = np.sin(2 * np.pi * T_ACT)
    k = int(np.argmin(abs(T_ACT - 1.3)))
    y[k] += 0.5
    c = rg.compare_signal("s", T_REF, np.sin(2 * np.pi * T_REF), T_ACT, y, TOL)
    assert not c.passed and c.n_failed == 1
    assert c.worst_time == pytest.approx(1.3)
    # the band's upper edge is the window's maximum, a little above sin(t) itself
    assert 0.35 < c.max_violation < 0.5


def test_nan_in_actual_fails():
    y = np.sin(2 * np.pi * T_ACT)
    y[10] = np.nan
    assert not rg.compare_signal("s", T_REF, np.sin(2 * np.pi * T_REF), T_ACT, y, TOL).passed


def test_bounds_match_a_brute_force_window():
    rng = np.random.default_rng(1)
    t_ref = np.sort(rng.uniform(0, 1, 300))
    y_ref = rng.normal(size=300)
    t = np.linspace(0, 1, 157)
    lo, hi, _ = rg.tube_bounds(t_ref, y_ref, t, TOL)
    for k in range(0, len(t), 7):
        w = np.r_[t_ref[(t_ref > t[k] - TOL.dt) & (t_ref < t[k] + TOL.dt)],
                  t[k] - TOL.dt, t[k], t[k] + TOL.dt]
        yy = np.interp(w, t_ref, y_ref)
        tol = TOL.atol + TOL.rtol * np.abs(yy)
        assert lo[k] == pytest.approx(np.min(yy - tol))
        assert hi[k] == pytest.approx(np.max(yy + tol))


def test_thinning_reproduces_within_eps():
    t = np.linspace(0, 10, 5001)
    sig = {"a": np.sin(t), "b": np.where(t > 5, 1.0, 0.0)}
    idx = rg.thin(t, sig, {"a": 1e-5, "b": 1e-6})
    assert len(idx) < 0.5 * len(t)
    for k, y in sig.items():
        back = np.interp(t, t[idx], y[idx])
        assert np.max(abs(back - y)) <= {"a": 1e-5, "b": 1e-6}[k] + 1e-15


def test_scenario_report_and_failure_files(tmp_path):
    cfg = rg.ScenarioConfig("syn", ("x", "y"), "scipy", None, {"x": TOL, "y": TOL})
    t = T_ACT
    actual = {"x": np.sin(t), "y": np.cos(t) + 0.1}
    cmp = rg.compare_result("syn", T_REF, {"x": np.sin(T_REF), "y": np.cos(T_REF)}, t,
                            actual, cfg)
    assert not cmp.passed and cmp.failed_signals == ["y"]
    files = rg.write_failure_files(cmp, tmp_path, {"y": "rad"})
    names = sorted(p.name for p in files)
    assert names == ["syn.diff.csv", "syn.report.txt", "syn.y.png"]
    t_d, d = rg.read_csv(tmp_path / "syn.diff.csv")
    assert set(d) == {"y_actual", "y_reference", "y_lower", "y_upper", "y_violation"}
    assert np.all(d["y_violation"] > 0)
    assert (tmp_path / "syn.y.png").stat().st_size > 5000


def test_missing_signal_is_a_problem():
    cfg = rg.ScenarioConfig("syn", ("x",), "scipy", None, {"x": TOL})
    cmp = rg.compare_result("syn", T_REF, {"x": T_REF}, T_ACT, {}, cfg)
    assert not cmp.passed and "missing from the result" in cmp.problems[0]


def test_short_result_is_a_problem():
    cfg = rg.ScenarioConfig("syn", ("x",), "scipy", None, {"x": TOL})
    t = T_ACT[T_ACT < 1.5]
    cmp = rg.compare_result("syn", T_REF, {"x": T_REF}, t, {"x": t}, cfg)
    assert not cmp.passed and "covers" in cmp.problems[0]


def _write(tmp_path, text):
    p = tmp_path / "tolerances.toml"
    p.write_text(text)
    return p


def test_exception_without_comment_is_refused(tmp_path):
    p = _write(tmp_path, '[scenarios.a]\nsignals = ["x"]\n'
                         '[[scenarios.a.exceptions]]\nsignals = ["x"]\natol = 1\n')
    with pytest.raises(rg.ToleranceConfigError, match="comment"):
        rg.load_config(p)


def test_exception_on_an_uncompared_signal_is_refused(tmp_path):
    p = _write(tmp_path, '[scenarios.a]\nsignals = ["x"]\n'
                         '[[scenarios.a.exceptions]]\nsignals = ["z"]\natol = 1\n'
                         'comment = "why"\n')
    with pytest.raises(rg.ToleranceConfigError, match="not compared"):
        rg.load_config(p)


def test_exception_applies_to_its_signals_only(tmp_path):
    p = _write(tmp_path, '[defaults]\natol = 1e-6\nrtol = 1e-4\ndt = 0.001\n'
                         '[scenarios.a]\nsignals = ["x", "y"]\n'
                         '[[scenarios.a.exceptions]]\nsignals = ["y"]\natol = 0.5\n'
                         'comment = "y is noisy"\n')
    c = rg.load_config(p).scenario("a")
    assert c.tolerances["x"] == rg.Tolerance(1e-6, 1e-4, 0.001)
    assert c.tolerances["y"] == rg.Tolerance(0.5, 1e-4, 0.001)
    assert c.comments == {"y": "y is noisy"}


def test_repository_config_is_valid_and_commented():
    cfg = rg.load_config()
    for s in cfg.scenarios.values():
        for name in s.tolerances:
            if s.tolerances[name] != cfg.defaults:
                assert s.comments.get(name, "").strip()
