"""Reproducible builds: the exporter's C and modelDescription.xml do not depend on Python's
string hash seed (sets of sympy symbols iterate in hash order; the exporter orders them by
declaration, FlatModel.order_key).

Each model is translated in two fresh interpreters with different PYTHONHASHSEED; the texts
must be identical byte for byte. Before the exporter ordered its sets, every one of these
models came out different under seeds 1 and 2 (statement order, model_deriv_vr, GUID)."""
import difflib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PACKAGE = REPO / "modelica" / "ArmTracking" / "package.mo"

MODELS = [
    # index reduction through the ideal gear, alias elimination, a linear block
    "ArmTracking.Examples.GearedInertia",
    # when-clauses on sample() (the online perceptron's update), algorithms
    "ArmTracking.Examples.PerceptronTraining",
    # functions (the pick-and-place reference), a controller with inputs
    "ArmTracking.CoSimulation.PDController",
]

_SCRIPT = """
import json, sys
from pyharness.exporter.fmu import Library, build_model
lib = Library()
lib.load(sys.argv[1])
out = {}
for m in sys.argv[2:]:
    fm, an, ident, guid, c_text, xml = build_model(lib, m)
    out[m] = {"c": c_text, "xml": xml}
json.dump(out, sys.stdout)
"""


def _translate(seed):
    env = dict(os.environ, PYTHONHASHSEED=str(seed), PYTHONPATH=str(REPO))
    proc = subprocess.run([sys.executable, "-c", _SCRIPT, str(PACKAGE), *MODELS], cwd=REPO,
                          env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def builds():
    return _translate(1), _translate(2)


def _first_difference(a, b):
    diff = difflib.unified_diff(a.splitlines(), b.splitlines(), "seed 1", "seed 2", lineterm="",
                                n=1)
    return "\n".join(list(diff)[:30])


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("part", ["c", "xml"])
def test_same_text_under_two_hash_seeds(builds, model, part):
    one, two = builds
    a, b = one[model][part], two[model][part]
    assert a, f"empty {part} for {model}"
    assert a == b, f"{model}: {part} depends on PYTHONHASHSEED\n{_first_difference(a, b)}"


def test_guid_is_the_same(builds):
    one, two = builds
    for m in MODELS:
        g1 = [l for l in one[m]["c"].splitlines() if "model_guid" in l]
        g2 = [l for l in two[m]["c"].splitlines() if "model_guid" in l]
        assert g1 and g1 == g2, m


def test_a_model_built_again_in_one_process_with_a_small_sympy_cache():
    """sympy caches its symbols and expressions in a bounded cache: in a process that has
    built other models (a test worker, a notebook, `make fmus`), an expression can come back
    from the cache holding an equal but other pre() symbol than the model's own. The printer
    found pre() storage by identity and failed with "no storage for symbol pre(_cond0)"
    once the cache had evicted the symbol but kept the expression; SYMPY_CACHE_SIZE=2 makes
    that happen on the second build of a model with a when-clause."""
    code = ("from pyharness.exporter.fmu import Library, build_model\n"
            "for _ in range(3):\n"
            "    lib = Library(); lib.load(%r)\n"
            "    build_model(lib, 'Events.BouncingBall')\n"
            "print('built')\n") % str(REPO / "tests" / "exporter" / "models" / "Events.mo")
    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                       env={**os.environ, "SYMPY_CACHE_SIZE": "2"}, timeout=300)
    assert r.returncode == 0 and "built" in r.stdout, r.stderr[-2000:]
