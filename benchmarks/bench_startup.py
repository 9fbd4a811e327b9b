"""Start-up time of the command line: ``pyharness --help`` and ``pyharness list``.

Usage::

    python benchmarks/bench_startup.py [--repeat 7] [--against REV]

Runs each command ``--repeat`` times in a fresh interpreter (``python -m
pyharness ...`` with the checkout's folder as working directory, so that
checkout's package is the one imported) and prints the median and the
fastest wall time. With ``--against REV`` the same commands run on the tree
of an earlier revision (exported with ``git archive`` into a temporary
folder, sharing this checkout's ``fmus/``), printed side by side. The
``pyharness`` console script of the interpreter's environment is timed too
when it exists.

It is a script, not a timed test: the figures depend on the machine and its load.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
COMMANDS = (["--help"], ["list"])


def _time(cmd, cwd, repeat):
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="")
    subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, check=True)  # warm caches
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times)


def _export(rev, dest):
    """Write the tree of ``rev`` into ``dest`` (fmus/ shared with this checkout)."""
    with tempfile.TemporaryFile() as f:
        subprocess.run(["git", "archive", "--format=tar", rev], cwd=REPO, stdout=f,
                       check=True)
        f.seek(0)
        with tarfile.open(fileobj=f) as tar:
            tar.extractall(dest, filter="data")
    fmus = Path(dest) / "fmus"
    if fmus.exists():
        shutil.rmtree(fmus)
    fmus.symlink_to(REPO / "fmus", target_is_directory=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--against", default=None, metavar="REV",
                    help="also time this revision's tree (e.g. a commit before the change)")
    args = ap.parse_args(argv)

    trees = {"this checkout": REPO}
    tmp = None
    if args.against:
        tmp = tempfile.mkdtemp(prefix="bench_startup_")
        _export(args.against, tmp)
        trees = {args.against: Path(tmp), **trees}
    script = Path(sys.executable).parent / "pyharness"
    try:
        rows = []
        for c in COMMANDS:
            cells = []
            for tree in trees.values():
                cells.append(_time([sys.executable, "-m", "pyharness", *c], tree, args.repeat))
            if script.is_file():
                cells.append(_time([str(script), *c], Path.home(), args.repeat))
            rows.append((" ".join(["pyharness", *c]), cells))
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)

    heads = [f"python -m ({k})" for k in trees] + (
        [f"{script} (from ~)"] if script.is_file() else [])
    print(f"start-up wall time, median (fastest) of {args.repeat} runs [s]; "
          f"python {sys.version.split()[0]}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.2f}")
    width = max(len(h) for h in heads)
    print(f"{'command':20s}" + "".join(f"  {h:>{width}s}" for h in heads))
    for name, cells in rows:
        print(f"{name:20s}" + "".join(f"  {f'{m:.3f} ({lo:.3f})':>{width}s}"
                                      for m, lo in cells))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
