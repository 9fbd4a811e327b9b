"""tools/compliance.py on a tiny suite written into tmp_path (not the real one).

The fake suite has the layout of modelica/Modelica-Compliance: a package ModelicaCompliance
stored as a directory (package.mo, package.order, a helper package Icons, a sub-package),
one test class per file, marked with __ModelicaAssociation(TestCase(shouldPass = ...)).
"""
import importlib.util
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "tools" / "compliance.py"

_spec = importlib.util.spec_from_file_location("compliance_runner_tool", SCRIPT)
cr = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = cr          # dataclasses look their module up by name
_spec.loader.exec_module(cr)


def _test_model(name, body, should_pass, stop=0.01, within="ModelicaCompliance.Basic"):
    return textwrap.dedent(f"""\
        within {within};
        model {name}
          extends Icons.TestCase;
        {textwrap.indent(textwrap.dedent(body), '  ')}
          annotation(
            __ModelicaAssociation(TestCase(shouldPass = {str(should_pass).lower()},
                                           section = {{"1.2"}})),
            experiment(StopTime = {stop}),
            Documentation(info = "<html>test {name}</html>"));
        end {name};
        """)


FILES = {
    "package.mo": """\
        within;
        package ModelicaCompliance "a fake compliance suite"
          extends Icons.TestPackage;
        end ModelicaCompliance;
        """,
    "package.order": "Basic\nIcons\nTemplate\n",
    "Icons.mo": """\
        within ModelicaCompliance;
        package Icons
          model TestCase
          end TestCase;
          package TestPackage
          end TestPackage;
        end Icons;
        """,
    # the template for new tests, directly in the top package: not a test
    "Template.mo": """\
        within ModelicaCompliance;
        model Template
          extends Icons.TestCase;
          annotation(__ModelicaAssociation(TestCase(shouldPass = true, section = {""})),
                     experiment(StopTime = 0.01));
        end Template;
        """,
    "Basic/package.mo": """\
        within ModelicaCompliance;
        package Basic
          extends Icons.TestPackage;
        end Basic;
        """,
    "Basic/package.order": "Decay\nUndefinedName\nRecordComponent\n",
    "Basic/Decay.mo": _test_model("Decay", """\
        Real x(start = 1, fixed = true);
        equation
          der(x) = -x;
        """, True, stop=0.2),
    # y is declared nowhere: the model is invalid
    "Basic/UndefinedName.mo": _test_model("UndefinedName", """\
        Real x;
        equation
          x = y;
        """, False),
    # valid Modelica that the exporter refuses (operator records, chapter 14)
    "Basic/RecordComponent.mo": _test_model("RecordComponent", """\
        operator record R
          Real a = 1;
        end R;
        R r;
        """, True),
}


def write_suite(root, files=FILES):
    for rel, text in files.items():
        p = root / "ModelicaCompliance" / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(textwrap.dedent(text))
    return root


@pytest.fixture
def suite(tmp_path):
    return write_suite(tmp_path / "checkout")


def test_discovery(suite):
    s = cr.Suite(suite)
    assert {(t.name, t.should_pass, t.stop_time) for t in s.tests} == {
        ("ModelicaCompliance.Basic.Decay", True, 0.2),
        ("ModelicaCompliance.Basic.UndefinedName", False, 0.01),
        ("ModelicaCompliance.Basic.RecordComponent", True, 0.01),
    }
    assert s.problems == []
    # the path of ModelicaCompliance itself is accepted too
    assert len(cr.Suite(suite / "ModelicaCompliance").tests) == 3


def test_discovery_light_parse(tmp_path):
    """A test class inside a package, 'end B constrainedby A;', annotations in comments
    and strings, and a nested class with an annotation of its own."""
    files = dict(FILES)
    files["Basic/package.order"] = "Wrapped\n"
    for k in ("Basic/Decay.mo", "Basic/UndefinedName.mo", "Basic/RecordComponent.mo"):
        del files[k]
    files["Basic/Wrapped.mo"] = """\
        within ModelicaCompliance.Basic;
        package Wrapped "holds the test: __ModelicaAssociation(TestCase(shouldPass = true))"
          // annotation(__ModelicaAssociation(TestCase(shouldPass = true)))
          /* model Fake annotation(__ModelicaAssociation(TestCase(shouldPass = true)));
             end Fake; */
          model 'quoted name'
            extends Icons.TestCase;
            class A
              Real x = 2;
              annotation(experiment(StopTime = 5));
            end A;
            replaceable class B
              Real x = 1;
            end B constrainedby A;
            B b;
            Real y[2] = {1, 2};
            Real z = y[end];
          equation
            if time > 1 then
            end if;
            annotation(experiment(StopTime = 1e-2),
                       __ModelicaAssociation(TestCase(shouldPass = false)));
          end 'quoted name';
        end Wrapped;
        """
    s = cr.Suite(write_suite(tmp_path / "c", files))
    assert [(t.name, t.should_pass, t.stop_time) for t in s.tests] == [
        ("ModelicaCompliance.Basic.Wrapped.'quoted name'", False, 0.01)]
    assert s.problems == []


def test_isolated_view_holds_what_the_test_uses(tmp_path):
    files = dict(FILES)
    files["Basic/UsesDecay.mo"] = _test_model("UsesDecay", "Decay d;\nReal C = 1;\n", True)
    files["Basic/C.mo"] = _test_model("C", "Real c = 1;\n", True)
    s = cr.Suite(write_suite(tmp_path / "c", files))
    by = {t.name.rsplit(".", 1)[1]: t for t in s.tests}
    names = {str(f.relative_to(s.pkg)) for f in s.closure(by["UsesDecay"])}
    # non-test files + its own file + Decay (named); not C (a component of the same name)
    assert names == {"package.mo", "Icons.mo", "Template.mo", "Basic/package.mo",
                     "Basic/UsesDecay.mo", "Basic/Decay.mo"}
    view = s.make_view(by["UsesDecay"], tmp_path / "view")
    assert view == tmp_path / "view" / "ModelicaCompliance" / "package.mo"
    assert (view.parent / "Basic" / "Decay.mo").is_file()
    assert not (view.parent / "Basic" / "RecordComponent.mo").exists()


def test_run_classifies(suite, tmp_path):
    """The script end to end: a valid model, an invalid one, a refused one."""
    out, table = tmp_path / "r.json", tmp_path / "r.csv"
    p = subprocess.run([sys.executable, str(SCRIPT), str(suite), "--jobs", "2",
                        "--out", str(out), "--csv", str(table)],
                       cwd=ROOT, capture_output=True, text=True, timeout=120, check=False)
    assert p.returncode == 0, p.stderr
    data = json.loads(out.read_text())
    res = {t["name"].rsplit(".", 1)[1]: t for t in data["tests"]}
    assert res["Decay"]["outcome"] == "correct", res["Decay"]
    assert (res["Decay"]["me"], res["Decay"]["cs"]) == ("ok", "ok")
    assert res["UndefinedName"]["outcome"] == "rejected"
    assert res["UndefinedName"]["error_class"] == "ModelError"
    r = res["RecordComponent"]
    assert (r["outcome"], r["error_class"]) == ("refused", "UnsupportedConstruct")
    assert r["message"].startswith(str(suite / "ModelicaCompliance" / "Basic" /
                                       "RecordComponent.mo") + ":")
    assert r["error_file"] == "ModelicaCompliance/Basic/RecordComponent.mo"
    assert data["counts"] == {"true": {"correct": 1, "wrong": 0, "refused": 1, "error": 0},
                              "false": {"rejected": 1, "accepted": 0, "crash": 0}}
    assert all(t["seconds"] >= 0 for t in data["tests"])
    assert "shouldPass=true : correct 1, wrong 0, refused 1, error 0" in p.stdout
    assert "unsupported construct: operator record" in p.stdout
    assert len(table.read_text().splitlines()) == 4
    assert not (ROOT / "ModelicaCompliance").exists()


def test_timeout_ends_only_that_test(suite):
    s = cr.Suite(suite)
    decay = [t for t in s.tests if t.name.endswith("Decay")]
    (r,) = cr.Runner(s, jobs=1, timeout=0.3).run(decay)
    assert (r.outcome, r.error_class, r.phase) == ("error", "Timeout", "export")
    assert r.seconds < 10


def _classified(should_pass, build, sims=None):
    t = cr.TestCase("ModelicaCompliance.Basic.X", Path("/s/ModelicaCompliance/Basic/X.mo"),
                    should_pass, 0.01, [])
    runner = cr.Runner.__new__(cr.Runner)
    runner.suite = type("S", (), {"root": Path("/s"), "pkg": Path("/s/ModelicaCompliance")})
    job = cr._Job(t, Path("/nonexistent"), 0)
    job.build, job.sims = build, sims or {}
    return runner._classify(job)


BUILT = {"ok": True, "fmu": "x.fmu"}
OK = {"ok": True, "log": []}


@pytest.mark.parametrize("build,sims,outcome,error_class", [
    (BUILT, {"ME": OK, "CS": OK}, "correct", ""),
    (BUILT, {"ME": OK, "CS": {"ok": False, "error_class": "FMICallException",
                              "message": "fmi2DoStep failed with status 3 (error).",
                              "log": ["[3] logError: assert failed: x < 1"]}},
     "wrong", "FMICallException"),
    (BUILT, {"ME": {"ok": False, "error_class": "Exception", "message": "boom", "log": []},
             "CS": OK}, "error", "Exception"),
    (BUILT, {"ME": {"ok": False, "crash": True, "error_class": "Crash",
                    "message": "process killed by SIGSEGV (ME)"}, "CS": OK},
     "error", "Crash"),
    ({"ok": False, "export_error": True, "error_class": "UnsupportedConstruct",
      "message": "/s/ModelicaCompliance/Basic/X.mo:3: unsupported construct: x"}, {},
     "refused", "UnsupportedConstruct"),
    ({"ok": False, "export_error": True, "error_class": "CompilerFailure",
      "message": "C compilation failed: model.c:3: error: x"}, {}, "error",
     "CompilerFailure"),
    ({"ok": False, "export_error": False, "error_class": "TypeError",
      "message": "TypeError: bad operand", "where": "pyharness/exporter/flatten.py:1"}, {},
     "error", "TypeError"),
])
def test_classify_should_pass(build, sims, outcome, error_class):
    r = _classified(True, build, sims)
    assert (r.outcome, r.error_class) == (outcome, error_class)


@pytest.mark.parametrize("build,outcome", [
    ({"ok": False, "export_error": True, "error_class": "ModelError", "message": "m"},
     "rejected"),
    ({"ok": False, "export_error": True, "error_class": "ValidationFailure", "message": "m"},
     "rejected"),
    ({"ok": False, "export_error": False, "error_class": "KeyError", "message": "m"},
     "crash"),
    ({"ok": False, "timeout": True, "error_class": "Timeout", "message": "m"}, "crash"),
    (BUILT, "accepted"),
])
def test_classify_should_fail(build, outcome):
    sims = {"ME": OK, "CS": OK} if build.get("ok") else {}
    r = _classified(False, build, sims)
    assert r.outcome == outcome
    if outcome == "rejected":
        assert r.error_class == build["error_class"]


def test_group_key_drops_the_location():
    assert cr.group_key("/a/b/X.mo:12: unsupported construct: record (use ...)", 30) == \
        "unsupported construct: record "
    assert cr.group_key("C compilation failed: model.c:3: error") == \
        "C compilation failed: model.c:3: error"


def test_bad_arguments(tmp_path):
    for path in (tmp_path / "missing", tmp_path):
        p = subprocess.run([sys.executable, str(SCRIPT), str(path)], cwd=ROOT,
                           capture_output=True, text=True, timeout=60, check=False)
        assert p.returncode == 2
        assert str(path) in p.stderr and len(p.stderr.strip().splitlines()) == 1


def test_sim_message_puts_the_reason_first():
    s = {"ok": False, "error_class": "FMICallException",
         "message": "fmi2GetReal failed with status 2 (discard).",
         "log": ["[Error] logStatusError: fmi2GetReal: model error at t = 0.5: t = 0.5: "
                 "assert failed: x must stay small (X.mo:6)"]}
    assert cr._sim_message(s, asserting=True) == (
        "assert failed: x must stay small (X.mo:6) (fmi2GetReal, t = 0.5) | "
        "fmi2GetReal failed with status 2 (discard).")
    assert cr._sim_message({"message": "CVode error", "log": []}, False) == "CVode error"
