"""Scenarios on the FMUs built by `make fmus` (skipped when they are not built)."""
import numpy as np
import pytest

from pyharness import runner
from pyharness import scenarios as sc

from harness_helpers import REAL_FMU_DIR, SCENARIO_DIR, require_real_fmu

R, K, BM, V = 3.5, 0.047, 1e-4, 1.0


@pytest.mark.parametrize("name", sorted(p.stem for p in SCENARIO_DIR.glob("*.toml")
                                        if p.name != sc.PARAMETER_SETS_FILE))
def test_scenario_names_match_the_fmu(name):
    s = sc.load_scenario(name, SCENARIO_DIR)
    info = runner.read_fmu(require_real_fmu(s.fmu))
    values, _ = sc.resolve_parameters(s, sc.load_parameter_sets(SCENARIO_DIR))
    assert runner.check_run(info, values, s.signals, s.inputs) == []
    de = info.model_description.defaultExperiment
    assert float(de.stopTime) == s.stop_time


def test_motor_step_speeds(tmp_path):
    require_real_fmu("ArmTracking_Scenarios_MotorStep")
    r = runner.run_scenario("motor_step", fmu_dir=REAL_FMU_DIR, out_dir=tmp_path)
    t, w = r.time, r.signals["w_m"]
    w_no_load = K * V / (R * BM + K * K)
    assert w_no_load == pytest.approx(18.37, abs=0.005)
    # closed form, 0.5 %: the motor has settled (time constants < 15 ms) by 0.45 s
    assert w[np.argmin(abs(t - 0.45))] == pytest.approx(w_no_load, rel=5e-3)
    # loaded: (K V - R tau/r)/(R Bm + K^2) = 4.689 rad/s; the thesis reads 4.7 off figure
    # 2.10, so 1 % covers its reading precision
    assert w[-1] == pytest.approx((K * V - R * 0.5 / 50) / (R * BM + K * K), rel=1e-3)
    assert w[-1] == pytest.approx(4.7, rel=0.01)
    assert r.metadata["fmu"]["sha256"] == runner.file_sha256(
        REAL_FMU_DIR / "ArmTracking_Scenarios_MotorStep.fmu")


def test_arm_ctc_move_error_is_the_velocity_lag(tmp_path):
    require_real_fmu("ArmTracking_Scenarios_ArmCTC")
    r = runner.run_scenario("arm_ctc", fmu_dir=REAL_FMU_DIR, out_dir=tmp_path)
    m = r.metadata["metrics"]["motors"]
    # with the computed torque the motors are effectively unloaded: zero hold error and a
    # cruise lag of v / (Kp K / (R Bm + K^2)) = 8.33 / 173 = 0.048 rad (thesis: about 0.05)
    lag = (10 / 1.2) / (9.42 * K / (R * BM + K * K))
    for q in ("qm1", "qm2"):
        assert m[q]["ss_hold"] < 1e-3
        assert m[q]["ss_move"] == pytest.approx(lag, rel=0.03)


def test_runner_records_what_fmpy_records(tmp_path):
    # the runner's own Co-Simulation loop against fmpy.simulate_fmu on the same
    # FMU, grid, tolerance and start values: equal bit for bit
    import fmpy
    path = require_real_fmu("ArmTracking_Scenarios_ArmFEL")
    s = sc.load_scenario("arm_fel", SCENARIO_DIR)
    r = runner.run_scenario(s, fmu_dir=REAL_FMU_DIR, write=False, stop_time=0.5)
    info = runner.read_fmu(path)
    values, _ = sc.resolve_parameters(s, sc.load_parameter_sets(SCENARIO_DIR))
    ref = fmpy.simulate_fmu(str(path), validate=False, stop_time=0.5,
                            relative_tolerance=s.relative_tolerance,
                            output_interval=s.output_interval,
                            start_values={k: runner.coerce_value(info.variables[k], v)
                                          for k, v in values.items()},
                            output=list(s.signals), logger=runner.LogCollector())
    assert np.array_equal(r.time, ref["time"])
    for name in s.signals:
        assert np.array_equal(r.signals[name], ref[name]), name


def test_function_memo_returns_what_the_call_returns(monkeypatch):
    # the thesis-mode network is a pure function with loops: its call sites remember
    # the last call; with the memo off (PYHARNESS_RT_SOLVER=legacy, read at
    # fmi2Instantiate) every call runs. Without time events (the online learner's
    # sample period past the stop time) nothing else differs between the two, so the
    # runs must be equal bit for bit.
    require_real_fmu("ArmTracking_Scenarios_ArmFEL")
    s = sc.load_scenario("arm_fel", SCENARIO_DIR)
    kw = dict(fmu_dir=REAL_FMU_DIR, write=False, stop_time=1.0, overrides={"nn_Ts": 100.0})
    on = runner.run_scenario(s, **kw)
    monkeypatch.setenv("PYHARNESS_RT_SOLVER", "legacy")
    off = runner.run_scenario(s, **kw)
    monkeypatch.delenv("PYHARNESS_RT_SOLVER")
    for name in s.signals:
        assert np.array_equal(on.signals[name], off.signals[name]), name
    assert np.ptp(on.signals["nn_y1"]) > 0.1   # the network acts
