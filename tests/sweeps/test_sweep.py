"""Sweeps: designs with known values, failed runs, backends, resume, instance reuse."""
import math
import subprocess
import sys
import warnings

import numpy as np
import pytest

from pyharness import sweep as sw
from pyharness.runner import run_scenario
from pyharness.reference import params as rp

from sweep_helpers import FMU_DIR, REPO

NOMINAL_M1 = rp.PARAMETER_SETS["arm"]["nominal"].m1
NOMINAL_A2 = rp.PARAMETER_SETS["arm"]["nominal"].a2
COMPARED = ("run_id", "status", "error", "scenario", "sample")


def _run(tmp_path, space, name, **kw):
    kw.setdefault("backend", "serial")
    kw.setdefault("scenario_dir", kw.pop("sdir"))
    return sw.run_sweep(kw.pop("scenario", "short_ctc_ffc"), space,
                        out=tmp_path / f"{name}.csv", progress=False, **kw)


# ------------------------------------------------------------------ ranges

@pytest.mark.parametrize("spec, expect", [
    ("±30%", dict(percent=30.0)),
    ("+-12.5%", dict(percent=12.5)),
    ({"percent": 30}, dict(percent=30.0)),
    ([0.1, 0.2], dict(low=0.1, high=0.2)),
    ({"low": 1, "high": 2}, dict(low=1.0, high=2.0)),
    ({"values": [1, 2, 3]}, dict(values=(1.0, 2.0, 3.0))),
])
def test_parse_range(spec, expect):
    r = sw.parse_range("p", spec)
    for k, v in expect.items():
        assert getattr(r, k) == v


@pytest.mark.parametrize("spec", ["30", "±130%", [2, 1], [0, float("inf")],
                                  {"values": []}, {"percent": 3, "low": 1}, "plenty"])
def test_parse_range_refuses(spec):
    with pytest.raises(sw.SweepError, match="parameter 'p'"):
        sw.parse_range("p", spec)


def test_percent_bounds_and_zero_nominal():
    r = sw.parse_range("p", "±30%")
    assert r.bounds(2.0) == pytest.approx((1.4, 2.6))
    assert r.bounds(-2.0) == pytest.approx((-2.6, -1.4))
    with pytest.raises(sw.SweepError, match="non-zero nominal"):
        r.bounds(0.0)


# ------------------------------------------------------------------ designs

def test_grid_sweep_has_the_known_values(tmp_path, sweep_scenario_dir):
    r = _run(tmp_path, {"plant_m1": "±20%", "plant_a2": [0.12, 0.18]}, "grid",
             n=3, method="grid", sdir=sweep_scenario_dir)
    m1 = [NOMINAL_M1 * f for f in (0.8, 1.0, 1.2)]
    a2 = [0.12, 0.15, 0.18]
    expected = [(x, y) for x in m1 for y in a2]  # the last parameter varies fastest
    cols, rows = sw.read_table(r.path)
    assert cols[:6] == list(sw.BASE_COLUMNS)
    assert cols[6:8] == ["plant_m1", "plant_a2"]
    assert [row["run_id"] for row in rows] == list(range(9))
    for row, (x, y) in zip(rows, expected):
        assert row["plant_m1"] == pytest.approx(x, rel=1e-14)
        assert row["plant_a2"] == pytest.approx(y, rel=1e-14)
        assert row["status"] == "ok", row["error"]
        for m in ("qm1_ss_hold", "qm1_ss_move", "qm1_rms", "qm2_rms", "peak_abs_tau1"):
            assert math.isfinite(row[m])
    # the nominal point reproduces a plain runner call (the exact controller model)
    nominal = rows[4]
    ref = run_scenario("short_ctc_ffc", scenario_dir=sweep_scenario_dir, write=False,
                       overrides={"plant_m1": nominal["plant_m1"], "plant_a2": 0.15})
    assert nominal["qm1_rms"] == ref.metadata["metrics"]["motors"]["qm1"]["rms"]
    assert nominal["peak_abs_tau1"] == float(np.max(np.abs(ref.signals["tau1"])))


def test_lhs_sweep_has_the_known_values(tmp_path, sweep_scenario_dir):
    from scipy.stats import qmc
    n, seed = 5, 11
    space = {"plant_m1": "±30%", "plant_a2": [0.12, 0.18], "plant_K": "±10%"}
    r = _run(tmp_path, space, "lhs", n=n, method="lhs", seed=seed, sdir=sweep_scenario_dir)
    try:
        u = qmc.LatinHypercube(3, rng=seed).random(n)
    except TypeError:
        u = qmc.LatinHypercube(3, seed=seed).random(n)
    lo = np.array([0.7 * NOMINAL_M1, 0.12, 0.9 * rp.PARAMETER_SETS["motor"]["nominal"].Km])
    hi = np.array([1.3 * NOMINAL_M1, 0.18, 1.1 * rp.PARAMETER_SETS["motor"]["nominal"].Km])
    expected = lo + u * (hi - lo)
    got = np.array([[row[p] for p in space] for row in r.rows])
    np.testing.assert_allclose(got, expected, rtol=1e-14)
    # Latin hypercube: one sample in each of the n strata of every parameter
    for j in range(3):
        strata = np.floor((got[:, j] - lo[j]) / (hi[j] - lo[j]) * n).astype(int)
        assert sorted(strata) == list(range(n))
    assert all(row["status"] == "ok" for row in r.rows), [row["error"] for row in r.rows]


def test_a_refused_run_is_recorded_and_the_others_succeed(tmp_path, sweep_scenario_dir):
    r = _run(tmp_path, {"plant_Jm": {"values": [3.3e-6, -1e-6, 4.2e-6]}}, "fail",
             method="grid", sdir=sweep_scenario_dir)
    status = [row["status"] for row in r.rows]
    assert status == ["ok", "failed", "ok"]
    bad = r.rows[1]
    assert "refused" in bad["error"] and "plant_Jm" in bad["error"]
    assert "inertia must be > 0" in bad["error"]
    assert bad["qm1_rms"] is None and bad["plant_Jm"] == -1e-6
    _, rows = sw.read_table(r.path)
    assert rows[1]["status"] == "failed" and "inertia must be > 0" in rows[1]["error"]


def test_a_solver_failure_is_recorded(tmp_path, sweep_scenario_dir):
    # a much lighter, shorter arm than the controller's model: CTC+FFC cannot hold it
    r = _run(tmp_path, {"plant_a1": {"values": [0.25, 0.22]},
                        "plant_m1": {"values": [1.365]}}, "solver",
             method="grid", sdir=sweep_scenario_dir, backend="processes", workers=1,
             timeout=60)
    assert r.rows[0]["status"] == "ok"
    if r.rows[1]["status"] == "ok":
        pytest.skip("this plant no longer makes the FMU's solver fail")
    assert r.rows[1]["error"].startswith(("simulation failed", "timeout"))
    assert "short_ctc_ffc" in r.rows[1]["error"] or "timeout" in r.rows[1]["error"]


def test_unknown_parameter_stops_the_sweep_before_any_run(tmp_path, sweep_scenario_dir):
    out = tmp_path / "unknown.csv"
    with pytest.raises(sw.SweepError, match="plant_m1"):
        sw.run_sweep("short_ctc_ffc", {"plant_mass1": "±10%"}, n=2, backend="serial",
                     scenario_dir=sweep_scenario_dir, out=out)
    assert not out.exists()
    with pytest.raises(sw.SweepError, match="metric 'qm3_rms'"):
        sw.run_sweep("short_ctc_ffc", {"plant_m1": "±10%"}, n=2, backend="serial",
                     metrics=["qm3_rms"], scenario_dir=sweep_scenario_dir, out=out)
    with pytest.raises(sw.SweepError, match="backend"):
        sw.run_sweep("short_ctc_ffc", {"plant_m1": "±10%"}, n=2, backend="threads",
                     scenario_dir=sweep_scenario_dir, out=out)


# ------------------------------------------------------------------ backends

def test_processes_dask_and_serial_give_the_same_table(tmp_path, sweep_scenario_dir):
    pytest.importorskip("dask.distributed")
    from dask.distributed import Client, LocalCluster
    space = {"plant_m1": "±30%", "plant_R": "±30%", "plant_Jm": {"values": [3.3e-6, -1.0]}}
    kw = dict(n=6, method="lhs", seed=5, sdir=sweep_scenario_dir,
              scenario=["short_ctc_ffc", "short_pd"])
    serial = _run(tmp_path, space, "serial", **kw)
    procs = _run(tmp_path, space, "procs", backend="processes", workers=2, **kw)
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        dask = _run(tmp_path, space, "dask", backend="dask", client=client, **kw)
    assert len(serial.rows) == 12
    assert {row["status"] for row in serial.rows} == {"ok", "failed"}
    for other in (procs, dask):
        assert other.columns == serial.columns
        for a, b in zip(serial.rows, other.rows):
            for c in serial.columns:
                if c != "wall_time":
                    assert a[c] == b[c], (c, a, b)
        # the table read back equals the returned rows
        _, rows = sw.read_table(other.path)
        assert [r["run_id"] for r in rows] == list(range(12))
    assert len(procs.workers) == 2 and len(dask.workers) == 2


# ------------------------------------------------------------------ resume

class _Stop(KeyboardInterrupt):
    pass


def test_interrupted_sweep_resumes_without_redoing_runs(tmp_path, sweep_scenario_dir):
    space = {"plant_m1": "±30%", "plant_K": "±30%"}
    kw = dict(n=8, method="lhs", seed=2, sdir=sweep_scenario_dir)
    seen = []

    def stop_after_three(row):
        seen.append(row["run_id"])
        if len(seen) == 3:
            raise _Stop

    with pytest.raises(_Stop):
        _run(tmp_path, space, "resume", callback=stop_after_three, **kw)
    _, first = sw.read_table(tmp_path / "resume.csv")
    assert [r["run_id"] for r in first] == [0, 1, 2]

    redone = []
    r = _run(tmp_path, space, "resume", callback=lambda row: redone.append(row["run_id"]),
             **kw)
    assert redone == [3, 4, 5, 6, 7]
    assert (r.skipped, r.executed, r.pending) == (3, 5, 0)
    _, rows = sw.read_table(r.path)
    assert [x["run_id"] for x in rows] == list(range(8))
    for a, b in zip(first, rows[:3]):
        assert a == b  # same wall_time: not run again

    # a third call has nothing to do
    again = _run(tmp_path, space, "resume", **kw)
    assert (again.skipped, again.executed) == (8, 0)
    assert sw.read_table(r.path)[1] == rows


def test_resume_with_processes_and_max_runs(tmp_path, sweep_scenario_dir):
    space = {"plant_m2": "±30%"}
    kw = dict(n=6, method="lhs", seed=4, sdir=sweep_scenario_dir, backend="processes")
    part = _run(tmp_path, space, "chunks", max_runs=2, **kw)
    assert (part.executed, part.pending) == (2, 4)
    done = {r["run_id"]: r["wall_time"] for r in part.rows}
    rest = _run(tmp_path, space, "chunks", **kw)
    assert (rest.skipped, rest.executed, rest.pending) == (2, 4, 0)
    for r in rest.rows:
        if r["run_id"] in done:
            assert r["wall_time"] == done[r["run_id"]]


def test_cut_off_last_line_and_changed_design(tmp_path, sweep_scenario_dir):
    space = {"plant_m1": "±30%"}
    kw = dict(n=4, method="lhs", seed=1, sdir=sweep_scenario_dir)
    r = _run(tmp_path, space, "cut", **kw)
    text = r.path.read_text()
    lines = text.splitlines(keepends=True)
    # the process died while writing the last row
    r.path.write_text("".join(lines[:-1]) + lines[-1][:15])
    again = _run(tmp_path, space, "cut", **kw)
    assert (again.skipped, again.executed) == (3, 1)
    assert r.path.read_text().count("\n") == 5

    # another seed is another design: the table is refused and left as it was ...
    before = r.path.read_bytes()
    with pytest.raises(sw.SweepError, match=r"4 of its 4 row\(s\) belong to another "
                                            r"design.*--restart.*cut\.csv\.bak"):
        _run(tmp_path, space, "cut", n=4, method="lhs", seed=9, sdir=sweep_scenario_dir)
    assert r.path.read_bytes() == before
    # ... unless told to restart, which keeps the old table as a backup
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        other = _run(tmp_path, space, "cut", n=4, method="lhs", seed=9,
                     sdir=sweep_scenario_dir, restart=True)
    assert any(issubclass(x.category, sw.SweepWarning) for x in w)
    assert (other.skipped, other.executed) == (0, 4)
    assert len(sw.read_table(r.path)[1]) == 4
    assert r.path.with_name("cut.csv.bak").read_bytes() == before
    # a second restart does not overwrite the first backup
    with pytest.warns(sw.SweepWarning, match="kept in .*cut\\.csv\\.\\d{8}T\\d{6}\\.bak"):
        _run(tmp_path, space, "cut", n=4, method="lhs", seed=1, sdir=sweep_scenario_dir,
             restart=True)
    assert r.path.with_name("cut.csv.bak").read_bytes() == before
    assert len(list(tmp_path.glob("cut.csv.*.bak"))) == 1


def test_retry_failed(tmp_path, sweep_scenario_dir):
    space = {"plant_Jm": {"values": [3.3e-6, -1e-6]}}
    kw = dict(method="grid", sdir=sweep_scenario_dir)
    _run(tmp_path, space, "retry", **kw)
    assert _run(tmp_path, space, "retry", **kw).executed == 0
    r = _run(tmp_path, space, "retry", retry_failed=True, **kw)
    assert r.executed == 1 and r.rows[1]["status"] == "failed"


# ------------------------------------------------------------------ instance reuse

def test_200_runs_in_one_worker_reuse_one_instance(tmp_path, sweep_scenario_dir):
    values = list(np.linspace(1.0, 2.5, 200))
    r = _run(tmp_path, {"plant_m1": {"values": values}}, "reuse", method="grid",
             backend="processes", workers=1, sdir=sweep_scenario_dir)
    assert len(r.rows) == 200 and r.n_ok == 200
    (pid, info), = r.workers.items()
    assert info["runs"] == 200
    assert len(info["instances"]) == 1  # one FMU instance, reset between runs


def test_serial_worker_cache_holds_one_instance(tmp_path, sweep_scenario_dir):
    sw.worker_clear_cache()
    r = _run(tmp_path, {"plant_m2": {"values": list(np.linspace(0.7, 1.2, 50))}}, "cache",
             method="grid", sdir=sweep_scenario_dir, scenario="tiny_ctc_ffc")
    assert r.n_ok == 50
    stats = sw.worker_stats()
    (inst,) = [i for i in stats["instances"] if i["fmu"].endswith("ArmCTCFFC.fmu")]
    assert (inst["runs"], inst["created"]) == (50, 1)
    assert stats["vmhwm_kb"] > 0
    assert sw.worker_clear_cache() == 1


def test_reused_instance_gives_the_fresh_instance_result(sweep_scenario_dir, tmp_path):
    # reset() must leave nothing behind: compare with a run on a new instance each time
    vals = [1.5, 2.2, 1.8]
    r = _run(tmp_path, {"plant_m1": {"values": vals}}, "fresh", method="grid",
             sdir=sweep_scenario_dir)
    for row in r.rows:
        ref = run_scenario("short_ctc_ffc", scenario_dir=sweep_scenario_dir, write=False,
                           overrides={"plant_m1": row["plant_m1"]})
        for motor in ("qm1", "qm2"):
            m = ref.metadata["metrics"]["motors"][motor]
            assert row[f"{motor}_rms"] == m["rms"]
            assert row[f"{motor}_ss_move"] == m["ss_move"]


# ------------------------------------------------------------------ files and CLI

def _write_sweep(path, sdir, extra=""):
    path.write_text(f"""
description = "test"
scenario = "short_ctc_ffc"
method = "grid"
samples = 2
metrics = ["qm1_rms", "qm2_ss_hold", "peak_abs_tau2", "final_qm1"]
{extra}
[parameters]
plant_m2 = "±10%"
plant_L = {{ values = [1.3e-3, 2.4e-3] }}
""")
    return path


def test_sweep_file_and_cli(tmp_path, sweep_scenario_dir):
    f = _write_sweep(tmp_path / "small.toml", sweep_scenario_dir)
    spec = sw.load_sweep(f)
    assert spec.scenarios == ("short_ctc_ffc",) and spec.method == "grid"
    out = tmp_path / "cli.csv"
    p = subprocess.run([sys.executable, "-m", "pyharness", "sweep", str(f), "--backend",
                        "serial", "--out", str(out), "--scenario-dir",
                        str(sweep_scenario_dir), "--fmu-dir", str(FMU_DIR)],
                       cwd=REPO, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "4 runs" in p.stdout and "4 ok" in p.stdout
    cols, rows = sw.read_table(out)
    assert cols[-4:] == ["qm1_rms", "qm2_ss_hold", "peak_abs_tau2", "final_qm1"]
    assert [r["plant_L"] for r in rows] == [1.3e-3, 2.4e-3, 1.3e-3, 2.4e-3]


@pytest.mark.parametrize("extra, match", [
    ('method = "sobol"', "method"),
    ("samples = 0", "samples"),
    ("bogus = 1", "key 'bogus': unknown key"),
    ("sampels = 3", r"key 'sampels': unknown key \(did you mean 'samples'"),
    ("timeout = -1", "timeout"),
])
def test_bad_sweep_files(tmp_path, sweep_scenario_dir, extra, match):
    f = _write_sweep(tmp_path / "bad.toml", sweep_scenario_dir, extra)
    with pytest.raises(sw.SweepError, match=match):
        sw.load_sweep(f)


def test_cli_reports_a_bad_parameter_name(tmp_path, sweep_scenario_dir):
    f = tmp_path / "typo.toml"
    f.write_text('scenario = "short_ctc_ffc"\nsamples = 2\n[parameters]\nplant_r = "±5%"\n')
    p = subprocess.run([sys.executable, "-m", "pyharness", "sweep", str(f), "--backend",
                        "serial", "--out", str(tmp_path / "typo.csv"), "--scenario-dir",
                        str(sweep_scenario_dir)],
                       cwd=REPO, capture_output=True, text=True, timeout=300)
    assert p.returncode == 1
    assert "unknown parameter 'plant_r'" in p.stderr and "close matches" in p.stderr
    assert "nominal" not in p.stderr  # one message per problem
    assert not (tmp_path / "typo.csv").exists()


def test_repository_sweep_files_parse():
    files = sorted((REPO / "sweeps").glob("*.toml"))
    assert files
    for f in files:
        spec = sw.load_sweep(f)
        assert spec.ranges


def test_the_10k_fel_sweep_spans_table_3_1():
    """sweeps/fel_table31_10k.toml: each plant parameter between Table 3.1's two values
    (pyharness.reference.params, the thesis's numbers typed once), 10,000 LHS samples."""
    from pyharness.reference import params as rp
    spec = sw.load_sweep(REPO / "sweeps" / "fel_table31_10k.toml")
    assert spec.method == "lhs" and spec.samples == 10_000
    pairs = {"plant_m1": "m1", "plant_m2": "m2", "plant_a1": "a1", "plant_a2": "a2"}
    want = {k: (getattr(rp.ARM_NOMINAL, a), getattr(rp.ARM_ACCURATE, a)) for k, a in pairs.items()}
    motor = {"plant_R": "R", "plant_L": "L", "plant_K": "Km"}
    want.update({k: (getattr(rp.MOTOR_NOMINAL, a), getattr(rp.MOTOR_ACCURATE, a))
                 for k, a in motor.items()})
    got = {r.name: (r.low, r.high) for r in spec.ranges}
    assert got == {k: (min(v), max(v)) for k, v in want.items()}
