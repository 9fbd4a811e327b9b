"""Helpers of the sweep tests (kept out of conftest.py, whose module name is shared)."""
import re
import shutil
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = REPO / "fmus"
SCENARIOS = REPO / "scenarios"
CTC_FFC_FMU = FMU_DIR / "ArmTracking_Scenarios_ArmCTCFFC.fmu"


def shortened(src, dst, stop_time, output_interval):
    """Copy a scenario file with another stop time and output interval."""
    text = Path(src).read_text()
    text = re.sub(r"(?m)^stop_time\s*=.*$", f"stop_time = {stop_time!r}", text)
    text = re.sub(r"(?m)^output_interval\s*=.*$", f"output_interval = {output_interval!r}",
                  text)
    Path(dst).write_text(text)


