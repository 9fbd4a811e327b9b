"""Command line of pyharness: ``python -m pyharness SUBCOMMAND ...``.

Subcommands register themselves in :data:`SUBCOMMANDS` (name -> function
adding the subparser); ``main`` builds the parser from it. Errors print one
line on stderr and give a non-zero exit code.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["main", "SUBCOMMANDS", "subcommand", "command"]

SUBCOMMANDS = {}
"""Subcommand name -> ``add(subparsers)`` that defines it and sets ``func``."""


def subcommand(name):
    """Register ``add(subparsers)`` as the definition of subcommand ``name``.

    Parameters
    ----------
    name : str

    Returns
    -------
    callable
        Decorator.
    """
    def deco(add):
        SUBCOMMANDS[name] = add
        return add
    return deco


def command(name, help_text):
    """Register a class with ``setup(parser)`` and ``run(args) -> int`` as a subcommand.

    The class form suits commands defined in their own modules (e.g. ``table41``).
    """
    def deco(cls):
        def add(sub):
            p = sub.add_parser(name, help=help_text, description=help_text)
            cls.setup(p)
            p.set_defaults(func=cls.run)
        SUBCOMMANDS[name] = add
        return cls
    return deco


# =====================================================================
# Exporter subcommands: build, fmus
# =====================================================================

@command("build", "export one Modelica class as an FMI 2.0 FMU with the built-in exporter")
class BuildCommand:
    @staticmethod
    def setup(p):
        p.add_argument("file", help="the .mo file (the whole package is loaded when the "
                                    "file belongs to one)")
        p.add_argument("--model", required=True,
                       help="full class name, e.g. ArmTracking.Scenarios.MotorStep")
        p.add_argument("--out", default="fmus", help="output directory (default: fmus)")
        p.add_argument("--identifier", help="FMI model identifier (default: the class name "
                                            "with dots replaced by underscores)")
        p.add_argument("--no-validate", action="store_true",
                       help="skip fmpy's validator (not recommended)")

    @staticmethod
    def run(args):
        from .exporter import build_fmu
        print(build_fmu(args.file, args.model, args.out, identifier=args.identifier,
                        validate=not args.no_validate))
        return 0


@command("fmus", "build every FMU of modelica/fmus.toml that is out of date (make fmus)")
class FmusCommand:
    @staticmethod
    def setup(p):
        p.add_argument("--exporter", default="auto", choices=["auto", "builtin", "omc"],
                       help="auto: omc when OpenModelica is on PATH, else builtin")
        p.add_argument("--list", default=None, help="model list (default modelica/fmus.toml)")
        p.add_argument("--out", default=None, help="output directory (default fmus/)")
        p.add_argument("--jobs", type=int, default=None,
                       help="parallel builds (default: number of cores)")
        p.add_argument("--force", action="store_true", help="rebuild even if up to date")
        p.add_argument("models", nargs="*", help="only these classes or identifiers")

    @staticmethod
    def run(args):
        from .exporter.pipeline import DEFAULT_LIST, REPO, build_all
        build_all(args.list or DEFAULT_LIST, args.out or REPO / "fmus", args.exporter,
                  jobs=args.jobs, force=args.force, only=args.models or None)
        return 0


# =====================================================================
# Harness subcommands: run, list, simulate-all
# =====================================================================

def _parse_value(text):
    low = text.strip().lower()
    if low in ("true", "false"):
        return low == "true"
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"--set value {text!r} is not a number or true/false") from None


def _parse_sets(items):
    out = {}
    for item in items or ():
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise ValueError(f"--set expects PARAM=VALUE, got {item!r}")
        out[name.strip()] = _parse_value(value)
    return out


def _common(p):
    p.add_argument("--fmu-dir", default=None, help="folder of the FMUs (default fmus/)")
    p.add_argument("--scenario-dir", default=None,
                   help="folder of the scenario files (default scenarios/)")


@subcommand("run")
def _add_run(sub):
    p = sub.add_parser("run", help="run one scenario, write DIR/NAME.csv and DIR/NAME.json")
    p.add_argument("name", help="scenario name (file stem in scenarios/) or a .toml path")
    p.add_argument("--set", dest="sets", action="append", metavar="PARAM=VALUE",
                   help="override one parameter (repeatable; applied last)")
    p.add_argument("--params", nargs="+", action="extend", default=[], metavar="SETNAME",
                   help="extra parameter sets applied after the scenario's own")
    p.add_argument("--out", default="results", help="result folder (default results/)")
    _common(p)
    p.set_defaults(func=_cmd_run)


def _cmd_run(args):
    from .runner import run_scenario
    r = run_scenario(args.name, overrides=_parse_sets(args.sets), extra_sets=args.params,
                     out_dir=args.out, fmu_dir=args.fmu_dir, scenario_dir=args.scenario_dir)
    print(f"{r.scenario}: {len(r.time)} samples to t = {r.time[-1]:g} s in "
          f"{r.metadata['wall_time_s']:.2f} s -> {r.csv_path}, {r.json_path}")
    _print_metrics(r.metadata.get("metrics"))
    return 0


def _fmt(x, unit=""):
    return "-" if x is None else f"{x:.4g}{unit}"


def _print_metrics(m):
    if not m:
        return
    for name, mm in m["motors"].items():
        print(f"  {name}: ss hold {_fmt(mm['ss_hold'])} rad, ss move {_fmt(mm['ss_move'])} "
              f"rad, rms {_fmt(mm['rms'])} rad, peak after disturbance "
              f"{_fmt(mm['peak_after_disturbance'])} rad, recovery "
              f"{_fmt(mm['recovery_time'], ' s')} (band {_fmt(mm['band'])} rad)")


@subcommand("list")
def _add_list(sub):
    p = sub.add_parser("list", help="scenarios, parameter sets and each FMU's parameters")
    _common(p)
    p.set_defaults(func=_cmd_list)


def _cmd_list(args):
    from . import scenarios as sc
    from .runner import read_fmu, tunable_parameters
    from pathlib import Path
    sets = sc.load_parameter_sets(args.scenario_dir)
    scen = sc.load_scenarios(args.scenario_dir,
                             known_fmus=sc.known_fmu_stems(args.fmu_dir) or None)
    print("Scenarios:")
    for name, s in scen.items():
        print(f"  {name:28s} fmu {s.fmu}, {s.stop_time:g} s, {s.interface}, "
              f"sets {', '.join(s.parameter_sets) or '-'}")
        if s.description:
            print(f"  {'':28s} {s.description}")
    print("\nParameter sets:")
    for name, ps in sets.items():
        print(f"  {name}: {ps.description}")
        vals = ", ".join(f"{k}={v:g}" if not isinstance(v, bool) else f"{k}={v}"
                         for k, v in ps.values.items())
        print(f"      {vals}")
    fdir = Path(args.fmu_dir or sc.DEFAULT_FMU_DIR)
    print(f"\nFMUs and their tunable parameters ({fdir}):")
    for stem in sorted({s.fmu for s in scen.values()}):
        path = fdir / f"{stem}.fmu"
        if not path.is_file():
            print(f"  {stem}: not built (run `make fmus`)")
            continue
        info = read_fmu(path)
        params = tunable_parameters(info)
        top = [p for p in params if "." not in p["name"]]
        print(f"  {stem}  (exporter: {info.generation_tool or '?'}; {len(top)} top-level "
              f"parameters, {len(params) - len(top)} component parameters not shown)")
        for p in top:
            unit = f" [{p['unit']}]" if p["unit"] else ""
            print(f"      {p['name']:20s} = {p['start']}{unit}  {p['description']}")
    return 0


@subcommand("simulate-all")
def _add_simulate_all(sub):
    p = sub.add_parser("simulate-all",
                       help="run every scenario; exit code = number of failures")
    p.add_argument("--out", default="results", help="result folder (default results/)")
    p.add_argument("--plots", action="store_true",
                   help="draw the figures and the arm animation into OUT/plots afterwards")
    _common(p)
    p.set_defaults(func=_cmd_simulate_all)


def _cmd_simulate_all(args):
    from . import scenarios as sc
    from .runner import run_scenario
    from pathlib import Path
    sdir = Path(args.scenario_dir or sc.DEFAULT_SCENARIO_DIR)
    names = sorted(p.stem for p in sdir.glob("*.toml") if p.name != sc.PARAMETER_SETS_FILE)
    failures, rows = 0, []
    for name in names:
        try:
            r = run_scenario(name, out_dir=args.out, fmu_dir=args.fmu_dir,
                             scenario_dir=sdir)
            rows.append((name, "ok", f"{r.metadata['wall_time_s']:.2f} s"))
        except _EXPECTED as exc:
            failures += 1
            rows.append((name, "FAILED", _one_line(exc)))
        print(f"{rows[-1][0]:28s} {rows[-1][1]:6s} {rows[-1][2]}", flush=True)
    print(f"\n{len(names) - failures} of {len(names)} scenarios ok, {failures} failed; "
          f"results in {args.out}/")
    if getattr(args, "plots", False):
        from .plots import plot_all
        ok = [r[0] for r in rows if r[1] == "ok"]
        paths = plot_all(ok, args.out)
        print(f"{len(paths)} plots in {Path(args.out) / 'plots'}/")
    return failures


# =====================================================================

def _expected():
    from .runner import SimulationError
    from .scenarios import ScenarioError
    from .exporter.errors import ExportError
    return (ScenarioError, SimulationError, ExportError, OSError, KeyError, ValueError)


_EXPECTED = _expected()


def _one_line(exc):
    text = str(exc.args[0]) if isinstance(exc, KeyError) and exc.args else str(exc)
    return " ".join(text.split())


# Commands defined in their own modules register themselves when imported.
_COMMAND_MODULES = ("table41", "thesis_table", "cosim", "regression", "plots", "sweep",
                    "nn_study")


def _load_command_modules():
    import importlib
    for mod in _COMMAND_MODULES:
        try:
            importlib.import_module(f"pyharness.{mod}")
        except ModuleNotFoundError as exc:
            if exc.name != f"pyharness.{mod}":
                raise


def main(argv=None):
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit code.
    """
    parser = argparse.ArgumentParser(prog="python -m pyharness",
                                     description="Modelica/FMU harness of the ArmTracking "
                                                 "models")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    _load_command_modules()
    for add in SUBCOMMANDS.values():
        add(sub)
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except _EXPECTED as exc:
        print(f"error: {_one_line(exc)}", file=sys.stderr)
        return 1
