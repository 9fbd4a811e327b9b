"""modelDescription.xml content; ME and CS agree on the stiff DC motor."""
import re
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import numpy as np
from scipy.integrate import solve_ivp

from exporter_helpers import MODELS, simulate

R, L, K, JM, BM = 3.5, 1.3e-3, 0.047, 3.3e-6, 1e-4


def _xml(path):
    with zipfile.ZipFile(path) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def test_model_description_content(fmu):
    root = _xml(fmu("DCMotor.mo", "DCMotor"))
    assert root.get("fmiVersion") == "2.0"
    assert re.fullmatch(r"\{[0-9a-f]{8}(-[0-9a-f]{4}){3}-[0-9a-f]{12}\}", root.get("guid"))
    assert root.find("ModelExchange") is not None and root.find("CoSimulation") is not None
    vars_ = {v.get("name"): v for v in root.find("ModelVariables")}

    def check(name, causality, variability, unit, description):
        v = vars_[name]
        assert (v.get("causality"), v.get("variability")) == (causality, variability), name
        assert v[0].get("unit") == unit, name
        assert v.get("description") == description, name
    # expected strings copied from models/DCMotor.mo
    check("R", "parameter", "fixed", "Ohm", "Armature resistance")
    check("L", "parameter", "fixed", "H", "Armature inductance")
    check("Jm", "parameter", "fixed", "kg.m2", "Rotor inertia")
    check("V", "input", "continuous", "V", "Armature voltage")
    check("w", "output", "continuous", "rad/s", "Rotor speed")
    check("i", "local", "continuous", "A", "Armature current")
    assert float(vars_["R"][0].get("start")) == 3.5
    units = {u.get("name") for u in root.find("UnitDefinitions")}
    assert {"Ohm", "H", "V", "rad/s", "A"} <= units
    # ModelStructure: one output (w), three derivatives pointing at i, w, theta
    ms = root.find("ModelStructure")
    order = [v.get("name") for v in root.find("ModelVariables")]
    outs = [order[int(u.get("index")) - 1] for u in ms.find("Outputs")]
    assert outs == ["w"]
    ders = [order[int(u.get("index")) - 1] for u in ms.find("Derivatives")]
    assert sorted(ders) == ["der(i)", "der(theta)", "der(w)"]
    for d in ders:
        state = order[int(vars_[d][0].get("derivative")) - 1]
        assert d == f"der({state})"
    de = root.find("DefaultExperiment")     # experiment(StartTime=0, StopTime=0.5, ...)
    assert float(de.get("startTime")) == 0 and float(de.get("stopTime")) == 0.5
    assert float(de.get("tolerance")) == 1e-7 and float(de.get("stepSize")) == 1e-3
    # and fmpy's validator agrees the file is well formed
    assert fmpy.validation.validate_fmu(fmu("DCMotor.mo", "DCMotor")) == []


def test_description_of_model_and_no_experiment_default(fmu):
    root = _xml(fmu("Interface.mo", "Interface.Tunable"))
    assert root.get("description") == "first-order lag, tunable parameters"
    assert root.find("DefaultExperiment") is not None     # no annotation: defaults still written
    v = {x.get("name"): x for x in root.find("ModelVariables")}
    assert v["k"].get("causality") == "parameter" and v["k"].get("variability") == "fixed"
    assert v["k"].get("description") == "gain" and v["T"][0].get("unit") == "s"


def _motor_ref(t_eval):
    A = np.array([[-R/L, -K/L], [K/JM, -BM/JM]])
    return solve_ivp(lambda t, x: A @ x + [1/L, 0], (0, t_eval[-1]), [0, 0], t_eval=t_eval,
                     method="Radau", rtol=1e-10, atol=1e-12)


def test_dc_motor_me_and_cs_agree_and_match_closed_form(fmu):
    p = fmu("DCMotor.mo", "DCMotor")
    me = simulate(p, ["w", "i"], stop=0.5, dt=1e-3, fmi_type="ModelExchange")
    cs = simulate(p, ["w", "i"], stop=0.5, dt=1e-3, fmi_type="CoSimulation")
    assert np.array_equal(me["time"], cs["time"])
    ref = _motor_ref(cs["time"])
    wmax = 18.37
    np.testing.assert_allclose(cs["w"], ref.y[1], atol=1e-4*wmax)
    np.testing.assert_allclose(me["w"], ref.y[1], atol=1e-4*wmax)
    np.testing.assert_allclose(me["w"], cs["w"], atol=1e-4*wmax)
    np.testing.assert_allclose(me["i"], cs["i"], atol=1e-5)
    w_inf = K*1.0/(R*BM + K**2)               # no-load speed at 1 V
    assert abs(w_inf - 18.37) < 0.01
    assert np.isclose(cs["w"][-1], w_inf, rtol=1e-5)
    assert np.isclose(me["w"][-1], w_inf, rtol=1e-5)


def test_dc_motor_cs_large_steps_stiff(fmu):
    # one 0.1 s communication step spans ~270 electrical time constants: a stiff
    # integrator with error control still lands on the reference
    p = fmu("DCMotor.mo", "DCMotor")
    cs = simulate(p, ["w"], stop=0.5, dt=0.1, fmi_type="CoSimulation")
    ref = _motor_ref(cs["time"])
    np.testing.assert_allclose(cs["w"], ref.y[1], atol=1e-4*18.37)


def _cs_run(path, tolerance, names, stop=0.5, h=1e-3):
    """fmpy's FMU2Slave with fmi2SetupExperiment(tolerance) (None: toleranceDefined false)."""
    import shutil
    from fmpy.fmi2 import FMU2Slave
    md = fmpy.read_model_description(str(path))
    d = fmpy.extract(str(path))
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="x")
        s.instantiate()
        s.setupExperiment(tolerance=tolerance, startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        vr = {v.name: v.valueReference for v in md.modelVariables}
        out = []
        for k in range(int(round(stop / h))):
            s.doStep(k * h, h)
            out.append(s.getReal([vr[n] for n in names]))
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return np.array(out)


def test_undefined_tolerance_is_the_default_experiments(fmu):
    """FMI 2.0 section 2.1.6: with toleranceDefined = false the FMU picks its own tolerance;
    it is the model's experiment(Tolerance = 1e-7) of its DefaultExperiment, not a fixed one
    (so an importer that passes none, like ecos, gets what fmpy gets from the DefaultExperiment)."""
    path = fmu("DCMotor.mo", "DCMotor")
    none = _cs_run(path, None, ["w", "i"])
    same = _cs_run(path, 1e-7, ["w", "i"])
    other = _cs_run(path, 1e-4, ["w", "i"])
    assert np.array_equal(none, same)
    assert np.max(np.abs(none - other)) > 0   # the tolerance does reach the solver
