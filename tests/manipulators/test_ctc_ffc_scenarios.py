"""The PUMA 560 and the SCARA driven by DC motors under the thesis's CTC + FFC for n joints
(Manipulators.Scenarios.<Robot>CTCFFC: PD on the motor angles, computed torque of the links,
feed-forward of the motors, eq 3.10) in Model Exchange and Co-Simulation against the scipy
closed loop on the Robotics Toolbox's dynamics (pyharness.reference.manipulators), the PD
gains against their design, and the behaviour the thesis reports: exact models track,
structured and unstructured uncertainty do not."""

import numpy as np
import pytest

from pyharness import scenarios as sc
from pyharness.reference import manipulators as rm

from manipulators_helpers import simulate

STEMS = {"puma560": "ArmTracking_Manipulators_Scenarios_Puma560CTCFFC",
         "scara": "ArmTracking_Manipulators_Scenarios_ScaraCTCFFC"}
# The scenarios as the package documentation states them (typed here, not read from the models)
LEVELS = {"puma560": ([0, np.pi / 4, -np.pi, 0, np.pi / 4, 0], [0.8, -0.4, 0.6, 0.5, -0.5, 0.8]),
          "scara": ([0, 0, 0.05, 0], [1.0, -1.2, 0.1, 1.5])}
MOTORS = {  # R (Ohm), L (H), K (N.m/A): assumed values of the package documentation
    "puma560": ([1.6] * 3 + [3.9] * 3, [3.7e-3] * 3 + [1.2e-3] * 3, [0.26] * 3 + [0.09] * 3),
    "scara": ([1, 1, 2, 2], [1e-3] * 4, [0.1, 0.1, 0.05, 0.05])}
WN_M, ZETA = 100.0, 1.0
# Table 3.1: accurate over inaccurate (link 2; the motor)
STRUCTURED = {"plant_mass_ratio": 1.2 / 0.93, "plant_length_ratio": 0.30 / 0.15,
              "plant_R_ratio": 4 / 3.5, "plant_L_ratio": 2.4 / 1.3, "plant_K_ratio": 0.053 / 0.047,
              "plant_Jm_ratio": 4.2 / 3.3, "plant_B_ratio": 1e-3 / 1e-4}
DISTURBANCE = {"puma560": [2.5, 2.5, 2.5, 0.25, 0.25, 0.25], "scara": [2.5, 2.0, 2.0, 0.25]}
_REF = {}


def _gains(robot_name):
    robot = rm.ROBOTS[robot_name]()
    Jm = np.array([link.Jm for link in robot.links])
    B = np.array([link.B for link in robot.links])
    R, _, K = (np.array(a) for a in MOTORS[robot_name])
    return R * Jm * WN_M ** 2 / K, np.maximum(0.0, (2 * ZETA * WN_M * Jm - B - K ** 2 / R) * R / K)


def _reference(robot_name, case):
    key = (robot_name, case)
    if key not in _REF:
        def fresh():
            return rm.ROBOTS[robot_name]().nofriction(coulomb=True, viscous=False)
        nominal = fresh()
        ratios = STRUCTURED if case == "structured" else {k: 1.0 for k in STRUCTURED}
        plant = rm.scaled_body(fresh(), ratios["plant_mass_ratio"], ratios["plant_length_ratio"])
        for link in plant.links:
            link.Jm *= ratios["plant_Jm_ratio"]
            link.B *= ratios["plant_B_ratio"]
        R, L, K = (np.array(a) for a in MOTORS[robot_name])
        Kp, Kd = _gains(robot_name)
        t = np.linspace(0.0, 2.5, 126)
        _REF[key] = t, rm.simulate_ctc_ffc(
            plant, t, offset=LEVELS[robot_name][0], amplitude=LEVELS[robot_name][1], holdTime=1.0,
            moveTime=1.5, blendTime=0.3, R=R * ratios["plant_R_ratio"],
            L=L * ratios["plant_L_ratio"], K=K * ratios["plant_K_ratio"], Kp_m=Kp, Kd_m=Kd,
            links=rm.links_only(fresh()),
            ffc={"R": R, "L": L, "K": K, "Jm": [link.Jm for link in nominal.links],
                 "B": [link.B for link in nominal.links]},
            dist_tau=DISTURBANCE[robot_name] if case == "unstructured" else None,
            dist_startTime=3.0, rtol=1e-9, atol=1e-11)
    return _REF[key]


@pytest.mark.parametrize("robot_name", list(STEMS))
def test_motor_pd_gains_follow_the_design(robot_name):
    # Kp = R Jm wn^2/K, Kd = max(0, (2 zeta wn Jm - B - K^2/R) R/K) per motor (the rotor with
    # its back-EMF damping; the links are the computed torque's), rounded to 5 digits
    from fmpy import read_model_description
    from manipulators_helpers import fmu_path
    md = read_model_description(str(fmu_path(STEMS[robot_name])))
    start = {v.name: float(v.start) for v in md.modelVariables
             if v.start is not None and v.type == "Real"}
    Kp, Kd = _gains(robot_name)
    n = len(Kp)
    assert np.allclose([start[f"pd_Kp[{i}]"] for i in range(1, n + 1)], Kp, rtol=1e-4)
    assert np.allclose([start[f"pd_Kd[{i}]"] for i in range(1, n + 1)], Kd, rtol=2e-4, atol=1e-12)


@pytest.mark.parametrize("fmi_type, tol", [("CoSimulation", 1e-6), ("ModelExchange", 1e-5)])
@pytest.mark.parametrize("robot_name", list(STEMS))
def test_ctc_ffc_matches_toolbox_closed_loop(robot_name, fmi_type, tol):
    # exact models, the first hold and move (the stiff armature circuits make the explicit
    # reference slow; the regression compares all 5 s of every case with the scipy route)
    n = len(LEVELS[robot_name][0])
    t, ref = _reference(robot_name, "exact")
    outputs = [f"q[{i}]" for i in range(1, n + 1)] + [f"i_a[{i}]" for i in range(1, n + 1)]
    r = simulate(STEMS[robot_name], outputs, fmi_type=fmi_type, stop_time=t[-1],
                 output_interval=t[1] - t[0], rtol=1e-7)
    idx = np.searchsorted(r["time"], t + 1e-12, side="right") - 1
    assert np.allclose(r["time"][idx], t)
    q = np.column_stack([r[f"q[{i}]"][idx] for i in range(1, n + 1)])
    i_a = np.column_stack([r[f"i_a[{i}]"][idx] for i in range(1, n + 1)])
    assert np.allclose(np.ptp(ref["q"], axis=0), np.abs(LEVELS[robot_name][1]), rtol=1e-6)
    assert np.max(np.abs(q - ref["q"])) < tol
    assert np.max(np.abs(i_a - ref["i_a"])) < 1e-3 * np.max(np.abs(ref["i_a"]))
    # figure 3.13: with exact models the error is eliminated
    assert np.max(np.abs(ref["e"])) < 1e-7


@pytest.mark.parametrize("case", ["structured", "unstructured"])
@pytest.mark.parametrize("robot_name", list(STEMS))
def test_uncertainty_costs_ctc_ffc_its_accuracy(robot_name, case):
    # figures 3.14 and 3.16: the scenarios' parameters are Table 3.1's ratios and the
    # disturbance steps; the errors grow from 1e-10 to more than 0.1 mrad (0.1 mm), the
    # unstructured ones only after the step at 3 s
    name = f"{robot_name}_{'ctc_ffc'}_{case}"
    s = sc.load_scenario(name)
    assert s.fmu == STEMS[robot_name]
    start = dict(s.parameters)
    n = len(LEVELS[robot_name][0])
    if case == "structured":
        assert start == pytest.approx(STRUCTURED, rel=1e-15)
    else:
        assert [start[f"dist_tau[{i}]"] for i in range(1, n + 1)] == DISTURBANCE[robot_name]
    r = simulate(STEMS[robot_name], [f"e[{i}]" for i in range(1, n + 1)],
                 fmi_type="CoSimulation", start_values=start, stop_time=5.0,
                 output_interval=1e-2, rtol=1e-7)
    e = np.column_stack([r[f"e[{i}]"] for i in range(1, n + 1)])
    assert 1e-4 < np.max(np.abs(e)) < 0.5
    if case == "unstructured":
        assert np.max(np.abs(e[r["time"] < 3.0])) < 1e-8
