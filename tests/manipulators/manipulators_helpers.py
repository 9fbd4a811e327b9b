"""Helpers of the manipulator tests: the Robotics Toolbox models (the independent reference)
and the bench FMUs of ArmTracking.Manipulators.Examples evaluated at given states.

The toolbox models are built here from the published numbers, not read from the Modelica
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

def toolbox_puma560():
    import roboticstoolbox as rtb
    return rtb.models.DH.Puma560()


def toolbox_scara():
    """The SCARA of Manipulators.Robots.Scara: Cobra600 geometry, assumed dynamics."""
    from roboticstoolbox import DHRobot, PrismaticDH, RevoluteDH
    links = [
        RevoluteDH(d=0.387, a=0.325, alpha=0.0, m=8.0, r=[-0.1625, 0, 0],
                   I=[0.0064, 0.07362, 0.07362, 0, 0, 0], Jm=3e-5, G=80.0, B=1e-4,
                   Tc=[0.05, -0.05]),
        RevoluteDH(d=0.0, a=0.275, alpha=np.pi, m=5.0, r=[-0.1375, 0, 0],
                   I=[0.004, 0.03351, 0.03351, 0, 0, 0], Jm=3e-5, G=50.0, B=1e-4,
                   Tc=[0.03, -0.03]),
        PrismaticDH(theta=0.0, a=0.0, alpha=0.0, m=1.0, r=[0, 0, -0.1],
                    I=[0.003433, 0.003433, 0.0002, 0, 0, 0], Jm=1e-5, G=314.159, B=2e-5,
                    Tc=[0.005, -0.005]),
        RevoluteDH(d=0.0, a=0.0, alpha=0.0, m=0.5, r=[0, 0, 0],
                   I=[0.0002, 0.0002, 0.0004, 0, 0, 0], Jm=1e-5, G=30.0, B=5e-5,
                   Tc=[0.01, -0.01]),
    ]
    return DHRobot(links, name="SCARA (Cobra600 kinematics)")


def toolbox_planar2r(b=(0.05, 0.03)):
    """The thesis's arm (Table 2.1) as a DHRobot, gravity along -y (Planar2RBench's b1, b2)."""
    from roboticstoolbox import DHRobot, RevoluteDH
    a1, a2, m1, m2, I1, I2 = 0.25, 0.15, 1.95, 0.93, 0.098, 0.098
    links = [RevoluteDH(a=a1, m=m1, r=[-a1 / 2, 0, 0], I=[0, 0, I1, 0, 0, 0], Jm=0, G=1, B=b[0]),
             RevoluteDH(a=a2, m=m2, r=[-a2 / 2, 0, 0], I=[0, 0, I2, 0, 0, 0], Jm=0, G=1, B=b[1])]
    robot = DHRobot(links, name="Planar2R")
    robot.gravity = [0, -9.81, 0]
    return robot


TOOLBOX = {"puma560": toolbox_puma560, "scara": toolbox_scara, "planar2r": toolbox_planar2r}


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
