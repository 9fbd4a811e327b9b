"""Bad inputs get one line on stderr that names the problem and the file, and exit code 1.

Each case is run through the command line (``pyharness.cli.main``), as a user
meets it; none may print a traceback, and nothing is written.
"""
import os
import shutil
import zipfile

import pytest

from pyharness.cli import main

from harness_helpers import MOTOR_SCENARIO, REPO, write_scenario


def _one_line_error(capsys, *needles):
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    assert err.startswith("error: ") and "Traceback" not in err
    for n in needles:
        assert str(n) in err, (n, err)
    return err


@pytest.fixture
def motor_dir(scenario_dir):
    write_scenario(scenario_dir, "good", MOTOR_SCENARIO)
    return scenario_dir


def _run(scenario_dir, fmu_dir, out, name="good", *rest):
    return main(["run", name, "--scenario-dir", str(scenario_dir), "--fmu-dir", str(fmu_dir),
                 "--out", str(out), *rest])


def _bad_fmu_dir(tmp_path, fixture_fmu, kind):
    d = tmp_path / "fmus"
    d.mkdir()
    target = d / "HarnessMotor.fmu"
    good = fixture_fmu.read_bytes()
    if kind == "empty":
        target.write_bytes(b"")
    elif kind == "truncated":
        target.write_bytes(good[:len(good) // 2])
    elif kind == "random":
        target.write_bytes(os.urandom(4096))
    elif kind == "no model description":
        with zipfile.ZipFile(target, "w") as z:
            z.writestr("binaries/readme.txt", "no modelDescription.xml here")
    elif kind == "broken xml":
        with zipfile.ZipFile(target, "w") as z:
            z.writestr("modelDescription.xml", "<fmiModelDescription fmiVersion=")
    return target


@pytest.mark.parametrize("kind, message", [
    ("empty", "not an FMU (the file is empty)"),
    ("truncated", "not an FMU (not a zip archive"),
    ("random", "not an FMU (not a zip archive"),
    ("no model description", "not an FMU (no modelDescription.xml in the archive)"),
    ("broken xml", "unreadable modelDescription.xml"),
])
def test_a_file_that_is_not_an_fmu(motor_dir, fixture_fmu, tmp_path, capsys, kind, message):
    fmu = _bad_fmu_dir(tmp_path, fixture_fmu, kind)
    assert _run(motor_dir, fmu.parent, tmp_path / "out") == 1
    _one_line_error(capsys, f"{fmu}: ", message)
    assert not (tmp_path / "out").exists()


def test_an_fmu_of_another_model(motor_dir, fixture_fmu, tmp_path, capsys):
    # the HarnessMotor FMU saved under the MotorStep scenario FMU's name
    d = tmp_path / "fmus"
    d.mkdir()
    shutil.copy(fixture_fmu, d / "ArmTracking_Scenarios_MotorStep.fmu")
    write_scenario(motor_dir, "motor", MOTOR_SCENARIO.replace(
        '"HarnessMotor"', '"ArmTracking_Scenarios_MotorStep"'))
    assert _run(motor_dir, d, tmp_path / "out", "motor") == 1
    _one_line_error(capsys, d / "ArmTracking_Scenarios_MotorStep.fmu",
                    "the FMU is model 'HarnessMotor', not the model "
                    "'ArmTracking_Scenarios_MotorStep'")


def test_a_scenario_file_that_is_not_utf8(motor_dir, fixture_fmu_dir, tmp_path, capsys):
    p = motor_dir / "latin1.toml"
    p.write_bytes(MOTOR_SCENARIO.replace("fixture motor step", "moteur \xe0 vide")
                  .encode("latin-1"))
    assert _run(motor_dir, fixture_fmu_dir, tmp_path / "out", "latin1") == 1
    _one_line_error(capsys, p, "not UTF-8 text (byte 0xe0 on line 1)")


def test_a_sweep_file_that_is_not_utf8(tmp_path, capsys):
    p = tmp_path / "s.toml"
    p.write_bytes(b'scenario = "arm_pd"\n# \xff\n')
    assert main(["sweep", str(p)]) == 1
    _one_line_error(capsys, p, "not UTF-8 text (byte 0xff on line 2)")


def test_output_interval_longer_than_the_run(motor_dir, fixture_fmu_dir, tmp_path, capsys):
    write_scenario(motor_dir, "coarse", MOTOR_SCENARIO.replace(
        "output_interval = 1e-3", "output_interval = 2.5"))
    assert _run(motor_dir, fixture_fmu_dir, tmp_path / "out", "coarse") == 1
    _one_line_error(capsys, motor_dir / "coarse.toml",
                    "'output_interval': 2.5 s is longer than the run (1 s")


def test_a_run_too_large_to_record_is_refused_before_it_starts(motor_dir, fixture_fmu_dir,
                                                               tmp_path, capsys):
    # 1 s every 1 ns: 1e9 samples of time, 6 signals and 1 calculated parameter = 64 GB
    write_scenario(motor_dir, "huge", MOTOR_SCENARIO.replace(
        "output_interval = 1e-3", "output_interval = 1e-9"))
    assert _run(motor_dir, fixture_fmu_dir, tmp_path / "out", "huge") == 1
    err = _one_line_error(capsys, motor_dir / "huge.toml", "would record 1e+09 samples of 8 "
                                                           "columns", "64 GB in memory")
    assert "raise output_interval" in err


def test_a_large_run_within_the_limit_starts(motor_dir, fixture_fmu_dir, tmp_path):
    # the limit is not a blanket refusal: 1e5 samples run
    write_scenario(motor_dir, "fine", MOTOR_SCENARIO.replace(
        "output_interval = 1e-3", "output_interval = 1e-5"))
    assert _run(motor_dir, fixture_fmu_dir, tmp_path / "out", "fine") == 0


def test_estimate_is_the_output_grid_times_the_cost_of_a_sample(motor_dir):
    from pyharness.runner import SECONDS_PER_SAMPLE, estimate_run
    from pyharness.scenarios import load_scenario
    scen = load_scenario(motor_dir / "good.toml", known_fmus=["HarnessMotor"])
    est = estimate_run(scen, 1e-3, 7)
    assert est["samples"] == pytest.approx(1001)          # 1 s / 1 ms + 1
    assert est["values"] == pytest.approx(1001 * 8)
    assert est["seconds"] == pytest.approx(1001 * SECONDS_PER_SAMPLE)


def test_a_run_that_would_take_hours_is_refused_before_it_starts(motor_dir, fixture_fmu_dir,
                                                                 tmp_path, capsys):
    # 1e6 s every 1 ms, one signal: 1e9 values would fit no memory limit below, so the
    # refusal is the duration's: 1e9 samples at >= 20 us each = 5.6 h at least
    write_scenario(motor_dir, "long", MOTOR_SCENARIO.replace("stop_time = 1.0",
                                                             "stop_time = 1e6"))
    out = tmp_path / "out"
    assert _run(motor_dir, fixture_fmu_dir, out, "long", "--signals", "theta_m") == 1
    err = _one_line_error(capsys, motor_dir / "long.toml", "would take about 5.56 h",
                          "1e+09 output samples", "--max-time")
    assert "more than the 1 h allowed" in err
    assert not out.exists()


def test_the_estimate_uses_the_cost_measured_by_an_earlier_run(motor_dir, fixture_fmu_dir,
                                                               tmp_path, capsys):
    import json
    out = tmp_path / "out"
    assert _run(motor_dir, fixture_fmu_dir, out, "good") == 0
    meta = json.loads((out / "good.json").read_text())
    # pretend the earlier run was slow: 1 s for 10 samples = 0.1 s a sample
    meta.update(wall_time_s=1.0, n_samples=10)
    (out / "good.json").write_text(json.dumps(meta))
    # 1001 samples at 0.1 s = 100 s > 60 s
    assert _run(motor_dir, fixture_fmu_dir, out, "good", "--max-time", "60") == 1
    _one_line_error(capsys, "would take about 1.67 min", f"measured by {out / 'good.json'}")
    # and allowed when told
    assert _run(motor_dir, fixture_fmu_dir, out, "good", "--max-time", "0") == 0


def test_cosim_negative_step(capsys):
    cfg = REPO / "cosim" / "arm_pd.toml"
    assert main(["cosim", str(cfg), "--step", "-1e-3", "--out", "unused_out"]) == 1
    _one_line_error(capsys, cfg, "step -0.001 s must be a positive number (--step)")
    assert not os.path.exists("unused_out")


@pytest.mark.parametrize("argv", [
    ["run", "good", "--out", ""],
    ["simulate-all", "--out", " "],
    ["sweep", "x.toml", "--out", ""],
    ["plot", "--results", ""],
    ["cosim", "arm_pd", "--out", ""],
])
def test_an_empty_folder_name_is_refused(argv, capsys):
    assert main(argv) == 1
    _one_line_error(capsys, "'': an empty folder name is refused")
