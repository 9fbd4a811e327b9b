"""``pyharness cosim --format``: the same table formats as ``run``, through the one writer."""
import json

import numpy as np
import pytest

from pyharness import results as rs
from pyharness.cli import main


def _cosim(out, *extra):
    return main(["cosim", "arm_pd", "--stop-time", "0.02", "--out", str(out), "--name", "pd",
                 *extra])


def test_cosim_format_csv_and_parquet_hold_the_same_columns_and_units(tmp_path, capsys):
    pytest.importorskip("pyarrow")
    assert _cosim(tmp_path, "--format", "csv,parquet") == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pd.csv", "pd.json", "pd.parquet"]
    printed = capsys.readouterr().out
    assert "pd.csv" in printed and "pd.parquet" in printed and "pd.json" in printed
    t_c, sig_c = rs.read_csv(tmp_path / "pd.csv")
    t_p, sig_p, units_p = rs.read_parquet(tmp_path / "pd.parquet")
    assert list(sig_p) == list(sig_c)  # same columns, same order
    np.testing.assert_allclose(t_p, t_c, rtol=1e-9, atol=0)
    for name in sig_c:  # the CSV keeps 10 significant digits
        np.testing.assert_allclose(sig_p[name], sig_c[name], rtol=1e-9, atol=1e-300)
    meta = json.loads((tmp_path / "pd.json").read_text())
    assert units_p == meta["units"]  # the CSV's units (its JSON) are the Parquet fields'
    assert units_p["time"] == "s" and units_p["q1"] == "rad"
    assert meta["csv_file"] == "pd.csv" and meta["parquet_file"] == "pd.parquet"
    r = rs.read_result("pd", tmp_path)  # the JSON's checksums match both files
    assert r.parquet_path == tmp_path / "pd.parquet"


def test_cosim_format_parquet_alone_writes_no_csv(tmp_path):
    pytest.importorskip("pyarrow")
    assert _cosim(tmp_path, "--format", "parquet") == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["pd.json", "pd.parquet"]
    r = rs.read_result("pd", tmp_path)
    assert r.csv_path is None and r.units["q1"] == "rad"


def test_cosim_unknown_format_is_refused_before_the_run(tmp_path, capsys):
    assert _cosim(tmp_path / "res", "--format", "hdf5") == 1
    assert "give one or both of csv, parquet" in capsys.readouterr().err
    assert not (tmp_path / "res").exists()


def test_run_cosim_refuses_an_unknown_format_before_stepping(tmp_path):
    from pyharness.cosim import run_cosim
    from pyharness.errors import UsageError
    with pytest.raises(UsageError, match="csv, parquet"):
        run_cosim("arm_pd", stop_time=0.02, out_dir=tmp_path, write=True, formats=("xlsx",))
    assert list(tmp_path.iterdir()) == []


def test_cosim_format_on_the_ecos_engine(tmp_path):
    pytest.importorskip("pyarrow")
    assert _cosim(tmp_path, "--engine", "ecos", "--format", "csv,parquet") == 0
    t_c, sig_c = rs.read_csv(tmp_path / "pd.csv")
    t_p, sig_p, units_p = rs.read_parquet(tmp_path / "pd.parquet")
    assert list(sig_p) == list(sig_c) and units_p["q1"] == "rad"
    np.testing.assert_allclose(sig_p["q1"], sig_c["q1"], rtol=1e-9, atol=1e-300)
