"""The iterative master: each communication step repeated from saved FMU states until the
coupled values agree, which couples the thesis's computed torque in its measured-
acceleration form (eq 3.9) across FMUs (cosim/arm_ctc_measured.toml).

References, each independent of the master:
- the single-FMU scenario arm_ctc (Scenarios.ArmCTC, the loop solved inside one FMU) at a
  tight tolerance: the coupled result approaches it as the step shrinks;
- eq 3.9 written in NumPy (pyharness.reference.arm.inverse_dynamics, the thesis's D and h):
  at every recorded point the controller's torques equal D^(q) qdd + h^(q, qd) of the
  plant's recorded q, qd, qdd, i.e. the loop is solved, not delayed;
- the fixed-step masters on the same system: Jacobi fails and Gauss-Seidel diverges (the
  one-step delay in the loop), so the iteration is what makes the coupling work.
"""
import fmpy
import numpy as np
import pytest

from pyharness.cosim import CosimStepError, config_from_data, run_cosim
from pyharness.reference.arm import inverse_dynamics
from pyharness.reference.params import ARM_NOMINAL

from cosim_helpers import coupling_errors, fmu_path

CONFIG = "arm_ctc_measured"


@pytest.fixture(scope="module")
def single_ctc():
    res = fmpy.simulate_fmu(str(fmu_path("ArmTracking_Scenarios_ArmCTC")), stop_time=10.0,
                            output_interval=1e-3, relative_tolerance=1e-9,
                            fmi_type="CoSimulation", output=["qm1", "qm2"])
    return np.asarray(res["time"]), {k: np.asarray(res[k]) for k in ("qm1", "qm2")}


@pytest.fixture(scope="module")
def runs():
    return {h: run_cosim(CONFIG, step=h) for h in (4e-3, 2e-3, 1e-3)}


def test_converges_to_the_single_fmu(runs, single_ctc, record_property):
    rows = [(h, coupling_errors(r, *single_ctc)) for h, r in runs.items()]
    lines = ["iterative master, ArmPlant + PDController + CTCControllerMeasured vs arm_ctc",
             "  step [s]   qm1 [rad]    qm2 [rad]   passes/step"]
    lines += [f"  {h:7.1e}   {e['qm1']:.3e}   {e['qm2']:.3e}   "
              f"{runs[h].metadata['master']['passes_mean']:.2f}" for h, e in rows]
    print("\n" + "\n".join(lines))
    record_property("iterative convergence", "\n".join(lines))
    for s in ("qm1", "qm2"):
        errs = [e[s] for _, e in rows]
        assert all(b < a for a, b in zip(errs, errs[1:])), (s, errs)
    q2 = [e["qm2"] for _, e in rows]
    assert all(1.6 < a / b < 2.7 for a, b in zip(q2, q2[1:])), q2    # first order
    assert max(rows[-1][1].values()) < 2e-4                           # rad, of 10 rad moves
    for r in runs.values():
        m = r.metadata["master"]
        assert m["method"] == "iterative" and m["passes_mean"] < 5


def test_the_loop_is_solved_at_every_point(runs):
    r = runs[1e-3]
    q = np.array([r["q1"], r["q2"]])
    qd = np.array([r["qd1"], r["qd2"]])
    qdd = np.array([r["qdd1"], r["qdd2"]])
    tau = inverse_dynamics(q, qd, qdd, ARM_NOMINAL) / np.array([[90.0], [220.0]])
    for i, col in enumerate(("tau_ctc1", "tau_ctc2")):
        span = np.ptp(r[col])
        assert span > 1e-4
        assert np.max(np.abs(r[col] - tau[i])) < 1e-6 * span, col


def test_fixed_step_masters_fail_on_this_loop():
    with pytest.raises(CosimStepError):
        run_cosim(CONFIG, method="jacobi", stop_time=1.0)
    gs = run_cosim(CONFIG, method="gauss-seidel", stop_time=1.0)
    it = run_cosim(CONFIG, stop_time=1.0)
    assert np.max(np.abs(gs["qm1"])) > 20.0           # the moves are 0..10 rad
    assert np.max(np.abs(gs["qm1"] - it["qm1"])) > 1.0
    assert np.max(np.abs(it["qm1"])) < 10.5


def test_not_converging_is_an_error_naming_the_time():
    """An agreement finer than round-off cannot be reached: a one-line error with the time."""
    with pytest.raises(CosimStepError, match=r"at t = [0-9.]+ s .*did not agree after 3 "):
        run_cosim(config_from_data(_data(max_iterations=3, iteration_tolerance=1e-17),
                                   name="too_fine"), stop_time=0.5)


def test_an_fmu_without_state_restore_is_refused(tmp_path):
    from pyharness.cosim import NotCoSimulationError
    import zipfile
    src = fmu_path("ArmTracking_CoSimulation_CTCControllerMeasured")
    dst = tmp_path / "NoState.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'canGetAndSetFMUstate="true"',
                                    b'canGetAndSetFMUstate="false"')
            zout.writestr(item, data)
    d = _data()
    d["fmus"]["ctc"]["fmu"] = str(dst)
    with pytest.raises(NotCoSimulationError, match="cannot save and restore its state"):
        run_cosim(config_from_data(d),
                  stop_time=0.01)


def _data(**extra):
    import tomllib
    from cosim_helpers import COSIM_DIR, FMU_DIR
    d = tomllib.loads((COSIM_DIR / f"{CONFIG}.toml").read_text())
    for spec in d["fmus"].values():
        spec["fmu"] = str(FMU_DIR / f"{spec['fmu']}.fmu")
    d.update(extra)
    return d
