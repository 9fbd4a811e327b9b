"""The statement IR: algorithm sections, when-statements and function bodies.

Flattening (:mod:`evaluator`) turns Modelica statements into these nodes; expressions
are sympy over the model's symbols (``r``/``pre`` storage), the function's locals
(``sp.Indexed`` on ``L_<name>``), loop variables and the temporaries named here. Code
generation (:mod:`cprint`) is the only place that prints them as C. A failure (an assert
of level error, a function that fails, a subscript out of range) is recorded as what it
is; the printer decides how it propagates: to the caller of a function, or as the
failure of the model evaluation.

Expressions may contain run-time values that are not storage: the symbols of
:class:`LazyValue` (an element of a call's output, the call made where the value is
used) and :class:`CheckedIndex` (a subscript checked against its bounds). The flat model
keeps them in ``FlatModel.runtime_values`` (symbol -> node).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

__all__ = ["Assign", "If", "While", "ForInt", "ForReal", "ForValues", "Scope", "Break",
           "Return", "Terminate", "Reinit", "Assert", "Call", "LazyCall", "LazyDeclare",
           "LazyValue", "CheckedIndex", "ExternalCall", "walk"]


# ------------------------------------------------------------------ statements
@dataclass(eq=False)
class Assign:
    """``targets := values`` elementwise. With more than one element the values are all
    computed (into the temporary ``tmp``) before any target is written: the right side may
    read the target (``x := A*x``, section 11.2.1)."""
    targets: list                  # sympy symbols or sp.Indexed storage elements
    values: list                   # sympy expressions, one per target
    tmp: Optional[str] = None      # name of the temporary (several elements)


@dataclass(eq=False)
class If:
    """``if c1 then ... elseif c2 then ... else ... end if``."""
    branches: list                 # [(condition, [statement])]
    else_: Optional[list] = None


@dataclass(eq=False)
class While:
    cond: Any
    body: list


@dataclass(eq=False)
class ForInt:
    """``for var in start:step:stop`` over Integers; start and stop evaluated once."""
    var: Any                       # sympy integer Symbol
    start: Any
    stop: Any
    step: int
    tag: int                       # makes the names of the loop's bounds unique
    body: list


@dataclass(eq=False)
class ForReal:
    """``for var in start:step:stop`` over Reals: var = start + k*step, k = 0..count,
    count = floor((stop - start)/step) (known at export when ``count`` is not None)."""
    var: Any
    start: Any
    stop: Any
    step: float
    count: Optional[int]
    tag: int
    body: list


@dataclass(eq=False)
class ForValues:
    """A loop over the elements of a vector known at export (a table of them)."""
    var: Any
    values: list                   # sympy numbers
    integer: bool
    tag: int
    body: list


@dataclass(eq=False)
class Scope:
    """A body run once, in a scope of its own (one value of a loop over Booleans)."""
    body: list


@dataclass(eq=False)
class Break:
    pass


@dataclass(eq=False)
class Return:
    """``return`` of a function: its outputs keep their current values."""


@dataclass(eq=False)
class Terminate:
    """``terminate(...)`` in a when-statement: the simulation ends after this event."""


@dataclass(eq=False)
class Reinit:
    """``reinit(x, v)`` in a when-statement."""
    target: Any
    value: Any


@dataclass(eq=False)
class Assert:
    """``assert(cond, message, level)`` (section 8.3.7) as a statement."""
    cond: Any
    message: str
    level: str                     # 'error' or 'warning'
    file: str = ""
    line: int = 0


@dataclass(eq=False)
class Call:
    """A call of a compiled function, made before the statement that uses its outputs:
    the inputs are copied into temporaries, the outputs land in temporaries that the
    statement reads as ``sp.Indexed(<name>, k)``. With a guard the call is made only when
    the guard is true (a branch of an if-statement being taken)."""
    function: Any                  # FunctionDef
    inputs: list                   # [(temporary name, [value per element])]
    outputs: list                  # [(temporary name, number of elements)]
    guard: Any = None


@dataclass(eq=False)
class LazyCall:
    """A call evaluated where its value is used: in an untaken branch of an if-expression
    it is not made (which recursion needs) and in a while-condition it is made at every
    test. ``single``: one scalar output used in an expression, the call is self-contained;
    otherwise it runs at most once per evaluation of the statement, its outputs shared
    through temporaries declared before the statement (:class:`LazyDeclare`)."""
    function: Any
    inputs: list                   # [(temporary name, [value per element])]
    outputs: list                  # [(temporary name, number of elements)]
    single: bool
    done: str                      # name of the flag "already called" (not single)


@dataclass(eq=False)
class LazyDeclare:
    """The shared temporaries of a :class:`LazyCall` that is not single."""
    call: LazyCall


@dataclass(eq=False)
class ExternalCall:
    """The body of an external "C" function (12.9): the call of the C function with the
    argument types of 12.9.1.1 (Real as double, Integer and Boolean as int), scalars."""
    c_name: str
    args: list                     # [(name, Modelica type, is an output)]
    result: Optional[str] = None   # the output receiving the C function's value


# --------------------------------------------------------------- run-time values
@dataclass(eq=False)
class LazyValue:
    """Element ``element`` of output ``output`` of a lazy call."""
    call: LazyCall
    output: int
    element: int


@dataclass(eq=False)
class CheckedIndex:
    """A run-time subscript (1-based) of a dimension of size ``n``: fails with
    ``message`` when the value is outside 1..n (10.5)."""
    value: Any
    n: int
    message: str
    tag: int


def walk(body):
    """Every statement in ``body``, nested ones included."""
    for st in body:
        yield st
        if isinstance(st, If):
            for _, b in st.branches:
                yield from walk(b)
            if st.else_:
                yield from walk(st.else_)
        elif isinstance(st, (While, ForInt, ForReal, ForValues, Scope)):
            yield from walk(st.body)
