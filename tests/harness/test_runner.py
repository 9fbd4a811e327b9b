"""Running scenarios on the fixture FMU: checks before simulating, failures, results."""
import hashlib
import json

import fmpy
import numpy as np
import pytest

from pyharness import runner
from pyharness.runner import CheckError, SimulationError, run_scenario

from harness_helpers import MOTOR_SCENARIO, write_scenario

K, R, BM, JM, V, TAU, RATIO = 0.047, 3.5, 1e-4, 3.3e-6, 1.0, 0.5, 50.0
W_NO_LOAD = K * V / (R * BM + K * K)
W_LOADED = (K * V - R * TAU / RATIO) / (R * BM + K * K)


@pytest.fixture
def motor(scenario_dir):
    write_scenario(scenario_dir, "fixture_motor", MOTOR_SCENARIO)
    return scenario_dir


def run(scenario_dir, fmu_dir, out, **kw):
    return run_scenario("fixture_motor", scenario_dir=scenario_dir, fmu_dir=fmu_dir,
                        out_dir=out, **kw)


@pytest.fixture
def no_simulation(monkeypatch):
    """Make any call of simulate_fmu fail the test: checks must come first."""
    def boom(*a, **k):
        raise AssertionError("simulate_fmu was called")
    monkeypatch.setattr(fmpy, "simulate_fmu", boom)


def test_unknown_parameter_lists_close_matches(motor, fixture_fmu_dir, tmp_path, no_simulation):
    with pytest.raises(CheckError, match=r"unknown parameter 'plant_Rr' \(close matches: "
                                         r".*'plant_R'"):
        run(motor, fixture_fmu_dir, tmp_path, overrides={"plant_Rr": 3.0})


def test_unknown_parameter_in_a_set(motor, fixture_fmu_dir, tmp_path, no_simulation):
    # the arm set names parameters the motor FMU does not have
    with pytest.raises(CheckError, match=r"unknown parameter 'plant_a1'"):
        run(motor, fixture_fmu_dir, tmp_path, extra_sets=["nominal_arm"])


@pytest.mark.parametrize("name, value, match", [
    ("plant_Jm", -3.3e-6, r"'plant_Jm' = -3.3e-06 kg.m2 refused: inertia must be > 0"),
    ("plant_R", 0.0, r"'plant_R' = 0.0 Ohm refused: resistance must be > 0"),
    ("plant_L", -1e-3, r"inductance must be > 0"),
    ("plant_mL", -0.1, r"'plant_mL' = -0.1 kg refused: mass must be >= 0"),
    ("step_v", 30.0, r"'step_v' = 30.0 V is above its max 24.0"),
    ("plant_K", float("nan"), r"not finite"),
    ("w_noload", 1.0, r"calculatedParameter .* cannot be set"),
    ("motor.i", 1.0, r"'motor.i' is not settable"),
])
def test_bad_values_refused_before_simulating(motor, fixture_fmu_dir, tmp_path, no_simulation,
                                              name, value, match):
    with pytest.raises(CheckError, match=match):
        run(motor, fixture_fmu_dir, tmp_path, overrides={name: value})
    assert not (tmp_path / "fixture_motor.csv").exists()


def test_every_problem_reported_at_once(motor, fixture_fmu_dir, tmp_path, no_simulation):
    with pytest.raises(CheckError) as info:
        run(motor, fixture_fmu_dir, tmp_path, overrides={"plant_Jm": -1.0, "plant_Rr": 1.0})
    assert len(info.value.problems) == 2


def test_unknown_signal_lists_close_matches(scenario_dir, fixture_fmu_dir, tmp_path,
                                            no_simulation):
    write_scenario(scenario_dir, "fixture_motor", MOTOR_SCENARIO.replace('"w_m"', '"w_mm"'))
    with pytest.raises(CheckError, match=r"unknown signal 'w_mm' \(close matches: 'w_m'"):
        run(scenario_dir, fixture_fmu_dir, tmp_path)


def test_zero_payload_mass_is_allowed(motor, fixture_fmu_dir, tmp_path):
    r = run(motor, fixture_fmu_dir, tmp_path, overrides={"plant_mL": 0.0}, write=False)
    assert r.metadata["parameters"]["plant_mL"] == 0.0


def test_missing_fmu(scenario_dir, tmp_path):
    # a name from modelica/fmus.toml passes the schema; the file itself is missing
    write_scenario(scenario_dir, "fixture_motor", MOTOR_SCENARIO.replace(
        '"HarnessMotor"', '"ArmTracking_Scenarios_MotorStep"'))
    with pytest.raises(runner.FMUNotFoundError, match="not found .*make fmus"):
        run(scenario_dir, tmp_path / "empty", tmp_path)


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_motor_speeds_and_result_files(scenario_dir, fixture_fmu_dir, tmp_path, interface):
    write_scenario(scenario_dir, "fixture_motor",
                   MOTOR_SCENARIO + f'interface = "{interface}"\n')
    r = run(scenario_dir, fixture_fmu_dir, tmp_path)
    t, w = r.time, r.signals["w_m"]
    assert w[np.argmin(abs(t - 0.45))] == pytest.approx(W_NO_LOAD, rel=1e-3)
    assert w[-1] == pytest.approx(W_LOADED, rel=1e-3)

    header = (tmp_path / "fixture_motor.csv").read_text().splitlines()[0]
    assert header == "time,theta_m,w_m,i_a,tau_m,v,tau_L"
    data = np.loadtxt(tmp_path / "fixture_motor.csv", delimiter=",", skiprows=1)
    assert data.shape == (len(t), 7)
    np.testing.assert_array_equal(data[:, 2], w)

    meta = json.loads((tmp_path / "fixture_motor.json").read_text())
    fmu = fixture_fmu_dir / "HarnessMotor.fmu"
    assert meta["fmu"]["sha256"] == hashlib.sha256(fmu.read_bytes()).hexdigest()
    assert meta["fmu"]["exporter"] == "harness test fixture"
    assert meta["csv_sha256"] == hashlib.sha256(
        (tmp_path / "fixture_motor.csv").read_bytes()).hexdigest()
    assert meta["solver"] == {
        "interface": interface, "fmi_type": "CoSimulation" if interface == "cs" else
        "ModelExchange", "integrator": "FMU internal" if interface == "cs" else
        "CVode (fmpy)", "start_time": 0.0, "stop_time": 1.0, "relative_tolerance": 1e-8,
        "output_interval": 1e-3}
    # every settable parameter with the value used, calculated ones from the FMU
    assert set(meta["parameters"]) == {v[0] for v in __import__("harness_helpers").VARIABLES
                                       if v[2] == "parameter"}
    assert meta["parameters"]["plant_R"] == 3.5
    assert meta["parameter_origin"]["plant_R"] == "set:nominal"
    assert meta["parameter_origin"]["i_max"] == "fmu default"
    assert meta["calculated_parameters"]["w_noload"] == pytest.approx(W_NO_LOAD, rel=1e-12)
    assert meta["units"]["w_m"] == "rad/s"
    for key in ("fmpy", "numpy", "python"):
        assert meta["versions"][key]
    assert meta["wall_time_s"] > 0 and meta["timestamp_utc"].endswith("+00:00")


def test_overrides_reach_the_fmu(motor, fixture_fmu_dir, tmp_path):
    r = run(motor, fixture_fmu_dir, tmp_path, overrides={"step_v": 2.0}, write=False)
    assert r.signals["w_m"][449] == pytest.approx(2 * W_NO_LOAD, rel=1e-3)
    assert r.metadata["overrides"] == {"step_v": 2.0}
    assert r.metadata["calculated_parameters"]["w_noload"] == pytest.approx(2 * W_NO_LOAD)


def test_solver_failure_reports_time_and_keeps_earlier_results(motor, fixture_fmu_dir, tmp_path):
    out = tmp_path / "out"
    good = run(motor, fixture_fmu_dir, out)
    csv_before = good.csv_path.read_bytes()
    json_before = good.json_path.read_bytes()
    # the current cannot exceed V/R = 0.29 A before the load; a 2 N.m load at
    # t = 0.5 s drives the motor backwards and the current past the 0.3 A fuse
    with pytest.raises(SimulationError) as info:
        run(motor, fixture_fmu_dir, out, overrides={"i_max": 0.3, "load_tau": 2.0})
    exc = info.value
    assert exc.scenario == "fixture_motor"
    assert 0.45 <= exc.time_reached <= 0.6
    assert "failed at t = 0.5" in str(exc)
    assert any("exceeds i_max" in m for m in exc.log)
    assert good.csv_path.read_bytes() == csv_before
    assert good.json_path.read_bytes() == json_before
    assert sorted(p.name for p in out.iterdir()) == ["fixture_motor.csv",
                                                          "fixture_motor.json"]


def test_result_signals_and_pandas(motor, fixture_fmu_dir, tmp_path, monkeypatch):
    r = run(motor, fixture_fmu_dir, tmp_path, write=False)
    assert list(r.signals) == ["theta_m", "w_m", "i_a", "tau_m", "v", "tau_L"]
    assert all(isinstance(a, np.ndarray) and a.shape == r.time.shape
               for a in r.signals.values())
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="needs pandas"):
            r.to_pandas()
    else:
        df = r.to_pandas()
        assert list(df.columns)[:2] == ["time", "theta_m"]
    import builtins
    real_import = builtins.__import__

    def no_pandas(name, *a, **k):
        if name == "pandas":
            raise ImportError("no pandas")
        return real_import(name, *a, **k)
    monkeypatch.setattr(builtins, "__import__", no_pandas)
    with pytest.raises(ImportError, match="needs pandas"):
        r.to_pandas()


def test_repository_motor_step_scenario_runs_on_the_fixture(fixture_fmu_dir, tmp_path):
    # the fixture has MotorStep's parameter and output names
    r = run_scenario("motor_step", fmu_dir=fixture_fmu_dir, out_dir=tmp_path)
    t = r.time
    assert r.signals["w_m"][np.argmin(abs(t - 0.45))] == pytest.approx(W_NO_LOAD, rel=5e-3)
    assert (tmp_path / "motor_step.csv").is_file()


def test_a_run_whose_states_grow_is_reported_as_diverged(motor, fixture_fmu_dir, tmp_path):
    """Negative viscous friction Bm below -K^2/R = -6.3e-4 N.m.s makes the motor unstable:
    [[-R/L, -K/L], [K/Jm, -Bm/Jm]] with Bm = -1e-3 has the eigenvalue
    (tr + sqrt(tr^2 - 4 det)) / 2 = 119 1/s (tr = -2389, det = -3.0e5), so current and speed
    grow as e^(119 t) until the 100 A fuse stops the run at about 50 ms."""
    with pytest.raises(SimulationError) as info:
        run(motor, fixture_fmu_dir, tmp_path, overrides={"plant_Bm": -1e-3})
    exc = info.value
    assert exc.kind == "diverged", str(exc)
    assert "the controller diverged (states growing)" in str(exc)
    assert "grew from at most" in exc.detail
    assert any("exceeds i_max" in m for m in exc.log)
    assert "FMU log:" in str(exc)


def test_a_bounded_run_the_model_stops_is_reported_as_the_solver_giving_up(
        motor, fixture_fmu_dir, tmp_path):
    # the load reverses a current that never exceeded ~0.3 A: nothing grows tenfold
    with pytest.raises(SimulationError) as info:
        run(motor, fixture_fmu_dir, tmp_path, overrides={"i_max": 0.3, "load_tau": 2.0})
    assert info.value.kind == "solver", str(info.value)
    assert "the solver gave up (states bounded)" in str(info.value)


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_a_state_that_is_not_recorded_is_judged_too(scenario_dir, fixture_fmu_dir, tmp_path,
                                                    interface):
    """The unstable motor (eigenvalue 119 1/s, above) recording only its inputs v and tau_L,
    which are constant or a step: no recorded signal can tell. The states motor.i, motor.w
    (modelDescription.xml: der(motor.i), der(motor.w)), read from the instance during the
    run and at the failure, grow as e^(119 t)."""
    write_scenario(scenario_dir, "inputs_only", MOTOR_SCENARIO.replace(
        'signals = ["theta_m", "w_m", "i_a", "tau_m", "v", "tau_L"]',
        f'signals = ["v", "tau_L"]\ninterface = "{interface}"'))
    with pytest.raises(SimulationError) as info:
        run_scenario("inputs_only", scenario_dir=scenario_dir, fmu_dir=fixture_fmu_dir,
                     out_dir=tmp_path, overrides={"plant_Bm": -1e-3})
    exc = info.value
    assert exc.kind == "diverged", str(exc)
    assert "the controller diverged (states growing)" in str(exc)
    assert "|state motor." in exc.detail and "grew from at most" in exc.detail
    # samples every 1/64 s; the first-half peak is the 15.6 ms one, the last the failure
    # at ~50 ms: e^(119 (0.050 - 0.0156)) = 60 (the start of the exponential rounds it)
    growth = float(exc.detail.rsplit("(", 1)[1].split(" times")[0])
    assert 20 < growth < 200, exc.detail


def test_bounded_states_keep_the_solver_diagnosis(scenario_dir, fixture_fmu_dir, tmp_path):
    """The fuse case (above) recording only its inputs: the states stay bounded (the angle
    grows linearly: about twice its first-half value, not tenfold)."""
    write_scenario(scenario_dir, "inputs_only", MOTOR_SCENARIO.replace(
        'signals = ["theta_m", "w_m", "i_a", "tau_m", "v", "tau_L"]', 'signals = ["v", "tau_L"]'))
    with pytest.raises(SimulationError) as info:
        run_scenario("inputs_only", scenario_dir=scenario_dir, fmu_dir=fixture_fmu_dir,
                     out_dir=tmp_path, overrides={"i_max": 0.3, "load_tau": 2.0})
    assert info.value.kind == "solver", str(info.value)
    assert "no state was growing" in info.value.detail


def test_state_variables_are_the_derivatives_targets(fixture_fmu):
    from pyharness.fmu import read_fmu, state_variables
    md = read_fmu(fixture_fmu).model_description
    assert [v.name for v in state_variables(md)] == ["motor.i", "motor.w", "motor.phi"]


def test_failure_kind_closed_forms():
    from pyharness.metrics import failure_kind
    t = np.linspace(0, 1, 101)
    assert failure_kind(t, {"x": np.exp(30 * t)})[0] == "diverged"       # e^30 growth
    assert failure_kind(t, {"x": np.sin(20 * t)})[0] == "solver"
    kind, detail = failure_kind(t, {"x": np.where(t > 0.95, np.nan, 1.0)})
    assert kind == "diverged" and "NaN" in detail
    assert failure_kind(t[:5], {"x": t[:5]})[0] == "unknown"


RUNAWAY = '''
model Runaway "x grows as exp(20 t) until the model terminates at x = 10"
  Real x(start = 1e-3, fixed = true);
  output Real u = 1;
equation
  der(x) = 20*x;
  when x > 10 then
    terminate("runaway");
  end when;
  annotation(experiment(StopTime = 1));
end Runaway;
'''


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_a_run_the_model_ends_early_is_judged_by_its_states(tmp_path, interface):
    """terminate() at x = 10 (t = ln(1e4)/20 = 0.46 s) ends the run without a solver error;
    the one recorded signal is constant, the unrecorded state grew as exp(20 t)."""
    from pyharness.exporter import build_fmu
    (tmp_path / "Runaway.mo").write_text(RUNAWAY)
    build_fmu(tmp_path / "Runaway.mo", "Runaway", tmp_path)
    (tmp_path / "runaway.toml").write_text(
        'description = "ends early"\nfmu = "Runaway"\nstop_time = 1.0\n'
        f'output_interval = 1e-3\nsignals = ["u"]\ninterface = "{interface}"\n')
    with pytest.raises(SimulationError) as info:
        run_scenario(str(tmp_path / "runaway.toml"), fmu_dir=tmp_path, write=False)
    exc = info.value
    assert "stopped early" in str(exc)
    assert exc.kind == "diverged", str(exc)
    assert "|state x|" in exc.detail
