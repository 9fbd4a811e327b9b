"""pyharness: run, sweep, co-simulate and check the ArmTracking FMUs.

The public API, importable from the package itself::

    import pyharness as ph
    r = ph.run_scenario("arm_pd", overrides={"Kp": 5.0}, write=False)
    df = r.to_pandas()

Functions and classes are loaded on first use (PEP 562), so ``import
pyharness`` and the command line start without numpy, fmpy or matplotlib;
the error classes of :mod:`pyharness.errors` are loaded at once (they are
small).
"""

from __future__ import annotations

from importlib import import_module

from .errors import (CheckError, CosimConfigError, CosimStepError, FMUFileError,  # noqa: F401
                     FMUNotFoundError, HarnessError, HarnessWarning, MissingFileError,
                     NotCoSimulationError, PlotError, ReferenceRouteError, RegressionError,
                     ResultError, ScenarioError, SchemaError, SimulationError, SweepError,
                     SweepWarning, ToleranceConfigError, UsageError)

__version__ = "0.2.0"

_LAZY = {
    # scenarios
    "Scenario": "scenarios",
    "ParameterSet": "scenarios",
    "load_scenario": "scenarios",
    "load_scenarios": "scenarios",
    "load_parameter_sets": "scenarios",
    "resolve_parameters": "scenarios",
    # FMUs
    "FMUInfo": "fmu",
    "FMUInstance": "fmu",
    "read_fmu": "fmu",
    "check_run": "fmu",
    "tunable_parameters": "fmu",
    # runs and results
    "run_scenario": "runner",
    "Result": "results",
    "read_result": "results",
    "write_results": "results",
    # metrics
    "tracking_metrics": "metrics",
    # co-simulation
    "run_cosim": "cosim",
    "cosimulate": "cosim",
    # sweeps
    "run_sweep": "sweep",
    "run_sweep_file": "sweep",
    "load_sweep": "sweep",
    "read_table": "sweep",
    # regression
    "compare_scenario": "regression",
    "compare_result": "regression",
    # plots
    "plot_scenario": "plots",
    "animate_arm": "plots",
}

__all__ = sorted([*_LAZY, "__version__",
                  "HarnessError", "HarnessWarning", "UsageError", "MissingFileError",
                  "ScenarioError", "SchemaError", "CheckError", "FMUNotFoundError",
                  "FMUFileError", "SimulationError", "ResultError", "CosimConfigError",
                  "NotCoSimulationError", "CosimStepError", "PlotError", "RegressionError",
                  "ToleranceConfigError", "ReferenceRouteError", "SweepError",
                  "SweepWarning"])


def __getattr__(name):
    mod = _LAZY.get(name)
    if mod is None:
        raise AttributeError(f"module 'pyharness' has no attribute {name!r}")
    value = getattr(import_module(f".{mod}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
