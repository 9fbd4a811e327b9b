"""Reading the harness's TOML files (scenarios, parameter sets, sweeps, co-simulation
configurations, tolerances): one reader, one schema check, one kind of error message.

Files are read as data only (:mod:`tomllib`: no ``eval``, no pickle). A file
that is missing, not UTF-8 or not TOML is refused with one line naming the
file (and, for bad bytes, the line they are on), raised as the caller's
error class.

:func:`check_keys` is the schema check every loader runs on each table: the
allowed keys with their TOML types; an unknown key is reported with the
close matches among the allowed ones, a value of the wrong type with the type
expected and the value found. The loaders add their own checks of ranges and
cross-references and raise all problems as one line naming the file.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

from .errors import MissingFileError, ScenarioError, close_matches

__all__ = ["read_toml", "check_keys", "merge_problems", "type_name", "NUMBER", "INTEGER", "ANY"]

NUMBER = "number"
"""Schema type: a finite TOML integer or float (not a boolean)."""
INTEGER = "integer"
"""Schema type: a TOML integer (not a boolean)."""
ANY = "any"
"""Schema type: any value (the loader checks it itself)."""

_TYPE_WORDS = {str: "a string", bool: "a boolean", NUMBER: "a finite number", INTEGER: "an integer",
               list: "an array", dict: "a table"}


def type_name(value):
    """TOML name of a parsed value's type (``'boolean'``, ``'array'``, ...)."""
    return {bool: "boolean", int: "integer", float: "float", str: "string",
            list: "array", dict: "table"}.get(type(value), type(value).__name__)


def _is_type(value, kind):
    if kind == ANY:
        return True
    if kind == NUMBER:
        return (isinstance(value, (int, float)) and not isinstance(value, bool)
                and math.isfinite(value))
    if kind == INTEGER:
        return isinstance(value, int) and not isinstance(value, bool)
    if kind is bool:
        return isinstance(value, bool)
    return isinstance(value, kind)


def check_keys(data, schema, where=""):
    """Check one table's keys and value types against a schema.

    Parameters
    ----------
    data : mapping
        A parsed TOML table.
    schema : mapping of str to type
        Allowed key -> expected kind: ``str``, ``bool``, ``list``, ``dict``,
        :data:`NUMBER`, :data:`INTEGER`, :data:`ANY`, or a tuple of these
        (any of them).
    where : str
        Dotted path of the table (``"metrics"``, ``"fmus.plant"``); the
        problems name ``key 'WHERE.KEY'``.

    Returns
    -------
    list of str
        One problem per unknown key (with its close matches) and per value of
        the wrong type; empty when the table fits the schema.
    """
    problems = []
    prefix = f"{where}." if where else ""
    for key, value in data.items():
        if key not in schema:
            close = close_matches(key, schema)
            problems.append(f"key '{prefix}{key}': unknown key"
                            + (f" (did you mean {close}?)" if close else
                               f" (allowed: {', '.join(sorted(schema))})"))
            continue
        kinds = schema[key] if isinstance(schema[key], tuple) else (schema[key],)
        if not any(_is_type(value, k) for k in kinds):
            want = " or ".join(_TYPE_WORDS.get(k, str(k)) for k in kinds)
            problems.append(f"key '{prefix}{key}': expected {want}, "
                            f"got {type_name(value)} {value!r}")
    return problems


def merge_problems(schema_problems, problems):
    """The schema's problems, then the loader's own about keys the schema did not flag.

    A key whose type is wrong is reported once (by :func:`check_keys`), not
    again by the loader's range check of the same key.
    """
    import re
    flagged = {m.group(1) for p in schema_problems
               if (m := re.match(r"key '([^']*)'", p))}
    rest = [p for p in problems
            if not ((m := re.match(r"key '([^']*)'", p)) and m.group(1) in flagged)]
    return list(schema_problems) + rest


def _error(error, path, problem):
    if issubclass(error, ScenarioError):
        return error([problem], source=str(path))
    return error(f"{path}: {problem}")


def read_toml(path, error=ScenarioError):
    """Parse a TOML file.

    Parameters
    ----------
    path : path-like
    error : type
        Exception class raised for a file that is not UTF-8 or not TOML
        (a :class:`~pyharness.errors.ScenarioError` subclass gets the file as
        its ``source``; any other class one ``"FILE: problem"`` message).

    Returns
    -------
    dict

    Raises
    ------
    MissingFileError
        The file does not exist.
    error
        The file is not UTF-8 text or not valid TOML.
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        raise MissingFileError(f"{p}: no such file") from None
    except IsADirectoryError:
        raise _error(error, p, "is a folder, not a TOML file") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise _error(error, p, f"not UTF-8 text (byte 0x{raw[exc.start]:02x} on line {line}); "
                               f"save the file as UTF-8") from None
    if text.startswith("\ufeff"):
        text = text[1:]  # a byte order mark is not part of the TOML
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise _error(error, p, f"not valid TOML: {exc}") from None
