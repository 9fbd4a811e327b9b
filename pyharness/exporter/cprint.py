"""Printing sympy expressions as C for the generated model code."""

from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter

__all__ = ["ModelPrinter"]

_REL_C = {"<": "<", "<=": "<=", ">": ">", ">=": ">="}


class ModelPrinter(C99CodePrinter):
    """Maps model symbols to their storage: ``r[vr]``, ``pre[vr]``, relations."""

    def __init__(self, fm, extra=None):
        super().__init__({"strict": False})
        self.fm = fm
        self.extra = extra or {}

    def _print_Symbol(self, expr):
        fm = self.fm
        if expr in self.extra:
            return self.extra[expr]
        if expr.name == "time":
            return "m->time"
        if expr.name == "INITIAL":
            return "m->initializing"
        if expr in fm.sym_info:
            return f"r[{fm.vr_of(expr)}]"
        name = expr.name
        if name.startswith("REL") and name[3:].isdigit():
            k = int(name[3:])
            rel = fm.relations[k]
            op = rel.op
            if rel.time_event:
                # time relations switch exactly at their time event
                op = {">": ">=", "<=": "<"}.get(op, op)
            return (f"model_rel(m, {k}, ({self._print(rel.lhs)}) {_REL_C[op]} "
                    f"({self._print(rel.rhs)}))")
        if name.startswith("pre(") and name.endswith(")"):
            for s, p in fm.pre_syms.items():
                if p is expr:
                    return f"pre[{fm.vr_of(s)}]"
        if getattr(expr, "is_integer", False) or name.startswith("i_"):
            return name
        raise KeyError(f"no storage for symbol {name}")

    def _print_Indexed(self, expr):
        base = str(expr.base.label)
        i = expr.indices[0]
        idx = self._print(i)
        # an index read from storage (a double: an Integer input or variable) is cast;
        # loop counters are C ints already
        if not i.is_Integer and (i.atoms(sp.Indexed) or any(
                not (s.name.startswith("i_") and s not in self.fm.sym_info)
                for s in i.free_symbols)):
            return f"{base}[(int)({idx})]"
        return f"{base}[{idx}]"

    def _print_BooleanTrue(self, expr):
        return "1"

    def _print_BooleanFalse(self, expr):
        return "0"

    def _print_Piecewise(self, expr):
        # nested ternaries, always (the default printer refuses some forms)
        out = None
        for e, c in reversed(expr.args):
            if out is None:
                if c == sp.true:
                    out = f"({self._print(e)})"
                    continue
                out = "NAN"
            out = f"(({self._print(c)}) ? ({self._print(e)}) : {out})"
        return out

    def _print_And(self, expr):
        return "(" + " && ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Or(self, expr):
        return "(" + " || ".join(f"({self._print(a)})" for a in expr.args) + ")"

    def _print_Not(self, expr):
        return f"(!({self._print(expr.args[0])}))"

    def _print_Relational(self, expr):
        op = {"==": "==", "!=": "!=", "<": "<", "<=": "<=", ">": ">", ">=": ">="}[expr.rel_op]
        return f"(({self._print(expr.lhs)}) {op} ({self._print(expr.rhs)}))"

    def _print_sign(self, expr):
        a = self._print(expr.args[0])
        return f"(((({a}) > 0) - (({a}) < 0)))"

    def _print_floor(self, expr):
        return f"floor({self._print(expr.args[0])})"

    def _print_ceiling(self, expr):
        return f"ceil({self._print(expr.args[0])})"

    def _print_Pow(self, expr):
        b, e = expr.args
        if e == 2:
            s = self._print(b)
            return f"(({s})*({s}))"
        if e == -1:
            return f"(1.0/({self._print(b)}))"
        if e == sp.Rational(1, 2):
            return f"sqrt({self._print(b)})"
        return f"pow({self._print(b)}, {self._print(e)})"

    def _print_Integer(self, expr):
        return f"{int(expr)}"

    def _print_Rational(self, expr):
        return f"({int(expr.p)}.0/{int(expr.q)}.0)"

    def _print_Float(self, expr):
        return repr(float(expr))

    def c(self, expr) -> str:
        return self._print(sp.sympify(expr))
