"""Specification chapter 4 (classes, short class definitions, declarations) and the array
declarations of 10.1: 4.5.1 short classes carry their modifiers (outer over inner, 7.2.4),
their base prefixes and the scope of their modifiers; 10.1 ``C[n] x[m]`` is ``C x[m, n]``;
Integer and Boolean arrays bound by declaration equations; a model without variables still
makes a valid FMU. References: closed forms of the equations written by hand."""
import fmpy
import numpy as np
import pytest

from conformance_helpers import BOTH, at, export, line_in, simulate
from pyharness.exporter.errors import ModelError

MO = "Declarations.mo"
T = [0.0, 0.25, 0.5, 0.75, 1.0]


def line_of(text):
    return line_in(MO, text)


def run(cfmu, cls, names, fmi_type, stop=1.0, dt=0.25):
    return simulate(cfmu(MO, f"Declarations.{cls}"), names, stop=stop, dt=dt,
                    fmi_type=fmi_type)


def variables(path):
    return {v.name: v for v in fmpy.read_model_description(path).modelVariables}


# ---------------------------------------------------------- 4.5.1 short classes
@BOTH
def test_short_class_modifiers_reach_the_component(cfmu, fmi_type):
    """model WideTank = Tank(area = 3): a component of WideTank has area 3 (4.5.1: the short
    class is 'extends Tank(area = 3)'); a short class of it adds level(start = 5); the
    component's own modifier (area = 4) wins over the short class's (7.2.4)."""
    r = run(cfmu, "ShortClassComponents",
            ["a.area", "a.level", "b.area", "b.level", "c.area", "c.level"], fmi_type)
    for t in T:
        # der(level) = -area*time: level = start - area*t^2/2
        assert at(r, t, "a.area") == 3 and at(r, t, "b.area") == 3 and at(r, t, "c.area") == 4
        assert at(r, t, "a.level") == pytest.approx(2 - 3 * t**2 / 2, abs=1e-6)
        assert at(r, t, "b.level") == pytest.approx(5 - 3 * t**2 / 2, abs=1e-6)
        assert at(r, t, "c.level") == pytest.approx(2 - 4 * t**2 / 2, abs=1e-6)


@BOTH
def test_exported_class_is_a_short_class(cfmu, fmi_type):
    r = run(cfmu, "ShortClassTop", ["area", "level"], fmi_type)
    for t in T:
        assert at(r, t, "area") == 2
        assert at(r, t, "level") == pytest.approx(2 - t**2, abs=1e-6)


@BOTH
def test_short_types_merge_attributes_outer_first(cfmu, fmi_type):
    """type Length = Real(unit = "m", start = 2); type ShortLength = Length(start = 0.5):
    ShortLength has start 0.5 and unit m; a declaration's start wins over both."""
    path = cfmu(MO, "Declarations.ShortTypes")
    r = simulate(path, ["x", "y", "z"], stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:     # der(.) = 1 from the fixed start
        assert at(r, t, "x") == pytest.approx(2 + t, abs=1e-6)
        assert at(r, t, "y") == pytest.approx(0.5 + t, abs=1e-6)
        assert at(r, t, "z") == pytest.approx(7 + t, abs=1e-6)
    mv = variables(path)
    assert [mv[n].unit for n in "xyz"] == ["m", "m", "m"]


def test_connector_short_class_with_prefix_and_modifier(cfmu):
    """connector RealIn = input Real(start = 4): the base prefix input applies to the
    component (4.5.1), and so does the modifier."""
    path = cfmu(MO, "Declarations.InputConnector")
    mv = variables(path)
    assert mv["u"].causality == "input" and float(mv["u"].start) == 4
    for fmi_type in ("ModelExchange", "CoSimulation"):
        r = simulate(path, ["y"], stop=1.0, dt=0.25, fmi_type=fmi_type)
        assert at(r, 1.0, "y") == pytest.approx(8)
        r = simulate(path, ["y"], stop=1.0, dt=0.25, fmi_type=fmi_type,
                     start_values={"u": 1.5})
        assert at(r, 1.0, "y") == pytest.approx(3)


@BOTH
def test_nested_modifier_of_a_connector_short_class(cfmu, fmi_type):
    """connector HighPin = Pin(v(start = 9, fixed = true)): s.p.v starts at 9."""
    r = run(cfmu, "SourceUse", ["s.p.v", "s.p.i"], fmi_type)
    for t in T:
        assert at(r, t, "s.p.v") == pytest.approx(9 + t, abs=1e-6)
        assert at(r, t, "s.p.i") == 0


@BOTH
def test_short_class_modifier_is_resolved_where_it_is_written(cfmu, fmi_type):
    """4.5.1: 'model Scaled = ScopeDefault(y = k)' inside ShortClassScope sets y from the
    k of ShortClassScope (6), not from the k of ScopeDefault (1)."""
    r = run(cfmu, "ShortClassScope", ["s.y", "s.k", "k"], fmi_type)
    assert at(r, 1.0, "s.y") == 6 and at(r, 1.0, "s.k") == 1


# ------------------------------------------------------------ 10.1 array forms
@BOTH
def test_type_prefix_arrays(cfmu, fmi_type):
    """Real[2] a is Real a[2]; Real[2] b[3] is 3x2 (10.1: 'Real[3, 2] x[4, 5]' has type
    Real[4, 5, 3, 2]); an array type Vec3 = Real[3] gives Vec3 c[2] the type 2x3, and
    Mat23 = Vec3[2] is 2x3 too."""
    path = cfmu(MO, "Declarations.TypePrefixArrays")
    mv = variables(path)
    assert "b[3,2]" in mv and "b[2,3]" not in mv
    assert "c[2,3]" in mv and "c[3,2]" not in mv
    assert "d[2,3]" in mv and "m[2,3]" in mv
    names = (["a[1]", "a[2]", "e"] + [f"b[{i},{j}]" for i in (1, 2, 3) for j in (1, 2)] +
             [f"{x}[{i},{j}]" for x in "cd" for i in (1, 2) for j in (1, 2, 3)])
    r = simulate(path, names, stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:
        assert [at(r, t, "a[1]"), at(r, t, "a[2]")] == pytest.approx([4 * t, 5 * t])
        assert at(r, t, "e") == pytest.approx(6 * t)
        for i in (1, 2, 3):
            for j in (1, 2):
                assert at(r, t, f"b[{i},{j}]") == pytest.approx((2 * (i - 1) + j) * t)
        for x in "cd":
            for i in (1, 2):
                for j in (1, 2, 3):
                    assert at(r, t, f"{x}[{i},{j}]") == pytest.approx((3 * (i - 1) + j) * t)
    assert [float(mv[f"m[{i},{j}]"].start) for i in (1, 2) for j in (1, 2, 3)] == \
        [1, 2, 3, 4, 5, 6]


def test_type_prefix_array_of_the_wrong_shape_is_an_error(tmp_path):
    with pytest.raises(ModelError) as exc:
        export(MO, "Declarations.TypePrefixWrongShape", tmp_path)
    msg = str(exc.value)
    assert f"{MO}:{line_of('// wrong shape')}:" in msg, msg
    assert "(3, 2)" in msg and "(2, 3)" in msg, msg


@BOTH
def test_integer_and_boolean_arrays_with_bindings(cfmu, fmi_type):
    """Integer x[3, 2] = {{1, 2}, {3, 4}, {5, 6}} as a variable, a parameter, with the
    prefix discrete (implied for Integer, 3.8.4) and in the form Integer[2]; Boolean arrays
    likewise."""
    path = cfmu(MO, "Declarations.IntegerArrays")
    names = ([f"{x}[{i},{j}]" for x in "xp" for i in (1, 2, 3) for j in (1, 2)] +
             ["d[1]", "d[2]", "q[1]", "q[2]", "b[1]", "b[2]", "pb[1]", "pb[2]", "r"])
    r = simulate(path, names, stop=1.0, dt=0.25, fmi_type=fmi_type)
    for t in T:
        for x in "xp":
            assert [at(r, t, f"{x}[{i},{j}]") for i in (1, 2, 3) for j in (1, 2)] == \
                [1, 2, 3, 4, 5, 6]
        assert [at(r, t, n) for n in ("d[1]", "d[2]", "q[1]", "q[2]")] == [7, 8, 9, 10]
        assert [at(r, t, n) for n in ("b[1]", "b[2]", "pb[1]", "pb[2]")] == [1, 0, 0, 1]
        assert at(r, t, "r") == pytest.approx(6 * t)
    mv = variables(path)
    assert mv["x[3,2]"].type == "Integer" and mv["b[1]"].type == "Boolean"
    assert mv["p[3,2]"].causality == "parameter" and int(mv["p[3,2]"].start) == 6


@BOTH
def test_integer_computed_from_an_integer_array(cfmu, fmi_type):
    r = run(cfmu, "IntegerArrayUse", ["y"], fmi_type)
    assert at(r, 1.0, "y") == 6


# ------------------------------------------------------ a model without variables
@pytest.mark.parametrize("cls", ["OnlyAsserts", "Empty", "EmptyArrays"])
def test_model_without_variables_is_a_valid_fmu(cfmu, cls):
    """The FMI 2.0 schema requires at least one ScalarVariable in ModelVariables; a model
    without variables declares the independent variable time (causality 'independent',
    FMI 2.0 section 2.2.7), whose value fmi2GetReal reads as the current time. build_fmu
    runs fmpy's validator."""
    path = cfmu(MO, f"Declarations.{cls}")
    md = fmpy.read_model_description(path)
    assert [(v.name, v.causality, v.variability, v.type) for v in md.modelVariables] == \
        [("time", "independent", "continuous", "Real")]
    assert md.modelVariables[0].start is None
    for fmi_type in ("ModelExchange", "CoSimulation"):
        r = simulate(path, [], stop=1.0, dt=0.25, fmi_type=fmi_type)
        np.testing.assert_allclose(r["time"], T)


def test_independent_time_is_read_by_get_real(cfmu):
    from fmpy import extract
    from fmpy.fmi2 import FMU2Model, FMU2Slave
    path = cfmu(MO, "Declarations.Empty")
    md = fmpy.read_model_description(path)
    vr = md.modelVariables[0].valueReference
    d = extract(path)
    for cls in (FMU2Model, FMU2Slave):
        f = cls(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName="t")
        f.instantiate()
        f.setupExperiment(startTime=0.25)
        f.enterInitializationMode()
        f.exitInitializationMode()
        assert f.getReal([vr]) == [0.25]
        if cls is FMU2Slave:
            f.doStep(0.25, 0.5)
        else:
            f.enterContinuousTimeMode()
            f.setTime(0.75)
        assert f.getReal([vr]) == [pytest.approx(0.75)]
        f.terminate()
        f.freeInstance()


def test_file_with_a_byte_order_mark(tmp_path):
    """Section 13.4: files are UTF-8; a leading byte order mark is not part of the text."""
    from pyharness.exporter import build_fmu
    mo = tmp_path / "Bom.mo"
    mo.write_bytes("\ufeffmodel Bom\n  Real x = 2*time;\nend Bom;\n".encode("utf-8"))
    path = build_fmu(mo, "Bom", tmp_path / "out")
    r = simulate(str(path), ["x"], stop=1.0, dt=0.5)
    np.testing.assert_allclose(r["x"], 2 * r["time"], atol=1e-12)
