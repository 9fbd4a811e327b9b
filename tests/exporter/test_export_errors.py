"""Unsupported constructs, syntax errors, ill-posed models, compiler failures."""
import os
import stat

import pytest

from pyharness.exporter import build_fmu
from pyharness.exporter.errors import (CompilerFailure, ModelError, ModelicaSyntaxError,
                                       UnsupportedConstruct)
from pyharness.exporter.fmu import compile_shared

from exporter_helpers import MODELS

UNSUP = MODELS / "unsupported"


def _line_of(path, needle):
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if needle in line:
            return n
    raise AssertionError(needle)


@pytest.mark.parametrize("mo, cls, needle, word", [
    ("Record.mo", "Record.UsesRecord", "Point p;", "operator record"),
    ("Stream.mo", "Stream.UsesStream", "stream Real h_outflow", "stream"),
    ("InnerOuter.mo", "InnerOuter.UsesInnerOuter", "inner function f", "inner class"),
    ("ComponentArray.mo", "ComponentArray.UsesComponentArray", "Decay d[2]", "array of components"),
])
def test_unsupported_construct_names_file_line_construct(tmp_path, mo, cls, needle, word):
    src = UNSUP / mo
    with pytest.raises(UnsupportedConstruct) as ei:
        build_fmu(src, cls, tmp_path)
    e = ei.value
    line = _line_of(src, needle)
    assert word in e.construct
    assert e.file is not None and os.path.samefile(e.file, src)
    assert e.line == line
    assert f"{mo}:{line}" in str(e) and word in str(e)
    assert not list(tmp_path.glob("*.fmu"))      # no FMU left behind


def test_syntax_error_names_file_and_line(tmp_path):
    src = MODELS / "SyntaxError.mo"
    with pytest.raises(ModelicaSyntaxError) as ei:
        build_fmu(src, "SyntaxError", tmp_path)
    # the ';' is missing at the end of line 4; the parser notices at line 4 or 5
    assert ei.value.line in (4, 5)
    assert f"SyntaxError.mo:{ei.value.line}" in str(ei.value)


def test_file_not_in_utf8_names_file_line_and_byte(tmp_path):
    """MLS 13.4: Modelica files are stored in UTF-8; a Latin-1 file gets one line naming
    the file, the line and the first byte that is not UTF-8 (not a Python traceback)."""
    src = tmp_path / "Latin1.mo"
    src.write_bytes(b'model Latin1\n  Real x = 1 "caf\xe9";\nend Latin1;\n')
    with pytest.raises(ModelicaSyntaxError) as ei:
        build_fmu(src, "Latin1", tmp_path)
    assert str(ei.value).startswith(f"{src}:2: not UTF-8: byte 0xe9")


@pytest.mark.parametrize("cls, word", [("Errors.UnderDetermined", "missing"),
                                       ("Errors.OverDetermined", "too many")])
def test_ill_posed_model_raises_model_error(tmp_path, cls, word):
    with pytest.raises(ModelError) as ei:
        build_fmu(MODELS / "Errors.mo", cls, tmp_path)
    assert "Errors.mo" in str(ei.value) and word in str(ei.value)


def test_compile_shared_reports_path_and_compiler_message(tmp_path):
    c = tmp_path / "broken_model.c"
    c.write_text("int f(void) { return undeclared_symbol_xyz; }\n")
    with pytest.raises(CompilerFailure) as ei:
        compile_shared(c, tmp_path / "broken.so")
    msg = str(ei.value)
    assert str(c) in msg and "undeclared_symbol_xyz" in msg and "error" in msg


def test_build_with_failing_cc_shows_generated_file(tmp_path, monkeypatch, fmu):
    fmu.wait_all()      # background builds must not see the broken CC
    cc = tmp_path / "badcc"
    cc.write_text("#!/bin/sh\necho 'badcc: simulated compiler crash' >&2\nexit 3\n")
    cc.chmod(cc.stat().st_mode | stat.S_IEXEC)
    monkeypatch.setenv("CC", str(cc))
    with pytest.raises(CompilerFailure) as ei:
        build_fmu(MODELS / "Interface.mo", "Interface.Tunable", tmp_path / "out")
    e = ei.value
    assert os.path.exists(e.source_path) and str(e.source_path).endswith(".c")
    assert str(e.source_path) in str(e) and "badcc: simulated compiler crash" in str(e)
    assert not list((tmp_path / "out").glob("*.fmu"))


def test_test_models_are_standard_modelica():
    # an independent front end accepts every test model, and rejects the syntax error too
    import rumoca
    for f in sorted(MODELS.rglob("*.mo")):
        diags = rumoca.validate(str(f))
        if f.name == "SyntaxError.mo":
            assert diags and ":5:" in str(diags[0]), diags
        else:
            assert not diags, (f, [str(d) for d in diags])
