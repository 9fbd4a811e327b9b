"""Tunable parameters via start_values; top-level inputs and outputs."""
import numpy as np

from exporter_helpers import BOTH, at, simulate


@BOTH
def test_tunable_parameters(fmu, fmi_type):
    p = fmu("Interface.mo", "Interface.Tunable")
    r = simulate(p, ["x"], stop=1.0, dt=0.05, fmi_type=fmi_type)
    t = r["time"]
    np.testing.assert_allclose(r["x"], 2*(1 - np.exp(-t/0.5)), atol=1e-6)
    r = simulate(p, ["x"], stop=1.0, dt=0.05, fmi_type=fmi_type,
                 start_values={"k": 3.0, "T": 0.2, "x0": 1.0})
    np.testing.assert_allclose(r["x"], 3 + (1 - 3)*np.exp(-t/0.2), atol=1e-6)


def test_tuning_propagates_to_calculated_parameters(fmu):
    p = fmu("Modifiers.mo", "Modifiers.Top")
    # g(a = m.b.c/10): setting m.b.c = 20 must give g.a = 2 and x = exp(-2t)
    r = simulate(p, ["g.a", "g.x", "pc"], stop=1.0, dt=0.25, start_values={"m.b.c": 20.0})
    assert at(r, 0, "g.a") == 2.0 and at(r, 0, "pc") == 20.0
    np.testing.assert_allclose(r["g.x"], np.exp(-2*r["time"]), rtol=1e-5)


@BOTH
def test_input_drives_output(fmu, fmi_type):
    p = fmu("Interface.mo", "Interface.InOut")
    # u = 1 before t = 0.5, 3 after (fmpy treats the repeated time as a step)
    u = np.array([(0.0, 1.0), (0.5, 1.0), (0.5, 3.0), (1.0, 3.0)],
                 dtype=[("time", float), ("u", float)])
    r = simulate(p, ["y", "ydirect", "u"], stop=1.0, dt=0.05, fmi_type=fmi_type, input=u)
    t = r["time"]
    keep = ~np.isclose(t, 0.5)
    y_ref = np.where(t < 0.5, t, 0.5 + 3*(t - 0.5))
    np.testing.assert_allclose(r["y"][keep], y_ref[keep], atol=1e-6)
    np.testing.assert_allclose(r["ydirect"][keep], np.where(t < 0.5, 3.0, 9.0)[keep], atol=1e-12)
    assert np.isclose(at(r, 1.0, "y"), 2.0, atol=1e-6)
