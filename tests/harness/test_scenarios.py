"""Scenario and parameter-set files: schema checks and the repository's files."""
import pytest

from pyharness import scenarios as sc
from pyharness.reference import params as rp

from harness_helpers import MOTOR_SCENARIO, SCENARIO_DIR, write_scenario

SCENARIO_NAMES = ["motor_step", "motor_pd_step", "arm_open_loop", "arm_pd", "arm_ctc",
                  "arm_ctc_ffc", "arm_ctc_ffc_structured", "arm_ctc_ffc_unstructured",
                  # chapter 4: the neural controllers, thesis mode and online mode
                  "arm_otc", "arm_fel", "arm_otc_online", "arm_fel_online",
                  # issue 11: reference compensation and the Lewis controller
                  "arm_rct", "arm_nnlewis",
                  # issue 12: joint-space pick-and-place of the n-joint manipulators
                  "puma560_pd", "puma560_ctc", "scara_pd", "scara_ctc",
                  "puma560_ctc_structured", "scara_ctc_structured",
                  "puma560_ctc_unstructured", "scara_ctc_unstructured",
                  # the thesis's CTC + FFC driving DC motors, and the Cartesian lines
                  "puma560_ctc_ffc", "puma560_ctc_ffc_structured", "puma560_ctc_ffc_unstructured",
                  "scara_ctc_ffc", "scara_ctc_ffc_structured", "scara_ctc_ffc_unstructured",
                  "puma560_line", "scara_line"]


def test_every_thesis_scenario_has_a_valid_file():
    loaded = sc.load_scenarios(SCENARIO_DIR)
    assert sorted(loaded) == sorted(SCENARIO_NAMES)
    assert loaded["motor_step"].fmu == "ArmTracking_Scenarios_MotorStep"
    assert loaded["arm_ctc_ffc_structured"].fmu == "ArmTracking_Scenarios_ArmCTCFFC"
    assert {s.interface for s in loaded.values()} <= {"cs", "me"}


def test_fmu_names_are_in_the_exporter_list():
    known = sc.known_fmu_stems(fmu_dir="/nonexistent")
    if not known:
        pytest.skip("modelica/fmus.toml not present")
    for s in sc.load_scenarios(SCENARIO_DIR).values():
        assert s.fmu in known


def test_parameter_sets_come_from_the_reference_values():
    sets = sc.load_parameter_sets(SCENARIO_DIR)
    acc = sets["table31_accurate_plant"].values
    m, a = rp.MOTOR_ACCURATE, rp.ARM_ACCURATE
    assert acc == {"plant_R": m.R, "plant_L": m.L, "plant_K": m.Km, "plant_Jm": m.Jm,
                   "plant_Bm": m.Bm, "plant_a1": a.a1, "plant_a2": a.a2, "plant_m1": a.m1,
                   "plant_m2": a.m2}
    assert acc["plant_R"] == 4.0 and acc["plant_m2"] == 1.2
    ctrl = sets["table31_inaccurate_controller"].values
    assert ctrl["ctrl_R"] == 3.5 and ctrl["ctrl_a1"] == 0.25 and ctrl["ctrl_r2"] == 220.0
    assert dict(sets["disturbance_unstructured"].values) == {
        "dist_tau1": 2.5, "dist_tau2": 2.0, "dist_startTime": 5.0}


def test_structured_case_applies_sets_in_order():
    sets = sc.load_parameter_sets(SCENARIO_DIR)
    s = sc.load_scenario("arm_ctc_ffc_structured", SCENARIO_DIR)
    values, origin = sc.resolve_parameters(s, sets, overrides={"plant_m1": 2.0})
    assert values["plant_R"] == 4.0 and origin["plant_R"] == "set:table31_accurate_plant"
    assert values["plant_I1"] == 0.098 and origin["plant_I1"] == "set:nominal_arm"
    assert values["ctrl_R"] == 3.5
    assert values["plant_m1"] == 2.0 and origin["plant_m1"] == "override"


@pytest.mark.parametrize("text, match", [
    (MOTOR_SCENARIO.replace('stop_time = 1.0\n', ''), r"key 'stop_time': missing"),
    (MOTOR_SCENARIO.replace('stop_time = 1.0', 'stop_time = "1 s"'),
     r"key 'stop_time': expected a finite number, got string"),
    (MOTOR_SCENARIO.replace('stop_time = 1.0', 'stop_time = -1.0'), r"'stop_time': must be > 0"),
    (MOTOR_SCENARIO.replace('signals = [', 'signals = 3 #['), r"key 'signals': expected a"),
    (MOTOR_SCENARIO.replace('fmu = "HarnessMotor"', 'fmu = "HarnesMotor"'),
     r"key 'fmu': unknown FMU 'HarnesMotor' \(did you mean 'HarnessMotor'\?\)"),
    (MOTOR_SCENARIO + 'interface = "fmi3"\n', r"key 'interface': expected 'cs' or 'me'"),
    (MOTOR_SCENARIO + 'stoptime = 2\n', r"key 'stoptime': unknown key \(did you mean 'stop_time'"),
    (MOTOR_SCENARIO.replace('["nominal"]', '["nominall"]'),
     r"unknown set 'nominall' \(did you mean 'nominal'"),
    (MOTOR_SCENARIO + '[parameters]\nplant_R = "big"\n', r"key 'parameters.plant_R': expected"),
])
def test_schema_errors_name_the_file_and_key(scenario_dir, text, match):
    p = write_scenario(scenario_dir, "bad", text)
    with pytest.raises(sc.SchemaError, match=match) as info:
        sc.load_scenario(p, known_fmus={"HarnessMotor"})
    assert str(p) in str(info.value)


def test_all_problems_in_one_exception(scenario_dir):
    text = MOTOR_SCENARIO.replace('stop_time = 1.0\n', '').replace('fmu = "HarnessMotor"',
                                                                    'fmu = 3')
    p = write_scenario(scenario_dir, "bad", text)
    with pytest.raises(sc.SchemaError) as info:
        sc.load_scenario(p, known_fmus={"HarnessMotor"})
    assert len(info.value.problems) == 2
    assert "2 problems" in str(info.value)
    assert isinstance(info.value, ValueError)


def test_load_scenarios_reports_every_bad_file(scenario_dir):
    write_scenario(scenario_dir, "one", MOTOR_SCENARIO.replace("signals", "signal"))
    write_scenario(scenario_dir, "two", MOTOR_SCENARIO.replace("1.0", "true", 1))
    with pytest.raises(sc.SchemaError) as info:
        sc.load_scenarios(scenario_dir, known_fmus={"HarnessMotor"})
    msg = str(info.value)
    assert "one.toml" in msg and "two.toml" in msg


def test_a_scenario_file_cannot_run_code(scenario_dir, tmp_path):
    marker = tmp_path / "ran"
    p = write_scenario(scenario_dir, "evil",
                       f"__import__('pathlib').Path({str(marker)!r}).touch()\n")
    with pytest.raises(sc.SchemaError, match="not valid TOML"):
        sc.load_scenario(p)
    assert not marker.exists()


def test_unknown_scenario_name_lists_close_names():
    with pytest.raises(FileNotFoundError, match="did you mean 'arm_ctc'"):
        sc.load_scenario("arm_ctcc", SCENARIO_DIR)


def test_parameter_set_file_errors(tmp_path):
    (tmp_path / "parameter_sets.toml").write_text(
        '[a]\nvalues = { x = "1" }\n[b]\nfrom_reference = [{ source = "motor.wrong" }]\n'
        '[c]\nfrom_reference = [{ source = "arm.accurate", only = ["zz"] }]\n')
    with pytest.raises(sc.SchemaError) as info:
        sc.load_parameter_sets(tmp_path)
    msg = str(info.value)
    assert "key 'a.values.x'" in msg
    assert "key 'b.from_reference[0].source'" in msg
    assert "'zz' is not a field of arm.accurate" in msg


def test_a_named_scenario_is_found_in_scenarios_then_in_studies(tmp_path):
    from pyharness.scenarios import DEFAULT_SCENARIO_DIR, STUDY_DIR, load_named_scenario
    assert load_named_scenario("arm_pd").path.parent == DEFAULT_SCENARIO_DIR
    assert load_named_scenario("puma560_fel").path.parent == STUDY_DIR
    # a folder given is the only place looked in
    with pytest.raises(FileNotFoundError, match="no scenario .puma560_fel."):
        load_named_scenario("puma560_fel", tmp_path)
