"""Table 4.1 is a list of scenarios run through the runner (issue 9, point 1).

References: the Table 3.1 values typed here from the thesis (section 3.2), not read from
the harness's parameter sets.
"""

import inspect

import pytest

from pyharness import scenarios as sc
from pyharness import table41

TABLE31_ACCURATE_PLANT = {"plant_R": 4.0, "plant_L": 2.4e-3, "plant_K": 0.053,
                          "plant_Jm": 4.2e-6, "plant_Bm": 1e-3, "plant_a1": 0.35,
                          "plant_a2": 0.30, "plant_m1": 2.3, "plant_m2": 1.2}
TABLE31_INACCURATE_CONTROLLER = {"ctrl_R": 3.5, "ctrl_L": 1.3e-3, "ctrl_K": 0.047,
                                 "ctrl_a1": 0.25, "ctrl_a2": 0.15, "ctrl_m1": 1.95,
                                 "ctrl_m2": 0.93}


def _load(name):
    sets = sc.load_parameter_sets()
    return sc.load_scenario(sc.DEFAULT_SCENARIO_DIR / f"{name}.toml", parameter_sets=sets), sets


@pytest.mark.parametrize("entry", table41.CONTROLLERS)
def test_every_row_is_a_scenario_recording_what_the_table_needs(entry):
    name, label = entry
    scen, _ = _load(name)
    assert scen.metrics.get("trajectory") == "pick_and_place"
    missing = [s for s in ("qm1", "qm2", "qm1_ref", "qm2_ref", "u_pd1", "u_pd2")
               if s not in scen.signals]
    assert not missing, f"{name} does not record {missing}"
    assert label


def test_structured_row_takes_table31_from_the_parameter_sets():
    scen, sets = _load("arm_ctc_ffc_structured")
    values, origin = sc.resolve_parameters(scen, sets)
    for k, v in {**TABLE31_ACCURATE_PLANT, **TABLE31_INACCURATE_CONTROLLER}.items():
        assert values[k] == pytest.approx(v, rel=1e-12), k
        assert origin[k].startswith("set:"), k


def test_the_table_module_does_not_simulate_by_itself():
    src = inspect.getsource(table41)
    assert "fmpy" not in src and "simulate_fmu" not in src
    assert "4.2e-6" not in src  # Table 3.1 is typed once, in pyharness.reference.params


def test_a_row_may_be_a_bare_scenario_name_and_a_missing_fmu_is_a_row_error(tmp_path):
    rows = table41.table_rows(fmu_dir=tmp_path, controllers=["arm_otc"])
    assert rows[0]["key"] == rows[0]["label"] == "arm_otc"
    assert rows[0]["thesis"] == table41.THESIS_ROWS["arm_otc"]
    assert "ArmTracking_Scenarios_ArmOTC.fmu not found" in rows[0]["error"]
    assert "FAILED" in table41.format_table(rows, "t")


def test_an_unknown_scenario_is_a_row_error_with_close_matches(tmp_path):
    rows = table41.table_rows(controllers=[("arm_ffel", "typo")])
    assert "no scenario 'arm_ffel'" in rows[0]["error"] and "arm_fel" in rows[0]["error"]


def test_structured_row_reproduces_the_static_balance():
    """CTC + FFC under Table 3.1: the elbow hold error is the static balance of gravity on the
    elbow through the controllers' wrong model: e = (h2(q=0) / r2) R / (Kp Km), which the
    thesis's own numbers give as 0.0394 rad (docs/thesis_results.md's note)."""
    fmu = sc.DEFAULT_FMU_DIR / "ArmTracking_Scenarios_ArmCTCFFC.fmu"
    if not fmu.is_file():
        pytest.skip("FMUs not built")
    rows = table41.table_rows(controllers=[table41.CONTROLLERS[0]])
    assert "error" not in rows[0], rows[0].get("error")
    assert rows[0]["ours"][2] == pytest.approx(0.0394, rel=0.02)
