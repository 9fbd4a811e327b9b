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
from . import statements as S
from .errors import ModelError, UnsupportedConstruct
from .evaluation.common import _refs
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
    redecl: Any = None           # (new declaration AST, ctx) of a redeclaration (7.3)
    constraint: Any = None       # (constraining-clause (Ref, Modification), ctx)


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
    if outer.redecl is not None and inner.redecl is not None:
        # a redeclaration replaces an earlier one: of that one only its constraining type
        # stays (7.3.2: modifiers of the replaced declaration are not inherited); a
        # redeclaration without 'replaceable' cannot be redeclared again with another type
        new, old = outer.redecl[0], inner.redecl[0]
        if not old.replaceable and not (isinstance(new, A.Component) and
                                        isinstance(old, A.Component) and
                                        _same_ast(new.type_name, old.type_name)):
            ctx = outer.redecl[1]
            raise ModelError(f"{new.name} was redeclared without 'replaceable' and cannot be "
                             "redeclared again (MLS 7.3.4 Restrictions on Redeclarations)",
                             ctx.cls.file if ctx is not None and ctx.cls else None,
                             outer.line or new.line)
        return _replace(outer, constraint=outer.constraint or inner.constraint)
    out = Mod(outer.value if outer.value is not None else inner.value, dict(inner.subs),
              outer.each or inner.each, outer.final or inner.final, outer.line or inner.line,
              outer.redecl or inner.redecl, outer.constraint or inner.constraint)
    for k, m in outer.subs.items():
        out.subs[k] = merge(m, inner.subs.get(k))
    return out


def _replace(m: Mod, **kw) -> Mod:
    out = Mod(m.value, dict(m.subs), m.each, m.final, m.line, m.redecl, m.constraint)
    for k, v in kw.items():
        setattr(out, k, v)
    return out


def to_mod(m: Optional[A.Modification], ctx) -> Optional[Mod]:
    if m is None:
        return None
    out = Mod(value=(m.value, ctx) if m.value is not None else None, line=m.line)
    for arg in m.args:
        if arg.redeclare is not None:
            sub = redeclaration_mod(arg.redeclare, ctx, arg.line)
        else:
            sub = to_mod(arg.mod, ctx) if arg.mod is not None else Mod(line=arg.line)
        sub.each = arg.each
        sub.final = arg.final
        # a.b.c = v is a nested modification
        for name in reversed(arg.name[1:]):
            sub = Mod(subs={name: sub}, line=arg.line)
        key = arg.name[0]
        out.subs[key] = _single(out.subs[key], sub, key, ctx) if key in out.subs else sub
    return out


def redeclaration_mod(new, ctx, line) -> Mod:
    """The Mod of a redeclaration ``redeclare B b(x = 1)`` / ``redeclare model M = B``
    written in ``ctx`` (its class is the scope where the new declaration's names are looked
    up): the new declaration's own modifiers, the declaration and its constraining clause."""
    if isinstance(new, A.ClassDef):
        if new.parent is None:
            new.parent = ctx.cls
        sub = Mod(line=line)
    else:
        sub = to_mod(new.mod, ctx) if new.mod is not None else Mod(line=line)
    sub.redecl = (new, ctx)
    sub.constraint = (new.constraint, ctx) if new.constraint is not None else None
    return sub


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
        self._outers = []           # outer components, resolved when the tree is complete
        self._made_inners = {}      # name -> type of an inner added at the top (5.4)
        self._lexical = []          # (instance, class) whose names are checked (5.3)
        self._function_classes = {}     # id(function) -> its flattened function class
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
        self.resolve_outers()
        self.check_record_connectors()
        for inst, cls in self._lexical:
            self.check_lexical_names(inst, cls)
        semantics.check(self)
        self.fm.experiment = self.experiment_annotation(self.cls)
        ev = Evaluator(self)
        self.evaluator = ev
        self.process_connections(ev)
        for eq, ctx, initial in self.eq_sources:
            for e in self.record_equations(eq, ctx):
                ev.equation(e, ctx, initial)
        for stmts, ctx, initial in self.alg_sources:
            if initial:
                raise UnsupportedConstruct("initial algorithm", ctx.cls.file, stmts[0].line
                                           if stmts else 0, "use initial equation")
            ev.model_algorithm(stmts, ctx)
        self.binding_equations(ev)
        self.check_discrete_reals()
        self.check_strings()
        if all(v.hidden or v.size == 0 for v in self.fm.vars):
            self.independent_variable()
        return self.fm

    def check_discrete_reals(self):
        """4.5.3: a Real declared discrete is assigned in a when-clause (an equation or a
        when-statement), not by a binding or an equation outside one."""
        written = set(self.fm.when_writer)
        for b in self.fm.event_blocks:
            written |= set(b.writes)
        for v in self.fm.vars:
            if v.type == "Real" and v.variability == "discrete" and not v.hidden and \
                    not set(v.symbols.reshape(-1)) <= written:
                raise ModelError(f"the discrete Real {v.name} is not assigned in a when-clause "
                                 "(MLS 4.5.3 Discrete-Time Variables)", v.file, v.line)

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
        if cls is base or (cls.origin is not None and cls.origin is base):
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
        cls = self.redeclared_classes(inst, cls, mods)
        for k, c in cls.classes.items():
            if {"inner", "outer"} & c.prefixes:
                raise UnsupportedConstruct(f"{' '.join(sorted({'inner', 'outer'} & c.prefixes))} "
                                           f"class {k}", c.file or cls.file, c.line,
                                           "use a replaceable class")
        for k, c in cls.classes.items():
            if c.constraint is not None and c.parent is (cls.origin or cls):
                self.check_class_constraint(c, c.constraint[0], cls, cls.file, c.line,
                                            f"the class {k}")
        elements = self.element_redeclarations(inst, cls)
        for ext in cls.extends:
            base = self.lib.lookup(ext.name, cls, ext.line, cls.file, extends_of=cls)
            if isinstance(base, str):
                raise UnsupportedConstruct(f"extends {base}", cls.file, ext.line)
            if (base.replaceable or base.redeclare) and not cls.class_extends:
                raise ModelError(f"{cls.name} extends the replaceable class {base.full_name}: "
                                 "a base class must be transitively non-replaceable (MLS 7.1.4 "
                                 "Require Transitively Non-Replaceable)", cls.file, ext.line)
            emod = to_mod(ext.mod, Ctx(inst, cls))
            before = set(inst.members)
            self.instantiate_into(inst, base, merge(mods, merge(elements, emod)), is_top,
                                  _depth + 1)
            # extends A(x = 1): x is an element of A (7.2)
            self.check_modifier_targets(emod, set(inst.members) - before, base, cls.file)
        ctx = Ctx(inst, cls)
        for comp in cls.components:
            if comp.redeclare:          # an element redeclaration, placed by the extends
                self.check_element_redeclaration(inst, cls, comp)
                continue
            sub = mods.subs.get(comp.name) if mods else None
            if sub is not None and sub.redecl is not None:
                self.redeclared_component(inst, cls, comp, sub, ctx, is_top)
                continue
            cmods = merge(self.record_level(sub, comp, cls, inst),
                          self.record_level(to_mod(comp.mod, ctx), comp, cls, inst))
            if "final" in comp.prefixes and sub is not None and \
                    (sub.value is not None or sub.subs):
                raise ModelError(f"the final element {comp.name} of {cls.full_name} is modified "
                                 "(MLS 7.2.6 Final Element Modification Prevention)",
                                 _mod_file(sub, cls), sub.line or comp.line)
            if comp.constraint is not None:
                self.check_component_constraint(comp.type_name, cls, comp.constraint[0], cls,
                                                cls.file, comp.line, comp.name)
            if comp.constraint is not None and comp.constraint[1] is not None:
                # declaration modifiers override those of the constraining type (7.3.2)
                cmods = merge(cmods, to_mod(comp.constraint[1], ctx))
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
        self._lexical.append((inst, cls))

    def check_lexical_names(self, inst, cls):
        """Names in the bindings and equations of ``cls`` are looked up from ``cls`` (5.3,
        7.1): an element only the class extending ``cls`` declares is not visible there."""
        known = self._declared_names(cls, 0)
        c = cls.parent
        while c is not None:
            known |= {comp.name for comp in c.components}
            c = c.parent
        nodes = [comp.mod for comp in cls.components if comp.mod is not None] + \
            list(cls.equations)
        for ref in _refs(nodes):
            name = ref.parts[0][0]
            if ref.global_ or name in known or name not in inst.members:
                continue
            raise ModelError(f"'{name}' is not an element of {(cls.origin or cls).full_name} "
                             "(it is declared by a class extending it; names are looked up "
                             "where they are written, MLS 5.3 Static Name Lookup)", cls.file,
                             ref.line)

    def _declared_names(self, cls, depth):
        out = {comp.name for comp in cls.components} | set(cls.classes)
        if depth > 20:
            return out
        bases = [ext.name for ext in cls.extends]
        for ref in bases:
            try:
                base = self.lib.lookup(ref, cls, ref.line, cls.file, extends_of=cls)
            except ModelError:
                continue
            if not isinstance(base, str):
                out |= self._declared_names(base, depth + 1)
        if cls.short_base is not None:
            try:
                base = self.lib.lookup(cls.short_base, cls.parent, cls.line, cls.file)
            except ModelError:
                base = None
            if base is not None and not isinstance(base, str):
                out |= self._declared_names(base, depth + 1)
        return out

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
            if m.redecl is not None and isinstance(m.redecl[0], A.ClassDef) and \
                    self.lib.member_class(cls, k) is not None:
                continue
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

    def component(self, inst, cls, comp, cmods, is_top, type_scope=None):
        if comp.condition is not None and not self.condition_holds(inst, cls, comp):
            self.removed.add((id(inst), comp.name))
            return
        before = dict(inst.members)
        self._component(inst, cls, comp, cmods, is_top, type_scope)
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

    def _component(self, inst, cls, comp, cmods, is_top, type_scope=None):
        path = f"{inst.path}.{comp.name}" if inst.path else comp.name
        if "outer" in comp.prefixes or "inner" in comp.prefixes:
            if self.inner_outer(inst, cls, comp, cmods, is_top, type_scope):
                return
        base, tmods, tprefixes, tdims = self.resolve_type(comp.type_name, type_scope or cls,
                                                          comp.line, inst)
        if not isinstance(base, str) and base.kind == "record" and "operator" in base.prefixes:
            raise UnsupportedConstruct(f"operator record {base.name} (overloaded operators, "
                                       "chapter 14)", cls.file, comp.line,
                                       "use a record and functions")
        if not isinstance(base, str) and base.kind == "record" and cmods is not None and \
                cmods.value is not None:
            cmods = self.record_binding(cmods, base, cls.file, comp.line)
        decl = (comp, base, cmods, comp.name in cls.protected_names)
        if comp.name in inst.members:
            # 7.1: an element inherited twice (or inherited and declared) is kept once when
            # the declarations are identical; otherwise the model is incorrect
            if _same_declaration(self._declarations.get((id(inst), comp.name)), decl):
                return
            raise ModelError(f"duplicate element '{comp.name}' (two declarations that are not "
                             "identical, section 7.1)", cls.file, comp.line)
        self._declarations[(id(inst), comp.name)] = decl
        prefixes = comp.prefixes | tprefixes | inst.record_prefixes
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
        if comp.replaceable and "partial" in base.prefixes:
            raise ModelError(f"{comp.name} is declared of the partial class {base.full_name} "
                             "and not redeclared (MLS 4.4.2 Component Declarations)", cls.file,
                             comp.line)
        up = inst
        while up is not None:
            if up.cls is base:
                raise ModelError(f"{comp.name} is a component of class {base.full_name} inside "
                                 f"an instance of that class: the model would contain itself "
                                 "without end", cls.file, comp.line)
            up = up.parent
        child = Instance(comp.name, base, inst, path)
        inst.members[comp.name] = child
        if base.kind == "record":
            # the type prefixes of a record component apply to its elements (4.4.2.2)
            child.record_prefixes = prefixes & {"parameter", "constant", "discrete", "input",
                                                "output", "flow"}
        # the modifiers of short class definitions (class B = A(x = 3)) apply below the
        # component's own (outer over inner, 7.2.4)
        self.instantiate_into(child, base, merge(cmods, tmods))
        # inputs/outputs of a top-level connector component act like top-level vars
        if is_top and base.kind == "connector":
            for m in _walk_vars(child):
                m.top_level = True

    # ------------------------------------------------- redeclaration (7.3)
    def redeclared_classes(self, inst, cls, mods):
        """``cls`` itself, or a copy of it whose local classes named by class redeclarations
        in ``mods`` (``redeclare model M = B``) are the new classes: lookup from the class
        then finds them, also from the components its base classes declare (the base
        classes receive the same modifications)."""
        if mods is None:
            return cls
        new = {}
        for k, m in mods.subs.items():
            if m.redecl is None or not isinstance(m.redecl[0], A.ClassDef):
                continue
            old = self.lib.member_class(cls, k)
            if old is None or old is m.redecl[0]:
                continue
            self.check_class_redeclaration(cls, old, m)
            new[k] = self._with_constraining_mods(m.redecl[0], old, m)
        if not new:
            return cls
        import copy
        out = copy.copy(cls)
        out.classes = dict(cls.classes)
        out.classes.update(new)
        out.origin = cls.origin or cls
        if inst.cls is cls:
            inst.cls = out
        return out

    def _with_constraining_mods(self, new, old, m):
        """A short class redeclaration ``redeclare model M = B(b = 2)`` with the modifiers
        of the constraining type below its own (7.3.2): those of the constraining clause in
        effect, else those of the original short class declaration."""
        import copy
        if new.short_base is None or new.class_extends:
            return new
        cons = m.constraint[0] if m.constraint is not None else old.constraint
        cmod = cons[1] if cons is not None else old.short_mod
        if cmod is None or not cmod.args:
            return new
        mine = {a.name[0] for a in (new.short_mod.args if new.short_mod else [])}
        out = copy.copy(new)
        out.short_mod = A.Modification(
            [a for a in cmod.args if a.name[0] not in mine] +
            list(new.short_mod.args if new.short_mod else []),
            new.short_mod.value if new.short_mod else None, line=new.line)
        return out

    def check_class_redeclaration(self, cls, old, m):
        new, ctx = m.redecl
        file = ctx.cls.file if ctx is not None and ctx.cls is not None else cls.file
        where = f"{old.name} of {(cls.origin or cls).full_name}"
        if "final" in old.prefixes:
            raise ModelError(f"the final class {where} cannot be redeclared (MLS 7.3.4 "
                             "Restrictions on Redeclarations)", file, m.line or new.line)
        if not old.replaceable and not old.redeclare:
            raise ModelError(f"the class {where} is not replaceable and cannot be redeclared "
                             "(MLS 7.3.4 Restrictions on Redeclarations)", file,
                             m.line or new.line)
        if new.class_extends:
            return
        cons = m.constraint or ((old.constraint, Ctx(None, old.parent))
                                if old.constraint is not None else None)
        if cons is not None:
            self.check_class_constraint(new, cons[0][0], cons[1].cls if cons[1] and
                                        cons[1].cls else cls, file, m.line or new.line, where)
            return
        if len(self._class_dims(new)) != len(self._class_dims(old)):
            raise ModelError(f"the redeclaration of {where} has "
                             f"{len(self._class_dims(new))} array dimensions where the class "
                             f"it replaces has {len(self._class_dims(old))} (MLS 7.3.2 "
                             "Constraining Type)", file, m.line or new.line)
        why = self._not_subtype(new, old, new.parent or cls, cls)
        if why:
            raise ModelError(f"the redeclaration of {where} is not a subtype of the class it "
                             f"replaces: {why} (MLS 7.3.2 Constraining Type)", file,
                             m.line or new.line)

    def check_class_constraint(self, c, cref, cscope, file, line, where):
        """A replaceable class and its constraining type: the type it extends has the number
        of dimensions of the constraining type, and it is a subtype of it (7.3.2)."""
        ctype, _, _, cdims = self.resolve_type(cref, cscope, line)
        own = len(self._class_dims(c)) - len(c.short_dims)
        if own != len(cdims):
            raise ModelError(f"{where}: the class has {own} array dimensions where its "
                             f"constraining type {cref.dotted} has {len(cdims)} (MLS 7.3.2 "
                             "Constraining Type)", file, line)
        why = self._not_subtype(c, ctype, c.parent or cscope, cscope)
        if why:
            raise ModelError(f"{where} is not a subtype of its constraining type "
                             f"{cref.dotted}: {why} (MLS 7.3.2 Constraining Type)", file, line)

    def check_component_constraint(self, ntype_ref, nscope, cref, cscope, file, line, where):
        """A replaceable component's type and its constraining type (7.3.2): same number of
        dimensions of the types (the component's own dimensions aside), a subtype."""
        ntype, _, _, ndims = self.resolve_type(ntype_ref, nscope, line)
        ctype, _, _, cdims = self.resolve_type(cref, cscope, line)
        if len(ndims) != len(cdims):
            raise ModelError(f"{where}: the type {ntype_ref.dotted} has {len(ndims)} array "
                             f"dimensions where the constraining type {cref.dotted} has "
                             f"{len(cdims)} (MLS 7.3.2 Constraining Type)", file, line)
        why = self._not_subtype(ntype, ctype, nscope, cscope)
        if why:
            raise ModelError(f"{where}: {ntype_ref.dotted} is not a subtype of the constraining "
                             f"type {cref.dotted}: {why} (MLS 7.3.2 Constraining Type)", file,
                             line)

    def _class_dims(self, c):
        dims, seen = [], 0
        while not isinstance(c, str) and c.short_base is not None and seen < 50:
            dims += list(c.short_dims)
            c = self.lib.lookup(c.short_base, c.parent, c.line, c.file)
            seen += 1
        return dims

    def _interface(self, t, scope, depth=0):
        """Builtin name, or {public element name: interface} of a class (6.4, simplified:
        names and builtin types of the public components)."""
        if isinstance(t, A.ClassDef):
            t = self.resolve_type(A.Ref([(t.name, [])]), t.parent, t.line)[0] \
                if t.short_base is not None else t
        if isinstance(t, str) or depth > 8:
            return t
        out = {}
        for ext in t.extends:
            try:
                base = self.lib.lookup(ext.name, t, ext.line, t.file, extends_of=t)
            except ModelError:
                continue
            sub = self._interface(base, t, depth + 1)
            if isinstance(sub, dict):
                out.update(sub)
            else:
                return sub
        for comp in t.components:
            if comp.name in t.protected_names:
                continue
            try:
                ct = self.resolve_type(comp.type_name, t, comp.line)[0]
            except ModelError:
                continue
            out[comp.name] = (self._interface(ct, t, depth + 1), len(comp.dims))
        return out

    def _not_subtype(self, a, b, scope_a, scope_b):
        """Why the type ``a`` is not a subtype of ``b`` (6.4), or '' when it is."""
        ia, ib = self._interface(a, scope_a), self._interface(b, scope_b)
        return self._iface_diff(ia, ib)

    def _iface_diff(self, ia, ib):
        if isinstance(ib, str) or isinstance(ia, str):
            if ia != ib:
                return f"{_iface_name(ia)} is not {_iface_name(ib)}"
            return ""
        for k, (sub, nd) in ib.items():
            if k not in ia:
                return f"it has no element '{k}'"
            why = self._iface_diff(ia[k][0], sub)
            if why:
                return f"element '{k}': {why}"
            if ia[k][1] != nd:
                return f"element '{k}' has other array dimensions"
        return ""

    def element_redeclarations(self, inst, cls):
        """The element redeclarations of ``cls`` (``redeclare B b;``, ``redeclare model M =
        B``, ``redeclare model extends M``) as a modification of its base classes."""
        subs = {}
        ctx = Ctx(inst, cls)
        for comp in cls.components:
            if comp.redeclare:
                subs[comp.name] = redeclaration_mod(comp, ctx, comp.line)
        for k, c in cls.classes.items():
            if c.class_extends:
                # without 'redeclare' the class is local: it does not replace the inherited
                # class in the base classes (7.3.1)
                inherited = self.lib.inherited_class(c)
                if inherited is None:
                    raise ModelError(f"class extends {k}: {cls.full_name} inherits no class "
                                     f"{k} (MLS 7.3.1 The class extends Redeclaration "
                                     "Mechanism)", cls.file, c.line)
                if not inherited.replaceable and not inherited.redeclare:
                    raise ModelError(f"class extends {k}: the inherited class {k} is not "
                                     "replaceable (MLS 7.3.1 The class extends Redeclaration "
                                     "Mechanism)", cls.file, c.line)
            if c.redeclare:
                self.check_class_protection(cls, k, c)
                subs[k] = redeclaration_mod(c, ctx, c.line)
        return Mod(subs=subs, line=cls.line) if subs else None

    def check_class_protection(self, cls, k, c):
        """A protected class is not redeclared public, nor a public one protected (7.3.4)."""
        for ext in cls.extends:
            try:
                base = self.lib.lookup(ext.name, cls, ext.line, cls.file, extends_of=cls)
            except ModelError:
                continue
            if isinstance(base, str) or self.lib.member_class(base, k) is None:
                continue
            was = k in base.protected_names or ext.protected
            now = k in cls.protected_names
            if was != now:
                raise ModelError(f"the {'protected' if was else 'public'} class {k} of "
                                 f"{base.full_name} cannot be redeclared "
                                 f"{'public' if was else 'protected'} (MLS 7.3.4 Restrictions "
                                 "on Redeclarations)", cls.file, c.line)
            return

    def check_element_redeclaration(self, inst, cls, comp):
        if comp.name not in inst.members:
            raise ModelError(f"redeclare {comp.name}: {cls.full_name} inherits no element "
                             f"{comp.name} (MLS 7.3 Redeclaration)", cls.file, comp.line)

    def redeclared_component(self, inst, cls, comp, sub, ctx, is_top):
        """The component ``comp`` of ``cls`` replaced by the declaration of a redeclaration
        ``sub`` (7.3): groups of prefixes and the dimensions the new declaration leaves out
        are those of the original; the modifiers of the constraining type (the
        constraining clause, else the original declaration's) apply below the new ones."""
        import dataclasses
        new, nctx = sub.redecl
        file = nctx.cls.file if nctx is not None and nctx.cls is not None else cls.file
        line = sub.line or new.line
        where = f"{comp.name} of {(cls.origin or cls).full_name}"
        rule = "(MLS 7.3.4 Restrictions on Redeclarations)"
        if "final" in comp.prefixes:
            raise ModelError(f"the final element {where} cannot be redeclared {rule}", file, line)
        if "constant" in comp.prefixes:
            raise ModelError(f"the constant {where} cannot be redeclared {rule}", file, line)
        if nctx is not None and nctx.cls is not None and \
                any(c is new for c in nctx.cls.components) and \
                (new.name in nctx.cls.protected_names) != (comp.name in cls.protected_names):
            raise ModelError(f"the {'protected' if comp.name in cls.protected_names else 'public'}"
                             f" element {where} cannot be redeclared "
                             f"{'public' if comp.name in cls.protected_names else 'protected'} "
                             f"{rule}", file, line)
        scope = nctx.cls if nctx is not None and nctx.cls is not None else cls
        ntype = self.resolve_type(new.type_name, scope, line)[0]
        otype = self.resolve_type(comp.type_name, cls, comp.line)[0]
        if not comp.replaceable and not comp.redeclare and ntype is not otype and \
                not (isinstance(ntype, str) and ntype == otype):
            raise ModelError(f"the element {where} is not replaceable and cannot be redeclared "
                             f"with another type {rule}", file, line)
        prefixes = set(new.prefixes) - {"final"}
        for group in ({"flow", "stream"}, {"discrete", "parameter", "constant"},
                      {"input", "output"}, {"inner", "outer"}):
            if not (new.prefixes & group):
                prefixes |= comp.prefixes & group
        dims = new.dims if new.dims else comp.dims
        cons = sub.constraint or ((comp.constraint, ctx) if comp.constraint is not None
                                  else None)
        if cons is not None:
            (cref, cmod), cctx = cons
            cscope = cctx.cls if cctx is not None and cctx.cls is not None else cls
            cons_mods = to_mod(cmod, cctx)
        else:
            cref, cscope = comp.type_name, cls
            cons_mods = to_mod(comp.mod, ctx)
        self.check_component_constraint(new.type_name, scope, cref, cscope, file, line,
                                        f"the redeclaration of {where}")
        if sub.constraint is not None:
            # a new constraining type is a subtype of the one it replaces (7.3.2)
            oref = comp.constraint[0] if comp.constraint is not None else comp.type_name
            self.check_component_constraint(cref, cscope, oref, cls, file, line,
                                            f"the constraining type of the redeclaration of "
                                            f"{where}")
        decl = dataclasses.replace(new, prefixes=prefixes, dims=list(dims), redeclare=False,
                                   replaceable=new.replaceable, line=new.line or comp.line)
        cmods = merge(_replace(sub, redecl=None, constraint=None), cons_mods)
        self.component(inst, cls, decl, cmods, is_top, type_scope=scope)

    # ------------------------------------------------ functions with extends (12.2)
    def function_class(self, f, _depth=0):
        """A function that extends others, or a short class of one (``function g =
        f(x = 2)``), as one function class: the inherited components (modified by the
        extends or short-class modifiers, redeclarations included) and algorithm sections
        first, then its own (7.1). Other classes are returned unchanged."""
        if isinstance(f, A.ClassDef) and f.external_call is not None and \
                f.external_call[0] == "builtin":
            return self.builtin_external(f)
        if not isinstance(f, A.ClassDef) or f.kind != "function" or \
                (not f.extends and f.short_base is None) or _depth > 20:
            return f
        cache = self._function_classes
        if id(f) in cache:
            return cache[id(f)]
        import copy
        import dataclasses
        if f.short_base is not None:
            parts = [(self.lib.lookup(f.short_base, f.parent, f.line, f.file), f.short_mod)]
        else:
            parts = [(self.lib.lookup(ext.name, f, ext.line, f.file, extends_of=f), ext.mod)
                     for ext in f.extends]
        comps, algs, prot, external = [], [], set(), f.external
        for base, mod in parts:
            if isinstance(base, str) or base.kind != "function":
                raise ModelError(f"function {f.name} extends "
                                 f"{base if isinstance(base, str) else base.full_name}, "
                                 "which is not a function (MLS 7.1.3 Restrictions on the Kind "
                                 "of Base Class)", f.file, f.line)
            base = self.function_class(base, _depth + 1)
            args = {a.name[0]: a for a in (mod.args if mod is not None else [])}
            for comp in base.components:
                a = args.pop(comp.name, None)
                if a is not None and a.redeclare is not None:
                    new = a.redeclare
                    prefixes = set(new.prefixes)
                    for group in ({"input", "output"}, {"parameter", "constant"}):
                        if not (new.prefixes & group):
                            prefixes |= comp.prefixes & group
                    comp = dataclasses.replace(new, prefixes=prefixes,
                                               dims=new.dims or comp.dims, redeclare=False)
                elif a is not None and a.mod is not None:
                    if a.name[1:] or a.mod.args:
                        raise UnsupportedConstruct(f"modification {'.'.join(a.name)} of a "
                                                   "function's component", f.file, a.line)
                    comp = dataclasses.replace(comp, mod=A.Modification(
                        [], a.mod.value, line=a.line))
                if comp.name in base.protected_names:
                    prot.add(comp.name)
                comps.append(comp)
            if args:
                k = next(iter(args))
                raise ModelError(f"modifier for unknown element '{k}' of {base.full_name}",
                                 f.file, args[k].line)
            algs += list(base.algorithms)
            external = external or base.external
        names = {c.name for c in comps}
        own = [c for c in f.components if c.name not in names]
        out = copy.copy(f)
        out.extends, out.short_base, out.short_mod = [], None, None
        out.components = comps + own
        out.algorithms = algs + list(f.algorithms)
        out.protected_names = prot | set(f.protected_names)
        out.external = external
        out.origin = f
        cache[id(f)] = out
        return out

    # ------------------------------------------------- external functions (12.9)
    def builtin_external(self, f):
        """``external "builtin" y = sin(x)``: the function is the built-in one it names,
        i.e. the algorithm ``y := sin(x)``."""
        import copy
        lang, out, fname, args, _, line = f.external_call
        outs = [c for c in f.components if "output" in c.prefixes]
        ins = [c for c in f.components if "input" in c.prefixes]
        if fname is None:
            fname, args = f.name, [A.Ref([(c.name, [])], line=line) for c in ins]
        if out is None:
            if len(outs) != 1:
                raise UnsupportedConstruct(f"external \"builtin\" function {f.name} without a "
                                           "result", f.file, line)
            out = A.Ref([(outs[0].name, [])], line=line)
        g = copy.copy(f)
        g.external, g.external_call = False, None
        g.algorithms = [[A.Assign(out, A.Call(A.Ref([(fname, [])], line=line), list(args),
                                              line=line), line=line)]]
        g.origin = f
        return g

    def check_external(self, f):
        """Refuse the external functions whose code the FMU cannot hold."""
        lang, out, fname, args, ann, line = f.external_call
        if lang not in ("C", "builtin"):
            raise UnsupportedConstruct(f"external \"{lang}\" function {f.name}", f.file, line,
                                       "only external \"C\" with Include code is compiled")
        keys = {a.name[0]: a for a in (ann.args if ann is not None else [])}
        for k in ("Library", "IncludeDirectory", "LibraryDirectory", "SourceDirectory"):
            if k in keys:
                raise UnsupportedConstruct(f"external function {f.name} with a {k} annotation "
                                           "(code outside the model)", f.file, line,
                                           "put the C code in an Include annotation")
        inc = keys.get("Include")
        if inc is None or inc.mod is None or not isinstance(inc.mod.value, A.Str):
            raise UnsupportedConstruct(f"external function {f.name} without C code in an "
                                       "Include annotation", f.file, line)
        if "ModelicaUtilities.h" in inc.mod.value.value:
            raise UnsupportedConstruct(f"external function {f.name} using ModelicaUtilities.h",
                                       f.file, line)

    def external_call(self, f, ins, outs):
        """The body of an external "C" function: the call of the C function of its Include
        annotation (statements.ExternalCall), scalars only."""
        lang, out, fname, args, ann, line = f.external_call
        inc = next(a for a in ann.args if a.name[0] == "Include").mod.value.value
        incs = self.fm.external_includes
        if inc not in incs:
            incs.append(inc)
        kinds = {}
        for name, dims, comp in ins + outs:
            if dims:
                raise UnsupportedConstruct(f"array argument '{name}' of the external function "
                                           f"{f.name}", f.file, comp.line)
            kinds[name] = self.resolve_type(comp.type_name, f, comp.line)[0]
        out_names = [n for n, _, _ in outs]
        if fname is None:
            fname = f.name
            args = [A.Ref([(n, [])], line=line) for n, _, _ in ins]
            if len(outs) == 1:
                out = A.Ref([(outs[0][0], [])], line=line)
            elif outs:
                raise UnsupportedConstruct(f"external function {f.name} with several outputs "
                                           "and no explicit call", f.file, line)
        cargs = []
        for a in args:
            if not (isinstance(a, A.Ref) and a.simple and len(a.parts) == 1 and
                    a.parts[0][0] in kinds):
                raise UnsupportedConstruct(f"argument of the external function {f.name} that "
                                           "is not one of its inputs or outputs", f.file, line)
            n = a.parts[0][0]
            cargs.append((n, kinds[n], n in out_names))
        return S.ExternalCall(fname, cargs, out.parts[0][0] if out is not None else None)

    # ------------------------------------------------------ inner/outer (5.4)
    def inner_outer(self, inst, cls, comp, cmods, is_top, type_scope):
        """An outer component is the nearest inner component of the same name among the
        enclosing instances (5.4); without one, an inner declaration of the outer's class is
        added at the top of the model (as the specification says, with a diagnostic in the
        flat model's notes). An inner component is an ordinary component that the outer
        ones below it find. Returns True when ``comp`` is handled."""
        import dataclasses
        plain = dataclasses.replace(comp, prefixes=comp.prefixes - {"inner", "outer"})
        rule = "(MLS 5.4 Instance Hierarchy Name Lookup of Inner Declarations)"
        if "inner" in comp.prefixes:
            self.component(inst, cls, plain, cmods, is_top, type_scope)
            obj = inst.members.pop(comp.name)
            inst.inners[comp.name] = (obj, plain, type_scope or cls)
            if "outer" not in comp.prefixes:
                inst.members[comp.name] = obj
                return True
        elif cmods is not None and (cmods.value is not None or cmods.subs):
            raise ModelError(f"the outer component {comp.name} has a modification: outer "
                             f"declarations shall not have modifications {rule}", cls.file,
                             cmods.line or comp.line)
        # resolved once the instance tree is complete: the inner may be declared later
        self._outers.append((inst, cls, comp, plain, type_scope))
        return True

    def resolve_outers(self):
        rule = "(MLS 5.4 Instance Hierarchy Name Lookup of Inner Declarations)"
        for inst, cls, comp, plain, type_scope in self._outers:
            self.resolve_outer(inst, cls, comp, plain, type_scope, rule)

    def resolve_outer(self, inst, cls, comp, plain, type_scope, rule):
        otype, _, _, tdims = self.resolve_type(comp.type_name, type_scope or cls, comp.line)
        p = inst.parent
        while p is not None and comp.name not in p.inners:
            p = p.parent
        made = self._made_inners
        if p is None or (p is self.top and comp.name in made):
            p = self.missing_inner(inst, cls, plain, otype, type_scope, rule)
        obj, idecl, iscope = p.inners[comp.name]
        if isinstance(obj, FlatVar):
            odims = tuple(self.eval_int(d, Ctx(inst, cls), cls.file, comp.line)
                          for d in list(comp.dims) + list(tdims))
            if odims != tuple(obj.dims):
                raise ModelError(f"outer {comp.name} has the dimensions {list(odims)} and its "
                                 f"inner {obj.name} {list(obj.dims)} {rule}", cls.file,
                                 comp.line)
        itype = self.resolve_type(idecl.type_name, iscope, idecl.line)[0]
        if not isinstance(itype, str) and "partial" in itype.prefixes:
            raise ModelError(f"the inner component {obj.path if isinstance(obj, Instance) else obj.name} "
                             f"is of the partial class {itype.full_name} {rule}", iscope.file,
                             idecl.line)
        why = self._not_subtype(itype, otype, iscope, type_scope or cls)
        if why:
            raise ModelError(f"outer {comp.name}: the inner component is not a subtype of the "
                             f"outer's type: {why} {rule}", cls.file, comp.line)
        if isinstance(obj, Instance) and isinstance(otype, A.ClassDef) and itype is not otype:
            # the outer component sees only the part of the inner that its type declares
            iface = self._interface(otype, type_scope or cls)
            view = Instance(obj.name, otype, obj.parent, obj.path)
            view.members = {k: m for k, m in obj.members.items()
                            if not isinstance(iface, dict) or k in iface}
            obj = view
        inst.members[comp.name] = obj
        self._declarations[(id(inst), comp.name)] = (comp, otype, None, False)

    def missing_inner(self, inst, cls, plain, otype, type_scope, rule):
        top = self.top
        made = self._made_inners
        if plain.name in made:
            if made[plain.name] is not otype and not (isinstance(otype, str) and
                                                      otype == made[plain.name]):
                raise ModelError(f"outer {plain.name} has no inner declaration and the outer "
                                 f"declarations of that name are of different classes {rule}",
                                 cls.file, plain.line)
            return top
        if not isinstance(otype, str) and "partial" in otype.prefixes:
            raise ModelError(f"outer {plain.name} has no inner declaration and its class "
                             f"{otype.full_name} is partial {rule}", cls.file, plain.line)
        if plain.name in top.members:
            raise ModelError(f"outer {plain.name} has no inner declaration and the model "
                             f"already has an element {plain.name} {rule}", cls.file, plain.line)
        made[plain.name] = otype
        self.component(top, cls, plain, None, False, type_scope)
        obj = top.members.pop(plain.name)
        top.inners[plain.name] = (obj, plain, type_scope or cls)
        import warnings
        warnings.warn(f"{cls.file}:{plain.line}: outer {plain.name} has no inner declaration: "
                      "one was added at the top of the model (MLS 5.4)", stacklevel=2)
        return top

    # ---------------------------------------------------------- records (12.6)
    def record_fields(self, rec, depth=0):
        """[(name, Component, class)] of the elements of record ``rec`` in the order of the
        record constructor's inputs (12.6): base classes first, then its own components."""
        out = []
        if rec.short_base is not None:
            base = self.resolve_type(A.Ref([(rec.name, [])]), rec.parent, rec.line)[0]
            return [] if isinstance(base, str) or depth > 20 else \
                self.record_fields(base, depth + 1)
        for ext in rec.extends:
            base = self.lib.lookup(ext.name, rec, ext.line, rec.file, extends_of=rec)
            if not isinstance(base, str) and depth < 20:
                out += [f for f in self.record_fields(base, depth + 1)
                        if f[0] not in {n for n, _, _ in out}]
        for comp in rec.components:
            if comp.name not in {n for n, _, _ in out}:
                out.append((comp.name, comp, rec))
        return out

    def record_inputs(self, rec):
        """The fields a record constructor takes: not the protected ones, not constants or
        final elements with a binding (12.6)."""
        return [(n, c, r) for n, c, r in self.record_fields(rec)
                if n not in r.protected_names and not (
                    {"constant", "final"} & c.prefixes and c.mod is not None and
                    c.mod.value is not None)]

    def _record_class(self, func, ctx):
        try:
            c = self.lib.lookup(func, ctx.cls, func.line, ctx.cls.file if ctx.cls else "")
        except ModelError:
            return None
        while not isinstance(c, str) and c.short_base is not None:
            c = self.lib.lookup(c.short_base, c.parent, c.line, c.file)
        return c if not isinstance(c, str) and c.kind == "record" else None

    def record_level(self, m, comp, cls, inst):
        """A modification level binding a record component (``r = R(...)``) as
        modifications of its fields, so that outer levels still override inner ones."""
        if m is None or m.value is None:
            return m
        try:
            base = self.resolve_type(comp.type_name, cls, comp.line, inst)[0]
        except ModelError:
            return m
        if isinstance(base, str) or base.kind != "record":
            return m
        return self.record_binding(m, base, cls.file, comp.line)

    def record_binding(self, cmods, rec, file, line):
        """A binding of a record component, ``R r = R(1, b = 2)`` or ``R r = r0``, as
        modifications of its fields (below the explicit ones)."""
        expr, ctx = cmods.value
        subs = {}
        for name, e in self.record_field_values(expr, ctx, rec, file, line).items():
            subs[name] = Mod(value=(e, ctx), line=line)
        return merge(_replace(cmods, value=None), Mod(subs=subs, line=line))

    def record_field_values(self, expr, ctx, rec, file, line, defaults=False):
        """{field: expression} of a record-valued expression: a record constructor call,
        or a reference to a record component."""
        fields = self.record_inputs(rec)
        if isinstance(expr, A.Call) and self._record_class(expr.func, ctx) is not None:
            called = self._record_class(expr.func, ctx)
            cfields = self.record_inputs(called)
            if len(expr.args) > len(cfields):
                raise ModelError(f"{expr.func.dotted}(...) has {len(expr.args)} arguments for "
                                 f"{len(cfields)} record elements (MLS 12.6 Record Constructor "
                                 "Functions)", file, expr.line or line)
            out = {}
            for (n, _, _), a in zip(cfields, expr.args):
                out[n] = a
            for k, a in expr.kwargs.items():
                if k not in {n for n, _, _ in cfields}:
                    raise ModelError(f"{expr.func.dotted}(...): no record element '{k}' "
                                     "(MLS 12.6 Record Constructor Functions)", file,
                                     expr.line or line)
                if k in out:
                    raise ModelError(f"{expr.func.dotted}(...): '{k}' is given twice",
                                     file, expr.line or line)
                out[k] = a
            if defaults:
                for n, c, _ in cfields:
                    if n not in out:
                        if c.mod is None or c.mod.value is None:
                            raise ModelError(f"{expr.func.dotted}(...): no value for the record "
                                             f"element '{n}' (MLS 12.6 Record Constructor "
                                             "Functions)", file, expr.line or line)
                        raise UnsupportedConstruct(
                            f"record constructor {expr.func.dotted} in an equation with the "
                            f"default of '{n}'", file, expr.line or line, "give every element")
            return out
        if isinstance(expr, A.Ref) and isinstance(self._ref_object(expr, ctx), Instance):
            return {n: A.Ref(list(expr.parts) + [(n, [])], expr.global_, line=expr.line)
                    for n, _, _ in self.record_fields(rec)
                    if not ("constant" in _.prefixes)}
        if isinstance(expr, A.IfExpr):
            out = {}
            branches = [self.record_field_values(v, ctx, rec, file, line, True)
                        for _, v in expr.branches]
            other = self.record_field_values(expr.else_, ctx, rec, file, line, True)
            for n in other:
                out[n] = A.IfExpr([(c, b[n]) for (c, _), b in zip(expr.branches, branches)],
                                  other[n], line=expr.line)
            return out
        raise UnsupportedConstruct("record-valued expression other than a record constructor "
                                   "or a record component", file, getattr(expr, "line", line))

    def _ref_object(self, ref, ctx):
        obj = ctx.inst
        for name, subs in ref.parts:
            if subs or not isinstance(obj, Instance) or name not in obj.members:
                return None
            obj = obj.members[name]
        return obj

    def record_equations(self, eq, ctx):
        """``r1 = r2`` / ``r = R(...)`` between records, as one equation per field (10.6.1,
        12.6); other equations unchanged."""
        if not isinstance(eq, A.EqSimple):
            return [eq]
        rec = None
        for side in (eq.lhs, eq.rhs):
            if isinstance(side, A.Ref):
                obj = self._ref_object(side, ctx)
                if isinstance(obj, Instance) and obj.cls is not None and \
                        obj.cls.kind == "record":
                    rec = obj.cls
                    break
            if isinstance(side, A.Call) and self._record_class(side.func, ctx) is not None:
                rec = self._record_class(side.func, ctx)
        if rec is None:
            return [eq]
        file = ctx.cls.file if ctx.cls else self.fm.file
        lv = self.record_field_values(eq.lhs, ctx, rec, file, eq.line, True)
        rv = self.record_field_values(eq.rhs, ctx, rec, file, eq.line, True)
        if set(lv) != set(rv):
            raise ModelError("record equation between records of different elements "
                             f"({sorted(lv)} and {sorted(rv)})", file, eq.line)
        out = []
        for n in lv:
            out += self.record_equations(A.EqSimple(lv[n], rv[n], line=eq.line), ctx)
        return out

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
        for s in self.fm.ordered(connected):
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
            elif m.cls is not None and m.cls.kind == "record":
                out += [(f"{name}.{n}", syms, fl, outside)
                        for n, syms, fl in _record_leaves(m)]
            else:
                raise UnsupportedConstruct("hierarchical connector", ctx.cls.file, ref.line)
        return out

    def check_record_connectors(self, inst=None):
        """9.3.1 for connectors with record elements: as many flow variables as variables
        that are neither flow nor causal, parameters or constants."""
        inst = inst or self.top
        for m in list(inst.members.values()):
            if not isinstance(m, Instance) or m.parent is not inst:
                continue
            if m.is_connector and m.cls is not None and "expandable" not in m.cls.prefixes \
                    and "partial" not in m.cls.prefixes and \
                    any(isinstance(x, Instance) and x.cls is not None and
                        x.cls.kind == "record" for x in m.members.values()):
                flows = potentials = 0
                for v in _walk_vars(m):
                    if v.flow:
                        flows += v.size
                    elif v.causality == "local" and v.variability not in ("parameter",
                                                                          "constant"):
                        potentials += v.size
                if flows != potentials:
                    raise ModelError(f"connector {m.path} has {flows} flow and {potentials} "
                                     "non-causal potential variables: they must be as many (MLS "
                                     "9.3.1 Size Restriction)", m.cls.file, m.cls.line)
            self.check_record_connectors(m)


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


def _mod_file(m, cls):
    ctx = m.value[1] if m.value is not None else None
    return ctx.cls.file if ctx is not None and ctx.cls is not None else cls.file


def _iface_name(i):
    return i if isinstance(i, str) else "a class"


def _fixed_false(v):
    f = v.attrs.get("fixed")
    return f is not None and isinstance(f[0], A.Bool) and not f[0].value


def _record_leaves(inst, prefix=""):
    for n, m in inst.members.items():
        if isinstance(m, FlatVar):
            yield prefix + n, list(m.symbols.reshape(-1)), m.flow
        else:
            yield from _record_leaves(m, f"{prefix}{n}.")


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
