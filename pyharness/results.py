"""Results of runs: the :class:`Result` object, writing and reading, run metadata.

A run's result is two files in a result folder: ``NAME.csv`` (a ``time``
column, then one column per recorded signal) and ``NAME.json`` (metadata:
what ran, with which values, on which FMU and software, the unit of every
column under ``units``, and the SHA-256 of the CSV it belongs to). With
``formats=("parquet",)`` or ``("csv", "parquet")`` the table is (also) written
as ``NAME.parquet`` (pyarrow; every column's unit in its field metadata under
``unit``); the JSON records each file and its SHA-256.

Writes are atomic and per run: each file is written to a temporary file in
the same folder and renamed into place, and the pair is replaced while
holding an exclusive lock (``flock``) on the folder, so two runs writing the same
name into one folder cannot leave a CSV from one and a JSON from the other;
:func:`read_result` takes the same lock (shared) and checks the CSV against
the hash in the JSON. Files get the permissions the umask gives (0644 with
the usual 022), not the 0600 of a temporary file.

Run metadata helpers (:func:`versions`, :func:`fmu_metadata`,
:func:`timestamp`) are shared by the runner, the co-simulation master and
the reference writer, so every JSON names the same things the same way.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import math
import os
import platform
import sys
import tempfile
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from .errors import ResultError

__all__ = [
    "MAX_RESULT_VALUES",
    "FORMATS",
    "Result",
    "write_results",
    "read_result",
    "read_csv",
    "read_parquet",
    "write_csv",
    "check_formats",
    "atomic_write",
    "atomic_write_text",
    "versions",
    "fmu_metadata",
    "timestamp",
    "check_out_dir",
]


MAX_RESULT_VALUES = 50_000_000
"""Largest result a run may record (samples times columns: 400 MB of float64 in
memory, about 1 GB of CSV); a bigger one is refused before it starts."""


FORMATS = ("csv", "parquet")
"""Table formats a result can be written in (the JSON sidecar is always written)."""


# ------------------------------------------------------------ the object

@dataclass
class Result:
    """Recorded signals and metadata of one run.

    Attributes
    ----------
    scenario : str
        Name of the run (the file stem of its CSV and JSON).
    time : numpy.ndarray
    signals : dict of str to numpy.ndarray
        One array per recorded signal, same length as ``time``.
    metadata : dict
        What goes into ``NAME.json``.
    csv_path, json_path, parquet_path : Path or None
        Where the result was written (or read from), if it was.
    """

    scenario: str
    time: np.ndarray
    signals: dict
    metadata: dict = field(default_factory=dict)
    csv_path: Path | None = None
    json_path: Path | None = None
    parquet_path: Path | None = None

    def __getitem__(self, name):
        return self.time if name == "time" else self.signals[name]

    @property
    def name(self) -> str:
        """Same as :attr:`scenario`."""
        return self.scenario

    @property
    def units(self) -> dict:
        """Signal name -> unit ('' when unknown), from the metadata."""
        u = self.metadata.get("units") or {}
        return {s: u.get(s, "") for s in self.signals}

    def to_pandas(self):
        """Return a ``pandas.DataFrame`` with a ``time`` column and one per signal.

        The units are kept in ``DataFrame.attrs["units"]``.

        Raises
        ------
        ImportError
            If pandas is not installed.
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Result.to_pandas() needs pandas, which is not installed "
                              "(pip install -r requirements.txt); use Result.signals "
                              "(numpy arrays) instead") from None
        df = pd.DataFrame({"time": self.time, **self.signals})
        df.attrs["units"] = {"time": "s", **self.units}
        return df

    def write(self, out_dir, formats=("csv",)):
        """Write ``NAME.csv`` (and/or ``.parquet``) and ``NAME.json`` into ``out_dir``;
        see :func:`write_results`."""
        return write_results(self, out_dir, formats)

    @classmethod
    def read(cls, name, results_dir="results"):
        """Read a result written by :meth:`write`; see :func:`read_result`."""
        return read_result(name, results_dir)


# --------------------------------------------------------------- writing

def _umask():
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except OSError:
        pass
    old = os.umask(0o022)  # no /proc: the classic query (briefly changes it)
    os.umask(old)
    return old


@contextlib.contextmanager
def atomic_write(path, mode="w", newline=""):
    """Open a temporary file beside ``path``; rename it onto ``path`` on success.

    The file gets the permissions ``open`` would give (0666 minus the umask);
    on any exception the temporary is removed and ``path`` is untouched.

    Parameters
    ----------
    path : path-like
    mode : {"w", "wb"}
    newline : str
        For text mode.

    Yields
    ------
    file object
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        kwargs = {} if "b" in mode else {"newline": newline, "encoding": "utf-8"}
        with os.fdopen(fd, mode, **kwargs) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        # leave no temporary behind, whatever interrupted the write
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path, text):
    """Write ``text`` to ``path`` atomically (see :func:`atomic_write`)."""
    with atomic_write(path) as f:
        f.write(text)


@contextlib.contextmanager
def _run_lock(out_dir, shared=False):
    """Lock the result folder itself (exclusive for a writer, shared for a reader).

    Locking the folder leaves no lock file behind; a pair of writes holds it
    for milliseconds.
    """
    try:
        import fcntl
    except ImportError:  # no flock (Windows): the atomic renames remain
        yield
        return
    fd = os.open(out_dir, os.O_RDONLY)
    try:
        fcntl.flock(fd, fcntl.LOCK_SH if shared else fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # closing releases the lock


def check_out_dir(out_dir, what="--out"):
    """Refuse an empty result folder name (``--out ''`` would write into the cwd).

    Returns
    -------
    Path

    Raises
    ------
    pyharness.errors.UsageError
    """
    from .errors import UsageError
    if out_dir is None or not str(out_dir).strip():
        raise UsageError(f"{what} '': an empty folder name is refused (give a folder, "
                         f"e.g. results)")
    return Path(out_dir)


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def _json_clean(o):
    # JSON has no NaN/inf: write them as null
    if isinstance(o, float) and not math.isfinite(o):
        return None
    if isinstance(o, dict):
        return {k: _json_clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_json_clean(v) for v in o]
    return o


def _csv_text(t, signals, names):
    data = np.column_stack([np.asarray(t, dtype=float)]
                           + [np.asarray(signals[n], dtype=float) for n in names])
    lines = [",".join(["time"] + names)]
    lines += [",".join(repr(float(x)) for x in row) for row in data]
    return "\n".join(lines) + "\n"


def check_formats(formats):
    """Validate a sequence of table formats; returns it as a tuple.

    Raises
    ------
    pyharness.errors.UsageError
        An unknown or repeated format, none at all, or ``parquet`` without pyarrow.
    """
    from .errors import UsageError
    fmts = tuple(formats)
    bad = [f for f in fmts if f not in FORMATS]
    if bad or not fmts or len(set(fmts)) != len(fmts):
        raise UsageError(f"result formats {', '.join(map(repr, fmts)) or '(none)'}: give one "
                         f"or both of {', '.join(FORMATS)}, each once")
    if "parquet" in fmts:
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise UsageError("parquet output needs pyarrow, which is not installed "
                             "(pip install -r requirements.txt)") from None
    return fmts


def _parquet_bytes(result, names):
    import pyarrow as pa
    import pyarrow.parquet as pq
    units = {"time": "s", **result.units}
    cols = {"time": np.asarray(result.time, dtype=float),
            **{n: np.asarray(result.signals[n], dtype=float) for n in names}}
    fields = [pa.field(n, pa.float64(), metadata={"unit": units.get(n, "")}) for n in cols]
    table = pa.table(list(cols.values()), schema=pa.schema(
        fields, metadata={"pyharness.result": result.scenario}))
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink)
    return sink.getvalue().to_pybytes()


def write_results(result: Result, out_dir, formats=("csv",)):
    """Write the table (``NAME.csv`` and/or ``NAME.parquet``) and ``NAME.json`` as one unit.

    Parameters
    ----------
    result : Result
    out_dir : path-like
        Created if needed; an empty name is refused.
    formats : sequence of {"csv", "parquet"}
        Table formats; the JSON (metadata, units per column, SHA-256 of each table
        file) is always written.

    Returns
    -------
    (Path, Path)
        Table (the CSV, else the Parquet file) and JSON paths (also stored on
        ``result``; ``result.parquet_path`` is the Parquet file or None).

    Raises
    ------
    pyharness.errors.UsageError
        ``out_dir`` is empty, or a format is unknown or needs a missing package.
    ResultError
        The folder cannot be created or written.
    """
    out = check_out_dir(out_dir)
    fmts = check_formats(formats)
    names = list(result.signals)
    files = {}
    if "csv" in fmts:
        files["csv"] = _csv_text(result.time, result.signals, names).encode()
    if "parquet" in fmts:
        files["parquet"] = _parquet_bytes(result, names)
    paths = {f: out / f"{result.scenario}.{f}" for f in files}
    json_path = out / f"{result.scenario}.json"
    meta = dict(result.metadata)
    meta["units"] = {"time": "s", **result.units}
    for f, data in files.items():
        meta[f"{f}_file"] = paths[f].name
        meta[f"{f}_sha256"] = hashlib.sha256(data).hexdigest()
    for f in FORMATS:
        if f not in files:
            meta.pop(f"{f}_file", None)
            meta.pop(f"{f}_sha256", None)
    json_text = json.dumps(_json_clean(meta), indent=2, default=_json_default) + "\n"
    try:
        out.mkdir(parents=True, exist_ok=True)
        with _run_lock(out):
            for f, data in files.items():
                with atomic_write(paths[f], "wb") as fh:
                    fh.write(data)
            for f in FORMATS:  # a table of an older run under the same name would mislead
                stale = out / f"{result.scenario}.{f}"
                if f not in files and stale.is_file():
                    stale.unlink()
            atomic_write_text(json_path, json_text)
    except OSError as exc:
        raise ResultError(f"{out}: cannot write the result of '{result.scenario}' "
                          f"({exc.strerror or exc})") from None
    result.csv_path = paths.get("csv")
    result.parquet_path = paths.get("parquet")
    result.json_path = json_path
    result.metadata = meta
    return paths.get("csv", paths.get("parquet")), json_path


# --------------------------------------------------------------- reading

def read_csv(path):
    """Read a result/reference CSV (header line, ``time`` first).

    Parameters
    ----------
    path : path-like

    Returns
    -------
    t : numpy.ndarray
    signals : dict of str to numpy.ndarray

    Raises
    ------
    ResultError
        If the file is missing, has no ``time`` column or is not numeric.
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        raise ResultError(f"{p}: no such result file") from None
    return _parse_csv(raw, p)


def _parse_csv(raw, p):
    try:
        text = raw.decode("utf-8")
        header = text.split("\n", 1)[0].strip().split(",")
        if not header or header[0] != "time":
            raise ResultError(f"{p}: the first column must be 'time', got {header[:1]}")
        data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1, ndmin=2)
    except (ValueError, UnicodeDecodeError) as exc:
        raise ResultError(f"{p}: not a result CSV ({' '.join(str(exc).split())})") from None
    if data.shape[1] != len(header):
        raise ResultError(f"{p}: {data.shape[1]} columns of data for {len(header)} names "
                          f"in the header")
    return data[:, 0], {n: data[:, k + 1] for k, n in enumerate(header[1:])}


def write_csv(path, t, signals, names=None, fmt="%.10g"):
    """Write ``time`` and signals as CSV, atomically.

    Parameters
    ----------
    path : path-like
    t : array_like
    signals : mapping of str to array_like
    names : sequence of str, optional
        Column order; default the mapping's order.
    fmt : str
        ``numpy.savetxt`` format; 10 significant digits keep the file small
        while staying far below any tolerance.
    """
    names = list(names or signals)
    data = np.column_stack([np.asarray(t, dtype=float)]
                           + [np.asarray(signals[n], dtype=float) for n in names])
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(p) as f:
        np.savetxt(f, data, delimiter=",", fmt=fmt, header=",".join(["time"] + names),
                   comments="")


def read_parquet(path):
    """Read a result table written as Parquet.

    Returns
    -------
    t : numpy.ndarray
    signals : dict of str to numpy.ndarray
    units : dict of str to str
        Column -> unit from the fields' metadata.

    Raises
    ------
    ResultError
        If the file is missing, not Parquet, or has no ``time`` column first.
    """
    p = Path(path)
    if not p.is_file():
        raise ResultError(f"{p}: no such result file")
    try:
        import pyarrow.parquet as pq
    except ImportError:
        raise ResultError(f"{p}: reading Parquet needs pyarrow, which is not installed "
                          f"(pip install -r requirements.txt)") from None
    try:
        table = pq.read_table(p)
    except Exception as exc:  # pyarrow raises ArrowInvalid / OSError subclasses
        raise ResultError(f"{p}: not a result Parquet file ({' '.join(str(exc).split())})") \
            from None
    names = table.column_names
    if not names or names[0] != "time":
        raise ResultError(f"{p}: the first column must be 'time', got {names[:1]}")
    cols = {n: np.asarray(table.column(n).to_numpy(), dtype=float) for n in names}
    units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in table.schema}
    t = cols.pop("time")
    return t, cols, units


def read_result(name, results_dir="results"):
    """Read a run's ``NAME.csv`` (or, without one, ``NAME.parquet``) and ``NAME.json``.

    Parameters
    ----------
    name : str
    results_dir : path-like

    Returns
    -------
    Result
        ``metadata`` is empty when the JSON is missing (a CSV written by hand).

    Raises
    ------
    ResultError
        If the table is missing or broken, or the JSON describes another table
        (its SHA-256 differs: two runs wrote into the same name).
    """
    d = Path(results_dir)
    csv, pqt, js = d / f"{name}.csv", d / f"{name}.parquet", d / f"{name}.json"
    table = csv if csv.is_file() or not pqt.is_file() else pqt
    kind = table.suffix[1:]
    if not table.is_file():
        raise ResultError(f"no result {csv} (run `pyharness run {name}`)")
    with _run_lock(d, shared=True):
        raw = table.read_bytes()
        meta = {}
        if js.is_file():
            try:
                meta = json.loads(js.read_text(encoding="utf-8"))
            except (ValueError, UnicodeDecodeError) as exc:
                raise ResultError(f"{js}: not a result JSON ({exc})") from None
    want = meta.get(f"{kind}_sha256")
    if want and hashlib.sha256(raw).hexdigest() != want:
        raise ResultError(f"{table} does not belong to {js} (the file's SHA-256 is not the "
                          f"one the JSON records): rerun `pyharness run {name}`")
    if kind == "csv":
        t, sig = _parse_csv(raw, csv)
    else:
        t, sig, units = read_parquet(pqt)
        meta.setdefault("units", units)
    r = Result(name, t, sig, meta, csv if kind == "csv" else None, js if js.is_file() else None)
    r.parquet_path = pqt if pqt.is_file() else None
    return r


# -------------------------------------------------------------- metadata

def versions(packages=("fmpy", "numpy", "scipy")):
    """Python, platform and package versions for a result's metadata.

    Parameters
    ----------
    packages : sequence of str

    Returns
    -------
    dict
        ``python``, ``platform`` and one entry per package (None if absent).
    """
    import importlib.metadata as im
    out = {"python": sys.version.split()[0], "platform": platform.platform()}
    for pkg in packages:
        try:
            out[pkg] = im.version(pkg)
        except im.PackageNotFoundError:
            out[pkg] = None
    return out


def fmu_metadata(info):
    """The ``fmu`` block of a result's metadata.

    Parameters
    ----------
    info : pyharness.fmu.FMUInfo

    Returns
    -------
    dict
    """
    md = info.model_description
    return {
        "file": info.path.name,
        "sha256": info.sha256,
        "exporter": info.generation_tool,
        "generation_date": md.generationDateAndTime,
        "model_name": md.modelName,
        "guid": md.guid,
        "fmi_version": md.fmiVersion,
    }


def timestamp():
    """Current UTC time, ISO 8601 to the second."""
    return datetime.now(timezone.utc).isoformat(timespec="seconds")
