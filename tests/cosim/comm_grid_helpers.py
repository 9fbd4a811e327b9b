"""Drive a Co-Simulation FMU of the project with fmpy's FMU2Slave on a given list of
communication points, recording outputs at every point (tests/cosim/test_grid_independence.py).

Kept apart from the test so the same runs can be repeated on other builds of the FMUs
(e.g. ones built with an older runtime) by a script outside the test suite.
"""
import shutil
import tempfile

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Slave

from pyharness import scenarios as _sc

H = 1e-3            # communication step [s]
SHIFT = 1e-13       # offset of the shifted grids [s]
GRIDS = ("exact", "accumulated", "early", "late")


def grid_points(kind, n, h=H, shift=SHIFT):
    """Communication points t_0 = 0, ..., t_n of one kind of importer grid.

    exact        t_k = k*h
    accumulated  t_{k+1} = t_k + h in floating point (as ecos and many masters do)
    early, late  t_k = k*h -/+ shift for k >= 1 (t_0 = 0)
    """
    k = np.arange(n + 1, dtype=float)
    if kind == "exact":
        return k * h
    if kind == "accumulated":
        t = np.empty(n + 1)
        t[0] = acc = 0.0
        for i in range(1, n + 1):
            acc += h
            t[i] = acc
        return t
    if kind in ("early", "late"):
        t = k * h + (-shift if kind == "early" else shift)
        t[0] = 0.0
        return t
    raise ValueError(f"unknown grid '{kind}' (known: {', '.join(GRIDS)})")


def scenario_settings(name):
    """(FMU stem, relative tolerance, start values) of a scenario in scenarios/."""
    sets = _sc.load_parameter_sets()
    sc = _sc.load_scenario(name, parameter_sets=sets)
    values, _ = _sc.resolve_parameters(sc, sets)
    return sc.fmu, sc.relative_tolerance, values


class SlaveRunner:
    """One FMU, extracted once; every run is a fresh instance (no reset in between)."""

    def __init__(self, path):
        self.md = fmpy.read_model_description(str(path), validate=False)
        self.unzip = tempfile.mkdtemp(prefix="comm_grid_")
        fmpy.extract(str(path), unzipdir=self.unzip)
        self.vars = {v.name: v for v in self.md.modelVariables}

    def run(self, points, names, tolerance, start_values):
        """Outputs ``names`` at every communication point: array (len(points), len(names)).

        instantiate, setupExperiment(tolerance, points[0], points[-1]), start values,
        enter/exit initialization, then fmi2DoStep(points[i], points[i+1] - points[i]).
        """
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip,
                        modelIdentifier=self.md.coSimulation.modelIdentifier,
                        instanceName="grid")
        fmu.instantiate()
        try:
            fmu.setupExperiment(tolerance=tolerance, startTime=float(points[0]),
                                stopTime=float(points[-1]))
            for name, value in start_values.items():
                v = self.vars[name]
                if v.type == "Real":
                    fmu.setReal([v.valueReference], [float(value)])
                elif v.type in ("Integer", "Enumeration"):
                    fmu.setInteger([v.valueReference], [int(value)])
                elif v.type == "Boolean":
                    fmu.setBoolean([v.valueReference], [bool(value)])
                else:
                    raise TypeError(f"{name}: cannot set a {v.type} start value")
            fmu.enterInitializationMode()
            fmu.exitInitializationMode()
            vrs = [self.vars[n].valueReference for n in names]
            out = np.empty((len(points), len(names)))
            out[0] = fmu.getReal(vrs)
            for i in range(len(points) - 1):
                # fmpy raises an exception when fmi2DoStep does not return fmi2OK
                fmu.doStep(currentCommunicationPoint=float(points[i]),
                           communicationStepSize=float(points[i + 1] - points[i]))
                out[i + 1] = fmu.getReal(vrs)
            fmu.terminate()
        finally:
            fmu.freeInstance()
        return out

    def close(self):
        shutil.rmtree(self.unzip, ignore_errors=True)
