"""``python -m pyharness robot-table ROBOT``: a Table 4.1-style table of the n-joint robots.

For every scenario of the robot (PD per joint, computed torque exact / structured /
unstructured, and, driven by DC motors, CTC + FFC, PD on the motor angles alone, OTC and FEL,
each exact / structured / unstructured; the Cartesian line) the FMU is run
with the scenario's settings and, per joint, the tracking error e = q_ref - q is summarised over
the holds and over the moves of the pick-and-place pattern (hold, move, hold, move back; the
line's path parameter follows the same pattern): the largest |e| of each kind of phase, in rad
(mm for a prismatic joint), as the thesis's "horizontal" and "vertical" parts of Table 4.1.
"""

from __future__ import annotations

import numpy as np

__all__ = ["ROBOT_SCENARIOS", "phase_errors", "robot_rows", "format_table", "main"]

ROBOT_SCENARIOS = {
    robot: [f"{robot}_{case}" for case in ("pd", "ctc", "ctc_structured", "ctc_unstructured",
                                          "ctc_ffc", "ctc_ffc_structured",
                                          "ctc_ffc_unstructured",
                                          "motor_pd", "motor_pd_structured", "motor_pd_unstructured",
                                          "otc", "otc_structured", "otc_unstructured",
                                          "fel", "fel_structured", "fel_unstructured", "line")]
    for robot in ("puma560", "scara")}
"""The scenarios of each robot, in the table's order."""

PRISMATIC = {"puma560": (), "scara": (3,)}
"""Prismatic joints (1-based): their errors are printed in mm."""


def phase_errors(t, e, *, holdTime=1.0, moveTime=1.5, startTime=0.0):
    """Largest |e| per joint over the holds and over the moves of a pick-and-place pattern.

    Parameters
    ----------
    t : numpy.ndarray
        Time [s].
    e : numpy.ndarray
        Errors, len(t) x n.
    holdTime, moveTime, startTime : float
        Timing of the pattern (hold, move, hold, move back, period 2 (hold + move)).

    Returns
    -------
    hold, move : numpy.ndarray
        n values each.
    """
    t = np.asarray(t, float)
    e = np.abs(np.asarray(e, float))
    phase = np.mod(t - startTime, holdTime + moveTime)
    hold = phase < holdTime
    if not hold.any() or hold.all():
        raise ValueError("the run covers no hold or no move of the pattern")
    return e[hold].max(axis=0), e[~hold].max(axis=0)


def robot_rows(robot, *, fmu_dir=None, scenario_dir=None):
    """Run the robot's scenarios and summarise their errors.

    Returns
    -------
    list of (str, numpy.ndarray, numpy.ndarray)
        (scenario, hold errors, move errors) per scenario.
    """
    from .runner import run_scenario
    from .scenarios import load_named_scenario
    if robot not in ROBOT_SCENARIOS:
        raise ValueError(f"unknown robot {robot!r}: choose one of {', '.join(ROBOT_SCENARIOS)}")
    rows = []
    for name in ROBOT_SCENARIOS[robot]:
        s = load_named_scenario(name, scenario_dir)
        r = run_scenario(s, write=False, fmu_dir=fmu_dir, scenario_dir=scenario_dir)
        n = len([k for k in r.signals if k.startswith("e[")])
        e = np.column_stack([r.signals[f"e[{j}]"] for j in range(1, n + 1)])
        rows.append((name, *phase_errors(r.time, e)))
    return rows


def format_table(robot, rows):
    """Markdown table: one row per scenario, hold and move error per joint."""
    n = len(rows[0][1])
    scale = np.array([1e3 if j + 1 in PRISMATIC[robot] else 1.0 for j in range(n)])
    unit = ["mm" if j + 1 in PRISMATIC[robot] else "rad" for j in range(n)]
    head = "| scenario | " + " | ".join(f"j{j + 1} hold | j{j + 1} move" for j in range(n)) + " |"
    lines = [head, "|---|" + "---:|---:|" * n]
    for name, hold, move in rows:
        cells = [f"{h:.2e} | {m:.2e}" for h, m in zip(hold * scale, move * scale)]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("Largest |q_ref - q| over the holds and over the moves; units: "
                 + ", ".join(f"j{j + 1} {u}" for j, u in enumerate(unit)) + ".")
    return "\n".join(lines)


def main(robot, *, fmu_dir=None, write=None):
    """Print (and optionally write) the table of ``robot``; returns 0."""
    text = format_table(robot, robot_rows(robot, fmu_dir=fmu_dir))
    print(text)
    if write:
        from .results import atomic_write_text
        atomic_write_text(write, f"# Tracking errors of the {robot}\n\n{text}\n")
    return 0
