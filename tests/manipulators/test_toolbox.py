"""The manipulator functions (Manipulators.Functions, exported in the bench FMUs) against the
Robotics Toolbox for Python at 200 random states per robot, and free motions of the exported
robots against scipy's solve_ivp on the toolbox's forward dynamics ``accel``.

Friction and motors: the toolbox's ``rne`` includes the armature inertia G^2 Jm qdd and the
motor friction (viscous G^2 B qd, Coulomb |G| Tc) by default, and so does ``rne`` of the model;
both are compared with everything included (the toolbox's defaults), and once more with the
friction removed on both sides (toolbox ``nofriction(coulomb=True, viscous=True)``, FMU B = Tc
= 0). ``inertia`` and ``gravload`` are friction-free by construction (zero velocity).
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from manipulators_helpers import (BENCHES, TOOLBOX, Bench, random_states, relative_error,
                                  simulate)

N_STATES = 200
SEED = 20261215
REL_TOL = 1e-9      # rne, inertia, gravload
FK_TOL = 1e-12      # fkine: metres (position), and the rotation's entries

ROBOTS = ["puma560", "scara", "planar2r"]
FIGURES = {}        # max errors, printed at the end (`pytest -s`) for the report


def _compare(name, fmi_type, robot, start_values=None):
    n = robot.n
    bench = Bench(BENCHES[name], n, fmi_type=fmi_type, start_values=start_values)
    err = {"rne": 0.0, "inertia": 0.0, "gravload": 0.0, "fkine_p": 0.0, "fkine_R": 0.0}
    try:
        for q, qd, qdd in zip(*random_states(robot, N_STATES, SEED)):
            out = bench.evaluate(q, qd, qdd)
            T = robot.fkine(q).A
            err["rne"] = max(err["rne"], relative_error(out["tau"], robot.rne(q, qd, qdd)))
            err["inertia"] = max(err["inertia"], relative_error(out["M"], robot.inertia(q)))
            err["gravload"] = max(err["gravload"], relative_error(out["tau_g"], robot.gravload(q)))
            err["fkine_p"] = max(err["fkine_p"], float(np.max(np.abs(out["T"][:3, 3] - T[:3, 3]))))
            err["fkine_R"] = max(err["fkine_R"], float(np.max(np.abs(out["T"][:3, :3] - T[:3, :3]))))
            assert np.allclose(out["T"][3], [0, 0, 0, 1], rtol=0, atol=0)
    finally:
        bench.close()
    return err


def _check(err):
    assert err["rne"] < REL_TOL, err
    assert err["inertia"] < REL_TOL, err
    assert err["gravload"] < REL_TOL, err
    assert err["fkine_p"] < FK_TOL, err
    assert err["fkine_R"] < FK_TOL, err


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
@pytest.mark.parametrize("name", ROBOTS)
def test_dynamics_and_kinematics_match_toolbox(name, fmi_type):
    robot = TOOLBOX[name]()
    err = _compare(name, fmi_type, robot)
    FIGURES[(name, fmi_type, "friction on")] = err
    print(f"\n{name} {fmi_type} (toolbox defaults, friction and armature included): "
          + ", ".join(f"{k} {v:.2e}" for k, v in err.items()))
    _check(err)


@pytest.mark.parametrize("name", ["puma560", "scara"])
def test_dynamics_without_friction_match_toolbox_nofriction(name):
    robot = TOOLBOX[name]().nofriction(coulomb=True, viscous=True)
    n = robot.n
    zero = {f"robot.B[{i}]": 0.0 for i in range(1, n + 1)}
    zero.update({f"robot.Tc[{i},{k}]": 0.0 for i in range(1, n + 1) for k in (1, 2)})
    err = _compare(name, "ModelExchange", robot, start_values=zero)
    FIGURES[(name, "ModelExchange", "friction off")] = err
    print(f"\n{name} friction off: " + ", ".join(f"{k} {v:.2e}" for k, v in err.items()))
    _check(err)


def test_friction_is_part_of_the_comparison():
    # The reference must see the friction the model has: at a state with nonzero velocity the
    # toolbox's rne with and without friction differ by far more than REL_TOL, so a model that
    # dropped (or doubled) friction would fail test_dynamics_and_kinematics_match_toolbox.
    robot = TOOLBOX["puma560"]()
    q, qd, qdd = (x[0] for x in random_states(robot, 1, SEED))
    with_f = robot.rne(q, qd, qdd)
    without = robot.nofriction(coulomb=True, viscous=True).rne(q, qd, qdd)
    assert relative_error(without, with_f) > 1e-3
    # and the armature inertia is in the toolbox's inertia matrix
    M = robot.inertia(q)
    robot_nojm = TOOLBOX["puma560"]()
    for link in robot_nojm.links:
        link.Jm = 0.0
    assert relative_error(robot_nojm.inertia(q), M) > 1e-2


# ---------------------------------------------------------------- free motions

SWING = {
    # name: (duration, q0, qd0); the benches' q_start/qd_start defaults
    "puma560": (1.0, [0, np.pi / 4, -np.pi, 0, np.pi / 4, 0], [0] * 6),
    "scara": (1.0, [0.3, -0.5, 0.05, 0.2], [1.5, -2, 0, 3]),
}


def _toolbox_motion(robot, q0, qd0, t):
    n = robot.n
    zero = np.zeros(n)

    def rhs(_, x):
        return np.r_[x[n:], robot.accel(x[:n], x[n:], zero)]

    sol = solve_ivp(rhs, (t[0], t[-1]), np.r_[q0, qd0], t_eval=t, method="DOP853",
                    rtol=1e-11, atol=1e-12)
    assert sol.success, sol.message
    return sol.y[:n].T


@pytest.mark.parametrize("fmi_type, tol", [("CoSimulation", 2e-6), ("ModelExchange", 2e-5)])
@pytest.mark.parametrize("name", ["puma560", "scara"])
def test_free_motion_matches_toolbox_accel(name, fmi_type, tol):
    # Coulomb friction is switched off on both sides (a discontinuity at qd = 0 that neither
    # integrator is asked to resolve); viscous friction and armature inertia stay in.
    robot = TOOLBOX[name]().nofriction(coulomb=True, viscous=False)
    n = robot.n
    stop, q0, qd0 = SWING[name]
    start = {f"robot.Tc[{i},{k}]": 0.0 for i in range(1, n + 1) for k in (1, 2)}
    outputs = [f"q_swing[{i}]" for i in range(1, n + 1)]
    r = simulate(BENCHES[name], outputs, fmi_type=fmi_type, start_values=start, stop_time=stop,
                 output_interval=1e-2, rtol=1e-9)
    got = np.column_stack([r[o] for o in outputs])
    ref = _toolbox_motion(robot, q0, qd0, r["time"])
    moved = np.max(np.abs(ref - ref[0]), axis=0)
    assert np.all(moved[:3] > 0.05), moved      # the first three joints move visibly
    err = float(np.max(np.abs(got - ref)))
    FIGURES[(name, fmi_type, "free motion")] = {"max |q - q_ref|": err}
    print(f"\n{name} {fmi_type} free motion: max |q - q_ref| = {err:.2e}")
    assert err < tol


# ---------------------------------------------------------------- the thesis's arm

SIG2 = ["M_arm[1,1]", "M_arm[1,2]", "M_arm[2,1]", "M_arm[2,2]", "h_arm[1]", "h_arm[2]",
        "M_rne[1,1]", "M_rne[1,2]", "M_rne[2,1]", "M_rne[2,2]", "h_rne[1]", "h_rne[2]",
        "q_arm[1]", "q_arm[2]", "q_swing[1]", "q_swing[2]"]


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_planar_instance_equals_arm2dof(fmi_type):
    # Along Arm2DOF's torque-driven motion (3 s, several radians), the DH model's M(q) and
    # h(q, qd) = rne(q, qd, 0) at Arm2DOF's state equal eqs 2.28-2.29 (viscous friction
    # included) to 1e-9 relative; the two arms integrated side by side stay together.
    r = simulate(BENCHES["planar2r"], SIG2, fmi_type=fmi_type, output_interval=1e-2, rtol=1e-10)
    M_arm = np.column_stack([r[f"M_arm[{i},{j}]"] for i in (1, 2) for j in (1, 2)])
    M_rne = np.column_stack([r[f"M_rne[{i},{j}]"] for i in (1, 2) for j in (1, 2)])
    h_arm = np.column_stack([r["h_arm[1]"], r["h_arm[2]"]])
    h_rne = np.column_stack([r["h_rne[1]"], r["h_rne[2]"]])
    assert np.ptp(r["q_arm[1]"]) > 1.0 and np.ptp(r["q_arm[2]"]) > 1.0
    eM = max(relative_error(a, b) for a, b in zip(M_rne, M_arm))
    eh = max(relative_error(a, b) for a, b in zip(h_rne, h_arm))
    eq = float(np.max(np.abs(np.column_stack([r["q_swing[1]"] - r["q_arm[1]"],
                                              r["q_swing[2]"] - r["q_arm[2]"]]))))
    FIGURES[("planar2r", fmi_type, "vs Arm2DOF")] = {"M": eM, "h": eh, "q": eq}
    print(f"\nPlanar2R vs Arm2DOF {fmi_type}: M {eM:.2e}, h {eh:.2e}, q {eq:.2e}")
    assert eM < 1e-9
    assert eh < 1e-9
    assert eq < 1e-6
