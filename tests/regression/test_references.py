"""Fresh FMU results against the committed references (the CI regression), the
deliberately wrong case, and the provenance of the references."""
import json

import numpy as np
import pytest

from pyharness import regression as rg
from pyharness import runner
from pyharness import scenarios as sc

from regression_helpers import FMU_DIR, require_fmu

CONFIG = rg.load_config()
SCENARIOS = sorted(CONFIG.scenarios)


def test_every_scenario_has_a_reference():
    files = {p.stem for p in sc.DEFAULT_SCENARIO_DIR.glob("*.toml")
             if p.name != sc.PARAMETER_SETS_FILE}
    assert files == set(CONFIG.scenarios)
    for name in SCENARIOS:
        assert (rg.REFERENCE_DIR / f"{name}.csv").is_file()


@pytest.mark.parametrize("name", SCENARIOS)
def test_reference_provenance(name):
    meta = json.loads((rg.REFERENCE_DIR / f"{name}.meta.json").read_text())
    # never produced by the code under test: only the independent routes
    assert meta["route"] in rg.ROUTES
    assert "make-references" in meta["command"]
    assert meta["versions"]["numpy"] and meta["date_utc"]
    t, sig = rg.read_csv(rg.REFERENCE_DIR / f"{name}.csv")
    assert list(sig) == list(CONFIG.scenario(name).signals)
    assert t[0] == 0.0 and np.all(np.diff(t) > 0)


@pytest.mark.parametrize("name", SCENARIOS)
def test_fresh_fmu_result_matches_reference(name, tmp_path):
    s = sc.load_scenario(name)
    require_fmu(s.fmu)
    runner.run_scenario(name, out_dir=tmp_path, fmu_dir=FMU_DIR)
    cmp = rg.compare_scenario(name, results_dir=tmp_path, out_dir=tmp_path / "out",
                              run_missing=False)
    assert cmp.passed, cmp.report()
    assert not (tmp_path / "out").exists()


def test_perturbed_parameter_fails_and_writes_diff_files(tmp_path):
    """Deliberately wrong: link-2 mass +10 % against the nominal arm_pd reference."""
    require_fmu("ArmTracking_Scenarios_ArmPD")
    runner.run_scenario("arm_pd", overrides={"plant_m2": 0.93 * 1.1}, out_dir=tmp_path,
                        fmu_dir=FMU_DIR)
    out = tmp_path / "regression_out"
    cmp = rg.compare_scenario("arm_pd", results_dir=tmp_path, out_dir=out, run_missing=False)
    assert not cmp.passed
    assert {"qm1", "qm2", "tau1", "tau2", "u_pd1"} <= set(cmp.failed_signals)
    assert (out / "arm_pd.diff.csv").is_file()
    for sig in cmp.failed_signals:
        assert (out / f"arm_pd.{sig}.png").stat().st_size > 5000
    t, d = rg.read_csv(out / "arm_pd.diff.csv")
    assert d["qm1_violation"].max() > 0.01          # rad, far outside a 1e-3 rad tube
    assert "qm1" in (out / "arm_pd.report.txt").read_text()


def test_compare_cli_exit_code_counts_failures(tmp_path, capsys):
    from pyharness.cli import main
    require_fmu("ArmTracking_Scenarios_MotorStep")
    runner.run_scenario("motor_step", overrides={"plant_R": 3.5 * 1.02}, out_dir=tmp_path,
                        fmu_dir=FMU_DIR)
    code = main(["compare", "motor_step", "--results", str(tmp_path),
                 "--out", str(tmp_path / "o")])
    assert code == 1
    assert "motor_step: FAIL" in capsys.readouterr().out
    # a missing result is run first, and the nominal run passes
    code = main(["compare", "motor_pd_step", "--results", str(tmp_path / "fresh"),
                 "--out", str(tmp_path / "o2")])
    assert code == 0 and (tmp_path / "fresh" / "motor_pd_step.csv").is_file()


def test_scipy_route_recomputes_the_committed_reference(tmp_path):
    """make-references is reproducible: a fresh scipy run equals the committed file."""
    cfg_path = tmp_path / rg.TOLERANCE_FILE
    cfg_path.write_text((rg.REFERENCE_DIR / rg.TOLERANCE_FILE).read_text())
    rg.make_reference("motor_pd_step", route="scipy", ref_dir=tmp_path)
    t0, a = rg.read_csv(rg.REFERENCE_DIR / "motor_pd_step.csv")
    t1, b = rg.read_csv(tmp_path / "motor_pd_step.csv")
    cmp = rg.compare_result("motor_pd_step", t0, a, t1, b, rg.load_config(cfg_path)
                            .scenario("motor_pd_step"))
    assert cmp.passed, cmp.report()


def test_rumoca_route_agrees_with_the_scipy_reference(tmp_path):
    """The second independent route gives the same motor_step reference."""
    pytest.importorskip("rumoca")
    cfg_path = tmp_path / rg.TOLERANCE_FILE
    cfg_path.write_text((rg.REFERENCE_DIR / rg.TOLERANCE_FILE).read_text())
    rg.make_reference("motor_step", route="rumoca", ref_dir=tmp_path)
    meta = json.loads((tmp_path / "motor_step.meta.json").read_text())
    assert meta["route"] == "rumoca" and meta["versions"]["rumoca"]
    t0, a = rg.read_csv(rg.REFERENCE_DIR / "motor_step.csv")
    t1, b = rg.read_csv(tmp_path / "motor_step.csv")
    cmp = rg.compare_result("motor_step", t0, a, t1, b,
                            rg.load_config(cfg_path).scenario("motor_step"))
    assert cmp.passed, cmp.report()
