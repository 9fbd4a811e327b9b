"""The straight Cartesian lines of the PUMA 560 and the SCARA (Manipulators.Scenarios.<Robot>Line:
inverse kinematics in Modelica, Functions.cartesianToJoint) against the Robotics Toolbox: the
joint reference against the toolbox's ikine_LM and its forward kinematics at sample points,
the path a straight line, and computed torque tracking it (which needs the reference's joint
velocities and accelerations, J^-1 v and J^-1 (a - dJ/dt qd), to be right)."""

import numpy as np
import pytest

from pyharness import scenarios as sc
from pyharness.reference import manipulators as rm

from manipulators_helpers import simulate

# the lines as the scenario models state them (typed here, not read from the models)
CASES = {
    "puma560": ("ArmTracking_Manipulators_Scenarios_Puma560Line",
                [0, np.pi / 4, -np.pi, 0, np.pi / 4, 0], [-0.15, -0.2, -0.1], [1, 1, 1, 1, 1, 1]),
    "scara": ("ArmTracking_Manipulators_Scenarios_ScaraLine",
              [-0.6, 1.2, 0.05, 0], [-0.15, 0.2, -0.1], [1, 1, 1, 0, 0, 1]),
}
SAMPLES = [0.0, 1.3, 1.6, 2.0, 2.4, 3.0, 3.8, 4.4, 5.0]


def _run(robot_name, fmi_type="CoSimulation"):
    stem, q0, _, _ = CASES[robot_name]
    n = len(q0)
    out = [f"q_ref[{i}]" for i in range(1, n + 1)] + [f"e[{i}]" for i in range(1, n + 1)] + \
        [f"p_ref[{k}]" for k in (1, 2, 3)] + [f"e_p[{k}]" for k in (1, 2, 3)]
    return simulate(stem, out, fmi_type=fmi_type, stop_time=5.0, output_interval=0.01, rtol=1e-7)


def _at(r, name, n, times):
    idx = [int(np.argmin(np.abs(r["time"] - tt))) for tt in times]
    return np.column_stack([r[f"{name}[{i}]"][idx] for i in range(1, n + 1)])


@pytest.mark.parametrize("robot_name", list(CASES))
def test_line_reference_is_the_toolbox_inverse_kinematics(robot_name):
    stem, q0, delta, mask = CASES[robot_name]
    s = sc.load_scenario(f"{robot_name}_line")
    assert s.fmu == stem
    from spatialmath import SE3
    robot = rm.ROBOTS[robot_name]()
    for link in robot.links:
        if not link.isrevolute:
            link.qlim = [0.0, 0.3]          # the toolbox's ikine wants limits of a prismatic joint
    r = _run(robot_name)
    n = len(q0)
    q_ref, p_ref = _at(r, "q_ref", n, SAMPLES), _at(r, "p_ref", 3, SAMPLES)
    T0 = robot.fkine(q0)
    rows = np.array(mask, bool)
    for q, p in zip(q_ref, p_ref):
        # the line: p_ref - p0 along delta, between the two holds
        w = p - T0.t
        assert np.linalg.norm(np.cross(w, delta)) < 1e-12
        assert -1e-12 <= w @ delta / (np.array(delta) @ delta) <= 1 + 1e-12
        # forward kinematics of the reference hits the target pose on the solved rows
        T = robot.fkine(q)
        assert np.max(np.abs(T.t - p)) < 1e-9
        if rows[3:].all():
            assert np.max(np.abs(T.R - T0.R)) < 1e-9
        else:   # the SCARA: tool axis vertical, its rotation about z kept
            assert np.max(np.abs(T.R[:, 0] - T0.R[:, 0])) < 1e-9
        # the toolbox's own inverse kinematics from the same initial guess
        target = SE3.Rt(T0.R, p)
        sol = robot.ikine_LM(target, q0=q0, mask=mask, tol=1e-26, ilimit=200, slimit=1,
                             joint_limits=False)
        assert np.max(np.abs(sol.q - q)) < 1e-9
    # both holds are reached: the path parameter runs from 0 to 1
    reach = (p_ref - T0.t) @ delta / (np.array(delta) @ delta)
    assert reach.min() == pytest.approx(0.0, abs=1e-12) and reach.max() == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("fmi_type, tol", [("CoSimulation", 1e-7), ("ModelExchange", 2e-6)])
@pytest.mark.parametrize("robot_name", list(CASES))
def test_computed_torque_follows_the_line(robot_name, fmi_type, tol):
    # exact model: errors at solver accuracy in joint and Cartesian space; a wrong qd_ref or
    # qdd_ref (1 % of the line's 0.5 m/s2) would leave errors of ~1e-5 m with Kp = 400 1/s2
    n = len(CASES[robot_name][1])
    r = _run(robot_name, fmi_type)
    e = np.column_stack([r[f"e[{i}]"] for i in range(1, n + 1)])
    e_p = np.column_stack([r[f"e_p[{k}]"] for k in (1, 2, 3)])
    assert np.max(np.abs(e)) < tol and np.max(np.abs(e_p)) < tol
