"""Fixtures of the sweep tests: shortened copies of the thesis scenarios.

The sweeps run the real FMUs of ``fmus/`` (skipped when they are not built),
on scenario files shortened to one hold and one move so that a test run takes
tens of milliseconds instead of a second.
"""
import shutil

import pytest

from sweep_helpers import CTC_FFC_FMU, SCENARIOS, shortened


@pytest.fixture(scope="session")
def sweep_scenario_dir(tmp_path_factory):
    """Scenario folder: ``short_ctc_ffc`` (2.6 s: one hold, one move), ``tiny_ctc_ffc``
    (0.2 s) and ``short_pd`` (2.6 s), with the repository's parameter sets."""
    if not CTC_FFC_FMU.is_file():
        pytest.skip("fmus/ not built (run `make fmus`)")
    d = tmp_path_factory.mktemp("sweep_scenarios")
    shutil.copy(SCENARIOS / "parameter_sets.toml", d)
    shortened(SCENARIOS / "arm_ctc_ffc.toml", d / "short_ctc_ffc.toml", 2.6, 0.01)
    shortened(SCENARIOS / "arm_ctc_ffc.toml", d / "tiny_ctc_ffc.toml", 0.2, 0.01)
    shortened(SCENARIOS / "arm_pd.toml", d / "short_pd.toml", 2.6, 0.01)
    return d
