"""Loading Modelica sources and looking classes up by name.

A package stored as a directory (``Pkg/package.mo`` plus one file or folder
per class) is read whole; a single ``.mo`` file may hold several classes.
"""

from __future__ import annotations

from pathlib import Path

from . import ast as A
from .errors import ModelError, ModelicaSyntaxError
from .parser import parse_file

__all__ = ["Library", "BUILTIN_TYPES"]

BUILTIN_TYPES = {"Real", "Integer", "Boolean", "String"}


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

    def member_class(self, cls, name, _seen=None):
        """A class named ``name`` declared in ``cls`` or inherited by it."""
        if name in cls.classes:
            return cls.classes[name]
        _seen = _seen or set()
        if id(cls) in _seen:
            return None
        _seen.add(id(cls))
        for ext in cls.extends:
            base = self.lookup(ext.name, cls.parent, ext.line, cls.file)
            if base is not None and not isinstance(base, str):
                found = self.member_class(base, name, _seen)
                if found is not None:
                    return found
        return None

    def lookup(self, ref: A.Ref, scope, line=0, file=""):
        """Resolve a class name seen in ``scope``: returns a ClassDef or a builtin type name."""
        first = ref.parts[0][0]
        if len(ref.parts) == 1 and first in BUILTIN_TYPES:
            return first
        c = self.root if ref.global_ else scope
        found = None
        while c is not None:
            found = self.member_class(c, first)
            if found is not None:
                break
            c = c.parent
        if found is None:
            raise ModelError(f"unknown class '{ref.dotted}'", file, line or ref.line)
        for part, _ in ref.parts[1:]:
            nxt = self.member_class(found, part)
            if nxt is None:
                raise ModelError(f"unknown class '{ref.dotted}' (no '{part}' in "
                                 f"{found.full_name})", file, line or ref.line)
            found = nxt
        return found
