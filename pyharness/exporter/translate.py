"""One model from the loaded library to its C code: flatten → analyse → generate.

The stages meet only through the flat model (:mod:`flatmodel`, with its statement IR,
:mod:`statements`) and the analysis (:class:`structure.Analysis`):

* flatten (:mod:`flatten`, :mod:`semantics`, :mod:`evaluator`): instances, modifiers,
  connections, the static checks, expressions → the :class:`FlatModel`;
* analyse (:func:`analyse_model`): the structural analysis (:mod:`structure`: aliases,
  index reduction, matching, the sorted continuous, event and initial systems) and the
  classification of parameters and start values (:mod:`values`);
* generate (:mod:`codegen`, :mod:`cprint`): the C of ``runtime/model_interface.h``, the only
  place where C is printed.

Packaging (:mod:`fmu`) takes the result to a validated FMU.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from .codegen import generate_c
from .evaluator import Evaluator
from .flatmodel import FlatModel
from .flatten import Flattener
from .structure import Analysis, analyse
from .values import classify_values

__all__ = ["Translation", "translate", "flatten", "analyse_model"]


@dataclass
class Translation:
    fm: FlatModel
    an: Analysis
    identifier: str
    guid: str
    c_text: str


def flatten(lib, model):
    """The flattener and the flat model of class ``model``."""
    fl = Flattener(lib, model)
    return fl, fl.run()


def analyse_model(fl, fm) -> Analysis:
    """Structure and values: the :class:`Analysis` of ``fm``, its ``values`` (a
    :class:`values.ValueTable`: start values, parameter kinds, computed starts) set."""
    start_ev = Evaluator(fl)

    def start_of(sym):
        v, k = fm.sym_info[sym]
        val = start_ev.value(*v.attrs["start"])
        arr = val.reshape(-1) if isinstance(val, np.ndarray) else [val] * v.size
        return sp.sympify(arr[k])

    _bind_parameters_of_initialization(fm, start_ev)
    an = analyse(fm, start_of)
    an.values = classify_values(fl, fm, an, Evaluator(fl))
    return an


def _bind_parameters_of_initialization(fm, ev):
    """Parameters computed during initialization (section 8.6): a parameter whose binding
    reads a parameter with ``fixed = false`` (directly or through other bindings) gets its
    binding as an equation of the initial system, which then solves it after (or with)
    the initial equations that determine what it reads."""
    from .errors import UnsupportedConstruct
    from .flatmodel import Equation
    from .structure import _fixed_attr
    determined = {s for v in fm.vars if v.variability == "parameter"
                  and _fixed_attr(v) is False for s in v.symbols.reshape(-1)}
    if not determined:
        return
    changed = True
    while changed:
        changed = False
        for v in fm.vars:
            if (v.variability != "parameter" or v.binding is None or v.name in fm.init_bound
                    or _fixed_attr(v) is False):
                continue
            val = ev.value(*v.binding)
            if isinstance(val, np.ndarray):
                exprs = [sp.sympify(x) for x in val.reshape(-1)]
            else:
                exprs = [sp.sympify(val)] * v.size
            if not any(e.free_symbols & determined for e in exprs):
                continue
            if v.name in fm.structural_params:
                raise UnsupportedConstruct(
                    f"parameter {v.name} sets an array size or a structural choice but reads "
                    "a parameter computed during initialization (fixed = false)", v.file,
                    v.line, "bind it to parameters with fixed = true")
            for s, e in zip(v.symbols.reshape(-1), exprs):
                fm.initial_equations.append(Equation(s, e, v.file, v.line, explicit=s,
                                                     label=f"binding of {v.name}"))
            fm.init_bound.add(v.name)
            determined |= set(v.symbols.reshape(-1))
            changed = True


def translate(lib, model: str, identifier: str) -> Translation:
    """Flatten, analyse and generate the C of ``model`` (a class of ``lib``)."""
    fl, fm = flatten(lib, model)
    an = analyse_model(fl, fm)
    guid, c_text = generate_c(fm, an, identifier)
    return Translation(fm, an, identifier, guid, c_text)
