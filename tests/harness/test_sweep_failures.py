"""Issue 9, point 7: a failed sweep run says whether the controller diverged (states
growing) or the solver gave up, and carries the FMU log, on every backend.

The fixture motor (harness_motor.c) is made unstable by a viscous friction below
-K^2/R (eigenvalue 119 1/s at Bm = -1e-3 N.m.s: see test_runner.py), and stopped in bounds
by its fuse (i_max 0.3 A with a 2 N.m load reversing the current).
"""
import pytest

from pyharness import sweep as sw

from harness_helpers import MOTOR_SCENARIO, write_scenario


def _sweep(scenario_dir, fmu_dir, out, backend, values, fixed=None):
    # the stand-in of fixture_fmu_dir named as the MotorStep FMU the sweep knows
    write_scenario(scenario_dir, "motor", MOTOR_SCENARIO.replace(
        'fmu = "HarnessMotor"', 'fmu = "ArmTracking_Scenarios_MotorStep"'))
    return sw.run_sweep("motor", {"plant_Bm": {"values": values}}, method="grid",
                        backend=backend, workers=1, out=out, scenario_dir=scenario_dir,
                        fmu_dir=fmu_dir, progress=False, fixed=fixed, timeout=120,
                        metrics=["final_theta_m"])


@pytest.mark.parametrize("backend", ["serial", "processes", "dask"])
def test_a_diverging_run_is_named_so_with_its_fmu_log(scenario_dir, fixture_fmu_dir, tmp_path,
                                                      backend):
    r = _sweep(scenario_dir, fixture_fmu_dir, tmp_path / "div.csv", backend, [1e-4, -1e-3])
    ok, bad = r.rows
    assert ok["status"] == "ok" and bad["status"] == "failed"
    err = bad["error"]
    assert err.startswith("simulation failed (diverged)"), err
    assert "grew from at most" in err
    log = tmp_path / "div.logs" / f"run{bad['run_id']}.log"
    assert f"FMU log ({log})" in err and "exceeds i_max" in err
    assert "exceeds i_max = 100 A" in log.read_text()
    # a run that succeeded leaves no log behind
    assert sorted(p.name for p in log.parent.iterdir()) == [log.name]
    _, rows = sw.read_table(r.path)
    assert rows[1]["error"] == err


def test_a_bounded_run_the_model_stops_is_the_solver_giving_up(scenario_dir, fixture_fmu_dir,
                                                               tmp_path):
    r = _sweep(scenario_dir, fixture_fmu_dir, tmp_path / "fuse.csv", "serial", [1e-4],
               fixed={"i_max": 0.3, "load_tau": 2.0})
    err = r.rows[0]["error"]
    assert err.startswith("simulation failed (solver gave up)"), err
    assert "no recorded signal was growing" in err and "exceeds i_max = 0.3 A" in err


def test_a_sweep_without_failures_leaves_no_log_folder(scenario_dir, fixture_fmu_dir, tmp_path):
    _sweep(scenario_dir, fixture_fmu_dir, tmp_path / "fine.csv", "serial", [1e-4, 2e-4])
    assert not (tmp_path / "fine.logs").exists()


def test_a_lost_worker_reports_the_log_it_wrote(tmp_path):
    """A timeout kills the worker in its FMU call: the parent reads the log file the
    worker was writing."""
    log = tmp_path / "s.logs" / "run3.log"
    log.parent.mkdir()
    log.write_text("Warning logStatusWarning: step size shrinking\n"
                   "Warning logStatusWarning: step size 1e-14 at t = 0.7\n")
    task = {"run_id": 3, "sample": 3, "scenario": "x", "values": {"p": 1.0}, "params": ["p"],
            "metrics": ["m"], "log_path": str(log)}
    row = sw._failed_row(task, "timeout: no result after 5 s (worker killed)", 5.0)
    assert row["error"].startswith("timeout: no result after 5 s")
    assert f"FMU log ({log}): Warning logStatusWarning: step size shrinking | " in row["error"]
    log.unlink()
    row = sw._failed_row(task, "worker process died during this run (exit code -9)", 1.0)
    assert "FMU log: (none written before the worker was lost)" in row["error"]


def test_a_remote_workers_published_log_is_quoted(tmp_path):
    """On a cluster of other machines the log file is not readable here: the row quotes
    the lines the worker published before it ended."""
    task = {"run_id": 4, "sample": 4, "scenario": "x", "values": {"p": 1.0}, "params": ["p"],
            "metrics": ["m"], "log_path": str(tmp_path / "elsewhere" / "run4.log")}
    row = sw._failed_row(task, "worker died during this run", 1.0,
                         remote_log=["Warning a", "Warning b", "Error c", "Error d"])
    assert "FMU log (on the worker" in row["error"]
    assert row["error"].endswith("Warning b | Error c | Error d")


@pytest.mark.parametrize("ends", [False, True], ids=["publishes", "publishes_then_exits"])
def test_a_hung_dask_worker_publishes_its_log_to_the_client(tmp_path, ends):
    """Through a real scheduler: the watchdog's event reaches the client, also when the
    worker process ends right after it (the timeout's path)."""
    import logging

    from dask.distributed import Client, LocalCluster
    log = tmp_path / "run7.log"
    log.write_text("Warning logStatusWarning: step size 1e-14 at t = 0.7\n")
    task = {"run_id": 7, "log_path": str(log)}
    with LocalCluster(n_workers=1, processes=True, threads_per_worker=1,
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        if ends:
            fut = client.submit(sw._end_hung_worker, task, pure=False)
        else:
            fut = client.submit(sw._end_hung_worker, task, None, lambda code: None, 0.2,
                                pure=False)
        try:
            fut.result(timeout=60)
        except Exception:  # the worker ended: KilledWorker or a lost connection
            assert ends
        lines = None
        import time
        for _ in range(50):
            lines = sw._published_log(client, 7)
            if lines:
                break
            time.sleep(0.1)
    assert lines == ["Warning logStatusWarning: step size 1e-14 at t = 0.7"]
