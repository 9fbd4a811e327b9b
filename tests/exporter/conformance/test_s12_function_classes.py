"""Function classes (specification 12.2 with 7.1, 5.3.2, 12.9): a function extending a
partial interface or another function, with modified defaults; a short class of a function
(function g = f(b = 5)); a function named through a component (tool.f(x)); external
"builtin" functions and external "C" functions whose Include annotation carries the C code
(Real as double, Integer as int, outputs returned or through pointers, 12.9.1); refused: C
code in a library, and a parameter bound to a C function call. References: the closed forms
the functions compute (numpy)."""
import numpy as np
import pytest

from conformance_helpers import BOTH, assert_refused, simulate
from pyharness.exporter.errors import UnsupportedConstruct

MO = "FunctionClasses.mo"
P = "FunctionClasses"

EXPECTED = {
    "y1": lambda t: 2 * t + 1,          # Affine: the inherited input u, a = 2, b = 1
    "y2": lambda t: 2 * t,              # named argument b = 0
    "y3": lambda t: 2 * t + 5,          # Shifted = Affine(b = 5)
    "y4": lambda t: 3 * t + 1,          # Twice extends Affine(a = 3)
    "y5": lambda t: 4 * t,              # tool.scale(time)
    "y6": np.sin,                       # external "builtin" sin
    "y7": lambda t: t ** 3 + 2,         # C: x^3 + n with n an int
    "y8": lambda t: t / 2,              # C: output through a pointer
}


@BOTH
def test_inherited_short_component_and_external_functions(cfmu, fmi_type):
    r = simulate(cfmu(MO, f"{P}.Calls"), list(EXPECTED), stop=1.0, dt=0.1, fmi_type=fmi_type)
    t = r["time"]
    for name, f in EXPECTED.items():
        np.testing.assert_allclose(r[name], f(t), rtol=1e-9, atol=1e-12, err_msg=name)


@pytest.mark.parametrize("cls, marker, words", [
    ("UsesLibrary", 'external "C" y = fc_lib(x) annotation(Library = "fclib");',
     ["Library annotation"]),
    ("ParameterFromC", "// C call in a parameter", ["parameter p", "C function"]),
])
def test_external_code_outside_the_model_is_refused(tmp_path, cls, marker, words):
    msg = assert_refused(tmp_path, MO, f"{P}.{cls}", marker, UnsupportedConstruct)
    for w in words:
        assert w in msg, msg
