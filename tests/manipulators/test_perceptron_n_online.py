"""Controllers.PerceptronNLearning, the n-joint network of the OTC and FEL scenarios, against
Appendix D's steepest-descent rule written here in NumPy: the pseudo-random starting weights
(the Park-Miller generator, typed here from its definition), one and three online updates,
and the thesis mode's 39 steps, for a 6-7-6 network (the PUMA 560's size), in ME and CS."""

import numpy as np
import pytest

from manipulators_helpers import fmu_path

STEM = "ArmTracking_Manipulators_Examples_PerceptronNOnlineBench"
NIN, NH, NOUT, ALPHA, SEED, SCALE = 6, 7, 6, 0.1, 123456789, 0.5


def park_miller(n, seed, skip=0):
    """n values uniform in [-SCALE, SCALE): s := 16807 s mod (2^31 - 1), in exact integers."""
    s, out = seed, []
    for k in range(skip + n):
        s = (16807 * s) % 2147483647
        if k >= skip:
            out.append(SCALE * (2 * s / 2147483647 - 1))
    return np.array(out)


def start_weights():
    W1 = park_miller(NH * NIN, SEED).reshape(NH, NIN)        # row by row
    b1 = park_miller(NH, SEED, skip=NH * NIN)                 # the sequence continued
    return W1, b1, np.zeros((NOUT, NH)), np.zeros(NOUT)


def step(W1, b1, W2, b2, x, e, alpha=ALPHA):
    """eqs 4.14-4.17: log-sigmoid hidden layer, linear output layer, E = e'e, e = target - y."""
    a1 = 1 / (1 + np.exp(-(W1 @ x + b1)))
    S2 = -2 * e
    S1 = a1 * (1 - a1) * (W2.T @ S2)
    return W1 - alpha * np.outer(S1, x), b1 - alpha * S1, W2 - alpha * np.outer(S2, a1), b2 - alpha * S2


def forward(W1, b1, W2, b2, x):
    return W2 @ (1 / (1 + np.exp(-(W1 @ x + b1)))) + b2


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_online_updates_and_thesis_mode_match_numpy(fmi_type):
    import fmpy
    rng = np.random.default_rng(11)
    x, e = rng.uniform(-2, 2, NIN), rng.uniform(-1, 1, NOUT)
    names = [f"x[{i}]" for i in range(1, NIN + 1)] + [f"e[{i}]" for i in range(1, NOUT + 1)]
    sig = np.array([(0.0, *x, *e), (1.0, *x, *e)],
                   dtype=np.dtype([("time", float)] + [(n, float) for n in names]))
    outs = ([f"W1[{i},{j}]" for i in range(1, NH + 1) for j in range(1, NIN + 1)]
            + [f"b1[{i}]" for i in range(1, NH + 1)]
            + [f"W2[{k},{i}]" for k in range(1, NOUT + 1) for i in range(1, NH + 1)]
            + [f"b2[{k}]" for k in range(1, NOUT + 1)]
            + [f"y_online[{k}]" for k in range(1, NOUT + 1)]
            + [f"y_thesis[{k}]" for k in range(1, NOUT + 1)])
    r = fmpy.simulate_fmu(str(fmu_path(STEM)), fmi_type=fmi_type, input=sig, stop_time=0.35,
                          output_interval=0.05, output=outs, validate=False)

    def at(t):   # the last recorded row at time t (after the event at a sample)
        i = np.flatnonzero(np.isclose(r["time"], t))[-1]
        W1 = np.array([r[f"W1[{i_},{j}]"][i] for i_ in range(1, NH + 1) for j in range(1, NIN + 1)])
        W2 = np.array([r[f"W2[{k},{i_}]"][i] for k in range(1, NOUT + 1) for i_ in range(1, NH + 1)])
        return (W1.reshape(NH, NIN), np.array([r[f"b1[{i_}]"][i] for i_ in range(1, NH + 1)]),
                W2.reshape(NOUT, NH), np.array([r[f"b2[{k}]"][i] for k in range(1, NOUT + 1)]),
                np.array([r[f"y_online[{k}]"][i] for k in range(1, NOUT + 1)]),
                np.array([r[f"y_thesis[{k}]"][i] for k in range(1, NOUT + 1)]))

    w = start_weights()
    # the samples are at t = 0, 0.1, 0.2, 0.3: one update by t = 0.05, four by t = 0.35
    ref = {}
    for k in range(1, 5):
        w = step(*w, x, e)
        ref[k] = w
    for t, k in ((0.05, 1), (0.15, 2), (0.35, 4)):
        W1, b1, W2, b2, y, _ = at(t)
        for got, want in zip((W1, b1, W2, b2), ref[k]):
            assert np.max(np.abs(got - want)) <= 1e-13 * max(1.0, np.max(np.abs(want)))
        assert np.allclose(y, forward(*ref[k], x), rtol=0, atol=1e-13)
    assert np.max(np.abs(ref[1][0] - start_weights()[0])) == 0.0   # W2 = 0: the first step leaves W1
    assert np.max(np.abs(ref[2][0] - start_weights()[0])) > 1e-3   # the second moves it
    # thesis mode: reset, 39 steps on the same (x, e), forward pass; constant in time
    w = start_weights()
    for _ in range(39):
        w = step(*w, x, e)
    yt = forward(*w, x)
    for t in (0.05, 0.35):
        assert np.max(np.abs(at(t)[5] - yt)) <= 1e-12 * np.max(np.abs(yt))


def test_starting_weights_are_small_and_distinct():
    # the choice the scenarios document: hidden layer uniform in [-0.5, 0.5), no two rows
    # alike (the hidden neurons start apart), output layer zero (no compensation at t = 0)
    W1, b1, W2, b2 = start_weights()
    assert np.all(np.abs(W1) < SCALE) and np.all(np.abs(b1) < SCALE)
    rows = np.c_[W1, b1]
    gaps = [np.max(np.abs(rows[i] - rows[j])) for i in range(NH) for j in range(i)]
    assert min(gaps) > 0.1
    assert not W2.any() and not b2.any()
