"""Helpers of the tests of models the specification forbids (test_sNN_*_rejected.py).

Each model file ``models/Rejected<Topic>.mo`` is one package; every invalid model marks the
line the error must name with a comment ``//! <ModelName>``, and has a valid neighbour that
differs from it by the one thing the rule is about, so that a check cannot pass by refusing
everything.
"""
import os

import pytest
from conformance_helpers import MODELS, export

from pyharness.exporter.errors import ModelError


def marked_line(mo, name):
    """Line number of the ``//! name`` marker in models/<mo>."""
    hits = [n for n, line in enumerate((MODELS / mo).read_text().splitlines(), 1)
            if line.rstrip().endswith(f"//! {name}")]
    assert len(hits) == 1, f"{mo}: {len(hits)} markers '//! {name}'"
    return hits[0]


def assert_rejected(mo, pkg, name, words, out):
    """Building <pkg>.<name> fails with ModelError at the marked line, naming the rule."""
    with pytest.raises(ModelError) as ei:
        export(mo, f"{pkg}.{name}", out)
    e = ei.value
    line = marked_line(mo, name)
    assert e.file is not None and os.path.samefile(e.file, MODELS / mo), str(e)
    assert e.line == line, str(e)
    assert f"{mo}:{line}: " in str(e), str(e)
    for w in words:
        assert w in str(e), f"{w!r} not in {e}"
    assert not list(out.glob("*.fmu"))
    return e


def cases(*rows):
    """pytest parameters (invalid, valid neighbour, words), with the invalid name as id."""
    return pytest.mark.parametrize("bad, good, words",
                                   [pytest.param(*r, id=r[0]) for r in rows])
