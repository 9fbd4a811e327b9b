"""Issue 9, point 8: the scenario models share one plant base, unit types carry quantity and
displayUnit, long class descriptions live in Documentation(info=...).

Read from the .mo files as text (the independent front end, tools/check_modelica.py, checks
that they compile; the regression references that they still simulate the same).
"""
import re
from pathlib import Path

import pytest

LIB = Path(__file__).resolve().parents[2] / "modelica" / "ArmTracking"
SCEN = LIB / "Scenarios"
PLANT_DECLS = ("Components.DCMotor motor1(", "Components.IdealGear gear1(",
               "Components.Arm2DOF arm(", "parameter Units.Resistance plant_R")
ARM_SCENARIOS = ["ArmOpenLoop", "ArmPD", "ArmCTC", "ArmCTCFFC", "PartialArmLearning"]
LEARNING_SCENARIOS = ["PartialArmOTC", "PartialArmFEL", "ArmRCT", "ArmNNLewis"]


def _text(name):
    return (SCEN / f"{name}.mo").read_text()


def test_the_plant_block_is_written_once():
    base = _text("PartialArmPlant")
    assert base.splitlines()[1] == "partial model PartialArmPlant"
    for d in PLANT_DECLS:
        assert base.count(d) == 1, d
    for f in SCEN.glob("*.mo"):
        if f.stem == "PartialArmPlant" or f.stem.startswith("Motor"):
            continue  # the motor scenarios have a motor of their own and no arm
        text = f.read_text()
        for d in PLANT_DECLS:
            assert d not in text, f"{f.name} repeats the plant block ({d})"


@pytest.mark.parametrize("name", ARM_SCENARIOS)
def test_each_arm_scenario_extends_the_plant_base(name):
    assert re.search(r"^  extends PartialArmPlant\b", _text(name), re.M), name


@pytest.mark.parametrize("name", LEARNING_SCENARIOS)
def test_each_learning_scenario_extends_the_learning_base(name):
    """Plant, reference and disturbance of the learning scenarios are declared once, in
    PartialArmLearning; none of them repeats the reference or the disturbance."""
    text = _text(name)
    assert re.search(r"^  extends PartialArmLearning;", text, re.M), name
    for d in ("Sources.PickAndPlace", "Sources.DisturbanceStep", "parameter Units.Time ref_"):
        assert d not in text, f"{name} repeats {d}"


def test_the_structured_uncertainty_defaults_are_modifiers_of_the_base():
    for name in ("PartialArmLearning",):
        m = re.search(r"extends PartialArmPlant\(([^;]*)\);", _text(name), re.S)
        mods = dict(x.split("=") for x in re.sub(r"\s", "", m.group(1)).split(","))
        # Table 3.1 'accurate' (section 3.2), typed here from the thesis
        assert mods == {"plant_R": "4", "plant_L": "2.4e-3", "plant_K": "0.053",
                        "plant_Jm": "4.2e-6", "plant_Bm": "1e-3", "plant_a1": "0.35",
                        "plant_a2": "0.30", "plant_m1": "2.3", "plant_m2": "1.2"}


def test_every_unit_type_has_quantity_unit_and_display_unit():
    files = [f for f in (LIB / "Units").glob("*.mo") if f.stem != "package"]
    assert len(files) >= 20
    for f in files:
        m = re.search(r"type (\w+) = Real\(([^)]*)\)", f.read_text())
        assert m and m.group(1) == f.stem, f.name
        attrs = dict(re.findall(r'(?:final )?(\w+)="([^"]*)"', m.group(2)))
        assert set(attrs) == {"quantity", "unit", "displayUnit"}, f.name
    angle = (LIB / "Units" / "Angle.mo").read_text()
    assert 'final unit="rad"' in angle and 'displayUnit="deg"' in angle


def test_class_descriptions_are_short_and_the_long_text_is_documentation():
    for f in sorted(SCEN.glob("*.mo")):
        text = f.read_text()
        m = re.search(r'^(?:partial )?(?:model|package) \w+\s+"([^"]*)"', text, re.M)
        assert m, f.name
        assert len(m.group(1)) <= 110, f"{f.name}: {len(m.group(1))} characters"
        assert 'Documentation(info="<html>' in text, f.name
