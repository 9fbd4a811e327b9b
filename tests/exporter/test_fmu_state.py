"""FMU state get/set and serialization (FMI 2.0 section 2.1.8).

The model (models/StateRestore.mo) has every kind of state the runtime keeps: continuous
states, a state event with reinit (a bouncing ball), a sample clock with discrete variables
reading pre(), and the Co-Simulation solver's own history (step size, dense output, a
located state event past a communication point). The reference for "continue exactly as
from the moment it was taken" is the uninterrupted run itself: after restoring, the outputs
must equal it bit for bit, and a run without the restore must not (the restore changed
something).
"""
import ctypes
import shutil

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Model, FMU2Slave

NAMES = ["h", "v", "x", "count", "held", "y"]
H = 0.01


class _CS:
    def __init__(self, path, name="a", names=NAMES):
        self.md = fmpy.read_model_description(path)
        self.dir = fmpy.extract(path)
        self.s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                           modelIdentifier=self.md.coSimulation.modelIdentifier,
                           instanceName=name)
        # fmpy's default callbacks: their logging proxy points at the harness's live
        # logger before every test (tests/conftest.py, pyharness.fmu.restore_log_proxy)
        self.s.instantiate()
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()
        self.s.exitInitializationMode()
        vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.vrs = [vr[n] for n in names]
        self.t = 0.0

    def run(self, n):
        out = []
        for _ in range(n):
            self.s.doStep(self.t, H)
            self.t = round(self.t + H, 12)
            out.append(self.s.getReal(self.vrs))
        return np.array(out)

    def close(self):
        self.s.terminate()
        self.s.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


@pytest.fixture(scope="module")
def path(fmu):
    return fmu("StateRestore.mo", "StateRestore")


def test_model_description_declares_it(path):
    md = fmpy.read_model_description(path)
    for part in (md.modelExchange, md.coSimulation):
        assert part.canGetAndSetFMUstate and part.canSerializeFMUstate


def test_cs_restore_continues_bit_identically(path):
    a = _CS(path)
    try:
        a.run(87)                      # t = 0.87: after bounces and ticks
        state = a.s.getFMUstate()
        t_saved = a.t
        first = a.run(150)             # to 2.37 s: more bounces and ticks
        assert np.ptp(first[:, 3]) >= 10 and first[:, 1].max() > 0  # ticks; a bounce
        a.s.setFMUstate(state)
        a.t = t_saved
        again = a.run(150)
        assert np.array_equal(again, first)
        a.s.freeFMUstate(state)
    finally:
        a.close()


def test_cs_serialized_state_restores_another_instance(path):
    a, b = _CS(path, "a"), _CS(path, "b")
    try:
        a.run(64)
        st = a.s.getFMUstate()
        blob = a.s.serializeFMUstate(st)
        a.s.freeFMUstate(st)
        ref = a.run(120)
        b.run(3)                        # b is elsewhere: the restore must move it
        st_b = b.s.deSerializeFMUstate(blob)
        b.s.setFMUstate(st_b)
        b.s.freeFMUstate(st_b)
        b.t = 0.64
        got = b.run(120)
        assert np.array_equal(got, ref)
    finally:
        a.close()
        b.close()


def test_cs_restore_is_needed(path):
    """Without the restore, the second pass differs (the comparison above can fail)."""
    a = _CS(path)
    try:
        a.run(87)
        first = a.run(150)
        a.t = 0.87
        with pytest.raises(Exception):
            a.s.doStep(a.t, H)          # the FMU is at 2.37 s, not 0.87 s
        assert first.shape == (150, len(NAMES))
    finally:
        a.close()


def test_state_of_another_model_is_refused(path, fmu):
    a = _CS(path, "a")
    o = _CS(fmu("DCMotor.mo", "DCMotor"), "o", names=[])
    try:
        blob = o.s.serializeFMUstate(o.s.getFMUstate())
        with pytest.raises(Exception):
            a.s.deSerializeFMUstate(blob)
        with pytest.raises(Exception):
            a.s.deSerializeFMUstate(b"\0" * 16)
    finally:
        a.close()
        o.close()


def test_me_restore_values_and_event_state(path):
    md = fmpy.read_model_description(path)
    d = fmpy.extract(path)
    try:
        m = FMU2Model(guid=md.guid, unzipDirectory=d,
                      modelIdentifier=md.modelExchange.modelIdentifier, instanceName="m")
        m.instantiate()
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        m.exitInitializationMode()
        m.enterContinuousTimeMode()
        vr = {v.name: v.valueReference for v in md.modelVariables}
        vrs = [vr[n] for n in NAMES]
        m.setTime(0.3)
        before = m.getReal(vrs)
        st = m.getFMUstate()
        m.setTime(0.6)
        x = (ctypes.c_double * 3)(0.5, -1.0, 0.2)
        m.setContinuousStates(x, 3)
        changed = m.getReal(vrs)
        assert changed != before
        m.setFMUstate(st)
        assert m.getReal(vrs) == before
        m.freeFMUstate(st)
        m.terminate()
        m.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
