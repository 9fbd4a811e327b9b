"""``python -m pyharness table41``: Table 4.1 of the thesis with our rows beside it.

Every row is a scenario (``scenarios/NAME.toml``, or ``studies/NAME`` for the
files of ``scenarios/studies/``) run through :func:`pyharness.runner.run_scenario`
with its parameter sets, so the Table 3.1 values are typed once, in
``pyharness.reference.params``. The table is the list :data:`CONTROLLERS`:
adding a controller is one line naming its scenario.

The steady-state errors of Table 4.1 come from
:func:`pyharness.metrics.tracking_metrics`: per motor, the mean
``|qm_ref - qm|`` over the second half of every complete hold ("horizontal
part") and of every complete move cruise ("vertical part"), averaged over the
phases. The same runs are repeated on a second trajectory (amplitude and speed
changed, ``--amplitude``/``--move-time``) that no network was designed on.

Also printed: RMS error, peak error after the disturbance, and the RMS of each
PD output over the last second before the end (what the thesis's "PD outputs
decaying to" figures refer to).
"""

from __future__ import annotations

import math

import numpy as np


__all__ = ["THESIS_ROWS", "CONTROLLERS", "run_controller", "table_rows", "format_table", "main"]

THESIS_ROWS = {
    "arm_ctc_ffc_structured": (0.5, 0.5, 0.04, 0.12),
    "arm_fel": (0.04, 0.03, 0.005, 0.001),
    "arm_otc": (0.006, 0.006, 0.006, 0.006),
}
"""Thesis values (shoulder hold, shoulder move, elbow hold, elbow move) [rad] by scenario:
Table 4.1's two rows and the OTC text of section 4.4.1 ("approximately 0.006 rad for both
motors")."""

CONTROLLERS = (
    # (scenario, label): one line per controller
    ("arm_ctc_ffc_structured", "CTC + FFC, structured (Table 3.1)"),
    ("arm_ctc_ffc_unstructured", "CTC + FFC, unstructured (2.5 / 2 N.m at 5 s)"),
    ("arm_otc", "OTC thesis mode, structured + 2 N.m"),
    ("arm_fel", "FEL thesis mode, structured + 2 N.m"),
    ("arm_otc_online", "OTC online, structured + 2 N.m"),
    ("arm_fel_online", "FEL online, structured + 2 N.m"),
    ("studies/arm_otc_lm", "OTC thesis mode, Levenberg-Marquardt"),
    ("studies/arm_fel_lm", "FEL thesis mode, Levenberg-Marquardt"),
    ("studies/arm_otc_lm_online", "OTC online, Levenberg-Marquardt (mu >= 250)"),
    ("studies/arm_fel_lm_online", "FEL online, Levenberg-Marquardt (mu >= 10)"),
    ("arm_rct", "Reference compensation (Jung and Hsia), structured + 2 N.m"),
    ("arm_nnlewis", "Lewis neural controller, structured + 2 N.m"),
)
"""The rows of the table: a scenario name (a bare name also works: the label is then the
name) and its label."""

_NEEDED = ("qm1", "qm2", "qm1_ref", "qm2_ref", "u_pd1", "u_pd2")


def _entry(entry):
    return (entry, entry) if isinstance(entry, str) else tuple(entry)


def run_controller(scenario, overrides=None, *, fmu_dir=None, scenario_dir=None,
                   stop_time=None):
    """Run one controller's scenario and compute its Table 4.1 metrics.

    Parameters
    ----------
    scenario : str or Scenario
        A scenario name (``"arm_fel"``, ``"studies/arm_fel_lm"``) or a loaded scenario.
    overrides : mapping, optional
        Parameter values applied after the scenario's (``--set``).
    fmu_dir, scenario_dir : path-like, optional
        Default ``fmus/`` and ``scenarios/``.
    stop_time : float, optional
        Instead of the scenario's.

    Returns
    -------
    dict
        ``metrics`` (:class:`pyharness.metrics.TrackingMetrics`), ``pd_final``
        (RMS of ``u_pd1``, ``u_pd2`` over the last second), ``result`` (the runner's Result).

    Raises
    ------
    CheckError
        The scenario does not record the signals the table needs.
    """
    from .errors import CheckError
    from .metrics import tracking_metrics
    from .thesis_table import simulate

    res = simulate(scenario, overrides=overrides, fmu_dir=fmu_dir, scenario_dir=scenario_dir,
                   stop_time=stop_time, interface=None)
    missing = [n for n in _NEEDED if n not in res.signals]
    if missing:
        raise CheckError([f"Table 4.1 needs the signals {', '.join(missing)}"],
                         source=res.metadata.get("scenario_file") or res.name)
    m = tracking_metrics(res.time, res.signals, res.metadata["parameters"])
    last = res.time >= res.time[-1] - 1.0
    pd_final = tuple(float(np.sqrt(np.mean(res[k][last] ** 2))) for k in ("u_pd1", "u_pd2"))
    return {"metrics": m, "pd_final": pd_final, "result": res}


def table_rows(fmu_dir=None, trajectory=None, controllers=CONTROLLERS, scenario_dir=None):
    """Run every controller and collect one row each.

    Parameters
    ----------
    fmu_dir : path-like, optional
    trajectory : mapping, optional
        Extra ``ref_*`` parameter values (the generalisation trajectory).
    controllers : sequence
        As :data:`CONTROLLERS`: scenario names or ``(scenario, label)`` pairs.
    scenario_dir : path-like, optional

    Returns
    -------
    list of dict
        ``key`` (the scenario), ``label``, ``ours`` (4 steady-state errors), ``rms``,
        ``peak``, ``pd_final``, ``thesis`` (4 values or None), or ``error`` when the FMU
        is missing or the run fails.
    """
    from .errors import HarnessError

    rows = []
    for entry in controllers:
        key, label = _entry(entry)
        row = {"key": key, "label": label, "thesis": THESIS_ROWS.get(key) if not trajectory
               else None}
        try:
            out = run_controller(key, trajectory, fmu_dir=fmu_dir, scenario_dir=scenario_dir)
        except HarnessError as exc:  # a missing FMU or a diverging run is a row, not a crash
            row["error"] = " ".join(str(exc).split())[:160]
            rows.append(row)
            continue
        mm = out["metrics"].motors
        row["ours"] = (mm["qm1"].ss_hold, mm["qm1"].ss_move, mm["qm2"].ss_hold, mm["qm2"].ss_move)
        row["rms"] = (mm["qm1"].rms, mm["qm2"].rms)
        row["peak"] = (mm["qm1"].peak_after_disturbance, mm["qm2"].peak_after_disturbance)
        row["pd_final"] = out["pd_final"]
        rows.append(row)
    return rows


def _f(x):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.3g}"


def format_table(rows, title):
    """Plain-text table.

    Parameters
    ----------
    rows : list of dict
        From :func:`table_rows`.
    title : str

    Returns
    -------
    str
    """
    head = (f"{'controller':46s} {'':6s} {'sh hold':>8s} {'sh move':>8s} {'el hold':>8s} "
            f"{'el move':>8s} {'rms sh':>8s} {'rms el':>8s} {'peak sh':>8s} {'peak el':>8s} "
            f"{'PD sh V':>8s} {'PD el V':>8s}")
    lines = [title, head, "-" * len(head)]
    for r in rows:
        if r.get("thesis"):
            lines.append(f"{r['label']:46s} {'thesis':6s} " +
                         " ".join(f"{_f(v):>8s}" for v in r["thesis"]))
        if "error" in r:
            lines.append(f"{r['label']:46s} {'ours':6s} FAILED: {r['error']}")
            continue
        vals = [*r["ours"], *r["rms"], *r["peak"], *r["pd_final"]]
        lines.append(f"{r['label']:46s} {'ours':6s} " + " ".join(f"{_f(v):>8s}" for v in vals))
    return "\n".join(lines)


def main(fmu_dir=None, amplitude=20.0, move_time=1.0, hold_time=1.0):
    """Print Table 4.1 on the thesis trajectory and on the generalisation trajectory.

    Parameters
    ----------
    fmu_dir : path-like, optional
    amplitude, move_time, hold_time : float
        The second trajectory (motor-angle amplitude [rad], move and hold times [s]).

    Returns
    -------
    int
        Number of runs that failed.
    """
    rows = table_rows(fmu_dir)
    print(format_table(rows, "Table 4.1, thesis trajectory (0 <-> 10 rad, hold 1 s, move 1.5 s); "
                             "errors in rad, PD = RMS over the last second"))
    traj = {"ref_amplitude": amplitude, "ref_moveTime": move_time, "ref_holdTime": hold_time}
    rows2 = table_rows(fmu_dir, trajectory=traj)
    print()
    print(format_table(rows2, f"Generalisation (not in the thesis): amplitude {amplitude:g} rad, "
                              f"move {move_time:g} s, hold {hold_time:g} s"))
    print("\nsh/el = shoulder/elbow motor; hold/move = Table 4.1 horizontal/vertical part "
          "(mean |e| over the second half of each complete hold / move cruise); OTC thesis "
          "values from the text of section 4.4.1.")
    return sum("error" in r for r in rows + rows2)


if __name__ == "__main__":
    raise SystemExit(main())
