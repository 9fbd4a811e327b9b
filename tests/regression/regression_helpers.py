"""Shared helpers of the regression tests (not a conftest: module names must not clash
with other test folders' helpers)."""
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = REPO / "fmus"


def require_fmu(stem):
    """Path of fmus/STEM.fmu, or skip when `make fmus` has not built it."""
    p = FMU_DIR / f"{stem}.fmu"
    if not p.is_file():
        pytest.skip(f"fmus/{stem}.fmu not built (run `make fmus`)")
    return p
