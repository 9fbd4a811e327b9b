"""Parameters with modifiers, extends, components, connectors with flow and connect."""
import numpy as np
import rumoca

from exporter_helpers import BOTH, MODELS, at, simulate


@BOTH
def test_nested_and_extends_modifiers(fmu, fmi_type):
    p = fmu("Modifiers.mo", "Modifiers.Top")
    r = simulate(p, ["pc", "pd", "pk", "f.x", "g.x", "g.a"], stop=1.0, dt=0.25, fmi_type=fmi_type)
    # m(k=7, b(c=11)) overrides Middle's b(d=3) only where given
    assert at(r, 0.0, "pc") == 11 and at(r, 0.0, "pd") == 3 and at(r, 0.0, "pk") == 7
    # extends Decay(a=3, x0=2): x = 2 exp(-3t); g.a = m.b.c/10 = 1.1, x0 default 1
    assert np.isclose(at(r, 0.0, "g.a"), 1.1, rtol=1e-12)
    t = r["time"]
    np.testing.assert_allclose(r["f.x"], 2*np.exp(-3*t), rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(r["g.x"], np.exp(-1.1*t), rtol=1e-5, atol=1e-7)


def test_resistor_network_kirchhoff(fmu):
    p = fmu("Connectors.mo", "Connectors.Network")
    r = simulate(p, ["i1", "i2", "i3", "vmid"], stop=0.1, dt=0.1)
    # V=10, R1=2, R2||R3 = 2: i1 = 2.5, vmid = 5, i2 = 5/3, i3 = 5/6
    assert np.isclose(r["i1"][-1], 2.5, rtol=1e-12)
    assert np.isclose(r["vmid"][-1], 5.0, rtol=1e-12)
    assert np.isclose(r["i2"][-1], 5/3, rtol=1e-12)
    assert np.isclose(r["i3"][-1], 5/6, rtol=1e-12)


def test_two_inertias_spring_newton(fmu):
    p = fmu("Connectors.mo", "Connectors.TwoInertias")
    names = ["i1.phi", "i2.phi", "s.tau", "i1.flange.tau", "i2.flange.tau"]
    r = simulate(p, names, stop=3.0, dt=0.01)
    t = r["time"]
    # J1=1, J2=2, c=4, twist 1 at rest: angular momentum and centre fixed at 2/3
    w = np.sqrt(4*(1/1 + 1/2))
    d = np.cos(w*t)
    np.testing.assert_allclose(r["i1.phi"], 2/3 - 2/3*d, atol=1e-5)
    np.testing.assert_allclose(r["i2.phi"], 2/3 + 1/3*d, atol=1e-5)
    # action = reaction through the spring (flow sum zero at each connection)
    np.testing.assert_allclose(r["i1.flange.tau"], -r["i2.flange.tau"], atol=1e-9)
    np.testing.assert_allclose(r["i1.flange.tau"], 4*d, atol=1e-4)
    # and an independent simulator on the same source
    m = rumoca.Session(roots=[]).load(str(MODELS / "Connectors.mo"), model="Connectors.TwoInertias")
    rr = m.simulate(t=(0, 3), dt=0.01, config=rumoca.SimConfig(rtol=1e-9, atol=1e-11))
    data = rr.to_dict()["data"]
    np.testing.assert_allclose(np.interp(t, rr.time, data["i2.phi"]), r["i2.phi"], atol=1e-4)
