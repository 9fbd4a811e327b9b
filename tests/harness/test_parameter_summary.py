"""fmu.parameter_summary (the standard-library reader `pyharness list` uses) against
fmpy's reading of the same FMUs: the same generation tool and parameters, in order."""
import zipfile

import pytest

from pyharness.errors import FMUFileError
from pyharness.fmu import parameter_summary, read_fmu, tunable_parameters

from harness_helpers import REAL_FMU_DIR

BUILT = sorted(REAL_FMU_DIR.glob("*.fmu"))


@pytest.mark.skipif(not BUILT, reason="no FMUs built (make fmus)")
def test_same_parameters_as_fmpy_for_every_built_fmu():
    for path in BUILT:
        info = read_fmu(path)
        tool, params = parameter_summary(path)
        assert tool == info.generation_tool, path.name
        want = [{k: p[k] for k in ("name", "start", "unit", "description")}
                for p in tunable_parameters(info)]
        assert params == want, path.name


def test_units_through_declared_types_and_variables_without_start(tmp_path):
    xml = """<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{x}" generationTool="tool 1">
  <TypeDefinitions><SimpleType name="Modelica.SIunits.Length"><Real unit="m"/></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" causality="parameter" variability="fixed"
      description="length"><Real declaredType="Modelica.SIunits.Length" start="0.3"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="1" causality="parameter" variability="tunable">
      <Real unit="s" start="2"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="2" causality="local"><Real/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="parameter" variability="fixed">
      <Integer/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"""
    path = tmp_path / "m.fmu"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("modelDescription.xml", xml)
    tool, params = parameter_summary(path)
    assert tool == "tool 1"
    assert params == [
        {"name": "a", "start": "0.3", "unit": "m", "description": "length"},
        {"name": "b", "start": "2", "unit": "s", "description": ""},
        {"name": "n", "start": None, "unit": "", "description": ""},
    ]


@pytest.mark.parametrize("content, words", [
    (b"", "unreadable FMU"),
    (b"not a zip", "unreadable FMU"),
])
def test_a_file_that_is_not_an_fmu_is_one_error_naming_it(tmp_path, content, words):
    path = tmp_path / "bad.fmu"
    path.write_bytes(content)
    with pytest.raises(FMUFileError, match=words) as exc:
        parameter_summary(path)
    assert str(path) in str(exc.value)


def test_an_archive_without_model_description_is_refused(tmp_path):
    path = tmp_path / "empty.fmu"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("other.txt", "x")
    with pytest.raises(FMUFileError, match="no modelDescription.xml"):
        parameter_summary(path)
