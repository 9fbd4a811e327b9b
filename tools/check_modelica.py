"""Check the Modelica sources with rumoca, a front end independent of our exporter.

1. ``rumoca.validate`` parses every ``.mo`` file;
2. every model of ``modelica/fmus.toml`` is compiled (name resolution, types,
   equation count) by a rumoca session rooted at ``modelica/``.

So drift towards a dialect that only the project's exporter accepts is caught.
Exit code = number of problems.
"""

import sys
import tomllib
from pathlib import Path

import rumoca


def main(root="modelica"):
    root = Path(root)
    files = sorted(root.rglob("*.mo"))
    problems = 0
    for f in files:
        diags = rumoca.validate(str(f))
        if diags:
            problems += 1
            print(f"{f}: {diags}")
    models = tomllib.loads((root / "fmus.toml").read_text())["models"]
    for cls in models:
        session = rumoca.Session(roots=[str(root.resolve())])  # one per model: no cache clash
        rel = Path(*cls.split(".")).with_suffix(".mo")
        try:
            session.load(str((root / rel).resolve()), model=cls)
        except rumoca.RumocaError as exc:
            problems += 1
            print(f"{cls}: {str(exc).splitlines()[0]}")
    print(f"rumoca: {len(files)} files parsed, {len(models)} models compiled, "
          f"{problems} problems")
    return problems


if __name__ == "__main__":
    raise SystemExit(main(*sys.argv[1:]))
