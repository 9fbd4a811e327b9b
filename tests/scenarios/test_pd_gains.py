"""The PD gains used by the scenarios against the Appendix B design."""

import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from pyharness.design.pd_rootlocus import design_pd
from pyharness.reference.params import MOTOR_NOMINAL
from pyharness.thesis_table import REPO

PD_FMUS = ("ArmTracking_Scenarios_MotorPDStep", "ArmTracking_Scenarios_ArmPD",
           "ArmTracking_Scenarios_ArmCTC", "ArmTracking_Scenarios_ArmCTCFFC")


def default(stem, name):
    path = REPO / "fmus" / f"{stem}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make fmus` first")
    with zipfile.ZipFile(path) as z:
        md = ET.fromstring(z.read("modelDescription.xml"))
    for sv in md.iter("ScalarVariable"):
        if sv.get("name") == name:
            return float(sv.find("Real").get("start"))
    raise KeyError(name)


@pytest.mark.parametrize("stem", PD_FMUS)
def test_scenario_gains_agree_with_root_locus_design(stem):
    kp, kd = default(stem, "pd_Kp"), default(stem, "pd_Kd")
    # Appendix B with the thesis's motor, ts = 20 ms and the thesis's rounded
    # damping ratio 0.95: a = 273.15, K = Kd = 0.034399, Kp = K a = 9.3961.
    d = design_pd(**MOTOR_NOMINAL.as_dict(), settling_time=0.02, damping_ratio=0.95)
    # The thesis prints K = 0.0345 (three digits, read from MATLAB's rlocus)
    # and Kp = 9.42 = 0.0345 x 273.14, the product of rounded values. The
    # exact design is 0.29 % (Kd) and 0.25 % (Kp) away: a little more than one
    # unit of K's third digit. Tolerance 0.5 % covers that rounding. It cannot
    # tell the rounded damping 0.95 from the exact 0.94646 (Kp = 9.467 lies
    # 0.49 % on the other side of 9.42: the thesis's number sits between the
    # two designs), but it rejects any other specification: ts = 19 ms moves
    # Kp by 5 %.
    assert kp == pytest.approx(d.Kp, rel=5e-3)
    assert kd == pytest.approx(d.Kd, rel=5e-3)
    other = design_pd(**MOTOR_NOMINAL.as_dict(), settling_time=0.019, damping_ratio=0.95)
    assert kp != pytest.approx(other.Kp, rel=5e-3)
    # the printed gains are consistent with each other: Kp = K a with the
    # thesis's a = 273.14 (to the rounding of 9.42, 0.05 %)
    assert kp == pytest.approx(kd * 273.14, rel=5e-4)
    # the closed loop with the FMU's gains has the designed dominant poles
    # -200 +/- 65.7j (eq. 3.1) within 2 % (the gains' rounding moves them 0.7 %)
    den = np.polyadd(d.den, np.polymul([kd, kp], d.num))
    poles = np.roots(den)
    dominant = poles[np.argmax(poles.imag)]
    assert dominant == pytest.approx(complex(-200.0, 65.74), rel=0.02)
