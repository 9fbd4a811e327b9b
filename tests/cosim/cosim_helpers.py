"""Fixtures of the co-simulation tests.

The FMUs come from ``make fmus`` (modelica/fmus.toml lists the CoSimulation
classes); a missing one is a failure, since the classes must be exportable.
"""
import shutil
import sys
import zipfile
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
FMU_DIR = REPO / "fmus"
COSIM_DIR = REPO / "cosim"

PLANT = "ArmTracking_CoSimulation_ArmPlant"
PD_CTRL = "ArmTracking_CoSimulation_PDController"
CTC_CTRL = "ArmTracking_CoSimulation_CTCController"
CTC_SINGLE = "ArmTracking_CoSimulation_ArmCTCRefAccel"
PD_SINGLE = "ArmTracking_Scenarios_ArmPD"


def fmu_path(stem):
    """Path of a built FMU; fails the test when it is missing."""
    p = FMU_DIR / f"{stem}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} is missing: run `make fmus` first")
    return p


@pytest.fixture(scope="session")
def me_only_fmu(tmp_path_factory):
    """A copy of the PD controller FMU whose model description drops the CS interface."""
    src = fmu_path(PD_CTRL)
    dst = tmp_path_factory.mktemp("me_only") / "MEOnly.fmu"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                start = text.index("<CoSimulation")
                end = text.index(">", start) + 1
                if text[end - 2] != "/":  # <CoSimulation ...> ... </CoSimulation>
                    end = text.index("</CoSimulation>", end) + len("</CoSimulation>")
                data = (text[:start] + text[end:]).encode()
            zout.writestr(item, data)
    return dst


@pytest.fixture(scope="session")
def harness_motor_fmu(tmp_path_factory):
    """The harness tests' hand-written motor FMU (CS; fails when |i| > i_max)."""
    sys.path.insert(0, str(REPO / "tests" / "harness"))
    try:
        from harness_helpers import build_fixture_fmu
    finally:
        sys.path.pop(0)
    return build_fixture_fmu(tmp_path_factory.mktemp("harness_motor"))
