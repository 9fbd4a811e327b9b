"""Command line of pyharness: ``pyharness SUBCOMMAND ...`` (or ``python -m pyharness``).

Every subcommand is defined here, as a class with ``setup(parser)`` and
``run(args) -> int``; :data:`COMMANDS` lists them in the order of ``--help``.
The library never imports this module: each ``run`` imports the library
modules it needs when it runs, so ``pyharness --help`` and ``pyharness list``
load neither the exporter (sympy) nor matplotlib nor scipy.

Errors of the user's input (:class:`pyharness.errors.HarnessError` and the
exporter's ``ExportError``) print one line on stderr and give exit code 1;
any other exception is a bug and shows its traceback.
"""

from __future__ import annotations

import argparse
import re
import sys

__all__ = ["main", "main_exit", "COMMANDS", "build_parser"]

# Choices and defaults repeated from the library so that building the parser
# imports nothing heavy; tests/harness/test_cli.py checks they stay equal.
COSIM_METHODS = ("gauss-seidel", "jacobi", "iterative")
"""= :data:`pyharness.cosim.METHODS`."""
REFERENCE_ROUTES = ("scipy", "rumoca")
"""= :data:`pyharness.regression.ROUTES`."""
SWEEP_BACKENDS = ("processes", "dask", "serial")
"""= :data:`pyharness.sweep.BACKENDS`."""
GIF_SCENARIO = "arm_ctc_ffc_unstructured"
"""= :data:`pyharness.plots.DEFAULT_GIF_SCENARIO`."""


def _user_errors():
    """The exception classes that mean "bad input", not "bug"."""
    from .errors import HarnessError
    # an ExportError can only come from an exporter that was imported: do not import
    # the exporter (and sympy) just to name its error class
    exporter_errors = sys.modules.get("pyharness.exporter.errors")
    if exporter_errors is None:
        return (HarnessError,)
    return (HarnessError, exporter_errors.ExportError)


def _one_line(exc):
    return " ".join(str(exc).split())


# =====================================================================
# argument helpers
# =====================================================================

def _parse_value(text):
    from .errors import UsageError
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
        raise UsageError(f"--set value {text!r} is not a number or true/false") from None


def parse_sets(items):
    """``["NAME=VALUE", ...]`` -> ``{NAME: value}`` (numbers and true/false).

    Raises
    ------
    pyharness.errors.UsageError
        On an item without ``=`` or a value that is not a number or a Boolean.
    """
    from .errors import UsageError
    out = {}
    for item in items or ():
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise UsageError(f"--set expects PARAM=VALUE, got {item!r}")
        out[name.strip()] = _parse_value(value)
    return out


_parse_sets = parse_sets

_NAME_CHARS = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._+=,-")


def run_name(base, overrides=None, extra_sets=()):
    """Default result name: ``base``, plus a short tag of what was changed.

    ``run arm_pd --set plant_m2=1.1 --params accurate`` -> ``arm_pd+plant_m2=1.1+accurate``;
    a tag longer than 48 characters becomes an 8-hex-digit hash of it.
    """
    parts = [f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
             for k, v in (overrides or {}).items()] + list(extra_sets or ())
    if not parts:
        return base
    tag = "+".join(parts)
    if len(tag) > 48 or not set(tag) <= _NAME_CHARS:
        import hashlib
        tag = hashlib.sha256(tag.encode()).hexdigest()[:8]
    return f"{base}+{tag}"


def check_name(name):
    """Refuse a result name that is empty, hidden or not a plain file name."""
    from .errors import UsageError
    if not name or name.startswith(".") or "/" in name or "\\" in name:
        raise UsageError(f"--name {name!r}: give a plain file name (no '/', not starting "
                         f"with '.')")
    return name


_FOLDER_OPTIONS = ("out", "results", "fmu_dir", "scenario_dir", "cosim_dir", "ref_dir")


def _refuse_empty_folders(args):
    """``--out ''`` (and every folder option given as '') is refused, not read as '.'."""
    from .errors import UsageError
    for opt in _FOLDER_OPTIONS:
        v = getattr(args, opt, None)
        if isinstance(v, str) and not v.strip():
            raise UsageError(f"--{opt.replace('_', '-')} '': an empty folder name is "
                             f"refused (give a folder, e.g. --{opt.replace('_', '-')} "
                             f"results)")


# One home for each option that several subcommands take, so that its name, default and
# help read the same everywhere.

ROBOTS = ("puma560", "scara")
"""Robots with scenarios, for ``robot-table`` and ``robot-plots``."""


def _fmu_dir(p):
    p.add_argument("--fmu-dir", default=None, help="folder of the FMUs (default fmus/)")


def _scenario_dir(p):
    p.add_argument("--scenario-dir", default=None,
                   help="folder of the scenario files (default scenarios/)")


def _common(p):
    """``--fmu-dir`` and ``--scenario-dir``."""
    _fmu_dir(p)
    _scenario_dir(p)


def _results_out(p):
    """``--out`` of the commands that write results."""
    p.add_argument("--out", default="results", help="result folder (default results/)")


def _robot(p):
    """The ``ROBOT`` argument and ``--fmu-dir`` of ``robot-table`` and ``robot-plots``."""
    p.add_argument("robot", choices=ROBOTS)
    _fmu_dir(p)


def _format_option(p):
    """``--format csv|parquet|csv,parquet`` of ``run`` and ``cosim``."""
    p.add_argument("--format", dest="formats", default="csv", metavar="FMT[,FMT]",
                   help="table files written beside NAME.json: csv (default), parquet or "
                        "csv,parquet (parquet needs pyarrow; units are in the JSON's "
                        "'units' and in each Parquet field's metadata)")


def _formats(args):
    """The checked tuple of ``--format`` (:func:`pyharness.results.check_formats`)."""
    from .results import check_formats
    return check_formats(x.strip() for x in args.formats.split(",") if x.strip())


def _fmt(x, unit=""):
    return "-" if x is None else f"{x:.4g}{unit}"


def _print_metrics(m):
    if not m:
        return
    print("  tracking errors |qm_ref - qm| in rad; ss = mean over the second half of each "
          "complete hold / move cruise")
    for name, mm in m["motors"].items():
        line = (f"  {name}: ss hold {_fmt(mm['ss_hold'])}, ss move up "
                f"{_fmt(mm.get('ss_move_up'))} / down {_fmt(mm.get('ss_move_down'))} "
                f"(both {_fmt(mm['ss_move'])}), rms {_fmt(mm['rms'])}")
        if m.get("disturbance_start") is not None:
            rec = mm["recovery_time"]
            back = ("never (outside at the end)" if rec is None else
                    "at once (never left it)" if rec == 0 else f"after {rec:.4g} s")
            line += (f"; after the disturbance at {m['disturbance_start']:g} s: worst "
                     f"{_fmt(mm['peak_after_disturbance'])}, into |e| <= "
                     f"{_fmt(mm['band'])} {back}")
        print(line)


# =====================================================================
# Exporter: build, fmus
# =====================================================================

class BuildCommand:
    name = "build"
    help = "export one Modelica class as an FMI 2.0 FMU with the built-in exporter"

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


class FmusCommand:
    name = "fmus"
    help = "build every FMU of modelica/fmus.toml that is out of date (make fmus)"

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
# Harness: run, list, simulate-all
# =====================================================================

class RunCommand:
    name = "run"
    help = "run one scenario, write DIR/NAME.csv and DIR/NAME.json"

    @staticmethod
    def setup(p):
        p.add_argument("name", help="scenario name (file stem in scenarios/) or a .toml path")
        p.add_argument("--set", dest="sets", action="append", metavar="PARAM=VALUE",
                       help="override one parameter (repeatable; applied last)")
        p.add_argument("--params", nargs="+", action="extend", default=[],
                       metavar="SETNAME",
                       help="extra parameter sets applied after the scenario's own")
        _results_out(p)
        p.add_argument("--signals", default=None, metavar="A,B,...",
                       help="record these variables instead of the scenario's signals "
                            "(pyharness list SCENARIO --signals lists them)")
        p.add_argument("--stop-time", type=float, default=None,
                       help="end time in s instead of the scenario's")
        p.add_argument("--max-time", type=float, default=3600.0, metavar="SECONDS",
                       help="refuse a run estimated (output samples times the cost of one) "
                            "to take longer than this before it starts (default 3600; 0: no limit)")
        _format_option(p)
        p.add_argument("--name", dest="result_name", default=None,
                       help="name of the result files OUT/NAME.csv and .json (default: the "
                            "scenario's name, plus a tag of --set/--params/--signals/"
                            "--stop-time when given, so a variant never replaces the "
                            "scenario's own result)")
        _common(p)

    @staticmethod
    def run(args):
        from pathlib import Path

        from .runner import run_scenario
        formats = _formats(args)
        overrides = parse_sets(args.sets)
        signals = None
        if args.signals is not None:
            signals = [x.strip() for x in args.signals.split(",") if x.strip()]
        stem = Path(args.name).stem if args.name.endswith(".toml") else args.name
        changed = dict(overrides)
        if args.stop_time is not None:
            changed["stop_time"] = args.stop_time
        extra = list(args.params) + ([f"signals={','.join(signals)}"] if signals else [])
        name = args.result_name or run_name(stem, changed, extra)
        r = run_scenario(args.name, overrides=overrides, extra_sets=args.params,
                         out_dir=args.out, fmu_dir=args.fmu_dir,
                         scenario_dir=args.scenario_dir, name=check_name(name),
                         signals=signals, stop_time=args.stop_time, formats=formats,
                         max_seconds=args.max_time if args.max_time > 0 else None)
        files = ", ".join(str(p) for p in (r.csv_path, r.parquet_path, r.json_path) if p)
        print(f"{r.metadata['scenario']}: {len(r.time)} samples to t = {r.time[-1]:g} s in "
              f"{r.metadata['wall_time_s']:.2f} s -> {files}")
        _print_metrics(r.metadata.get("metrics"))
        return 0


class ListCommand:
    name = "list"
    help = ("scenarios, parameter sets and each FMU's parameters; with SCENARIO --signals, "
            "every variable a run of it can record")

    @staticmethod
    def setup(p):
        p.add_argument("scenario", nargs="?", default=None,
                       help="list only this scenario (name or .toml path)")
        p.add_argument("--signals", action="store_true",
                       help="with SCENARIO: every recordable variable of its FMU, with unit "
                            "and description (* = recorded by default)")
        _common(p)

    @staticmethod
    def run(args):
        if args.scenario is not None:
            return ListCommand.one(args)
        if args.signals:
            from .errors import UsageError
            raise UsageError("list --signals needs a SCENARIO (e.g. pyharness list arm_pd "
                             "--signals)")
        from pathlib import Path

        from . import scenarios as sc
        from .fmu import parameter_summary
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
            tool, params = parameter_summary(path)
            top = [p for p in params if "." not in p["name"]]
            print(f"  {stem}  (exporter: {tool or '?'}; {len(top)} top-level "
                  f"parameters, {len(params) - len(top)} component parameters not shown)")
            for p in top:
                unit = f" [{p['unit']}]" if p["unit"] else ""
                print(f"      {p['name']:20s} = {p['start']}{unit}  {p['description']}")
        return 0

    @staticmethod
    def one(args):
        """One scenario: its settings, and with ``--signals`` what it can record."""
        from pathlib import Path

        from . import scenarios as sc
        from .fmu import read_fmu, recordable_variables, tunable_parameters
        s = sc.load_scenario(args.scenario, args.scenario_dir,
                             known_fmus=sc.known_fmu_stems(args.fmu_dir) or None)
        info = read_fmu(Path(args.fmu_dir or sc.DEFAULT_FMU_DIR) / f"{s.fmu}.fmu")
        print(f"{s.name}: fmu {s.fmu}, {s.start_time:g} to {s.stop_time:g} s, {s.interface}, "
              f"sets {', '.join(s.parameter_sets) or '-'}")
        if s.description:
            print(f"  {s.description}")
        if not args.signals:
            print(f"  signals: {', '.join(s.signals)}")
            print(f"  {len(tunable_parameters(info))} parameters (pyharness list), "
                  f"{len(recordable_variables(info))} recordable variables "
                  f"(pyharness list {s.name} --signals)")
            return 0
        rec = recordable_variables(info)
        print(f"\n{len(rec)} recordable variables of {info.path.name} (* = in the "
              f"scenario's signals; record others with run --signals a,b,...):")
        width = max(len(v["name"]) for v in rec) if rec else 0
        for v in rec:
            mark = "*" if v["name"] in s.signals else " "
            unit = f"[{v['unit']}]" if v["unit"] else "[-]"
            print(f"  {mark} {v['name']:{width}s}  {unit:10s} {v['causality']:6s} "
                  f"{v['description']}")
        return 0


class SimulateAllCommand:
    name = "simulate-all"
    help = "run every scenario; exit code = number of failures"

    @staticmethod
    def setup(p):
        _results_out(p)
        p.add_argument("--plots", action="store_true",
                       help="draw the figures and the arm animation into OUT/plots "
                            "afterwards")
        _common(p)

    @staticmethod
    def run(args):
        from pathlib import Path

        from . import scenarios as sc
        from .errors import HarnessError
        from .runner import run_scenario
        sdir = Path(args.scenario_dir or sc.DEFAULT_SCENARIO_DIR)
        names = sorted(p.stem for p in sdir.glob("*.toml")
                       if p.name != sc.PARAMETER_SETS_FILE)
        failures, rows = 0, []
        for name in names:
            try:
                r = run_scenario(name, out_dir=args.out, fmu_dir=args.fmu_dir,
                                 scenario_dir=sdir)
                rows.append((name, "ok", f"{r.metadata['wall_time_s']:.2f} s"))
            except HarnessError as exc:
                failures += 1
                rows.append((name, "FAILED", _one_line(exc)))
            print(f"{rows[-1][0]:28s} {rows[-1][1]:6s} {rows[-1][2]}", flush=True)
        print(f"\n{len(names) - failures} of {len(names)} scenarios ok, {failures} failed; "
              f"results in {args.out}/")
        if args.plots:
            from .plots import plot_all
            ok = [r[0] for r in rows if r[1] == "ok"]
            paths = plot_all(ok, args.out, gif=GIF_SCENARIO)
            print(f"{len(paths)} plots in {Path(args.out) / 'plots'}/")
        return failures


# =====================================================================
# Co-simulation
# =====================================================================

class CosimCommand:
    """``pyharness cosim CONFIG [--step H] [--method M] [--out DIR]``."""

    name = "cosim"
    help = ("couple Co-Simulation FMUs with a fixed communication step "
            "(config in cosim/*.toml); write DIR/NAME.csv and DIR/NAME.json")

    @staticmethod
    def setup(p):
        p.add_argument("config", help="configuration file (.toml path or stem in cosim/)")
        p.add_argument("--step", type=float, default=None,
                       help="communication step in s (default: the config's)")
        p.add_argument("--method", choices=COSIM_METHODS, default=None,
                       help="coupling order (default: the config's)")
        p.add_argument("--stop-time", type=float, default=None, help="end time in s")
        p.add_argument("--set", dest="sets", action="append", metavar="FMU.PARAM=VALUE",
                       help="override one parameter of one FMU (repeatable)")
        _results_out(p)
        _fmu_dir(p)
        p.add_argument("--cosim-dir", default=None,
                       help="folder of the configuration files (default cosim/)")
        p.add_argument("--name", dest="result_name", default=None,
                       help="name of the result files (default: the configuration's name, "
                            "plus a tag of --step/--method/--stop-time/--set when given)")
        p.add_argument("--engine", choices=("builtin", "ecos"), default="builtin",
                       help="builtin: the project's master (Gauss-Seidel, Jacobi or "
                            "iterative); ecos: the ecos engine (Jacobi)")
        p.add_argument("--processes", action="store_true",
                       help="with --engine ecos: every FMU in a process of its own")
        p.add_argument("--export-ssp", metavar="FILE.ssp", default=None,
                       help="write the system as an SSP 1.0 archive instead of running it")
        _format_option(p)

    @staticmethod
    def run(args):
        from .errors import CosimConfigError
        from .cosim import load_config, run_cosim
        overrides = parse_sets(args.sets)
        cfg = load_config(args.config, cosim_dir=args.cosim_dir, fmu_dir=args.fmu_dir)
        if args.export_ssp is not None:
            import zipfile
            from .ssp import write_ssp
            if overrides or args.step or args.method or args.stop_time:
                raise CosimConfigError("--export-ssp writes the configuration as it is; "
                                       "--set, --step, --method and --stop-time do not "
                                       "apply", source=str(args.config))
            path = write_ssp(cfg, args.export_ssp)
            with zipfile.ZipFile(path) as z:
                n = len(z.namelist())
            print(f"{cfg.name}: SSP 1.0 archive -> {path} ({n} files)")
            return 0
        formats = _formats(args)
        changed = {k: v for k, v in (("step", args.step), ("method", args.method),
                                     ("stop_time", args.stop_time)) if v is not None}
        if args.engine == "ecos":
            changed["engine"] = "ecos"
        name = args.result_name or run_name(cfg.name, {**changed, **overrides})
        if args.engine == "ecos":
            if args.method not in (None, "jacobi"):
                raise CosimConfigError("ecos couples the FMUs in Jacobi order only; "
                                       "use --engine builtin for " + args.method,
                                       source=str(args.config))
            from .ecos_engine import run_ecos
            r = run_ecos(cfg, step=args.step, stop_time=args.stop_time,
                         processes=args.processes, out_dir=args.out, write=True,
                         overrides=overrides, name=check_name(name), formats=formats)
        else:
            if args.processes:
                raise CosimConfigError("--processes needs --engine ecos",
                                       source=str(args.config))
            r = run_cosim(cfg, step=args.step, method=args.method,
                          stop_time=args.stop_time, out_dir=args.out, write=True,
                          fmu_dir=args.fmu_dir, cosim_dir=args.cosim_dir,
                          overrides=overrides, name=check_name(name), formats=formats)
        m = r.metadata["master"]
        print(f"{r.scenario}: {m['n_steps']} steps of {m['step']:g} s ({m['engine']}, "
              f"{m['method']}{', one process per FMU' if m.get('processes') else ''}) to "
              f"t = {r.time[-1]:g} s in {r.metadata['wall_time_s']:.2f} s -> "
              f"{', '.join(str(p) for p in (r.csv_path, r.parquet_path, r.json_path) if p)}")
        return 0


# =====================================================================
# Regression: make-references, compare
# =====================================================================

class MakeReferencesCommand:
    """``pyharness make-references [SCENARIO ...] [--route scipy|rumoca]``."""

    name = "make-references"
    help = ("write tests/reference_results/<scenario>.csv from an independent route "
            "(scipy equations or rumoca), never the FMU")

    @staticmethod
    def setup(p):
        p.add_argument("scenarios", nargs="*", help="scenario names (default: every scenario "
                                                    "in tolerances.toml)")
        p.add_argument("--route", choices=REFERENCE_ROUTES, default=None,
                       help="independent route (default: each scenario's route in "
                            "tolerances.toml)")
        p.add_argument("--ref-dir", default=None,
                       help="reference folder (default tests/reference_results/)")
        _scenario_dir(p)

    @staticmethod
    def run(args):
        import json
        from pathlib import Path

        from . import regression as rg
        rdir = Path(args.ref_dir or rg.REFERENCE_DIR)
        config = rg.load_config(rdir / rg.TOLERANCE_FILE)
        names = args.scenarios or rg.configured_scenarios(config, args.scenario_dir)
        for n in names:
            p = rg.make_reference(n, route=args.route, config=config, ref_dir=rdir,
                                  scenario_dir=args.scenario_dir)
            meta = json.loads(p.with_suffix(".meta.json").read_text())
            print(f"{n:28s} route {meta['route']:6s} {meta['wall_time_s']:7.2f} s -> {p}",
                  flush=True)
        return 0


class CompareCommand:
    """``pyharness compare [SCENARIO ...] [--results DIR] [--out DIR]``."""

    name = "compare"
    help = ("compare scenario results with the committed reference CSVs "
            "(tube in value and time); exit code = number of failed scenarios")

    @staticmethod
    def setup(p):
        p.add_argument("scenarios", nargs="*", help="scenario names (default: all configured)")
        p.add_argument("--results", default="results",
                       help="result folder (default results/); missing results are run")
        p.add_argument("--out", default="regression_out",
                       help="folder for diff CSVs and plots of failures (default "
                            "regression_out/)")
        p.add_argument("--ref-dir", default=None,
                       help="reference folder (default tests/reference_results/)")
        _common(p)
        p.add_argument("--runs", nargs=2, default=None, metavar=("A", "B"),
                       help="instead: compare run B with run A (results in --results) with "
                            "the same tube, one plot per signal in --out; exit code 1 if "
                            "B leaves the tube")
        p.add_argument("--signal", default=None, metavar="NAME[,NAME]",
                       help="with --runs: compare only these signals (default: all in common)")
        p.add_argument("--atol", type=float, default=None, help="with --runs: absolute "
                       "tolerance (default: tolerances.toml's [defaults])")
        p.add_argument("--rtol", type=float, default=None, help="with --runs: relative tolerance")
        p.add_argument("--dt", type=float, default=None, help="with --runs: time tolerance [s]")

    @staticmethod
    def run(args):
        from pathlib import Path

        from . import regression as rg
        if args.runs:
            return CompareCommand.runs(args)
        rdir = Path(args.ref_dir or rg.REFERENCE_DIR)
        config = rg.load_config(rdir / rg.TOLERANCE_FILE)
        names = args.scenarios or rg.configured_scenarios(config, args.scenario_dir)
        failed = 0
        for n in names:
            c = rg.compare_scenario(n, results_dir=args.results, out_dir=args.out,
                                    ref_dir=rdir, config=config, fmu_dir=args.fmu_dir,
                                    scenario_dir=args.scenario_dir)
            print(c.report(), flush=True)
            failed += not c.passed
        print(f"\n{len(names) - failed} of {len(names)} scenarios match their references"
              + (f"; failure files in {args.out}/" if failed else ""))
        return failed

    @staticmethod
    def runs(args):
        """``compare --runs A B``: two runs, one tube plot per signal."""
        import dataclasses

        from . import regression as rg
        from .errors import UsageError
        tol = rg.load_config().defaults
        for k in ("atol", "rtol", "dt"):
            v = getattr(args, k)
            if v is not None:
                if not v >= 0:
                    raise UsageError(f"--{k} {v!r} must be >= 0")
                tol = dataclasses.replace(tol, **{k: v})
        signals = None
        if args.signal is not None:
            signals = [s.strip() for s in args.signal.split(",") if s.strip()]
        a, b = args.runs
        c = rg.compare_runs(a, b, results_dir=args.results, out_dir=args.out,
                            signals=signals, tolerance=tol)
        print(c.report())
        for s in c.signals:
            if s.passed:
                print(f"  {s.name}: within the tube (largest |{b} - {a}| "
                      f"{s.max_abs_error:.3g})")
        return 0 if c.passed else 1


# =====================================================================
# Plots
# =====================================================================

class PlotCommand:
    """``pyharness plot [SCENARIO ...] [--results DIR] [--out DIR] [--gif NAME]``."""

    name = "plot"
    help = "draw the thesis figures (PNGs) and an arm animation (GIF) from results"

    @staticmethod
    def setup(p):
        p.add_argument("scenarios", nargs="*",
                       help="scenario names (default: every result in --results)")
        p.add_argument("--results", default="results",
                       help="result folder (default results/)")
        p.add_argument("--out", default=None, help="plot folder (default RESULTS/plots)")
        p.add_argument("--gif", default="auto",
                       help=f"scenario to animate (default: the first arm scenario named, or "
                            f"{GIF_SCENARIO} when none is named; 'none' for no animation)")
        p.add_argument("--signal", default=None, metavar="NAME[,NAME]",
                       help="plot these recorded signals of the runs (SCENARIO ... or "
                            "--runs) into one PNG instead of the figure set")
        p.add_argument("--runs", nargs="+", default=None, metavar="RUN",
                       help="with --signal: result names in --results (several overlay)")
        p.add_argument("--tmin", type=float, default=None, help="with --signal: from [s]")
        p.add_argument("--tmax", type=float, default=None, help="with --signal: to [s]")
        p.add_argument("--logy", action="store_true",
                       help="with --signal: |value| on a logarithmic axis")

    @staticmethod
    def run(args):
        if args.signal is not None:
            from pathlib import Path

            from .errors import UsageError
            from .plots import plot_signals
            runs = list(args.runs or []) + list(args.scenarios or [])
            signals = [s.strip() for s in args.signal.split(",") if s.strip()]
            if not runs or not signals:
                raise UsageError("plot --signal NAME[,NAME] needs one or more runs "
                                 "(plot RUN ... --signal x, or --runs A B)")
            out = None
            if args.out is not None:
                stem = runs[0] + (f"_and_{len(runs) - 1}" if len(runs) > 1 else "")
                out = Path(args.out) / f"{stem}_{'_'.join(signals)[:60]}.png"
            print(plot_signals(signals, runs, args.results, out, tmin=args.tmin,
                               tmax=args.tmax, logy=args.logy))
            return 0
        from .plots import plot_all
        gif = None if str(args.gif).lower() == "none" else args.gif
        paths = plot_all(args.scenarios or None, args.results, args.out, gif=gif)
        for p in paths:
            print(p)
        print(f"{len(paths)} files written")
        return 0


# =====================================================================
# Thesis tables
# =====================================================================

class Table41Command:
    name = "table41"
    help = ("print Table 4.1 (steady-state errors) with the thesis's rows and ours for "
            "every controller, on the thesis trajectory and on a second one")

    @staticmethod
    def setup(p):
        _fmu_dir(p)
        p.add_argument("--amplitude", type=float, default=20.0,
                       help="second trajectory: ref_amplitude [rad] (default 20)")
        p.add_argument("--move-time", type=float, default=1.0,
                       help="second trajectory: ref_moveTime [s] (default 1)")
        p.add_argument("--hold-time", type=float, default=1.0,
                       help="second trajectory: ref_holdTime [s] (default 1)")

    @staticmethod
    def run(args):
        from .table41 import main as table41_main
        return table41_main(fmu_dir=args.fmu_dir, amplitude=args.amplitude,
                            move_time=args.move_time, hold_time=args.hold_time)


class ThesisTableCommand:
    name = "thesis-table"
    help = "simulate every scenario and print the thesis's numbers beside ours"

    @staticmethod
    def setup(p):
        p.add_argument("--markdown", action="store_true", help="print a markdown table")
        p.add_argument("--write", metavar="PATH", default=None,
                       help="also write the table to PATH (with a heading if --markdown)")
        _fmu_dir(p)
        p.add_argument("--update-readme", action="store_true",
                       help="also replace the results table in README.md")

    @staticmethod
    def run(args):
        from pathlib import Path

        from . import thesis_table as tt
        rows = tt.compute_rows(fmu_dir=args.fmu_dir)
        text = tt.format_table(rows, markdown=args.markdown)
        sys.stdout.write(text)
        if args.write:
            out = Path(args.write)
            out.parent.mkdir(parents=True, exist_ok=True)
            out.write_text((tt.MARKDOWN_HEADER if args.markdown else "") + text)
        if args.update_readme:
            tt.update_readme(text if args.markdown else tt.format_table(rows, markdown=True))
        return 0


# =====================================================================
# Sweeps
# =====================================================================

class SweepCommand:
    """``pyharness sweep FILE.toml [--backend B] [--workers N] [--out PATH]``."""

    name = "sweep"
    help = ("run a parameter sweep file (grid or Latin hypercube) and write one table "
            "with the metrics of every run")

    @staticmethod
    def setup(p):
        p.add_argument("file", help="sweep file (sweeps/NAME.toml, or a name in sweeps/)")
        p.add_argument("--backend", choices=SWEEP_BACKENDS, default="processes",
                       help="processes (default), dask (LocalCluster, or --scheduler) "
                            "or serial")
        p.add_argument("--workers", type=int, default=2,
                       help="worker processes (default 2)")
        p.add_argument("--out", default=None,
                       help="result table (default: the file's 'out', else "
                            "results/sweeps/NAME.csv)")
        p.add_argument("--scheduler", default=None,
                       help="address of a running Dask scheduler (implies --backend dask)")
        p.add_argument("--max-runs", type=int, default=None,
                       help="do at most this many of the missing runs")
        p.add_argument("--timeout", type=float, default=None,
                       help="wall time allowed for one run in s (default: the file's, "
                            "else 300)")
        p.add_argument("--retry-failed", action="store_true",
                       help="redo runs recorded as failed")
        p.add_argument("--restart", action="store_true",
                       help="the table holds rows of another design: keep it as "
                            "NAME.csv.bak and start a new one (without this, such a table "
                            "is refused and left untouched)")
        p.add_argument("--parquet", action="store_true",
                       help="also write NAME.parquet (needs pyarrow)")
        p.add_argument("--no-progress", action="store_true", help="no progress bar")
        _common(p)

    @staticmethod
    def run(args):
        from .sweep import run_sweep_file
        client = None
        backend = args.backend
        if args.scheduler:
            from dask.distributed import Client
            client, backend = Client(args.scheduler), "dask"
        try:
            r = run_sweep_file(args.file, backend=backend, workers=args.workers,
                               out=args.out, client=client, fmu_dir=args.fmu_dir,
                               scenario_dir=args.scenario_dir,
                               progress=False if args.no_progress else None,
                               max_runs=args.max_runs, retry_failed=args.retry_failed,
                               parquet=args.parquet, timeout=args.timeout,
                               restart=args.restart)
        except KeyboardInterrupt:
            print("interrupted: the finished runs are in the table; run the same command "
                  "again to resume", file=sys.stderr)
            return 130
        finally:
            if client is not None:
                client.close()
        n_fail = len(r.failed)
        print(f"{len(r.rows)} runs in {r.path}: {r.n_ok} ok, {n_fail} failed "
              f"({r.executed} run now in {r.wall_time:.1f} s, {r.skipped} already done"
              + (f", {r.pending} still missing" if r.pending else "") + ")")
        for row in r.failed[:10]:
            print(f"  run {row['run_id']} ({row['scenario']}): {row['error'][:200]}")
        if n_fail > 10:
            print(f"  ... and {n_fail - 10} more failed runs")
        return 0


# =====================================================================

class NNStudyCommand:
    """``pyharness nn-study iterations|learning|generalisation``: :func:`pyharness.nn_study.main`."""

    name = "nn-study"
    help = ("neural-controller studies: Table 4.1 errors against the iterations per "
            "evaluation (from the nn_iterations sweep), learning curves over 20 periods, "
            "generalisation to an unseen trajectory after learning")

    @staticmethod
    def setup(p):
        p.add_argument("study", choices=("iterations", "learning", "generalisation"))
        p.add_argument("--table", default="results/sweeps/nn_iterations.csv",
                       help="iterations: the sweep's result table")
        p.add_argument("--plot", help="PNG to write (default docs/figures/nn_<study>.png)")
        _fmu_dir(p)
        p.add_argument("--scenarios", nargs="*", help="learning, generalisation: scenario "
                       "names (default: LEARNING_SCENARIOS, GENERALISATION_SCENARIOS)")
        p.add_argument("--reuse", action="store_true",
                       help="learning: read results/nn_learning.csv instead of running")

    @staticmethod
    def run(args):
        from .nn_study import main
        return main(args.study, table=args.table, plot=args.plot, fmu_dir=args.fmu_dir,
                    scenarios=args.scenarios, reuse=args.reuse)


class RobotTableCommand:
    """``pyharness robot-table ROBOT``: :func:`pyharness.robot_table.main`."""

    name = "robot-table"
    help = ("Table 4.1-style errors of the PUMA 560 or the SCARA: hold and move error per "
            "joint for every controller and uncertainty case")

    @staticmethod
    def setup(p):
        _robot(p)
        p.add_argument("--write", metavar="PATH", help="also write the table (markdown) to PATH")

    @staticmethod
    def run(args):
        from .robot_table import main
        return main(args.robot, fmu_dir=args.fmu_dir, write=args.write)


class RobotPlotsCommand:
    """``pyharness robot-plots ROBOT``: :func:`pyharness.robot_plots.main`."""

    name = "robot-plots"
    help = ("figures of the PUMA 560 or the SCARA (joint angles, errors, 3D end-effector "
            "path per scenario) and a 3D animation of the robot (GIF)")

    @staticmethod
    def setup(p):
        _robot(p)
        p.add_argument("--scenarios", nargs="*", help="cases to draw (default pd, "
                       "ctc_structured, ctc_ffc_unstructured, line)")
        p.add_argument("--out", default="docs/figures/robots", help="output folder")
        p.add_argument("--animation", default="ctc", help="case to animate ('' for none)")

    @staticmethod
    def run(args):
        from .robot_plots import main
        return main(args.robot, scenarios=args.scenarios, out=args.out, fmu_dir=args.fmu_dir,
                    animation=args.animation)


COMMANDS = (BuildCommand, FmusCommand, RunCommand, ListCommand, SimulateAllCommand,
            CosimCommand, MakeReferencesCommand, CompareCommand, PlotCommand,
            Table41Command, ThesisTableCommand, SweepCommand, NNStudyCommand,
            RobotTableCommand, RobotPlotsCommand)
"""Every subcommand, in the order ``--help`` lists them."""


_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def _glue_negative_numbers(argv):
    """``--step -1e-3`` -> ``--step=-1e-3``: argparse takes ``-1e-3`` for an option
    (it recognises ``-1`` and ``-0.5`` only), and the value would never reach the
    check that refuses it with a clear message."""
    out = []
    for tok in argv:
        if out and _NEGATIVE_NUMBER.match(tok) and out[-1].startswith("--") \
                and "=" not in out[-1]:
            out[-1] = f"{out[-1]}={tok}"
        else:
            out.append(tok)
    return out


def build_parser():
    """The argument parser with every subcommand.

    Returns
    -------
    argparse.ArgumentParser
    """
    parser = argparse.ArgumentParser(prog="pyharness",
                                     description="Modelica/FMU harness of the ArmTracking "
                                                 "models")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for cmd in COMMANDS:
        p = sub.add_parser(cmd.name, help=cmd.help, description=cmd.help)
        cmd.setup(p)
        p.set_defaults(func=cmd.run)
    return parser


def main(argv=None):
    """Run the command line.

    Parameters
    ----------
    argv : list of str, optional
        Arguments without the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        Exit code: 0, the command's own count of failures, 1 for a user error,
        2 without a command.
    """
    parser = build_parser()
    args = parser.parse_args(_glue_negative_numbers(sys.argv[1:] if argv is None else argv))
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        _refuse_empty_folders(args)
        return int(args.func(args) or 0)
    except _user_errors() as exc:
        print(f"error: {_one_line(exc)}", file=sys.stderr)
        return 1


def main_exit():
    """Entry point of the ``pyharness`` console script: ``sys.exit(main())``."""
    sys.exit(main())
