"""Every error the harness raises for a user's input, under one base.

:class:`HarnessError` is the base of the harness's own errors; each error
also subclasses the built-in it refines (``ValueError`` for input that is
wrong as written, ``RuntimeError`` for a run that failed, ``FileNotFoundError``
for a missing file), as python-control's ``control/exception.py`` does, so
``except ValueError`` keeps working for callers who used it.

The command line catches :class:`HarnessError` (and the exporter's
``ExportError``) and prints one line; anything else is a bug and shows its
traceback.

The classes are importable from here and from the modules that raise them
(``pyharness.scenarios.ScenarioError`` is :class:`ScenarioError`).
"""

from __future__ import annotations

import difflib

__all__ = [
    "HarnessError",
    "HarnessWarning",
    "UsageError",
    "MissingFileError",
    "ScenarioError",
    "SchemaError",
    "CheckError",
    "FMUNotFoundError",
    "FMUFileError",
    "SimulationError",
    "ResultError",
    "CosimConfigError",
    "NotCoSimulationError",
    "CosimStepError",
    "CosimIterationError",
    "SSPExportError",
    "UnitError",
    "EcosUnavailableError",
    "PlotError",
    "RegressionError",
    "ToleranceConfigError",
    "ReferenceRouteError",
    "SweepError",
    "SweepWarning",
    "close_matches",
]


class HarnessError(Exception):
    """Base of every error the harness raises for a user's input or run."""


class HarnessWarning(UserWarning):
    """Base of the harness's warnings."""


class UsageError(HarnessError, ValueError):
    """A command-line argument or function argument that cannot be used."""


class MissingFileError(HarnessError, FileNotFoundError):
    """A file the harness was told to read does not exist."""


# ----------------------------------------------------------- scenarios, runs

class ScenarioError(HarnessError, ValueError):
    """A scenario cannot be used as written.

    Parameters
    ----------
    problems : list of str
        Every problem found; the message joins them on one line.
    source : str, optional
        File (or scenario name) the problems belong to.
    """

    def __init__(self, problems, source=None):
        self.problems = list(problems) if not isinstance(problems, str) else [problems]
        self.source = source
        head = f"{source}: " if source else ""
        if len(self.problems) == 1:
            msg = head + self.problems[0]
        else:
            msg = head + f"{len(self.problems)} problems: " + "; ".join(self.problems)
        super().__init__(msg)


class SchemaError(ScenarioError):
    """A scenario or parameter-set file does not match its schema."""


class CheckError(ScenarioError):
    """A run was refused before simulating (unknown name, bad value)."""


class FMUNotFoundError(MissingFileError):
    """The FMU a scenario names does not exist."""


class FMUFileError(HarnessError, ValueError):
    """A file is not a usable FMU (not a zip archive, no or a broken model description,
    not the model the scenario expects)."""


class SimulationError(HarnessError, RuntimeError):
    """The simulation of a scenario failed.

    Attributes
    ----------
    scenario : str
    time_reached : float
        Last communication point the solver completed [s].
    stop_time : float
    cause : str
    log : list of str
        The FMU's log messages (``status category: message``).
    kind : {"diverged", "solver", "unknown"}
        Whether the recorded signals were growing when the run stopped
        (:func:`pyharness.metrics.failure_kind`).
    detail : str
        What ``kind`` was judged by.
    """

    _KIND_TEXT = {"diverged": "the controller diverged (states growing)",
                  "solver": "the solver gave up (states bounded)",
                  "unknown": "diverged or solver: cannot tell"}

    def __init__(self, scenario, time_reached, stop_time, cause, log, kind="unknown",
                 detail=""):
        self.scenario = scenario
        self.time_reached = time_reached
        self.stop_time = stop_time
        self.cause = cause
        self.log = list(log)
        self.kind = kind
        self.detail = detail
        tail = " | ".join(self.log[-5:]) if self.log else "(no FMU log messages)"
        why = self._KIND_TEXT.get(kind, kind) + (f": {detail}" if detail else "")
        super().__init__(f"scenario '{scenario}' failed at t = {time_reached:.6g} s "
                         f"(of {stop_time:g} s), {why}; {cause}; FMU log: {tail}")


class ResultError(HarnessError, OSError):
    """A result cannot be written or read (folder not writable, file missing or broken)."""


# ------------------------------------------------------------- co-simulation

class CosimConfigError(ScenarioError):
    """A co-simulation cannot start as configured (bad key, connection, parameter).

    Raised before any FMU steps; ``problems`` lists every problem found.
    """


class NotCoSimulationError(CosimConfigError):
    """An FMU of the co-simulation has no Co-Simulation interface (or is not FMI 2.0)."""


class CosimStepError(SimulationError):
    """An FMU failed during the co-simulation.

    Attributes
    ----------
    fmu : str
        Name of the failing FMU in the configuration.
    time_reached : float
        Communication point at which the failing call started [s].
    log : list of str
        That FMU's log messages.
    """

    def __init__(self, name, fmu, time_reached, stop_time, cause, log):
        super().__init__(name, time_reached, stop_time, cause, log)
        self.fmu = fmu
        tail = " | ".join(self.log[-5:]) if self.log else "(no FMU log messages)"
        self.args = (f"co-simulation '{name}': FMU '{fmu}' failed at "
                     f"t = {time_reached:.6g} s (of {stop_time:g} s): {cause}; "
                     f"FMU log: {tail}",)


# ------------------------------------------------------- plots, regression

class CosimIterationError(HarnessError, RuntimeError):
    """The iterative co-simulation method's repetitions of a step did not make the coupled
    values agree (reported as a :class:`CosimStepError` naming the time)."""


class SSPExportError(CosimConfigError):
    """A co-simulation configuration cannot be written as a valid SSP archive."""


class UnitError(HarnessError, ValueError):
    """A unit string that is not a product of known symbols."""


class EcosUnavailableError(HarnessError, RuntimeError):
    """ecospy (or its TBB runtime, or its proxy executable) cannot be loaded."""


class PlotError(HarnessError, ValueError):
    """A result cannot be plotted (missing file or signals)."""


class RegressionError(HarnessError, RuntimeError):
    """A comparison could not be made (missing reference, result or signal)."""


class ToleranceConfigError(HarnessError, ValueError):
    """The tolerance file is malformed (e.g. an exception without a comment)."""


class ReferenceRouteError(HarnessError, ValueError):
    """A reference route cannot reproduce a scenario (unsupported model or parameter)."""


# -------------------------------------------------------------------- sweeps

class SweepError(HarnessError, ValueError):
    """A sweep cannot be run as specified (bad file, range, name or metric)."""


class SweepWarning(HarnessWarning):
    """Something in a sweep was adjusted (e.g. a table restarted, its old rows kept in a
    backup)."""


# ------------------------------------------------------------ messages

def close_matches(name, candidates):
    """``'a', 'b'`` of the up to three candidates closest to ``name`` ('' if none).

    A case-insensitive second chance catches ``plant_r`` for ``plant_R``.
    """
    m = difflib.get_close_matches(name, list(candidates), n=3, cutoff=0.6)
    if not m:
        low = {c.lower(): c for c in candidates}
        m = [low[x] for x in difflib.get_close_matches(name.lower(), list(low), n=3,
                                                        cutoff=0.6)]
    return ", ".join(f"'{x}'" for x in m)
