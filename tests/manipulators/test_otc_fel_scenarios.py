"""The thesis's OTC and FEL for n joints (Manipulators.Scenarios.<Robot>OTC, <Robot>FEL, section
4.4 with the network sized by the number of joints) on the PUMA 560 and the SCARA, in Co-Simulation
(the scenarios' interface) and Model Exchange, against PD on the motor angles alone on the same
plant (the scenarios <robot>_motor_pd*: the FEL model with its network frozen at zero output).
The scenario files are in scenarios/studies/: the regression's independent route (scipy on the
toolbox's dynamics) has no network yet, so they have no committed reference.

The claim tested is the thesis's (section 4.4.1: the OTC "is effectively capable of compensating
for both structured and unstructured uncertainties"; section 4.4.2 and Table 4.1: the FEL reduces
the hold errors by 87-99 %): with the network, the largest hold error of a joint is at most 0.9
times that of PD alone. It is asserted where it holds: FEL on every joint, hold and move, in
every case; OTC on the holds of every joint in the exact case and of the joints that play the
thesis arm's part (the gravity-loaded shoulder and elbow of the PUMA 560, joints 2 and 3; the
SCARA's planar arm, joints 1 and 2) in the structured case. Not claimed, as measured: OTC under
the disturbance step (unstructured case) holds joint 1 of both robots no better than PD alone
(ratios 1.08 and 0.94; the other joints 0.06-0.89), so there only "no more than 1.1 times PD
alone" is asserted; OTC's move errors are not claimed either: its teaching signal includes the
feed-forward voltage, which the network learns to cancel (README, issue 11: its move error tends
to u_ff/Kp).
"""

import numpy as np
import pytest

from pyharness import scenarios as sc
from pyharness.robot_table import phase_errors
from pyharness.runner import run_scenario

from manipulators_helpers import simulate

N_JOINTS = {"puma560": 6, "scara": 4}
THESIS_JOINTS = {"puma560": (2, 3), "scara": (1, 2)}   # 1-based
CASES = ("", "_structured", "_unstructured")
RATIO = 0.9
TOL_ME_CS = 1e-5   # rad (m): the errors themselves are 1e-6 to 5e-2
_RUNS = {}


def _errors(name, fmi_type):
    key = (name, fmi_type)
    if key not in _RUNS:
        s = sc.load_study_scenario(name)
        n = N_JOINTS[name.split("_")[0]]
        outs = [f"e[{j}]" for j in range(1, n + 1)]
        if fmi_type == "CoSimulation":
            r = run_scenario(s, write=False)   # parameter sets: those of scenarios/
            t, e = r.time, np.column_stack([r.signals[k] for k in outs])
        else:
            r = simulate(s.fmu, outs, fmi_type="ModelExchange", start_values=s.parameters,
                         stop_time=s.stop_time, output_interval=1e-3, rtol=1e-7)
            t, e = r["time"], np.column_stack([r[k] for k in outs])
        _RUNS[key] = t, e
    return _RUNS[key]


def _phases(name, fmi_type):
    return phase_errors(*_errors(name, fmi_type))


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("robot", list(N_JOINTS))
def test_fel_tracks_better_than_pd_alone(robot, case, fmi_type):
    pd_hold, pd_move = _phases(f"{robot}_motor_pd{case}", fmi_type)
    hold, move = _phases(f"{robot}_fel{case}", fmi_type)
    assert np.all(hold <= RATIO * pd_hold), (hold / pd_hold)
    assert np.all(move <= RATIO * pd_move), (move / pd_move)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("robot", list(N_JOINTS))
def test_otc_holds_better_than_pd_alone(robot, case, fmi_type):
    pd_hold, _ = _phases(f"{robot}_motor_pd{case}", fmi_type)
    hold, _ = _phases(f"{robot}_otc{case}", fmi_type)
    if case == "_unstructured":
        assert np.all(hold <= 1.1 * pd_hold), (hold / pd_hold)
        return
    joints = (np.array(THESIS_JOINTS[robot]) - 1 if case == "_structured"
              else np.arange(N_JOINTS[robot]))
    assert np.all(hold[joints] <= RATIO * pd_hold[joints]), (hold / pd_hold)


@pytest.mark.parametrize("ctl", ["otc", "fel"])
@pytest.mark.parametrize("robot", list(N_JOINTS))
def test_model_exchange_and_co_simulation_agree(robot, ctl):
    # the same model through fmpy's CVode (ME) and the FMU's own solver (CS), both at rtol 1e-7
    for case in CASES:
        t1, e1 = _errors(f"{robot}_{ctl}{case}", "CoSimulation")
        t2, e2 = _errors(f"{robot}_{ctl}{case}", "ModelExchange")
        e2 = np.column_stack([np.interp(t1, t2, e2[:, j]) for j in range(e2.shape[1])])
        assert np.max(np.abs(e1 - e2)) < TOL_ME_CS, (case, np.max(np.abs(e1 - e2), axis=0))
