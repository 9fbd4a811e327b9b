"""Values of the flat model before any equation runs: parameters and start values.

Part of the analysis: decides which parameters are tunable (a literal binding), which are
calculated from others at initialization (in dependency order), which are constants of the
FMU (structural: array sizes, subscripts or function specialisations were computed from
them at export, or set by initial equations), and which start values are literals or
expressions. The code generator prints the expressions; the packaging step writes the
table into modelDescription.xml.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from .errors import ModelError, UnsupportedConstruct

__all__ = ["ValueTable", "classify_values"]


@dataclass
class ValueTable:
    values: list                          # start value / default per value reference
    info: dict = field(default_factory=dict)   # vr -> (causality, variability, initial, start)
    computed: list = field(default_factory=list)  # [(vr, sympy expression)] at initialization
    calc_start: set = field(default_factory=set)  # names of variables with computed starts


def literal(ev, src, size=1):
    """Numeric value of an attribute/binding if it is a literal (no symbols), else None.

    A scalar given for an array (``each start = 1``) applies to every element."""
    expr, ctx = src
    val = ev.value(expr, ctx)
    if size > 1 and not isinstance(val, np.ndarray):
        val = np.array([val] * size, dtype=object)
    vals = val.reshape(-1) if isinstance(val, np.ndarray) else [val]
    out = []
    for x in vals:
        x = sp.sympify(x)
        if x in (sp.true, sp.false):
            out.append(1.0 if x == sp.true else 0.0)
        elif x.free_symbols:
            return None, val
        else:
            out.append(float(x))
    return out, val


def _of_constants(fm, val):
    """Whether ``val`` depends on constants only (no parameter, no variable)."""
    arr = val.reshape(-1) if isinstance(val, np.ndarray) else [val]
    for x in arr:
        x = sp.sympify(x)
        if x.atoms(sp.Indexed) or any(s not in fm.sym_info or
                                      fm.sym_info[s][0].variability != "constant"
                                      for s in x.free_symbols):
            return False
    return True


def classify_values(fl, fm, an, ev) -> ValueTable:
    """The value table of flat model ``fm`` analysed as ``an`` (``ev`` evaluates bindings)."""
    table = ValueTable([0.0] * max(fm.n_slots, 1))
    values, pinfo = table.values, table.info
    params = [v for v in fm.vars if v.variability in ("parameter", "constant")]
    freed = set(an.freed)
    pending = []
    for v in params:
        src = v.binding or v.attrs.get("start")
        if src is None:
            lit, val = [0.0] * v.size, None
        else:
            lit, val = literal(ev, src, v.size)
        if any(x in freed for x in v.symbols.reshape(-1)):
            for k, x in enumerate(lit or []):
                values[v.vr + k] = x     # the initial equations' start guess
            for k in range(v.size):
                pinfo[v.vr + k] = ("calculatedParameter", "fixed", "calculated", None)
            continue
        if v.name in fm.structural_params:
            # array sizes, subscripts or function specialisations were computed from its
            # value at export: a constant of the FMU, not settable
            for k, x in enumerate(v.symbols.reshape(-1)):
                val = fl.param_value(x, v.file, v.line)
                values[v.vr + k] = val
                pinfo[v.vr + k] = ("local", "constant", "exact", val)
            continue
        if lit is None and v.variability == "constant":
            # a constant bound to an expression of constants (r.x, 2*c) has its value at
            # export: FMI 2.0 wants a start value on every constant
            try:
                lit = [fl.param_value(x, v.file, v.line) for x in v.symbols.reshape(-1)]
            except (ModelError, TypeError, ValueError):
                lit = None
        if lit is not None:
            for k, x in enumerate(lit):
                values[v.vr + k] = x
            caus = "parameter" if v.variability == "parameter" else "local"
            var_ = "fixed" if v.variability == "parameter" else "constant"
            for k in range(v.size):
                pinfo[v.vr + k] = (caus, var_, "exact", lit[k])
        elif v.variability == "constant" and _of_constants(fm, val):
            # a constant bound to other constants: its value at export (FMI 2.0 gives a
            # constant an exact start)
            arr = val.reshape(-1) if isinstance(val, np.ndarray) else [val]
            for k, x in enumerate(arr):
                values[v.vr + k] = fl.param_value(x, v.file, v.line)
                pinfo[v.vr + k] = ("local", "constant", "exact", values[v.vr + k])
        else:
            arr = val.reshape(-1) if isinstance(val, np.ndarray) else [val]
            pending.append((v, [sp.sympify(x) for x in arr]))
            if v.attrs.get("start") is not None and v.binding is not None:
                lit2, _ = literal(ev, v.attrs["start"], v.size)
                if lit2:
                    for k, x in enumerate(lit2):
                        values[v.vr + k] = x
            for k in range(v.size):
                pinfo[v.vr + k] = ("calculatedParameter" if v.variability == "parameter"
                                   else "local", "fixed" if v.variability == "parameter"
                                   else "constant", "calculated", None)
    # calculated parameters in dependency order
    done = {s for v in params for s in v.symbols.reshape(-1)} - \
           {s for v, _ in pending for s in v.symbols.reshape(-1)}
    remaining = list(pending)
    while remaining:
        progress = False
        for item in list(remaining):
            v, exprs = item
            deps = set().union(*[e.free_symbols for e in exprs]) if exprs else set()
            deps = {d for d in deps if d in fm.sym_info}
            if deps <= done:
                table.computed.extend((v.vr + k, e) for k, e in enumerate(exprs))
                done |= set(v.symbols.reshape(-1))
                remaining.remove(item)
                progress = True
        if not progress:
            bad = remaining[0][0]
            called = [d for v, exprs in remaining for e in exprs for d in e.free_symbols
                      if d in fm.sym_info and fm.sym_info[d][0].hidden
                      and fm.sym_info[d][0].name.startswith("_call")]
            if called:
                raise UnsupportedConstruct(f"parameter {bad.name} bound to a call of a function "
                                           "that is not inlined (a C function)", bad.file,
                                           bad.line, "compute it in an equation or an "
                                           "initial equation")
            raise ModelError(f"parameter {bad.name} depends on itself or on a variable that "
                             "is not a parameter", bad.file, bad.line)
    # start values of the other variables
    for v in fm.vars:
        if v.variability in ("parameter", "constant"):
            continue
        src = v.attrs.get("start")
        if src is None:
            continue
        lit, val = literal(ev, src, v.size)
        if lit is not None:
            for k, x in enumerate(lit):
                values[v.vr + k] = x
        else:
            arr = val.reshape(-1) if isinstance(val, np.ndarray) else [val]
            table.computed.extend((v.vr + k, sp.sympify(e)) for k, e in enumerate(arr))
            table.calc_start.add(v.name)
    return table
