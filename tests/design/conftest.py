# Make the repository root importable when pytest is started as `pytest`
# (not `python -m pytest`) and no project configuration sets pythonpath.
import pathlib
import sys

_ROOT = str(pathlib.Path(__file__).resolve().parents[2])
if _ROOT not in sys.path:
    sys.path.insert(0, _ROOT)
