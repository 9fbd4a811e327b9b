"""Reading the harness's TOML files (scenarios, parameter sets, sweeps, co-simulation
configurations, tolerances): one reader, one kind of error message.

Files are read as data only (:mod:`tomllib`: no ``eval``, no pickle). A file
that is missing, not UTF-8 or not TOML is refused with one line naming the
file (and, for bad bytes, the line they are on), raised as the caller's
error class.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

from .errors import MissingFileError, ScenarioError

__all__ = ["read_toml"]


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
