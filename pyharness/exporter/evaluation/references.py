"""Component references: variables, constants of packages and classes, type values, and
subscripts (section 10.5: known at export, from parameters, or checked at run time).

A part of :class:`..evaluator.Evaluator` (which combines them).
"""

from __future__ import annotations

import itertools

import numpy as np
import sympy as sp

from .. import ast as A
from .. import statements as S
from ..errors import ModelError
from ..flatmodel import PRE_BASE, R_BASE, TIME, FlatVar
from ..instance import Ctx, Instance
from .common import LocalVar, Storage, elementwise, is_arr

__all__ = ["References"]


class References:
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
