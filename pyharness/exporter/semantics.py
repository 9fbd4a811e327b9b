"""Static semantic checks of the Modelica Language Specification (MLS).

Run by :meth:`Flattener.run` once the instance tree is built and before anything is
evaluated. The checks read the instance tree (:class:`Instance`, :class:`FlatVar`), the AST
of every class the model uses and the equations, algorithms and connections collected while
instantiating, with a small inference of the type (Real, Integer, Boolean, String) and the
variability (constant, parameter, discrete-time, continuous-time) of AST expressions.
Where the inference does not know a type (records, enumerations, unknown names) it checks
nothing, so that only models the specification forbids are refused.

A model that breaks a rule is refused with ``file:line: <what> (MLS <section> <title>)``;
section numbers follow the current specification. The checks, by chapter:

- 3 (expressions): arithmetic only on numbers (3.4); ``and``/``or``/``not`` on Booleans,
  relations between compatible operands, no ``==``/``<>`` on time-varying Reals outside
  functions (3.5); Boolean if-expression conditions (3.6.5); ``time`` only in models and
  blocks (3.6.7); argument types of built-ins (3.7), literal arguments inside the domain of
  asin, acos, sqrt, log (3.7.3); ``der`` of Real expressions, not of discrete-time variables
  (3.7.4, 4.5.3); ``sample`` with parameter arguments (3.7.5); a binding, assignment or
  attribute at most as variable as its variable, and Boolean/Integer equations discrete-time
  (3.8, 3.8.5).
- 4 (classes): no dot access to protected elements and no modification of them from outside
  (4.1); one name, one element (4.2); the type prefixes only on components of type, record
  and connector classes, without conflicting prefixes on the elements, flow only on Real and
  Integer, no input parameters (4.4.2.2); no partial component (4.4.2); constants have values
  (4.5.1); no discrete variable of a sub-model assigned in a when-clause (4.5.3); an extends
  from a prefixed short class alone (4.6.2); connector, block and package restrictions
  (4.7, 13.1); the reserved names Real, Integer, Boolean, String (4.9).
- 5 (lookup): simple lookup stops at an encapsulated class, and a component hides a class of
  the same name (5.3.1); a composite name looks inside packages (or at encapsulated
  elements) only, never inside a partial class (5.3.2).
- 6 (type compatibility, 10.6.13 standard type coercion): bindings, equations, assignments,
  attributes and function arguments; a Real is never converted to Integer.
- 7 (inheritance): the kind of base class (7.1.3); inherited classes of one name identical
  (7.1). Duplicate modifications (7.2.4) and modified final elements (7.2.6) are found where
  modifiers are merged (``to_mod``/``merge`` in flatten.py).
- 8 (equations): Boolean conditions of if-equations, when-equations and assert (8.3.4,
  8.3.5, 8.3.7); ``reinit`` only in when-equations and of a state (8.3.6).
- 9 (connections): connector references of the form c or m.c (9.1); no modification of the
  potentially present elements of an expandable connector (9.1.3); no parameter or constant
  connectors, matching types, sizes, variabilities and causalities, exactly one signal
  source per connection set of a class (9.3).
- 10 (arrays): non-negative dimensions (10.1), ``size(A, i)`` with 1 <= i <= ndims(A)
  (10.3.1), Integer subscripts (10.5).
- 11, 12 (statements, functions): Boolean conditions of if, while and when statements
  (11.2.3, 11.2.6, 11.2.7); no assignment to parameters or constants (11.2.1.2); public
  function components are inputs or outputs, inputs are read-only, no equations, no
  when-statements, no der/pre/sample/... and no partial function called (12.2).

Valid constructs the exporter would drop are refused as unsupported: an extends from an
array class, 'flow' on a structured component.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from . import ast as A
from .errors import ExportError, ModelError, UnsupportedConstruct
from .flatmodel import FlatVar
from .instance import Instance, StringVar

__all__ = ["check", "check_dims"]

CONST, PARAM, DISCRETE, CONT = range(4)
VAR_NAME = ["constant", "parameter", "discrete-time", "continuous-time"]
NUMERIC = {"Real", "Integer"}
BUILTIN = {"Real", "Integer", "Boolean", "String"}
STRUCT_PREFIXES = ("input", "output", "flow", "parameter", "constant", "discrete", "stream")

# MLS 7.1.3: the kinds of base class each kind of class may extend
_BASE_KINDS = {
    "package": {"package", "class"},
    "operator": {"operator", "class"},
    "function": {"function", "class"},
    "type": {"type", "class"},
    "record": {"record", "class"},
    "connector": {"type", "record", "connector", "class"},
    "expandable connector": {"expandable connector", "class"},
    "block": {"record", "block", "class"},
    "model": {"record", "block", "model", "class"},
    "class": {"class"},
}

# built-ins not allowed in functions (MLS 12.2)
_NOT_IN_FUNCTIONS = {"der", "initial", "terminal", "sample", "pre", "edge", "change",
                     "reinit", "delay", "cardinality", "inStream", "actualStream"}
_REAL_MATH = {"sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh",
              "exp", "log", "log10", "atan2"}


_AN = re.compile(r"\ba (?=(Integer|expandable|operator|input|output|inside|outside|element|"
                 r"array|encapsulated|enumeration)\b)")


def rule(section, title):
    return f"(MLS {section} {title})"


R_ARITH = rule("3.4", "Arithmetic Operators")
R_REL = rule("3.5", "Equality, Relational, and Logical Operators")
R_IFEXPR = rule("3.6.5", "If-Expressions")
R_TIME = rule("3.6.7", "Built-in Variable time")
R_BUILTIN = rule("3.7", "Built-in Operators and Functions")
R_DER = rule("3.7.4", "Derivative and Special Purpose Operators")
R_SAMPLE = rule("3.7.5", "Event-Related Operators with Function Syntax")
R_VAR = rule("3.8", "Variability of Expressions")
R_DISCRETE_EQ = rule("3.8.5", "Discrete-Time Expressions: discrete-valued equation "
                     "variability rule")
R_ACCESS = rule("4.1", "Access Control -- Public and Protected Elements")
R_DOUBLE = rule("4.2", "Double Declaration not Allowed")
R_PARTIAL = rule("4.4.2", "Component Declarations: Static Semantics")
R_DECL_EQ = rule("4.4.2.1", "Declaration Equations")
R_PREFIX = rule("4.4.2.2", "Prefix Rules")
R_CONST = rule("4.5.1", "Constants")
R_DISCRETE_VAR = rule("4.5.3", "Discrete-Time Variables")
R_COMBINE = rule("4.6.2", "Combining Base Classes and Other Elements")
R_SPECIAL = rule("4.7", "Specialized Classes")
R_RESERVED = rule("4.9", "Predefined Types and Classes")
R_ENUM = rule("4.9.5", "Enumeration Types")
R_SIMPLE_LOOKUP = rule("5.3.1", "Simple Name Lookup")
R_LOOKUP = rule("5.3.2", "Composite Name Lookup")
R_TYPES = rule("6.7", "Type Compatible Expressions")
R_BASE_KIND = rule("7.1.3", "Restrictions on the Kind of Base Class")
R_IFEQ = rule("8.3.4", "If-Equations")
R_WHEN = rule("8.3.5", "When-Equations")
R_REINIT = rule("8.3.6", "reinit")
R_CONNECT = rule("9.1", "Connect-Equations and Connectors")
R_EXPANDABLE = rule("9.1.3", "Expandable Connectors")
R_CONN = rule("9.3", "Restrictions of Connections and Connectors")
R_COERCE = rule("10.6.13", "Standard Type Coercion")
R_ASSIGN = rule("11.2.1.2", "Assigned Variables - Restrictions")
R_WHILE = rule("11.2.3", "While-Statement")
R_IFSTMT = rule("11.2.6", "If-Statement")
R_WHENSTMT = rule("11.2.7", "When-Statements")
R_FUNCTION = rule("12.2", "Function as a Specialized Class")
R_ARGS = rule("12.4.1", "Positional or Named Input Arguments")
R_PACKAGE = rule("13.1", "Package as Specialized Class")


@dataclass
class T:
    """Inferred type and variability of an expression (type None: not known)."""
    type: str | None = None
    var: int = CONST
    cont: bool = False          # refers to a continuous-time Real variable (not time)


UNKNOWN = T()


def check(fl):
    """Run every static check on a Flattener whose instance tree is built."""
    Checker(fl).run()


def check_dims(dims, file, line):
    """Array dimension sizes are non-negative (MLS 10.1)."""
    for d in dims:
        if d < 0:
            raise ModelError(f"array dimension {d} is negative "
                             f"{rule('10.1', 'Array Declarations')}", file, line)


def _kind(cls):
    if cls.kind == "connector" and "expandable" in cls.prefixes:
        return "expandable connector"
    if "operator" in cls.prefixes and cls.kind in ("record", "function"):
        return f"operator {cls.kind}"
    return cls.kind


def _walk_refs(node):
    """Every Ref in an AST subtree."""
    if isinstance(node, A.Ref):
        yield node
        for _, subs in node.parts:
            for s in subs:
                yield from _walk_refs(s)
        return
    if isinstance(node, (list, tuple)):
        for x in node:
            yield from _walk_refs(x)
        return
    if isinstance(node, dict):
        for x in node.values():
            yield from _walk_refs(x)
        return
    if isinstance(node, A.Node):
        for k, v in vars(node).items():
            if k != "line":
                yield from _walk_refs(v)


def _calls(node):
    if isinstance(node, A.Call):
        yield node
    if isinstance(node, (list, tuple)):
        for x in node:
            yield from _calls(x)
    elif isinstance(node, dict):
        for x in node.values():
            yield from _calls(x)
    elif isinstance(node, A.Node):
        for k, v in vars(node).items():
            if k != "line":
                yield from _calls(v)


class Checker:
    def __init__(self, fl):
        self.fl = fl
        self.lib = fl.lib
        self.top = fl.top
        self._decls = {}
        self._prot = {}
        self.functions = {}          # id -> ClassDef of every function called
        self.when_assigned = set()   # id(FlatVar) assigned in a when-clause
        self.der_vars = set()        # id(FlatVar) appearing inside der()

    # ================================================================= driver
    def run(self):
        self.classes = self.used_classes()
        for cls in self.classes.values():
            self.check_class(cls)
        self.check_base_modifiers()
        self.collect_when_and_der()
        for v in self.fl.fm.vars:
            self.check_var(v)
        for eq, ctx, initial in self.fl.eq_sources:
            self.equation(eq, ctx, {}, initial=initial, in_when=False)
        for stmts, ctx, initial in self.fl.alg_sources:
            for st in stmts:
                self.statement(st, ctx, {}, in_when=False, func=None, initial=initial)
        self.check_connections()
        done = set()
        while len(done) < len(self.functions):
            for key, fcls in list(self.functions.items()):
                if key not in done:
                    done.add(key)
                    self.check_function(fcls)

    def err(self, msg, file, line):
        return ModelError(_AN.sub("an ", msg), file, line)

    # ======================================================= class structure
    def lookup(self, ref, scope, line, file):
        try:
            return self.lib.lookup(ref, scope, line, file)
        except ExportError:
            return None

    def base_of(self, ext, cls):
        """The class an extends clause names (looked up like instantiate_into does)."""
        return self.lookup(ext.name, cls, ext.line, cls.file)

    def short_base(self, cls):
        return self.lookup(cls.short_base, cls.parent, cls.line, cls.file)

    def used_classes(self):
        """Every class of the instance tree with its base classes and short-class chains."""
        out = {}

        def add(c):
            if c is None or isinstance(c, str) or id(c) in out:
                return
            out[id(c)] = c
            for ext in c.extends:
                add(self.base_of(ext, c))
            if c.short_base is not None:
                add(self.short_base(c))
            for comp in c.components:      # also the classes of variables (type T = Real)
                t = self.lookup(comp.type_name, c, comp.line, c.file)
                if t is not None and not isinstance(t, str) and t.kind != "function":
                    add(t)

        def walk(inst):
            add(inst.cls)
            for m in inst.members.values():
                if isinstance(m, Instance):
                    walk(m)
        walk(self.top)
        return out

    def member_classes(self, cls, _depth=0):
        """Classes declared in ``cls`` or inherited by it."""
        out = {}
        if _depth > 40 or cls.short_base is not None:
            return out
        for ext in cls.extends:
            base = self.base_of(ext, cls)
            if base is not None and not isinstance(base, str):
                for n, c in self.member_classes(base, _depth + 1).items():
                    out.setdefault(n, c)
        out.update(cls.classes)
        return out

    def decls(self, cls, _depth=0):
        """name -> (Component, declaring class, protected) over extends and short classes."""
        key = id(cls)
        if key in self._decls:
            return self._decls[key]
        out = {}
        self._decls[key] = out
        if _depth > 40:
            return out
        if cls.short_base is not None:
            base = self.short_base(cls)
            if base is not None and not isinstance(base, str):
                out.update(self.decls(base, _depth + 1))
            return out
        for ext in cls.extends:
            base = self.base_of(ext, cls)
            if base is None or isinstance(base, str):
                continue
            for n, (comp, dc, prot) in self.decls(base, _depth + 1).items():
                out[n] = (comp, dc, prot or getattr(ext, "protected", False))
        for comp in cls.components:
            out[comp.name] = (comp, cls, comp.name in cls.protected_names)
        return out

    def protected(self, cls, name, _depth=0):
        """Is element ``name`` (component or class) of ``cls`` protected?"""
        key = (id(cls), name)
        if key in self._prot:
            return self._prot[key]
        self._prot[key] = False
        res = False
        if name in cls.protected_names:
            res = True
        elif cls.short_base is not None:
            base = self.short_base(cls)
            if base is not None and not isinstance(base, str) and _depth < 40:
                res = self.protected(base, name, _depth + 1)
        elif name not in cls.classes and name not in {c.name for c in cls.components}:
            for ext in cls.extends:
                base = self.base_of(ext, cls)
                if base is None or isinstance(base, str) or _depth > 40:
                    continue
                if name in self.decls(base) or self.lib.member_class(base, name) is not None:
                    res = getattr(ext, "protected", False) or \
                        self.protected(base, name, _depth + 1)
                    break
        self._prot[key] = res
        return res

    def type_chain(self, type_ref, scope, line):
        """[classes of a short-class chain], final base (ClassDef or builtin name), prefixes."""
        chain, prefixes = [], set()
        t = self.lookup(type_ref, scope, line, scope.file if scope else "")
        n = 0
        while t is not None and not isinstance(t, str) and t.short_base is not None and n < 50:
            chain.append(t)
            prefixes |= t.short_prefixes
            t = self.short_base(t)
            n += 1
        if t is not None and not isinstance(t, str):
            chain.append(t)
        return chain, t, prefixes

    def is_partial(self, chain):
        return any("partial" in c.prefixes for c in chain)

    def is_connector_type(self, chain):
        return any(c.kind == "connector" for c in chain)

    def package_like(self, cls):
        if cls.kind in ("package", "operator"):
            return True
        if cls.equations or cls.algorithms or cls.initial_equations or cls.initial_algorithms:
            return False
        return all("constant" in comp.prefixes for comp, _, _ in self.decls(cls).values())

    def class_path(self, ref, scope, file, line):
        """Check a composite class name A.B.C (MLS 4.1, 5.3.2); return the class found."""
        if ref.global_:
            c = self.lib.root
            first = self.lib.member_class(c, ref.parts[0][0])
        else:
            if not (len(ref.parts) == 1 and ref.parts[0][0] in BUILTIN):
                self.check_encapsulation(ref.parts[0][0], scope, file, line)
            first = self.lookup(A.Ref([ref.parts[0]], line=ref.line), scope, line, file)
        c = first
        for part, _ in ref.parts[1:]:
            if c is None or isinstance(c, str):
                return None
            nxt = self.lib.member_class(c, part)
            if nxt is None:
                return None
            self.check_lookup_step(c, part, nxt, ref, file, line)
            c = nxt
        return c

    def check_lookup_step(self, container, name, found, ref, file, line):
        if self.protected(container, name):
            raise self.err(f"'{ref.dotted}': {name} is a protected element of "
                           f"{container.full_name} and cannot be accessed by dot notation "
                           f"{R_ACCESS}", file, line)
        if "partial" in container.prefixes:
            raise self.err(f"'{ref.dotted}': cannot look inside the partial class "
                           f"{container.full_name} {R_LOOKUP}", file, line)
        encapsulated = isinstance(found, A.ClassDef) and "encapsulated" in found.prefixes
        if not encapsulated and not self.package_like(container):
            raise self.err(f"'{ref.dotted}': {container.full_name} is a {container.kind}, not "
                           f"a package, so only its encapsulated elements can be looked up "
                           f"{R_LOOKUP}", file, line)

    # ----------------------------------------------------------- class checks
    def check_class(self, cls):
        f = cls.file
        kind = _kind(cls)
        self.lib.check_imports(cls)         # 13.2: from packages, one name per import
        # 7.1.3 kind of base class; 4.6.2 extends from array / prefixed classes
        bases = []
        if cls.short_base is not None:
            if cls.short_base.parts[0][0] not in BUILTIN or len(cls.short_base.parts) > 1:
                self.class_path(cls.short_base, cls.parent, f, cls.line)
            base = self.short_base(cls)
            if base is not None:
                bases.append((base, cls.line, None))
        for ext in cls.extends:
            self.class_path(ext.name, cls, f, ext.line)
            base = self.base_of(ext, cls)
            if base is not None:
                bases.append((base, ext.line, ext))
        for base, line, ext in bases:
            bkind = "type" if isinstance(base, str) else _kind(base)
            inner_or = _operator_record_in(base) if ext is not None and \
                not isinstance(base, str) else None
            if inner_or is not None:
                raise self.err(f"{cls.name} extends {base.full_name}, which encloses the "
                               f"operator record {inner_or.full_name}: extending an enclosing "
                               f"scope of an operator record is not legal (MLS 4.7 Specialized "
                               "Classes)", f, line)
            allowed = _BASE_KINDS.get(kind)
            if allowed is not None and bkind not in allowed and bkind in _BASE_KINDS:
                bname = base if isinstance(base, str) else base.full_name
                raise self.err(f"{kind} {cls.name} cannot extend the {bkind} {bname}: a {kind} "
                               f"may only extend {', '.join(sorted(allowed))} {R_BASE_KIND}",
                               f, line)
            if ext is not None and not isinstance(base, str) and base.short_base is not None \
                    and (base.short_dims or base.short_prefixes):
                what = "an array class" if base.short_dims else "a class with prefixes"
                if (len(cls.extends) > 1 or cls.components or cls.equations or
                        cls.algorithms or cls.initial_equations or cls.protected_names):
                    raise self.err(f"{cls.name} extends {what} ({base.name}) and cannot "
                                   f"have other elements {R_COMBINE}", f, line)
                if base.short_dims:
                    raise UnsupportedConstruct(f"extends from an array class ({base.name})",
                                               f, line)
        # 7.1: inherited elements of the same name must be identical
        inherited = {}
        for base, line, ext in bases:
            if ext is None or isinstance(base, str):
                continue
            for name, sub in self.member_classes(base).items():
                other = cls.classes.get(name, inherited.get(name))
                if other is not None and other is not sub and not _same_ast(other, sub) \
                        and not (other.redeclare or other.class_extends):   # 7.3
                    raise self.err(f"the class {name} inherited from {base.full_name} differs "
                                   f"from the class {name} of {cls.name}: elements of the same "
                                   f"name must be identical "
                                   f"{rule('7.1', 'Inheritance -- Extends Clause')}", f, line)
                inherited.setdefault(name, sub)
        # 4.2 double declaration; 4.9 reserved names
        if cls.name in BUILTIN:
            raise self.err(f"'{cls.name}' is a reserved name and cannot name a class "
                           f"{R_RESERVED}", f, cls.line)
        for comp in cls.components:
            if comp.name in cls.classes:
                raise self.err(f"'{comp.name}' is declared both as a component and as a class "
                               f"{R_DOUBLE}", f, comp.line)
            if comp.name in BUILTIN:
                raise self.err(f"'{comp.name}' is a reserved name and cannot name a component "
                               f"{R_RESERVED}", f, comp.line)
        for name, sub in cls.classes.items():
            if name in BUILTIN:
                raise self.err(f"'{name}' is a reserved name and cannot name a class "
                               f"{R_RESERVED}", sub.file or f, sub.line)
        all_names = set(self.decls(cls)) if cls.short_base is None else set()
        # 4.7 specialized classes
        has_sections = (cls.equations or cls.algorithms or cls.initial_equations
                        or cls.initial_algorithms)
        if cls.kind == "connector":
            if has_sections:
                raise self.err(f"connector {cls.name} has an equation or algorithm section: a "
                               f"connector may only have public declarations {R_SPECIAL}",
                               f, self._first_line(cls))
            if cls.protected_names:
                comp = next((c for c in cls.components if c.name in cls.protected_names), None)
                raise self.err(f"connector {cls.name} has a protected section: a connector may "
                               f"only have public declarations {R_SPECIAL}", f,
                               comp.line if comp else cls.line)
        if cls.kind == "package":
            for comp in cls.components:
                if "constant" not in comp.prefixes:
                    raise self.err(f"package {cls.name} declares the component {comp.name} that "
                                   f"is not a constant: a package may only contain classes and "
                                   f"constants {R_PACKAGE}", f, comp.line)
            if has_sections:
                raise self.err(f"package {cls.name} has an equation or algorithm section "
                               f"{R_PACKAGE}", f, self._first_line(cls))
        # components: prefixes, component kinds, names hiding classes
        for comp in cls.components:
            self.check_component(cls, comp, all_names)

    def _first_line(self, cls):
        for part in (cls.equations, cls.initial_equations):
            if part:
                return part[0].line
        for part in (cls.algorithms, cls.initial_algorithms):
            for stmts in part:
                if stmts:
                    return stmts[0].line
        return cls.line

    def check_component(self, cls, comp, names):
        f = cls.file
        tref = comp.type_name
        first = tref.parts[0][0]
        if not tref.global_ and first in names and not (len(tref.parts) == 1 and
                                                         first in BUILTIN):
            raise self.err(f"the component '{first}' hides the class '{tref.dotted}' of the "
                           f"declaration of {comp.name} {R_SIMPLE_LOOKUP}", f, comp.line)
        if len(tref.parts) > 1:
            self.class_path(tref, cls, f, comp.line)
        chain, base, tprefixes = self.type_chain(tref, cls, comp.line)
        if base is None:
            return
        prefixes = set(comp.prefixes) | tprefixes
        if self.is_connector_type(chain) and ("parameter" in prefixes or "constant" in prefixes):
            p = "parameter" if "parameter" in prefixes else "constant"
            raise self.err(f"the connector component {comp.name} is declared {p}: a connector "
                           f"component shall not be a parameter or constant {R_CONN}", f,
                           comp.line)
        if isinstance(base, A.ClassDef):
            bkind = _kind(base)
            if self.is_partial(chain) and bkind != "function" and \
                    "outer" not in comp.prefixes and not comp.replaceable:
                # functional inputs 12.4.2, outer 5.4; a replaceable one is checked where it
                # is instantiated (flatten.py), after redeclarations
                raise self.err(f"{comp.name} is declared of the partial class "
                               f"{chain[0].full_name}, which cannot be instantiated "
                               f"{R_PARTIAL}", f, comp.line)
            used = [p for p in STRUCT_PREFIXES if p in prefixes]
            if bkind == "function" and cls.kind == "function":
                used = [p for p in used if p not in ("input", "output")]
            if used and bkind not in ("type", "record", "operator record", "connector",
                                      "expandable connector"):
                raise self.err(f"the prefix '{used[0]}' is not allowed on {comp.name}, a "
                               f"component of the {bkind} {base.full_name}: only components of "
                               f"type, record and connector classes take it {R_PREFIX}",
                               f, comp.line)
            if used:
                self.check_structured_prefixes(comp, base, used, f)
            if cls.kind == "connector" and bkind not in ("connector", "record", "type",
                                                         "operator record",
                                                         "expandable connector"):
                raise self.err(f"connector {cls.name} contains {comp.name} of the {bkind} "
                               f"{base.full_name}: a connector may only contain components "
                               f"of connector, record and type classes {R_SPECIAL}",
                               f, comp.line)
            if cls.kind == "function" and bkind not in ("record", "type", "function",
                                                        "operator record"):
                raise self.err(f"function {cls.name} contains {comp.name} of the {bkind} "
                               f"{base.full_name}: a function may only contain components of "
                               f"type, record and function classes {R_FUNCTION}",
                               f, comp.line)
        elif "flow" in prefixes and base not in NUMERIC:
            raise self.err(f"flow variable {comp.name} is a {base}: flow variables are Real or "
                           f"Integer {R_PREFIX}", f, comp.line)
        if "input" in prefixes and ({"parameter", "constant"} & prefixes):
            raise self.err(f"{comp.name} is declared input and "
                           f"{'parameter' if 'parameter' in prefixes else 'constant'} "
                           f"{R_PREFIX}", f, comp.line)
        if isinstance(base, A.ClassDef) and _kind(base) == "expandable connector" and \
                comp.mod is not None and comp.mod.args:
            raise self.err(f"{comp.name}({', '.join('.'.join(a.name) for a in comp.mod.args)}): "
                           f"the elements of an expandable connector are only potentially "
                           f"present and cannot be modified {R_EXPANDABLE}", f, comp.line)
        if cls.kind == "connector" and "expandable" in cls.prefixes and "flow" in prefixes:
            raise self.err(f"expandable connector {cls.name} declares the flow variable "
                           f"{comp.name} {R_EXPANDABLE}", f, comp.line)
        if cls.kind == "block" and comp.name not in cls.protected_names and \
                self.is_connector_type(chain):
            self.check_block_connector(cls, comp, base, prefixes, f)
        if comp.mod is not None:
            self.check_modifier_access(comp.mod, base, f, top_level=False, path=comp.name)

    def check_structured_prefixes(self, comp, base, used, f):
        """4.4.2.2: with flow, input or output on a structured component, no element has
        flow, stream, input or output. (flatten does not carry 'flow' down to the elements.)"""
        mine = [p for p in used if p in ("flow", "input", "output")]
        for name, (ecomp, dcls, _) in self.decls(base).items():
            theirs = sorted(self.prefixes_of(ecomp, dcls) & {"flow", "stream", "input", "output"})
            if mine and theirs:
                raise self.err(f"the prefix '{mine[0]}' of {comp.name} conflicts with the "
                               f"prefix '{theirs[0]}' of its element {name}: no element of a "
                               f"structured component with flow, input or output may have one "
                               f"{R_PREFIX}", f, comp.line)
        if "flow" in used and _kind(base) != "record":
            # flatten carries 'flow' down to the elements of records only
            raise UnsupportedConstruct(f"the prefix 'flow' on the structured component "
                                       f"{comp.name}", f, comp.line,
                                       "put the prefix on the connector's variables")

    def check_block_connector(self, cls, comp, base, prefixes, f):
        """4.7: public connectors of a block have input/output on every variable that is
        neither a parameter nor a constant."""
        def leaves(c, outer_prefixes, path, depth=0):
            if isinstance(c, str):
                yield path, outer_prefixes
                return
            if depth > 20:
                return
            for name, (ecomp, dcls, _) in self.decls(c).items():
                _, ebase, etp = self.type_chain(ecomp.type_name, dcls, ecomp.line)
                if ebase is None:
                    continue
                yield from leaves(ebase, outer_prefixes | set(ecomp.prefixes) | etp,
                                  f"{path}.{name}", depth + 1)
        for path, pre in leaves(base, prefixes, comp.name):
            if not ({"input", "output", "parameter", "constant"} & pre):
                raise self.err(f"block {cls.name}: the variable {path} of the public connector "
                               f"{comp.name} has neither input nor output {R_SPECIAL}",
                               f, comp.line)

    def check_modifier_access(self, mod, target, file, top_level, path):
        """4.1: no modification of protected elements (except the first level of an extends
        or short class modification, ``top_level``)."""
        if mod is None or target is None or isinstance(target, str):
            return
        for arg in mod.args:
            c = target
            for k, name in enumerate(arg.name):
                if c is None or isinstance(c, str):
                    break
                if not (top_level and k == 0) and self.protected(c, name):
                    raise self.err(f"modifier of {path}.{'.'.join(arg.name[:k + 1])}: {name} is "
                                   f"a protected element of {c.full_name} and cannot be "
                                   f"modified from outside {R_ACCESS}", file, arg.line)
                d = self.decls(c).get(name)
                if d is None:
                    c = None
                    break
                ecomp, dcls, _ = d
                _, c, _ = self.type_chain(ecomp.type_name, dcls, ecomp.line)
            if arg.mod is not None and c is not None:
                self.check_modifier_access(arg.mod, c, file, False,
                                           f"{path}.{'.'.join(arg.name)}")

    def check_base_modifiers(self):
        """Modifiers of extends clauses and short classes may modify protected elements of
        the base class itself (4.1), not below."""
        for cls in list(self.classes.values()):
            for ext in cls.extends:
                base = self.base_of(ext, cls)
                if ext.mod is not None:
                    self.check_modifier_access(ext.mod, base, cls.file, True, ext.name.dotted)
            if cls.short_base is not None and cls.short_mod is not None:
                self.check_modifier_access(cls.short_mod, self.short_base(cls), cls.file, True,
                                           cls.name)

    # ================================================================ variables
    def collect_when_and_der(self):
        """Variables assigned in when-clauses (discrete-time, 4.5) and those under der()."""
        def lhs_vars(node, ctx):
            for ref in ([node] if isinstance(node, A.Ref) else
                        [e for e in node.elements if e is not None]
                        if isinstance(node, A.Tuple) else []):
                obj = self.resolve_inst(ref, ctx, check=False)
                if isinstance(obj, FlatVar):
                    yield obj

        def eqs(body, ctx, in_when):
            for eq in body:
                if isinstance(eq, A.EqWhen):
                    for _, b in eq.branches:
                        eqs(b, ctx, True)
                elif isinstance(eq, A.EqFor):
                    eqs(eq.body, ctx, in_when)
                elif isinstance(eq, A.EqIf):
                    for _, b in eq.branches:
                        eqs(b, ctx, in_when)
                    eqs(eq.else_, ctx, in_when)
                elif isinstance(eq, A.EqSimple) and in_when:
                    for v in lhs_vars(eq.lhs, ctx):
                        self.when_assigned.add(id(v))

        def stmts(body, ctx, in_when):
            for st in body:
                if isinstance(st, A.WhenStmt):
                    for _, b in st.branches:
                        stmts(b, ctx, True)
                elif isinstance(st, (A.ForStmt, A.WhileStmt)):
                    stmts(st.body, ctx, in_when)
                elif isinstance(st, A.IfStmt):
                    for _, b in st.branches:
                        stmts(b, ctx, in_when)
                    stmts(st.else_, ctx, in_when)
                elif isinstance(st, A.Assign) and in_when:
                    for v in lhs_vars(st.target, ctx):
                        self.when_assigned.add(id(v))

        def ders(node, ctx):
            for call in _calls(node):
                if call.func.dotted == "der":
                    for ref in _walk_refs(call.args):
                        obj = self.resolve_inst(ref, ctx, check=False)
                        if isinstance(obj, FlatVar):
                            self.der_vars.add(id(obj))

        for eq, ctx, _ in self.fl.eq_sources:
            eqs([eq], ctx, False)
            ders(eq, ctx)
        for body, ctx, _ in self.fl.alg_sources:
            stmts(body, ctx, False)
            ders(body, ctx)
        for v in self.fl.fm.vars:
            if v.binding is not None:
                ders(v.binding[0], v.binding[1])

    def var_of(self, v):
        if v.variability == "constant":
            return CONST
        if v.variability == "parameter":
            return PARAM
        if v.type != "Real" or v.variability == "discrete" or id(v) in self.when_assigned:
            return DISCRETE
        return CONT

    def declared_var(self, v):
        if v.variability == "constant":
            return CONST
        if v.variability == "parameter":
            return PARAM
        if v.type != "Real" or v.variability == "discrete":
            return DISCRETE
        return CONT

    def kind_name(self, v):
        return {"constant": "constant", "parameter": "parameter"}.get(v.variability,
                                                                       "variable")

    def check_var(self, v):
        if v.variability == "constant" and v.binding is None:
            raise self.err(f"constant {v.name} has no value: a constant needs a declaration "
                           f"equation {R_CONST}", v.file, v.line)
        if v.binding is not None:
            expr, ctx = v.binding
            t = self.infer(expr, ctx, {})
            line = getattr(expr, "line", 0) or v.line
            file = ctx.cls.file if ctx is not None and ctx.cls is not None else v.file
            self.assignable(vtype(v), t.type, f"{self.kind_name(v)} {v.name}", "bound to", file,
                            line, R_DECL_EQ)
            dv = self.declared_var(v)
            if t.var > dv:
                raise self.err(f"{VAR_NAME[dv]} {v.type} {v.name} is bound to a {VAR_NAME[t.var]} "
                               f"expression: a declaration equation may not be more variable "
                               f"than its component {R_VAR}", file, line)
        for attr, (expr, ctx) in v.attrs.items():
            t = self.infer(expr, ctx, {})
            file = ctx.cls.file if ctx is not None and ctx.cls is not None else v.file
            line = getattr(expr, "line", 0) or v.line
            want = {"start": vtype(v), "min": vtype(v), "max": vtype(v), "nominal": v.type,
                    "fixed": "Boolean", "unit": "String", "displayUnit": "String",
                    "quantity": "String"}.get(attr)
            if want is not None:
                self.assignable(want, t.type, f"attribute {attr} of {v.name}", "set to",
                                file, line, R_TYPES)
            if t.var > PARAM:
                raise self.err(f"attribute {attr} of {v.name} is set to a {VAR_NAME[t.var]} "
                               f"expression: attributes are parameter expressions {R_VAR}",
                               file, line)

    def assignable(self, target, source, what, verb, file, line, why):
        """Can a value of type ``source`` be given to a ``target`` (MLS 6.7, 10.6.13)?"""
        if target is None or source is None or target == source:
            return
        if target == "Real" and source == "Integer":
            return
        extra = f" {R_COERCE}" if target == "Integer" and source == "Real" else ""
        raise self.err(f"{what} ({target}) is {verb} a {source} expression {why}{extra}",
                       file, line)

    # ============================================================ name lookup
    def enum_ref(self, ref, ctx):
        """The type of an enumeration literal ``E.a`` (a constant), or of an enumeration type
        ``E`` used as a range or dimension (4.9.5); None for other names."""
        if any(subs for _, subs in ref.parts) or ctx is None or ctx.cls is None:
            return None
        names = [n for n, _ in ref.parts]
        for cut in (len(names), len(names) - 1):
            if cut == 0:
                continue
            try:
                t = self.lib.lookup(A.Ref([(n, []) for n in names[:cut]], ref.global_,
                                          line=ref.line), ctx.cls, ref.line, ctx.cls.file)
            except ExportError:
                continue
            return T(enum_type(t), CONST) if enum_type(t) else None
        return None

    def check_type_subscripts(self, ref, ctx, env, ne, func):
        """A dimension declared by an enumeration type or Boolean (``Real x[E]``) is indexed
        by values of that type, not by Integers (MLS 10.5 Indexing, 4.9.5)."""
        subs = ref.parts[-1][1]
        inst = ctx.inst
        for name, _ in ref.parts[:-1]:
            inst = inst.members.get(name) if isinstance(inst, Instance) else None
        decl = self.fl._declarations.get((id(inst), ref.parts[-1][0]))
        if not subs or decl is None:
            return
        comp, owner = decl[0], ctx.cls
        for d, s in zip(comp.dims, subs):
            if not isinstance(d, A.Ref) or isinstance(s, A.Colon):
                continue
            want = "Boolean" if d.dotted == "Boolean" else None
            if want is None:
                try:
                    t = self.fl.resolve_type(A.Ref([(n, []) for n, _ in d.parts], d.global_,
                                                   line=d.line),
                                             inst.cls if isinstance(inst, Instance) else owner,
                                             d.line)[0]
                except ExportError:
                    continue
                want = "Boolean" if t == "Boolean" else enum_type(t)
            if want is None:
                continue
            got = self.infer(s, ctx, env, ne, func).type
            if got is not None and got != want:
                raise self.err(f"subscript of {ref.dotted} is a {got} expression: the "
                               f"dimension is declared by the type {d.dotted} and is indexed by "
                               f"its values {rule('10.5', 'Indexing')}", self.file_of(ctx),
                               ref.line)

    def check_conditional_use(self, ref, ctx):
        """A conditional component is only modified or connected (MLS 4.4.5)."""
        obj = ctx.inst
        for name, _ in ref.parts:
            obj = obj.members.get(name) if isinstance(obj, Instance) else None
            if obj is None:
                return
            if id(obj) in self.fl.conditional:
                raise self.err(f"'{ref.dotted}' uses the conditional component {name}, which "
                               "may only be modified or connected (MLS 4.4.5 Conditional "
                               "Component Declaration)", self.file_of(ctx), ref.line)

    def resolve_inst(self, ref, ctx, check=True):
        """The Instance or FlatVar a reference names in ``ctx`` (None if not an instance
        element); with ``check``, dot access to protected elements is refused (4.1)."""
        inst = ctx.inst if ctx is not None else None
        if not isinstance(inst, Instance) or ref.parts[0][0] not in inst.members:
            return None
        obj = inst
        for k, (name, _) in enumerate(ref.parts):
            if not isinstance(obj, Instance) or name not in obj.members:
                return None
            if check and k > 0 and obj.cls is not None and self.protected(obj.cls, name):
                raise self.err(f"'{ref.dotted}': {name} is a protected element of "
                               f"{obj.cls.full_name} and cannot be accessed by dot notation "
                               f"{R_ACCESS}", ctx.cls.file, ref.line)
            obj = obj.members[name]
        return obj

    def lexical(self, ref, ctx):
        """A constant found by lexical lookup: T, or None."""
        scope = ctx.cls if ctx is not None else None
        file = scope.file if scope is not None else ""
        name0 = ref.parts[0][0]
        crossed = None
        while scope is not None:
            if scope.kind != "<file>":
                d = self.decls(scope).get(name0) if scope.short_base is None else None
                if d is not None:
                    if len(ref.parts) != 1:
                        return None
                    self.not_encapsulated_away(name0, crossed, file, ref.line)
                    comp, dcls, _ = d
                    return self.comp_T(comp, dcls)
            cls = self.lib.member_class(scope, name0) if scope.kind != "<file>" else \
                scope.classes.get(name0)
            if cls is None and scope.kind != "<file>":
                imp = self.lib.imported(scope, name0, file)     # MLS 13.2
                if isinstance(imp, tuple):
                    return self.comp_T(imp[0], imp[1]) if len(ref.parts) == 1 else None
                cls = imp
            if cls is not None:
                self.not_encapsulated_away(name0, crossed, file, ref.line)
            if cls is not None and len(ref.parts) > 1:
                c = cls
                for part, _ in ref.parts[1:-1]:
                    nxt = self.lib.member_class(c, part)
                    if nxt is None:
                        return None
                    self.check_lookup_step(c, part, nxt, ref, file, ref.line)
                    c = nxt
                last = ref.parts[-1][0]
                d = self.decls(c).get(last)
                if d is None:
                    return None
                self.check_lookup_step(c, last, d[0], ref, file, ref.line)
                if c.kind == "package":
                    self.check_class_once(c)
                return self.comp_T(d[0], d[1])
            if "encapsulated" in scope.prefixes and crossed is None:
                crossed = scope
            scope = scope.parent
        return None

    def not_encapsulated_away(self, name, crossed, file, line):
        if crossed is not None:
            raise self.err(f"'{name}' is declared outside the encapsulated class "
                           f"{crossed.full_name}, where lookup stops {R_SIMPLE_LOOKUP}",
                           file, line)

    def check_encapsulation(self, name, scope, file, line):
        """Simple name lookup of a class stops at an encapsulated class (5.3.1)."""
        c, crossed = scope, None
        while c is not None:
            if self.lib.member_class(c, name) is not None or (
                    c.kind != "<file>" and self.lib.imported(c, name, file) is not None):
                self.not_encapsulated_away(name, crossed, file, line)
                return
            if "encapsulated" in c.prefixes and crossed is None:
                crossed = c
            c = c.parent

    def check_class_once(self, c):
        if id(c) not in self.classes:
            self.classes[id(c)] = c
            self.check_class(c)

    def prefixes_of(self, comp, cls):
        """The prefixes of a declaration with those of its short type (type T = input Real)."""
        return set(comp.prefixes) | self.type_chain(comp.type_name, cls, comp.line)[2]

    def comp_T(self, comp, cls):
        _, base, tp = self.type_chain(comp.type_name, cls, comp.line)
        prefixes = set(comp.prefixes) | tp
        typ = base if isinstance(base, str) else enum_type(base)
        if "constant" in prefixes:
            var = CONST
        elif "parameter" in prefixes:
            var = PARAM
        elif typ != "Real" or "discrete" in prefixes:
            var = DISCRETE
        else:
            var = CONT
        return T(typ, var, var == CONT)

    # ============================================================= inference
    def infer(self, e, ctx, env, no_event=False, func=None):
        m = getattr(self, "_i_" + type(e).__name__, None)
        if m is None:
            return UNKNOWN
        return m(e, ctx, env, no_event, func)

    def file_of(self, ctx):
        return ctx.cls.file if ctx is not None and ctx.cls is not None else self.fl.fm.file

    def _i_Num(self, e, ctx, env, ne, func):
        return T("Integer" if e.is_int else "Real", CONST)

    def _i_Bool(self, e, ctx, env, ne, func):
        return T("Boolean", CONST)

    def _i_Str(self, e, ctx, env, ne, func):
        return T("String", CONST)

    def _i_End(self, e, ctx, env, ne, func):
        return T("Integer", CONST)

    def _subscripts(self, e, ctx, env, ne, func):
        var = CONST
        for _, subs in e.parts:
            for s in subs:
                if isinstance(s, A.Colon):
                    continue
                t = self.infer(s, ctx, env, ne, func)
                var = max(var, t.var)
                if t.type in ("Real", "String"):
                    raise self.err(f"subscript of {e.dotted} is a {t.type} expression: "
                                   f"subscripts are Integer {rule('10.5', 'Indexing')}",
                                   self.file_of(ctx), e.line)
        return var

    def _i_Ref(self, e, ctx, env, ne, func):
        name0 = e.parts[0][0]
        svar = self._subscripts(e, ctx, env, ne, func)
        if len(e.parts) == 1 and name0 in env:
            t = env[name0]
            return T(t.type, max(t.var, svar), t.cont)
        if name0 == "time" and len(e.parts) == 1:
            owner = ctx.cls if ctx is not None else None
            if owner is not None and owner.kind in ("function", "connector", "record",
                                                    "package", "type"):
                raise self.err(f"time is used in the {owner.kind} {owner.name}: it is only "
                               f"available in models and blocks {R_TIME}", owner.file, e.line)
            return T("Real", CONT)
        obj = self.resolve_inst(e, ctx)
        if obj is not None:
            self.check_conditional_use(e, ctx)
        if isinstance(obj, StringVar):
            return T("String", {"constant": CONST, "parameter": PARAM}.get(obj.variability,
                                                                           DISCRETE))
        if isinstance(obj, FlatVar):
            var = self.var_of(obj)
            self.check_type_subscripts(e, ctx, env, ne, func)
            return T(vtype(obj), max(var, svar), var == CONT)
        if obj is not None:
            return UNKNOWN
        t = self.enum_ref(e, ctx)
        if t is not None:
            return t
        t = self.lexical(e, ctx)
        if t is not None:
            return T(t.type, max(t.var if func is None else CONST, svar), False)
        return UNKNOWN

    def _i_UnOp(self, e, ctx, env, ne, func):
        t = self.infer(e.operand, ctx, env, ne, func)
        if e.op == "not":
            if t.type not in (None, "Boolean"):
                raise self.err(f"'not' applied to a {t.type} expression: logical operators "
                               f"take Boolean operands {R_REL}", self.file_of(ctx), e.line)
            return T("Boolean", t.var, t.cont)
        if t.type not in (None, "Real", "Integer"):
            raise self.err(f"unary '{e.op}' applied to a {t.type} expression: arithmetic "
                           f"operators take numeric operands {R_ARITH}", self.file_of(ctx),
                           e.line)
        return t

    def _i_BinOp(self, e, ctx, env, ne, func):
        op = e.op
        a = self.infer(e.left, ctx, env, ne, func)
        b = self.infer(e.right, ctx, env, ne, func)
        var = max(a.var, b.var)
        cont = a.cont or b.cont
        f = self.file_of(ctx)
        if op in ("and", "or"):
            for t in (a, b):
                if t.type not in (None, "Boolean"):
                    raise self.err(f"'{op}' applied to a {t.type} expression: logical "
                                   f"operators take Boolean operands {R_REL}", f, e.line)
            return T("Boolean", var, cont)
        if op in ("<", "<=", ">", ">=", "==", "<>"):
            if not _compatible(a.type, b.type):
                raise self.err(f"relation '{op}' between a {a.type} and a {b.type} expression "
                               f"{R_TYPES}", f, e.line)
            if op in ("==", "<>") and func is None and "Real" in (a.type, b.type) and \
                    var > PARAM:
                raise self.err(f"'{op}' between time-varying Real expressions is only "
                               f"allowed in functions {R_REL}", f, e.line)
            if func is not None:
                var = CONST
            elif not ne and op not in ("==", "<>") and var == CONT:
                var = DISCRETE
            return T("Boolean", var, cont)
        # arithmetic
        if op in ("+", ".+") and a.type == "String" and b.type == "String":
            return T("String", var)
        for t in (a, b):
            if t.type not in (None, "Real", "Integer"):
                raise self.err(f"'{op}' applied to a {t.type} expression: arithmetic operators "
                               f"take numeric operands {R_ARITH}", f, e.line)
        if a.type is None or b.type is None:
            typ = "Real" if op in ("/", "./", "^", ".^") else None
        elif op in ("/", "./", "^", ".^") or "Real" in (a.type, b.type):
            typ = "Real"
        else:
            typ = "Integer"
        return T(typ, var, cont)

    def _i_IfExpr(self, e, ctx, env, ne, func):
        f = self.file_of(ctx)
        var, cont, typ = CONST, False, None
        vals = []
        for c, v in e.branches:
            tc = self.infer(c, ctx, env, ne, func)
            if tc.type not in (None, "Boolean"):
                raise self.err(f"if-expression condition is a {tc.type} expression: conditions "
                               f"must be Boolean {R_IFEXPR}", f, getattr(c, "line", e.line))
            var, cont = max(var, tc.var), cont or tc.cont
            vals.append(self.infer(v, ctx, env, ne, func))
        vals.append(self.infer(e.else_, ctx, env, ne, func))
        for k, t in enumerate(vals):
            if not _compatible(typ, t.type):
                raise self.err(f"if-expression branches of types {typ} and {t.type} "
                               f"{R_TYPES}", f, e.line)
            typ = t.type if k == 0 else _combine(typ, t.type)
            var, cont = max(var, t.var), cont or t.cont
        return T(typ, var, cont)

    def _elements(self, elements, ctx, env, ne, func, line):
        typ, var, cont, first = None, CONST, False, True
        for el in elements:
            t = self.infer(el, ctx, env, ne, func)
            if not _compatible(typ, t.type):
                raise self.err(f"array elements of types {typ} and {t.type} {R_TYPES}",
                               self.file_of(ctx), line)
            typ = t.type if first else _combine(typ, t.type)
            first = False
            var, cont = max(var, t.var), cont or t.cont
        return T(typ, var, cont)

    def _i_Subscripted(self, e, ctx, env, ne, func):
        t = self.infer(e.expr, ctx, env, ne, func)
        for s in e.subs:
            if not isinstance(s, A.Colon):
                t = T(t.type, max(t.var, self.infer(s, ctx, env, ne, func).var), t.cont)
        return t

    def _i_ArrayCons(self, e, ctx, env, ne, func):
        return self._elements(e.elements, ctx, env, ne, func, e.line)

    def _i_MatrixCons(self, e, ctx, env, ne, func):
        return self._elements([x for row in e.rows for x in row], ctx, env, ne, func, e.line)

    def _i_Range(self, e, ctx, env, ne, func):
        parts = [p for p in (e.start, e.step, e.stop) if p is not None]
        return self._elements(parts, ctx, env, ne, func, e.line)

    def _i_ArrayComp(self, e, ctx, env, ne, func):
        env2 = dict(env)
        for name, rng in e.iterators:
            t = self.infer(rng, ctx, env, ne, func) if rng is not None else UNKNOWN
            env2[name] = T(t.type, t.var, t.cont)
        return self.infer(e.expr, ctx, env2, ne, func)

    def _i_Call(self, e, ctx, env, ne, func):
        name = e.func.dotted
        f = self.file_of(ctx)
        if func is not None and name in _NOT_IN_FUNCTIONS:
            raise self.err(f"{name}() is used in the function {func.name}: it is not allowed "
                           f"in functions {R_FUNCTION}", f, e.line)
        if name == "noEvent" and len(e.args) == 1:
            return self.infer(e.args[0], ctx, env, True, func)
        args = [self.infer(a, ctx, env, ne, func) for a in e.args]
        kwargs = {k: self.infer(v, ctx, env, ne, func) for k, v in e.kwargs.items()}
        var = max([t.var for t in args + list(kwargs.values())], default=CONST)
        cont = any(t.cont for t in args + list(kwargs.values()))

        def need(i, types, what):
            if i < len(args) and args[i].type is not None and args[i].type not in types:
                raise self.err(f"{name}() argument {i + 1} is a {args[i].type} expression: "
                               f"{what} {R_BUILTIN}", f, e.line)

        disc = (lambda v: v) if ne or func is not None else (lambda v: min(v, DISCRETE))
        if name == "der":
            need(0, ("Real",), "der() takes a Real expression")
            if e.args and isinstance(e.args[0], A.Ref):
                obj = self.resolve_inst(e.args[0], ctx, check=False)
                if isinstance(obj, FlatVar) and self.var_of(obj) == DISCRETE:
                    raise self.err(f"der({e.args[0].dotted}) of a discrete-time variable "
                                   f"{R_DISCRETE_VAR}", f, e.line)
            return T("Real", var, cont)
        if name in ("pre", "edge", "change"):
            if name == "edge":
                need(0, ("Boolean",), "edge() takes a Boolean")
                return T("Boolean", DISCRETE)
            if name == "change":
                return T("Boolean", DISCRETE)
            return T(args[0].type if args else None, DISCRETE)
        if name in ("initial", "terminal"):
            return T("Boolean", DISCRETE)
        if name == "sample":
            for i, t in enumerate(args[:2]):
                need(i, NUMERIC, "sample() takes numbers")
                if t.var > PARAM:
                    what = "start" if i == 0 else "interval"
                    raise self.err(f"sample(): the {what} is a {VAR_NAME[t.var]} expression; it "
                                   f"must be a parameter expression {R_SAMPLE}", f, e.line)
            return T("Boolean", DISCRETE)
        if name == "smooth":
            return args[1] if len(args) > 1 else UNKNOWN
        if name == "homotopy":
            t = kwargs.get("actual", args[0] if args else UNKNOWN)
            return T(t.type, var, cont)
        if name == "abs":
            need(0, NUMERIC, "abs() takes a number")
            return T(args[0].type if args else None, var, cont)
        if name == "sign":
            need(0, NUMERIC, "sign() takes a number")
            return T("Integer", var, cont)
        if name in _REAL_MATH:
            for i in range(len(args)):
                need(i, NUMERIC, f"{name}() takes numbers")
            self.check_domain(name, e, f)
            return T("Real", var, cont)
        if name == "integer":
            need(0, NUMERIC, "integer() takes a number")
            return T("Integer", disc(var), cont)
        if name in ("floor", "ceil"):
            need(0, NUMERIC, f"{name}() takes a number")
            return T("Real", disc(var), cont)
        if name in ("div", "mod", "rem"):
            for i in range(len(args)):
                need(i, NUMERIC, f"{name}() takes numbers")
            typ = "Real" if any(t.type == "Real" for t in args) else \
                "Integer" if all(t.type == "Integer" for t in args) else None
            return T(typ, disc(var) if name == "div" else var, cont)
        if name in ("min", "max"):
            typ = None
            for i, t in enumerate(args):
                if not is_enum_type(t.type):        # min(E.a, E.b), max(E) (4.9.5, 10.3.4)
                    need(i, ("Real", "Integer", "Boolean"), f"{name}() takes numbers or "
                         "Booleans")
                if not _compatible(typ, t.type):
                    raise self.err(f"{name}() of a {typ} and a {t.type} {R_TYPES}", f, e.line)
                typ = t.type if i == 0 else _combine(typ, t.type)
            return T(typ, var, cont)
        if name in ("size", "ndims"):
            self.check_size(e, ctx)
            return T("Integer", CONST)
        if name in ("zeros", "ones", "identity"):
            return T("Integer", var)
        if name in ("fill",):
            return T(args[0].type if args else None, var, cont)
        if name in ("sum", "product", "transpose", "symmetric", "diagonal", "scalar",
                    "vector", "matrix", "skew"):
            return T(args[0].type if args else None, var, cont)
        if name in ("cross", "outerProduct"):
            return T("Real" if any(t.type == "Real" for t in args) else None, var, cont)
        if name == "linspace":
            return T("Real", var, cont)
        if name == "cat":
            return T(_combine_all([t.type for t in args[1:]]), var, cont)
        if name == "delay":
            return T(args[0].type if args else None, var, cont)
        if name == "String":
            return T("String", var)
        if name == "Integer":
            # Integer(e) gives the ordinal of an enumeration value (4.9.5.2)
            if args and args[0].type is not None and not is_enum_type(args[0].type):
                raise self.err(f"Integer() argument is a {args[0].type} expression: Integer() "
                               f"converts an enumeration value {R_ENUM}", f, e.line)
            return T("Integer", var, cont)
        if name in ("Integer", "Real", "Boolean"):
            return UNKNOWN
        if name in ("assert", "terminate", "reinit", "cardinality", "inStream", "actualStream",
                    "semiLinear", "spatialDistribution", "getInstanceName"):
            return UNKNOWN
        return self.user_call(e, ctx, args, kwargs, var, cont, func)

    def check_domain(self, name, e, f):
        """Literal arguments outside the domain of asin, acos, sqrt, log (3.7.3)."""
        if len(e.args) != 1:
            return
        x = _literal(e.args[0])
        if x is None:
            return
        bad = (name in ("asin", "acos") and not -1 <= x <= 1) or \
            (name == "sqrt" and x < 0) or (name in ("log", "log10") and x <= 0)
        if bad:
            raise self.err(f"{name}({x:g}): the argument is outside the domain of {name} "
                           f"{rule('3.7.3', 'Elementary Mathematical Functions')}", f, e.line)

    def check_size(self, e, ctx):
        if len(e.args) != 2 or not isinstance(e.args[0], A.Ref):
            return
        k = e.args[1]
        if isinstance(k, (A.ArrayCons, A.MatrixCons)):
            raise self.err("size(A, i): the dimension i must be a scalar Integer "
                           f"{rule('10.3.1', 'Array Dimension and Size Functions')}",
                           self.file_of(ctx), e.line)
        obj = self.resolve_inst(e.args[0], ctx, check=False)
        if isinstance(obj, FlatVar) and isinstance(k, A.Num) and k.is_int and \
                not any(subs for _, subs in e.args[0].parts):
            n = len(obj.dims)
            if not 1 <= k.value <= n:
                raise self.err(f"size({e.args[0].dotted}, {int(k.value)}): the dimension must "
                               f"be between 1 and {n} "
                               f"{rule('10.3.1', 'Array Dimension and Size Functions')}",
                               self.file_of(ctx), e.line)

    def user_call(self, e, ctx, args, kwargs, var, cont, func):
        scope = ctx.cls if ctx is not None else None
        if scope is None:
            return UNKNOWN
        if len(e.func.parts) > 1 and not self.resolve_inst(
                A.Ref(e.func.parts[:1], line=e.line), ctx, check=False):
            self.class_path(e.func, scope, scope.file, e.line)
        fcls = self.lookup(e.func, scope, e.line, scope.file)
        if fcls is None or isinstance(fcls, str) or fcls.kind != "function":
            return UNKNOWN
        f = self.file_of(ctx)
        if "partial" in fcls.prefixes:
            raise self.err(f"the partial function {fcls.full_name} is called: a function "
                           f"called in a simulation model shall not be partial {R_FUNCTION}",
                           f, e.line)
        self.functions.setdefault(id(fcls), fcls)
        decls = self.decls(fcls) if fcls.short_base is None else {}
        inputs = [(c, dc) for c, dc, _ in decls.values() if "input" in self.prefixes_of(c, dc)]
        outputs = [(c, dc) for c, dc, _ in decls.values() if "output" in self.prefixes_of(c, dc)]
        given = list(zip(inputs, args))
        by_name = {c.name: (c, dc) for c, dc in inputs}
        for k, t in kwargs.items():
            if k in by_name:
                given.append((by_name[k], t))
        for (c, dc), t in given:
            _, base, _ = self.type_chain(c.type_name, dc, c.line)
            if isinstance(base, str):
                self.assignable(base, t.type, f"input {c.name} of {fcls.name}", "given", f,
                                e.line, R_ARGS)
        typ = None
        if outputs:
            _, base, _ = self.type_chain(outputs[0][0].type_name, outputs[0][1],
                                         outputs[0][0].line)
            typ = base if isinstance(base, str) else None
        if func is not None:
            var = CONST
        return T(typ, var, cont)

    # ============================================================== equations
    def equation(self, eq, ctx, env, initial, in_when):
        f = self.file_of(ctx)
        if isinstance(eq, A.EqSimple):
            if isinstance(eq.lhs, A.Tuple):
                self.infer(eq.rhs, ctx, env)
                return
            a = self.infer(eq.lhs, ctx, env)
            b = self.infer(eq.rhs, ctx, env)
            if not _compatible(a.type, b.type):
                raise self.err(f"equation between a {a.type} and a {b.type} expression: the two "
                               f"sides must be type compatible "
                               f"{rule('8.3.1', 'Simple Equality Equations')} {R_TYPES}",
                               f, eq.line)
            if not (in_when or initial) and a.type not in (None, "Real") and \
                    b.type not in (None, "Real") and CONT in (a.var, b.var):
                raise self.err(f"equation between {a.type} expressions with a continuous-time "
                               f"side: both sides of a non-Real equation must be discrete-time "
                               f"{R_DISCRETE_EQ}", f, eq.line)
            # in a when-clause the left side is the variable the equation assigns
            for side, other in ((eq.lhs, b),) if in_when else ((eq.lhs, b), (eq.rhs, a)):
                if not isinstance(side, A.Ref):
                    continue
                v = self.resolve_inst(side, ctx, check=False)
                if not isinstance(v, FlatVar) or v.type not in ("Integer", "Boolean") or \
                        v.variability in ("parameter", "constant"):
                    continue
                if other.type == "Real" and (in_when or not other.cont):
                    raise self.err(f"the equation can only determine the {v.type} variable "
                                   f"{side.dotted}, and its other side is a Real expression: a "
                                   f"Real is not converted to {v.type} {R_COERCE} {R_VAR}",
                                   f, eq.line)
            if in_when and isinstance(eq.lhs, A.Ref):
                self.check_when_target(eq.lhs, ctx)
        elif isinstance(eq, A.EqFor):
            env2 = dict(env)
            for name, rng in eq.iterators:
                t = self.infer(rng, ctx, env) if rng is not None else UNKNOWN
                env2[name] = T(t.type, t.var)
            for sub in eq.body:
                self.equation(sub, ctx, env2, initial, in_when)
        elif isinstance(eq, A.EqIf):
            for cond, body in eq.branches:
                t = self.infer(cond, ctx, env)
                if t.type not in (None, "Boolean"):
                    raise self.err(f"if-equation condition is a {t.type} expression: it must be "
                                   f"Boolean {R_IFEQ}", f, getattr(cond, "line", 0) or eq.line)
                for sub in body:
                    self.equation(sub, ctx, env, initial, in_when)
            for sub in eq.else_:
                self.equation(sub, ctx, env, initial, in_when)
        elif isinstance(eq, A.EqWhen):
            for cond, body in eq.branches:
                t = self.infer(cond, ctx, env)
                if t.type not in (None, "Boolean"):
                    raise self.err(f"when-condition is a {t.type} expression: it must be "
                                   f"Boolean {R_WHEN}", f, getattr(cond, "line", 0) or eq.line)
                for sub in body:
                    self.equation(sub, ctx, env, initial, True)
        elif isinstance(eq, A.EqCall):
            self.call_equation(eq.call, ctx, env, in_when, eq.line)

    def check_when_target(self, ref, ctx):
        """4.5.3: a variable assigned in a when-clause is not declared in a model or block
        component."""
        inst = ctx.inst
        if not isinstance(inst, Instance):
            return
        obj = inst
        for name, _ in ref.parts[:-1]:
            if not isinstance(obj, Instance) or name not in obj.members:
                return
            obj = obj.members[name]
            if isinstance(obj, Instance) and obj.cls is not None and \
                    obj.cls.kind in ("model", "block"):
                raise self.err(f"{ref.dotted} is assigned in a when-clause but declared in "
                               f"{obj.path}, a {obj.cls.kind} component {R_DISCRETE_VAR}",
                               self.file_of(ctx), ref.line)

    def call_equation(self, call, ctx, env, in_when, line):
        name = call.func.dotted
        f = self.file_of(ctx)
        if name == "reinit":
            if not in_when:
                raise self.err(f"reinit() outside a when-equation {R_REINIT}", f, line)
            if len(call.args) != 2 or not isinstance(call.args[0], A.Ref):
                raise self.err(f"reinit(x, expr): x must be a variable {R_REINIT}", f, line)
            x = call.args[0]
            v = self.resolve_inst(x, ctx)
            if isinstance(v, FlatVar):
                if v.variability in ("parameter", "constant") or v.type != "Real":
                    what = v.variability if v.variability in ("parameter", "constant") else \
                        f"{v.type} variable"
                    raise self.err(f"reinit({x.dotted}, ...): {x.dotted} is a {what}; reinit "
                                   f"applies to a continuous-time Real state {R_REINIT}",
                                   f, line)
                if id(v) not in self.der_vars:
                    raise self.err(f"reinit({x.dotted}, ...): {x.dotted} is not a state (it "
                                   f"does not appear in der()); reinit applies to states "
                                   f"{R_REINIT}", f, line)
            t = self.infer(call.args[1], ctx, env)
            self.assignable("Real", t.type, f"reinit of {x.dotted}", "given", f, line, R_REINIT)
            return
        if name == "assert":
            if call.args:
                t = self.infer(call.args[0], ctx, env)
                if t.type not in (None, "Boolean"):
                    raise self.err(f"assert condition is a {t.type} expression: it must be "
                                   f"Boolean {rule('8.3.7', 'assert')}", f, line)
            self.assert_message(call, ctx, env, None, rule('8.3.7', 'assert'), line)
            return
        self.infer(call, ctx, env)

    def assert_message(self, call, ctx, env, func, why, line):
        msg = call.args[1] if len(call.args) > 1 else call.kwargs.get("message")
        if msg is not None:
            t = self.infer(msg, ctx, env, func=func)
            if t.type not in (None, "String"):
                raise self.err(f"assert message is a {t.type} expression: it must be a String "
                               f"{why}", self.file_of(ctx), line)
        for a in call.args[2:]:
            self.infer(a, ctx, env, func=func)

    # ============================================================= statements
    def statement(self, st, ctx, env, in_when, func, initial=False):
        f = self.file_of(ctx)
        if isinstance(st, A.Assign):
            t = self.infer(st.value, ctx, env, func=func)
            targets = [st.target] if isinstance(st.target, A.Ref) else \
                [e for e in st.target.elements if e is not None] \
                if isinstance(st.target, A.Tuple) else []
            for tg in targets:
                self._subscripts(tg, ctx, env, False, func)
                if func is not None:
                    self.function_target(tg, func, t if isinstance(st.target, A.Ref) else None,
                                         f)
                    continue
                v = self.resolve_inst(tg, ctx)
                if v is not None:
                    self.check_conditional_use(tg, ctx)
                if not isinstance(v, FlatVar):
                    continue
                if v.variability in ("parameter", "constant"):
                    raise self.err(f"assignment to the {v.variability} {tg.dotted} "
                                   f"{R_ASSIGN}", f, st.line)
                if isinstance(st.target, A.Ref):
                    self.assignable(vtype(v), t.type, f"variable {tg.dotted}", "assigned", f,
                                    st.line, R_TYPES)
                    dv = self.declared_var(v)
                    if not (in_when or initial) and t.var > dv:
                        raise self.err(f"{VAR_NAME[dv]} {v.type} {tg.dotted} is assigned a "
                                       f"{VAR_NAME[t.var]} expression {R_VAR}", f, st.line)
                if in_when:
                    self.check_when_target(tg, ctx)
        elif isinstance(st, A.IfStmt):
            for cond, body in st.branches:
                self.condition(cond, ctx, env, func, "if-statement condition", R_IFSTMT, st.line)
                for sub in body:
                    self.statement(sub, ctx, env, in_when, func, initial)
            for sub in st.else_:
                self.statement(sub, ctx, env, in_when, func, initial)
        elif isinstance(st, A.WhileStmt):
            self.condition(st.cond, ctx, env, func, "while condition", R_WHILE, st.line)
            for sub in st.body:
                self.statement(sub, ctx, env, in_when, func, initial)
        elif isinstance(st, A.ForStmt):
            env2 = dict(env)
            for name, rng in st.iterators:
                t = self.infer(rng, ctx, env, func=func) if rng is not None else UNKNOWN
                env2[name] = T(t.type, t.var)
            for sub in st.body:
                self.statement(sub, ctx, env2, in_when, func, initial)
        elif isinstance(st, A.WhenStmt):
            if func is not None:
                raise self.err(f"when-statement in the function {func.name} {R_FUNCTION}",
                               f, st.line)
            for cond, body in st.branches:
                self.condition(cond, ctx, env, func, "when-condition", R_WHENSTMT, st.line)
                for sub in body:
                    self.statement(sub, ctx, env, True, func, initial)
        elif isinstance(st, A.CallStmt):
            name = st.call.func.dotted
            if name == "assert" and st.call.args:
                t = self.infer(st.call.args[0], ctx, env, func=func)
                if t.type not in (None, "Boolean"):
                    raise self.err(f"assert condition is a {t.type} expression: it must be "
                                   f"Boolean {rule('11.2.8.1', 'Assert-Statement')}", f,
                                   st.line)
                self.assert_message(st.call, ctx, env, func,
                                    rule('11.2.8.1', 'Assert-Statement'), st.line)
            else:
                self.infer(st.call, ctx, env, func=func)

    def condition(self, cond, ctx, env, func, what, why, line):
        t = self.infer(cond, ctx, env, func=func)
        if t.type not in (None, "Boolean"):
            raise self.err(f"{what} is a {t.type} expression: it must be Boolean {why}",
                           self.file_of(ctx), getattr(cond, "line", 0) or line)

    # ============================================================== functions
    def check_function(self, fcls):
        f = fcls.file
        self.check_class_once(fcls)
        if fcls.short_base is not None:
            return
        for comp, dcls, prot in self.decls(fcls).values():
            if not prot and not ({"input", "output", "constant"} & self.prefixes_of(comp, dcls)):
                raise self.err(f"function {fcls.name}: the public component {comp.name} is "
                               f"neither input nor output {R_FUNCTION}", dcls.file, comp.line)
        if fcls.equations or fcls.initial_equations:
            raise self.err(f"function {fcls.name} has an equation section {R_FUNCTION}", f,
                           self._first_line(fcls))
        if fcls.initial_algorithms:
            raise self.err(f"function {fcls.name} has an initial algorithm {R_FUNCTION}", f,
                           self._first_line(fcls))
        if len(fcls.algorithms) > 1:
            raise self.err(f"function {fcls.name} has more than one algorithm section "
                           f"{R_FUNCTION}", f, fcls.algorithms[1][0].line
                           if fcls.algorithms[1] else fcls.line)
        from .instance import Ctx
        ctx = Ctx(None, fcls)
        env = {}
        for comp, dcls, _ in self.decls(fcls).values():
            env[comp.name] = T(self.comp_T(comp, dcls).type, CONST)
        for comp, dcls, _ in self.decls(fcls).values():
            if comp.mod is not None and comp.mod.value is not None:
                t = self.infer(comp.mod.value, Ctx(None, dcls), env, func=fcls)
                self.assignable(env[comp.name].type, t.type, f"{comp.name} of {fcls.name}",
                                "bound to", dcls.file, comp.line, R_DECL_EQ)
        for stmts in fcls.algorithms:
            for st in stmts:
                self.statement(st, ctx, env, False, fcls)

    def function_target(self, ref, fcls, t, f):
        d = self.decls(fcls).get(ref.parts[0][0])
        if d is None:
            return
        comp, dcls, _ = d
        if "input" in self.prefixes_of(comp, dcls):
            raise self.err(f"function {fcls.name} assigns its input {comp.name}: inputs are "
                           f"read-only {R_FUNCTION}", f, ref.line)
        if t is not None and len(ref.parts) == 1:
            ct = self.comp_T(comp, dcls)
            self.assignable(ct.type, t.type, f"{comp.name} of {fcls.name}", "assigned", f,
                            ref.line, R_TYPES)

    # ============================================================ connections
    def connector_of(self, ref, ctx):
        """Conn of a connector reference; checks its form (9.1) and access (4.1)."""
        f = self.file_of(ctx)
        inst = ctx.inst
        obj = inst
        first_conn = None
        causality = None
        expandable = False
        for k, (name, _) in enumerate(ref.parts):
            if not isinstance(obj, Instance) or name not in obj.members:
                return None
            if k > 0 and obj.cls is not None and self.protected(obj.cls, name):
                raise self.err(f"connect: '{ref.dotted}': {name} is a protected element of "
                               f"{obj.cls.full_name} {R_ACCESS}", f, ref.line)
            parent = obj
            obj = obj.members[name]
            if first_conn is None and self.is_connector_elem(parent, name, obj):
                first_conn = k
            if isinstance(obj, Instance):
                causality = self.causality_of(parent, name) or causality
                expandable = expandable or (obj.cls is not None and
                                            "expandable" in obj.cls.prefixes)
        if first_conn is None:
            what = "a component" if isinstance(obj, Instance) else "a variable"
            raise self.err(f"connect: '{ref.dotted}' is {what}, not a connector {R_CONNECT}",
                           f, ref.line)
        if first_conn > 1:
            raise self.err(f"connect: '{ref.dotted}' is not of the form c or m.c (a connector "
                           f"of this class or of one of its components) {R_CONNECT}", f,
                           ref.line)
        public = not (inst.cls is not None and self.protected(inst.cls, ref.parts[0][0]))
        return Conn(obj, first_conn == 0, public, expandable, self.leaves(obj, causality))

    def causality_of(self, parent, name):
        """input/output given by the declaration of a structured component (4.4.2.2)."""
        d = self.decls(parent.cls).get(name) if parent.cls is not None else None
        if d is None:
            return None
        p = self.prefixes_of(d[0], d[1])
        return "input" if "input" in p else "output" if "output" in p else None

    def is_connector_elem(self, parent, name, obj):
        if isinstance(obj, Instance):
            return obj.is_connector
        if parent.is_connector:
            return True
        d = self.decls(parent.cls).get(name) if parent.cls is not None else None
        if d is None:
            return False
        chain, _, _ = self.type_chain(d[0].type_name, d[1], d[0].line)
        return self.is_connector_type(chain)

    def leaves(self, obj, causality):
        """[(name, FlatVar, causality)] of a connector, its inherited input/output applied."""
        if isinstance(obj, FlatVar):
            return [("", obj, obj.causality if obj.causality != "local" else
                     causality or "local")]
        out = []
        for name, m in obj.members.items():
            if isinstance(m, FlatVar):
                out.append((name, m, m.causality if m.causality != "local" else
                            causality or "local"))
            else:
                sub = self.causality_of(obj, name) or causality
                out.extend((f"{name}.{n}", v, c) for n, v, c in self.leaves(m, sub))
        return out

    def check_connections(self):
        by_level = {}
        for eq, ctx in self.fl.connects:
            by_level.setdefault(id(ctx.inst), []).append((eq, ctx))
        for conns in by_level.values():
            self.check_level(conns)

    def check_level(self, conns):
        parent = {}
        sources = {}

        def find(x):
            while parent.get(x, x) != x:
                x = parent[x]
            return x

        causal_sets = set()
        last_line = {}
        for eq, ctx in conns:
            f = self.file_of(ctx)
            ca = self.connector_of(eq.a, ctx)
            cb = self.connector_of(eq.b, ctx)
            if ca is None or cb is None:
                continue
            la, lb = ca.leaves, cb.leaves
            if [n for n, _, _ in la] != [n for n, _, _ in lb]:
                continue                # reported by process_connections
            for (n, va, cau_a), (_, vb, cau_b) in zip(la, lb):
                label = f"connect({eq.a.dotted}, {eq.b.dotted})" + (f": '{n}'" if n else "")
                if vtype(va) != vtype(vb):
                    raise self.err(f"{label} connects a {vtype(va)} to a {vtype(vb)}: matched "
                                   f"variables must have the same primitive type {R_CONN}",
                                   f, eq.line)
                if tuple(va.dims) != tuple(vb.dims):
                    raise self.err(f"{label} connects variables of sizes {list(va.dims)} and "
                                   f"{list(vb.dims)} {R_CONN}", f, eq.line)
                pa = va.variability in ("parameter", "constant")
                pb = vb.variability in ("parameter", "constant")
                if (pa or pb) and va.variability != vb.variability:
                    raise self.err(f"{label} connects a {va.variability} to a "
                                   f"{vb.variability}: parameters connect only to parameters "
                                   f"and constants to constants {R_CONN}", f, eq.line)
                if ca.expandable or cb.expandable:
                    continue            # elements of expandable connectors take causality
                causal_a = cau_a in ("input", "output")
                causal_b = cau_b in ("input", "output")
                if causal_a != causal_b:
                    raise self.err(f"{label} connects a causal (input/output) variable to a "
                                   f"non-causal one {R_CONN}", f, eq.line)
                if not causal_a or pa:
                    continue
                ka, kb = id(va), id(vb)
                for key, v, cau, c in ((ka, va, cau_a, ca), (kb, vb, cau_b, cb)):
                    if key not in parent:
                        parent[key] = key
                        src = (c.outside and c.public and cau == "input") or \
                            (not c.outside and cau == "output")
                        sources[key] = {key: self.src_name(v, c.outside)} if src else {}
                ra, rb = find(ka), find(kb)
                if ra != rb:
                    parent[ra] = rb
                    sources[rb].update(sources.pop(ra))
                    causal_sets.discard(ra)
                causal_sets.add(rb)
                last_line[rb] = (f, eq.line, partial_ctx(ctx))
                if len(sources[rb]) > 1:
                    names = " and ".join(sorted(sources[rb].values()))
                    raise self.err(f"connect({eq.a.dotted}, {eq.b.dotted}): the connection set "
                                   f"has more than one source of its signal ({names}) {R_CONN}",
                                   f, eq.line)
        for root in causal_sets:
            r = find(root)
            if r != root:
                continue
            f, line, is_partial = last_line[r]
            if not sources[r] and not is_partial:
                raise self.err("connection set of inputs without a source: it must contain one "
                               "inside output or one public outside input "
                               f"{R_CONN}", f, line)

    def src_name(self, v, outside):
        kind = "outside input" if outside else "inside output"
        return f"{v.name} ({kind})"


@dataclass
class Conn:
    """A connector reference of a connect-equation."""
    obj: object
    outside: bool
    public: bool
    expandable: bool
    leaves: list


def enum_type(cls):
    """The type name the inference gives the values of an enumeration class, else None."""
    if getattr(cls, "enum_literals", None) is None:
        return None
    return f"enumeration {cls.full_name}"


def is_enum_type(typ):
    return typ is not None and typ.startswith("enumeration ")


def vtype(v):
    """The type of a FlatVar for the checks: its enumeration type, else Real, Integer..."""
    return enum_type(v.enum) if v.enum is not None else v.type


def partial_ctx(ctx):
    inst = ctx.inst
    return inst is not None and inst.cls is not None and "partial" in inst.cls.prefixes


def _literal(e):
    if isinstance(e, A.Num):
        return float(e.value)
    if isinstance(e, A.UnOp) and e.op == "-" and isinstance(e.operand, A.Num):
        return -float(e.operand.value)
    return None


def _same_ast(a, b):
    """Structural equality of AST nodes, ignoring where they were written."""
    if type(a) is not type(b):
        return False
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(_same_ast(x, y) for x, y in zip(a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same_ast(a[k], b[k]) for k in a)
    if isinstance(a, A.Node):
        return all(_same_ast(v, getattr(b, k)) for k, v in vars(a).items()
                   if k not in ("line", "file", "parent"))
    return a == b


def _compatible(a, b):
    if a is None or b is None:
        return True
    if a in NUMERIC and b in NUMERIC:
        return True
    return a == b


def _combine(a, b):
    if a is None or b is None:
        return None
    if a == b:
        return a
    if a in NUMERIC and b in NUMERIC:
        return "Real"
    return None


def _combine_all(types):
    out = None
    for k, t in enumerate(types):
        out = t if k == 0 else _combine(out, t)
    return out


def _operator_record_in(cls, depth=0):
    """An operator record declared (at any depth) inside ``cls``, else None."""
    for c in cls.classes.values():
        if c.kind == "record" and "operator" in c.prefixes:
            return c
        if depth < 10:
            found = _operator_record_in(c, depth + 1)
            if found is not None:
                return found
    return None
