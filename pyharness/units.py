"""Units of the FMUs' variables in SI base units (for SSP's ``ssc:Unit``/``ssc:BaseUnit``).

A unit string follows the Modelica convention (Modelica Language Specification,
section 19.1, "unit expressions"): factors joined by ``.``, one ``/`` dividing by
the factor (or parenthesised product) after it, integer exponents written after
the symbol (``m2``, ``s-1``), ``1`` for dimensionless. :func:`base_unit` turns one
into the exponents of kg, m, s, A, K, mol, cd and rad and a factor, which is what
FMI 2.0 (``<BaseUnit>``) and SSP 1.0 (``ssc:BaseUnit``) carry.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .errors import UnitError

__all__ = ["BASE", "BaseUnit", "UnitError", "base_unit", "display_conversion", "PREFIXES"]

BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
"""The exponents of a base unit, in the order of FMI 2.0 and SSP 1.0."""


@dataclass(frozen=True)
class BaseUnit:
    """``factor * kg^kg * m^m * ... * rad^rad`` (+ ``offset`` for affine units)."""

    kg: int = 0
    m: int = 0
    s: int = 0
    A: int = 0
    K: int = 0
    mol: int = 0
    cd: int = 0
    rad: int = 0
    factor: float = 1.0
    offset: float = 0.0

    def exponents(self):
        """Dict of the non-zero exponents."""
        return {k: getattr(self, k) for k in BASE if getattr(self, k)}


def _u(factor=1.0, **exp):
    return (factor, exp)


# symbol -> (factor, exponents); the SI base and derived units and a few common others
_SYMBOLS = {
    "1": _u(),
    "kg": _u(kg=1), "g": _u(1e-3, kg=1),
    "m": _u(m=1),
    "s": _u(s=1), "min": _u(60.0, s=1), "h": _u(3600.0, s=1),
    "A": _u(A=1),
    "K": _u(K=1), "mol": _u(mol=1), "cd": _u(cd=1),
    "rad": _u(rad=1), "deg": _u(math.pi / 180, rad=1), "rev": _u(2 * math.pi, rad=1),
    "rpm": _u(2 * math.pi / 60, rad=1, s=-1),
    "Hz": _u(s=-1),
    "N": _u(kg=1, m=1, s=-2),
    "Pa": _u(kg=1, m=-1, s=-2),
    "J": _u(kg=1, m=2, s=-2),
    "W": _u(kg=1, m=2, s=-3),
    "C": _u(s=1, A=1),
    "V": _u(kg=1, m=2, s=-3, A=-1),
    "F": _u(kg=-1, m=-2, s=4, A=2),
    "Ohm": _u(kg=1, m=2, s=-3, A=-2),
    "S": _u(kg=-1, m=-2, s=3, A=2),
    "Wb": _u(kg=1, m=2, s=-2, A=-1),
    "T": _u(kg=1, s=-2, A=-1),
    "H": _u(kg=1, m=2, s=-2, A=-2),
}

PREFIXES = {"T": 1e12, "G": 1e9, "M": 1e6, "k": 1e3, "h": 1e2, "d": 1e-1, "c": 1e-2,
            "m": 1e-3, "u": 1e-6, "n": 1e-9, "p": 1e-12}
"""SI prefixes of a symbol (Modelica 19.1: ``mm``, ``kN``, ``us``); a symbol of the table
above is read as itself first (``min``, ``mol``, ``cd``, ``h``), and ``kg`` takes none."""

_PREFIXABLE = frozenset(_SYMBOLS) - {"1", "kg", "min", "h", "deg", "rev", "rpm"}


def _symbol(tok, unit):
    if tok in _SYMBOLS:
        return _SYMBOLS[tok]
    if len(tok) > 1 and tok[0] in PREFIXES and tok[1:] in _PREFIXABLE:
        f, e = _SYMBOLS[tok[1:]]
        return PREFIXES[tok[0]] * f, e
    raise UnitError(f"unit '{unit}': unknown symbol '{tok}'")


_TOKEN = re.compile(r"\s*(\(|\)|\.|/|[A-Za-z]+|1)(-?\d+)?")


def _parse(text, pos, unit):
    """Product of factors from pos; returns (factor, exponents, pos)."""
    factor, exp = 1.0, {}
    sign = 1
    expect_factor = True
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise UnitError(f"unit '{unit}': cannot read '{text[pos:]}'")
        tok, power = m.group(1), m.group(2)
        if tok == ")":
            break
        pos = m.end()
        if tok in "./":
            if expect_factor:
                raise UnitError(f"unit '{unit}': '{tok}' without a factor before it")
            sign, expect_factor = (-1 if tok == "/" else 1), True
            continue
        if not expect_factor:
            raise UnitError(f"unit '{unit}': '{tok}' follows a factor without '.' or '/'")
        if tok == "(":
            f, e, pos = _parse(text, pos, unit)
            m2 = re.compile(r"\)(-?\d+)?").match(text, pos)
            if not m2:
                raise UnitError(f"unit '{unit}': unbalanced '('")
            pos = m2.end()
            power = m2.group(1)
        else:
            f, e = _symbol(tok, unit)
        p = sign * (int(power) if power else 1)
        factor *= f ** p
        for k, v in e.items():
            exp[k] = exp.get(k, 0) + v * p
        sign = 1
        expect_factor = False
    if expect_factor:
        raise UnitError(f"unit '{unit}': ends without a factor")
    return factor, exp, pos


def base_unit(unit: str) -> BaseUnit:
    """The SI base-unit form of a Modelica unit string.

    Parameters
    ----------
    unit : str
        E.g. ``"N.m.s/rad"``, ``"kg.m2"``, ``"V/(rad/s)"``, ``"1"``.

    Returns
    -------
    BaseUnit

    Raises
    ------
    UnitError
        A symbol outside the table or a malformed string.

    Examples
    --------
    >>> base_unit("N.m").exponents()
    {'kg': 1, 'm': 2, 's': -2}
    """
    text = unit.strip()
    if text == "degC":
        return BaseUnit(K=1, offset=273.15)
    if not text:
        raise UnitError("empty unit")
    factor, exp, pos = _parse(text, 0, unit)
    if pos != len(text):
        raise UnitError(f"unit '{unit}': unbalanced ')'")
    return BaseUnit(factor=factor, **{k: v for k, v in exp.items() if v})


def display_conversion(unit: str, display_unit: str):
    """``factor`` and ``offset`` of a display unit: ``display = factor * value + offset``
    for a value in ``unit`` (FMI 2.0, section 2.2.2, ``<DisplayUnit>``).

    Parameters
    ----------
    unit, display_unit : str
        E.g. ``"rad"`` and ``"deg"``, ``"rad/s"`` and ``"rpm"``, ``"m"`` and ``"mm"``.

    Returns
    -------
    (float, float)

    Raises
    ------
    UnitError
        Either unit cannot be read, or they are of different dimensions.

    Examples
    --------
    >>> display_conversion("s", "ms")
    (1000.0, 0.0)
    """
    u, d = base_unit(unit), base_unit(display_unit)
    if u.exponents() != d.exponents():
        raise UnitError(f"display unit '{display_unit}' is not a unit of the dimension of "
                        f"'{unit}'")
    return u.factor / d.factor, (u.offset - d.offset) / d.factor
