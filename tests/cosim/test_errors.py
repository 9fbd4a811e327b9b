"""Bad configurations are refused before stepping, with messages that say what is wrong."""
import subprocess
import sys

import numpy as np
import pytest

from pyharness.cosim import (CosimConfigError, CosimStepError, NotCoSimulationError,
                             config_from_data, cosimulate, load_config, run_cosim)
from pyharness.runner import SimulationError

from cosim_helpers import COSIM_DIR, PD_CTRL, PLANT, REPO, fmu_path

PD_CONN = [("plant.qm1", "ctrl.qm1"), ("plant.qm2", "ctrl.qm2"),
           ("plant.wm1", "ctrl.wm1"), ("plant.wm2", "ctrl.wm2"),
           ("ctrl.v1", "plant.v1"), ("ctrl.v2", "plant.v2")]


@pytest.fixture(scope="module")
def pd_fmus():
    return {"plant": fmu_path(PLANT), "ctrl": fmu_path(PD_CTRL)}


def _run(fmus, conns, **kw):
    kw.setdefault("step", 1e-3)
    kw.setdefault("stop_time", 0.01)
    return cosimulate(fmus, conns, **kw)


def test_unknown_variable_lists_close_matches(pd_fmus):
    conns = PD_CONN[:-1] + [("ctrl.v_2", "plant.v2")]
    with pytest.raises(CosimConfigError) as ei:
        _run(pd_fmus, conns)
    msg = str(ei.value)
    assert "FMU 'ctrl' has no variable 'v_2'" in msg and "'v2'" in msg


def test_unknown_fmu_name(pd_fmus):
    with pytest.raises(CosimConfigError, match=r"unknown FMU 'ctlr'.*'ctrl'"):
        _run(pd_fmus, PD_CONN + [("ctlr.u_pd1", "plant.tau_ctc1")])


def test_two_inputs_refused(pd_fmus):
    with pytest.raises(CosimConfigError, match="connects two inputs"):
        _run(pd_fmus, PD_CONN + [("ctrl.qm1", "plant.tau_ctc1")])


def test_two_outputs_refused(pd_fmus):
    with pytest.raises(CosimConfigError, match="connects two outputs"):
        _run(pd_fmus, PD_CONN + [("ctrl.u_pd1", "plant.qm1")])


def test_input_fed_twice_refused(pd_fmus):
    with pytest.raises(CosimConfigError, match="fed twice"):
        _run(pd_fmus, PD_CONN + [("ctrl.u_pd1", "plant.v1")])


def test_every_problem_reported_at_once(pd_fmus):
    conns = PD_CONN + [("ctrl.qm1", "plant.tau_ctc1"), ("ctrl.nope", "plant.v1")]
    with pytest.raises(CosimConfigError) as ei:
        _run(pd_fmus, conns, parameters={"plant": {"plant_Jm": -1.0}})
    assert len(ei.value.problems) == 3
    assert any("plant_Jm" in p and "inertia" in p for p in ei.value.problems)


def test_parameter_checks_reuse_the_runner(pd_fmus):
    with pytest.raises(CosimConfigError, match=r"unknown parameter 'plant_r3'.*plant_r1"):
        _run(pd_fmus, PD_CONN, parameters={"plant": {"plant_r3": 10}})
    with pytest.raises(CosimConfigError, match="both connected"):
        _run(pd_fmus, PD_CONN, parameters={"plant": {"v1": 1.0}})


def test_unknown_signal(pd_fmus):
    with pytest.raises(CosimConfigError, match=r"no variable 'qm3'.*'qm1'"):
        _run(pd_fmus, PD_CONN, signals=["plant.qm3"])


def test_not_cosimulation_fmu(pd_fmus, me_only_fmu):
    fmus = dict(pd_fmus, ctrl=me_only_fmu)
    with pytest.raises(NotCoSimulationError, match="no Co-Simulation interface"):
        _run(fmus, PD_CONN)


def test_step_failure_reports_fmu_time_and_log(harness_motor_fmu):
    # the hand-written motor FMU fails in doStep once |i| > i_max (0.03 A here:
    # the 1 V step at 0.05 s drives the current above it within a millisecond)
    fmus = {"motor": harness_motor_fmu, "ctrl": fmu_path(PD_CTRL)}
    conns = [("motor.theta_m", "ctrl.qm1"), ("motor.w_m", "ctrl.wm1")]
    with pytest.raises(CosimStepError) as ei:
        _run(fmus, conns, parameters={"motor": {"i_max": 0.03, "step_startTime": 0.05}},
             stop_time=1.0,
             signals=["motor.i_a", "ctrl.v1"])
    err = ei.value
    assert isinstance(err, SimulationError) and isinstance(err, RuntimeError)
    assert err.fmu == "motor"
    assert 0.05 <= err.time_reached < 0.06
    assert any("exceeds i_max" in m for m in err.log), err.log
    assert "FMU 'motor'" in str(err) and "exceeds i_max" in str(err)


def test_harness_motor_couples_without_failure(harness_motor_fmu):
    """A sanity run of the same pair without the fuse: no connections into the motor."""
    fmus = {"motor": harness_motor_fmu, "ctrl": fmu_path(PD_CTRL)}
    r = _run(fmus, [("motor.theta_m", "ctrl.qm1"), ("motor.w_m", "ctrl.wm1")],
             stop_time=0.05, signals={"i": "motor.i_a", "u": "ctrl.u_pd1"})
    assert list(r.signals) == ["i", "u"] and np.all(np.isfinite(r["u"]))


def test_schema_errors():
    with pytest.raises(CosimConfigError) as ei:
        config_from_data({"stop_time": -1, "step": 1e-3, "methd": "jacobi",
                          "fmus": {"a": {"fmu": "X", "paramters": {}}}})
    msg = str(ei.value)
    assert "stop_time" in msg and "'methd'" in msg and "'method'" in msg
    assert "'fmus.a.paramters'" in msg
    with pytest.raises(CosimConfigError, match="multiple of the step"):
        config_from_data({"stop_time": 1, "step": 1e-3, "output_interval": 1.5e-3,
                          "fmus": {"a": {"fmu": "X"}}})
    with pytest.raises(CosimConfigError, match="'order'"):
        config_from_data({"stop_time": 1, "step": 1e-3, "order": ["a", "b"],
                          "fmus": {"a": {"fmu": "X"}}})


def test_repository_configs_load():
    for p in sorted(COSIM_DIR.glob("*.toml")):
        cfg = load_config(p)
        assert cfg.connections and cfg.signals


def test_write_through_runner_writer(tmp_path):
    r = run_cosim("arm_pd", stop_time=0.02, out_dir=tmp_path, write=True)
    header = (tmp_path / "arm_pd.csv").read_text().splitlines()[0]
    assert header.split(",")[:4] == ["time", "q1", "q2", "qm1"]
    assert r.json_path.is_file() and r.metadata["master"]["method"] == "gauss-seidel"


def test_cli(tmp_path):
    out = subprocess.run([sys.executable, "-m", "pyharness", "cosim", "arm_pd", "--step",
                          "2e-3", "--stop-time", "0.1", "--out", str(tmp_path)],
                         cwd=REPO, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert "50 steps of 0.002 s" in out.stdout
    # a variant of the configuration gets its own name: arm_pd's own result stays
    assert (tmp_path / "arm_pd+step=0.002+stop_time=0.1.csv").is_file()
    assert not (tmp_path / "arm_pd.csv").exists()
    bad = subprocess.run([sys.executable, "-m", "pyharness", "cosim", "arm_pd", "--set",
                          "plant.plant_Jm=-1", "--out", str(tmp_path)],
                         cwd=REPO, capture_output=True, text=True)
    assert bad.returncode == 1 and "plant_Jm" in bad.stderr
