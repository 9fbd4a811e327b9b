"""The result table of a sweep: reading, writing atomically, :class:`SweepResult`.

Part of :mod:`pyharness.sweep` (which re-exports its public names).
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

__all__ = ["SweepResult", "read_table"]


# ============================================================ the table

def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("nan" if v != v else repr(v))
    return str(v)


def _parse_cell(col, text):
    if col in ("status", "error", "scenario"):
        return text
    if col in ("run_id", "sample"):
        return int(text)
    if text == "":
        return None
    if text in ("true", "false"):
        return text == "true"
    return float(text)


def read_table(path):
    """Read a sweep table.

    A last line cut off by an interruption (no final newline) is ignored.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    columns : list of str
    rows : list of dict
        Values typed: ``run_id``/``sample`` int, metrics and parameters float
        (``None`` where empty), the rest str.
    """
    text = Path(path).read_text()
    if text and not text.endswith("\n"):
        text = text[:text.rfind("\n") + 1]
    reader = csv.reader(io.StringIO(text))
    try:
        columns = next(reader)
    except StopIteration:
        return [], []
    rows = []
    for rec in reader:
        if len(rec) != len(columns):
            continue  # a damaged line is treated as not finished
        try:
            rows.append({c: _parse_cell(c, x) for c, x in zip(columns, rec)})
        except ValueError:
            continue
    return columns, rows


def _write_rows_atomic(path, columns, rows):
    from .results import atomic_write
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(path) as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for r in rows:
            w.writerow([_fmt(r.get(c)) for c in columns])


@dataclass
class SweepResult:
    """The table of a sweep and how it was produced.

    Attributes
    ----------
    path : Path
        The CSV table.
    columns : list of str
    rows : list of dict
        Every run of the design, sorted by ``run_id`` (typed as in
        :func:`read_table`).
    params : list of str
    metrics : list of str
    skipped : int
        Runs found finished in the table and not redone.
    executed : int
        Runs done by this call.
    pending : int
        Runs of the design still missing (``max_runs`` or an interruption).
    workers : dict
        pid -> ``{"runs": n, "instances": set of instance serial numbers}``
        of the runs done by this call.
    wall_time : float
        Of this call [s].
    parquet_path : Path or None
    """

    path: Path
    columns: list
    rows: list
    params: list
    metrics: list
    skipped: int = 0
    executed: int = 0
    pending: int = 0
    workers: dict = field(default_factory=dict)
    wall_time: float = 0.0
    parquet_path: Path | None = None

    @property
    def n_ok(self):
        """Number of successful runs."""
        return sum(r["status"] == "ok" for r in self.rows)

    @property
    def failed(self):
        """The rows of failed runs."""
        return [r for r in self.rows if r["status"] != "ok"]

    def column(self, name, status="ok"):
        """One column as a float array.

        Parameters
        ----------
        name : str
        status : str or None
            Only rows with this status (``None``: all rows).

        Returns
        -------
        numpy.ndarray
            ``nan`` where the value is missing.
        """
        return np.array([np.nan if r.get(name) is None else r[name] for r in self.rows
                         if status is None or r["status"] == status], dtype=float)

    def to_pandas(self):
        """The table as a ``pandas.DataFrame``.

        Raises
        ------
        ImportError
            If pandas is not installed (it is optional).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("SweepResult.to_pandas() needs pandas, which is not "
                              "installed; use SweepResult.rows or .column()") from None
        return pd.DataFrame(self.rows, columns=self.columns)


