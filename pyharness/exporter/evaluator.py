"""Turning Modelica expressions, equations and statements into sympy and statement IR.

Arrays are numpy object arrays of sympy scalars, so matrix algebra is numpy's.
In equation sections every element is a symbol that later stages can solve
for; in algorithm sections and functions the statements become statement IR
(:mod:`statements`; loops stay loops), with array elements addressed by runtime
offsets where a subscript depends on a loop variable. No C is printed here.

The evaluator is assembled from one class per concern (:mod:`.evaluation`): expressions,
references and subscripts, built-in calls, user functions, equations and when-clauses,
algorithms. They share the evaluator's state (mode, the statements being written, reads
and writes) through ``self``.
"""

from __future__ import annotations

from .errors import ModelError, UnsupportedConstruct
from .evaluation.algorithms import Algorithms
from .evaluation.calls import Calls
from .evaluation.common import (LocalVar, Storage, _assigned_names, _calls, _refs,  # noqa: F401
                                _walk, elementwise, is_arr, shape)
from .evaluation.equations import Equations
from .evaluation.expressions import Expressions
from .evaluation.functions import Functions
from .evaluation.references import References

__all__ = ["Evaluator"]


class Evaluator(Expressions, References, Calls, Functions, Equations, Algorithms):
    """Evaluates expressions, equations and statements of the instance tree into the flat
    model; its parts, one per concern, are the classes of :mod:`.evaluation`."""

    def __init__(self, flattener, quiet=False):
        self.fl = flattener
        self.fm = flattener.fm
        self.lib = flattener.lib
        self.mode = "eq"            # eq | alg | func | when
        self.no_event = False
        self.static_locals = {}     # function locals whose value is known at export
        self.body = None            # statements being written (alg/func/when modes)
        self.reads = None
        self.writes = None
        self.tmp_counter = 0
        self.quiet = quiet          # evaluating sizes/bindings: no side effects
        self.file = ""
        self.cur_func = None
        self.guard = None           # when_eq mode: the firing condition of the branch
        self.guards = []            # conditions of the if-branches being evaluated
        self.loop_depth = 0         # for/while statements around the current statement

    # ================================================================ errors
    def err(self, msg, node, ctx):
        return ModelError(msg, ctx.cls.file if ctx and ctx.cls else self.fm.file,
                          getattr(node, "line", 0))

    def unsupported(self, what, node, ctx, hint=""):
        return UnsupportedConstruct(what, ctx.cls.file if ctx and ctx.cls else self.fm.file,
                                    getattr(node, "line", 0), hint)
