"""Wall time of `make fmus` (every FMU of modelica/fmus.toml, forced) for this checkout and
for an earlier revision, measured alternately in one run and reported as a ratio.

Both builds use this venv; the earlier revision's exporter and Modelica sources come from a
temporary git worktree. Builds alternate (old, new, old, new, ...) so machine load affects
both alike; the best and the median of each are printed with their ratio.

    python benchmarks/bench_build.py [--rev REV] [--repeat N] [--jobs J]
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def build_time(tree: Path, out: Path, jobs: int) -> float:
    env = dict(os.environ, PYTHONPATH=str(tree))
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "pyharness", "fmus", "--force", "--out",
                           str(out), "--jobs", str(jobs)], cwd=tree, env=env,
                          capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if proc.returncode != 0:
        raise SystemExit(f"build failed in {tree}:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return dt


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rev", default="e901e08",
                    help="earlier revision to compare with (default: e901e08, before the "
                         "event-system work)")
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        old = Path(tmp) / "old"
        subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", str(old),
                        args.rev], check=True, capture_output=True)
        try:
            times = {"old": [], "new": []}
            for k in range(args.repeat):
                for label, tree in (("old", old), ("new", REPO)):
                    times[label].append(build_time(tree, Path(tmp) / f"fmus_{label}_{k}",
                                                   args.jobs))
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(old)],
                           capture_output=True)
    print(f"make fmus, forced, {args.jobs} jobs, {args.repeat} alternating rounds")
    for label, rev in (("old", args.rev), ("new", "this checkout")):
        ts = times[label]
        print(f"  {label} ({rev}): best {min(ts):.1f} s, median {statistics.median(ts):.1f} s")
    print(f"  ratio new/old: best {min(times['new']) / min(times['old']):.2f}, "
          f"median {statistics.median(times['new']) / statistics.median(times['old']):.2f}")


if __name__ == "__main__":
    main()
