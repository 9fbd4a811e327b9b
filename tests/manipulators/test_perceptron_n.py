"""Controllers.PerceptronN, the thesis-mode perceptron with sizes from parameters, against the
algorithm of Appendix D written here in NumPy (reset, N steepest-descent steps on the fixed
teaching signal, forward pass), for a 6-4-6 network, and its 2-3-2 form against the thesis's
own ArmTracking.Neural.PerceptronThesis."""

import numpy as np

from manipulators_helpers import fmu_path

STEM = "ArmTracking_Manipulators_Examples_PerceptronNBench"


def thesis_output(x, e, hidden, N=39, alpha=0.1, w1=0.5, b1=-0.3, w2=0.2, b2=-1.0):
    x, e = np.asarray(x, float), np.asarray(e, float)
    W1, B1 = np.full((hidden, len(x)), w1), np.full(hidden, b1)
    W2, B2 = np.full((len(e), hidden), w2), np.full(len(e), b2)
    S2 = -2 * e                                   # linear output layer, eq 4.16
    for _ in range(N):
        a1 = 1 / (1 + np.exp(-(W1 @ x + B1)))
        S1 = a1 * (1 - a1) * (W2.T @ S2)          # eq 4.17
        W1, B1 = W1 - alpha * np.outer(S1, x), B1 - alpha * S1
        W2, B2 = W2 - alpha * np.outer(S2, a1), B2 - alpha * S2
    return W2 @ (1 / (1 + np.exp(-(W1 @ x + B1)))) + B2


def test_perceptron_n_is_appendix_d_for_any_size():
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model
    md = read_model_description(str(fmu_path(STEM)))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(fmu_path(STEM)))
    fmu = FMU2Model(guid=md.guid, unzipDirectory=d,
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="nn")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    rng = np.random.default_rng(7)
    ins = [vr[f"x[{i}]"] for i in range(1, 7)] + [vr[f"e[{i}]"] for i in range(1, 7)]
    worst6 = worst2 = worst_thesis = 0.0
    for _ in range(50):
        x, e = rng.uniform(-3, 3, 6), rng.uniform(-2, 2, 6)
        fmu.setReal(ins, list(np.r_[x, e]))
        y6 = np.array(fmu.getReal([vr[f"y6[{i}]"] for i in range(1, 7)]))
        y2 = np.array(fmu.getReal([vr[f"y2[{i}]"] for i in (1, 2)]))
        yt = np.array(fmu.getReal([vr[f"y2_thesis[{i}]"] for i in (1, 2)]))
        ref6, ref2 = thesis_output(x, e, 4), thesis_output(x[:2], e[:2], 3)
        worst6 = max(worst6, np.max(np.abs(y6 - ref6)) / np.max(np.abs(ref6)))
        worst2 = max(worst2, np.max(np.abs(y2 - ref2)) / np.max(np.abs(ref2)))
        worst_thesis = max(worst_thesis, np.max(np.abs(y2 - yt)))
    fmu.terminate()
    fmu.freeInstance()
    assert worst6 < 1e-12 and worst2 < 1e-12
    assert worst_thesis < 1e-12           # the 2-DOF blocks' network, same numbers
