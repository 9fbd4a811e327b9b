"""``python -m pyharness thesis-table``: the thesis's numbers beside ours.

Simulates every scenario FMU once (through :func:`pyharness.runner.run_scenario`,
i.e. the scenario files of ``scenarios/``), extracts the numbers the thesis
quotes in sections 2.6, 3.1 and 3.2, and prints one row per number with the
columns scenario, quantity, thesis, ours, unit, note.

``--markdown --write docs/thesis_results.md`` writes the table included by
the README.

Definitions (ours):

* motor_step: values at t = 0.45 s (no load, settled) and t = 1 s (loaded).
* motor_pd_step: 2 % settling time = last time ``|theta_m - 1| > 0.02``
  (linearly interpolated), overshoot = ``max(theta_m) - 1``.
* arm_open_loop: joint torques at t = 0.5 s; the first minimum of q1 and the
  range of q1 from then to 200 s.
* arm scenarios: error ``e = qm_ref - qm`` of each motor angle. "hold" is
  the mean ``|e|`` over the second half of every complete hold phase, "move"
  the largest, over the complete move phases, of the mean ``|e|`` over the
  second half of the move's cruise (the worst move is the upward one, against
  gravity) -- :func:`pyharness.metrics.steady_state_errors`.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from .errors import FMUNotFoundError, UsageError

__all__ = ["Row", "SCENARIOS", "simulate", "compute_rows", "format_table",
           "settling_time", "hold_move_errors"]

SCENARIOS = ("motor_step", "motor_pd_step", "arm_open_loop", "arm_pd", "arm_ctc",
             "arm_ctc_ffc", "arm_ctc_ffc_structured", "arm_ctc_ffc_unstructured")
"""Scenario names (files ``scenarios/NAME.toml``) in the thesis's order."""

REPO = Path(__file__).resolve().parents[1]


@dataclasses.dataclass(frozen=True)
class Row:
    """One number: ``thesis`` is the thesis's text, ``ours`` a float."""

    scenario: str
    quantity: str
    thesis: str
    ours: float
    unit: str
    note: str = ""


# ------------------------------------------------------------------ simulation

def simulate(name, *, interface="cs", overrides=None, fmu_dir=None, scenario_dir=None,
             stop_time=None):
    """Run one scenario without writing results; returns the runner's Result.

    Parameters
    ----------
    name : str or Scenario
        A scenario name in ``scenario_dir`` (``"studies/NAME"`` for a file of a
        subfolder; the parameter sets are always those of ``scenario_dir``) or a
        loaded scenario.
    interface : {"cs", "me", None}
        FMI interface; None keeps the scenario's.
    overrides : mapping, optional
    fmu_dir, scenario_dir : path-like, optional
    stop_time : float, optional

    Raises
    ------
    FMUNotFoundError
        If the scenario's FMU is not built.
    """
    from . import scenarios as sc
    from .runner import run_scenario

    fdir = Path(fmu_dir or sc.DEFAULT_FMU_DIR)
    sdir = Path(scenario_dir or sc.DEFAULT_SCENARIO_DIR)
    sets = sc.load_parameter_sets(sdir)
    if isinstance(name, sc.Scenario):
        scen = name
    else:
        path = sdir / f"{name}.toml"
        scen = sc.load_scenario(path if path.is_file() else name, sdir, parameter_sets=sets)
    path = fdir / f"{scen.fmu}.fmu"
    if not path.is_file():
        raise FMUNotFoundError(f"{path} not found: build the FMUs first (`make fmus`)")
    if interface is not None and interface != scen.interface:
        scen = dataclasses.replace(scen, interface=interface)
    return run_scenario(scen, overrides=overrides, fmu_dir=fdir, write=False,
                        parameter_sets=sets, stop_time=stop_time)


# ------------------------------------------------------------------ numbers

def at(result, signal, t):
    """Linear interpolation of a recorded signal at time ``t``."""
    return float(np.interp(t, result.time, result[signal]))


def settling_time(t, y, final=1.0, band=0.02):
    """Last time at which ``|y - final| > band*|final|`` (interpolated); 0 if never."""
    t = np.asarray(t, dtype=float)
    dev = np.abs(np.asarray(y, dtype=float) - final) - band * abs(final)
    outside = np.flatnonzero(dev > 0)
    if len(outside) == 0:
        return 0.0
    k = outside[-1]
    if k == len(t) - 1:
        return math.inf
    return float(t[k] + dev[k] / (dev[k] - dev[k + 1]) * (t[k + 1] - t[k]))


def _trajectory(result):
    from .metrics import trajectory_from_parameters
    return trajectory_from_parameters(result.metadata["parameters"])


def hold_move_errors(result, motor):
    """``(hold, move)`` errors of motor 1 or 2 (see the module docstring)."""
    from .metrics import steady_state_errors
    e = result[f"qm{motor}_ref"] - result[f"qm{motor}"]
    hold, _, _, moves = steady_state_errors(result.time, e, _trajectory(result))
    return hold, max(p["error"] for p in moves)


def _max_err(result, motor, t0=-math.inf, t1=math.inf):
    sel = (result.time >= t0) & (result.time < t1)
    return float(np.max(np.abs(result[f"qm{motor}_ref"][sel] - result[f"qm{motor}"][sel])))


def compute_rows(run=None, *, fmu_dir=None):
    """Simulate every scenario and return the rows.

    ``run(name, **overrides) -> Result`` replaces :func:`simulate` (e.g. a
    cache shared with the tests).
    """
    if run is None:
        def run(name, **overrides):
            return simulate(name, overrides=overrides or None, fmu_dir=fmu_dir)

    def get(key, overrides=None):
        return run(key[0] if isinstance(key, tuple) else key, **(overrides or {}))

    rows = []
    add = rows.append

    r = get("motor_step")
    add(Row("motor_step", "no-load speed (t = 0.45 s)", "18.3", at(r, "w_m", 0.45), "rad/s",
            "steady state Km V/(R Bm + Kb Km) = 18.37"))
    add(Row("motor_step", "no-load current", "0.04", at(r, "i_a", 0.45), "A"))
    add(Row("motor_step", "loaded speed (t = 1 s)", "4.7", at(r, "w_m", 1.0), "rad/s",
            "gear ratio not in the thesis; 50:1 assumed (0.01 N.m on the rotor)"))
    add(Row("motor_step", "loaded current", "0.22", at(r, "i_a", 1.0), "A"))
    add(Row("motor_step", "motor torque, no load", "0.001-0.002", at(r, "tau_m", 0.45), "N.m",
            "the thesis quotes both 0.001 (fig 2.12 text) and 0.002 (sec 2.6)"))
    add(Row("motor_step", "motor torque, loaded", "0.01", at(r, "tau_m", 1.0), "N.m"))

    r = get("motor_pd_step")
    add(Row("motor_pd_step", "2 % settling time", "~20", 1e3 * settling_time(r.time,
                                                                            r["theta_m"]),
            "ms", "derivative on the measured speed only (ideal step, dref = 0): the PD "
                  "zero is not excited"))
    r2 = get(("motor_pd_step", "rise"), overrides={"ref_riseTime": 1e-4})
    add(Row("motor_pd_step", "2 % settling, ref_riseTime = 1e-4 s", "~20",
            1e3 * settling_time(r2.time, r2["theta_m"]), "ms",
            "derivative on the whole error (step's impulse kept): the thesis's loop"))
    add(Row("motor_pd_step", "overshoot", "none (spec 0.01 %)",
            100 * (float(np.max(r["theta_m"])) - 1.0), "%"))

    r = get("arm_open_loop")
    q1 = np.degrees(r["q1"])
    k = int(np.argmax(np.diff(q1) > 0))
    add(Row("arm_open_loop", "tau1 at t = 0.5 s", "5.2", at(r, "tau1", 0.5), "N.m"))
    add(Row("arm_open_loop", "tau2 at t = 0.5 s", "0.68", at(r, "tau2", 0.5), "N.m"))
    add(Row("arm_open_loop", "q1 first minimum", "-83.52", float(q1[k]), "deg"))
    add(Row("arm_open_loop", "time of that minimum", "22", float(r.time[k]), "s",
            "read off figure 2.13 by the thesis"))
    after = r.time >= r.time[k]
    add(Row("arm_open_loop", "q1 swing, upper end", "-66.2", float(q1[after].max()), "deg",
            "until 200 s"))
    add(Row("arm_open_loop", "q1 swing, lower end", "-83.52", float(q1[after].min()), "deg"))

    r = get("arm_pd")
    (h1, m1), (h2, m2) = hold_move_errors(r, 1), hold_move_errors(r, 2)
    add(Row("arm_pd", "error qm1, hold", "0.5", h1, "rad",
            "static: h1(q=0)/r1 * R/(Kp Km) = 0.469"))
    add(Row("arm_pd", "error qm2, hold", "0.03", h2, "rad",
            "static: h2(q=0)/r2 * R/(Kp Km) = 0.025"))
    add(Row("arm_pd", "error qm1, move (worst)", "0.5", m1, "rad",
            "thesis gives one number per motor"))
    add(Row("arm_pd", "error qm2, move (worst)", "0.03", m2, "rad",
            "the hold error plus the cruise lag 8.33/173 = 0.048 rad"))

    r = get("arm_ctc")
    (h1, m1), (h2, m2) = hold_move_errors(r, 1), hold_move_errors(r, 2)
    add(Row("arm_ctc", "error qm1, hold", "0", h1, "rad"))
    add(Row("arm_ctc", "error qm2, hold", "0", h2, "rad"))
    add(Row("arm_ctc", "error qm1, move", "0.05", m1, "rad",
            "cruise lag v/(Kp Km/(R Bm + Kb Km)) = 8.33/173; depends on our cruise speed"))
    add(Row("arm_ctc", "error qm2, move", "0.05", m2, "rad"))

    r = get("arm_ctc_ffc")
    add(Row("arm_ctc_ffc", "max |error qm1|", "0", _max_err(r, 1), "rad",
            "exact controller model: residual is solver error"))
    add(Row("arm_ctc_ffc", "max |error qm2|", "0", _max_err(r, 2), "rad"))

    r = get("arm_ctc_ffc_structured")
    (h1, m1), (h2, m2) = hold_move_errors(r, 1), hold_move_errors(r, 2)
    add(Row("arm_ctc_ffc_structured", "error qm1, hold", "0.5", h1, "rad",
            "static balance with Table 3.1 gives 0.399; the same formula gives the thesis's elbow 0.04"))
    add(Row("arm_ctc_ffc_structured", "error qm2, hold", "0.04", h2, "rad",
            "static balance: 0.0394"))
    add(Row("arm_ctc_ffc_structured", "error qm1, move (worst)", "0.5", m1, "rad",
            "hold + feed-forward velocity deficit 0.066 rad at our 8.33 rad/s"))
    add(Row("arm_ctc_ffc_structured", "error qm2, move (worst)", "0.12", m2, "rad",
            "0.12 would need a cruise of ~10 rad/s (trajectory not given)"))

    r = get("arm_ctc_ffc_unstructured")
    t0 = float(r.metadata["parameters"].get("dist_startTime", 5.0))
    add(Row("arm_ctc_ffc_unstructured", "max |error| before t = 5 s", "0",
            max(_max_err(r, 1, t1=t0), _max_err(r, 2, t1=t0)), "rad"))
    e = np.maximum(np.abs(r["qm1_ref"] - r["qm1"]), np.abs(r["qm2_ref"] - r["qm2"]))
    onset = float(r.time[np.argmax(e > 1e-3)]) if np.any(e > 1e-3) else math.nan
    add(Row("arm_ctc_ffc_unstructured", "errors appear at (|e| > 1 mrad)", "5", onset, "s"))
    sel = (r.time >= t0 + 0.45) & (r.time <= t0 + 0.9)
    for motor, formula in ((1, "2.5/90"), (2, "2/220")):
        err = float(np.mean(np.abs(r[f"qm{motor}_ref"][sel] - r[f"qm{motor}"][sel])))
        add(Row("arm_ctc_ffc_unstructured", f"error qm{motor}, hold after 5 s", "(not given)",
                err, "rad", f"static: {formula} * R/(Kp Km)"))
    return rows


# ------------------------------------------------------------------ output

def _fmt(x):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if x == 0 or (abs(x) < 1e-4):
        return f"{x:.1e}" if x != 0 else "0"
    return f"{x:.4g}"


def format_table(rows, markdown=False):
    """Plain-text or markdown table of ``rows``."""
    head = ("scenario", "quantity", "thesis", "ours", "unit", "note")
    body = [(r.scenario, r.quantity, r.thesis, _fmt(r.ours), r.unit, r.note) for r in rows]
    if markdown:
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"
                  for cells in body]
        return "\n".join(lines) + "\n"
    widths = [max(len(str(c[i])) for c in [head] + body) for i in range(len(head))]
    fmt = "  ".join(f"{{:{w}s}}" for w in widths)
    lines = [fmt.format(*head), fmt.format(*("-" * w for w in widths))]
    lines += [fmt.format(*cells).rstrip() for cells in body]
    return "\n".join(lines) + "\n"


MARKDOWN_HEADER = """# Thesis results: the thesis's numbers beside ours

Generated by `python -m pyharness thesis-table --markdown --write docs/thesis_results.md`
from the FMUs in `fmus/` (built-in exporter, co-simulation). Definitions of our numbers:
`pyharness/thesis_table.py`; the discrepancies are explained in `tests/scenarios/`.

"""


README_BEGIN = "<!-- thesis-table:begin (python -m pyharness thesis-table --update-readme) -->"
README_END = "<!-- thesis-table:end -->"


def update_readme(table_md, readme=None):
    """Replace the block between the README's thesis-table markers with ``table_md``.

    Parameters
    ----------
    table_md : str
        The markdown table (:func:`format_table` with ``markdown=True``).
    readme : path-like, optional
        Default: the repository's README.md.
    """
    path = Path(readme) if readme else REPO / "README.md"
    text = path.read_text()
    try:
        head, rest = text.split(README_BEGIN, 1)
        _, tail = rest.split(README_END, 1)
    except ValueError:
        raise UsageError(f"{path} has no '{README_BEGIN}' ... '{README_END}' block") from None
    path.write_text(f"{head}{README_BEGIN}\n{table_md}{README_END}{tail}")
