"""The flat model: the one contract between flattening, analysis and code generation.

Flattening (:mod:`flatten`, :mod:`evaluator`) fills a :class:`FlatModel`: every
scalar variable with its attributes, continuous equations as sympy expressions
over one symbol per scalar element, causal blocks (algorithm sections and
function calls), when-clauses, relations (event indicators), sample clocks and
functions. Analysis (:mod:`structure`) reads it and decides states, blocks and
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

__all__ = ["FlatModel", "FlatVar", "Equation", "Block", "WhenClause", "Relation",
           "FunctionDef", "TIME", "INITIAL", "R_BASE", "PRE_BASE"]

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


@dataclass(eq=False)
class Equation:
    lhs: Any
    rhs: Any
    file: str
    line: int
    explicit: Any = None          # symbol if the equation reads ``symbol = rhs``
    label: str = ""

    @property
    def residual(self):
        return self.lhs - self.rhs


@dataclass(eq=False)
class Block:
    """A causal piece of code: reads some symbols, writes others."""
    kind: str                     # 'algorithm' or 'call'
    reads: set
    writes: list                  # symbols written (unknowns it solves for)
    code: list = field(default_factory=list)   # C lines (algorithm)
    call: Any = None              # (function, [arg arrays], [out arrays]) for 'call'
    file: str = ""
    line: int = 0


@dataclass(eq=False)
class WhenClause:
    cond_kind: str                # 'sample', 'bool', 'initial'
    sample: Optional[int]         # clock index
    cond: Any                     # sympy Boolean (for 'bool')
    assigns: list                 # [(symbol, expr)]
    reinits: list                 # [(symbol, expr)]
    code: list                    # C lines (when-statements of algorithms)
    writes: set
    terminate: bool = False
    flag: Any = None              # FlatVar holding the condition's previous value
    reads: set = field(default_factory=set)   # model symbols its C code reads
    file: str = ""
    line: int = 0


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
    locals: list
    code: list = field(default_factory=list)
    inline_expr: Any = None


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
        self.relations: list[Relation] = []
        self._rel_index: dict = {}
        self.samples: list = []             # [(start expr, interval expr)]
        self.functions: dict[str, FunctionDef] = {}
        self.der_syms: dict = {}            # symbol -> der symbol
        self.der_of: dict = {}              # der symbol -> symbol
        self.pre_syms: dict = {}            # symbol -> pre symbol
        self.experiment: dict = {}
        self.description = ""
        self.n_slots = 0
        self.file = ""
        self.structural_params: set = set()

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
            self.pre_syms[sym] = sp.Symbol(f"pre({sym.name})", real=True)
        return self.pre_syms[sym]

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


