"""The coupled systems on ecos, an FMI co-simulation engine written in C++ by others.

ecos steps every FMU with one fixed step and copies the connections after each step: the
Jacobi order. Same configuration, same step: the project's master in Jacobi mode must give
the same values (both call the same FMUs with the same inputs; only the engines differ), in
ecos's own process and with every FMU in a process of its own (proxyfmu). And as the step
shrinks, the ecos result approaches the single-FMU scenario at first order, as the
project's master does (tests/cosim/test_convergence.py).
"""
import numpy as np
import pytest

from pyharness.cosim import CosimConfigError, run_cosim
from pyharness.ecos_engine import run_ecos

from cosim_helpers import check_first_order, convergence_study

STOP = 2.0


def _max_rel_diff(a, b, last=False):
    """max over signals of max |a - b| / range(b), before the last point (or at it).

    ecos does not pass the stop time to fmi2SetupExperiment and the project's master does;
    the FMU's solver then ends its last internal step differently, so the values at the
    stop time differ at the level of the solver tolerance (pyharness/ecos_engine.py).
    """
    worst = {}
    for k in b.signals:
        span = max(np.ptp(b.signals[k]), 1e-12)
        d = np.abs(a.signals[k] - b.signals[k])
        worst[k] = float((d[-1] if last else np.max(d[:-1])) / span)
    return worst


@pytest.mark.parametrize("config", ["arm_pd", "arm_ctc_refaccel"])
@pytest.mark.parametrize("processes", [False, True], ids=["in-process", "proxyfmu"])
def test_ecos_equals_builtin_jacobi(config, processes):
    e = run_ecos(config, stop_time=STOP, processes=processes)
    b = run_cosim(config, method="jacobi", stop_time=STOP)
    assert e.metadata["master"]["engine"] == "ecos"
    assert e.metadata["master"]["processes"] is processes
    assert np.array_equal(e.time, b.time)
    assert set(e.signals) == set(b.signals)
    worst = _max_rel_diff(e, b)
    assert max(worst.values()) < 1e-9, worst
    at_stop = _max_rel_diff(e, b, last=True)
    assert max(at_stop.values()) < 1e-6, at_stop
    # the run moved: a comparison of two flat lines would prove nothing
    assert np.ptp(b["qm1"]) > 0.5


def test_ecos_differs_from_gauss_seidel():
    """The comparison can fail: Gauss-Seidel (another coupling) differs beyond 1e-9."""
    e = run_ecos("arm_pd", stop_time=STOP)
    g = run_cosim("arm_pd", method="gauss-seidel", stop_time=STOP)
    assert max(_max_rel_diff(e, g).values()) > 1e-6


def test_ecos_parameters_reach_the_fmus():
    """An override changes the ecos run as it changes the project's master's."""
    over = {"plant.plant_m2": 1.5}
    e = run_ecos("arm_pd", stop_time=1.0, overrides=over)
    b = run_cosim("arm_pd", method="jacobi", stop_time=1.0, overrides=over)
    nominal = run_ecos("arm_pd", stop_time=1.0)
    assert max(_max_rel_diff(e, b).values()) < 1e-9
    assert max(_max_rel_diff(e, nominal).values()) > 1e-4
    assert e.metadata["parameters"]["plant.plant_m2"] == 1.5


def test_ecos_converges_to_single_fmu(pd_reference, ctc_reference, record_property):
    steps = (4e-3, 2e-3, 1e-3)
    rows = convergence_study("arm_pd", *pd_reference, "jacobi", 10.0, record_property,
                             "ecos: ArmPlant + PDController vs arm_pd", run=_ecos_run,
                             steps=steps)
    check_first_order(rows, bound=0.04)
    rows = convergence_study("arm_ctc_refaccel", *ctc_reference, "jacobi", 10.0,
                             record_property, "ecos: plant + PD + CTC vs ArmCTCRefAccel",
                             run=_ecos_run, steps=steps)
    check_first_order(rows, bound=0.04)


def _ecos_run(config, *, step, method, stop_time):
    assert method == "jacobi"
    return run_ecos(config, step=step, stop_time=stop_time)


def test_ecos_refuses_a_stop_time_off_the_step():
    with pytest.raises(CosimConfigError, match="not a multiple of the step"):
        run_ecos("arm_pd", step=3e-3, stop_time=0.01)


def test_ecos_refuses_a_negative_step():
    with pytest.raises(CosimConfigError, match="step .* must be a positive number"):
        run_ecos("arm_pd", step=-1e-3, stop_time=0.01)


def test_cli_engine_ecos_writes_the_same_result(tmp_path, capsys):
    from pyharness.cli import main
    from pyharness.regression import read_csv
    import json
    assert main(["cosim", "arm_pd", "--engine", "ecos", "--stop-time", "1.0",
                 "--out", str(tmp_path), "--name", "arm_pd"]) == 0
    assert "(ecos, jacobi)" in capsys.readouterr().out
    t, got = read_csv(tmp_path / "arm_pd.csv")
    meta = json.loads((tmp_path / "arm_pd.json").read_text())
    ref = run_cosim("arm_pd", method="jacobi", stop_time=1.0)
    assert meta["master"]["engine"] == "ecos"
    assert np.allclose(t, ref.time, rtol=0, atol=1e-12)
    for k in ref.signals:
        # before the stop time (see _max_rel_diff)
        assert np.max(np.abs(got[k] - ref[k])[:-1]) <= 1e-9 * max(np.ptp(ref[k]), 1e-12), k


def test_cli_refuses_gauss_seidel_on_ecos(capsys):
    from pyharness.cli import main
    assert main(["cosim", "arm_pd", "--engine", "ecos", "--method", "gauss-seidel"]) != 0
    assert "Jacobi order only" in capsys.readouterr().err


def test_per_process_run_leaves_no_files_behind(tmp_path, monkeypatch):
    """proxyfmu's children write logs/<instance>.txt: kept in the result, not in the cwd."""
    monkeypatch.chdir(tmp_path)
    r = run_ecos("arm_pd", stop_time=0.1, processes=True)
    assert list(tmp_path.iterdir()) == []
    assert set(r.metadata["fmu_log"]) == {"plant", "ctrl"}
    assert any("proxyfmu" in line for line in r.metadata["fmu_log"]["plant"])
