"""Calls of built-in operators and functions (sections 3.7 and 10.3): elementwise
mathematics, array functions, der(), pre(), edge(), sample(), ...

A part of :class:`..evaluator.Evaluator` (which combines them).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from .. import ast as A
from ..errors import UnsupportedConstruct
from ..flatmodel import INITIAL, TIME
from .common import _ELEMENTWISE, elementwise, is_arr, shape

__all__ = ["Calls"]


class Calls:
    # ------------------------------------------------------------- calls
    def _v_Call(self, e, ctx):
        name = e.func.dotted
        args = e.args
        if name == "der":
            if len(args) != 1:
                raise self.err("der() takes one argument", e, ctx)
            return elementwise(self.time_derivative, self.value(args[0], ctx))
        if name == "pre":
            if len(args) != 1 or not isinstance(args[0], A.Ref):
                raise self.err("pre() takes a variable", e, ctx)
            return self.reference(args[0], ctx, pre=True)
        if name == "initial":
            return INITIAL
        if name == "Integer" and len(args) == 1:
            # Integer(e) of an enumeration value: its ordinal (section 4.9.5.2), which is how
            # the value is coded; the checks refuse other arguments
            return self.value(args[0], ctx)
        if name == "noEvent":
            old = self.no_event
            self.no_event = True
            try:
                return self.value(args[0], ctx)
            finally:
                self.no_event = old
        if name == "smooth":
            return self.value(args[1], ctx)
        if name == "sample":
            raise self.unsupported("sample() outside a when-condition", e, ctx)
        if name in ("edge", "change"):
            # section 3.7.5: edge(b) = b and not pre(b); change(v) = v <> pre(v)
            if len(args) != 1 or not isinstance(args[0], A.Ref):
                raise self.err(f"{name}() takes a variable", e, ctx)
            now = self.value(args[0], ctx)
            before = self.reference(args[0], ctx, pre=True)
            f = ((lambda x, p: sp.And(x, sp.Not(p))) if name == "edge"
                 else (lambda x, p: sp.Ne(x, p)))
            return elementwise(f, now, before)
        if name in ("delay", "spatialDistribution", "homotopy", "cardinality",
                    "inStream", "actualStream", "semiLinear", "reinit", "terminate", "assert",
                    "String", "ndims", "matrix", "vector", "scalar", "cat", "outerProduct",
                    "symmetric", "skew", "cross", "product", "diagonal", "linspace"):
            if name == "homotopy":
                return self.value(e.kwargs.get("actual", args[0] if args else None), ctx)
            if name == "diagonal":
                v = self.value(args[0], ctx)
                n = v.shape[0]
                out = np.full((n, n), sp.Integer(0), dtype=object)
                for k in range(n):
                    out[k, k] = v[k]
                return out
            if name == "cross":
                a, b = self.value(args[0], ctx), self.value(args[1], ctx)
                return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                 a[0] * b[1] - a[1] * b[0]], dtype=object)
            if name == "product":
                v = self.value(args[0], ctx)
                return sp.Mul(*v.reshape(-1)) if is_arr(v) else v
            if name == "cat":
                k = int(self.const_number(self.scalar(args[0], ctx), e, ctx))
                parts = [self.value(a, ctx) for a in args[1:]]
                if not parts or any(not is_arr(p) or not 1 <= k <= p.ndim for p in parts):
                    raise self.err(f"cat({k}, ...) of arrays with fewer than {k} dimensions",
                                   e, ctx)
                try:
                    return np.concatenate(parts, axis=k - 1)
                except ValueError:
                    raise self.err(f"cat({k}, ...): sizes {[p.shape for p in parts]} differ "
                                   f"outside dimension {k}", e, ctx)
            out = self.array_builtin(name, args, e, ctx)
            if out is not None:
                return out
            raise self.unsupported(f"built-in {name}()", e, ctx)
        if name in _ELEMENTWISE:
            if len(args) != 1:
                raise self.err(f"{name}() takes one argument", e, ctx)
            f = _ELEMENTWISE[name]
            return elementwise(f, self.value(args[0], ctx))
        if name == "atan2":
            return elementwise(sp.atan2, self.value(args[0], ctx), self.value(args[1], ctx))
        if name in ("min", "max"):
            f = sp.Min if name == "min" else sp.Max
            if len(args) == 1:
                v = self.value(args[0], ctx)
                return f(*v.reshape(-1))
            return elementwise(f, self.value(args[0], ctx), self.value(args[1], ctx))
        if name == "mod":
            return elementwise(lambda x, y: x - sp.floor(x / y) * y,
                               self.value(args[0], ctx), self.value(args[1], ctx))
        if name == "rem":
            return elementwise(lambda x, y: x - y * sp.sign(x / y) * sp.floor(sp.Abs(x / y)),
                               self.value(args[0], ctx), self.value(args[1], ctx))
        if name == "div":
            return elementwise(lambda x, y: sp.sign(x / y) * sp.floor(sp.Abs(x / y)),
                               self.value(args[0], ctx), self.value(args[1], ctx))
        if name == "transpose":
            v = self.value(args[0], ctx)
            if not is_arr(v) or v.ndim != 2:
                raise self.err("transpose() of something that is not a matrix", e, ctx)
            return v.T.copy()
        if name in ("zeros", "ones", "fill"):
            if name == "fill":
                val, dim_args = self.value(args[0], ctx), args[1:]
            else:
                val, dim_args = sp.Integer(0 if name == "zeros" else 1), args
            dims = tuple(int(self.const_number(self.scalar(d, ctx), e, ctx)) for d in dim_args)
            out = np.empty(dims + shape(val), dtype=object)
            for idx in np.ndindex(*dims):
                out[idx] = val
            return out
        if name == "identity":
            n = int(self.const_number(self.scalar(args[0], ctx), e, ctx))
            out = np.full((n, n), sp.Integer(0), dtype=object)
            for k in range(n):
                out[k, k] = sp.Integer(1)
            return out
        if name == "sum":
            v = self.value(args[0], ctx)
            return sp.Add(*v.reshape(-1)) if is_arr(v) else v
        if name == "size":
            v = self.value(args[0], ctx)
            if len(args) == 2:
                k = int(self.const_number(self.scalar(args[1], ctx), e, ctx))
                return sp.Integer(shape(v)[k - 1])
            return np.array([sp.Integer(d) for d in shape(v)], dtype=object)
        # a user function
        fcls = self.lib.lookup(e.func, ctx.cls, e.line, ctx.cls.file if ctx.cls else "",
                               call=True)
        if isinstance(fcls, str) or fcls.kind != "function":
            raise self.err(f"'{name}' is not a function", e, ctx)
        fcls = self.fl.function_class(fcls)
        if not any("output" in (c.prefixes | self.fl.resolve_type(c.type_name, fcls,
                                                                   c.line)[2])
                   for c in fcls.components):
            raise self.err(f"function {name} has no output", e, ctx)
        outs = self.call_function(fcls, e, ctx, first_only=True)
        return outs[0]

    def array_builtin(self, name, args, e, ctx):
        """ndims, scalar, vector, matrix, linspace, outerProduct, symmetric, skew (10.3);
        None for other names."""
        def arg(k, nd=None):
            if len(args) <= k:
                raise self.err(f"{name}() needs {k + 1} arguments", e, ctx)
            v = self.value(args[k], ctx)
            if nd is not None and (v.ndim if is_arr(v) else 0) != nd:
                raise self.err(f"argument {k + 1} of {name}() must have {nd} dimensions, "
                               f"not {v.ndim if is_arr(v) else 0}", e, ctx)
            return v

        def array(rows):
            out = np.empty((len(rows), len(rows[0])), dtype=object)
            for i, row in enumerate(rows):
                for j, x in enumerate(row):
                    out[i, j] = sp.sympify(x)
            return out

        if name == "ndims":
            return sp.Integer(shape(arg(0)).__len__())
        if name == "scalar":
            v = arg(0)
            if is_arr(v) and any(d != 1 for d in v.shape):
                raise self.err(f"scalar() of an array of size {v.shape}", e, ctx)
            return v.reshape(-1)[0] if is_arr(v) else v
        if name == "vector":
            v = arg(0)
            if not is_arr(v):
                return np.array([v], dtype=object)
            if sum(d > 1 for d in v.shape) > 1:
                raise self.err(f"vector() of an array of size {v.shape} (more than one "
                               "dimension larger than 1)", e, ctx)
            return v.reshape(-1).copy()
        if name == "matrix":
            v = arg(0)
            if not is_arr(v):
                return np.array([[v]], dtype=object)
            if v.ndim == 1:
                return v.reshape(-1, 1).copy()
            if any(d != 1 for d in v.shape[2:]):
                raise self.err(f"matrix() of an array of size {v.shape}", e, ctx)
            return v.reshape(v.shape[:2]).copy()
        if name == "linspace":
            x1, x2 = self.scalar(args[0], ctx), self.scalar(args[1], ctx)
            n = self.const_number(self.scalar(args[2], ctx), e, ctx)
            if n != int(n) or n < 2:
                raise self.err(f"linspace() needs n >= 2 points, not {n}", e, ctx)
            n = int(n)
            out = np.empty(n, dtype=object)
            for k in range(n):
                out[k] = x1 + (x2 - x1) * sp.Rational(k, n - 1)
            return out
        if name == "outerProduct":
            a, b = arg(0, 1), arg(1, 1)
            return array([[x * y for y in b] for x in a])
        if name == "symmetric":
            a = arg(0, 2)
            if a.shape[0] != a.shape[1]:
                raise self.err(f"symmetric() of a non-square matrix {a.shape}", e, ctx)
            n = a.shape[0]
            return array([[a[i, j] if i <= j else a[j, i] for j in range(n)] for i in range(n)])
        if name == "skew":
            x = arg(0, 1)
            if x.shape != (3,):
                raise self.err(f"skew() of a vector of size {x.shape[0]}, not 3", e, ctx)
            return array([[0, -x[2], x[1]], [x[2], 0, -x[0]], [-x[1], x[0], 0]])
        return None

    def time_derivative(self, x):
        x = sp.sympify(x)
        if self.mode != "eq" and not self.quiet:
            if x in self.fm.sym_info:
                return self.fm.der(x)
            raise UnsupportedConstruct("der() of an expression inside an algorithm",
                                       self.fm.file, 0, "use der() of a variable")
        out = sp.diff(x, TIME)
        for s in self.fm.ordered(x.free_symbols):
            if s in self.fm.sym_info:
                v, _ = self.fm.sym_info[s]
                if v.variability in ("parameter", "constant", "discrete") or v.type != "Real":
                    continue
                out += sp.diff(x, s) * self.fm.der(s)
        return out
