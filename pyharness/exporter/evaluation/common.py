"""What every part of the evaluator shares: the value model (numpy object arrays of
sympy scalars), the storage of arrays indexed at run time, and walks over the AST."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from .. import ast as A

__all__ = ["Storage", "LocalVar", "is_arr", "shape", "elementwise", "_ELEMENTWISE", "_walk",
           "_refs", "_calls", "_assigned_names", "_range_count"]

_ELEMENTWISE = {
    "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "asin": sp.asin, "acos": sp.acos,
    "atan": sp.atan, "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "exp": sp.exp,
    "log": sp.log, "sqrt": sp.sqrt, "abs": sp.Abs, "sign": sp.sign, "floor": sp.floor,
    "ceil": sp.ceiling, "integer": sp.floor,
    "log10": lambda x: sp.log(x, 10),
}


@dataclass
class Storage:
    """Where an array's elements live, for subscripts only known at run time."""
    base: sp.IndexedBase
    offset: int
    dims: tuple


@dataclass
class LocalVar:
    """A variable of a function body (a C array)."""
    name: str
    dims: tuple
    elements: np.ndarray
    storage: Storage


def is_arr(x):
    return isinstance(x, np.ndarray)


def shape(x):
    return x.shape if is_arr(x) else ()


def _walk(node):
    """Every AST node under ``node`` (lists, tuples, dicts and dataclass fields)."""
    stack = [node]
    while stack:
        x = stack.pop()
        if isinstance(x, (list, tuple)):
            stack.extend(x)
        elif isinstance(x, dict):
            stack.extend(x.values())
        elif isinstance(x, A.Node) and not isinstance(x, A.ClassDef):
            yield x
            stack.extend(getattr(x, f) for f in x.__dataclass_fields__ if f != "line")


def _refs(node):
    return [x for x in _walk(node) if isinstance(x, A.Ref)]


def _calls(node):
    return [x for x in _walk(node) if isinstance(x, A.Call)]


def _assigned_names(node):
    """First identifiers of every assignment target in ``node`` (statements)."""
    names = set()
    for st in _walk(node):
        if isinstance(st, A.Assign):
            targets = st.target.elements if isinstance(st.target, A.Tuple) else [st.target]
            names |= {t.parts[0][0] for t in targets if isinstance(t, A.Ref)}
    return names


def elementwise(f, *args):
    arrs = [a for a in args if is_arr(a)]
    if not arrs:
        return f(*args)
    shp = arrs[0].shape
    for a in arrs:
        if a.shape != shp:
            raise ValueError(f"array sizes {shp} and {a.shape} differ")
    out = np.empty(shp, dtype=object)
    for idx in np.ndindex(*shp):
        out[idx] = f(*[a[idx] if is_arr(a) else a for a in args])
    return out


def _range_count(a, s, b):
    """n of the range a:s:b = {a, a+s, ..., a+n*s}: floor((b-a)/s), -1 when empty. The
    quotient is nudged by 1e-9 so that 0.1:0.1:0.3 keeps its last element despite
    rounding."""
    return max(int(np.floor((b - a) / s + 1e-9)), -1)
