"""Independent routes of the reference results: scipy equations and rumoca.

Part of :mod:`pyharness.regression` (which re-exports everything here).
"""

from __future__ import annotations

import json
import re
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from . import scenarios as _sc
from .errors import ReferenceRouteError
from .results import atomic_write_text, write_csv
from .tube import REFERENCE_DIR, ROUTES, TOLERANCE_FILE, load_config

__all__ = ["THIN_FRACTION", "modelica_defaults", "reference_parameters", "reference_scipy",
           "reference_rumoca", "thin", "make_reference"]

_MODELICA_DIR = _sc.REPO_ROOT / "modelica"

THIN_FRACTION = 0.1
"""Stored references reproduce the computed ones within this fraction of the tube."""


# ============================================================ reference routes

_PARAM_RE = re.compile(
    r"^\s*parameter\s+[\w.]+\s+(\w+)\s*=\s*([-+0-9.eE]+|true|false)\s*(?:\"|;)", re.M)


_ARRAY_PARAM_RE = re.compile(
    r"^\s*parameter\s+[\w.]+\s+(\w+)\[[^\]]*\]\s*(?:\([^)]*\))?\s*=\s*\{([-+0-9.eE,\s]+)\}\s*(?:\"|;)",
    re.M)


def _model_class(scenario) -> str:
    # FMU file stems are the class names with dots replaced by underscores
    cls = scenario.fmu.replace("_", ".")
    return cls


def _model_file(cls: str) -> Path:
    return _MODELICA_DIR.joinpath(*cls.split(".")).with_suffix(".mo")


def modelica_defaults(cls: str):
    """Top-level numeric parameter defaults of a Modelica class, read from its file.

    Parameters
    ----------
    cls : str
        Full class name, e.g. ``ArmTracking.Scenarios.ArmPD``.

    Returns
    -------
    dict of str to float or bool

    Raises
    ------
    ReferenceRouteError
        If the class file does not exist.
    """
    p = _model_file(cls)
    if not p.is_file():
        raise ReferenceRouteError(f"no Modelica file {p} for class {cls}")
    out = {}
    text = p.read_text()
    for name, value in _PARAM_RE.findall(text):
        out[name] = value == "true" if value in ("true", "false") else float(value)
    # vectors of literal numbers, as FMU variable names: name[1], name[2], ...
    for name, values in _ARRAY_PARAM_RE.findall(text):
        for i, value in enumerate(values.split(","), start=1):
            out[f"{name}[{i}]"] = float(value)
    return out


def reference_parameters(scenario, parameter_sets=None, scenario_dir=None):
    """Parameter values a reference of ``scenario`` is computed with.

    Parameters
    ----------
    scenario : Scenario
    parameter_sets : dict, optional
    scenario_dir : path-like, optional

    Returns
    -------
    dict
        The Modelica defaults overridden by the scenario's sets and values.
    """
    sets = parameter_sets or _sc.load_parameter_sets(scenario_dir)
    values = modelica_defaults(_model_class(scenario))
    resolved, _ = _sc.resolve_parameters(scenario, sets)
    values.update(resolved)
    return values


def _grid(scenario, interval):
    n = int(round((scenario.stop_time - scenario.start_time) / interval))
    return scenario.start_time + interval * np.arange(n + 1)


def _need_zero(p, names, route):
    nz = [n for n in names if p.get(n, 0.0) != 0.0]
    if nz:
        raise ReferenceRouteError(f"the {route} route does not model {', '.join(nz)} "
                                  f"(non-zero here); use --route rumoca")


def reference_scipy(scenario, params, t):
    """Reference signals of a motor or arm scenario from :mod:`pyharness.reference`.

    Parameters
    ----------
    scenario : Scenario
    params : mapping
        Top-level parameter values (see :func:`reference_parameters`).
    t : numpy.ndarray
        Output grid [s].

    Returns
    -------
    dict of str to numpy.ndarray
        Every signal this route can give, named as the scenario model's outputs.

    Raises
    ------
    ReferenceRouteError
        For a model the route does not cover or a parameter it does not model.
    """
    from .reference.closed_loop import simulate_arm_system, simulate_motor_pd_step
    from .reference.motor import simulate_motor
    from .reference.params import ArmParams, MotorParams
    from .reference.trajectory import PickAndPlace

    p = params
    if _model_class(scenario).startswith(_MANIPULATOR_SCENARIOS):
        return _reference_manipulator(scenario, p, t)
    cls = _model_class(scenario).rsplit(".", 1)[-1]
    motor = MotorParams(R=p["plant_R"], L=p["plant_L"], Kb=p["plant_K"], Km=p["plant_K"],
                        Jm=p["plant_Jm"], Bm=p["plant_Bm"])
    if cls == "MotorStep":
        if p["step_startTime"] != t[0]:
            raise ReferenceRouteError("the scipy route assumes the voltage step at t = 0")
        r, t_load, tau = p["plant_r"], p["load_startTime"], p["load_tau"]
        # the load step is a discontinuity: integrate up to it and restart from there
        # so the solver cannot smear it
        pre, post = t[t < t_load], t[t >= t_load]
        a = simulate_motor(motor, p["step_v"], np.r_[pre, t_load])
        x1 = (a["i"][-1], a["w"][-1], a["theta"][-1])
        b = simulate_motor(motor, p["step_v"], post if post[0] == t_load else np.r_[t_load, post],
                           tauL=tau / r, x0=x1)
        sl = slice(0, None) if post[0] == t_load else slice(1, None)
        out = {k: np.r_[a[k][:-1], b[k][sl]] for k in ("i", "w", "theta", "tau_m")}
        return {"theta_m": out["theta"], "w_m": out["w"], "i_a": out["i"],
                "tau_m": out["tau_m"], "v": np.full_like(t, p["step_v"]),
                "tau_L": np.where(t >= t_load, tau, 0.0)}
    if cls == "MotorPDStep":
        if p["ref_startTime"] != t[0] or p["ref_riseTime"] != 0:
            raise ReferenceRouteError("the scipy route assumes an ideal reference step at t = 0")
        # riseTime = 0: the step's derivative is zero, so the PD's derivative acts on the
        # measured speed only (no impulse)
        o = simulate_motor_pd_step(motor, p["pd_Kp"], p["pd_Kd"], t, amplitude=p["ref_height"],
                                   derivative_kick=False)
        return {"theta_m": o["theta"], "w_m": o["w"], "i_a": o["i"], "tau_m": motor.Km * o["i"],
                "v": o["v"], "theta_ref": np.full_like(t, p["ref_height"])}
    if cls not in ("ArmOpenLoop", "ArmPD", "ArmCTC", "ArmCTCFFC"):
        raise ReferenceRouteError(f"the scipy route has no equations for {cls}; "
                                  f"use --route rumoca")
    _need_zero(p, ("plant_b1", "plant_b2", "plant_tauC1", "plant_tauC2", "plant_mL"), "scipy")
    arm = ArmParams(a1=p["plant_a1"], a2=p["plant_a2"], m1=p["plant_m1"], m2=p["plant_m2"],
                    I1=p["plant_I1"], I2=p["plant_I2"], g=p["plant_g"])
    gears = (p["plant_r1"], p["plant_r2"])
    if cls == "ArmOpenLoop":
        if p["step_startTime"] != t[0]:
            raise ReferenceRouteError("the scipy route assumes the voltage steps at t = 0")
        o = simulate_arm_system(t, control="open_loop", motors=motor, arm=arm,
                                gear_ratios=gears, open_loop_voltage=p["step_v"])
        sig = {k: o[k] for k in ("q1", "q2", "qm1", "qm2", "v1", "v2", "tau1", "tau2",
                                 "x_ee", "y_ee")}
        return sig
    ref = PickAndPlace(offset=p["ref_offset"], amplitude=p["ref_amplitude"],
                       startTime=p["ref_startTime"], holdTime=p["ref_holdTime"],
                       moveTime=p["ref_moveTime"], blendTime=p["ref_blendTime"])
    kw = {}
    if cls in ("ArmCTC", "ArmCTCFFC"):
        if (p["ctrl_r1"], p["ctrl_r2"]) != gears:
            raise ReferenceRouteError("the scipy route assumes the computed torque uses the "
                                      "plant's gear ratios")
        kw["computed_torque"] = ArmParams(a1=p["ctrl_a1"], a2=p["ctrl_a2"], m1=p["ctrl_m1"],
                                          m2=p["ctrl_m2"], I1=p["ctrl_I1"], I2=p["ctrl_I2"],
                                          g=p["ctrl_g"])
    if cls == "ArmCTCFFC":
        kw["feed_forward"] = MotorParams(R=p["ctrl_R"], L=p["ctrl_L"], Kb=p["ctrl_K"],
                                         Km=p["ctrl_K"], Jm=p["ctrl_Jm"], Bm=p["ctrl_Bm"])
        kw["disturbance"] = {"start_time": p["dist_startTime"],
                             "tau": (p["dist_tau1"], p["dist_tau2"])}
        # the disturbance switches on in a step: keep the solver from stepping over it
        kw["max_step"] = 0.01
    o = simulate_arm_system(t, control="pd", motors=motor, arm=arm, gear_ratios=gears,
                            Kp=p["pd_Kp"], Kd=p["pd_Kd"], references=(ref, ref), **kw)
    names = {"q1": "q1", "q2": "q2", "qm1": "qm1", "qm2": "qm2", "qm1_ref": "qm1_ref",
             "qm2_ref": "qm2_ref", "v1": "v1", "v2": "v2", "u_pd1": "u_pd1",
             "u_pd2": "u_pd2", "tau1": "tau1", "tau2": "tau2", "x_ee": "x_ee",
             "y_ee": "y_ee"}
    if cls in ("ArmCTC", "ArmCTCFFC"):
        names.update(tau_ctc1="tau_ct1", tau_ctc2="tau_ct2")
    if cls == "ArmCTCFFC":
        names.update(u_ff1="v_ff1", u_ff2="v_ff2", tau_d1="tau_d1", tau_d2="tau_d2")
    out = {k: np.asarray(o[v], dtype=float) for k, v in names.items()}
    # The reference's tau_k is the torque the gear delivers (M qdd + h + tau_d); the
    # model's tau_k output is the arm's own M qdd + h, so the disturbance comes off.
    out["tau1"] = out["tau1"] - o["tau_d1"]
    out["tau2"] = out["tau2"] - o["tau_d2"]
    return out


_MANIPULATOR_SCENARIOS = "ArmTracking.Manipulators.Scenarios."


def _reference_manipulator(scenario, p, t):
    """Joint-space pick-and-place of Manipulators.Scenarios.<Robot><PD|CTC|CTCFFC>: the closed loop
    of :func:`pyharness.reference.manipulators.simulate_joint_space` on the Robotics
    Toolbox's dynamics (Coulomb friction off, as in the models)."""
    from .reference import manipulators as rm
    cls = _model_class(scenario).rsplit(".", 1)[-1]
    match = re.fullmatch(r"(Puma560|Scara)(PD|CTCFFC|CTC|Line)", cls)
    if match is None:
        raise ReferenceRouteError(f"the scipy route has no equations for {cls}")
    robot_name, control = match.groups()
    robot = rm.ROBOTS[robot_name.lower()]().nofriction(coulomb=True, viscous=False)
    n = robot.n

    def vec(name):
        try:
            return [p[f"{name}[{i}]"] for i in range(1, n + 1)]
        except KeyError as exc:
            raise ReferenceRouteError(f"no value for {exc.args[0]} of {cls}") from None

    if control == "CTCFFC":
        return _reference_ctc_ffc(robot_name.lower(), p, t, vec)
    if control == "Line":
        return _reference_line(robot_name.lower(), robot, p, t, vec)
    controller = None
    if control == "PD":
        Kp, Kd = vec("pd_Kp"), vec("pd_Kd")
    else:
        # structured case: the plant's masses and lengths scaled, the controller nominal
        Kp, Kd = [p["ctc_wn"] ** 2] * n, [2 * p["ctc_zeta"] * p["ctc_wn"]] * n
        controller = robot
        robot = rm.scaled_body(rm.ROBOTS[robot_name.lower()]().nofriction(
            coulomb=True, viscous=False), p["plant_mass_ratio"], p["plant_length_ratio"])
    o = rm.simulate_joint_space(robot, t, offset=vec("ref_offset"), amplitude=vec("ref_amplitude"),
                                holdTime=p["ref_holdTime"], moveTime=p["ref_moveTime"],
                                blendTime=p["ref_blendTime"], control=control.lower(), Kp=Kp, Kd=Kd,
                                controller=controller, dist_tau=vec("dist_tau"),
                                dist_startTime=p["dist_startTime"])
    out = {}
    for key in ("q", "q_ref", "e", "tau", "p_ee"):
        for i in range(o[key].shape[1]):
            out[f"{key}[{i + 1}]"] = o[key][:, i]
    d = vec("dist_tau")
    for i in range(n):
        out[f"tau_d[{i + 1}]"] = np.where(t >= p["dist_startTime"], d[i], 0.0)
    return out


def _reference_ctc_ffc(robot_name, p, t, vec):
    """Manipulators.Scenarios.<Robot>CTCFFC: :func:`pyharness.reference.manipulators.simulate_ctc_ffc`
    on the toolbox's dynamics, the plant's masses, lengths and motors scaled by the plant_*
    ratios, the controllers nominal."""
    from .reference import manipulators as rm

    def fresh():
        return rm.ROBOTS[robot_name]().nofriction(coulomb=True, viscous=False)
    nominal = fresh()
    Jm = [link.Jm for link in nominal.links]
    B = [link.B for link in nominal.links]
    plant = rm.scaled_body(fresh(), p["plant_mass_ratio"], p["plant_length_ratio"])
    for link in plant.links:
        link.Jm = link.Jm * p["plant_Jm_ratio"]
        link.B = link.B * p["plant_B_ratio"]
    R, L, K = vec("mot_R"), vec("mot_L"), vec("mot_K")
    o = rm.simulate_ctc_ffc(
        plant, t, offset=vec("ref_offset"), amplitude=vec("ref_amplitude"),
        holdTime=p["ref_holdTime"], moveTime=p["ref_moveTime"], blendTime=p["ref_blendTime"],
        R=np.multiply(R, p["plant_R_ratio"]), L=np.multiply(L, p["plant_L_ratio"]),
        K=np.multiply(K, p["plant_K_ratio"]), Kp_m=vec("pd_Kp"), Kd_m=vec("pd_Kd"),
        links=rm.links_only(fresh()), ffc={"R": R, "L": L, "K": K, "Jm": Jm, "B": B},
        dist_tau=vec("dist_tau"), dist_startTime=p["dist_startTime"])
    out = {}
    for key in ("q", "q_ref", "e", "tau", "tau_ctc", "v", "i_a", "p_ee"):
        for i in range(o[key].shape[1]):
            out[f"{key}[{i + 1}]"] = o[key][:, i]
    d = vec("dist_tau")
    for i in range(nominal.n):
        out[f"tau_d[{i + 1}]"] = np.where(t >= p["dist_startTime"], d[i], 0.0)
    return out


# task rows of the line scenarios' inverse kinematics (Sources.CartesianLine's mask in the
# models): the PUMA 560 its full pose, the SCARA its position and the rotation about z
_LINE_MASK = {"puma560": [1, 1, 1, 1, 1, 1], "scara": [1, 1, 1, 0, 0, 1]}


def _reference_line(robot_name, robot, p, t, vec):
    """Manipulators.Scenarios.<Robot>Line: computed torque with an exact copy on the joint
    reference of :func:`pyharness.reference.manipulators.line_reference` (the toolbox's
    kinematics)."""
    from .reference import manipulators as rm
    n = robot.n
    q_start, delta = vec("line_q_start"), [p[f"line_delta[{k}]"] for k in (1, 2, 3)]
    reference = rm.line_reference(robot, q_start, delta, _LINE_MASK[robot_name],
                                  p["ref_holdTime"], p["ref_moveTime"], p["ref_blendTime"])
    o = rm.simulate_joint_space(robot, t, offset=q_start, amplitude=None,
                                holdTime=p["ref_holdTime"], moveTime=p["ref_moveTime"],
                                blendTime=p["ref_blendTime"], control="ctc",
                                Kp=[p["ctc_wn"] ** 2] * n, Kd=[2 * p["ctc_zeta"] * p["ctc_wn"]] * n,
                                reference=reference)
    p_ref = np.array([reference(tt)[3] for tt in t])
    out = {}
    for key, value in (("q", o["q"]), ("q_ref", o["q_ref"]), ("e", o["e"]), ("tau", o["tau"]),
                       ("p_ee", o["p_ee"]), ("p_ref", p_ref), ("e_p", p_ref - o["p_ee"])):
        for i in range(value.shape[1]):
            out[f"{key}[{i + 1}]"] = value[:, i]
    return out


def reference_rumoca(scenario, params, t):
    """Reference signals from rumoca's simulation of the scenario's Modelica class.

    Parameters
    ----------
    scenario : Scenario
    params : mapping
        Top-level parameter values; every value differing from the class
        default is passed to ``Model.with_params``.
    t : numpy.ndarray
        Output grid [s] (uniform); rumoca's output is interpolated onto it.

    Returns
    -------
    dict of str to numpy.ndarray

    Raises
    ------
    ReferenceRouteError
        If rumoca is not installed or fails on the model.
    """
    try:
        import rumoca
    except ImportError:
        raise ReferenceRouteError("the rumoca route needs `pip install rumoca`") from None
    cls = _model_class(scenario)
    defaults = modelica_defaults(cls)
    changed = {k: v for k, v in params.items() if defaults.get(k) != v}
    # a fresh session per model: rumoca caches compiled classes per session
    session = rumoca.Session(roots=[str(_MODELICA_DIR)])
    try:
        model = session.load(str(_model_file(cls)), model=cls)
        if changed:
            model = model.with_params(**changed)
        dt = float(np.min(np.diff(t))) if len(t) > 1 else 1e-3
        res = model.simulate(t=(float(t[0]), float(t[-1])), dt=dt)
    except Exception as exc:  # rumoca raises its own hierarchy; report it as a route failure
        raise ReferenceRouteError(f"rumoca failed on {cls}: {type(exc).__name__}: {exc}") from exc
    tr = np.asarray(res.time, dtype=float)
    out = {}
    for name in scenario.signals:
        try:
            y = np.asarray(res[name], dtype=float)
        except (KeyError, ValueError):
            continue
        out[name] = np.interp(t, tr, y)
    return out


def thin(t, signals, eps):
    """Indices of samples that reproduce every signal by linear interpolation.

    A multi-signal Douglas-Peucker reduction: a sample is dropped when, for
    every signal, the chord between the kept neighbours passes within
    ``eps[name][i]`` of it. The first and last samples are always kept.

    Parameters
    ----------
    t : numpy.ndarray
    signals : mapping of str to numpy.ndarray
    eps : mapping of str to numpy.ndarray or float
        Allowed interpolation error per signal (pointwise or scalar).

    Returns
    -------
    numpy.ndarray
        Sorted indices of the kept samples.
    """
    n = len(t)
    if n <= 2:
        return np.arange(n)
    names = list(signals)
    ys = [np.asarray(signals[k], dtype=float) for k in names]
    es = [np.broadcast_to(np.asarray(eps[k], dtype=float), (n,)) for k in names]
    keep = np.zeros(n, dtype=bool)
    keep[[0, n - 1]] = True
    stack = [(0, n - 1)]
    while stack:
        a, b = stack.pop()
        if b - a < 2:
            continue
        tt = t[a + 1:b]
        w = (tt - t[a]) / (t[b] - t[a])
        worst, k_worst = 0.0, -1
        for y, e in zip(ys, es):
            chord = y[a] + w * (y[b] - y[a])
            ratio = np.abs(y[a + 1:b] - chord) / np.maximum(e[a + 1:b], 1e-300)
            k = int(np.argmax(ratio))
            if ratio[k] > worst:
                worst, k_worst = ratio[k], k
        if worst > 1.0:
            m = a + 1 + k_worst
            keep[m] = True
            stack.append((a, m))
            stack.append((m, b))
    return np.flatnonzero(keep)


def _versions(route):
    from .results import versions
    out = versions(["numpy", "scipy"] + (["rumoca"] if route == "rumoca" else []))
    out.pop("platform", None)
    return out


def make_reference(name, *, route=None, config=None, ref_dir=None, scenario_dir=None):
    """Compute and write the reference CSV and meta JSON of one scenario.

    Parameters
    ----------
    name : str
        Scenario name.
    route : {'scipy', 'rumoca'}, optional
        Default: the scenario's ``route`` in the tolerance file.
    config : RegressionConfig, optional
    ref_dir : path-like, optional
        Default :data:`REFERENCE_DIR`.
    scenario_dir : path-like, optional

    Returns
    -------
    Path
        The CSV written.

    Raises
    ------
    ReferenceRouteError
        If the route cannot produce every configured signal.
    """
    import time as _time
    config = config or load_config(None if ref_dir is None else Path(ref_dir) / TOLERANCE_FILE)
    sc_cfg = config.scenario(name)
    route = route or sc_cfg.route
    if route not in ROUTES:
        raise ReferenceRouteError(f"unknown route {route!r} (known: {', '.join(ROUTES)})")
    sdir = Path(scenario_dir or _sc.DEFAULT_SCENARIO_DIR)
    sets = _sc.load_parameter_sets(sdir)
    scenario = _sc.load_scenario(name, sdir, parameter_sets=sets)
    params = reference_parameters(scenario, sets)
    interval = sc_cfg.reference_interval or scenario.output_interval or 1e-3
    t = _grid(scenario, interval)
    t0 = _time.perf_counter()
    sig = (reference_scipy if route == "scipy" else reference_rumoca)(scenario, params, t)
    wall = _time.perf_counter() - t0
    missing = [s for s in sc_cfg.signals if s not in sig]
    if missing:
        raise ReferenceRouteError(f"route {route} gives no {missing} for scenario {name}")
    rdir = Path(ref_dir or REFERENCE_DIR)
    csv = rdir / f"{name}.csv"
    # Keep only the samples needed to reproduce every signal by linear interpolation
    # within a tenth of its tube: the tube then sees the reference as computed, and
    # the committed files stay small.
    eps = {k: THIN_FRACTION * (sc_cfg.tolerances[k].atol
                               + sc_cfg.tolerances[k].rtol * np.abs(sig[k]))
           for k in sc_cfg.signals}
    idx = thin(t, {k: sig[k] for k in sc_cfg.signals}, eps)
    write_csv(csv, t[idx], {k: sig[k][idx] for k in sc_cfg.signals}, names=sc_cfg.signals)
    meta = {
        "scenario": name,
        "route": route,
        "route_description": (
            "rumoca's own compilation and simulation of the Modelica class" if route != "scipy"
            else "scipy solve_ivp (DOP853) on the Robotics Toolbox's forward dynamics (accel) "
            "and rne, pyharness.reference.manipulators, independent of the Modelica sources"
            if _model_class(scenario).startswith(_MANIPULATOR_SCENARIOS) else
            "NumPy/scipy equations of pyharness.reference (solve_ivp, Radau), written from "
            "the thesis independently of the Modelica sources"),
        "model_class": _model_class(scenario),
        "command": f"python -m pyharness make-references {name} --route {route}",
        "signals": list(sc_cfg.signals),
        "interval": interval,
        "thinning": f"{len(idx)} of {len(t)} samples kept (linear interpolation within "
                    f"{THIN_FRACTION:g} of each signal's tolerance)",
        "stop_time": scenario.stop_time,
        "parameters": {k: params[k] for k in sorted(params)},
        "versions": _versions(route),
        "wall_time_s": round(wall, 3),
        "date_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
    }
    atomic_write_text(rdir / f"{name}.meta.json", json.dumps(meta, indent=2) + "\n")
    return csv


