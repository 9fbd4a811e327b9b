"""A master reads controller outputs in initialization mode, before any step.

FMI 2.0 lets an importer set inputs and read outputs in initialization mode; the
runtime then solves the initial system from the current inputs. Reference: the PD
law v = Kp*(ref - qm) + Kd*(dref - wm) with the reference at rest at 0 at t = 0.
"""
import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from cosim_helpers import PD_CTRL, fmu_path


def test_outputs_follow_inputs_in_initialization_mode():
    path = str(fmu_path(PD_CTRL))
    md = fmpy.read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    kp = float(next(v.start for v in md.modelVariables if v.name == "pd_Kp"))
    kd = float(next(v.start for v in md.modelVariables if v.name == "pd_Kd"))
    f = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(path),
                  modelIdentifier=md.coSimulation.modelIdentifier)
    f.instantiate()
    try:
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        f.setReal([vr["qm1"], vr["wm1"]], [1.0, 2.0])
        assert f.getReal([vr["v1"]])[0] == pytest.approx(-kp*1.0 - kd*2.0, rel=1e-12)
        f.setReal([vr["qm1"]], [-0.5])      # a second exchange round sees the new input
        assert f.getReal([vr["v1"]])[0] == pytest.approx(kp*0.5 - kd*2.0, rel=1e-12)
        f.exitInitializationMode()
        assert f.getReal([vr["v1"]])[0] == pytest.approx(kp*0.5 - kd*2.0, rel=1e-12)
        f.terminate()
    finally:
        f.freeInstance()
