"""Turning Modelica expressions, equations and statements into sympy and statement IR.

Arrays are numpy object arrays of sympy scalars, so matrix algebra is numpy's.
In equation sections every element is a symbol that later stages can solve
for; in algorithm sections and functions the statements become statement IR
(:mod:`statements`; loops stay loops), with array elements addressed by runtime
offsets where a subscript depends on a loop variable. No C is printed here.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

import numpy as np
import sympy as sp

from . import ast as A
from .errors import ModelError, UnsupportedConstruct
from .flatmodel import (INITIAL, PRE_BASE, R_BASE, TIME, Assertion, Block, Equation, FlatVar,
                        FunctionDef, Trigger, WhenBranch, WhenClause)
from . import statements as S
from .instance import Ctx, Instance, StringVar

__all__ = ["Evaluator"]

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


class Evaluator:
    def __init__(self, flattener, quiet=False):
        self.fl = flattener
        self.fm = flattener.fm
        self.lib = flattener.lib
        self.mode = "eq"            # eq | alg | func | when
        self.no_event = False
        self.static_locals = {}     # function locals whose value is known at export
        self.body = None            # statements being written (alg/func/when modes)
        self.reads = None
        self.writes = None
        self.tmp_counter = 0
        self.quiet = quiet          # evaluating sizes/bindings: no side effects
        self.file = ""
        self.cur_func = None
        self.guard = None           # when_eq mode: the firing condition of the branch
        self.guards = []            # conditions of the if-branches being evaluated
        self.loop_depth = 0         # for/while statements around the current statement

    # ================================================================ errors
    def err(self, msg, node, ctx):
        return ModelError(msg, ctx.cls.file if ctx and ctx.cls else self.fm.file,
                          getattr(node, "line", 0))

    def unsupported(self, what, node, ctx, hint=""):
        return UnsupportedConstruct(what, ctx.cls.file if ctx and ctx.cls else self.fm.file,
                                    getattr(node, "line", 0), hint)

    # ============================================================ expressions
    def value(self, e, ctx):
        """Evaluate an expression to a sympy scalar or a numpy object array."""
        m = getattr(self, "_v_" + type(e).__name__, None)
        if m is None:
            raise self.unsupported(f"expression {type(e).__name__}", e, ctx)
        return m(e, ctx)

    def scalar(self, e, ctx):
        v = self.value(e, ctx)
        if is_arr(v):
            raise self.err(f"expected a scalar, got an array of size {v.shape}", e, ctx)
        return v

    def _v_Num(self, e, ctx):
        return sp.Integer(int(e.value)) if e.is_int else sp.Float(e.value)

    def _v_Bool(self, e, ctx):
        return sp.true if e.value else sp.false

    def _v_Str(self, e, ctx):
        raise self.unsupported("string expression", e, ctx)

    def _v_End(self, e, ctx):
        if "__end__" not in ctx.env:
            raise self.err("'end' outside a subscript", e, ctx)
        return sp.Integer(ctx.env["__end__"])

    def _v_Range(self, e, ctx):
        start = self.scalar(e.start, ctx)
        if e.step is None and start in (sp.true, sp.false):
            # false:true, false:false, true:true (section 10.4.2.1: a Boolean range)
            stop = self.scalar(e.stop, ctx)
            if stop not in (sp.true, sp.false):
                raise self.err("a range from a Boolean to a non-Boolean", e, ctx)
            vals = [x for x in (sp.false, sp.true) if (x == sp.true) >= (start == sp.true)
                    and (x == sp.true) <= (stop == sp.true)]
            return np.array(vals, dtype=object).reshape(len(vals))
        step = self.scalar(e.step, ctx) if e.step is not None else sp.Integer(1)
        stop = self.scalar(e.stop, ctx)
        # j:d:k is an Integer vector when j, d and k are Integer, a Real one otherwise
        # (section 10.4.2.1)
        integer = all(self.integer_valued(x, ctx) for x in (start, step, stop))
        try:
            a, s, b = (self.const_number(x, e, ctx) for x in (start, step, stop))
        except ModelError:
            raise self.unsupported("range with bounds that change at run time", e, ctx)
        if s == 0:
            raise self.err("range step is zero", e, ctx)
        n = _range_count(a, s, b)
        out = np.empty(n + 1, dtype=object)
        for k in range(n + 1):
            out[k] = sp.Integer(int(a) + k * int(s)) if integer else sp.Float(a + k * s)
        return out

    def integer_valued(self, x, ctx):
        """True when expression ``x`` is of type Integer: Integer literals, Integer
        variables, loop counters and function variables, and +, -, * of those."""
        x = sp.sympify(x)
        if x.is_number:
            return bool(x.is_Integer)
        subs = {}
        for ind in x.atoms(sp.Indexed):
            label = str(ind.base.label)
            comp = None
            if label.startswith("L_") and ctx is not None and ctx.cls is not None:
                comp = next((c for c in ctx.cls.components if c.name == label[2:]), None)
            if comp is None:
                return False
            base = self.fl.resolve_type(comp.type_name, ctx.cls, comp.line)[0]
            if base != "Integer":
                return False
            subs[ind] = sp.Dummy(integer=True)
        x = x.xreplace(subs)
        for sym in x.free_symbols:
            if sym in self.fm.sym_info:
                if self.fm.sym_info[sym][0].type != "Integer":
                    return False
            elif not sym.is_integer:
                return False
            subs[sym] = sp.Dummy(integer=True)
        return bool(x.xreplace(subs).is_integer)

    def const_number(self, x, node, ctx):
        x = sp.sympify(x)
        if self.static_locals:
            x = x.xreplace(self.static_locals)
        if x.free_symbols:
            # parameters: use their values at export time (structural)
            try:
                return self.fl.param_value(x, ctx.cls.file if ctx.cls else "", node.line)
            except ModelError:
                # a function's local L_n[k] is the variable n (element k + 1) to the user
                shown = re.sub(r"L_(\w+)\[0\]", r"\1", str(x))
                shown = re.sub(r"L_(\w+)\[(\d+)\]",
                               lambda m: f"{m.group(1)}[{int(m.group(2)) + 1}]", shown)
                raise self.err(f"'{shown}' must be known when the model is exported", node, ctx)
        return float(x)

    def _v_ArrayCons(self, e, ctx):
        vals = [self.value(x, ctx) for x in e.elements]
        if not vals:
            return np.empty(0, dtype=object)
        shp = shape(vals[0])
        if any(shape(v) != shp for v in vals):
            raise self.err("array constructor elements differ in size", e, ctx)
        out = np.empty((len(vals),) + shp, dtype=object)
        for k, v in enumerate(vals):
            out[k] = v
        return out

    def _v_ArrayComp(self, e, ctx):
        if len(e.iterators) != 1:
            raise self.unsupported("array comprehension with several iterators", e, ctx)
        name, rng = e.iterators[0]
        if rng is None:
            rng = self.implicit_range(name, e.expr, e, ctx)
        vals = self.value(rng, ctx)
        items = [self.value(e.expr, ctx.with_env(**{name: v})) for v in vals.reshape(-1)]
        if not items:
            return np.empty(0, dtype=object)
        out = np.empty((len(items),) + shape(items[0]), dtype=object)
        for k, v in enumerate(items):
            out[k] = v
        return out

    def is_boolean_range(self, rng, ctx):
        try:
            return rng.step is None and self.value(rng.start, ctx) in (sp.true, sp.false)
        except ModelError:
            return False

    def implicit_range(self, name, body, node, ctx):
        """The range of ``for i loop`` deduced from the arrays ``i`` subscripts in ``body``
        (section 11.2.2.2): ``1:size(a, k)``, or the values of the enumeration type or of
        Boolean that declares that dimension. All such uses must give the same range."""
        found = {}
        for ref in _refs(body):
            for p, (pname, subs) in enumerate(ref.parts):
                for k, sub in enumerate(subs):
                    if not (isinstance(sub, A.Ref) and len(sub.parts) == 1 and
                            sub.parts[0] == (name, [])):
                        continue
                    head = A.Ref(ref.parts[:p] + [(pname, [])], ref.global_, line=ref.line)
                    try:
                        arr = self.value(head, ctx)
                    except ModelError:
                        raise self.unsupported(f"for-loop without range whose range would come "
                                               f"from {head.dotted}", node, ctx)
                    if not is_arr(arr) or arr.ndim <= k:
                        raise self.err(f"'{name}' subscripts dimension {k + 1} of {head.dotted}"
                                       f", which has {arr.ndim if is_arr(arr) else 0}", node,
                                       ctx)
                    kind = self.dimension_type(ref.parts[:p + 1], k, ctx)
                    found[(kind, arr.shape[k])] = head.dotted
        if not found:
            raise self.err(f"the for-loop over '{name}' has no range and '{name}' subscripts "
                           "no array to deduce it from (section 11.2.2.2)", node, ctx)
        if len(found) > 1:
            uses = ", ".join(f"{a} ({kind or 'Integer'} of size {n})"
                             for (kind, n), a in found.items())
            raise self.err(f"the range of the for-loop over '{name}' is ambiguous: it "
                           f"subscripts {uses}, whose ranges differ (section 11.2.2.2)",
                           node, ctx)
        (kind, n), = found
        line = getattr(node, "line", 0)
        if kind == "Boolean":
            return A.Ref([("Boolean", [])], line=line)
        return A.Range(A.Num(1.0, True, line=line), None, A.Num(float(n), True, line=line),
                       line=line)

    def dimension_type(self, parts, k, ctx):
        """'Boolean', the enumeration's full name, or None (Integer) for dimension ``k`` of
        the variable named by ``parts``, from its declaration."""
        inst = ctx.inst
        for pname, _ in parts[:-1]:
            inst = inst.members.get(pname) if isinstance(inst, Instance) else None
        decl = self.fl._declarations.get((id(inst), parts[-1][0]))
        if decl is None or len(decl[0].dims) <= k or not isinstance(decl[0].dims[k], A.Ref):
            return None
        d = decl[0].dims[k]
        if not isinstance(inst, Instance) or self.fl.type_dim(d, Ctx(inst, inst.cls)) is None:
            return None
        if d.dotted == "Boolean":
            return "Boolean"
        t = self.fl.resolve_type(A.Ref([(n, []) for n, _ in d.parts], d.global_, line=d.line),
                                 inst.cls, d.line)[0]
        return t if isinstance(t, str) else t.full_name

    def _v_MatrixCons(self, e, ctx):
        rows = []
        for row in e.rows:
            parts = []
            for x in row:
                v = self.value(x, ctx)
                if not is_arr(v):
                    v = np.array([[v]], dtype=object)
                elif v.ndim == 1:
                    v = v.reshape(-1, 1)
                elif v.ndim > 2:
                    raise self.err("matrix constructor of a 3-D array", e, ctx)
                parts.append(v)
            try:
                rows.append(np.concatenate(parts, axis=1))
            except ValueError:
                raise self.err("matrix constructor: row blocks differ in height", e, ctx)
        try:
            return np.concatenate(rows, axis=0)
        except ValueError:
            raise self.err("matrix constructor: rows differ in width", e, ctx)

    def _v_Subscripted(self, e, ctx):
        """``(expr)[subs]`` (section 10.5): the subscripts select from the expression's
        value; they must be known at export (the value has no storage to index at run
        time)."""
        return self.subscript(self.value(e.expr, ctx), e.subs, ctx, None)

    def _v_Tuple(self, e, ctx):
        raise self.unsupported("parenthesised list outside a multi-output assignment", e, ctx)

    def branch_guards(self, conds):
        """Condition under which each branch of an if with conditions ``conds`` is taken
        (the last one is the else branch)."""
        out, before = [], []
        for c in list(conds) + [sp.true]:
            out.append(sp.And(c, *[sp.Not(b) for b in before]) if before else c)
            before.append(c)
        return out

    def guarded(self, guard, fn, *args):
        """Evaluate ``fn(*args)`` as part of a branch taken only when ``guard`` holds: calls
        hoisted out of it run only then (an if-expression evaluates only the branch it
        takes, section 3.6.5)."""
        self.guards.append(guard)
        try:
            return fn(*args)
        finally:
            self.guards.pop()

    def current_guard(self):
        gs = [g for g in self.guards if g != sp.true]
        if self.mode == "when_eq" and self.guard is not None:
            gs = [self.guard] + gs
        return sp.And(*gs) if gs else None

    def _v_IfExpr(self, e, ctx):
        conds = [self.condition(c, ctx) for c, _ in e.branches]
        gds = self.branch_guards(conds)
        vals = [self.guarded(g, self.value, v, ctx) for g, (_, v) in zip(gds, e.branches)]
        else_ = self.guarded(gds[-1], self.value, e.else_, ctx)
        # conditions known when exporting pick a branch
        for c, v in zip(conds, vals):
            if c == sp.true:
                return v
            if c == sp.false:
                continue
            break
        else:
            return else_
        pairs = [(c, v) for c, v in zip(conds, vals) if c != sp.false]

        def pw(*xs):
            args = [(x, c) for x, (c, _) in zip(xs[:-1], pairs)] + [(xs[-1], True)]
            return sp.Piecewise(*args)
        try:
            return elementwise(pw, *[v for _, v in pairs], else_)
        except ValueError as exc:
            raise self.err(f"if-expression branches differ in size: {exc}", e, ctx)

    def condition(self, c, ctx):
        v = self.scalar(c, ctx)
        if isinstance(v, (bool,)):
            return sp.true if v else sp.false
        return v

    def _v_UnOp(self, e, ctx):
        v = self.value(e.operand, ctx)
        if e.op == "-":
            return -v
        if e.op == "not":
            return elementwise(sp.Not, v)
        raise self.unsupported(f"operator {e.op}", e, ctx)

    def _v_BinOp(self, e, ctx):
        op = e.op
        if op in ("<", "<=", ">", ">=", "==", "<>"):
            if self.is_string_expr(e.left) or self.is_string_expr(e.right) or \
                    self.string_var(e.left, ctx) or self.string_var(e.right, ctx):
                return self.string_relation(op, e, ctx)
            return self.relation(op, self.scalar(e.left, ctx), self.scalar(e.right, ctx), e, ctx)
        a = self.value(e.left, ctx)
        b = self.value(e.right, ctx)
        try:
            if op == "and":
                return elementwise(lambda x, y: sp.And(x, y), a, b)
            if op == "or":
                return elementwise(lambda x, y: sp.Or(x, y), a, b)
            if op in ("+", "-") and shape(a) != shape(b):
                if is_arr(a) and is_arr(b):
                    raise ValueError(f"sizes {shape(a)} and {shape(b)} differ")
                # 10.6.2: '+' and '-' need size(a) = size(b); only '.+' and '.-' take a
                # scalar and an array
                raise ValueError(f"'{op}' of an array and a scalar (size "
                                 f"{shape(a) or 'scalar'} {op} size {shape(b) or 'scalar'}): "
                                 f"'{op}' needs equal sizes (section 10.6.2), use '.{op}' "
                                 "elementwise")
            if op in ("+", ".+"):
                return elementwise(lambda x, y: x + y, a, b)
            if op in ("-", ".-"):
                return elementwise(lambda x, y: x - y, a, b)
            if op == ".*":
                return elementwise(lambda x, y: x * y, a, b)
            if op == "./":
                return elementwise(lambda x, y: x / y, a, b)
            if op == ".^":
                return elementwise(lambda x, y: x ** y, a, b)
            if op == "*":
                if not is_arr(a) or not is_arr(b):
                    return a * b
                if a.ndim > 2 or b.ndim > 2:
                    raise ValueError("product of arrays with more than 2 dimensions")
                if a.shape[-1] != b.shape[0]:
                    raise ValueError(f"matrix product of sizes {a.shape} and {b.shape}")
                r = np.dot(a, b)
                return r if is_arr(r) and r.ndim else sp.sympify(r if not is_arr(r) else r.item())
            if op == "/":
                if is_arr(b):
                    raise ValueError("division by an array")
                return elementwise(lambda x: x / b, a) if is_arr(a) else a / b
            if op == "^":
                if is_arr(a) and not is_arr(b):
                    return self.matrix_power(a, b, e, ctx)
                if is_arr(a) or is_arr(b):
                    raise ValueError("'^' of an array needs a square matrix and an Integer "
                                     "exponent (section 10.6.8); use '.^' elementwise")
                if a == 0 and b == 0:
                    return sp.Integer(1)
                return a ** b
        except ValueError as exc:
            raise self.err(str(exc), e, ctx)
        raise self.unsupported(f"operator {op}", e, ctx)

    # ------------------------------------------------------------ strings
    @staticmethod
    def is_string_expr(e):
        return isinstance(e, A.Str) or (isinstance(e, A.Call) and e.func.dotted == "String") \
            or (isinstance(e, A.BinOp) and e.op == "+" and (
                Evaluator.is_string_expr(e.left) or Evaluator.is_string_expr(e.right)))

    def string_relation(self, op, e, ctx):
        """A relation between Strings (section 3.5): both sides known at export are
        compared there; ``String(v) == "text"`` with v an enumeration, Integer or Boolean
        variable is the comparison of v with the value whose text that is (String() of
        these types is one-to-one, sections 3.7.1.2 and 4.9.5.2). Other String values are
        not carried into the C code."""
        a, b = self.const_string(e.left, ctx), self.const_string(e.right, ctx)
        if a is not None and b is not None:
            res = {"==": a == b, "<>": a != b, "<": a < b, "<=": a <= b, ">": a > b,
                   ">=": a >= b}[op]
            return sp.true if res else sp.false
        call, text = (e.left, b) if b is not None else (e.right, a)
        if text is None or op not in ("==", "<>") or not isinstance(call, A.Call) or \
                len(call.args) != 1 or call.kwargs:
            raise self.unsupported("relation on a String that changes during simulation", e,
                                   ctx)
        x = call.args[0]
        enum = self.enum_class_of(x, ctx)
        val = self.scalar(x, ctx)
        if enum is not None:
            names = [n for n, _ in enum.enum_literals]
            target = sp.Integer(names.index(text) + 1) if text in names else None
        elif self.integer_valued(val, ctx):
            target = sp.Integer(int(text)) if re.fullmatch(r"-?[1-9][0-9]*|0", text) else None
        elif val in (sp.true, sp.false) or isinstance(val, (sp.core.relational.Relational,
                                                            sp.And, sp.Or, sp.Not)) or (
                val in self.fm.sym_info and self.fm.sym_info[val][0].type == "Boolean"):
            target = {"true": sp.true, "false": sp.false}.get(text)
        else:
            raise self.unsupported("String() of a Real that changes during simulation, "
                                   "compared", e, ctx)
        if target is None:
            return sp.false if op == "==" else sp.true
        if target in (sp.true, sp.false):
            eq = val if target == sp.true else sp.Not(val)
            return eq if op == "==" else sp.Not(eq)
        return self.relation(op, val, target, e, ctx)

    def string_var(self, x, ctx):
        """The StringVar the reference ``x`` names, else None."""
        if not isinstance(x, A.Ref) or ctx is None or any(s for _, s in x.parts):
            return None
        obj = ctx.inst
        for name, _ in x.parts:
            obj = obj.members.get(name) if isinstance(obj, Instance) else None
        return obj if isinstance(obj, StringVar) else None

    def string_equation(self, eq, ctx, in_when=False):
        """``s = expr`` of a String variable s: recorded as its definition (True), else
        False."""
        sv = self.string_var(eq.lhs, ctx) if isinstance(eq, A.EqSimple) else None
        if sv is None:
            return False
        if in_when:
            sv.changing = True
        else:
            sv.defs.append((eq.rhs, ctx, eq.line))
        return True

    def string_value(self, sv, node, ctx):
        """The text of a String variable, known at export."""
        if sv.changing:
            raise self.unsupported(f"String variable {sv.name} that changes during simulation "
                                   "(assigned in a when-clause)", node, ctx)
        srcs = ([sv.binding] if sv.binding is not None else []) + \
            [(rhs, c) for rhs, c, _ in sv.defs]
        if not srcs:
            return "" if sv.variability == "parameter" else None
        text = self.const_string(*srcs[0])
        if text is None:
            raise self.unsupported(f"String variable {sv.name} whose value is not known when "
                                   "the model is exported", node, ctx)
        return text

    def enum_class_of(self, x, ctx):
        """The enumeration type of the expression ``x`` when it is a literal or a variable of
        one, else None."""
        if not isinstance(x, A.Ref):
            return None
        obj = ctx.inst
        for name, _ in x.parts:
            obj = obj.members.get(name) if isinstance(obj, Instance) else None
        if isinstance(obj, FlatVar):
            return obj.enum
        if obj is None and len(x.parts) > 1 and ctx.cls is not None:
            try:
                t = self.lib.lookup(A.Ref([(n, []) for n, _ in x.parts[:-1]], x.global_,
                                          line=x.line), ctx.cls, x.line, ctx.cls.file)
            except ModelError:
                return None
            if getattr(t, "enum_literals", None) is not None:
                return t
        return None

    def const_string(self, e, ctx):
        """The text of a String expression known at export (literals, +, String() of a
        constant), else None."""
        if isinstance(e, A.Str):
            return e.value
        sv = self.string_var(e, ctx)
        if sv is not None:
            return self.string_value(sv, e, ctx)
        if isinstance(e, A.BinOp) and e.op == "+":
            a, b = self.const_string(e.left, ctx), self.const_string(e.right, ctx)
            return a + b if a is not None and b is not None else None
        if not (isinstance(e, A.Call) and e.func.dotted == "String" and e.args):
            return None
        x = e.args[0]
        enum = self.enum_class_of(x, ctx)
        try:
            val = sp.sympify(self.scalar(x, ctx))
        except ModelError:
            return None
        if val.free_symbols or val.atoms(sp.Indexed):
            if not self.fl.evaluable(val):
                return None
            val = sp.sympify(self.fl.substitute_params(val, ctx.cls.file if ctx.cls else "",
                                                       e.line))
        kw = {}
        for k, v in e.kwargs.items():
            kv = self.const_string(v, ctx) if isinstance(v, A.Str) else self.scalar(v, ctx)
            kw[k] = kv if isinstance(kv, str) else bool(kv == sp.true) if kv in (
                sp.true, sp.false) else self.const_number(kv, e, ctx)
        if enum is not None:
            text = enum.enum_literals[int(val) - 1][0]
        elif val in (sp.true, sp.false):
            text = "true" if val == sp.true else "false"
        elif val.is_Integer and self.integer_valued(val, ctx):
            if "significantDigits" in kw:
                raise self.err("String() of an Integer with significantDigits (section "
                               "3.7.1: only allowed for a Real)", e, ctx)
            text = ("%" + str(kw["format"])) % int(val) if "format" in kw else str(int(val))
        elif val.is_number:
            if "format" in kw:
                text = ("%" + str(kw["format"])) % float(val)
            else:
                text = "%.*g" % (int(kw.get("significantDigits", 6)), float(val))
        else:
            return None
        n = int(kw.get("minimumLength", 0))
        return text.ljust(n) if kw.get("leftJustified", True) else text.rjust(n)

    def matrix_power(self, a, k, node, ctx):
        """A^k of a square matrix for an Integer k >= 0 known at export (section 10.6.8)."""
        if a.ndim != 2 or a.shape[0] != a.shape[1]:
            raise self.err(f"'^' of a non-square array of size {a.shape} (section 10.6.8)",
                           node, ctx)
        k = sp.sympify(k)
        if not k.is_Integer:
            try:
                kv = self.const_number(k, node, ctx)
            except ModelError:
                raise self.unsupported("matrix power with an exponent known only at run "
                                       "time", node, ctx)
            if kv != int(kv):
                raise self.err("the exponent of a matrix power must be an Integer "
                               "(section 10.6.8)", node, ctx)
            k = int(kv)
        k = int(k)
        if k < 0:
            raise self.err("the exponent of a matrix power must be >= 0 (section 10.6.8)",
                           node, ctx)
        n = a.shape[0]
        out = np.full((n, n), sp.Integer(0), dtype=object)
        for i in range(n):
            out[i, i] = sp.Integer(1)
        for _ in range(k):
            out = np.dot(out, a)
        return out

    def relation(self, op, a, b, node, ctx):
        if is_arr(a) or is_arr(b):
            raise self.err("relation between arrays", node, ctx)
        if op in ("==", "<>"):
            r = sp.Eq(a, b) if op == "==" else sp.Ne(a, b)
            return r
        fn = {"<": sp.Lt, "<=": sp.Le, ">": sp.Gt, ">=": sp.Ge}[op]
        direct = fn(a, b)
        if direct in (sp.true, sp.false) or self.quiet:
            return direct
        # loop variables and run-time subscripts exist only inside the algorithm's C code
        iter_syms = {s for s in direct.free_symbols if s.name.startswith(("i_", "_sub"))}
        iter_syms |= {i for i in direct.atoms(sp.Indexed) if not i.indices[0].is_number}
        if self.no_event or self.mode in ("func", "when", "when_eq") or iter_syms:
            return direct
        # parameters only: no event needed
        moving = [s for s in direct.free_symbols
                  if not (s in self.fm.sym_info and
                          self.fm.sym_info[s][0].variability in ("parameter", "constant"))]
        if not moving:
            return direct
        return self.fm.relation(op, sp.sympify(a), sp.sympify(b))

    # ------------------------------------------------------------ references
    def _v_Ref(self, e, ctx):
        return self.reference(e, ctx, pre=False)

    def reference(self, e, ctx, pre=False, lvalue=False):
        name0, subs0 = e.parts[0]
        if len(e.parts) == 1 and name0 in ctx.env:
            val = ctx.env[name0]
            if isinstance(val, LocalVar):
                if pre:
                    raise self.err("pre() of a function variable", e, ctx)
                return self.subscript(val.elements, subs0, ctx, val.storage) if subs0 \
                    else val.elements if val.dims else val.elements.item()
            if subs0:
                if not is_arr(val):
                    raise self.err(f"subscript of scalar '{name0}'", e, ctx)
                return self.subscript(val, subs0, ctx, None)
            return val
        if name0 == "time" and len(e.parts) == 1 and not subs0:
            if lvalue:
                raise self.err("cannot assign to time", e, ctx)
            return TIME
        obj = ctx.inst
        k = 0
        if isinstance(obj, Instance) and name0 in obj.members:
            for k, (name, subs) in enumerate(e.parts):
                if not isinstance(obj, Instance) or name not in obj.members:
                    raise self.err(f"unknown name '{e.dotted}' ('{name}' is not an element of "
                                   f"{obj.path or 'the model'})", e, ctx)
                obj = obj.members[name]
                if isinstance(obj, FlatVar):
                    if k != len(e.parts) - 1:
                        raise self.unsupported(f"attribute access {e.dotted}", e, ctx)
                    return self.var_value(obj, subs, ctx, pre, e)
                if subs:
                    raise self.unsupported("subscripted component", e, ctx)
            if isinstance(obj, Instance) and obj.cls is not None and obj.cls.kind == "record":
                raise self.unsupported(f"the record {e.dotted} used as a value (outside a "
                                       "record binding or record equation)", e, ctx)
            raise self.err(f"'{e.dotted}' is a component, not a variable", e, ctx)
        val = self.type_value(e, ctx)
        if val is not None:
            return val
        # lexical lookup: constants in enclosing classes/packages
        val = self.lexical_constant(e, ctx)
        if val is not None:
            return val
        self._not_a_value(e, ctx)
        close = ""
        if isinstance(ctx.inst, Instance):
            import difflib
            close = ", ".join(difflib.get_close_matches(name0, list(ctx.inst.members), n=3))
        raise self.err(f"unknown name '{e.dotted}'" + (f" (did you mean {close}?)" if close
                                                       else ""), e, ctx)

    def type_value(self, e, ctx):
        """An enumeration literal ``E.a`` (its ordinal, section 4.9.5), or an enumeration
        type ``E`` or ``Boolean`` used as a range or a dimension, the vector of its values
        in order (sections 11.2.2.1, 10.1); None for other names."""
        if any(subs for _, subs in e.parts) or ctx is None or ctx.cls is None:
            return None
        names = [n for n, _ in e.parts]
        if names == ["Boolean"] and not e.global_:
            return np.array([sp.false, sp.true], dtype=object)
        for cut in (len(names), len(names) - 1):
            if cut == 0:
                continue
            try:
                t = self.lib.lookup(A.Ref([(n, []) for n in names[:cut]], e.global_,
                                          line=e.line), ctx.cls, e.line, ctx.cls.file)
            except ModelError:
                continue
            if cut == len(names) and not isinstance(t, str) and t.short_base is not None:
                t = self.fl.resolve_type(A.Ref([(n, []) for n in names], e.global_,
                                               line=e.line), ctx.cls, e.line)[0]
                if t == "Boolean":      # type B = Boolean used as a range
                    return np.array([sp.false, sp.true], dtype=object)
            lits = getattr(t, "enum_literals", None)
            if lits is None:
                return None
            order = [n for n, _ in lits]
            if cut == len(names):
                return np.array([sp.Integer(k + 1) for k in range(len(order))], dtype=object)
            if names[-1] in order:
                return sp.Integer(order.index(names[-1]) + 1)
            raise self.err(f"'{names[-1]}' is not a literal of the enumeration "
                           f"{t.full_name}", e, ctx)
        return None

    def _not_a_value(self, e, ctx):
        """A name that is a class, not a variable: a type used as a range (``for b in
        Boolean``) or a function passed as an argument are valid Modelica not translated
        here; another class is an error."""
        if any(subs for _, subs in e.parts) or ctx is None or ctx.cls is None:
            return
        try:
            found = self.lib.lookup(A.Ref([(n, []) for n, _ in e.parts], e.global_,
                                          line=e.line), ctx.cls, e.line, ctx.cls.file)
        except ModelError:
            return
        if isinstance(found, str) or found.kind == "type":
            raise self.unsupported(f"the type {e.dotted} used as a value (a range or an "
                                   "array dimension over a type)", e, ctx,
                                   "use an Integer range or size")
        if found.kind == "function":
            raise self.unsupported(f"the function {e.dotted} used as a value (a functional "
                                   "argument)", e, ctx)
        raise self.err(f"'{e.dotted}' is a class ({found.kind}), not a variable", e, ctx)

    def lexical_constant(self, e, ctx):
        """A constant found by lexical lookup (section 5.3): ``c`` declared (or inherited)
        in an enclosing class, or ``P.Q.c`` in a class ``P`` found in one. Only constants
        may be referred to this way (5.3.1); ``.P.c`` is looked up from the top (5.3.3)."""
        scope = self.lib.root if e.global_ else ctx.cls
        name0 = e.parts[0][0]
        while scope is not None:
            comp, owner = self._class_component(scope, name0, e, ctx)
            if comp is not None:
                if len(e.parts) > 1:
                    return None
                if "constant" not in comp.prefixes:
                    if scope is ctx.cls:
                        return None
                    raise self.err(f"'{name0}' is found in the enclosing class "
                                   f"{scope.full_name or '<top>'} but is not a constant: only "
                                   "constants may be used from an enclosing class (section "
                                   "5.3.1)", e, ctx)
                return self.package_constant(comp, owner, e, ctx)
            cls = self.lib.member_class(scope, name0) if scope.kind != "<file>" else \
                scope.classes.get(name0)
            if cls is None and scope.kind != "<file>":
                imp = self.lib.imported(scope, name0, ctx.cls.file)     # section 13.2
                if isinstance(imp, tuple):
                    if len(e.parts) > 1:
                        return None
                    if "constant" not in imp[0].prefixes:
                        raise self.err(f"'{name0}' is imported from {imp[1].full_name} but is "
                                       "not a constant (section 5.3.1)", e, ctx)
                    return self.package_constant(imp[0], imp[1], e, ctx)
                cls = imp
            if cls is not None and len(e.parts) > 1:
                c = cls
                for part, _ in e.parts[1:-1]:
                    c = self.lib.member_class(self._short_base(c, e, ctx), part)
                    if c is None:
                        return None
                last = e.parts[-1][0]
                comp, owner = self._class_component(c, last, e, ctx)
                if comp is not None:
                    if "constant" not in comp.prefixes:
                        raise self.err(f"'{e.dotted}' is not a constant: only constants of a "
                                       "class can be used through its name (section 5.3.2)",
                                       e, ctx)
                    return self.package_constant(comp, owner, e, ctx)
                return None
            if cls is not None:
                return None
            scope = scope.parent
        return None

    def _short_base(self, c, e, ctx):
        """The class a short class definition ``package P2 = P`` stands for."""
        for _ in range(50):
            if c.short_base is None:
                return c
            if c.short_mod is not None and c.short_mod.args:
                raise self.unsupported(f"'{e.dotted}' through the modified short class "
                                       f"{c.full_name}", e, ctx)
            base = self.lib.lookup(c.short_base, c.parent, c.line, c.file)
            if isinstance(base, str):
                return c
            c = base
        raise self.err("cyclic short class definition", e, ctx)

    def _class_component(self, cls, name, e, ctx, _seen=None):
        """(component, class declaring it) for ``name`` declared in ``cls`` or inherited
        by it, else (None, None)."""
        cls = self._short_base(cls, e, ctx) if cls.kind != "<file>" else cls
        for comp in cls.components:
            if comp.name == name:
                return comp, cls
        _seen = _seen if _seen is not None else set()
        if id(cls) in _seen:
            return None, None
        _seen.add(id(cls))
        for ext in cls.extends:
            try:
                base = self.lib.lookup(ext.name, cls, ext.line, cls.file, extends_of=cls)
            except ModelError:
                continue
            if isinstance(base, str):
                continue
            comp, owner = self._class_component(base, name, e, ctx, _seen)
            if comp is not None:
                if ext.mod is not None and ext.mod.args:
                    raise self.unsupported(f"'{e.dotted}' inherited through the modified "
                                           f"extends {ext.name.dotted}(...) of "
                                           f"{cls.full_name}", e, ctx)
                return comp, owner
        return None, None

    def package_constant(self, comp, cls, e, ctx):
        if comp.mod is None or comp.mod.value is None:
            raise self.err(f"constant {comp.name} has no value", e, ctx)
        if e.parts[-1][1]:
            raise self.unsupported("subscripted package constant", e, ctx)
        return self.value(comp.mod.value, Ctx(None, cls))

    def var_value(self, v: FlatVar, subs, ctx, pre, node):
        if self.mode == "func":
            raise self.err(f"function body refers to the model variable {v.name}", node, ctx)
        arr = v.symbols
        if pre:
            arr = elementwise(self.fm.pre, arr) if v.dims else self.fm.pre(arr.item())
            storage = Storage(PRE_BASE, v.vr, v.dims)
        else:
            storage = Storage(R_BASE, v.vr, v.dims)
        if subs:
            out = self.subscript(arr if v.dims else np.array(arr), subs, ctx, storage, v)
        else:
            out = arr if v.dims else (arr.item() if is_arr(arr) else arr)
        self.track_read(out)
        return out

    def track_read(self, val):
        if self.reads is None:
            return
        for x in (val.reshape(-1) if is_arr(val) else [val]):
            x = sp.sympify(x)
            for s in x.free_symbols:
                if s in self.fm.sym_info:
                    self.reads.add(s)
            for ind in x.atoms(sp.Indexed):
                self.reads.add(("indexed", str(ind.base.label)))

    def subscript(self, arr, subs, ctx, storage, var=None):
        if not is_arr(arr) or arr.ndim == 0:
            raise self.err("subscript of a scalar", subs[0], ctx)
        if len(subs) > arr.ndim:
            raise self.err(f"{len(subs)} subscripts for an array with {arr.ndim} dimensions",
                           subs[0], ctx)
        idx, runtime = [], False
        for k, s in enumerate(subs):
            if isinstance(s, A.Colon):
                idx.append(list(range(arr.shape[k])))
                continue
            val = self.value(s, ctx.with_env(__end__=arr.shape[k]))
            # a dimension declared by Boolean is indexed false, true (section 10.5)
            val = elementwise(lambda x: sp.Integer(2) if x == sp.true else sp.Integer(1)
                              if x == sp.false else x, val)
            if is_arr(val):
                ints = []
                for x in val.reshape(-1):
                    x = self._structural_index(x, s, ctx)
                    if not (sp.sympify(x).is_Integer):
                        raise self.unsupported("slice with bounds known only at run time", s, ctx)
                    if not 0 <= int(x) - 1 < arr.shape[k]:
                        raise self.err(f"subscript {int(x)} out of range 1..{arr.shape[k]}",
                                       s, ctx)
                    ints.append(int(x) - 1)
                idx.append(ints)
                continue
            val = self._structural_index(val, s, ctx)
            if sp.sympify(val).is_Integer:
                i = int(val) - 1
                if not 0 <= i < arr.shape[k]:
                    raise self.err(f"subscript {i + 1} out of range 1..{arr.shape[k]}", s, ctx)
                idx.append(i)
            elif sp.sympify(val).is_number:
                raise self.err(f"subscript {val} is not an integer", s, ctx)
            else:
                if self.mode == "eq":
                    raise self.unsupported(f"subscript '{val}' that changes during simulation, "
                                           "in an equation", s, ctx,
                                           "use an algorithm section, or a parameter")
                idx.append(("rt", val))
                runtime = True
        while len(idx) < arr.ndim:
            idx.append(list(range(arr.shape[len(idx)])))
        if not runtime:
            sel = arr[np.ix_(*[i if isinstance(i, list) else [i] for i in idx])]
            keep = tuple(k for k, i in enumerate(idx) if isinstance(i, list))
            out = sel.reshape([sel.shape[k] for k in keep]) if keep else sel.reshape(())
            return out if keep else out.item()
        if storage is None:
            raise self.unsupported("run-time subscript of an array expression", subs[0], ctx)
        strides = [int(np.prod(storage.dims[k + 1:])) for k in range(len(storage.dims))]
        # a subscript known only at run time is checked where it is evaluated
        for k, i in enumerate(idx):
            if isinstance(i, tuple):
                self.track_read(i[1])
                what = var.name if var is not None else \
                    str(storage.base.label).removeprefix("L_")
                idx[k] = ("rt", self._checked_index(i[1], arr.shape[k], subs[k], ctx, what))
        axes = [i if isinstance(i, list) else [i] for i in idx]
        out_shape = [len(i) for i in idx if isinstance(i, list)]
        elems = []
        for combo in itertools.product(*axes):
            off = sp.Integer(storage.offset)
            for k, c in enumerate(combo):
                if isinstance(c, tuple):
                    off += (c[1] - 1) * strides[k]
                else:
                    off += c * strides[k]
            elems.append(sp.Indexed(storage.base, off))
        out = np.empty(len(elems), dtype=object)
        for k, x in enumerate(elems):
            out[k] = x
        if self.reads is not None and var is not None:
            for s in var.symbols.reshape(-1):
                self.reads.add(s)
        return out.reshape(out_shape) if out_shape else out[0]

    def _checked_index(self, val, n, node, ctx, what):
        """The run-time subscript ``val`` (1-based) of a dimension of size ``n`` in C code: a
        GNU C statement expression that fails the function or the model evaluation with
        file:line when the value is outside 1..n (10.5; reading past the array would
        silently give another variable's value)."""
        if self.mode not in ("func", "alg", "when") or self.body is None:
            return val
        where = f"{ctx.cls.file if ctx and ctx.cls else self.fm.file}:{getattr(node, 'line', 0)}"
        where = where.replace("\\", "/").replace('"', "'")
        msg = f"subscript of {what} out of range 1..{n} ({where})"
        self.tmp_counter += 1
        sym = sp.Symbol(f"_sub{self.tmp_counter}", integer=True)
        self.fm.runtime_values[sym] = S.CheckedIndex(val, n, msg, self.tmp_counter)
        return sym

    def _structural_index(self, val, node, ctx):
        """A subscript made only of parameters and constants is evaluated at export (the
        parameters become structural), so the element is known and range-checked."""
        x = sp.sympify(val)
        syms = x.free_symbols
        if not syms or x.atoms(sp.Indexed) or any(
                s not in self.fm.sym_info or
                self.fm.sym_info[s][0].variability not in ("parameter", "constant")
                for s in syms):
            return val
        v = self.const_number(x, node, ctx)
        if v != int(v):
            raise self.err(f"subscript {x} = {v} is not an integer", node, ctx)
        return sp.Integer(int(v))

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
        for s in x.free_symbols:
            if s in self.fm.sym_info:
                v, _ = self.fm.sym_info[s]
                if v.variability in ("parameter", "constant", "discrete") or v.type != "Real":
                    continue
                out += sp.diff(x, s) * self.fm.der(s)
        return out

    # -------------------------------------------------------- user functions
    def function_def(self, fcls, arg_shapes, node, ctx, args=None):
        """The FunctionDef of ``fcls`` for arguments of these shapes (and, for the scalar
        inputs that size its results or locals, these values: one C function per value)."""
        fcls = self.fl.function_class(fcls)
        ins, outs, locs = [], [], []
        fctx = Ctx(None, fcls, {})
        if getattr(fcls, "external", False):
            if fcls.external_call is None:
                raise self.unsupported("external function", node, ctx)
            self.fl.check_external(fcls)
        # resolve inheritance of functions (rare): only direct components
        if fcls.extends:
            raise self.unsupported("function with extends", node, ctx)
        for comp in fcls.components:
            base, _, tpref, tdims = self.fl.resolve_type(comp.type_name, fcls, comp.line)
            if not isinstance(base, str) or base not in ("Real", "Integer", "Boolean"):
                raise self.unsupported(f"function variable of type {comp.type_name.dotted}",
                                       comp, fctx)
            prefixes = comp.prefixes | tpref
            role = "in" if "input" in prefixes else "out" if "output" in prefixes else "local"
            dims_ast = comp.dims + tdims        # C[n] x[m] is x[m, n] (section 10.1)
            entry = [comp.name, dims_ast, comp]
            (ins if role == "in" else outs if role == "out" else locs).append(entry)
        if len(arg_shapes) > len(ins):
            raise self.err(f"too many arguments for {fcls.full_name}", node, ctx)
        # scalar inputs named in the sizes of outputs or locals: their values must be known
        # at export (parameters then become structural), and they specialise the function
        in_sizes = set()
        for group in (ins, outs, locs):
            for _, dims_ast, _ in group:
                for d in dims_ast:
                    in_sizes |= {r.parts[0][0] for r in _refs(d)}
        size_vals = {}
        for k, (name, _, comp) in enumerate(ins):
            if name not in in_sizes or k >= len(arg_shapes) or arg_shapes[k] != ():
                continue
            a = args[k] if args is not None else None
            try:
                val = self.const_number(a, node, ctx)
            except (ModelError, TypeError, ValueError):
                raise self.unsupported(
                    f"array size in function {fcls.full_name} given by the argument '{name}'"
                    f" = {a}, which is not known when the model is exported", node, ctx,
                    "pass a constant or a parameter")
            if val != int(val):
                raise self.err(f"argument '{name}' of {fcls.full_name} sizes an array but is "
                               f"{val}, not an integer", node, ctx)
            size_vals[name] = int(val)
        key = (fcls.full_name, tuple(arg_shapes)) + \
            ((tuple(sorted(size_vals.items())),) if size_vals else ())
        if key in self.fm.functions:
            return self.fm.functions[key]
        # a call met while compiling a function: recursion
        stack = self.__dict__.setdefault("_fstack", [])
        for k, (skey, sfd) in enumerate(stack):
            if skey == key:
                if k != len(stack) - 1:
                    cycle = " -> ".join(n for (n, *_), _ in stack[k:]) + f" -> {fcls.full_name}"
                    raise self.unsupported(f"mutually recursive functions ({cycle})", node, ctx,
                                           "a function may call itself, not a function "
                                           "that calls it back")
                return sfd
            if skey[0] == fcls.full_name:
                raise self.unsupported(f"recursive call of {fcls.full_name} with argument "
                                       "sizes or size arguments other than its caller's",
                                       node, ctx)
        env = {}
        c_name = "f_" + fcls.full_name.replace(".", "_") + \
            f"_{len(self.fm.functions) + len(stack)}"
        while any(f.c_name == c_name for f in self.fm.functions.values()):
            c_name += "x"
        fd = FunctionDef(fcls, fcls.full_name, c_name, [], [], [])
        # sizes: input sizes come from the call; others may use size(input, k) and the
        # values of scalar size inputs
        for k, (name, dims_ast, comp) in enumerate(ins):
            dims = arg_shapes[k] if k < len(arg_shapes) else ()
            env[name] = sp.Integer(size_vals[name]) if name in size_vals \
                else self._local(name, dims)
            fd.inputs.append((name, dims))
        old = self.mode
        self.mode = "func"
        try:
            for k, (name, dims_ast, comp) in enumerate(ins):
                dims = arg_shapes[k] if k < len(arg_shapes) else ()
                if len(dims_ast) != len(dims):
                    raise self.err(f"argument '{name}' of {fcls.full_name} has "
                                   f"{len(dims)} dimensions, the function declares "
                                   f"{len(dims_ast)}", node, ctx)
                for j, d in enumerate(dims_ast):
                    if isinstance(d, A.Colon):
                        continue
                    want = int(self.const_number(self.scalar(d, Ctx(None, fcls, env)),
                                                 comp, fctx))
                    if want != dims[j]:
                        raise self.err(f"argument '{name}' of {fcls.full_name} has size "
                                       f"{dims[j]} in dimension {j + 1}, the function "
                                       f"declares {want}", node, ctx)
            for group, lst in ((outs, fd.outputs), (locs, fd.locals)):
                for name, dims_ast, comp in group:
                    dims = []
                    for d in dims_ast:
                        if isinstance(d, A.Colon):
                            raise self.unsupported("function variable of flexible size "
                                                   f"'{name}[:]'", comp, fctx)
                        n = self.const_number(self.scalar(d, Ctx(None, fcls, env)), comp,
                                              fctx)
                        if n != int(n) or n < 0:
                            raise self.err(f"size {n} of '{name}' is not a non-negative "
                                           "integer", comp, fctx)
                        dims.append(int(n))
                    dims = tuple(dims)
                    env[name] = self._local(name, dims)
                    lst.append((name, dims))
        finally:
            self.mode = old
        fd.env = env
        # inline single-assignment functions (keeps der() and solving symbolic), unless
        # recursive
        if (len(fcls.algorithms) == 1 and len(fcls.algorithms[0]) == 1 and len(outs) == 1
                and not locs and isinstance(fcls.algorithms[0][0], A.Assign)
                and isinstance(fcls.algorithms[0][0].target, A.Ref)
                and fcls.algorithms[0][0].target.simple
                and fcls.algorithms[0][0].target.dotted == outs[0][0]
                and (outs[0][2].mod is None or outs[0][2].mod.value is None)
                and not self._recursive(fcls)):
            fd.inline_expr = fcls.algorithms[0][0].value
        elif (not fcls.algorithms and len(outs) == 1 and not locs and outs[0][2].mod is not None
              and outs[0][2].mod.value is not None and not self._recursive(fcls)):
            fd.inline_expr = outs[0][2].mod.value      # output y = e, no algorithm
        else:
            stack.append((key, fd))
            try:
                self.compile_function(fd, fcls, ins, outs, locs, env)
            finally:
                stack.pop()
        self.fm.functions[key] = fd
        return fd

    def _recursive(self, fcls):
        """Does ``fcls`` call itself, directly or through other functions?"""
        seen = set()

        def calls(c):
            nodes = list(c.algorithms) + [comp.mod for comp in c.components if comp.mod]
            for call in _calls(nodes):
                try:
                    g = self.lib.lookup(call.func, c, call.line, c.file, call=True)
                except ModelError:
                    continue
                if isinstance(g, A.ClassDef) and g.kind == "function":
                    yield g

        todo = list(calls(fcls))
        while todo:
            g = todo.pop()
            if g is fcls:
                return True
            if id(g) not in seen:
                seen.add(id(g))
                todo.extend(calls(g))
        return False

    def _local(self, name, dims):
        base = sp.IndexedBase(f"L_{name}")
        n = int(np.prod(dims)) if dims else 1
        elems = np.empty(dims or (), dtype=object)
        if dims:
            flat = elems.reshape(-1)
            for k in range(n):
                flat[k] = sp.Indexed(base, k)
        else:
            elems = np.array(sp.Indexed(base, 0), dtype=object)
        return LocalVar(name, dims, elems, Storage(base, 0, dims))

    def compile_function(self, fd, fcls, ins, outs, locs, env):
        saved_depth, self.loop_depth = self.loop_depth, 0
        try:
            return self._compile_function(fd, fcls, ins, outs, locs, env)
        finally:
            self.loop_depth = saved_depth

    def _compile_function(self, fd, fcls, ins, outs, locs, env):
        saved = (self.mode, self.body, self.reads, self.writes, self.no_event,
                 self.static_locals)
        self.mode, self.body, self.reads, self.writes = "func", [], None, None
        self.static_locals = {}
        ctx = Ctx(None, fcls, dict(env))
        try:
            # 12.4.4: bindings of outputs and locals run first, each after the bindings of
            # the variables it uses
            bound = {name: comp for name, _, comp in outs + locs
                     if comp.mod is not None and comp.mod.value is not None}
            pending = dict(bound)
            while pending:
                ready = [n for n, comp in pending.items()
                         if not {r.parts[0][0] for r in _refs(comp.mod.value)} & set(pending)]
                if not ready:
                    raise self.err("the bindings of " + ", ".join(pending) + " in "
                                   f"{fcls.full_name} depend on each other",
                                   next(iter(pending.values())), ctx)
                assigned = _assigned_names(fcls.algorithms)
                for name in ready:
                    comp = pending.pop(name)
                    val = self.value(comp.mod.value, ctx)
                    self.assign_values(env[name].elements, val, comp, ctx)
                    # a scalar local bound to a value known here (e.g. size(a, 1) of an
                    # input, 12.4.5) and never assigned: a size expression may use it
                    if name not in assigned and not is_arr(val) and \
                            not sp.sympify(val).free_symbols and \
                            isinstance(env[name].elements, np.ndarray) and \
                            env[name].elements.ndim == 0:
                        self.static_locals[env[name].elements.item()] = sp.sympify(val)
            if fcls.external_call is not None:      # external "C" (12.9)
                self.body.append(self.fl.external_call(fcls, ins, outs))
                fd.body = self.body
                return
            if len(fcls.algorithms) > 1:
                raise self.unsupported("function with several algorithm sections", fcls, ctx)
            inputs = {name for name, _, _ in ins}
            for st in _walk(fcls.algorithms):
                targets = [] if not isinstance(st, A.Assign) else \
                    st.target.elements if isinstance(st.target, A.Tuple) else [st.target]
                for t in targets:
                    if isinstance(t, A.Ref) and t.parts[0][0] in inputs:
                        raise self.err(f"assignment to the input '{t.parts[0][0]}' of "
                                       f"{fcls.full_name} (inputs are read-only, 12.2)", st,
                                       ctx)
            for st in (fcls.algorithms[0] if fcls.algorithms else []):
                self.statement(st, ctx)
            fd.body = self.body
        finally:
            (self.mode, self.body, self.reads, self.writes,
             self.no_event, self.static_locals) = saved

    def call_function(self, fcls, e, ctx, first_only=False):
        """Evaluate a call; returns the list of output values (only the first when
        ``first_only``: a call inside an expression)."""
        # 12.4.1: slots for the inputs in declaration order, filled by the positional, then
        # the named arguments, then the default values (which may use other inputs)
        fcls = self.fl.function_class(fcls)
        inputs = [c for c in fcls.components
                  if "input" in (c.prefixes | self.fl.resolve_type(c.type_name, fcls,
                                                                    c.line)[2])]
        names = [c.name for c in inputs]
        if len(e.args) > len(inputs):
            raise self.err(f"{len(e.args)} arguments for {fcls.full_name}, which has "
                           f"{len(inputs)} inputs", e, ctx)
        slots = [None] * len(inputs)
        for k, a in enumerate(e.args):
            slots[k] = self.value(a, ctx)
        for kname, kexpr in e.kwargs.items():
            if kname not in names:
                raise self.err(f"function {fcls.full_name} has no input '{kname}'", e, ctx)
            pos = names.index(kname)
            if slots[pos] is not None:
                raise self.err(f"argument '{kname}' of {fcls.full_name} is given twice", e, ctx)
            slots[pos] = self.value(kexpr, ctx)
        missing = [k for k, a in enumerate(slots) if a is None]
        while missing:
            progress = False
            for k in list(missing):
                c = inputs[k]
                if c.mod is None or c.mod.value is None:
                    raise self.err(f"missing argument '{c.name}' for {fcls.full_name}", e, ctx)
                deps = {r.parts[0][0] for r in _refs(c.mod.value)} & set(names)
                if any(slots[names.index(d)] is None for d in deps):
                    continue
                env = {n: a for n, a in zip(names, slots) if a is not None}
                slots[k] = self.value(c.mod.value, Ctx(None, fcls, env))
                missing.remove(k)
                progress = True
            if not progress:
                raise self.err(f"the default values of {', '.join(names[k] for k in missing)} "
                               f"in {fcls.full_name} depend on each other", e, ctx)
        args = slots
        declared = []
        for c in inputs:
            _, _, _, tdims = self.fl.resolve_type(c.type_name, fcls, c.line)
            declared.append(len(tdims + c.dims))
        # 12.4.6: an argument with more dimensions than its input is a foreach argument;
        # the function is applied to its elements (leading dimensions)
        lead = [shape(a)[:len(shape(a)) - nd] for a, nd in zip(args, declared)
                if len(shape(a)) > nd]
        if lead:
            if any(s != lead[0] for s in lead):
                raise self.err(f"vectorised call of {fcls.full_name}: the array arguments "
                               f"differ in size ({', '.join(map(str, lead))})", e, ctx)
            shp = lead[0]
            items = {}
            for idx in np.ndindex(*shp):
                sub = [a[idx] if len(shape(a)) > nd else a for a, nd in zip(args, declared)]
                items[idx] = self.call_scalarised(fcls, sub, e, ctx, first_only=True)[0]
            first = next(iter(items.values()), None)
            out = np.empty(tuple(shp) + shape(first), dtype=object)
            for idx, v in items.items():
                out[idx] = v
            return [out]
        return self.call_scalarised(fcls, args, e, ctx, first_only)

    def call_scalarised(self, fcls, args, e, ctx, first_only=False):
        fd = self.function_def(fcls, [shape(a) for a in args], e, ctx, args)
        if fd.inline_expr is not None:
            env = {name: a for (name, _), a in zip(fd.inputs, args)}
            saved_mode = self.mode
            try:
                val = self.value(fd.inline_expr, Ctx(None, fcls, env))
            finally:
                self.mode = saved_mode
            return [val]
        return self.hoist_call(fd, args, e, ctx, first_only)

    def hoist_call(self, fd, args, e, ctx, first_only=False):
        """A call that cannot be inlined: run it as a C function before its use."""
        if self.quiet:
            raise self.unsupported(f"call of function {fd.name} evaluated when exporting (in "
                                   "an array size or a structural parameter)", e, ctx,
                                   "only functions whose body is one assignment are "
                                   "evaluated at export")
        if self.mode == "when_eq":
            return self.hoist_event_call(fd, args, e, ctx)
        if self.mode == "eq":
            outs = []
            for name, dims in fd.outputs:
                self.tmp_counter += 1
                v = FlatVar(f"_call{len(self.fm.blocks)}_{self.tmp_counter}.{name}", "Real",
                            dims, "continuous", "local", hidden=True, file=ctx.cls.file,
                            line=e.line)
                self.fm.add_var(v)
                outs.append(v.symbols if dims else v.symbols.item())
            reads = set()
            for a in args:
                for x in (a.reshape(-1) if is_arr(a) else [a]):
                    reads |= {s for s in sp.sympify(x).free_symbols if s in self.fm.sym_info}
            writes = []
            for o in outs:
                writes.extend(o.reshape(-1) if is_arr(o) else [o])
            guard = self.current_guard()
            if guard is not None:
                reads |= {s for s in guard.free_symbols if s in self.fm.sym_info}
            self.fm.blocks.append(Block("call", reads, writes, call=(fd, args, outs),
                                        file=ctx.cls.file, line=e.line, guard=guard))
            return outs
        recursive = self.mode == "func" and any(
            sfd is fd for _, sfd in self.__dict__.get("_fstack", ()))
        guard = getattr(self, "current_guard", lambda: None)()
        if recursive or (first_only and self.mode in ("func", "alg", "when")
                         and not fd.outputs[0][1] and guard is None):
            # evaluated where it is used: right in if-expression branches and in
            # while-conditions, which a call hoisted before the statement is not
            return self.lazy_call(fd, args, first_only)
        # algorithm / function / when: the call into temporaries, before the statement
        ins, outs_ir = [], []
        for (name, dims), a in zip(fd.inputs, args):
            self.tmp_counter += 1
            ins.append((f"_t{self.tmp_counter}", list(a.reshape(-1)) if is_arr(a) else [a]))
        outs = []
        for name, dims in fd.outputs:
            self.tmp_counter += 1
            t = f"_t{self.tmp_counter}"
            n = int(np.prod(dims)) if dims else 1
            outs_ir.append((t, n))
            base = sp.IndexedBase(t)
            if dims:
                arr = np.empty(dims, dtype=object)
                flat = arr.reshape(-1)
                for k in range(n):
                    flat[k] = sp.Indexed(base, k)
                outs.append(arr)
            else:
                outs.append(sp.Indexed(base, 0))
        guard = self.current_guard() if self.mode != "when_eq" else None
        if guard is not None:
            self.track_read(guard)
        self.body.append(S.Call(fd, ins, outs_ir, guard))
        return outs

    def lazy_call(self, fd, args, first_only=False):
        """A call evaluated where its value is used (:class:`statements.LazyCall`): a call
        in an untaken branch of an if-expression is not made (which recursion needs), and a
        call in a while-condition is made at every test."""
        self.tmp_counter += 1
        tag = self.tmp_counter
        single = (len(fd.outputs) == 1 or first_only) and not fd.outputs[0][1]
        ins = [(f"_in{tag}_{k}", list(a.reshape(-1)) if is_arr(a) else [a])
               for k, a in enumerate(args[:len(fd.inputs)])]
        outs_ir = [(f"_out{tag}_{k}", int(np.prod(dims)) if dims else 1)
                   for k, (name, dims) in enumerate(fd.outputs)]
        call = S.LazyCall(fd, ins, outs_ir, single, f"_done{tag}")
        if not single:
            self.body.append(S.LazyDeclare(call))
        outs = []
        for j, (name, dims) in enumerate(fd.outputs):
            if single and outs:
                break           # an expression uses the first output only
            n = outs_ir[j][1]
            elems = []
            for k in range(n):
                self.tmp_counter += 1
                sym = sp.Symbol(f"_lazy{self.tmp_counter}", real=True)
                self.fm.runtime_values[sym] = S.LazyValue(call, j, k)
                elems.append(sym)
            if dims:
                arr = np.empty(n, dtype=object)
                for k, x in enumerate(elems):
                    arr[k] = x
                outs.append(arr.reshape(dims))
            else:
                outs.append(elems[0])
        return outs

    # ============================================================== equations
    def equation(self, eq, ctx, initial, sink=None):
        target = sink if sink is not None else (
            self.fm.initial_equations if initial else self.fm.equations)
        f = ctx.cls.file
        if isinstance(eq, A.EqSimple):
            if isinstance(eq.lhs, A.Tuple):
                self.tuple_equation(eq, ctx, target)
                return
            if not initial and sink is None and self.string_equation(eq, ctx):
                return
            lhs = self.value(eq.lhs, ctx)
            rhs = self.value(eq.rhs, ctx)
            self.add_array_equation(lhs, rhs, f, eq.line, ctx, initial,
                                    explicit=isinstance(eq.lhs, A.Ref), sink=target)
        elif isinstance(eq, A.EqFor):
            self.for_equation(eq, ctx, initial, target, 0)
        elif isinstance(eq, A.EqIf):
            self.if_equation(eq, ctx, initial, target)
        elif isinstance(eq, A.EqWhen):
            if initial:
                raise self.unsupported("when in an initial equation", eq, ctx)
            if sink is not None and sink is not self.fm.equations:
                raise self.unsupported("when inside an if- or for-equation", eq, ctx)
            self.when_equation(eq, ctx)
        elif isinstance(eq, A.EqCall):
            name = eq.call.func.dotted
            if name == "assert":
                a = self.assertion(eq.call, ctx, eq)
                guard = self.current_guard()
                if guard is not None:         # inside if-branches: checked when taken
                    a.cond = sp.Or(sp.Not(guard), a.cond)
                a.initial = initial
                self.fm.asserts.append(a)
                return
            raise self.unsupported(f"{name}() as an equation", eq, ctx)
        elif isinstance(eq, A.EqConnect):
            raise self.unsupported("connect inside an if-equation", eq, ctx)
        else:
            raise self.unsupported(type(eq).__name__, eq, ctx)

    def tuple_equation(self, eq, ctx, target):
        if not isinstance(eq.rhs, A.Call):
            raise self.err("a parenthesised list needs a function call on the right", eq, ctx)
        for el in eq.lhs.elements:
            if el is not None and not isinstance(el, A.Ref):
                raise self.err("the left side of (out1, out2, ...) = f(...) must list "
                               "component references (section 12.4.3)", eq, ctx)
        fcls = self.lib.lookup(eq.rhs.func, ctx.cls, eq.line, ctx.cls.file, call=True)
        if isinstance(fcls, str) or fcls.kind != "function":
            raise self.err(f"'{eq.rhs.func.dotted}' is not a function", eq, ctx)
        fcls = self.fl.function_class(fcls)
        outs = self.call_function(fcls, eq.rhs, ctx)
        if len(eq.lhs.elements) > len(outs):
            raise self.err(f"{len(eq.lhs.elements)} results received from "
                           f"{fcls.full_name}, which has {len(outs)} outputs (section "
                           "12.4.3)", eq, ctx)
        for el, val in zip(eq.lhs.elements, outs):
            if el is None:
                continue
            self.add_array_equation(self.value(el, ctx), val, ctx.cls.file, eq.line, ctx,
                                    False, explicit=True, sink=target)

    def hoist_event_call(self, fd, args, e, ctx):
        """A call inside a when-equation: a block of the event system, run only when its
        branch fires; its outputs are discrete variables."""
        outs = []
        for name, dims in fd.outputs:
            self.tmp_counter += 1
            v = FlatVar(f"_ecall{len(self.fm.event_blocks)}_{self.tmp_counter}.{name}", "Real",
                        dims, "discrete", "local", hidden=True, file=ctx.cls.file, line=e.line)
            self.fm.add_var(v)
            outs.append(v.symbols if dims else v.symbols.item())
        reads = set()
        for a in args:
            for x in (a.reshape(-1) if is_arr(a) else [a]):
                reads |= {s for s in sp.sympify(x).free_symbols if s in self.fm.sym_info}
        guard = self.current_guard()
        reads |= {s for s in sp.sympify(guard).free_symbols if s in self.fm.sym_info}
        writes = []
        for o in outs:
            writes.extend(o.reshape(-1) if is_arr(o) else [o])
        self.fm.event_blocks.append(Block("call", reads, writes, call=(fd, args, outs),
                                          file=ctx.cls.file, line=e.line, guard=guard))
        return outs

    def add_array_equation(self, lhs, rhs, file, line, ctx, initial, explicit=False,
                           sink=None):
        target = sink if sink is not None else (
            self.fm.initial_equations if initial else self.fm.equations)
        if shape(lhs) != shape(rhs):
            raise ModelError(f"equation sides differ in size: {shape(lhs)} and {shape(rhs)}",
                             file, line)
        ls = lhs.reshape(-1) if is_arr(lhs) else [lhs]
        rs = rhs.reshape(-1) if is_arr(rhs) else [rhs]
        for l, r in zip(ls, rs):
            l, r = sp.sympify(l), sp.sympify(r)
            ex = l if (explicit and l in self.fm.sym_info) else None
            boolean = l in self.fm.sym_info and self.fm.sym_info[l][0].type == "Boolean"
            target.append(Equation(l, r, file, line, explicit=ex, boolean=boolean))

    def for_equation(self, eq, ctx, initial, target, k):
        name, rng = eq.iterators[k]
        if rng is None:
            rng = self.implicit_range(name, eq.body, eq, ctx)
        vals = self.value(rng, ctx)
        if not is_arr(vals):
            raise self.err("for-equation range must be a vector", eq, ctx)
        for v in vals.reshape(-1):
            c2 = ctx.with_env(**{name: v})
            if k + 1 < len(eq.iterators):
                self.for_equation(eq, c2, initial, target, k + 1)
            else:
                for sub in eq.body:
                    self.equation(sub, c2, initial, sink=target)

    def if_equation(self, eq, ctx, initial, target):
        branches = [body for _, body in eq.branches]
        # conditions known at export (literals, parameters, constants: evaluable, section
        # 8.3.4) select a branch; the parameters they read become structural. The branches
        # from the first condition that changes during simulation on stay conditional.
        # Conditions are evaluated in order, and not after one that holds.
        first, c = 0, None
        while first < len(branches):
            c = self.condition(eq.branches[first][0], ctx)
            if c not in (sp.true, sp.false):
                if self.quiet or not self.fl.evaluable(c):
                    break
                c = sp.true if self.fl.param_condition(c, ctx.cls.file, eq.line) else sp.false
            if c == sp.true:
                for sub in branches[first]:
                    self.equation(sub, ctx, initial, sink=target)
                return
            first += 1
        if first == len(branches):
            for sub in eq.else_:
                self.equation(sub, ctx, initial, sink=target)
            return
        conds = [c] + [self.condition(cond, ctx) for cond, _ in eq.branches[first + 1:]]
        branches = branches[first:]
        bodies = []
        gds = self.branch_guards(conds)
        for body, g in zip(list(branches) + [eq.else_], gds):
            sink = []
            for sub in body:
                self.guarded(g, self.equation, sub, ctx, initial, sink)
            bodies.append(sink)
        counts = {len(b) for b in bodies}
        if len(counts) != 1:
            raise self.err("if-equation branches have different numbers of equations "
                           f"({', '.join(str(len(b)) for b in bodies)}) and the condition "
                           "changes during simulation (section 8.3.4: only evaluable "
                           "conditions, of parameters and constants, may select branches of "
                           "different sizes)", eq, ctx)
        for k in range(counts.pop()):
            pieces = [(b[k].residual, c) for b, c in zip(bodies[:-1], conds)]
            pieces.append((bodies[-1][k].residual, True))
            lhs_same = all(b[k].explicit is not None and b[k].explicit == bodies[0][k].explicit
                           for b in bodies)
            boolean = any(b[k].boolean for b in bodies)
            if lhs_same:
                x = bodies[0][k].explicit
                rhs = sp.Piecewise(*[(b[k].rhs, c) for b, c in zip(bodies[:-1], conds)],
                                   (bodies[-1][k].rhs, True))
                target.append(Equation(x, rhs, ctx.cls.file, eq.line, explicit=x,
                                       boolean=boolean))
            elif boolean:
                raise self.unsupported("Boolean equations with different left-hand sides in "
                                       "the branches of an if-equation whose condition "
                                       "changes during simulation", eq, ctx)
            else:
                target.append(Equation(sp.Piecewise(*pieces), sp.Integer(0), ctx.cls.file,
                                       eq.line))

    # ---------------------------------------------------------------- when
    def when_triggers(self, cond, ctx, node):
        """The triggers of a when-condition: one, or one per element of ``{c1, c2, ...}``."""
        elems = cond.elements if isinstance(cond, A.ArrayCons) else [cond]
        out = []
        for c in elems:
            if isinstance(c, A.Call) and c.func.dotted == "sample":
                if len(c.args) != 2 or c.kwargs:
                    raise self.err("sample(start, interval) takes two arguments", node, ctx)
                start = self.scalar(c.args[0], ctx)
                interval = self.scalar(c.args[1], ctx)
                self.fm.samples.append((start, interval))
                k = len(self.fm.samples) - 1
                tick = FlatVar(f"_sample{k}", "Boolean", (), "discrete", "local", hidden=True,
                               file=ctx.cls.file, line=node.line,
                               description="true in the first event iteration of a tick")
                self.fm.add_var(tick)
                out.append(Trigger("sample", sample=k, flag=tick))
                continue
            if isinstance(c, A.Call) and c.func.dotted == "initial" and not c.args:
                out.append(Trigger("initial"))
                continue
            val = self.value(c, ctx)
            for x in (val.reshape(-1) if is_arr(val) else [val]):
                x = sp.sympify(x)
                if x.is_number and x not in (sp.true, sp.false):
                    raise self.err("a when-condition must be a Boolean expression", node, ctx)
                flag = FlatVar(f"_cond{self.fm.n_triggers}", "Boolean", (), "discrete",
                               "local", hidden=True, file=ctx.cls.file, line=node.line,
                               description="value of a when-condition")
                self.fm.n_triggers += 1
                self.fm.add_var(flag)
                out.append(Trigger("bool", cond=x, flag=flag))
        return out

    def when_equation(self, eq, ctx):
        """A when-equation with its elsewhen branches (section 8.3.5): the assignments
        ``v = e`` of every branch, sorted later with the rest of the model at events."""
        wc = WhenClause("equation", [], file=ctx.cls.file, line=eq.line)
        for cond, _ in eq.branches:
            wc.branches.append(WhenBranch(self.when_triggers(cond, ctx, eq), line=eq.line))
        saved = (self.mode, self.guard)
        try:
            sets = []
            for k, ((_, body), br) in enumerate(zip(eq.branches, wc.branches)):
                # calls hoisted out of the branch run only when the branch fires
                self.mode, self.guard = "when_eq", self.fm.branch_fires(wc, k)
                self.when_body(body, ctx, br)
                sets.append({s for s, _ in br.assigns})
            if any(s != sets[0] for s in sets[1:]):
                raise self.err("the branches of a when/elsewhen-equation must assign the same "
                               "variables (section 8.3.5.2)", eq, ctx)
        finally:
            self.mode, self.guard = saved
        wc.writes = sets[0] if sets else set()
        self.register_when(wc, ctx)

    def register_when(self, wc, ctx):
        """Single assignment rule (section 8.3.5.3): one when-clause per variable."""
        for s in wc.writes:
            other = self.fm.when_writer.get(s)
            if other is not None and other is not wc:
                raise ModelError(f"{s.name} is assigned in two when-clauses (lines {other.line} "
                                 f"and {wc.line}); the single assignment rule (section 8.3.5.3) "
                                 "allows one: use elsewhen to give one priority", wc.file,
                                 wc.line)
            self.fm.when_writer[s] = wc
        self.fm.whens.append(wc)

    def when_body(self, body, ctx, br):
        """Collect the equations of one when-branch (section 8.3.5.2)."""
        for sub in body:
            if self.string_equation(sub, ctx, in_when=True):
                continue
            if isinstance(sub, A.EqSimple) and isinstance(sub.lhs, A.Ref):
                self.when_assign(self.value(sub.lhs, ctx), self.value(sub.rhs, ctx), sub, ctx, br)
            elif (isinstance(sub, A.EqSimple) and isinstance(sub.lhs, A.Tuple)
                  and isinstance(sub.rhs, A.Call)):
                fcls = self.lib.lookup(sub.rhs.func, ctx.cls, sub.line, ctx.cls.file,
                                       call=True)
                outs = self.call_function(fcls, sub.rhs, ctx)
                for el, val in zip(sub.lhs.elements, outs):
                    if el is not None:
                        self.when_assign(self.value(el, ctx), val, sub, ctx, br)
            elif isinstance(sub, A.EqFor):
                self.when_for(sub, ctx, br, 0)
            elif isinstance(sub, A.EqIf):
                self.when_if(sub, ctx, br)
            elif isinstance(sub, A.EqCall) and sub.call.func.dotted == "reinit":
                if len(sub.call.args) != 2:
                    raise self.err("reinit(x, expr) takes two arguments", sub, ctx)
                x = self.value(sub.call.args[0], ctx)
                val = self.value(sub.call.args[1], ctx)
                if shape(x) != shape(val):
                    raise self.err("reinit: the sides differ in size", sub, ctx)
                for l, r in zip(x.reshape(-1) if is_arr(x) else [x],
                                val.reshape(-1) if is_arr(val) else [val]):
                    if l not in self.fm.sym_info:
                        raise self.err("reinit needs a variable as its first argument", sub, ctx)
                    br.reinits.append((l, sp.sympify(r)))
            elif isinstance(sub, A.EqCall) and sub.call.func.dotted == "terminate":
                br.terminate = True
            elif isinstance(sub, A.EqCall) and sub.call.func.dotted == "assert":
                br.asserts.append(self.assertion(sub.call, ctx, sub))
            elif isinstance(sub, A.EqWhen):
                raise self.err("when-equations cannot be nested (section 8.3.5.1)", sub, ctx)
            else:
                raise self.unsupported("this equation inside a when-clause", sub, ctx,
                                       "use 'variable = expression'")

    def when_assign(self, lhs, rhs, node, ctx, br):
        if shape(lhs) != shape(rhs):
            raise self.err("when-equation sides differ in size", node, ctx)
        for l, r in zip(lhs.reshape(-1) if is_arr(lhs) else [lhs],
                        rhs.reshape(-1) if is_arr(rhs) else [rhs]):
            if l not in self.fm.sym_info:
                raise self.err("the left side of a when-equation must be a variable "
                               "(section 8.3.5.2)", node, ctx)
            if any(l == s for s, _ in br.assigns):
                raise self.err(f"{l.name} is assigned twice in one when-clause", node, ctx)
            br.assigns.append((l, sp.sympify(r)))

    def when_for(self, eq, ctx, br, k):
        name, rng = eq.iterators[k]
        if rng is None:
            rng = self.implicit_range(name, eq.body, eq, ctx)
        vals = self.value(rng, ctx)
        if not is_arr(vals):
            raise self.err("for-equation range must be a vector", eq, ctx)
        for v in vals.reshape(-1):
            c2 = ctx.with_env(**{name: v})
            if k + 1 < len(eq.iterators):
                self.when_for(eq, c2, br, k + 1)
            else:
                self.when_body(eq.body, c2, br)

    def when_if(self, eq, ctx, br):
        """An if-equation inside a when-clause: each variable gets the branch's value."""
        conds = [self.condition(c, ctx) for c, _ in eq.branches]
        bodies = [body for _, body in eq.branches] + [eq.else_]
        parts = []
        for body in bodies:
            sub = WhenBranch(br.triggers, line=eq.line)
            self.when_body(body, ctx, sub)
            parts.append(sub)
        known = all(c in (sp.true, sp.false) for c in conds)
        if known:
            pick = next((p for c, p in zip(conds, parts) if c == sp.true), parts[-1])
            chosen = [pick]
            conds_used = [sp.true]
        else:
            chosen, conds_used = parts, conds + [sp.true]
            names = [{s for s, _ in p.assigns} for p in parts]
            if any(n != names[0] for n in names[1:]):
                raise self.err("the branches of an if-equation inside a when-clause must assign "
                               "the same variables (section 8.3.5.2)", eq, ctx)
        first = chosen[0]
        for s, _ in first.assigns:
            vals = [dict(p.assigns)[s] for p in chosen]
            expr = vals[0] if len(vals) == 1 else sp.Piecewise(
                *[(v, c) for v, c in zip(vals[:-1], conds_used)], (vals[-1], True))
            self.when_assign(s, expr, eq, ctx, br)
        for p, c in zip(chosen, conds_used):
            for s, e in p.reinits:
                br.reinits.append((s, e if c == sp.true else sp.Piecewise((e, c), (s, True))))
            for a in p.asserts:
                if c != sp.true:
                    a.cond = sp.Or(sp.Not(c), a.cond)
                br.asserts.append(a)
            if p.terminate:
                if c != sp.true:
                    raise self.unsupported("terminate() inside a conditional branch of a "
                                           "when-clause", eq, ctx)
                br.terminate = True

    # ------------------------------------------------------------- assert
    def assertion(self, call, ctx, node):
        """assert(condition, message[, level]) (section 8.3.7); the condition is treated
        with noEvent."""
        args = list(call.args)
        level = call.kwargs.get("level", args[2] if len(args) > 2 else None)
        if len(args) < 2 and "message" not in call.kwargs:
            raise self.err("assert(condition, message) needs a condition and a message",
                           node, ctx)
        old = self.no_event
        self.no_event = True
        try:
            cond = sp.sympify(self.scalar(args[0], ctx))
        finally:
            self.no_event = old
        msg_ast = call.kwargs.get("message", args[1] if len(args) > 1 else None)
        message = self.message_text(msg_ast)
        lvl = "error"
        if level is not None:
            text = getattr(level, "dotted", "")
            if text.rsplit(".", 1)[-1] not in ("error", "warning"):
                raise self.err("the level of assert must be AssertionLevel.error or "
                               "AssertionLevel.warning", node, ctx)
            lvl = text.rsplit(".", 1)[-1]
        file = ctx.cls.file if ctx.cls else self.fm.file
        return Assertion(cond, message, lvl, file, getattr(node, "line", 0))

    def message_text(self, e):
        """The text of a String expression: literals and their concatenation; other parts
        (e.g. String(x)) appear as '...'."""
        if isinstance(e, A.Str):
            return e.value
        if isinstance(e, A.BinOp) and e.op == "+":
            return self.message_text(e.left) + self.message_text(e.right)
        return "..."

    # ============================================================ algorithms
    def model_algorithm(self, stmts, ctx):
        whens = [s for s in stmts if isinstance(s, A.WhenStmt)]
        if whens and len(whens) != len(stmts):
            raise self.unsupported("algorithm mixing when-statements with other statements",
                                   whens[0], ctx, "put the when-statements in an algorithm "
                                   "section of their own")
        if whens:
            clauses = [self.when_statement(w, ctx) for w in whens]
            writes = set().union(*[wc.writes for wc in clauses])
            for s in writes:
                other = self.fm.when_writer.get(s)
                if other is not None and other not in clauses:
                    raise ModelError(f"{s.name} is assigned in two when-clauses (lines "
                                     f"{other.line} and {clauses[0].line}); the single "
                                     "assignment rule (section 8.3.5.3) allows one",
                                     ctx.cls.file, clauses[0].line)
                self.fm.when_writer[s] = clauses[0]
            reads = set().union(*[wc.reads for wc in clauses])
            reads |= {t.flag.symbols.item() for wc in clauses for t in wc.triggers
                      if t.kind == "bool"}
            blk = Block("when", reads - writes, sorted(writes, key=self.fm.vr_of),
                        file=ctx.cls.file, line=whens[0].line, whens=clauses)
            self.fm.whens.extend(clauses)
            self.fm.event_blocks.append(blk)
            return
        saved = (self.mode, self.body, self.reads, self.writes)
        self.mode, self.body, self.reads, self.writes = "alg", [], set(), set()
        try:
            for st in stmts:
                self.statement(st, ctx)
            reads = {s for s in self.reads if not isinstance(s, tuple)} - self.writes
            blk = Block("algorithm", reads, sorted(self.writes, key=self.fm.vr_of),
                        body=self.body, file=ctx.cls.file, line=stmts[0].line if stmts else 0)
            self.fm.blocks.append(blk)
        finally:
            self.mode, self.body, self.reads, self.writes = saved

    def when_statement(self, w, ctx):
        """A when-statement with its elsewhen branches: statements per branch, run in
        order."""
        wc = WhenClause("statement", [], file=ctx.cls.file, line=w.line)
        saved = (self.mode, self.body, self.reads, self.writes)
        try:
            writes, reads = set(), set()
            for cond, body in w.branches:
                # conditions are event-generating: evaluate them outside 'when' mode
                self.mode, self.body, self.reads, self.writes = saved
                br = WhenBranch(self.when_triggers(cond, ctx, w), line=w.line)
                self.mode, self.body, self.reads, self.writes = "when", [], set(), set()
                for st in body:
                    self.statement(st, ctx)
                br.body = self.body
                writes |= self.writes
                reads |= {x for x in self.reads if not isinstance(x, tuple)}
                wc.branches.append(br)
            wc.writes, wc.reads = writes, reads
        finally:
            self.mode, self.body, self.reads, self.writes = saved
        return wc

    def emit(self, st):
        self.body.append(st)

    def nested(self, fn, *args):
        """The statements that ``fn(*args)`` emits, as a body of their own."""
        saved, self.body = self.body, []
        try:
            fn(*args)
            return self.body
        finally:
            self.body = saved

    def assert_statement(self, st, ctx):
        """assert in an algorithm or a function: an error stops the evaluation with the
        message, a warning is logged (section 8.3.7)."""
        a = self.assertion(st.call, ctx, st)
        self.track_read(a.cond)
        self.emit(S.Assert(a.cond, a.message, a.level, a.file, a.line))

    def lvalue(self, target, ctx):
        if not isinstance(target, A.Ref):
            raise self.err("assignment target must be a variable", target, ctx)
        saved = self.reads
        self.reads = None
        try:
            val = self.reference(target, ctx, lvalue=True)
        finally:
            self.reads = saved
        if self.writes is not None:
            for x in (val.reshape(-1) if is_arr(val) else [val]):
                x = sp.sympify(x)
                if x in self.fm.sym_info:
                    self.writes.add(x)
                elif isinstance(x, sp.Indexed) and str(x.base.label) == "r":
                    # run-time subscript: the whole variable is written
                    v = self._var_of_target(target, ctx)
                    self.writes.update(v.symbols.reshape(-1))
        return val

    def _var_of_target(self, target, ctx):
        obj = ctx.inst
        for name, _ in target.parts:
            obj = obj.members[name]
        return obj

    def assign_values(self, targets, values, node, ctx):
        ts = targets.reshape(-1) if is_arr(targets) else [targets]
        vs = values.reshape(-1) if is_arr(values) else [values]
        if shape(targets) != shape(values):
            if is_arr(values) and values.size == len(ts) and len(ts) > 0:
                pass
            elif not is_arr(values) and len(ts) == 1:
                pass
            else:
                raise self.err(f"assignment of size {shape(values)} to size {shape(targets)}",
                               node, ctx)
        for t in ts:
            t = sp.sympify(t)
            if not (t in self.fm.sym_info or isinstance(t, sp.Indexed)):
                raise self.err("cannot assign to an expression", node, ctx)
        if len(ts) == 1:
            self.emit(S.Assign([ts[0]], [vs[0]]))
            return
        # through temporaries: the right side may read the target (x := A*x)
        self.tmp_counter += 1
        self.emit(S.Assign(list(ts), list(vs), f"_a{self.tmp_counter}"))

    def statement(self, st, ctx):
        if isinstance(st, A.Assign):
            if isinstance(st.target, A.Tuple):
                if not isinstance(st.value, A.Call):
                    raise self.err("a parenthesised list needs a function call on the right",
                                   st, ctx)
                fcls = self.lib.lookup(st.value.func, ctx.cls, st.line, ctx.cls.file,
                                       call=True)
                outs = self.call_function(fcls, st.value, ctx)
                if len(st.target.elements) > len(outs):
                    raise self.err(f"{len(st.target.elements)} receivers for the "
                                   f"{len(outs)} outputs of {fcls.full_name} (section 12.4.3)",
                                   st, ctx)
                for el, val in zip(st.target.elements, outs):
                    if el is not None:
                        self.assign_values(self.lvalue(el, ctx), val, st, ctx)
                return
            val = self.value(st.value, ctx)
            self.track_read(val)
            self.assign_values(self.lvalue(st.target, ctx), val, st, ctx)
        elif isinstance(st, A.ForStmt):
            self.for_statement(st, ctx, 0)
        elif isinstance(st, A.IfStmt):
            self.if_statement(st.branches, st.else_, ctx)
        elif isinstance(st, A.WhileStmt):
            cond = self.condition(st.cond, ctx)
            self.track_read(cond)
            self.loop_depth += 1
            try:
                body = self.nested(self.statements, st.body, ctx)
            finally:
                self.loop_depth -= 1
            self.emit(S.While(cond, body))
        elif isinstance(st, A.Break):
            if not self.loop_depth:
                raise self.err("break outside a for- or while-loop (section 11.2.4)", st, ctx)
            self.emit(S.Break())
        elif isinstance(st, A.Return):
            if self.mode != "func":
                raise self.unsupported("return outside a function", st, ctx)
            self.emit(S.Return())
        elif isinstance(st, A.CallStmt):
            name = st.call.func.dotted
            if name == "assert":
                self.assert_statement(st, ctx)
                return
            if name == "terminate" and self.mode == "when":
                self.emit(S.Terminate())
                return
            if name == "reinit" and self.mode == "when":
                x = self.value(st.call.args[0], ctx)
                v = self.value(st.call.args[1], ctx)
                self.emit(S.Reinit(x, v))
                return
            raise self.unsupported(f"call statement {name}()", st, ctx)
        elif isinstance(st, A.WhenStmt):
            raise self.unsupported("nested when-statement", st, ctx)
        else:
            raise self.unsupported(type(st).__name__, st, ctx)

    def statements(self, stmts, ctx):
        for s in stmts:
            self.statement(s, ctx)

    def if_statement(self, branches, else_, ctx):
        """``if ... elseif ... else``: an elseif whose condition needs statements before it
        (a call into temporaries) becomes an if-statement in the else-branch, so that those
        statements run only when the earlier conditions are false."""
        out = []
        for k, (c, body) in enumerate(branches):
            saved, self.body = self.body, []
            try:
                cond = self.condition(c, ctx)
                pre = self.body
            finally:
                self.body = saved
            if pre and out:
                self.emit(S.If(out, pre + self.nested(self._if_rest, cond, branches[k:],
                                                      else_, ctx)))
                return
            self.body.extend(pre)
            self.track_read(cond)
            out.append((cond, self.nested(self.statements, body, ctx)))
        self.emit(S.If(out, self.nested(self.statements, else_, ctx) if else_ else None))

    def _if_rest(self, cond, branches, else_, ctx):
        """The branches from an elseif on, its condition ``cond`` already evaluated."""
        self.track_read(cond)
        first = (cond, self.nested(self.statements, branches[0][1], ctx))
        if len(branches) > 1:
            rest = self.nested(self.if_statement, branches[1:], else_, ctx)
            self.emit(S.If([first], rest))
        else:
            self.emit(S.If([first], self.nested(self.statements, else_, ctx) if else_
                           else None))

    def for_statement(self, st, ctx, k):
        self.loop_depth += 1
        try:
            return self._for_statement(st, ctx, k)
        finally:
            self.loop_depth -= 1

    def _for_statement(self, st, ctx, k):
        """A loop (section 11.2.2). The range is evaluated once, before the loop: j:d:k
        of Integer j, d, k loops over ints; a Real range over the Real values j + i*d,
        i = 0..floor((k-j)/d); a vector whose elements are known at export over a table
        of them. The step must be known at export."""
        name, rng = st.iterators[k]
        if rng is None:
            rng = self.implicit_range(name, st.body, st, ctx)
        self.tmp_counter += 1
        n = self.tmp_counter
        if not isinstance(rng, A.Range) or self.is_boolean_range(rng, ctx):
            vals = self.value(rng, ctx)
            if not is_arr(vals) or vals.ndim != 1:
                raise self.err("the range of a for-loop must be a vector", st, ctx)
            vals = [sp.sympify(x) for x in vals]
            if vals and all(x in (sp.true, sp.false) for x in vals) and not any(
                    isinstance(x, A.Break) for x in _walk(st.body)):
                # over Boolean values (false:true, Boolean): the body once per value
                for x in vals:
                    self.emit(S.Scope(self._for_body(st, ctx, k, name, x)))
                return
            if any(x in (sp.true, sp.false) or not x.is_number for x in vals):
                raise self.unsupported("for-loop over a vector whose elements change at run "
                                       "time", st, ctx, "use a range a:b")
            integer = all(x.is_Integer for x in vals)
            iv = sp.Symbol(f"i_{name}_{n}", integer=True) if integer else \
                sp.Symbol(f"i_{name}_{n}", real=True)
            self.emit(S.ForValues(iv, vals, integer, n, self._for_body(st, ctx, k, name, iv)))
            return
        start = self.scalar(rng.start, ctx)
        step = self.scalar(rng.step, ctx) if rng.step is not None else sp.Integer(1)
        stop = self.scalar(rng.stop, ctx)
        integer = all(self.integer_valued(x, ctx) for x in (start, step, stop))
        try:
            stepv = self.const_number(step, st, ctx)
        except ModelError:
            raise self.unsupported("for-loop step that changes at run time", st, ctx)
        if stepv == 0:
            raise self.err("for-loop range step is zero", st, ctx)
        if integer:
            iv = sp.Symbol(f"i_{name}_{n}", integer=True)
            self.emit(S.ForInt(iv, start, stop, int(stepv), n,
                               self._for_body(st, ctx, k, name, iv)))
            return
        iv = sp.Symbol(f"i_{name}_{n}", real=True)
        count = None
        if sp.sympify(start).is_number and sp.sympify(stop).is_number:
            count = _range_count(float(start), stepv, float(stop))
        # else the same count as _range_count, at run time
        self.emit(S.ForReal(iv, start, stop, float(stepv), count, n,
                            self._for_body(st, ctx, k, name, iv)))

    def _for_body(self, st, ctx, k, name, iv):
        """The statements of the loop body with the loop variable ``name`` bound to
        ``iv`` (the next iterator's loop, for several iterators)."""
        c2 = ctx.with_env(**{name: iv})
        if k + 1 < len(st.iterators):
            return self.nested(self.for_statement, st, c2, k + 1)
        return self.nested(self.statements, st.body, c2)
