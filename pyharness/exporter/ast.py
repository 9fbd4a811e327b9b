"""Abstract syntax tree of the Modelica subset read by the exporter.

Nodes are small dataclasses; every node keeps the line it came from so that
later stages can report errors against the source.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

__all__ = [
    "Node", "Num", "Str", "Bool", "Name", "Ref", "BinOp", "UnOp", "Call", "IfExpr",
    "ArrayCons", "MatrixCons", "Range", "End", "Colon", "Tuple", "ArrayComp", "Subscripted",
    "Modification", "ElementMod", "ClassDef", "Component", "Extends",
    "EqSimple", "EqConnect", "EqFor", "EqIf", "EqWhen", "EqCall",
    "Assign", "CallStmt", "ForStmt", "IfStmt", "WhileStmt", "WhenStmt",
    "Break", "Return", "StoredDefinition",
]


@dataclass
class Node:
    line: int = field(default=0, kw_only=True)


# ---------------------------------------------------------------- expressions
@dataclass
class Num(Node):
    value: float
    is_int: bool = False


@dataclass
class Str(Node):
    value: str


@dataclass
class Bool(Node):
    value: bool


@dataclass
class Ref(Node):
    """Component reference ``a.b[1].c``: parts are (identifier, subscripts)."""
    parts: list
    global_: bool = False

    @property
    def dotted(self) -> str:
        return ".".join(p[0] for p in self.parts)

    @property
    def simple(self) -> bool:
        return all(not subs for _, subs in self.parts)


Name = Ref


@dataclass
class BinOp(Node):
    op: str
    left: Any
    right: Any


@dataclass
class UnOp(Node):
    op: str
    operand: Any


@dataclass
class Call(Node):
    func: Ref
    args: list
    kwargs: dict = field(default_factory=dict)


@dataclass
class IfExpr(Node):
    branches: list  # [(cond, value)]
    else_: Any


@dataclass
class ArrayCons(Node):
    elements: list


@dataclass
class ArrayComp(Node):
    """``{expr for i in range}``."""
    expr: Any
    iterators: list  # [(name, range_expr)]


@dataclass
class MatrixCons(Node):
    rows: list  # list of lists


@dataclass
class Range(Node):
    start: Any
    step: Any
    stop: Any


@dataclass
class End(Node):
    pass


@dataclass
class Colon(Node):
    pass


@dataclass
class Tuple(Node):
    """Output list ``(a, b)`` on the left of a multi-output call."""
    elements: list


@dataclass
class Subscripted(Node):
    """``(expr)[subscripts]``: a subscript on a parenthesised expression."""
    expr: Any
    subs: list


# ----------------------------------------------------------- modifications
@dataclass
class ElementMod(Node):
    name: list          # dotted path, list of identifiers
    mod: Optional["Modification"]
    each: bool = False
    final: bool = False
    description: str = ""
    # 'redeclare' / 'replaceable' in a modification (7.3): the new declaration, a Component
    # or a short ClassDef (with its own 'replaceable' and constraining clause)
    redeclare: Any = None


@dataclass
class Modification(Node):
    args: list = field(default_factory=list)   # [ElementMod]
    value: Any = None                            # binding expression


# ----------------------------------------------------------------- elements
@dataclass
class Component(Node):
    type_name: Ref
    name: str
    dims: list
    mod: Optional[Modification]
    prefixes: set
    description: str = ""
    annotation: Optional[Modification] = None
    type_dims: list = field(default_factory=list)
    condition: Any = None       # ``Real x if b``: the condition expression (section 4.4.5)
    # chapter 7.3: 'replaceable', 'redeclare' and the constraining clause (type Ref, Modification)
    replaceable: bool = False
    redeclare: bool = False
    constraint: Optional[tuple] = None


@dataclass
class Extends(Node):
    name: Ref
    mod: Optional[Modification]
    protected: bool = False     # under a 'protected' heading: inherited elements are protected


@dataclass
class Import(Node):
    """``import A.B.C;`` (name "C"), ``import D = A.B.C;`` (name "D"), ``import A.B.*;``
    (unqualified: name None); ``path`` is the fully qualified name, as parts."""
    name: Optional[str]
    path: list
    unqualified: bool = False
    protected: bool = False


@dataclass
class ClassDef(Node):
    name: str
    kind: str                                    # model, block, connector, ...
    prefixes: set = field(default_factory=set)
    description: str = ""
    extends: list = field(default_factory=list)
    components: list = field(default_factory=list)
    classes: dict = field(default_factory=dict)
    equations: list = field(default_factory=list)
    initial_equations: list = field(default_factory=list)
    algorithms: list = field(default_factory=list)          # list of statement lists
    initial_algorithms: list = field(default_factory=list)
    annotation: Optional[Modification] = None
    # short class definition ``type T = Real(unit="m")``
    short_base: Optional[Ref] = None
    short_prefixes: set = field(default_factory=set)
    short_dims: list = field(default_factory=list)
    short_mod: Optional[Modification] = None
    # ``type E = enumeration(a, b)``: [(literal, description)] in order (section 4.9.5)
    enum_literals: Optional[list] = None
    imports: list = field(default_factory=list)             # Import clauses (section 13.2)
    external: bool = False
    # external "C" y = f(x) annotation(...) (12.9): (language, output Ref or None, C name or
    # None, [argument expressions], annotation Modification or None, line)
    external_call: Optional[tuple] = None
    file: str = ""
    parent: Optional["ClassDef"] = field(default=None, repr=False, compare=False)
    protected_names: set = field(default_factory=set)
    # chapter 7.3: 'replaceable', 'redeclare', the constraining clause (type Ref, Modification)
    # and 'class extends' (7.3.1: the class extends the inherited class of its name)
    replaceable: bool = False
    redeclare: bool = False
    constraint: Optional[tuple] = None
    class_extends: bool = False
    # the class a redeclared copy was made from (flatten.py), else None
    origin: Optional["ClassDef"] = field(default=None, repr=False, compare=False)

    @property
    def full_name(self) -> str:
        names, c = [], self
        while c is not None and c.kind != "<file>":
            names.append(c.name)
            c = c.parent
        return ".".join(reversed(names))


# ---------------------------------------------------------------- equations
@dataclass
class EqSimple(Node):
    lhs: Any
    rhs: Any


@dataclass
class EqConnect(Node):
    a: Ref
    b: Ref


@dataclass
class EqFor(Node):
    iterators: list   # [(name, range_expr)]
    body: list


@dataclass
class EqIf(Node):
    branches: list    # [(cond, [equations])]
    else_: list


@dataclass
class EqWhen(Node):
    branches: list    # [(cond, [equations])]


@dataclass
class EqCall(Node):
    call: Call


# --------------------------------------------------------------- statements
@dataclass
class Assign(Node):
    target: Any       # Ref or Tuple
    value: Any


@dataclass
class CallStmt(Node):
    call: Call


@dataclass
class ForStmt(Node):
    iterators: list
    body: list


@dataclass
class IfStmt(Node):
    branches: list
    else_: list


@dataclass
class WhileStmt(Node):
    cond: Any
    body: list


@dataclass
class WhenStmt(Node):
    branches: list


@dataclass
class Break(Node):
    pass


@dataclass
class Return(Node):
    pass


@dataclass
class StoredDefinition(Node):
    within: Optional[str]
    classes: list
    file: str = ""
