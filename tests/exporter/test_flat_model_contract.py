"""The flat model holds statement IR, never C (docs/exporter.md, Stages): flattening models
with algorithm sections, compiled functions and when-statements leaves only nodes of
pyharness.exporter.statements in Block.body, WhenBranch.body and FunctionDef.body, with no
string that is not a name or a message; C is made of them only by the code generator."""
import dataclasses
from pathlib import Path

import numpy as np
import pytest

from pyharness.exporter import statements as S
from pyharness.exporter.cprint import StatementPrinter
from pyharness.exporter.library import Library
from pyharness.exporter.translate import flatten

MODELS = Path(__file__).with_name("models")
IR_TYPES = tuple(getattr(S, n) for n in S.__all__ if isinstance(getattr(S, n), type))
CASES = [("Algorithms.mo", "Algorithms.UseFunctions"),
         ("Algorithms.mo", "Algorithms.ModelAlgorithm"),
         ("WhenCalls.mo", "WhenCalls.CallInWhenStatement")]
# C punctuation that a printed statement has and a name or a message of the IR has not
C_MARKS = (";", "{", "}", "r[", "rt_fail")


def _flat(file, cls):
    lib = Library()
    lib.load(MODELS / file)
    return flatten(lib, cls)[1]


def _bodies(fm):
    for b in fm.blocks + fm.event_blocks:
        yield f"block {b.kind} line {b.line}", b.body
        for wc in b.whens:
            for br in wc.branches:
                yield f"when line {wc.line}", br.body
    for fd in fm.functions.values():
        if fd.inline_expr is None:
            yield f"function {fd.name}", fd.body


def _strings(x, seen):
    """Every str inside a statement (its fields, lists, tuples, nested statements)."""
    if isinstance(x, str):
        yield x
    elif isinstance(x, (list, tuple)):
        for y in x:
            yield from _strings(y, seen)
    elif isinstance(x, np.ndarray) and x.dtype == object:
        for y in x.reshape(-1):
            yield from _strings(y, seen)
    elif isinstance(x, IR_TYPES) and id(x) not in seen:
        seen.add(id(x))
        for f in dataclasses.fields(x):
            if f.name not in ("function", "message"):   # FunctionDef; the assert's text
                yield from _strings(getattr(x, f.name), seen)


@pytest.mark.parametrize("file,cls", CASES)
def test_statements_are_ir_not_c(file, cls):
    fm = _flat(file, cls)
    found = 0
    for where, body in _bodies(fm):
        for st in S.walk(body):
            assert isinstance(st, IR_TYPES), f"{cls}, {where}: {st!r} is not statement IR"
            found += 1
            for s in _strings(st, set()):
                assert not any(m in s for m in C_MARKS), f"{cls}, {where}: C text {s!r}"
    assert found > 0, f"{cls}: no statements found"


def test_the_printer_makes_c_of_the_ir():
    fm = _flat("Algorithms.mo", "Algorithms.ModelAlgorithm")
    (blk,) = [b for b in fm.blocks if b.kind == "algorithm"]
    text = "\n".join(StatementPrinter(fm).lines(blk.body, 1))
    assert "for (int " in text and "if (" in text and text.count("{") == text.count("}"), text
