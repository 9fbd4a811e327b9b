"""notebooks/sweeps.ipynb runs from top to bottom and writes its table."""
import json
import sys
import time

import pytest

from sweep_helpers import CTC_FFC_FMU, REPO

NOTEBOOK = REPO / "notebooks" / "sweeps.ipynb"


@pytest.fixture
def venv_kernel(tmp_path, monkeypatch):
    """A ``python3`` kernelspec running this interpreter, searched first.

    Whatever kernels the user has installed, the notebook runs in the venv
    the tests run in (and a fresh venv made from requirements.txt works).
    """
    d = tmp_path / "jupyter" / "kernels" / "python3"
    d.mkdir(parents=True)
    (d / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (test venv)", "language": "python"}))
    monkeypatch.setenv("JUPYTER_PATH", str(tmp_path / "jupyter"))
    return "python3"


def test_sweeps_notebook_runs(tmp_path, monkeypatch, venv_kernel):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    if not CTC_FFC_FMU.is_file():
        pytest.skip("fmus/ not built (run `make fmus`)")
    out = tmp_path / "out"
    monkeypatch.setenv("PYHARNESS_SWEEP_OUT", str(out))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(nb, kernel_name=venv_kernel, timeout=240,
                                     resources={"metadata": {"path": str(NOTEBOOK.parent)}})
    t0 = time.perf_counter()
    client.execute()  # raises CellExecutionError on the first failing cell
    elapsed = time.perf_counter() - t0
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
    from pyharness.sweep import read_table
    cols, rows = read_table(out / "notebook_plant_uncertainty.csv")
    assert {"run_id", "status", "plant_m1", "qm1_ss_hold", "qm2_ss_move"} <= set(cols)
    scen = {r["scenario"] for r in rows}
    assert "arm_ctc_ffc" in scen
    assert len(rows) == 8 * len(scen)
    assert sum(r["status"] == "ok" for r in rows) >= len(rows) // 2
    assert (out / "notebook_plant_uncertainty.png").stat().st_size > 10_000
    # the figure and the tables were displayed
    kinds = {o.get("output_type") for c in nb.cells if c.cell_type == "code"
             for o in c.get("outputs", [])}
    assert "display_data" in kinds
    print(f"notebook executed in {elapsed:.1f} s")
