"""The joint-space pick-and-place scenarios of the PUMA 560 and the SCARA (PD per joint,
computed torque) in Model Exchange and Co-Simulation against the scipy closed loop on the
Robotics Toolbox's dynamics (pyharness.reference.manipulators), the PD gains against their
design, and the behaviour that tells the controllers apart (PD sags under gravity, computed
torque with exact parameters tracks)."""

import numpy as np
import pytest

from pyharness import scenarios as sc
from pyharness.reference import manipulators as rm

from manipulators_helpers import simulate

MR, LR = 1.2 / 0.93, 0.30 / 0.15    # Table 3.1, link 2: accurate over inaccurate mass and length
CASES = {  # scenario: (FMU stem, robot, control, plant's (mass ratio, length ratio) or None)
    "puma560_pd": ("ArmTracking_Manipulators_Scenarios_Puma560PD", "puma560", "pd", None),
    "puma560_ctc": ("ArmTracking_Manipulators_Scenarios_Puma560CTC", "puma560", "ctc", None),
    "scara_pd": ("ArmTracking_Manipulators_Scenarios_ScaraPD", "scara", "pd", None),
    "scara_ctc": ("ArmTracking_Manipulators_Scenarios_ScaraCTC", "scara", "ctc", None),
    # structured case: the plant's masses and lengths scaled by Table 3.1's ratios, the
    # computed torque keeps the nominal model
    "puma560_ctc_structured": ("ArmTracking_Manipulators_Scenarios_Puma560CTC", "puma560", "ctc",
                               (MR, LR)),
    "scara_ctc_structured": ("ArmTracking_Manipulators_Scenarios_ScaraCTC", "scara", "ctc",
                             (MR, LR)),
    # unstructured case: exact copy, a disturbance step on every joint at t = 3 s
    "puma560_ctc_unstructured": ("ArmTracking_Manipulators_Scenarios_Puma560CTC", "puma560", "ctc",
                                 None),
    "scara_ctc_unstructured": ("ArmTracking_Manipulators_Scenarios_ScaraCTC", "scara", "ctc", None),
}
DISTURBANCE = {"puma560_ctc_unstructured": [2.5, 2.5, 2.5, 0.25, 0.25, 0.25],
               "scara_ctc_unstructured": [2.5, 2.0, 2.0, 0.25]}
DIST_START = 3.0
# The scenarios as the package documentation states them (typed here, not read from the models)
LEVELS = {"puma560": ([0, np.pi / 4, -np.pi, 0, np.pi / 4, 0], [0.8, -0.4, 0.6, 0.5, -0.5, 0.8]),
          "scara": ([0, 0, 0.05, 0], [1.0, -1.2, 0.1, 1.5])}
WN, ZETA = 20.0, 1.0
_REF = {}


def _design_gains(robot_name):
    robot = rm.ROBOTS[robot_name]()
    J = np.diag(robot.inertia(LEVELS[robot_name][0]))
    return J * WN ** 2, 2 * ZETA * WN * J


def _reference(name):
    if name not in _REF:
        _, robot_name, control, ratio = CASES[name]
        robot = rm.ROBOTS[robot_name]().nofriction(coulomb=True, viscous=False)
        Kp, Kd = _design_gains(robot_name) if control == "pd" else \
            ([WN ** 2] * robot.n, [2 * ZETA * WN] * robot.n)
        controller = None
        if ratio is not None:
            controller = robot
            robot = rm.scaled_body(rm.ROBOTS[robot_name]().nofriction(coulomb=True, viscous=False),
                                   *ratio)
        t = np.linspace(0.0, 5.0, 501)
        _REF[name] = t, rm.simulate_joint_space(robot, t, offset=LEVELS[robot_name][0],
                                                amplitude=LEVELS[robot_name][1], holdTime=1.0,
                                                moveTime=1.5, blendTime=0.3, control=control,
                                                Kp=Kp, Kd=Kd, controller=controller,
                                                dist_tau=DISTURBANCE.get(name),
                                                dist_startTime=DIST_START)
    return _REF[name]


@pytest.mark.parametrize("robot_name", ["puma560", "scara"])
def test_pd_gains_follow_the_design(robot_name):
    # Kp_j = J_j wn^2, Kd_j = 2 zeta wn J_j with J_j = M_jj(ref_offset) from the toolbox; the
    # model's literal gains are rounded to 5 significant digits.
    stem = CASES[f"{robot_name}_pd"][0]
    Kp, Kd = _design_gains(robot_name)
    from fmpy import read_model_description
    from manipulators_helpers import fmu_path
    md = read_model_description(str(fmu_path(stem)))
    start = {v.name: float(v.start) for v in md.modelVariables
             if v.start is not None and v.type == "Real"}
    got_p = np.array([start[f"pd_Kp[{i}]"] for i in range(1, len(Kp) + 1)])
    got_d = np.array([start[f"pd_Kd[{i}]"] for i in range(1, len(Kd) + 1)])
    assert np.allclose(got_p, Kp, rtol=1e-4) and np.allclose(got_d, Kd, rtol=1e-4)


@pytest.mark.parametrize("fmi_type, tol", [("CoSimulation", 1e-6), ("ModelExchange", 1e-5)])
@pytest.mark.parametrize("name", list(CASES))
def test_scenario_matches_toolbox_closed_loop(name, fmi_type, tol):
    stem, robot_name, control, ratio = CASES[name]
    n = len(LEVELS[robot_name][0])
    s = sc.load_scenario(name)
    mr, lr = ratio or (1.0, 1.0)
    assert s.fmu == stem
    assert dict(s.parameters).get("plant_mass_ratio", 1.0) == pytest.approx(mr, rel=1e-15)
    assert dict(s.parameters).get("plant_length_ratio", 1.0) == pytest.approx(lr, rel=1e-15)
    t, ref = _reference(name)
    outputs = [f"q[{i}]" for i in range(1, n + 1)] + [f"p_ee[{k}]" for k in (1, 2, 3)]
    start = {} if ratio is None else {"plant_mass_ratio": mr, "plant_length_ratio": lr}
    for i, v in enumerate(DISTURBANCE.get(name, []), start=1):
        start[f"dist_tau[{i}]"] = v
        assert s.parameters[f"dist_tau[{i}]"] == v
    r = simulate(stem, outputs, fmi_type=fmi_type, start_values=start, stop_time=s.stop_time,
                 output_interval=1e-2, rtol=s.relative_tolerance)
    # Model Exchange records the time event of the disturbance step twice (before and after):
    # keep the last sample at each grid time (the states are continuous there anyway)
    idx = np.searchsorted(r["time"], t + 1e-12, side="right") - 1
    assert np.allclose(r["time"][idx], t)
    q = np.column_stack([r[f"q[{i}]"][idx] for i in range(1, n + 1)])
    p = np.column_stack([r[f"p_ee[{k}]"][idx] for k in (1, 2, 3)])
    # the arm really moves: every joint travels its amplitude (PD adds its sag, up to 16 %)
    assert np.allclose(np.ptp(ref["q"], axis=0), np.abs(LEVELS[robot_name][1]), rtol=0.2)
    assert np.max(np.abs(q - ref["q"])) < tol
    assert np.max(np.abs(p - ref["p_ee"])) < tol


def test_pd_sags_under_gravity_and_computed_torque_does_not():
    # PUMA joint 2 at the end of the first hold (t = 1 s): PD settles where Kp e balances the
    # gravity load, e = g_2(q)/Kp_2 (toolbox gravload; the other joints' small errors change
    # g_2 by a little, hence 5 %); computed torque with exact parameters tracks to solver
    # accuracy.
    robot = rm.puma560()
    Kp, _ = _design_gains("puma560")
    pd = simulate(CASES["puma560_pd"][0], ["e[2]", "q[1]", "q[2]", "q[3]", "q[4]", "q[5]", "q[6]"],
                  fmi_type="CoSimulation", stop_time=1.0, output_interval=1e-2, rtol=1e-7)
    q_end = np.array([pd[f"q[{i}]"][-1] for i in range(1, 7)])
    expected = robot.gravload(q_end)[1] / Kp[1]
    assert abs(expected) > 5e-3                       # a visible sag, 1 cm at the wrist
    assert pd["e[2]"][-1] == pytest.approx(expected, rel=0.05)
    ctc = simulate(CASES["puma560_ctc"][0], [f"e[{i}]" for i in range(1, 7)],
                   fmi_type="CoSimulation", stop_time=5.0, output_interval=1e-2, rtol=1e-7)
    assert max(np.max(np.abs(ctc[f"e[{i}]"])) for i in range(1, 7)) < 1e-6


def test_structured_uncertainty_costs_computed_torque_its_accuracy():
    # the disturbance step moves the exactly compensated arm off its path by about
    # M^-1 tau_d / wn^2 (a stiff outer loop): millirad on the PUMA's joint 1, nothing before 3 s
    t, dist = _reference("puma560_ctc_unstructured")
    before = np.max(np.abs(dist["e"][t < DIST_START]))
    after = np.max(np.abs(dist["e"][t > DIST_START + 0.2, 0]))
    assert before < 1e-7 and after > 1e-4
    # with the nominal model of a heavier, longer plant, the computed torque under-compensates
    # gravity and inertia: the PUMA's shoulder (joint 2) error grows from 1e-9 to tens of
    # millirad (39 mrad measured), the loop staying stable (bounded well below 0.1 rad)
    t, ref = _reference("puma560_ctc_structured")
    _, exact = _reference("puma560_ctc")
    e2 = np.max(np.abs(ref["e"][:, 1]))
    assert np.max(np.abs(exact["e"])) < 1e-7 and 1e-2 < e2 < 0.1
    # and it is the plant that changed: the end effector of the longer arm reaches further
    assert np.linalg.norm(ref["p_ee"][0]) > 1.5 * np.linalg.norm(exact["p_ee"][0])
