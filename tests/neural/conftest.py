"""The neural FMUs of a session: those `make fmus` built and are up to date, else built here."""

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
    "otc_lm": "ArmTracking.Scenarios.ArmOTCLM",
    "rct_training": "ArmTracking.Examples.RCTTraining",
    "lewis_rates": "ArmTracking.Examples.NNLewisRates",
    "rct": "ArmTracking.Scenarios.ArmRCT",
    "nnlewis": "ArmTracking.Scenarios.ArmNNLewis",
}

FMU_DIR = REPO / "fmus"


@pytest.fixture(scope="session")
def neural_fmus(tmp_path_factory):
    """Path of each FMU of :data:`MODELS`.

    An FMU of the model list (``modelica/fmus.toml``) is taken from ``fmus/`` when its build stamp
    says the project's own exporter made it from the present sources and exporter code (the test
    that `make fmus` uses to skip it); any other is built into a session folder, as are models
    outside the list. The tests need every FMU in one folder (the study scenarios are run from a
    folder), so a session that must build one builds the others there too only if they are not
    up to date either: a mixed set is copied (a copy costs milliseconds, a build seconds)."""
    import shutil

    from pyharness.exporter import build_fmu
    from pyharness.exporter.pipeline import is_up_to_date, read_model_list
    listed = {e.class_name: e for e in read_model_list()}
    fresh = {k for k, cls in MODELS.items()
             if cls in listed and is_up_to_date(listed[cls], FMU_DIR, "builtin")}
    if len(fresh) == len(MODELS):
        return {k: FMU_DIR / f"{listed[cls].identifier}.fmu" for k, cls in MODELS.items()}
    out = tmp_path_factory.mktemp("neural_fmus")
    paths = {}
    for k, cls in MODELS.items():
        ident = cls.replace(".", "_")
        if k in fresh:
            paths[k] = Path(shutil.copy2(FMU_DIR / f"{ident}.fmu", out / f"{ident}.fmu"))
        else:
            paths[k] = Path(build_fmu(str(REPO / "modelica/ArmTracking/package.mo"), cls,
                                      str(out)))
    return paths
