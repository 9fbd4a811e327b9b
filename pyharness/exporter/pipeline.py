"""`make fmus`: export every model of the model list, skipping up-to-date FMUs.

The exporter is OpenModelica's ``omc`` where it is installed, the project's
own exporter otherwise (or as chosen).  Every FMU is checked with fmpy's
validator; any problem stops the build with the model's name.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import tempfile
import time
import tomllib
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from .errors import ExportError, ValidationFailure

__all__ = ["ModelEntry", "read_model_list", "choose_exporter", "build_all", "BuildError",
           "build_with_omc"]

REPO = Path(__file__).resolve().parents[2]
DEFAULT_LIST = REPO / "modelica" / "fmus.toml"
EXPORTER_DIR = Path(__file__).resolve().parent


class BuildError(ExportError):
    """One or more models failed to export; carries every failure."""

    def __init__(self, failures):
        self.failures = failures
        text = "\n".join(f"{name}: {msg}" for name, msg in failures)
        super().__init__(f"{len(failures)} model(s) failed to build:\n{text}")


@dataclass(frozen=True)
class ModelEntry:
    class_name: str
    package_file: Path

    @property
    def identifier(self) -> str:
        return self.class_name.replace(".", "_")


def read_model_list(path=DEFAULT_LIST):
    """Read ``modelica/fmus.toml``: the package file and the classes to export."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise ExportError(f"cannot read the model list {path}: {exc}") from exc
    problems = []
    if not isinstance(data.get("package"), str):
        problems.append("'package' must be the path of the package's package.mo")
    models = data.get("models")
    if not isinstance(models, list) or not all(isinstance(m, str) for m in models):
        problems.append("'models' must be a list of class names")
    if problems:
        raise ExportError(f"{path}: " + "; ".join(problems))
    pkg = (path.parent / data["package"]).resolve()
    dup = {m for m in models if models.count(m) > 1}
    if dup:
        raise ExportError(f"{path}: listed twice: {', '.join(sorted(dup))}")
    return [ModelEntry(m, pkg) for m in models]


def choose_exporter(name="auto"):
    """'omc' where OpenModelica is on PATH (for 'auto'), else 'builtin'."""
    if name not in ("auto", "omc", "builtin"):
        raise ExportError(f"unknown exporter '{name}' (choose auto, omc or builtin)")
    if name == "auto":
        return "omc" if shutil.which("omc") else "builtin"
    if name == "omc" and not shutil.which("omc"):
        raise ExportError("EXPORTER=omc but 'omc' (OpenModelica) is not on PATH")
    return name


def _fingerprint(entry: ModelEntry, exporter: str) -> str:
    """Hash of every input of a build: Modelica sources, exporter code, exporter name."""
    h = hashlib.sha256(exporter.encode())
    h.update(entry.class_name.encode())
    pkg_dir = entry.package_file.parent
    for p in sorted(pkg_dir.rglob("*.mo")):
        h.update(str(p.relative_to(pkg_dir)).encode())
        h.update(p.read_bytes())
    if exporter == "builtin":
        for p in sorted(EXPORTER_DIR.rglob("*")):
            if p.suffix in (".py", ".c", ".h"):
                h.update(p.read_bytes())
    return h.hexdigest()


def _stamp_path(out_dir: Path, entry: ModelEntry) -> Path:
    return out_dir / ".stamps" / f"{entry.identifier}.json"


def is_up_to_date(entry, out_dir, exporter):
    fmu = Path(out_dir) / f"{entry.identifier}.fmu"
    stamp = _stamp_path(Path(out_dir), entry)
    if not fmu.exists() or not stamp.exists():
        return False
    try:
        data = json.loads(stamp.read_text())
    except ValueError:
        return False
    return data.get("fingerprint") == _fingerprint(entry, exporter) and \
        data.get("fmu_sha256") == hashlib.sha256(fmu.read_bytes()).hexdigest()


def build_with_omc(entry: ModelEntry, out_dir: Path) -> Path:
    """Export with OpenModelica: buildModelFMU, FMI 2.0, ME and CS in one FMU."""
    out_dir = Path(out_dir)
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "build.mos"
        pkg = entry.package_file.as_posix()
        script.write_text(
            f'if not loadFile("{pkg}") then print(getErrorString()); exit(1); end if;\n'
            f'res := buildModelFMU({entry.class_name}, version="2.0", fmuType="me_cs", '
            f'fileNamePrefix="{entry.identifier}");\n'
            'if res == "" then print(getErrorString()); exit(1); end if;\n'
            'print(getErrorString());\n')
        proc = subprocess.run(["omc", script.name], cwd=tmp, capture_output=True, text=True)
        made = Path(tmp) / f"{entry.identifier}.fmu"
        if proc.returncode != 0 or not made.exists():
            raise ExportError(f"omc failed for {entry.class_name}:\n{proc.stdout}{proc.stderr}")
        target = out_dir / made.name
        shutil.move(str(made), target)
    from fmpy.validation import validate_fmu
    problems = validate_fmu(str(target))
    if problems:
        raise ValidationFailure(target, problems)
    return target


def _build_one(args):
    entry, out_dir, exporter = args
    t0 = time.perf_counter()
    try:
        if exporter == "omc":
            path = build_with_omc(entry, Path(out_dir))
        else:
            from .fmu import build_fmu
            path = build_fmu(entry.package_file, entry.class_name, out_dir,
                             identifier=entry.identifier)
    except ExportError as exc:
        return entry, None, str(exc), time.perf_counter() - t0
    except Exception as exc:  # an exporter bug must still name the model
        return entry, None, f"internal error: {type(exc).__name__}: {exc}", \
            time.perf_counter() - t0
    return entry, path, None, time.perf_counter() - t0


def build_all(list_file=DEFAULT_LIST, out_dir=REPO / "fmus", exporter="auto", jobs=None,
              force=False, only=None, log=print):
    """Build every listed model that is out of date; returns the FMU paths.

    Raises :class:`BuildError` naming each model that failed (the others are still built).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    chosen = choose_exporter(exporter)
    log(f"exporter: {chosen}" + (" (OpenModelica found on PATH)" if chosen == "omc" and
                                 exporter == "auto" else ""))
    entries = read_model_list(list_file)
    if only:
        entries = [e for e in entries if e.class_name in only or e.identifier in only]
    todo, paths = [], {}
    for e in entries:
        if not force and is_up_to_date(e, out_dir, chosen):
            log(f"  up to date  {e.identifier}.fmu")
            paths[e] = out_dir / f"{e.identifier}.fmu"
        else:
            todo.append(e)
    jobs = jobs or min(len(todo), os.cpu_count() or 1) or 1
    failures = []
    t0 = time.perf_counter()
    if todo:
        work = [(e, str(out_dir), chosen) for e in todo]
        if jobs > 1:
            with ProcessPoolExecutor(jobs) as pool:
                results = list(pool.map(_build_one, work))
        else:
            results = [_build_one(w) for w in work]
        for entry, path, err, dt in results:
            if err:
                failures.append((entry.class_name, err))
                log(f"  FAILED      {entry.class_name}: {err.splitlines()[0]}")
                continue
            fp = _fingerprint(entry, chosen)
            stamp = _stamp_path(out_dir, entry)
            stamp.parent.mkdir(exist_ok=True)
            stamp.write_text(json.dumps({
                "class": entry.class_name, "exporter": chosen, "fingerprint": fp,
                "fmu_sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest(),
                "build_seconds": round(dt, 3)}, indent=1))
            paths[entry] = Path(path)
            log(f"  built       {Path(path).name}  ({dt:.2f} s)")
    log(f"{len(todo) - len(failures)} built, {len(entries) - len(todo)} up to date, "
        f"{len(failures)} failed in {time.perf_counter() - t0:.1f} s")
    if failures:
        raise BuildError(failures)
    return [paths[e] for e in entries if e in paths]
