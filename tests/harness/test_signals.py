"""Any signal, any comparison: list what a scenario can record, record it, plot it,
compare two runs with the regression's tube."""
import numpy as np
import pytest
from matplotlib.lines import Line2D

from pyharness import plots
from pyharness import results as rs
from pyharness.cli import main

from harness_helpers import MOTOR_SCENARIO, VARIABLES, write_scenario

# the fixture motor's steady no-load speed, from its equations (as in test_runner.py)
R, K, BM, V = 3.5, 0.047, 1e-4, 1.0
W_NO_LOAD = K * V / (R * BM + K * K)


@pytest.fixture
def good(scenario_dir):
    write_scenario(scenario_dir, "good", MOTOR_SCENARIO)
    return scenario_dir


def _dirs(sdir, fdir):
    return ["--scenario-dir", str(sdir), "--fmu-dir", str(fdir)]


def test_list_signals_shows_every_recordable_variable(good, fixture_fmu_dir, capsys):
    assert main(["list", "good", "--signals", *_dirs(good, fixture_fmu_dir)]) == 0
    out = capsys.readouterr().out
    # every Real output and local variable of the fixture's model description, with unit
    expected = [v for v in VARIABLES if v[2] in ("output", "local")]
    assert f"{len(expected)} recordable variables" in out
    lines = {ln.replace("*", " ").split()[0]: ln for ln in out.splitlines()[3:] if ln.strip()}
    for name, _, causality, *_rest in expected:
        unit, description = _rest[3], _rest[4]
        assert f"[{unit}]" in lines[name] and causality in lines[name], name
        assert description in lines[name]
    assert lines["w_m"].startswith("  *") and lines["motor.w"].startswith("   ")
    assert "plant_R" not in lines  # a parameter is not a signal


def test_list_signals_needs_a_scenario(capsys):
    assert main(["list", "--signals"]) == 1
    assert "list --signals needs a SCENARIO" in capsys.readouterr().err


def test_run_records_other_signals_to_another_stop_time(good, fixture_fmu_dir, tmp_path):
    out = tmp_path / "res"
    assert main(["run", "good", "--signals", "motor.w,i_a", "--stop-time", "0.45",
                 "--out", str(out), *_dirs(good, fixture_fmu_dir)]) == 0
    (csv,) = out.glob("*.csv")
    assert csv.name == "good+stop_time=0.45+signals=motor.w,i_a.csv"
    r = rs.read_result(csv.stem, out)
    assert list(r.signals) == ["motor.w", "i_a"]
    assert r.time[-1] == pytest.approx(0.45)
    assert r.signals["motor.w"][-1] == pytest.approx(W_NO_LOAD, rel=1e-3)


@pytest.mark.parametrize("extra, message", [
    (["--signals", "motor.ww"], "unknown signal 'motor.ww' (close matches: 'motor.w'"),
    (["--stop-time", "-1"], "stop time -1.0 must be a number after the start time"),
])
def test_run_signal_and_stop_time_errors(good, fixture_fmu_dir, tmp_path, capsys, extra,
                                         message):
    assert main(["run", "good", *extra, "--out", str(tmp_path), *_dirs(good, fixture_fmu_dir)]) == 1
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def _two_runs(d, offset):
    t = np.linspace(0.0, 2.0, 401)
    base = {"x": np.sin(3 * t), "e": 0.5 * np.exp(-5 * t)}
    rs.write_results(rs.Result("a", t, base, {"units": {"x": "rad", "e": "rad"}}), d)
    moved = {"x": base["x"] + offset, "e": base["e"]}
    rs.write_results(rs.Result("b", t, moved, {"units": {"x": "rad", "e": "rad"}}), d)
    return t, base, moved


def test_signal_figure_carries_the_data_of_every_run(tmp_path):
    t, base, moved = _two_runs(tmp_path, 0.1)
    data = {r: plots.load_result(r, tmp_path) for r in ("a", "b")}
    fig = plots.signal_figure(["x", "e"], data, tmin=0.5, tmax=1.5)
    ax_x, ax_e = fig.axes
    lines = {ln.get_label(): ln for ln in ax_x.get_lines() if isinstance(ln, Line2D)}
    keep = (t >= 0.5) & (t <= 1.5)
    np.testing.assert_allclose(lines["a"].get_ydata(), base["x"][keep])
    np.testing.assert_allclose(lines["b"].get_ydata(), moved["x"][keep])
    assert ax_x.get_ylabel() == "x [rad]" and ax_e.get_xlim() == (0.5, 1.5)
    log = plots.signal_figure(["e"], data, logy=True).axes[0]
    assert log.get_yscale() == "log" and log.get_ylabel() == "|e| [rad]"


def test_plot_signal_command(tmp_path, capsys):
    _two_runs(tmp_path, 0.1)
    assert main(["plot", "--runs", "a", "b", "--signal", "x,e", "--results",
                 str(tmp_path)]) == 0
    png = tmp_path / "plots" / "a_and_1_x_e.png"
    assert capsys.readouterr().out.strip() == str(png) and png.stat().st_size > 10_000
    assert main(["plot", "a", "--signal", "xx", "--results", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "run 'a' has no signal 'xx' (close matches: 'x')" in err
    assert main(["plot", "a", "--signal", "x", "--tmin", "3", "--results",
                 str(tmp_path)]) == 1
    assert "empty time window" in capsys.readouterr().err


@pytest.mark.parametrize("offset, rc", [(1e-7, 0), (1e-2, 1)])
def test_compare_two_runs_with_the_tube(tmp_path, capsys, offset, rc):
    # the tube of tolerances.toml's defaults (atol 1e-5, rtol 1e-4) holds a 1e-7 shift of
    # a unit sine and not a 1e-2 one
    _two_runs(tmp_path, offset)
    out = tmp_path / "cmp"
    assert main(["compare", "--runs", "a", "b", "--results", str(tmp_path), "--out",
                 str(out)]) == rc
    text = capsys.readouterr().out
    assert text.startswith("a_vs_b: " + ("PASS" if rc == 0 else "FAIL") + " (2 signals)")
    assert (out / "a_vs_b.x.png").is_file() and (out / "a_vs_b.e.png").is_file()
    assert (out / "a_vs_b.diff.csv").is_file() == (rc == 1)
    if rc:
        t, d = rs.read_csv(out / "a_vs_b.diff.csv")
        np.testing.assert_allclose(d["x_actual"] - d["x_reference"], 1e-2, atol=1e-9)
        assert "x_actual" in d and "e_actual" not in d


def test_compare_two_runs_missing_one(tmp_path, capsys):
    _two_runs(tmp_path, 0.0)
    assert main(["compare", "--runs", "a", "zz", "--results", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "no result" in err and "zz.csv" in err
