"""Runs never overwrite or mix: result names, the per-run write, permissions, reading back."""
import hashlib
import json
import os
import threading

import numpy as np
import pytest

from pyharness import results as rs
from pyharness.cli import main, run_name
from pyharness.errors import ResultError, UsageError

from harness_helpers import MOTOR_SCENARIO, write_scenario


def _result(name, k, n=2000):
    t = np.linspace(0.0, 1.0, n)
    return rs.Result(name, t, {"x": t * k, "y": np.full(n, float(k))}, {"marker": k})


def test_default_run_names():
    assert run_name("arm_pd") == "arm_pd"
    assert run_name("arm_pd", {"plant_m2": 1.1}, ["accurate"]) == "arm_pd+plant_m2=1.1+accurate"
    assert run_name("arm_pd", {"Kp": True}) == "arm_pd+Kp=True"
    long = run_name("arm_pd", {f"p{i}": 1.0 for i in range(20)})
    assert long.startswith("arm_pd+") and len(long) == len("arm_pd+") + 8


def test_variants_never_replace_the_baseline(scenario_dir, fixture_fmu_dir, tmp_path):
    write_scenario(scenario_dir, "good", MOTOR_SCENARIO)
    out = tmp_path / "res"
    common = ["--scenario-dir", str(scenario_dir), "--fmu-dir", str(fixture_fmu_dir),
              "--out", str(out)]
    assert main(["run", "good", *common]) == 0
    base = (out / "good.csv").read_bytes()
    assert main(["run", "good", "--set", "step_v=2", *common]) == 0
    assert main(["run", "good", "--set", "step_v=3", "--name", "mine", *common]) == 0
    assert (out / "good.csv").read_bytes() == base
    assert sorted(p.name for p in out.iterdir()) == [
        "good+step_v=2.csv", "good+step_v=2.json", "good.csv", "good.json",
        "mine.csv", "mine.json"]
    assert json.loads((out / "mine.json").read_text())["overrides"] == {"step_v": 3}


@pytest.mark.parametrize("bad", ["../x", ".hidden", "a/b"])
def test_a_result_name_must_be_a_plain_file_name(bad, capsys):
    assert main(["run", "good", "--name", bad]) == 1
    assert "give a plain file name" in capsys.readouterr().err


def test_an_empty_out_folder_is_refused_by_the_library_too():
    with pytest.raises(UsageError, match="empty folder name"):
        rs.write_results(_result("r", 1), "")


@pytest.mark.parametrize("umask, mode", [(0o022, 0o644), (0o002, 0o664), (0o077, 0o600)])
def test_result_files_get_the_umask_permissions(tmp_path, umask, mode):
    old = os.umask(umask)
    try:
        csv, js = rs.write_results(_result("r", 1), tmp_path)
    finally:
        os.umask(old)
    assert (csv.stat().st_mode & 0o777, js.stat().st_mode & 0o777) == (mode, mode)


def test_the_json_names_the_csv_it_belongs_to(tmp_path):
    csv, js = rs.write_results(_result("r", 1), tmp_path)
    meta = json.loads(js.read_text())
    assert meta["csv_sha256"] == hashlib.sha256(csv.read_bytes()).hexdigest()
    back = rs.read_result("r", tmp_path)
    np.testing.assert_array_equal(back.signals["x"], np.linspace(0, 1, 2000))
    assert back.metadata["marker"] == 1


def test_a_csv_from_another_run_is_detected(tmp_path):
    rs.write_results(_result("r", 1), tmp_path)
    other = tmp_path / "other"
    rs.write_results(_result("r", 2), other)
    (other / "r.csv").replace(tmp_path / "r.csv")  # a JSON of run 1 beside a CSV of run 2
    with pytest.raises(ResultError, match="does not belong to .*r.json"):
        rs.read_result("r", tmp_path)


def test_concurrent_writers_into_one_folder_never_mix(tmp_path):
    # two runs of the same name finish at the same time, over and over; every read sees
    # a CSV and a JSON of the same run
    stop = threading.Event()
    errors = []

    def writer(k):
        while not stop.is_set():
            rs.write_results(_result("r", k), tmp_path)

    def reader():
        for _ in range(150):
            try:
                r = rs.read_result("r", tmp_path)
            except ResultError as exc:
                errors.append(str(exc))
                continue
            if not np.all(r.signals["y"] == r.metadata["marker"]):
                errors.append(f"CSV of run {r.signals['y'][0]} with JSON of "
                              f"{r.metadata['marker']}")
    rs.write_results(_result("r", 0), tmp_path)
    ws = [threading.Thread(target=writer, args=(k,)) for k in (1, 2)]
    for w in ws:
        w.start()
    try:
        reader()
    finally:
        stop.set()
        for w in ws:
            w.join()
    assert errors == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv", "r.json"]


def test_an_unwritable_folder_is_one_line(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if os.access(ro, os.W_OK):
            pytest.skip("running as a user who may write anywhere")
        with pytest.raises(ResultError, match="cannot write the result of 'r'"):
            rs.write_results(_result("r", 1), ro)
    finally:
        ro.chmod(0o700)


def test_to_pandas_keeps_units():
    pd = pytest.importorskip("pandas")
    r = _result("r", 1, n=5)
    r.metadata["units"] = {"x": "rad"}
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == ["time", "x", "y"]
    assert df.attrs["units"] == {"time": "s", "x": "rad", "y": ""}


# ------------------------------------------------------------ units, Parquet

def test_the_json_sidecar_carries_the_unit_of_every_column(tmp_path):
    r = _result("r", 2, n=5)
    r.metadata["units"] = {"x": "rad", "y": "V"}
    rs.write_results(r, tmp_path)
    meta = json.loads((tmp_path / "r.json").read_text())
    assert meta["units"] == {"time": "s", "x": "rad", "y": "V"}
    back = rs.read_result("r", tmp_path)
    assert back.to_pandas().attrs["units"] == {"time": "s", "x": "rad", "y": "V"}


def test_parquet_round_trip_keeps_values_and_units(tmp_path):
    pytest.importorskip("pyarrow")
    import pyarrow.parquet as pq
    r = _result("r", 3, n=7)
    r.metadata["units"] = {"x": "rad", "y": "V"}
    rs.write_results(r, tmp_path, formats=("parquet",))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.json", "r.parquet"]
    # read by pyarrow itself, not by the harness's reader
    table = pq.read_table(tmp_path / "r.parquet")
    assert table.column_names == ["time", "x", "y"]
    assert table.schema.field("x").metadata[b"unit"] == b"rad"
    assert table.schema.field("time").metadata[b"unit"] == b"s"
    np.testing.assert_array_equal(table.column("x").to_numpy(), np.linspace(0, 1, 7) * 3)
    meta = json.loads((tmp_path / "r.json").read_text())
    assert meta["parquet_sha256"] == hashlib.sha256((tmp_path / "r.parquet").read_bytes()
                                                     ).hexdigest()
    assert "csv_sha256" not in meta
    back = rs.read_result("r", tmp_path)
    np.testing.assert_array_equal(back.signals["y"], np.full(7, 3.0))
    assert back.units == {"x": "rad", "y": "V"}


def test_both_formats_and_a_stale_table_removed(tmp_path):
    pytest.importorskip("pyarrow")
    rs.write_results(_result("r", 1, n=5), tmp_path, formats=("csv", "parquet"))
    meta = json.loads((tmp_path / "r.json").read_text())
    assert meta["csv_file"] == "r.csv" and meta["parquet_file"] == "r.parquet"
    rs.write_results(_result("r", 2, n=5), tmp_path)  # CSV only: the old Parquet would mislead
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv", "r.json"]
    assert "parquet_sha256" not in json.loads((tmp_path / "r.json").read_text())


def test_a_parquet_file_from_another_run_is_refused(tmp_path):
    pytest.importorskip("pyarrow")
    rs.write_results(_result("r", 1, n=5), tmp_path, formats=("parquet",))
    other = tmp_path / "other"
    rs.write_results(_result("r", 2, n=5), other, formats=("parquet",))
    os.replace(other / "r.parquet", tmp_path / "r.parquet")
    with pytest.raises(ResultError, match="does not belong to"):
        rs.read_result("r", tmp_path)


@pytest.mark.parametrize("formats, match", [
    (("xlsx",), "give one or both of csv, parquet"),
    ((), "give one or both"),
    (("csv", "csv"), "each once"),
])
def test_bad_formats(tmp_path, formats, match):
    with pytest.raises(UsageError, match=match):
        rs.write_results(_result("r", 1), tmp_path, formats=formats)


def test_parquet_without_pyarrow_is_one_line(tmp_path, monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "pyarrow", None)
    with pytest.raises(UsageError, match="parquet output needs pyarrow"):
        rs.write_results(_result("r", 1), tmp_path, formats=("parquet",))


def test_run_format_parquet_from_the_command_line(scenario_dir, fixture_fmu_dir, tmp_path,
                                                  capsys):
    pytest.importorskip("pyarrow")
    write_scenario(scenario_dir, "good", MOTOR_SCENARIO)
    out = tmp_path / "res"
    assert main(["run", "good", "--scenario-dir", str(scenario_dir), "--fmu-dir",
                 str(fixture_fmu_dir), "--out", str(out), "--format", "csv,parquet"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["good.csv", "good.json", "good.parquet"]
    assert "good.parquet" in capsys.readouterr().out
    a, b = rs.read_csv(out / "good.csv"), rs.read_parquet(out / "good.parquet")
    np.testing.assert_allclose(b[0], a[0], rtol=1e-15)
    assert main(["run", "good", "--scenario-dir", str(scenario_dir), "--fmu-dir",
                 str(fixture_fmu_dir), "--out", str(out), "--format", "hdf5"]) == 1
