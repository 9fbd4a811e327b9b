"""Reference-CSV regression of the scenario results.

The tube comparison and the tolerance file live in :mod:`pyharness.tube`,
the independent routes in :mod:`pyharness.reference_routes`; this module
compares a scenario's result with its reference and re-exports both.

Reference results live in ``tests/reference_results/<scenario>.csv`` (a
``time`` column and one column per compared signal) with a
``<scenario>.meta.json`` saying how they were produced. They are written by
``python -m pyharness make-references [--route scipy|rumoca]`` from a route
independent of the FMU under test:

``scipy``
    The NumPy/scipy equations of :mod:`pyharness.reference`, written from
    the thesis without the Modelica sources (motor and arm scenarios).
``rumoca``
    rumoca's own compilation and simulation of the same Modelica class
    (a second front end and solver; it shares only the ``.mo`` source).

The parameter values of a reference are those the scenario resolves to
(its parameter sets) on top of the top-level defaults read from the
scenario model's ``.mo`` file, so the exporter and the FMU are not consulted.

Comparison
----------
A result passes when every compared signal lies inside a tube around the
reference; the tube, the tolerance file and the failure artefacts are described
in :mod:`pyharness.tube`.
"""

from __future__ import annotations

import json
from pathlib import Path

from . import scenarios as _sc
from .errors import ReferenceRouteError, RegressionError, ToleranceConfigError
from .results import read_csv, write_csv
from .reference_routes import (THIN_FRACTION, make_reference, modelica_defaults,  # noqa: F401
                               reference_parameters, reference_rumoca, reference_scipy,
                               thin)
from .tube import (REFERENCE_DIR, ROUTES, TOLERANCE_FILE, RegressionConfig,  # noqa: F401
                   ScenarioComparison, ScenarioConfig, SignalComparison, Tolerance,
                   compare_result, compare_signal, load_config, plot_tube, tube_bounds,
                   write_failure_files)

__all__ = [
    "RegressionError",
    "ToleranceConfigError",
    "ReferenceRouteError",
    "Tolerance",
    "ScenarioConfig",
    "RegressionConfig",
    "SignalComparison",
    "ScenarioComparison",
    "REFERENCE_DIR",
    "TOLERANCE_FILE",
    "ROUTES",
    "load_config",
    "configured_scenarios",
    "tube_bounds",
    "compare_signal",
    "compare_result",
    "read_csv",
    "write_csv",
    "modelica_defaults",
    "reference_parameters",
    "reference_scipy",
    "reference_rumoca",
    "make_reference",
    "thin",
    "THIN_FRACTION",
    "compare_scenario",
    "compare_runs",
    "write_failure_files",
]


# ================================================================= comparison

def compare_scenario(name, *, results_dir="results", out_dir="regression_out", ref_dir=None,
                     config=None, run_missing=True, fmu_dir=None, scenario_dir=None):
    """Compare a scenario's result with its committed reference.

    Parameters
    ----------
    name : str
    results_dir : path-like
        Folder with ``NAME.csv`` (run first when missing and ``run_missing``).
    out_dir : path-like
        Where diff CSV and plots go on failure.
    ref_dir : path-like, optional
    config : RegressionConfig, optional
    run_missing : bool
    fmu_dir, scenario_dir : path-like, optional
        Passed to the runner.

    Returns
    -------
    ScenarioComparison

    Raises
    ------
    RegressionError
        If the reference or the result is missing.
    """
    rdir = Path(ref_dir or REFERENCE_DIR)
    config = config or load_config(rdir / TOLERANCE_FILE)
    cfg = config.scenario(name)
    ref_csv = rdir / f"{name}.csv"
    if not ref_csv.is_file():
        raise RegressionError(f"no reference {ref_csv} (run `python -m pyharness "
                              f"make-references {name}`)")
    res_csv = Path(results_dir) / f"{name}.csv"
    if not res_csv.is_file():
        if not run_missing:
            raise RegressionError(f"no result {res_csv}")
        from .runner import run_scenario
        run_scenario(name, out_dir=results_dir, fmu_dir=fmu_dir, scenario_dir=scenario_dir)
    t_ref, ref = read_csv(ref_csv)
    t, actual = read_csv(res_csv)
    cmp = compare_result(name, t_ref, ref, t, actual, cfg)
    if not cmp.passed:
        units = {}
        meta = res_csv.with_suffix(".json")
        if meta.is_file():
            units = json.loads(meta.read_text()).get("units") or {}
        write_failure_files(cmp, out_dir, units)
    return cmp


def configured_scenarios(config, scenario_dir=None):
    """Scenarios of the tolerance file that have a scenario file.

    Parameters
    ----------
    config : RegressionConfig
    scenario_dir : path-like, optional

    Returns
    -------
    list of str
    """
    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR)
    present = {p.stem for p in sdir.glob("*.toml") if p.name != _sc.PARAMETER_SETS_FILE}
    return [n for n in config.scenarios if n in present]


_all_names = configured_scenarios


def compare_runs(reference, actual, *, results_dir="results", out_dir="regression_out",
                 signals=None, tolerance=None, actual_dir=None):
    """Compare two runs with the regression's tube: ``actual`` against ``reference``.

    Parameters
    ----------
    reference, actual : str
        Result names (``NAME.csv`` + ``NAME.json``).
    results_dir : path-like
        Folder of ``reference`` (and of ``actual`` unless ``actual_dir``).
    out_dir : path-like
        Where one tube plot per compared signal goes
        (``REF_vs_ACTUAL.SIGNAL.png``), plus the diff CSV of failed signals.
    signals : sequence of str, optional
        Compared signals; default every signal both runs recorded.
    tolerance : Tolerance, optional
        Default: the ``[defaults]`` of ``tests/reference_results/tolerances.toml``.
    actual_dir : path-like, optional

    Returns
    -------
    ScenarioComparison
        ``files`` lists the plots and the diff CSV.

    Raises
    ------
    RegressionError
        No signal in common, or a requested signal one run does not have.
    """
    from .results import read_result
    ra = read_result(reference, results_dir)
    rb = read_result(actual, actual_dir if actual_dir is not None else results_dir)
    if signals is None:
        signals = [s for s in ra.signals if s in rb.signals]
        if not signals:
            raise RegressionError(f"runs '{reference}' and '{actual}' have no signal in "
                                  f"common")
    else:
        for s in signals:
            for r in (ra, rb):
                if s not in r.signals:
                    raise RegressionError(f"run '{r.name}' ({r.csv_path}) has no signal "
                                          f"'{s}'")
    tol = tolerance if tolerance is not None else load_config().defaults
    name = f"{reference}_vs_{actual}"
    cfg = ScenarioConfig(name, tuple(signals), "scipy", None, {s: tol for s in signals})
    cmp = compare_result(name, ra.time, ra.signals, rb.time, rb.signals, cfg)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    units = {**ra.units, **{k: v for k, v in rb.units.items() if v}}
    files = list(write_failure_files(cmp, out, units)) if not cmp.passed else []
    for s in cmp.signals:
        if s.time is None:
            continue
        # every signal gets its plot, named after the two runs (a failed one replaces the
        # plot write_failure_files made with the generic labels)
        p = plot_tube(name, s, out, units.get(s.name, ""), labels=(reference, actual))
        if p not in files:
            files.append(p)
    cmp.files = files
    return cmp
