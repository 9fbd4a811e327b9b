"""Instantiation and flattening: from a class to a flat system of scalar equations.

The result (:class:`FlatModel`) holds every variable of the instance tree with
its attributes, the continuous equations as sympy expressions over one symbol
per scalar element, algorithm sections and function calls as causal blocks
of generated C, when-clauses, relations (event indicators) and sample clocks.
Array sizes must be known when the model is flattened.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np
import sympy as sp

from . import ast as A
from . import semantics
from .errors import ModelError, UnsupportedConstruct
from .evaluator import Evaluator
from .flatmodel import (INITIAL, PRE_BASE, R_BASE, TIME, Block, Equation, FlatModel,  # noqa: F401
                        FlatVar, FunctionDef, Relation, WhenClause)
from .instance import Ctx, Instance, StringVar
from .library import Library

__all__ = ["flatten", "Flattener"]

_ATTRS = {"start", "fixed", "unit", "min", "max", "nominal", "displayUnit", "quantity",
          "stateSelect"}


# ================================================================= modifiers
@dataclass
class Mod:
    """A merged modification: binding value and nested element modifications."""
    value: Any = None            # (expr AST, ctx)
    subs: dict = field(default_factory=dict)
    each: bool = False
    final: bool = False
    line: int = 0


def merge(outer: Optional[Mod], inner: Optional[Mod]) -> Optional[Mod]:
    """Outer modifications override inner ones (Modelica 7.2.4)."""
    if outer is None:
        return inner
    if inner is None:
        return outer
    if inner.final and outer.value is not None:
        ctx = outer.value[1]
        raise ModelError("final element modified (MLS 7.2.6 Final Element Modification "
                         "Prevention)", ctx.cls.file if ctx is not None and ctx.cls else None,
                         outer.line)
    out = Mod(outer.value if outer.value is not None else inner.value, dict(inner.subs),
              outer.each or inner.each, outer.final or inner.final, outer.line or inner.line)
    for k, m in outer.subs.items():
        out.subs[k] = merge(m, inner.subs.get(k))
    return out


def to_mod(m: Optional[A.Modification], ctx) -> Optional[Mod]:
    if m is None:
        return None
    out = Mod(value=(m.value, ctx) if m.value is not None else None, line=m.line)
    for arg in m.args:
        sub = to_mod(arg.mod, ctx) if arg.mod is not None else Mod(line=arg.line)
        sub.each = arg.each
        sub.final = arg.final
        # a.b.c = v is a nested modification
        for name in reversed(arg.name[1:]):
            sub = Mod(subs={name: sub}, line=arg.line)
        key = arg.name[0]
        out.subs[key] = _single(out.subs[key], sub, key, ctx) if key in out.subs else sub
    return out


def _single(a: Mod, b: Mod, name, ctx) -> Mod:
    """Two arguments of one modification that start with the same name, merged: they shall
    not modify the same element or attribute (7.2.4), e.g. ``a(x = 1, x = 2)`` or
    ``a(b.c = 1, b(c = 2))``."""
    if a.value is not None and b.value is not None:
        raise ModelError(f"'{name}' is modified twice in one modification (MLS 7.2.4 Single "
                         "Modification)", ctx.cls.file if ctx is not None and ctx.cls else None,
                         b.line or a.line)
    out = Mod(a.value if a.value is not None else b.value, dict(a.subs), a.each or b.each,
              a.final or b.final, a.line or b.line)
    for k, m in b.subs.items():
        out.subs[k] = _single(out.subs[k], m, f"{name}.{k}", ctx) if k in out.subs else m
    return out


# ================================================================= flattener
class Flattener:
    def __init__(self, lib: Library, model_name: str):
        self.lib = lib
        self.cls = lib.find(model_name)
        if self.cls.kind not in ("model", "block", "class"):
            raise ModelError(f"{model_name} is a {self.cls.kind}, not a model or block",
                             self.cls.file, self.cls.line)
        if "partial" in self.cls.prefixes:
            raise ModelError(f"{model_name} is partial and cannot be simulated",
                             self.cls.file, self.cls.line)
        self.fm = FlatModel(model_name)
        self.fm.file = self.cls.file
        self.fm.description = self.cls.description
        self.eq_sources = []        # (eq AST, ctx, initial?)
        self.alg_sources = []       # (statements, ctx, initial?)
        self.connects = []          # (a Ref, b Ref, ctx)
        self._declarations = {}     # (id(instance), name) -> (Component, type, Mod, protected)
        self.removed = set()        # (id(instance), name) of conditional components removed
        self.conditional = set()    # id() of the Instances and FlatVars declared with 'if'
        self.strings = []           # StringVar of every String component

    # ------------------------------------------------------------ instantiate
    def run(self) -> FlatModel:
        top = Instance("", self.cls, None, "")
        self.top = top
        self.instantiate_into(top, self.cls, None, is_top=True)
        self.connects = [(eq, ctx) for eq, ctx in self.connects
                         if not (self.is_removed(eq.a, ctx) or self.is_removed(eq.b, ctx))]
        semantics.check(self)
        self.fm.experiment = self.experiment_annotation(self.cls)
        ev = Evaluator(self)
        self.evaluator = ev
        self.process_connections(ev)
        for eq, ctx, initial in self.eq_sources:
            ev.equation(eq, ctx, initial)
        for stmts, ctx, initial in self.alg_sources:
            if initial:
                raise UnsupportedConstruct("initial algorithm", ctx.cls.file, stmts[0].line
                                           if stmts else 0, "use initial equation")
            ev.model_algorithm(stmts, ctx)
        self.binding_equations(ev)
        self.check_strings()
        if all(v.hidden or v.size == 0 for v in self.fm.vars):
            self.independent_variable()
        return self.fm

    def independent_variable(self):
        """A model without variables (only asserts, say) still needs one ScalarVariable in
        modelDescription.xml (FMI 2.0 schema): it declares the independent variable, time
        (causality "independent", section 2.2.7), kept equal to the time in its slot so
        that fmi2GetReal reads it."""
        v = FlatVar("_time", "Real", (), "continuous", "independent",
                    description="independent variable", file=self.cls.file,
                    line=self.cls.line, top_level=True)
        self.fm.add_var(v)      # its symbol is not the symbol of time itself
        del self.fm.var_by_name[v.name]
        v.name = "time"
        self.fm.var_by_name[v.name] = v
        sym = v.symbols.item()
        self.fm.equations.append(Equation(sym, TIME, v.file, v.line, explicit=sym,
                                          label="independent variable"))

    def experiment_annotation(self, cls):
        out = {}
        ann = cls.annotation
        if ann is None:
            return out
        for arg in ann.args:
            if arg.name == ["experiment"] and arg.mod is not None:
                for sub in arg.mod.args:
                    if sub.mod is not None and sub.mod.value is not None:
                        try:
                            out[sub.name[0]] = float(const_value(sub.mod.value))
                        except Exception:
                            raise ModelError(f"experiment annotation {sub.name[0]} must be a "
                                             "number", cls.file, sub.line)
        return out

    def resolve_type(self, type_ref, scope_cls, line, inst=None):
        """Follow short class definitions; return (base, mod, prefixes, dims).

        ``inst``: the instance the declaration belongs to. The modifier of a short class
        is resolved where the short class is written (4.5.1: ``model Load = Resistor(R =
        R)`` inside model A sets R from A): in the instance of its enclosing class when
        that is ``inst`` or one of its parents, else among constants."""
        t = self.lib.lookup(type_ref, scope_cls, line, scope_cls.file if scope_cls else "")
        mods, prefixes, dims = None, set(), []
        chain = 0
        while not isinstance(t, str):
            if t.short_base is not None:
                ctx = Ctx(self._instance_of(inst, t.parent), t)
                mods = merge(mods, to_mod(t.short_mod, ctx))
                prefixes |= t.short_prefixes
                # type M = R3[2] with type R3 = Real[3] is Real[2, 3] (section 10.1)
                dims = dims + list(t.short_dims)
                t = self.lib.lookup(t.short_base, t.parent, t.line, t.file)
            elif self._type_extension(t) is not None:
                # 'connector C extends Real(...); end C;' is a type like 'C = Real(...)'
                ext = self._type_extension(t)
                mods = merge(mods, to_mod(ext.mod, Ctx(self._instance_of(inst, t), t)))
                t = self.lib.lookup(ext.name, t, ext.line, t.file, extends_of=t)
            else:
                break
            chain += 1
            if chain > 50:
                raise ModelError("cyclic short class definition", line=line)
        return t, mods, prefixes, dims

    def _type_extension(self, t):
        """The extends-clause of a class whose only content is one public extends of a
        type (Real, Integer, Boolean or a class ending in one, section 4.5.1 'Combining Base
        Classes and Other Elements'), else None."""
        if t.short_base is not None or len(t.extends) != 1 or t.components or \
                t.equations or t.initial_equations or t.algorithms or t.initial_algorithms \
                or getattr(t.extends[0], "protected", False):
            return None
        c, seen = t, set()
        while not isinstance(c, str) and id(c) not in seen:
            seen.add(id(c))
            if c.short_base is not None:
                ref, scope, ext_of = c.short_base, c.parent, None
            elif len(c.extends) == 1 and not c.components:
                ref, scope, ext_of = c.extends[0].name, c, c
            else:
                return None
            try:
                c = self.lib.lookup(ref, scope, 0, c.file, extends_of=ext_of)
            except ModelError:
                return None
        return t.extends[0] if isinstance(c, str) else None

    def _instance_of(self, inst, cls):
        """The instance among ``inst`` and its parents whose class is ``cls`` or extends it."""
        while inst is not None:
            if inst.cls is not None and self._inherits(inst.cls, cls, set()):
                return inst
            inst = inst.parent
        return None

    def _inherits(self, cls, base, seen):
        if cls is base:
            return True
        if id(cls) in seen:
            return False
        seen.add(id(cls))
        for ext in cls.extends:
            try:
                b = self.lib.lookup(ext.name, cls, ext.line, cls.file, extends_of=cls)
            except ModelError:
                continue
            if not isinstance(b, str) and self._inherits(b, base, seen):
                return True
        return False

    def instantiate_into(self, inst: Instance, cls, mods: Optional[Mod], is_top=False,
                         _depth=0):
        if _depth > 30:
            raise ModelError("extends nesting too deep (cycle?)", cls.file, cls.line)
        if cls.short_base is not None:
            base, smod, _, sdims = self.resolve_type(A.Ref([(cls.name, [])]), cls.parent,
                                                     cls.line, inst)
            if isinstance(base, str):
                raise ModelError(f"{cls.name} is a type, not a model", cls.file, cls.line)
            if sdims:
                raise UnsupportedConstruct(f"array class {cls.name} (an array of components)",
                                           cls.file, cls.line)
            before = set(inst.members)
            self.instantiate_into(inst, base, merge(mods, smod), is_top, _depth + 1)
            self.check_modifier_targets(smod, set(inst.members) - before, base, cls.file)
            return
        for ext in cls.extends:
            base = self.lib.lookup(ext.name, cls, ext.line, cls.file, extends_of=cls)
            if isinstance(base, str):
                raise UnsupportedConstruct(f"extends {base}", cls.file, ext.line)
            emod = to_mod(ext.mod, Ctx(inst, cls))
            before = set(inst.members)
            self.instantiate_into(inst, base, merge(mods, emod), is_top, _depth + 1)
            # extends A(x = 1): x is an element of A (7.2)
            self.check_modifier_targets(emod, set(inst.members) - before, base, cls.file)
        ctx = Ctx(inst, cls)
        for comp in cls.components:
            cmods = merge(mods.subs.get(comp.name) if mods else None, to_mod(comp.mod, ctx))
            self.component(inst, cls, comp, cmods, is_top)
        for eq in cls.equations:
            self.collect_equation(eq, ctx, False)
        for eq in cls.initial_equations:
            self.collect_equation(eq, ctx, True)
        for stmts in cls.algorithms:
            self.alg_sources.append((stmts, ctx, False))
        for stmts in cls.initial_algorithms:
            self.alg_sources.append((stmts, ctx, True))
        if cls is inst.cls:
            self.check_modifier_targets(mods, set(inst.members), cls, cls.file)

    def check_modifier_targets(self, mod, members, cls, file):
        """Every element a modification of ``cls`` names must be one of its elements
        ``members`` (7.2); a modification of a local class, ``A(B(x = 4))`` with B a class
        of A, is valid Modelica not translated (it would otherwise be lost)."""
        if mod is None:
            return
        for k, m in mod.subs.items():
            if k in members or k in _ATTRS or any(
                    c.name == k and c.condition is not None for c in cls.components):
                continue        # (a modifier of a removed conditional component, 4.4.5)
            if self.lib.member_class(cls, k) is not None:
                raise UnsupportedConstruct(f"modification of the class {k} declared in "
                                           f"{cls.full_name}", file, m.line or cls.line)
            close = _close(k, members)
            raise ModelError(f"modifier for unknown element '{k}' of {cls.full_name}"
                             + (f" (did you mean {close}?)" if close else ""),
                             file, m.line or cls.line)

    def collect_equation(self, eq, ctx, initial):
        if isinstance(eq, A.EqConnect):
            if initial:
                raise ModelError("connect in an initial equation", ctx.cls.file, eq.line)
            self.connects.append((eq, ctx))
        elif isinstance(eq, A.EqFor) and any(isinstance(e, A.EqConnect) for e in eq.body):
            raise UnsupportedConstruct("connect inside a for-equation", ctx.cls.file, eq.line)
        else:
            self.eq_sources.append((eq, ctx, initial))

    def component(self, inst, cls, comp, cmods, is_top):
        if comp.condition is not None and not self.condition_holds(inst, cls, comp):
            self.removed.add((id(inst), comp.name))
            return
        before = dict(inst.members)
        self._component(inst, cls, comp, cmods, is_top)
        if comp.condition is not None and comp.name not in before and comp.name in inst.members:
            self.conditional.add(id(inst.members[comp.name]))

    def string_var(self, inst, cls, comp, cmods, path, dims, prefixes):
        """A String component: kept out of the flat model, its value found at export."""
        if dims:
            raise UnsupportedConstruct("array of String variables", cls.file, comp.line)
        variability = ("constant" if "constant" in prefixes else
                       "parameter" if "parameter" in prefixes else "discrete")
        if prefixes & {"input", "output"}:
            raise UnsupportedConstruct(f"String {'input' if 'input' in prefixes else 'output'} "
                                       f"{path}", cls.file, comp.line)
        sv = StringVar(path, variability, cls.file, comp.line,
                       cmods.value if cmods is not None else None)
        for k, m in (cmods.subs.items() if cmods is not None else ()):
            if k not in ("start", "quantity", "fixed"):
                raise ModelError(f"'{k}' is not an attribute of String (variable {path})",
                                 cls.file, m.line or comp.line)
        self.strings.append(sv)
        inst.members[comp.name] = sv

    def check_strings(self):
        """Each String variable has one value: a binding or one equation (8.4), unless it is
        a parameter (its start value, "" by default) or assigned in a when-clause."""
        for sv in self.strings:
            n = len(sv.defs) + (sv.binding is not None)
            if sv.variability == "constant" and sv.binding is None:
                raise ModelError(f"constant {sv.name} has no value (MLS 4.5.1 Constants)",
                                 sv.file, sv.line)
            if sv.variability == "discrete" and not sv.changing and n == 0:
                raise ModelError(f"the String variable {sv.name} has no equation", sv.file,
                                 sv.line)
            if n > 1 or (sv.changing and n):
                raise ModelError(f"the String variable {sv.name} is defined by more than one "
                                 "equation", sv.file, sv.line)

    def condition_holds(self, inst, cls, comp):
        """The condition of ``Real x if b`` (section 4.4.5): a scalar Boolean parameter
        expression, evaluated when the model is exported; a component whose condition is false
        is removed, with the connect-equations that name it."""
        ctx = Ctx(inst, cls)
        why = "(MLS 4.4.5 Conditional Component Declaration)"
        try:
            val = Evaluator(self, quiet=True).value(comp.condition, ctx)
        except ModelError as e:
            if "unknown name" in str(e):
                raise UnsupportedConstruct(f"condition of {comp.name} that refers to an element "
                                           f"declared after it ({e})", cls.file, comp.line)
            raise
        if isinstance(val, np.ndarray):
            raise ModelError(f"the condition of {comp.name} is an array: it must be a scalar "
                             f"Boolean expression {why}", cls.file, comp.line)
        if not self.evaluable(val):
            raise ModelError(f"the condition of {comp.name} is not a parameter expression "
                             f"{why}", cls.file, comp.line)
        val = self.substitute_params(val, cls.file, comp.line)
        if val not in (sp.true, sp.false):
            raise ModelError(f"the condition of {comp.name} is not a Boolean expression {why}",
                             cls.file, comp.line)
        return val == sp.true

    def is_removed(self, ref, ctx):
        """Whether the connector reference ``ref`` names a removed conditional component."""
        obj = ctx.inst
        for name, _ in ref.parts:
            if (id(obj), name) in self.removed:
                return True
            obj = obj.members.get(name) if isinstance(obj, Instance) else None
        return False

    def _component(self, inst, cls, comp, cmods, is_top):
        path = f"{inst.path}.{comp.name}" if inst.path else comp.name
        base, tmods, tprefixes, tdims = self.resolve_type(comp.type_name, cls, comp.line,
                                                          inst)
        decl = (comp, base, cmods, comp.name in cls.protected_names)
        if comp.name in inst.members:
            # 7.1: an element inherited twice (or inherited and declared) is kept once when
            # the declarations are identical; otherwise the model is incorrect
            if _same_declaration(self._declarations.get((id(inst), comp.name)), decl):
                return
            raise ModelError(f"duplicate element '{comp.name}' (two declarations that are not "
                             "identical, section 7.1)", cls.file, comp.line)
        self._declarations[(id(inst), comp.name)] = decl
        prefixes = comp.prefixes | tprefixes
        dims_ast = comp.dims + tdims      # R3 b[1] with R3 = Real[3]: b is 1x3 (10.1)
        ctx = Ctx(inst, cls)
        dims = tuple(self.dim_size(d, ctx, cls.file, comp.line, cmods, k)
                     for k, d in enumerate(dims_ast))
        semantics.check_dims(dims, cls.file, comp.line)
        enum = base if enumeration_of(base) else None
        if enum is not None:        # an enumeration variable is coded as its ordinal (4.9.5)
            base = "Integer"
        if isinstance(base, str):
            if base == "String":
                self.string_var(inst, cls, comp, cmods, path, dims, prefixes)
                return
            mods = merge(cmods, tmods)
            # Integer and Boolean variables are discrete-time whatever their prefix (3.8.4):
            # 'discrete Integer n = e' is solved from its equation like 'Integer n = e' (the
            # analysis makes every variable assigned in a when-clause discrete)
            variability = ("constant" if "constant" in prefixes else
                           "parameter" if "parameter" in prefixes else
                           "discrete" if "discrete" in prefixes and base == "Real" else
                           "continuous")
            causality = ("input" if "input" in prefixes else
                         "output" if "output" in prefixes else "local")
            v = FlatVar(path, base, dims, variability, causality, "flow" in prefixes,
                        description=comp.description, file=cls.file, line=comp.line,
                        protected=comp.name in cls.protected_names, top_level=is_top)
            v.enum = enum
            if mods is not None:
                if mods.value is not None:
                    v.binding = mods.value
                for k, m in mods.subs.items():
                    if k not in _ATTRS:
                        raise ModelError(f"'{k}' is not an attribute of "
                                         f"{enum.name if enum is not None else base} "
                                         f"(variable {path})", cls.file, m.line or comp.line)
                    if m.value is not None:
                        v.attrs[k] = m.value
            if enum is not None and "start" not in v.attrs:
                # the fallback value of an enumeration is its min bound (4.9.5.1)
                v.attrs["start"] = v.attrs.get("min") or (A.Ref(
                    [(n, []) for n in enum.full_name.split(".")] +
                    [(enum.enum_literals[0][0], [])], True, line=comp.line), ctx)
            self.fm.add_var(v)
            inst.members[comp.name] = v
            return
        if dims:
            raise UnsupportedConstruct(f"array of components ({comp.name})", cls.file,
                                       comp.line, "declare the components one by one")
        up = inst
        while up is not None:
            if up.cls is base:
                raise ModelError(f"{comp.name} is a component of class {base.full_name} inside "
                                 f"an instance of that class: the model would contain itself "
                                 "without end", cls.file, comp.line)
            up = up.parent
        child = Instance(comp.name, base, inst, path)
        inst.members[comp.name] = child
        # the modifiers of short class definitions (class B = A(x = 3)) apply below the
        # component's own (outer over inner, 7.2.4)
        self.instantiate_into(child, base, merge(cmods, tmods))
        # inputs/outputs of a top-level connector component act like top-level vars
        if is_top and base.kind == "connector":
            for m in _walk_vars(child):
                m.top_level = True

    def dim_size(self, d, ctx, file, line, cmods, k):
        """The size of dimension ``k`` written ``d`` in a declaration: ``:`` takes it from the
        binding (``Real x[:] = {1, 2}``, section 10.1), an enumeration type or Boolean has one
        element per value (``Real x[E]``, section 10.1), else an Integer expression."""
        if isinstance(d, A.Colon):
            src = cmods.value if cmods is not None else None
            for attr in ("start", "min", "max", "nominal", "fixed"):
                if src is None and cmods is not None and attr in cmods.subs and \
                        not cmods.subs[attr].each:
                    src = cmods.subs[attr].value
            if src is None and ctx.cls is not None and "expandable" in ctx.cls.prefixes:
                raise UnsupportedConstruct("dimension ':' of an element of an expandable "
                                           "connector (sized by its connections)", file, line)
            if src is None:
                raise ModelError(f"dimension {k + 1} is ':' but the declaration has no binding "
                                 "and no array attribute to take its size from (MLS 10.1 "
                                 "Array Declarations: the size cannot be determined from other "
                                 "equations)", file, line)
            expr, bctx = src
            try:
                val = Evaluator(self, quiet=True).value(expr, bctx)
            except ModelError as e:
                raise UnsupportedConstruct(f"dimension ':' whose size needs the binding "
                                           f"evaluated before its elements are declared ({e})",
                                           file, line)
            shp = np.shape(val)
            if k >= len(shp):
                raise ModelError(f"dimension {k + 1} is ':' but the binding has {len(shp)} "
                                 "dimensions", file, line)
            return shp[k]
        n = self.type_dim(d, ctx)
        if n is not None:
            return n
        return self.eval_int(d, ctx, file, line)

    def type_dim(self, d, ctx):
        """The number of values of the type a dimension ``d`` names (an enumeration type, or
        Boolean), else None."""
        if not isinstance(d, A.Ref) or any(s for _, s in d.parts):
            return None
        if d.dotted == "Boolean" and not (isinstance(ctx.inst, Instance) and
                                          "Boolean" in ctx.inst.members):
            return 2
        try:
            t = self.resolve_type(A.Ref([(n, []) for n, _ in d.parts], d.global_,
                                        line=d.line), ctx.cls, d.line)[0]
        except ModelError:
            return None
        if t == "Boolean":          # type B = Boolean; Real x[B]
            return 2
        return len(t.enum_literals) if enumeration_of(t) else None

    def eval_int(self, expr, ctx, file, line):
        val = Evaluator(self, quiet=True).scalar(expr, ctx)
        val = self.param_value(val, file, line)
        if val != int(val):
            raise ModelError(f"array size must be an integer, got {val}", file, line)
        return int(val)

    def param_value(self, expr, file, line):
        """Value of an expression of parameters, using their bindings (for sizes)."""
        expr = self.substitute_params(expr, file, line)
        if expr in (sp.true, sp.false):      # a Boolean parameter: 1 or 0, as stored
            return float(expr == sp.true)
        try:
            return float(expr)
        except TypeError:
            raise ModelError(f"cannot evaluate '{expr}' when flattening", file, line)

    def param_condition(self, expr, file, line):
        """True/False of a Boolean expression of parameters and constants (an evaluable
        condition, section 8.3.4): its parameters become structural."""
        expr = self.substitute_params(expr, file, line)
        if expr in (sp.true, sp.false):
            return expr == sp.true
        raise ModelError(f"cannot evaluate the condition '{expr}' when flattening", file, line)

    def evaluable(self, expr):
        """Whether ``expr`` depends only on parameters and constants with values known at
        export (not on variables, time, events, or parameters computed by initial
        equations)."""
        expr = sp.sympify(expr)
        if isinstance(expr, bool) or expr in (sp.true, sp.false):
            return True
        for s in expr.free_symbols:
            if s not in self.fm.sym_info:
                return False
            v, _ = self.fm.sym_info[s]
            if v.variability not in ("parameter", "constant") or _fixed_false(v):
                return False
        return not expr.atoms(sp.Indexed)

    def substitute_params(self, expr, file, line):
        """``expr`` with every parameter and constant replaced by its value (recursively);
        those parameters become structural."""
        expr = sp.sympify(expr)
        for _ in range(50):
            syms = [s for s in expr.free_symbols if s in self.fm.sym_info]
            if not syms:
                break
            subs = {}
            for s in syms:
                v, k = self.fm.sym_info[s]
                if v.variability not in ("parameter", "constant"):
                    raise ModelError(f"array size depends on the variable {v.name}", file, line)
                if _fixed_false(v):
                    raise ModelError(f"parameter {v.name} (fixed = false) is computed at "
                                     "initialization and cannot be used when the model is "
                                     "exported", file, line)
                self.fm.structural_params.add(v.name)
                subs[s] = self.binding_value(v, k)
            expr = expr.subs(subs)
        return expr

    def binding_value(self, v, k):
        src = v.binding or v.attrs.get("start")
        if src is None:
            return sp.false if v.type == "Boolean" else sp.Integer(0)
        val = Evaluator(self, quiet=True).value(*src)
        arr = np.asarray(val, dtype=object)
        return arr.reshape(-1)[k] if arr.ndim else arr.item()

    # ----------------------------------------------------------- parameters
    def binding_equations(self, ev):
        """Declaration equations ``Real x = e`` of non-parameters become equations."""
        for v in list(self.fm.vars):
            if v.binding is None or v.variability in ("parameter", "constant"):
                continue
            expr, ctx = v.binding
            rhs = ev.value(expr, ctx)
            ev.add_array_equation(v.symbols, rhs, v.file, v.line, ctx, initial=False,
                                  explicit=True)

    # ---------------------------------------------------------- connections
    def process_connections(self, ev):
        parent = {}

        def find(x):
            while parent.get(x, x) is not x:
                x = parent[x]
            return x

        def union(a, b):
            ra, rb = find(a), find(b)
            if ra is not rb:
                parent[ra] = rb

        sign = {}           # (symbol) -> +1 inside, -1 outside, for flow
        flows = set()
        connected = set()
        for eq, ctx in self.connects:
            pa = self.connector_leaves(eq.a, ctx)
            pb = self.connector_leaves(eq.b, ctx)
            if len(pa) != len(pb) or [n for n, *_ in pa] != [n for n, *_ in pb]:
                raise ModelError(f"connect({eq.a.dotted}, {eq.b.dotted}): the connectors do not "
                                 "match", ctx.cls.file, eq.line)
            for (na, sa, fa, oa), (nb, sb, fb, ob) in zip(pa, pb):
                if fa != fb:
                    raise ModelError(f"connect({eq.a.dotted}, {eq.b.dotted}): '{na}' is flow on "
                                     "one side only", ctx.cls.file, eq.line)
                for x, y in zip(sa, sb):
                    union(x, y)
                    connected.add(x)
                    connected.add(y)
                    if fa:
                        flows.add(x)
                        flows.add(y)
                        sign[x] = -1 if oa else 1
                        sign[y] = -1 if ob else 1
        groups = {}
        for s in connected:
            groups.setdefault(find(s), []).append(s)
        for root, members in groups.items():
            members.sort(key=lambda s: self.fm.vr_of(s))
            v0, _ = self.fm.sym_info[members[0]]
            if members[0] in flows:
                total = sum(sign[s] * s for s in members)
                self.fm.equations.append(Equation(total, sp.Integer(0), v0.file, v0.line,
                                                  label="connect (flow sum)"))
            else:
                for s in members[1:]:
                    self.fm.equations.append(Equation(members[0], s, v0.file, v0.line,
                                                      label="connect"))
        # unconnected flow variables carry no torque/current
        for v in self.fm.vars:
            if v.flow:
                for s in v.symbols.reshape(-1):
                    if s not in connected:
                        self.fm.equations.append(Equation(s, sp.Integer(0), v.file, v.line,
                                                          label="unconnected flow"))

    def connector_leaves(self, ref, ctx):
        """[(leaf name, [symbols], is_flow, is_outside)] of a connector reference."""
        obj = ctx.inst
        outside = len(ref.parts) == 1
        for k, (name, subs) in enumerate(ref.parts):
            if not isinstance(obj, Instance) or name not in obj.members:
                raise ModelError(f"connect: unknown connector '{ref.dotted}'", ctx.cls.file,
                                 ref.line)
            obj = obj.members[name]
            if subs:
                if not isinstance(obj, FlatVar):
                    raise UnsupportedConstruct("subscripted connector component", ctx.cls.file,
                                               ref.line)
                syms = self.evaluator.subscript(obj.symbols, subs, ctx, obj)
                return [("", list(np.asarray(syms, dtype=object).reshape(-1)), obj.flow,
                         outside)]
        if isinstance(obj, FlatVar):
            return [("", list(obj.symbols.reshape(-1)), obj.flow, outside)]
        if not obj.is_connector:
            raise ModelError(f"connect: '{ref.dotted}' is not a connector", ctx.cls.file, ref.line)
        out = []
        for name, m in obj.members.items():
            if isinstance(m, FlatVar):
                out.append((name, list(m.symbols.reshape(-1)), m.flow, outside))
            else:
                raise UnsupportedConstruct("hierarchical connector", ctx.cls.file, ref.line)
        return out


def _same_ast(a, b):
    """Structural equality of AST values, ignoring line numbers."""
    if type(a) is not type(b):
        return False
    if isinstance(a, A.ClassDef):
        return a is b
    if isinstance(a, A.Node):
        return all(_same_ast(getattr(a, f), getattr(b, f))
                   for f in a.__dataclass_fields__ if f != "line")
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(_same_ast(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same_ast(a[k], b[k]) for k in a)
    return a == b


def _same_mod(a, b):
    if a is None or b is None:
        return a is b
    return (_same_ast(a.value[0] if a.value else None, b.value[0] if b.value else None)
            and a.each == b.each and a.final == b.final and a.subs.keys() == b.subs.keys()
            and all(_same_mod(a.subs[k], b.subs[k]) for k in a.subs))


def _same_declaration(a, b):
    """Two declarations of one name are identical: same type, prefixes, dimensions,
    modifiers and protection (7.1)."""
    if a is None or b is None:
        return False
    (ca, ta, ma, pa), (cb, tb, mb, pb) = a, b
    return (ta is tb or (isinstance(ta, str) and ta == tb)) and pa == pb and \
        _same_ast(ca.dims, cb.dims) and ca.prefixes == cb.prefixes and _same_mod(ma, mb) and \
        _same_ast(ca.type_name, cb.type_name)


def _fixed_false(v):
    f = v.attrs.get("fixed")
    return f is not None and isinstance(f[0], A.Bool) and not f[0].value


def _walk_vars(inst):
    for m in inst.members.values():
        if isinstance(m, FlatVar):
            yield m
        else:
            yield from _walk_vars(m)


def _close(name, options):
    import difflib
    return ", ".join(difflib.get_close_matches(name, list(options), n=3))


def enumeration_of(t):
    """Whether the class ``t`` is an enumeration type (``type E = enumeration(...)``)."""
    return getattr(t, "enum_literals", None) is not None


def const_value(e):
    if isinstance(e, A.Num):
        return e.value
    if isinstance(e, A.Bool):
        return e.value
    if isinstance(e, A.UnOp) and e.op == "-":
        return -const_value(e.operand)
    if isinstance(e, A.Str):
        return e.value
    raise ValueError("not a literal")


def flatten(lib: Library, model_name: str) -> FlatModel:
    """Instantiate ``model_name`` from ``lib`` and return its flat model."""
    return Flattener(lib, model_name).run()
