"""quantity and displayUnit of Real variables reach modelDescription.xml (FMI 2.0 section
2.2.2): each displayUnit is a <DisplayUnit> of its <Unit> with factor and offset, read here
by fmpy's parser; a displayUnit whose conversion the exporter cannot know is left out and
said once in the build log."""
import math

import fmpy
import pytest
from fmpy.validation import validate_fmu

from pyharness.exporter import build_fmu

from exporter_helpers import MODELS


@pytest.fixture(scope="module")
def spin(tmp_path_factory):
    lines = []
    path = build_fmu(MODELS / "DisplayUnits.mo", "DisplayUnits.Spin",
                     tmp_path_factory.mktemp("display_units"), log=lines.append)
    return str(path), lines


def _var(md, name):
    return next(v for v in md.modelVariables if v.name == name)


def _display(md, unit, display):
    u = next(u for u in md.unitDefinitions if u.name == unit)
    return next(d for d in u.displayUnits if d.name == display)


# conversions by hand: display value = factor * value + offset
EXPECTED = [("phi", "Angle", "rad", "deg", 180 / math.pi, 0.0),
            ("w", "AngularVelocity", "rad/s", "rpm", 60 / (2 * math.pi), 0.0),
            ("r", "Length", "m", "mm", 1000.0, 0.0),
            ("s", "Length", "m", "mm", 1000.0, 0.0),
            ("T", "Time", "s", "ms", 1000.0, 0.0),
            ("P", "Power", "W", "kW", 1e-3, 0.0),
            ("theta", "ThermodynamicTemperature", "K", "degC", 1.0, -273.15)]


@pytest.mark.parametrize("name, quantity, unit, display, factor, offset", EXPECTED)
def test_quantity_unit_and_display_unit_read_by_fmpy(spin, name, quantity, unit, display,
                                                     factor, offset):
    md = fmpy.read_model_description(spin[0])
    v = _var(md, name)
    assert (v.quantity, v.unit, v.displayUnit) == (quantity, unit, display)
    d = _display(md, unit, display)
    assert d.factor == pytest.approx(factor, rel=1e-15)
    assert d.offset == pytest.approx(offset, abs=1e-12)


def test_a_quantity_without_display_unit_and_the_derivative(spin):
    md = fmpy.read_model_description(spin[0])
    y = _var(md, "y")
    assert (y.quantity, y.unit, y.displayUnit) == ("Length", "m", None)
    der = _var(md, "der(phi)")
    assert der.unit == "rad/s" and der.displayUnit is None


def test_an_unknown_conversion_is_left_out_and_said_once(spin):
    path, lines = spin
    md = fmpy.read_model_description(path)
    for name in ("g", "h"):
        v = _var(md, name)
        assert v.unit == "m/s2" and v.displayUnit is None
    said = [ln for ln in lines if "furlong/fortnight2" in ln]
    assert len(said) == 1, lines
    assert said[0].startswith("DisplayUnits.Spin: displayUnit 'furlong/fortnight2' of unit "
                              "'m/s2' left out")
    m_s2 = next(u for u in md.unitDefinitions if u.name == "m/s2")
    assert m_s2.displayUnits == []


def test_the_fmu_passes_fmpys_validator(spin):
    assert validate_fmu(spin[0]) == []


def test_the_display_values_convert(spin):
    """The same numbers through fmpy's own reading: 10 rad/s = 95.49 rpm, 300 K = 26.85 degC."""
    md = fmpy.read_model_description(spin[0])
    w, theta = _var(md, "w"), _var(md, "theta")
    dw, dt = _display(md, "rad/s", "rpm"), _display(md, "K", "degC")
    assert dw.factor * float(w.start) + dw.offset == pytest.approx(95.4929658551, rel=1e-10)
    assert dt.factor * float(theta.start) + dt.offset == pytest.approx(26.85, rel=1e-12)
