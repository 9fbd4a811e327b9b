"""``python -m pyharness table41``: Table 4.1 of the thesis with our rows beside it.

For every controller (computed torque + feed-forward under the structured and
under the unstructured uncertainty, OTC, FEL, OTC online, FEL online, and the
Levenberg-Marquardt forms of the four networks) the FMU
is simulated directly with fmpy and the steady-state errors of Table 4.1 are
computed with :func:`pyharness.metrics.tracking_metrics`: per motor, the mean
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
from pathlib import Path

import numpy as np


__all__ = ["THESIS_ROWS", "CONTROLLERS", "run_controller", "table_rows", "format_table", "main"]

THESIS_ROWS = {
    "ctc_ffc_structured": (0.5, 0.5, 0.04, 0.12),
    "fel": (0.04, 0.03, 0.005, 0.001),
    "otc": (0.006, 0.006, 0.006, 0.006),
}
"""Thesis values (shoulder hold, shoulder move, elbow hold, elbow move) [rad]: Table 4.1's two
rows and the OTC text of section 4.4.1 ("approximately 0.006 rad for both motors")."""

_ACCURATE = {"plant_R": 4, "plant_L": 2.4e-3, "plant_K": 0.053, "plant_Jm": 4.2e-6,
             "plant_Bm": 1e-3, "plant_a1": 0.35, "plant_a2": 0.30, "plant_m1": 2.3,
             "plant_m2": 1.2}

CONTROLLERS = [
    # (key, label, FMU stem, start values)
    ("ctc_ffc_structured", "CTC + FFC, structured (Table 3.1)", "ArmTracking_Scenarios_ArmCTCFFC",
     dict(_ACCURATE)),
    ("ctc_ffc_unstructured", "CTC + FFC, unstructured (2.5 / 2 N.m at 5 s)",
     "ArmTracking_Scenarios_ArmCTCFFC", {"dist_tau1": 2.5, "dist_tau2": 2.0, "dist_startTime": 5}),
    ("otc", "OTC thesis mode, structured + 2 N.m", "ArmTracking_Scenarios_ArmOTC", {}),
    ("fel", "FEL thesis mode, structured + 2 N.m", "ArmTracking_Scenarios_ArmFEL", {}),
    ("otc_online", "OTC online, structured + 2 N.m", "ArmTracking_Scenarios_ArmOTCOnline", {}),
    ("fel_online", "FEL online, structured + 2 N.m", "ArmTracking_Scenarios_ArmFELOnline", {}),
    ("otc_lm", "OTC thesis mode, Levenberg-Marquardt", "ArmTracking_Scenarios_ArmOTCLM", {}),
    ("fel_lm", "FEL thesis mode, Levenberg-Marquardt", "ArmTracking_Scenarios_ArmFELLM", {}),
    ("otc_lm_online", "OTC online, Levenberg-Marquardt (mu >= 250)",
     "ArmTracking_Scenarios_ArmOTCLM", {"nn_online": True}),
    ("fel_lm_online", "FEL online, Levenberg-Marquardt (mu >= 10)",
     "ArmTracking_Scenarios_ArmFELLM", {"nn_online": True}),
]
"""The controllers of the table; every run uses the FMU's own defaults plus these values."""


def _parameters(md, start):
    vals = {}
    for v in md.modelVariables:
        if v.causality == "parameter" and "." not in v.name and v.start is not None:
            try:
                vals[v.name] = float(v.start)
            except ValueError:
                pass
    vals.update(start)
    return vals


def run_controller(fmu, start=None, stop_time=10.0, output_interval=1e-3):
    """Simulate one arm FMU and compute its Table 4.1 metrics.

    Parameters
    ----------
    fmu : path-like
    start : mapping, optional
        Start values (parameters) applied to the FMU.
    stop_time, output_interval : float

    Returns
    -------
    dict
        ``metrics`` (:class:`pyharness.metrics.TrackingMetrics`), ``pd_final``
        (RMS of ``u_pd1``, ``u_pd2`` over the last second), ``result`` (fmpy record array).
    """
    import fmpy
    from fmpy import read_model_description

    from .metrics import tracking_metrics
    start = dict(start or {})
    md = read_model_description(str(fmu))
    names = {v.name for v in md.modelVariables}
    outs = [n for n in ("qm1", "qm2", "qm1_ref", "qm2_ref", "u_pd1", "u_pd2", "u_ff1", "u_ff2",
                        "nn_y1", "nn_y2", "nn_E") if n in names]
    r = fmpy.simulate_fmu(str(fmu), start_values=start, stop_time=stop_time,
                          output_interval=output_interval, output=outs)
    sig = {n: np.asarray(r[n]) for n in r.dtype.names}
    m = tracking_metrics(sig["time"], sig, _parameters(md, start))
    last = sig["time"] >= stop_time - 1.0
    pd_final = tuple(float(np.sqrt(np.mean(sig[k][last] ** 2))) for k in ("u_pd1", "u_pd2"))
    return {"metrics": m, "pd_final": pd_final, "result": r}


def table_rows(fmu_dir="fmus", trajectory=None, controllers=CONTROLLERS):
    """Run every controller and collect one row each.

    Parameters
    ----------
    fmu_dir : path-like
    trajectory : mapping, optional
        Extra ``ref_*`` start values (the generalisation trajectory).
    controllers : sequence
        As :data:`CONTROLLERS`.

    Returns
    -------
    list of dict
        ``key``, ``label``, ``ours`` (4 steady-state errors), ``rms``, ``peak``, ``pd_final``,
        ``thesis`` (4 values or None), or ``error`` when the FMU is missing or fails.
    """
    rows = []
    for key, label, stem, start in controllers:
        path = Path(fmu_dir) / f"{stem}.fmu"
        row = {"key": key, "label": label, "thesis": THESIS_ROWS.get(key) if not trajectory
               else None}
        if not path.is_file():
            row["error"] = f"{path} not built (make fmus)"
            rows.append(row)
            continue
        try:
            out = run_controller(path, {**start, **(trajectory or {})})
        except Exception as exc:  # a diverging run is a result of the table, not a crash
            row["error"] = " ".join(str(exc).split())[:120]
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
def main(fmu_dir="fmus", amplitude=20.0, move_time=1.0, hold_time=1.0):
    """Print Table 4.1 on the thesis trajectory and on the generalisation trajectory.

    Parameters
    ----------
    fmu_dir : path-like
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
