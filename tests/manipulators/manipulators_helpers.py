"""Helpers of the manipulator tests: the Robotics Toolbox models (the independent reference,
:mod:`pyharness.reference.manipulators`) and the bench FMUs of
ArmTracking.Manipulators.Examples evaluated at given states.

The toolbox models are built from the published numbers, not read from the Modelica
sources: the PUMA 560 is the toolbox's own ``models.DH.Puma560``; the SCARA (the toolbox's
Cobra600 kinematics, which has no dynamics) and the planar arm are ``DHRobot`` objects made
from the numbers stated in the Modelica models' documentation.
"""

import itertools
import pathlib
import shutil
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from pyharness.reference import manipulators as rm  # noqa: E402

FMU_DIR = ROOT / "fmus"
BENCHES = {
    "puma560": "ArmTracking_Manipulators_Examples_Puma560Bench",
    "scara": "ArmTracking_Manipulators_Examples_ScaraBench",
    "planar2r": "ArmTracking_Manipulators_Examples_Planar2RBench",
}


def fmu_path(stem):
    path = FMU_DIR / f"{stem}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    return path


# ---------------------------------------------------------------- toolbox models
# The toolbox models live in pyharness.reference.manipulators (also the scipy route of the
# scenarios' references); Planar2RBench's robot has viscous friction b1 = 0.05, b2 = 0.03.

TOOLBOX = {"puma560": rm.puma560, "scara": rm.scara,
           "planar2r": lambda: rm.planar2r(b=(0.05, 0.03))}


def random_states(robot, count, seed):
    """count states (q, qd, qdd): revolute q in [-pi, pi], prismatic q in [0, 0.2] m,
    qd in [-2, 2], qdd in [-5, 5] (per joint, in rad or m); nonzero velocities, so the
    Coulomb friction has a defined sign."""
    rng = np.random.default_rng(seed)
    n = robot.n
    prism = np.array([not link.isrevolute for link in robot.links])
    q = np.where(prism, rng.uniform(0.0, 0.2, (count, n)), rng.uniform(-np.pi, np.pi, (count, n)))
    qd = rng.uniform(-2, 2, (count, n))
    qdd = rng.uniform(-5, 5, (count, n))
    return q, qd, qdd


# ---------------------------------------------------------------- bench FMUs

def _names(base, shape):
    return [f"{base}[{','.join(str(i + 1) for i in idx)}]"
            for idx in itertools.product(*(range(s) for s in shape))]


class Bench:
    """A bench FMU instantiated once (Model Exchange or Co-Simulation, fmpy's low-level API):
    the inputs q, qd, qdd are set and the outputs tau, M, tau_g, T read back, for as many
    states as wanted, without time passing (the outputs are algebraic in the inputs)."""

    def __init__(self, stem, n, fmi_type="ModelExchange", start_values=None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model, FMU2Slave
        path = fmu_path(stem)
        self.n = n
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self._dir = extract(str(path))
        cls, part = (FMU2Model, self.md.modelExchange) if fmi_type == "ModelExchange" else \
            (FMU2Slave, self.md.coSimulation)
        self.fmu = cls(guid=self.md.guid, unzipDirectory=self._dir,
                       modelIdentifier=part.modelIdentifier, instanceName="bench")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (start_values or {}).items():
            self.fmu.setReal([self.vr[name]], [float(value)])
        self.fmu.exitInitializationMode()
        if fmi_type == "ModelExchange":
            self.fmu.enterContinuousTimeMode()
        self._in = [self.vr[x] for x in _names("q", (n,)) + _names("qd", (n,)) +
                    _names("qdd", (n,))]
        self._out = {"tau": [self.vr[x] for x in _names("tau", (n,))],
                     "M": [self.vr[x] for x in _names("M", (n, n))],
                     "tau_g": [self.vr[x] for x in _names("tau_g", (n,))],
                     "T": [self.vr[x] for x in _names("T", (4, 4))]}

    def evaluate(self, q, qd, qdd):
        self.fmu.setReal(self._in, list(np.r_[q, qd, qdd]))
        n = self.n
        get = self.fmu.getReal
        return {"tau": np.array(get(self._out["tau"])),
                "M": np.array(get(self._out["M"])).reshape(n, n),
                "tau_g": np.array(get(self._out["tau_g"])),
                "T": np.array(get(self._out["T"])).reshape(4, 4)}

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self._dir, ignore_errors=True)


def relative_error(value, reference):
    """max |value - reference| / max |reference| (norm-wise: entries of a torque vector or of M
    that happen to be near zero do not blow the measure up)."""
    value, reference = np.asarray(value), np.asarray(reference)
    return float(np.max(np.abs(value - reference)) / np.max(np.abs(reference)))


def simulate(stem, outputs, *, fmi_type, start_values=None, stop_time=None, output_interval=None,
             rtol=1e-8):
    import fmpy
    return fmpy.simulate_fmu(str(fmu_path(stem)), fmi_type=fmi_type, output=list(outputs),
                             start_values=dict(start_values or {}), stop_time=stop_time,
                             output_interval=output_interval, relative_tolerance=rtol,
                             validate=False)
