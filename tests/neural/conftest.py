"""Builds the neural FMUs once per session with the project's exporter."""

from pathlib import Path
import sys

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))

MODELS = {
    "training": "ArmTracking.Examples.PerceptronTraining",
    "lm_training": "ArmTracking.Examples.PerceptronLMTraining",
    "otc": "ArmTracking.Scenarios.ArmOTC",
    "fel": "ArmTracking.Scenarios.ArmFEL",
    "otc_online": "ArmTracking.Scenarios.ArmOTCOnline",
    "fel_online": "ArmTracking.Scenarios.ArmFELOnline",
    "fel_lm": "ArmTracking.Scenarios.ArmFELLM",
    "rct_training": "ArmTracking.Examples.RCTTraining",
    "lewis_rates": "ArmTracking.Examples.NNLewisRates",
    "rct": "ArmTracking.Scenarios.ArmRCT",
    "nnlewis": "ArmTracking.Scenarios.ArmNNLewis",
}


@pytest.fixture(scope="session")
def neural_fmus(tmp_path_factory):
    """Path of each FMU of :data:`MODELS`, built into a session folder."""
    from pyharness.exporter import build_fmu
    out = tmp_path_factory.mktemp("neural_fmus")
    return {k: Path(build_fmu(str(REPO / "modelica/ArmTracking/package.mo"), cls, str(out)))
            for k, cls in MODELS.items()}
