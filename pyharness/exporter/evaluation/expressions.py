"""Expressions: literals, ranges, array constructors and comprehensions, if-expressions,
operators (section 10.6), strings and enumerations, relations (event indicators).

A part of :class:`..evaluator.Evaluator` (which combines them).
"""

from __future__ import annotations

import re

import numpy as np
import sympy as sp

from .. import ast as A
from ..errors import ModelError
from ..flatmodel import FlatVar
from ..instance import Ctx, Instance, StringVar
from .common import _range_count, _refs, elementwise, is_arr, shape

__all__ = ["Expressions"]


class Expressions:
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
                Expressions.is_string_expr(e.left) or Expressions.is_string_expr(e.right)))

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
        # loop variables, run-time subscripts, the outputs of calls made inside the
        # statements (temporaries, lazy values) exist only where the statements run: not
        # in the event indicators
        iter_syms = {s for s in direct.free_symbols
                     if s.name.startswith(("i_", "_sub")) or s in self.fm.runtime_values}
        iter_syms |= {i for i in direct.atoms(sp.Indexed)
                      if not i.indices[0].is_number or str(i.base.label) not in ("r", "pre")}
        if self.no_event or self.mode in ("func", "when", "when_eq") or iter_syms:
            return direct
        # parameters only: no event needed
        moving = [s for s in direct.free_symbols
                  if not (s in self.fm.sym_info and
                          self.fm.sym_info[s][0].variability in ("parameter", "constant"))]
        if not moving:
            return direct
        return self.fm.relation(op, sp.sympify(a), sp.sympify(b))
