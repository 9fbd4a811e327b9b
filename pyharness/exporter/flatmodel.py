"""The flat model: the one contract between flattening, analysis and code generation.

Flattening (:mod:`flatten`, :mod:`evaluator`) fills a :class:`FlatModel`: every
scalar variable with its attributes, continuous equations as sympy expressions
over one symbol per scalar element, causal blocks (algorithm sections and
function calls), when-clauses, relations (event indicators), sample clocks and
functions. Statements (algorithm sections, when-statements, function bodies) are
statement IR (:mod:`statements`); the flat model holds no C. Analysis (:mod:`structure`) reads it and decides states, blocks and
the event system; code generation (:mod:`codegen`) prints C from both. Nothing
here imports those stages.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np
import sympy as sp

from .errors import ModelError

__all__ = ["FlatModel", "FlatVar", "Equation", "Block", "Trigger", "WhenBranch", "WhenClause",
           "Assertion", "Relation", "FunctionDef", "TIME", "INITIAL", "R_BASE", "PRE_BASE",
           "BOOLEAN_EQUATION"]

TIME = sp.Symbol("time", real=True)
INITIAL = sp.Symbol("INITIAL")            # C: m->initializing
R_BASE = sp.IndexedBase("r")
PRE_BASE = sp.IndexedBase("pre")



# ================================================================== data
@dataclass(eq=False)
class FlatVar:
    name: str
    type: str                    # Real, Integer, Boolean
    dims: tuple
    variability: str             # constant, parameter, discrete, continuous
    causality: str               # input, output, local
    flow: bool = False
    attrs: dict = field(default_factory=dict)       # name -> (expr AST, ctx)
    binding: Any = None                             # (expr AST, ctx)
    enum: Any = None             # the enumeration type (ClassDef) of a variable coded as Integer
    description: str = ""
    file: str = ""
    line: int = 0
    vr: int = -1                 # value reference of the first element
    protected: bool = False
    top_level: bool = False
    symbols: Any = None          # numpy object array of sympy Symbols (one per element)
    hidden: bool = False         # internal helper variable, not in modelDescription

    @property
    def size(self):
        return int(np.prod(self.dims)) if self.dims else 1

    def element_names(self):
        if not self.dims:
            return [self.name]
        return [f"{self.name}[{','.join(str(i + 1) for i in idx)}]"
                for idx in itertools.product(*(range(d) for d in self.dims))]


BOOLEAN_EQUATION = sp.Function("BooleanEquation")


@dataclass(eq=False)
class Equation:
    lhs: Any
    rhs: Any
    file: str
    line: int
    explicit: Any = None          # symbol if the equation reads ``symbol = rhs``
    label: str = ""
    boolean: bool = False         # an equation between Boolean values (no residual form)

    @property
    def residual(self):
        """``lhs - rhs``; for Boolean equations an opaque ``BooleanEquation(lhs, rhs)`` that
        carries the incidence but can only be solved as ``symbol = rhs``."""
        if self.boolean:
            return BOOLEAN_EQUATION(self.lhs, self.rhs)
        try:
            return self.lhs - self.rhs
        except TypeError:          # a Boolean expression on one side
            return BOOLEAN_EQUATION(self.lhs, self.rhs)


@dataclass(eq=False)
class Block:
    """A causal piece of code: reads some symbols, writes others."""
    kind: str                     # 'algorithm', 'call' or 'when' (an algorithm of when-statements)
    reads: set
    writes: list                  # symbols written (unknowns it solves for)
    body: list = field(default_factory=list)   # statements (algorithm): statement IR
    call: Any = None              # (function, [arg arrays], [out arrays]) for 'call'
    file: str = ""
    line: int = 0
    guard: Any = None             # 'call' inside a when-equation: runs only when this is true
    whens: list = field(default_factory=list)  # 'when': its WhenClauses, in source order


@dataclass(eq=False)
class Trigger:
    """One condition of a when-clause (an element of a vector condition)."""
    kind: str                     # 'sample', 'bool' or 'initial'
    sample: Optional[int] = None  # clock index ('sample')
    cond: Any = None              # sympy Boolean ('bool')
    flag: Any = None              # FlatVar holding the condition's value ('bool'), or the
                                  # clock's tick ('sample': true in the first event iteration)


@dataclass(eq=False)
class WhenBranch:
    """The ``when`` or one ``elsewhen`` part of a when-clause."""
    triggers: list                # [Trigger]: fires when any of them fires
    assigns: list = field(default_factory=list)     # [(symbol, expr)] (equations)
    reinits: list = field(default_factory=list)     # [(symbol, expr)]
    asserts: list = field(default_factory=list)     # [Assertion]
    body: list = field(default_factory=list)        # statements (when-statement): IR
    terminate: bool = False
    line: int = 0


@dataclass(eq=False)
class WhenClause:
    """A when-equation or a when-statement with its elsewhen branches (section 8.3.5).

    Its equations are active at the instants its branches fire; the analysis sorts them with
    the rest of the model into the event system. A variable it assigns keeps its value
    (``v = pre(v)``) at every other instant."""
    kind: str                     # 'equation' or 'statement'
    branches: list                # [WhenBranch]
    writes: set = field(default_factory=set)
    reads: set = field(default_factory=set)   # model symbols its C code reads (statements)
    file: str = ""
    line: int = 0

    @property
    def triggers(self):
        return [t for b in self.branches for t in b.triggers]

    @property
    def active_at_initialization(self):
        return any(t.kind == "initial" for t in self.triggers)


@dataclass(eq=False)
class Assertion:
    """``assert(condition, message, level)`` (section 8.3.7)."""
    cond: Any
    message: str
    level: str                    # 'error' or 'warning'
    file: str = ""
    line: int = 0
    initial: bool = False         # from an initial equation: checked at initialization only


@dataclass
class Relation:
    op: str
    lhs: Any
    rhs: Any
    time_event: bool = False


@dataclass
class FunctionDef:
    cls: Any
    name: str
    c_name: str
    inputs: list                  # [(name, dims)]
    outputs: list
    locals: list                  # [(name, dims)]: zero when the function starts
    body: list = field(default_factory=list)    # statement IR: bindings, then the algorithm
    inline_expr: Any = None       # a one-assignment function: the expression, inlined


class FlatModel:
    def __init__(self, name):
        self.name = name
        self.vars: list[FlatVar] = []
        self.var_by_name: dict[str, FlatVar] = {}
        self.sym_info: dict = {}            # symbol -> (FlatVar, flat element index)
        self.equations: list[Equation] = []
        self.initial_equations: list[Equation] = []
        self.blocks: list[Block] = []
        self.whens: list[WhenClause] = []
        self.event_blocks: list[Block] = []     # blocks active only at events (when-clauses)
        self.when_writer: dict = {}             # symbol -> the WhenClause assigning it
        self.n_triggers = 0
        self.asserts: list[Assertion] = []
        self.relations: list[Relation] = []
        self._rel_index: dict = {}
        self.samples: list = []             # [(start expr, interval expr)]
        self.functions: dict[str, FunctionDef] = {}
        self.external_includes: list = []   # C code of external functions' Include (12.9)
        self.runtime_values: dict = {}      # symbol -> statements.LazyValue / CheckedIndex
        self.der_syms: dict = {}            # symbol -> der symbol
        self.der_of: dict = {}              # der symbol -> symbol
        self.pre_syms: dict = {}            # symbol -> pre symbol
        self.pre_of: dict = {}              # pre symbol -> symbol
        self.experiment: dict = {}
        self.description = ""
        self.n_slots = 0
        self.file = ""
        self.structural_params: set = set()
        # parameters whose binding reads a parameter with fixed = false: their binding is
        # an equation of the initial system (section 8.6), not a value before it
        self.init_bound: set = set()

    # ------------------------------------------------------------ variables
    def add_var(self, v: FlatVar):
        if v.name in self.var_by_name:
            raise ModelError(f"duplicate variable {v.name}", v.file, v.line)
        v.vr = self.n_slots
        self.n_slots += v.size
        real = v.type == "Real"
        syms = [sp.Symbol(n, real=True) if real else sp.Symbol(n) for n in v.element_names()]
        v.symbols = np.empty(v.dims or (), dtype=object)
        flat = v.symbols.reshape(-1) if v.dims else None
        for k, s in enumerate(syms):
            if v.dims:
                flat[k] = s
            else:
                v.symbols = np.array(s, dtype=object)
            self.sym_info[s] = (v, k)
        self.vars.append(v)
        self.var_by_name[v.name] = v
        return v

    def vr_of(self, sym):
        v, k = self.sym_info[sym]
        return v.vr + k

    def order_key(self, sym):
        """Declaration order of a symbol (its value reference; symbols outside the model, such
        as pre() and relation symbols, after them by name): the key of every iteration over a
        set of symbols, so that the generated code does not depend on Python's hash seed."""
        info = self.sym_info.get(sym)
        if info is not None:
            return (0, info[0].vr + info[1], "")
        return (1, 0, str(sym))

    def ordered(self, syms):
        """``syms`` (a set) as a list in declaration order (:meth:`order_key`)."""
        return sorted(syms, key=self.order_key)

    def der(self, sym):
        """The symbol of der(sym), created on first use."""
        if sym in self.der_syms:
            return self.der_syms[sym]
        v0, _ = self.sym_info[sym]
        unit = v0.attrs.get("unit")
        mo = re.fullmatch(r"der\((.*?)(?:,(\d+))?\)", sym.name)
        dname = (f"der({mo.group(1)},{int(mo.group(2) or 1) + 1})" if mo
                 else f"der({sym.name})")
        dv = FlatVar(dname, "Real", (), "continuous", "local", hidden=True,
                     file=v0.file, line=v0.line,
                     description=f"time derivative of {sym.name}")
        dv.der_unit = unit
        self.add_var(dv)
        d = dv.symbols.item()
        self.der_syms[sym] = d
        self.der_of[d] = sym
        return d

    def pre(self, sym):
        if sym not in self.pre_syms:
            v = self.sym_info[sym][0] if sym in self.sym_info else None
            real = v is None or v.type == "Real"
            self.pre_syms[sym] = (sp.Symbol(f"pre({sym.name})", real=True) if real
                                  else sp.Symbol(f"pre({sym.name})"))
            self.pre_of[self.pre_syms[sym]] = sym
        return self.pre_syms[sym]

    # ------------------------------------------------------------ when-clauses
    def trigger_fires(self, t):
        """True in the event iteration where trigger ``t`` fires (section 8.5): a sample
        tick, initial(), or a Boolean condition that becomes true (c and not pre(c))."""
        if t.kind == "initial":
            return INITIAL
        f = t.flag.symbols.item()
        if t.kind == "sample":
            return f
        return sp.And(f, sp.Not(self.pre(f)))

    def branch_fires(self, wc, k):
        """Branch ``k`` of when-clause ``wc`` is active: one of its triggers fires and no
        earlier branch is active (elsewhen priority)."""
        own = sp.Or(*[self.trigger_fires(t) for t in wc.branches[k].triggers])
        earlier = [self.branch_fires(wc, j) for j in range(k)]
        return sp.And(own, *[sp.Not(x) for x in earlier]) if earlier else own

    def relation(self, op, lhs, rhs):
        key = (op, lhs, rhs)
        if key not in self._rel_index:
            time_event = ((lhs == TIME and not (rhs.free_symbols & self._moving_syms()))
                          or (rhs == TIME and not (lhs.free_symbols & self._moving_syms())))
            self._rel_index[key] = len(self.relations)
            self.relations.append(Relation(op, lhs, rhs, time_event))
        return sp.Symbol(f"REL{self._rel_index[key]}")

    def _moving_syms(self):
        # anything that is not a parameter or constant can move in time
        return {s for s, (v, _) in self.sym_info.items()
                if v.variability not in ("parameter", "constant")} | {TIME} | set(self.der_of)


