"""The run / list / simulate-all subcommands (on the fixture FMU)."""
import json

import pytest

from pyharness.cli import main

from harness_helpers import MOTOR_SCENARIO, write_scenario


@pytest.fixture
def two_scenarios(scenario_dir):
    write_scenario(scenario_dir, "good", MOTOR_SCENARIO)
    write_scenario(scenario_dir, "fails", MOTOR_SCENARIO + "[parameters]\ni_max = 0.3\n"
                                                           "load_tau = 2.0\n")
    return scenario_dir


def args(scenario_dir, fmu_dir, *rest):
    return [*rest, "--scenario-dir", str(scenario_dir), "--fmu-dir", str(fmu_dir)]


def test_run_writes_results_and_applies_set(two_scenarios, fixture_fmu_dir, tmp_path, capsys):
    out = tmp_path / "res"
    rc = main(args(two_scenarios, fixture_fmu_dir, "run", "good", "--set", "step_v=2",
                   "--set", "plant_R=3.5", "--params", "nominal", "--out", str(out)))
    assert rc == 0
    # a variant gets its own name, so the scenario's own result is never replaced
    assert not (out / "good.json").exists()
    meta = json.loads((out / "good+step_v=2+plant_R=3.5+nominal.json").read_text())
    assert meta["name"] == "good+step_v=2+plant_R=3.5+nominal" and meta["scenario"] == "good"
    assert meta["overrides"] == {"step_v": 2, "plant_R": 3.5}
    assert meta["parameters"]["step_v"] == 2.0
    assert meta["parameter_sets"] == ["nominal", "nominal"]
    assert "good:" in capsys.readouterr().out


@pytest.mark.parametrize("extra, match", [
    (["--set", "plant_Jm=-1"], "error: scenario 'good': parameter 'plant_Jm' = -1 kg.m2 "
                               "refused: inertia must be > 0"),
    (["--set", "plant_Rr=1"], "error: scenario 'good': unknown parameter 'plant_Rr' "
                              "(close matches: "),
    (["--set", "plant_R"], "error: --set expects PARAM=VALUE"),
    (["--params", "nominl"], "did you mean 'nominal'"),
])
def test_run_errors_are_one_line_without_traceback(two_scenarios, fixture_fmu_dir, tmp_path,
                                                   capsys, extra, match):
    rc = main(args(two_scenarios, fixture_fmu_dir, "run", "good", "--out", str(tmp_path),
                   *extra))
    err = capsys.readouterr().err
    assert rc == 1
    assert match in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_run_unknown_scenario(two_scenarios, fixture_fmu_dir, capsys):
    assert main(args(two_scenarios, fixture_fmu_dir, "run", "god")) == 1
    assert "did you mean 'good'" in capsys.readouterr().err


def test_simulate_all_keeps_going_and_counts_failures(two_scenarios, fixture_fmu_dir, tmp_path,
                                                      capsys):
    out = tmp_path / "res"
    rc = main(args(two_scenarios, fixture_fmu_dir, "simulate-all", "--out", str(out)))
    text = capsys.readouterr().out
    assert rc == 1
    assert (out / "good.csv").is_file() and not (out / "fails.csv").exists()
    assert "1 of 2 scenarios ok, 1 failed" in text
    assert "fails" in text and "FAILED" in text and "exceeds i_max" in text


def test_list_shows_scenarios_sets_and_parameters(two_scenarios, fixture_fmu_dir, capsys):
    assert main(args(two_scenarios, fixture_fmu_dir, "list")) == 0
    out = capsys.readouterr().out
    assert "good" in out and "fails" in out
    assert "table31_accurate_plant" in out and "plant_R=4" in out
    assert "plant_Jm" in out and "[kg.m2]" in out and "Plant: rotor inertia" in out


def test_no_command_prints_help(capsys):
    assert main([]) == 2
    assert "run" in capsys.readouterr().out


def _subparsers():
    import argparse
    from pyharness.cli import build_parser
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices


@pytest.mark.parametrize("option", ["--fmu-dir", "--scenario-dir"])
def test_a_shared_option_reads_the_same_in_every_command(option):
    """One home per option: every subcommand that takes --fmu-dir (--scenario-dir) has the
    same default (None: the repository's folder, whatever the working folder) and help."""
    seen = {}
    for name, p in _subparsers().items():
        for a in p._actions:
            if option in a.option_strings:
                seen[name] = (a.default, a.help)
    assert len(seen) >= (10 if option == "--fmu-dir" else 4), seen
    assert len(set(seen.values())) == 1, seen
    assert next(iter(seen.values()))[0] is None


def test_option_blocks_are_defined_once_in_cli():
    from pathlib import Path

    import pyharness.cli as cli
    text = Path(cli.__file__).read_text()
    for call in ('add_argument("--fmu-dir"', 'add_argument("--scenario-dir"',
                 'add_argument("--out", default="results"', 'add_argument("robot"',
                 'add_argument("--format"'):
        assert text.count(call) == 1, call


def test_robot_commands_share_their_arguments():
    subs = _subparsers()
    for cmd in ("robot-table", "robot-plots"):
        robot = next(a for a in subs[cmd]._actions if a.dest == "robot")
        assert tuple(robot.choices) == ("puma560", "scara")
