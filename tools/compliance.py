"""Run the Modelica Association's compliance suite (modelica/Modelica-Compliance) through
the exporter and report, test by test, what happens.

    python tools/compliance.py PATH_TO_CHECKOUT [--jobs N] [--timeout S] [--only SUBSTRING]
        [--out results.json] [--csv table.csv] [--load isolated|package] [--exporter DIR]

PATH_TO_CHECKOUT is a checkout of the suite (the directory holding ``ModelicaCompliance/``,
or ``ModelicaCompliance/`` itself), e.g. ``git clone https://github.com/modelica/
Modelica-Compliance``. Nothing of the suite is copied into this repository.

1. Discovery, independent of the exporter: every ``.mo`` file of the package is tokenised;
   a class whose annotation holds ``__ModelicaAssociation(TestCase(shouldPass = true|false))``
   is a test, ``experiment(StopTime = ...)`` of the same annotation its stop time.
   ``ModelicaCompliance.Template``, the template for new tests, is not a test.
2. Each test is exported with ``build_fmu(.../ModelicaCompliance/package.mo, name, tmp)``
   (which loads the whole package, so the suite's helpers such as ``Icons`` and ``Util``
   resolve) in a child process; a built FMU is simulated with fmpy in Model Exchange and in
   Co-Simulation, each in a child process of its own, up to the StopTime of the test (else
   the FMU's DefaultExperiment, else 1 s). The timeout (default 60 s) covers the whole test;
   a hang or a crash only ends that test.
3. Outcomes. shouldPass=true: ``correct`` (built, ME and CS simulate), ``refused``
   (UnsupportedConstruct), ``wrong`` (a simulation fails and the FMU's log or the error
   mentions "assert"), ``error`` (anything else: other ExportErrors, internal exceptions of
   the exporter, failed simulations, timeouts, crashes). shouldPass=false: ``rejected`` (an
   ExportError at export), ``accepted`` (an FMU was built; it is simulated anyway and the
   result noted in the ``simulation`` column), ``crash`` (any other exception, a crash or a
   timeout at export).
4. A summary on stdout (counts, the most frequent messages, the accepted shouldPass=false
   tests by package); the per-test table in --out (JSON) and --csv.

What build_fmu loads (--load):
  package   the checkout's ModelicaCompliance/package.mo: the whole suite. While the
            exporter's loader parses every file of a package eagerly, one file that it
            cannot parse (a refused construct, a deliberately invalid test) makes every
            test fail with that file's error.
  isolated  (default) ModelicaCompliance/package.mo of a temporary tree made for each test
            (outside this repository, removed afterwards) holding every file of the suite
            that is not a test (all package.mo files, Icons, Util, ...), the test's own
            file and, followed transitively, the files of the suite's classes it names.
            Lookup from the test finds the same classes as in the whole suite; the other
            tests' files, which it does not use, are left out. Messages are rewritten to
            name the files of the checkout.

The exporter is imported once, before the children are forked, so one run uses one version
of it even while its files are being edited; --exporter DIR runs another tree (e.g. one
made with ``git archive COMMIT pyharness | tar -x -C DIR``).

Exit code 0 (it is a report); 2 on bad arguments.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from collections import Counter, defaultdict, deque
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from multiprocessing.connection import wait
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
EXPORTER = REPO          # the tree pyharness is imported from (--exporter)
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

TOP = "ModelicaCompliance"
NOT_TESTS = {f"{TOP}.Template"}

TRUE_OUTCOMES = ("correct", "wrong", "refused", "error")
FALSE_OUTCOMES = ("rejected", "accepted", "crash")


# =====================================================================  discovery
_TOKEN = re.compile(r"""
    (?P<ws>\s+)
  | (?P<comment>//[^\n]*|/\*.*?\*/)
  | (?P<str>"(?:\\.|[^"\\])*")
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*|'(?:\\.|[^'\\])*')
  | (?P<num>\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)
  | (?P<op>:=|==|<>|<=|>=|\.[-+*/^]|.)
""", re.DOTALL | re.VERBOSE)

_CLASS_KW = {"model", "block", "class", "connector", "record", "type", "package",
             "function", "operator"}
_END_KW = {"if", "for", "when", "while"}
_KEYWORDS = set("""algorithm and annotation block break class connect connector constant
    constrainedby der discrete each else elseif elsewhen encapsulated end enumeration
    equation expandable extends external false final flow for function if import impure
    in initial inner input loop model not operator or outer output package parameter
    partial protected public pure record redeclare replaceable return stream then true
    type when while within""".split())
_DECL_NEXT = {";", "=", "(", "[", ",", "if", "annotation"}


@dataclass
class Tok:
    kind: str
    text: str
    line: int


def tokenize(text):
    """Modelica tokens without whitespace and comments (strings kept as one token)."""
    text = text.removeprefix("\ufeff")
    out, line = [], 1
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup
        if kind not in ("ws", "comment"):
            out.append(Tok(kind, m.group(), line))
        line += m.group().count("\n")
    return out


def _matching(toks, i):
    """Index of the ')' / '}' / ']' closing the bracket at toks[i]."""
    pairs = {"(": ")", "{": "}", "[": "]"}
    stack = []
    for j in range(i, len(toks)):
        t = toks[j].text if toks[j].kind == "op" else None
        if t in pairs:
            stack.append(pairs[t])
        elif stack and t == stack[-1]:
            stack.pop()
            if not stack:
                return j
    return len(toks) - 1


def _call_args(toks, lo, hi, name):
    """(start, end) of the argument list of ``name(...)`` between lo and hi, or None."""
    for j in range(lo, hi):
        if (toks[j].kind == "ident" and toks[j].text == name and j + 1 < hi
                and toks[j + 1].text == "("):
            return j + 1, _matching(toks, j + 1)
    return None


def _named_value(toks, lo, hi, name):
    """The token(s) after ``name =`` at the top level of an argument list (lo = '(')."""
    depth = 0
    for j in range(lo + 1, hi):
        t = toks[j]
        if t.kind == "op" and t.text in "({[":
            depth += 1
        elif t.kind == "op" and t.text in ")}]":
            depth -= 1
        elif (depth == 0 and t.kind == "ident" and t.text == name and j + 2 < hi
              and toks[j + 1].text == "="):
            return j + 2
    return None


@dataclass
class ClassInfo:
    path: list
    line: int
    should_pass: bool | None = None
    stop_time: float | None = None
    sections: list = field(default_factory=list)


@dataclass
class FileInfo:
    path: Path
    within: str
    classes: list           # ClassInfo, every class defined in the file
    refs: list              # (scope, dotted name) of every name chain in the file
    problems: list


def scan_file(path):
    """Classes, test annotations and name references of one Modelica file."""
    toks = tokenize(Path(path).read_text(encoding="utf-8", errors="replace"))
    within, i = "", 0
    if toks and toks[0].text == "within":
        j = 1
        while j < len(toks) and toks[j].text != ";":
            j += 1
        within = "".join(t.text for t in toks[1:j])
        i = j + 1
    stack, classes, refs, problems = [], [], [], []
    declared = set()
    n = len(toks)
    while i < n:
        t = toks[i]
        prev = toks[i - 1].text if i else ""
        if t.kind == "ident" and t.text in _CLASS_KW:
            if t.text == "function" and prev in ("(", ",", "=", ":="):
                i += 1          # function partial application: an expression
                continue
            if t.text == "operator" and i + 1 < n and toks[i + 1].text in ("record",
                                                                           "function"):
                i += 1          # 'operator record' / 'operator function': a prefix
                continue
            j = i + 1
            if j < n and toks[j].text == "extends":
                j += 1
            if j < n and toks[j].kind == "ident":
                if j + 1 < n and toks[j + 1].text == "=":
                    i = j + 2   # short class definition: no 'end'
                    continue
                info = ClassInfo((stack[-1].path if stack else []) + [toks[j].text],
                                 toks[j].line)
                stack.append(info)
                classes.append(info)
                i = j + 1
                continue
        if t.text == "end" and i + 1 < n and toks[i + 1].kind == "ident" \
                and toks[i + 1].text not in _END_KW:   # 'end B;' or 'end B constrainedby'
            name = toks[i + 1].text
            names = [c.path[-1] for c in stack]
            if name in names:
                while stack and stack.pop().path[-1] != name:
                    pass
            else:
                problems.append(f"{path}:{toks[i].line}: 'end {name};' closes no open class")
            i += 2
            continue
        if t.text == "annotation" and i + 1 < n and toks[i + 1].text == "(":
            hi = _matching(toks, i + 1)
            if stack:
                _read_annotation(toks, i + 1, hi, stack[-1], path, problems)
            i = hi + 1
            continue
        if t.kind == "ident" and prev != "." and t.text not in _KEYWORDS:
            if (0 < i < n - 1 and (toks[i - 1].text == "]" or toks[i - 1].kind == "ident"
                               and toks[i - 1].text not in _KEYWORDS)
                    and (toks[i + 1].text in _DECL_NEXT or toks[i + 1].kind == "str")):
                declared.add(t.text)   # 'Real x = ...', 'Real[2] x;': a component
            parts, j = [t.text], i
            while j + 2 < n and toks[j + 1].text == "." and toks[j + 2].kind == "ident":
                parts.append(toks[j + 2].text)
                j += 2
            scope = within.split(".") if within else []
            if stack:
                scope = scope + stack[-1].path
            refs.append((tuple(scope), tuple(parts)))
            i = j + 1
            continue
        i += 1
    if stack:
        problems.append(f"{path}: class {stack[-1].path[-1]} is not closed")
    declared |= {c.path[-1] for c in classes}
    refs = [r for r in refs if r[1][0] not in declared]
    return FileInfo(Path(path), within, classes, refs, problems)


def _read_annotation(toks, lo, hi, cls, path, problems):
    ma = _call_args(toks, lo, hi, "__ModelicaAssociation")
    if ma:
        tc = _call_args(toks, ma[0], ma[1], "TestCase")
        if tc:
            k = _named_value(toks, tc[0], tc[1], "shouldPass")
            if k is None or toks[k].text not in ("true", "false"):
                problems.append(f"{path}:{toks[tc[0]].line}: TestCase without "
                                f"shouldPass = true|false")
            else:
                cls.should_pass = toks[k].text == "true"
            k = _named_value(toks, tc[0], tc[1], "section")
            if k is not None and toks[k].text == "{":
                cls.sections = [x.text[1:-1] for x in toks[k:_matching(toks, k)]
                                if x.kind == "str"]
    ex = _call_args(toks, lo, hi, "experiment")
    if ex:
        k = _named_value(toks, ex[0], ex[1], "StopTime")
        if k is not None:
            sign = 1.0
            if toks[k].text in "+-" and k + 1 < ex[1]:
                sign, k = (-1.0 if toks[k].text == "-" else 1.0), k + 1
            if toks[k].kind == "num":
                cls.stop_time = sign * float(toks[k].text)


@dataclass
class TestCase:
    name: str               # full class name
    file: Path              # the file defining it
    should_pass: bool
    stop_time: float | None
    sections: list


class Suite:
    """A checkout of the compliance suite: its files, its classes and its tests."""

    def __init__(self, path):
        path = Path(path).resolve()
        if (path / TOP / "package.mo").is_file():
            path = path / TOP
        if path.name != TOP or not (path / "package.mo").is_file():
            raise ValueError(f"{path}: not a checkout of the Modelica compliance suite "
                             f"(no {TOP}/package.mo)")
        self.pkg = path                      # .../ModelicaCompliance
        self.root = path.parent              # the checkout
        self.files = {}                      # Path -> FileInfo
        self.entries = {}                    # full name of a file/dir class -> its file
        self.problems = []
        self._walk(path, TOP)
        self.tests = []
        for info in self.files.values():
            self.problems += info.problems
            found = [c for c in info.classes if c.should_pass is not None]
            if len(found) > 1:
                self.problems.append(f"{info.path}: {len(found)} test classes in one file")
            for c in found:
                name = ".".join(([info.within] if info.within else []) + c.path)
                if name not in NOT_TESTS:
                    self.tests.append(TestCase(name, info.path, c.should_pass, c.stop_time,
                                               c.sections))
        self.tests.sort(key=lambda t: t.name)
        self.test_files = {t.file for t in self.tests}

    def _walk(self, d, name):
        self.entries[name] = d / "package.mo"
        self.files[d / "package.mo"] = scan_file(d / "package.mo")
        for entry in sorted(d.iterdir()):
            if entry.is_dir() and (entry / "package.mo").is_file():
                self._walk(entry, f"{name}.{entry.name}")
            elif entry.suffix == ".mo" and entry.name != "package.mo":
                self.entries[f"{name}.{entry.stem}"] = entry
                self.files[entry] = scan_file(entry)

    def closure(self, test):
        """Files an isolated build of ``test`` needs: every non-test file, the test's
        own file and, transitively, the files of the suite's classes it names."""
        need = {f for f in self.files if f not in self.test_files}
        todo = [test.file]
        while todo:
            f = todo.pop()
            if f in need and f != test.file:
                continue
            need.add(f)
            for scope, parts in self.files[f].refs:
                for k in range(len(scope), 0, -1):
                    base = ".".join(scope[:k])
                    full = f"{base}.{parts[0]}"
                    if full in self.entries:
                        for m in range(1, len(parts) + 1):
                            cand = ".".join([base] + list(parts[:m]))
                            if cand not in self.entries:
                                break
                            g = self.entries[cand]
                            if g not in need:
                                todo.append(g)
                        break
                else:
                    if parts[0] == TOP and len(parts) > 1:
                        for m in range(2, len(parts) + 1):
                            cand = ".".join(parts[:m])
                            if cand not in self.entries:
                                break
                            if self.entries[cand] not in need:
                                todo.append(self.entries[cand])
        return need

    def make_view(self, test, dest):
        """Write the isolated tree for ``test`` under dest; returns its package.mo."""
        for f in self.closure(test):
            target = dest / f.relative_to(self.root)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(f, target)
        return dest / TOP / "package.mo"


# =====================================================================  child processes
def _child_setup(log_path, memory_mb):
    os.setsid()                      # own process group: a timeout kills gcc too
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
    if memory_mb:
        import resource
        lim = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (lim, lim))


def _where(exc):
    """file:line of the innermost frame of the traceback inside this repository."""
    frames = traceback.extract_tb(exc.__traceback__)
    inside = [f for f in frames if str(EXPORTER) in f.filename] or frames
    if not inside:
        return ""
    f = inside[-1]
    return f"{os.path.relpath(f.filename, EXPORTER)}:{f.lineno} in {f.name}"


def _build_child(conn, mo, cls, out, log_path, memory_mb):
    _child_setup(log_path, memory_mb)
    from pyharness.exporter import ExportError, UnsupportedConstruct, build_fmu
    try:
        p = build_fmu(mo, cls, out)
        res = {"ok": True, "fmu": str(p)}
    except ExportError as e:
        # a subclass of UnsupportedConstruct is a clean refusal too
        res = {"ok": False, "export_error": True,
               "error_class": ("UnsupportedConstruct" if isinstance(e, UnsupportedConstruct)
                               else type(e).__name__),
               "message": _export_message(e), "where": _where(e)}
    except BaseException as e:      # an internal error of the exporter
        res = {"ok": False, "export_error": False, "error_class": type(e).__name__,
               "message": _first_line(str(e)) or type(e).__name__, "where": _where(e)}
    conn.send(res)
    conn.close()
    sys.stdout.flush()
    os._exit(0)


def _export_message(e):
    from pyharness.exporter import CompilerFailure, ValidationFailure
    if isinstance(e, CompilerFailure):
        errs = [ln for ln in str(e.compiler_output).splitlines() if "error" in ln]
        first = errs[0] if errs else _first_line(str(e.compiler_output))
        first = re.sub(r"^\S*/", "", first.strip())         # no temporary directory
        return f"C compilation failed: {first.strip()}"
    if isinstance(e, ValidationFailure):
        return "validation failed: " + (_first_line(str(e.problems[0])) if e.problems
                                        else "")
    return _first_line(str(e))


_STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}


def _sim_child(conn, fmu, fmi_type, stop_time, log_path, memory_mb):
    _child_setup(log_path, memory_mb)
    import fmpy
    messages = []

    def logger(env, instance, status, category, message):
        try:
            text = message.decode("utf-8", "replace") if message else ""
            cat = category.decode("utf-8", "replace") if category else ""
        except Exception:
            text, cat = repr(message), ""
        messages.append(f"[{_STATUS.get(status, status)}] {cat}: {text}")

    res = {"ok": False}
    try:
        if stop_time is None:
            md = fmpy.read_model_description(fmu)
            de = md.defaultExperiment
            stop_time = float(de.stopTime) if de is not None and de.stopTime else 1.0
        r = fmpy.simulate_fmu(fmu, fmi_type=fmi_type, stop_time=stop_time, logger=logger)
        res = {"ok": True, "rows": len(r), "stop_time": stop_time}
    except BaseException as e:
        res = {"ok": False, "error_class": type(e).__name__,
               "message": _first_line(str(e)) or type(e).__name__, "where": _where(e)}
    res["log"] = messages[-30:]
    conn.send(res)
    conn.close()
    sys.stdout.flush()
    os._exit(0)


def _first_line(s):
    for ln in str(s).splitlines():
        if ln.strip():
            return ln.strip()
    return ""


# =====================================================================  running
@dataclass
class Result:
    name: str
    should_pass: bool
    outcome: str = ""
    error_class: str = ""
    message: str = ""
    seconds: float = 0.0
    phase: str = ""              # where it ended: export, ME, CS
    where: str = ""              # exporter source line of an internal error
    me: str = ""                 # ok / assert / error / timeout / crash / "" (not run)
    cs: str = ""
    simulation: str = ""         # shouldPass=false & accepted: what the simulation did
    file: str = ""
    error_file: str = ""         # the suite file named by the message, when there is one
    sections: str = ""
    stop_time: float | None = None


class _Job:
    def __init__(self, test, tmp, deadline):
        self.test, self.tmp, self.deadline = test, tmp, deadline
        self.t0 = time.monotonic()
        self.phase = "export"
        self.build = None
        self.sims = {}
        self.queue = []
        self.proc = self.conn = None


class Runner:
    def __init__(self, suite, jobs=None, timeout=60.0, load="isolated", workdir=None,
                 keep=False, memory_mb=4096, progress=None):
        self.suite, self.timeout, self.load = suite, timeout, load
        self.jobs = jobs or os.cpu_count() or 1
        self.workdir, self.keep, self.memory_mb = workdir, keep, memory_mb
        self.progress = progress
        self.ctx = get_context("fork")

    # -- children
    def _start(self, job, target, args):
        parent, child = self.ctx.Pipe(duplex=False)
        log = job.tmp / f"{job.phase}.log"
        p = self.ctx.Process(target=target, args=(child,) + args + (str(log), self.memory_mb),
                             daemon=True)
        p.start()
        child.close()
        job.proc, job.conn = p, parent

    def _start_build(self, job):
        t = job.test
        if self.load == "package":
            mo = self.suite.pkg / "package.mo"
        else:
            mo = self.suite.make_view(t, job.tmp / "view")
        self._start(job, _build_child, (str(mo), t.name, str(job.tmp / "fmu")))

    def _start_next_sim(self, job):
        fmi_type = job.queue.pop(0)
        job.phase = "ME" if fmi_type == "ModelExchange" else "CS"
        self._start(job, _sim_child, (job.build["fmu"], fmi_type, job.test.stop_time))

    def _kill(self, job):
        p = job.proc
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        p.join(5)
        if p.is_alive():
            p.kill()
            p.join()

    def _log_lines(self, job):
        try:
            text = (job.tmp / f"{job.phase}.log").read_text(errors="replace")
        except OSError:
            return []
        return [ln.strip() for ln in text.splitlines() if ln.strip()]

    def _log_tail(self, job):
        lines = self._log_lines(job)
        return lines[-1] if lines else ""

    def _finish_phase(self, job, res):
        """Record a child's answer (or its crash / timeout) and start what comes next."""
        job.conn.close()
        job.proc.join(10)
        if job.proc.is_alive():           # answered but does not exit
            self._kill(job)
        job.proc = job.conn = None
        if job.phase == "export":
            job.build = res
            if res.get("ok"):
                job.queue = ["ModelExchange", "CoSimulation"]
        else:
            if not res.get("ok"):          # what the FMU printed itself, if anything
                tail = self._log_lines(job)[-5:]
                res["log"] = list(res.get("log", [])) + tail
            job.sims[job.phase] = res
        if job.queue:
            self._start_next_sim(job)
            return None
        return self._classify(job)

    def run(self, tests):
        pending = deque(tests)
        running, results = [], []
        base = Path(tempfile.mkdtemp(prefix="compliance-", dir=self.workdir))
        self.interrupted = False
        try:
            while pending or running:
                while pending and len(running) < self.jobs:
                    t = pending.popleft()
                    tmp = Path(tempfile.mkdtemp(prefix=t.name.split(".")[-1][:40] + "-",
                                                dir=base))
                    job = _Job(t, tmp, time.monotonic() + self.timeout)
                    try:
                        self._start_build(job)
                    except Exception as e:          # view could not be written
                        job.build = {"ok": False, "export_error": False,
                                     "error_class": type(e).__name__,
                                     "message": f"runner: {_first_line(str(e))}"}
                        results.append(self._done(job, self._classify(job)))
                        continue
                    running.append(job)
                now = time.monotonic()
                wait_for = max(0.0, min(j.deadline for j in running) - now) if running else 0
                ready = wait([j.conn for j in running] + [j.proc.sentinel for j in running],
                             timeout=wait_for + 0.05)
                now = time.monotonic()
                for job in list(running):
                    res = None
                    if job.conn in ready or job.proc.sentinel in ready:
                        try:
                            res = job.conn.recv() if job.conn.poll() else None
                        except (EOFError, OSError):
                            res = None
                        if res is None:
                            job.proc.join(5)
                            code = job.proc.exitcode
                            res = {"ok": False, "crash": True, "error_class": "Crash",
                                   "message": self._crash_text(job, code)}
                    elif now >= job.deadline:
                        self._kill(job)
                        res = {"ok": False, "timeout": True, "error_class": "Timeout",
                               "message": f"timeout after {self.timeout:g} s "
                                          f"({job.phase})"}
                    if res is None:
                        continue
                    if res.get("timeout"):
                        job.queue = []        # the budget is spent
                    r = self._finish_phase(job, res)
                    if r is not None:
                        running.remove(job)
                        results.append(self._done(job, r))
        except KeyboardInterrupt:
            self.interrupted = True       # report what has been run so far
        finally:
            for job in running:
                self._kill(job)
            if not self.keep:
                shutil.rmtree(base, ignore_errors=True)
        return results

    def _crash_text(self, job, code):
        if code is not None and code < 0:
            try:
                sig = signal.Signals(-code).name
            except ValueError:
                sig = f"signal {-code}"
            text = f"process killed by {sig} ({job.phase})"
        else:
            text = f"process exited with code {code} without a result ({job.phase})"
        tail = self._log_tail(job)
        return f"{text}: {tail}" if tail else text

    def _done(self, job, r):
        r.seconds = round(time.monotonic() - job.t0, 2)
        if not self.keep:
            shutil.rmtree(job.tmp, ignore_errors=True)
        if self.progress:
            self.progress(r)
        return r

    def _unview(self, text):
        """Messages name the files of the checkout, not of the temporary tree."""
        return re.sub(r"\S*/view/" + TOP + "/", str(self.suite.pkg) + "/", text or "")

    def _error_file(self, message):
        m = re.match(r"(\S+?\.mo)(?::\d+)?:", message or "")
        if not m:
            return ""
        try:
            return str(Path(m.group(1)).resolve().relative_to(self.suite.root))
        except ValueError:
            return ""

    # -- classification
    def _classify(self, job):
        t, b = job.test, job.build
        r = Result(t.name, t.should_pass, file=str(t.file.relative_to(self.suite.root)),
                   sections=" ".join(t.sections), stop_time=t.stop_time)
        if not b.get("ok"):
            r.phase = "export"
            r.error_class = b.get("error_class", "")
            r.message = self._unview(b.get("message", ""))
            r.where = b.get("where", "") if not b.get("export_error") else ""
            r.error_file = self._error_file(r.message)
            if t.should_pass:
                r.outcome = "refused" if r.error_class == "UnsupportedConstruct" else "error"
            else:
                r.outcome = "rejected" if b.get("export_error") else "crash"
            return r
        status = {}
        failures = []
        for ph in ("ME", "CS"):
            s = job.sims.get(ph)
            if s is None:
                status[ph] = ""
                continue
            if s.get("ok"):
                status[ph] = "ok"
                continue
            blob = " ".join([s.get("message", "")] + s.get("log", []))
            if "assert" in blob.lower():
                status[ph] = "assert"
            elif s.get("timeout"):
                status[ph] = "timeout"
            elif s.get("crash"):
                status[ph] = "crash"
            else:
                status[ph] = "error"
            failures.append((ph, s))
        r.me, r.cs = status["ME"], status["CS"]
        if not t.should_pass:
            r.outcome = "accepted"
            r.simulation = "ok" if not failures else ",".join(
                f"{ph}:{status[ph]}" for ph, _ in failures)
            return r
        if not failures and status["ME"] == "ok" and status["CS"] == "ok":
            r.outcome = "correct"
            return r
        asserting = [(ph, s) for ph, s in failures if status[ph] == "assert"]
        ph, s = (asserting or failures)[0]
        r.outcome = "wrong" if asserting else "error"
        r.phase = ph
        r.error_class = s.get("error_class", "")
        r.message = _sim_message(s, asserting=bool(asserting))
        return r


def _sim_message(s, asserting):
    """What the FMU said (its logged error, or its assert message) and the fmpy error."""
    log = s.get("log", [])
    if asserting:
        said = [ln for ln in log if "assert" in ln.lower()]
    else:
        said = [ln for ln in log if ln.startswith(("[Error]", "[Fatal]"))]
    exc = _first_line(s.get("message", ""))
    if not said:
        return exc
    text = re.sub(r"^\[\w+\] [\w.]*: ", "", _first_line(said[-1] if not asserting
                                                         else said[0]))
    # "fmi2GetReal: model error at t = 0.5: t = 0.5: <what>" -> "<what> (fmi2GetReal,
    # t = 0.5)": the reason first, so that equal reasons group together
    m = re.match(r"(fmi2\w+): model error at t = ([^:]+):\s*(?:t = [^:]+:\s*)?(.+)", text)
    if m:
        text = f"{m.group(3)} ({m.group(1)}, t = {m.group(2).strip()})"
    return f"{text} | {exc}" if exc and exc not in text else text


# =====================================================================  report
def group_key(message, width=60):
    """The message without its 'file:line:' prefix, cut to ``width`` characters."""
    m = re.sub(r"^(?:\S+?\.mo|<source>)(?::\d+)?:\s*", "", message or "")
    return m[:width]


def summarize(results, seconds=None, top=15, out=sys.stdout):
    by = {True: Counter(), False: Counter()}
    for r in results:
        by[r.should_pass][r.outcome] += 1
    n_t, n_f = sum(by[True].values()), sum(by[False].values())
    def p(*a):
        print(*a, file=out)

    head = f"{len(results)} tests ({n_t} shouldPass=true, {n_f} shouldPass=false)"
    if seconds is not None:
        head += f" in {seconds:.0f} s"
    p(head)
    p("  shouldPass=true : " + ", ".join(f"{o} {by[True][o]}" for o in TRUE_OUTCOMES))
    p("  shouldPass=false: " + ", ".join(f"{o} {by[False][o]}" for o in FALSE_OUTCOMES))
    bad = [r for r in results if r.should_pass and r.outcome != "correct"]
    if bad:
        p(f"\nMost frequent messages, shouldPass=true tests not correct (top {top}):")
        groups = Counter((r.error_class, group_key(r.message),
                          f"  [in {r.error_file}]" if r.error_file and r.error_file != r.file
                          else "") for r in bad)
        for (cls, key, elsewhere), k in groups.most_common(top):
            p(f"  {k:4d}  {cls:22s} {key}{elsewhere}")
    rej = Counter(r.error_class for r in results
                  if not r.should_pass and r.outcome == "rejected")
    if rej:
        p("\nshouldPass=false tests rejected, by exception: "
          + ", ".join(f"{c} {k}" for c, k in rej.most_common()))
    crash = [r for r in results if not r.should_pass and r.outcome == "crash"]
    if crash:
        p("\nshouldPass=false tests that crashed the exporter:")
        for r in crash:
            p(f"  {r.name}: {r.error_class} {group_key(r.message)} {r.where}")
    acc = [r for r in results if not r.should_pass and r.outcome == "accepted"]
    if acc:
        p("\nAccepted shouldPass=false tests, by package:")
        groups = defaultdict(list)
        for r in acc:
            pkg = ".".join(Path(r.file).parent.parts)       # the package of the test's file
            short = r.name.removeprefix(pkg + ".")
            groups[pkg.removeprefix(TOP + ".").removeprefix(TOP)].append(
                short + ("" if r.simulation == "ok" else f" [sim {r.simulation}]"))
        for pkg in sorted(groups, key=lambda g: (-len(groups[g]), g)):
            p(f"  {pkg} ({len(groups[pkg])}): {', '.join(sorted(groups[pkg]))}")
    return by


def counts(results):
    c = {"true": {o: 0 for o in TRUE_OUTCOMES}, "false": {o: 0 for o in FALSE_OUTCOMES}}
    for r in results:
        c["true" if r.should_pass else "false"][r.outcome] += 1
    return c


def _git_head(path):
    try:
        return subprocess.run(["git", "-C", str(path), "rev-parse", "HEAD"], text=True,
                              check=False, capture_output=True, timeout=10).stdout.strip()
    except Exception:
        return ""


def _git_dirty(path, sub):
    """Files under ``sub`` that differ from the commit (the run used them as they were)."""
    try:
        out = subprocess.run(["git", "-C", str(path), "status", "--porcelain", "--", sub],
                             text=True, check=False, capture_output=True,
                             timeout=10).stdout
    except Exception:
        return []
    return [ln[3:] for ln in out.splitlines() if ln.strip()]


def write_json(path, results, meta):
    data = dict(meta, counts=counts(results), tests=[asdict(r) for r in results])
    Path(path).write_text(json.dumps(data, indent=1) + "\n")


def write_csv(path, results):
    names = list(Result.__dataclass_fields__)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names)
        w.writeheader()
        for r in results:
            w.writerow(asdict(r))


# =====================================================================  command line
def _terminate(signum, frame):
    raise KeyboardInterrupt        # SIGTERM: stop the children, report the partial run


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite", help="checkout of modelica/Modelica-Compliance")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="tests run in parallel (default: number of CPUs)")
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="seconds per test, export and simulations together (default 60)")
    ap.add_argument("--only", action="append", default=[], metavar="SUBSTRING",
                    help="only tests whose class name contains SUBSTRING (repeatable)")
    ap.add_argument("--out", help="write the per-test table as JSON")
    ap.add_argument("--csv", help="write the per-test table as CSV")
    ap.add_argument("--load", choices=("isolated", "package"), default="isolated",
                    help="what build_fmu loads (see above; default isolated)")
    ap.add_argument("--top", type=int, default=15, help="message groups shown (15)")
    ap.add_argument("--workdir", help="parent of the temporary directories")
    ap.add_argument("--keep", action="store_true", help="keep the FMUs and logs")
    ap.add_argument("--memory-mb", type=int, default=4096,
                    help="address-space limit per child process, 0 = none (4096)")
    ap.add_argument("--exporter", metavar="DIR",
                    help="import pyharness from DIR (e.g. an export of another commit) "
                         "instead of this repository")
    ap.add_argument("--list", action="store_true", help="list the tests and stop")
    ap.add_argument("-q", "--quiet", action="store_true", help="no per-test progress")
    a = ap.parse_args(argv)
    if a.jobs < 1 or a.timeout <= 0:
        ap.error("--jobs and --timeout must be positive")
    if not Path(a.suite).exists():
        print(f"compliance: {a.suite}: no such directory", file=sys.stderr)
        return 2
    try:
        suite = Suite(a.suite)
    except (ValueError, OSError) as e:
        print(f"compliance: {e}", file=sys.stderr)
        return 2
    global EXPORTER
    if a.exporter:
        EXPORTER = Path(a.exporter).resolve()
        if not (EXPORTER / "pyharness" / "exporter" / "__init__.py").is_file():
            print(f"compliance: {a.exporter}: no pyharness/exporter in it (--exporter)",
                  file=sys.stderr)
            return 2
        sys.path.insert(0, str(EXPORTER))
    if a.workdir and not Path(a.workdir).is_dir():
        print(f"compliance: {a.workdir}: no such directory (--workdir)", file=sys.stderr)
        return 2
    for prob in suite.problems:
        print(f"warning: {prob}", file=sys.stderr)
    tests = [t for t in suite.tests if not a.only or any(s in t.name for s in a.only)]
    if not tests:
        print(f"compliance: no test of {suite.pkg} matches {a.only}", file=sys.stderr)
        return 2
    n_true = sum(t.should_pass for t in tests)
    print(f"{suite.pkg}: {len(tests)} tests ({n_true} shouldPass=true, "
          f"{len(tests) - n_true} shouldPass=false); jobs {a.jobs}, timeout {a.timeout:g} s, "
          f"load {a.load}", flush=True)
    if a.list:
        for t in tests:
            print(f"{t.name} shouldPass={str(t.should_pass).lower()} "
                  f"StopTime={t.stop_time}")
        return 0

    done = [0]

    def progress(r):
        done[0] += 1
        if not a.quiet:
            extra = f" {r.error_class}: {group_key(r.message, 100)}" if r.error_class else ""
            print(f"[{done[0]}/{len(tests)}] {r.outcome:8s} {r.seconds:6.1f}s {r.name}{extra}",
                  flush=True)

    # imported once here and inherited by the forked children: one version of the
    # exporter for the whole run even while its files are being edited
    import fmpy.simulation
    import fmpy.validation  # noqa: F401
    import pyharness
    import pyharness.exporter
    if Path(pyharness.__file__).resolve().parent != EXPORTER / "pyharness":
        print(f"compliance: pyharness was imported from {pyharness.__file__}, "
              f"not from {EXPORTER}", file=sys.stderr)
        return 2
    dirty = _git_dirty(EXPORTER, "pyharness")
    signal.signal(signal.SIGTERM, _terminate)
    t0 = time.monotonic()
    runner = Runner(suite, jobs=a.jobs, timeout=a.timeout, load=a.load, workdir=a.workdir,
                    keep=a.keep, memory_mb=a.memory_mb, progress=progress)
    results = runner.run(tests)
    results.sort(key=lambda r: r.name)
    seconds = time.monotonic() - t0
    print()
    if runner.interrupted:
        print(f"interrupted: {len(results)} of {len(tests)} tests were run")
    summarize(results, seconds, top=a.top)
    meta = {"suite": str(suite.root), "suite_commit": _git_head(suite.root),
            "exporter": str(EXPORTER), "exporter_commit": _git_head(EXPORTER),
            "exporter_modified_files": dirty, "interrupted": runner.interrupted,
            "load": a.load, "jobs": a.jobs,
            "timeout": a.timeout, "only": a.only, "seconds": round(seconds, 1)}
    if a.out:
        write_json(a.out, results, meta)
    if a.csv:
        write_csv(a.csv, results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
