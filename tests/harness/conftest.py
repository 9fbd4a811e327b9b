"""Fixtures of the harness tests (helpers live in harness_helpers.py)."""
import shutil
import zipfile

import pytest

from harness_helpers import SCENARIO_DIR, build_fixture_fmu


@pytest.fixture(scope="session")
def fixture_fmu(tmp_path_factory):
    """Path of the hand-written HarnessMotor FMU."""
    return build_fixture_fmu(tmp_path_factory.mktemp("harness_fmu"))


@pytest.fixture(scope="session")
def fixture_fmu_dir(fixture_fmu, tmp_path_factory):
    """An FMU folder where the fixture stands in for the MotorStep FMU."""
    d = tmp_path_factory.mktemp("fixture_fmus")
    # the stand-in says it is MotorStep (the runner refuses an FMU of another model name)
    with zipfile.ZipFile(fixture_fmu) as src, \
            zipfile.ZipFile(d / "ArmTracking_Scenarios_MotorStep.fmu", "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b'modelName="HarnessMotor"',
                                    b'modelName="ArmTracking.Scenarios.MotorStep"')
            dst.writestr(item, data)
    shutil.copy(fixture_fmu, d / "HarnessMotor.fmu")
    return d


@pytest.fixture
def scenario_dir(tmp_path):
    """A scratch scenario folder with the repository's parameter sets."""
    d = tmp_path / "scenarios"
    d.mkdir()
    shutil.copy(SCENARIO_DIR / "parameter_sets.toml", d)
    return d


