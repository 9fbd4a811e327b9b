"""The instance tree built while flattening, and the evaluation context of an expression."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["Instance", "Ctx"]


class Instance:
    def __init__(self, name, cls, parent, path):
        self.name, self.cls, self.parent, self.path = name, cls, parent, path
        self.members: dict = {}          # name -> Instance | FlatVar
        self.is_connector = cls is not None and cls.kind == "connector"
        self.inners: dict = {}           # name -> (object, declaration, scope) of inner elements
        self.record_prefixes: set = set()    # type prefixes a record component passes down


@dataclass
class Ctx:
    """Where an expression is evaluated: instance, lexical class, loop variables."""
    inst: Any
    cls: Any
    env: dict = field(default_factory=dict)

    def with_env(self, **kw):
        env = dict(self.env)
        env.update(kw)
        return Ctx(self.inst, self.cls, env)


