"""Loading Modelica sources and looking classes up by name.

A package stored as a directory (``Pkg/package.mo`` plus one file or folder
per class) is read whole; a single ``.mo`` file may hold several classes.
"""

from __future__ import annotations

from pathlib import Path

from . import ast as A
from .errors import ModelError, ModelicaSyntaxError, UnsupportedConstruct
from .parser import parse_file

__all__ = ["Library", "BUILTIN_TYPES"]

BUILTIN_TYPES = {"Real", "Integer", "Boolean", "String"}

# functions and operators of the language (chapter 3, 10 and 16 of the specification): a
# call of one that the exporter does not translate is refused as unsupported, not as unknown
BUILTIN_FUNCTIONS = {
    "abs", "sign", "sqrt", "div", "mod", "rem", "ceil", "floor", "integer", "sin", "cos",
    "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "log10",
    "der", "delay", "cardinality", "homotopy", "semiLinear", "inStream", "actualStream",
    "spatialDistribution", "getInstanceName", "initial", "terminal", "noEvent", "smooth",
    "sample", "pre", "edge", "change", "reinit", "assert", "terminate", "ndims", "size",
    "scalar", "vector", "matrix", "identity", "diagonal", "zeros", "ones", "fill",
    "linspace", "min", "max", "sum", "product", "transpose", "outerProduct", "symmetric",
    "cross", "skew", "cat", "array", "String", "Integer", "Clock", "previous", "hold",
    "subSample", "superSample", "shiftSample", "backSample", "noClock", "interval",
    "firstTick", "transition", "initialState", "activeState", "ticksInState",
    "timeInState",
}


class UnsupportedName(UnsupportedConstruct, ModelError):
    """A name that is no class of the loaded files but valid Modelica the exporter does not
    translate (a built-in function, a function called through a component). It is reported
    as an unsupported construct; code that only probes for a class sees a failed lookup
    (a ModelError)."""


class Library:
    """All classes reachable from a set of files and package directories."""

    def __init__(self):
        self.root = A.ClassDef(name="<root>", kind="<file>")
        self.files = []

    # --------------------------------------------------------------- loading
    def load(self, path) -> "Library":
        """Load a ``.mo`` file, or the whole package the file belongs to."""
        path = Path(path).resolve()
        if path.is_dir():
            self._load_package_dir(path, self.root)
            return self
        if not path.exists():
            raise ModelError(f"no such Modelica file: {path}")
        top = path.parent if path.name == "package.mo" else path
        # climb to the outermost directory package containing the file
        pkg_dir = None
        d = path.parent
        while (d / "package.mo").exists():
            pkg_dir = d
            d = d.parent
        if pkg_dir is not None:
            self._load_package_dir(pkg_dir, self.root)
        else:
            self._load_file(top, self.root)
        return self

    def _load_file(self, path, parent):
        sd = parse_file(path)
        self.files.append(str(path))
        for cls in sd.classes:
            self._attach(cls, parent)
        return sd

    def _attach(self, cls, parent):
        if cls.name in parent.classes:
            old = parent.classes[cls.name]
            if old.file != cls.file:
                raise ModelError(f"class {cls.name} is defined twice "
                                 f"({old.file} and {cls.file})", cls.file, cls.line)
        cls.parent = parent
        parent.classes[cls.name] = cls

    def _load_package_dir(self, d: Path, parent):
        if d.name in parent.classes and parent.classes[d.name].file == str(d / "package.mo"):
            return
        sd = parse_file(d / "package.mo")
        self.files.append(str(d / "package.mo"))
        if len(sd.classes) != 1 or sd.classes[0].name != d.name:
            raise ModelicaSyntaxError(f"package.mo must define exactly the package {d.name}",
                                      str(d / "package.mo"))
        pkg = sd.classes[0]
        self._attach(pkg, parent)
        for entry in sorted(d.iterdir()):
            if entry.is_dir() and (entry / "package.mo").exists():
                self._load_package_dir(entry, pkg)
            elif entry.suffix == ".mo" and entry.name != "package.mo":
                sub = parse_file(entry)
                self.files.append(str(entry))
                expected = pkg.full_name
                if sub.within is not None and sub.within != expected:
                    raise ModelicaSyntaxError(
                        f"'within {sub.within};' does not match the package {expected}",
                        str(entry), 1)
                for cls in sub.classes:
                    self._attach(cls, pkg)

    # --------------------------------------------------------------- lookup
    def find(self, dotted: str) -> A.ClassDef:
        """Find a class by its full name, e.g. ``ArmTracking.Scenarios.MotorStep``."""
        c = self.root
        for part in dotted.split("."):
            nxt = self.member_class(c, part)
            if nxt is None:
                known = ", ".join(sorted(c.classes)) or "none"
                raise ModelError(f"class {dotted} not found (no '{part}' in "
                                 f"{c.full_name or 'the loaded files'}; known: {known})")
            c = nxt
        return c

    def member_class(self, cls, name, _seen=None, _notes=None):
        """A class named ``name`` declared in ``cls`` or inherited by it.

        The base classes of ``cls`` are looked up from ``cls`` itself, among its local
        classes and then in the enclosing scopes (section 7.1; an extends-clause cannot
        influence the lookup of another extends-clause of the same class). A base class
        that cannot be found contributes nothing here (``_notes`` records it); the error is
        reported where the class is instantiated."""
        if name in cls.classes:
            return cls.classes[name]
        _seen = _seen if _seen is not None else set()
        if id(cls) in _seen:
            return None
        _seen.add(id(cls))
        for ext in cls.extends:
            try:
                base = self.lookup(ext.name, cls, ext.line, cls.file, extends_of=cls)
            except ModelError:
                if _notes is not None:
                    _notes.append(f"base class {ext.name.dotted} of {cls.full_name} not found")
                continue
            if not isinstance(base, str):
                found = self.member_class(base, name, _seen, _notes)
                if found is not None:
                    return found
        return None

    # -------------------------------------------------------------- imports
    def imported(self, cls, name, file=""):
        """What ``name`` stands for through the import-clauses of ``cls`` (section 13.2; the
        clauses are not inherited): a ClassDef, (Component, package) for a component of a
        package, or None. Qualified and renaming imports come before unqualified ones (5.3.1); a name
        found through two unqualified imports is ambiguous."""
        imps = getattr(cls, "imports", None)
        if not imps:
            return None
        for imp in imps:
            if not imp.unqualified and imp.name == name:
                pkg = self.import_package(imp, imp.path[:-1], file or cls.file)
                return self.package_element(pkg, imp.path[-1], imp, file or cls.file) \
                    if pkg is not None else self._top_level(imp, file or cls.file)
        hits = []
        for imp in imps:
            if imp.unqualified:
                pkg = self.import_package(imp, imp.path, file or cls.file)
                el = self.package_element(pkg, name, imp, file or cls.file, missing_ok=True)
                if el is not None:
                    hits.append((imp, el))
        if len(hits) > 1:
            raise ModelError(f"'{name}' is found through the unqualified imports of "
                             f"{'.'.join(hits[0][0].path)}.* and "
                             f"{'.'.join(hits[1][0].path)}.* (MLS 5.3.1 Simple Name Lookup: "
                             "an unqualified import that finds a name must be the only one)",
                             file or cls.file, hits[1][0].line)
        return hits[0][1] if hits else None

    def _top_level(self, imp, file):
        """``import A;``: the class A of the unnamed top-level package."""
        found = self.root.classes.get(imp.path[0])
        if found is None:
            raise ModelError(f"import {imp.path[0]}: no top-level class {imp.path[0]} "
                             "(MLS 13.2.1 Lookup of Imported Names)", file, imp.line)
        return found

    def import_package(self, imp, path, file):
        """The package an import-clause imports from, looked up from the top level; it must
        be a package (13.2.1). None for a top-level definition (``import A;``)."""
        if not path:
            return None
        c = self.root
        for part in path:
            nxt = self.member_class(c, part)
            if nxt is None:
                raise ModelError(f"import {'.'.join(imp.path)}: no class {part} in "
                                 f"{c.full_name or 'the top level'} (the name of an import is "
                                 "fully qualified, MLS 13.2.1 Lookup of Imported Names)",
                                 file, imp.line)
            c = nxt
        if c.kind != "package":
            raise ModelError(f"import {'.'.join(imp.path)}{'.*' if imp.unqualified else ''}: "
                             f"{c.full_name} is a {c.kind}, and definitions can only be "
                             "imported from packages (MLS 13.2.1 Lookup of Imported Names)",
                             file, imp.line)
        return c

    def package_element(self, pkg, name, imp, file, missing_ok=False):
        """The public class or component ``name`` of the package ``pkg``."""
        el = self.member_class(pkg, name)
        if el is None:
            el = next(((c, pkg) for c in pkg.components if c.name == name), None)
        if el is not None and name in pkg.protected_names:
            if missing_ok:
                return None
            raise ModelError(f"import {'.'.join(imp.path)}: {name} is a protected element of "
                             f"{pkg.full_name} (MLS 13.2 Importing Definitions from a "
                             "Package: only public definitions are imported)", file, imp.line)
        if el is None and not missing_ok:
            raise ModelError(f"import {'.'.join(imp.path)}: no element {name} in "
                             f"{pkg.full_name} (MLS 13.2.1 Lookup of Imported Names)", file,
                             imp.line)
        return el

    def check_imports(self, cls):
        """Every import-clause of ``cls`` names a public definition of a package, and two
        qualified imports do not have the same name (13.2.2)."""
        seen = {}
        for imp in getattr(cls, "imports", []):
            if imp.unqualified:
                self.import_package(imp, imp.path, cls.file)
                continue
            if imp.name in seen:
                raise ModelError(f"two import-clauses of {cls.full_name} import the name "
                                 f"{imp.name} (lines {seen[imp.name]} and {imp.line}) (MLS "
                                 "13.2.2 Rules for Import-Clauses)", cls.file, imp.line)
            seen[imp.name] = imp.line
            self.imported(cls, imp.name, cls.file)

    def function_via_component(self, ref, owner, file, line):
        """``a.B.f(...)`` (5.3.2): a function named through a scalar component ``a`` of
        ``owner``, the other parts naming classes; None when the component's class cannot be
        found (the caller reports the name as unsupported)."""
        comp = next(c for c in owner.components if c.name == ref.parts[0][0])
        rule = "(MLS 5.3.2 Composite Name Lookup)"
        if comp.dims or comp.type_dims:
            raise ModelError(f"'{ref.dotted}': a function is named through the array component "
                             f"{comp.name} {rule}", file, line)
        try:
            found = self.lookup(comp.type_name, owner, comp.line, owner.file)
        except ModelError:
            return None
        for part, _ in ref.parts[1:]:
            if isinstance(found, str):
                return None
            nxt = self.member_class(found, part)
            if nxt is None:
                what = "a component, not a class" if any(
                    c.name == part for c in found.components) else "not a class of it"
                raise ModelError(f"'{ref.dotted}': {part} is {what} of {found.full_name}: only "
                                 f"classes may follow the component {comp.name} {rule}",
                                 file, line)
            if nxt.replaceable or nxt.redeclare:
                # the component's instance may have redeclared it: static lookup cannot tell
                raise UnsupportedName(f"function called through a component ('{ref.dotted}') "
                                      f"whose class {nxt.full_name} is replaceable", file, line,
                                      "call the function by its class name")
            if part in found.protected_names:
                raise ModelError(f"'{ref.dotted}': {part} is a protected element of "
                                 f"{found.full_name} (MLS 4.1 Access Control)", file, line)
            found = nxt
        if isinstance(found, str) or found.kind != "function":
            raise ModelError(f"'{ref.dotted}': only a function may be named through the "
                             f"component {comp.name} {rule}", file, line)
        return found

    def inherited_class(self, cls):
        """For ``class extends B`` (7.3.1): the class B that the class enclosing ``cls``
        inherits from one of its base classes, or None."""
        parent = cls.parent
        if parent is None:
            return None
        for ext in parent.extends:
            try:
                base = self.lookup(ext.name, parent, ext.line, parent.file, extends_of=parent)
            except ModelError:
                continue
            if not isinstance(base, str):
                found = self.member_class(base, cls.name)
                if found is not None:
                    return found
        return None

    def lookup(self, ref: A.Ref, scope, line=0, file="", extends_of=None, call=False):
        """Resolve a class name seen in ``scope``: returns a ClassDef or a builtin type name.

        The first identifier is looked up in ``scope`` and then in its enclosing classes
        (section 5.3.1), the others inside the class found (5.3.2). ``extends_of``: the
        class whose extends-clause names ``ref``; its own base classes are not searched.
        ``call``: ``ref`` names the function of a call, which may be named through a
        component (5.3.2)."""
        first = ref.parts[0][0]
        if len(ref.parts) == 1 and first in BUILTIN_TYPES:
            return first
        if extends_of is not None and extends_of.class_extends and \
                extends_of.extends and ref is extends_of.extends[0].name:
            found = self.inherited_class(extends_of)
            if found is None:
                raise ModelError(f"class extends {first}: the enclosing class inherits no "
                                 f"class {first} (MLS 7.3.1 The class extends Redeclaration "
                                 "Mechanism)", file, line or ref.line)
            return found
        line = line or ref.line
        c = self.root if ref.global_ else scope
        found, notes, component = None, [], None
        while c is not None:
            if c is extends_of:
                found = c.classes.get(first)
            else:
                found = self.member_class(c, first, _notes=notes)
            if found is not None:
                break
            if component is None and any(comp.name == first for comp in c.components):
                component = c
            if component is None and not ref.global_ and c is not extends_of:
                imp = self.imported(c, first, file)
                if imp is not None:
                    if not isinstance(imp, tuple):
                        found = imp
                        break
                    component = c
            c = None if ref.global_ else c.parent
        if found is None:
            if component is not None and len(ref.parts) > 1 and call:
                via = self.function_via_component(ref, component, file, line)
                if via is not None:
                    return via
                raise UnsupportedName(f"function called through a component "
                                      f"('{ref.dotted}': '{first}' is a component of "
                                      f"{component.full_name})", file, line,
                                      "call the function by its class name")
            if len(ref.parts) == 1 and first in BUILTIN_FUNCTIONS:
                raise UnsupportedName(f"built-in {first}()", file, line)
            where = scope.full_name if scope is not None and scope.full_name else \
                "the loaded files"
            msg = f"unknown class '{ref.dotted}': no class '{first}' in {where}"
            if scope is not None and scope.parent is not None and not ref.global_:
                msg += " or its enclosing classes"
            if notes:
                msg += f" ({'; '.join(dict.fromkeys(notes))})"
            raise ModelError(msg, file, line)
        for part, _ in ref.parts[1:]:
            notes = []
            nxt = self.member_class(found, part, _notes=notes)
            if nxt is None:
                msg = f"unknown class '{ref.dotted}': no class '{part}' in {found.full_name}"
                if notes:
                    msg += f" ({'; '.join(dict.fromkeys(notes))})"
                raise ModelError(msg, file, line)
            found = nxt
        return found
