"""The harness's house rules, checked on its source and its behaviour.

* every error the harness defines hangs under ``HarnessError`` (and is still
  importable from the module that raised it before ``errors.py`` existed);
* no library module imports the command line (nor reaches it through
  ``sys.modules``);
* building the command-line parser loads no heavy dependency;
* the command line prints one line for a user error and lets a bug raise.
"""
import ast
import importlib
import inspect
import subprocess
import sys
from pathlib import Path

import pytest

import pyharness
from pyharness import errors

PKG = Path(pyharness.__file__).parent
LIBRARY = sorted(p for p in PKG.glob("*.py") if p.name not in ("cli.py", "__main__.py"))
HARNESS_MODULES = ["scenarios", "fmu", "results", "runner", "cosim", "metrics", "plots",
                   "cosim_config", "regression", "tube", "reference_routes", "sweep",
                   "sweep_design",
                   "sweep_table", "sweep_worker", "table41",
                   "thesis_table", "thesis_figures", "animation"]

# where each error class lived before pyharness/errors.py
OLD_HOMES = {
    "scenarios": ["ScenarioError", "SchemaError"],
    "runner": ["CheckError", "SimulationError", "FMUNotFoundError"],
    "cosim": ["CosimConfigError", "NotCoSimulationError", "CosimStepError"],
    "plots": ["PlotError"],
    "regression": ["RegressionError", "ToleranceConfigError", "ReferenceRouteError"],
    "sweep": ["SweepError", "SweepWarning"],
}


@pytest.mark.parametrize("mod", sorted(OLD_HOMES))
def test_error_classes_importable_from_their_old_modules(mod):
    m = importlib.import_module(f"pyharness.{mod}")
    for name in OLD_HOMES[mod]:
        assert getattr(m, name) is getattr(errors, name)


def test_every_harness_error_class_hangs_under_harness_error():
    seen = set()
    for mod in HARNESS_MODULES + ["errors"]:
        m = importlib.import_module(f"pyharness.{mod}")
        for name, obj in vars(m).items():
            if inspect.isclass(obj) and issubclass(obj, BaseException) \
                    and obj.__module__.startswith("pyharness") \
                    and not obj.__module__.startswith("pyharness.exporter"):
                seen.add(obj)
    errors_only = {c for c in seen if not issubclass(c, Warning)}
    assert len(errors_only) >= 17
    for cls in errors_only:
        assert issubclass(cls, errors.HarnessError), cls
        assert cls.__module__ == "pyharness.errors", cls
    for cls in seen - errors_only:
        assert issubclass(cls, errors.HarnessWarning), cls


def test_errors_refine_the_builtins_callers_caught_before():
    assert issubclass(errors.ScenarioError, ValueError)
    assert issubclass(errors.SimulationError, RuntimeError)
    assert issubclass(errors.FMUNotFoundError, FileNotFoundError)
    assert issubclass(errors.SweepError, ValueError)


def _imports(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = ("." * node.level) + (node.module or "")
            yield base, [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, []
        elif isinstance(node, ast.Attribute) and node.attr == "modules" \
                and isinstance(node.value, ast.Name) and node.value.id == "sys":
            yield "sys.modules", []


@pytest.mark.parametrize("path", LIBRARY, ids=lambda p: p.name)
def test_library_never_imports_the_command_line(path):
    for base, names in _imports(path):
        assert base not in (".cli", "pyharness.cli"), f"{path.name} imports the CLI"
        assert not (base in (".", "pyharness") and "cli" in names), path.name
        assert base != "sys.modules", f"{path.name} reaches into sys.modules"


def test_parser_loads_no_heavy_dependency():
    code = ("import sys; from pyharness.cli import build_parser; build_parser(); "
            "import pyharness; print(' '.join(sorted(sys.modules)))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=PKG.parent).stdout.split()
    for heavy in ("numpy", "fmpy", "matplotlib", "sympy", "scipy", "pandas",
                  "pyharness.exporter", "pyharness.runner"):
        assert heavy not in out, heavy


def test_cli_choices_equal_the_library_constants():
    from pyharness import cli, cosim, plots, regression, sweep
    assert cli.COSIM_METHODS == cosim.METHODS
    assert cli.REFERENCE_ROUTES == regression.ROUTES
    assert cli.SWEEP_BACKENDS == sweep.BACKENDS
    assert cli.GIF_SCENARIO == plots.DEFAULT_GIF_SCENARIO


def test_every_subcommand_has_help():
    from pyharness.cli import COMMANDS, build_parser
    names = [c.name for c in COMMANDS]
    assert len(set(names)) == len(names)
    text = build_parser().format_help()
    for n in names:
        assert n in text


def test_a_bug_shows_its_traceback(monkeypatch):
    from pyharness import cli, runner

    def broken(*a, **k):
        raise ZeroDivisionError("a bug")
    monkeypatch.setattr(runner, "run_scenario", broken)
    with pytest.raises(ZeroDivisionError):
        cli.main(["run", "arm_pd"])


def test_a_missing_reference_is_one_line(tmp_path, capsys):
    from pyharness.cli import main
    ref = tmp_path / "refs"
    ref.mkdir()
    (ref / "tolerances.toml").write_text(
        '[defaults]\natol = 1e-3\nrtol = 1e-3\ndt = 1e-3\n'
        '[scenarios.motor_step]\nsignals = ["theta_m"]\nroute = "scipy"\n')
    rc = main(["compare", "motor_step", "--ref-dir", str(ref), "--results", str(tmp_path)])
    err = capsys.readouterr().err
    assert rc == 1
    assert err.startswith("error: no reference ") and str(ref / "motor_step.csv") in err
    assert len(err.strip().splitlines()) == 1


def test_public_api_is_exported_lazily():
    assert pyharness.run_scenario is importlib.import_module("pyharness.runner").run_scenario
    assert pyharness.Result is importlib.import_module("pyharness.results").Result
    assert pyharness.HarnessError is errors.HarnessError
    for name in pyharness.__all__:
        assert getattr(pyharness, name) is not None
    with pytest.raises(AttributeError):
        pyharness.no_such_name  # noqa: B018


def test_every_library_module_imports_on_its_own():
    """Each module imported first, in a fresh interpreter (a notebook's `from pyharness
    import animation`): no import cycle that only works in one order."""
    names = [p.stem for p in LIBRARY if p.stem != "__init__"]
    code = ("import importlib, sys, traceback\n"
            "bad = []\n"
            f"for n in {names!r}:\n"
            "    for m in [k for k in sys.modules if k.startswith('pyharness')]:\n"
            "        del sys.modules[m]\n"
            "    try:\n"
            "        importlib.import_module('pyharness.' + n)\n"
            "    except Exception as exc:\n"
            "        bad.append(f'{n}: {type(exc).__name__}: {exc}')\n"
            "print('\\n'.join(bad))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=PKG.parent).stdout.strip()
    assert out == "", out
