"""The phase summary of the robot tables (pyharness.robot_table) on signals whose answer is
known, and the command's table layout."""

import numpy as np
import pytest

from pyharness import robot_table as rt


def test_phase_errors_split_holds_from_moves():
    # hold 1 s, move 1.5 s: the error is 1 + j on the holds and 10 (1 + j) on the moves of
    # joint j; the largest of each kind is returned per joint
    t = np.linspace(0.0, 5.0, 5001)
    phase = np.mod(t, 2.5)
    e = np.column_stack([np.where(phase < 1.0, 1.0 + j, -10.0 * (1 + j)) for j in range(3)])
    hold, move = rt.phase_errors(t, e)
    assert hold == pytest.approx([1, 2, 3]) and move == pytest.approx([10, 20, 30])
    hold, move = rt.phase_errors(t, e, holdTime=0.5, moveTime=2.0)   # another timing
    assert move == pytest.approx([10, 20, 30])


def test_phase_errors_refuse_a_run_without_moves():
    with pytest.raises(ValueError, match="no hold or no move"):
        rt.phase_errors(np.linspace(0, 0.9, 10), np.zeros((10, 2)))


def test_table_prints_prismatic_joints_in_mm():
    rows = [("scara_x", np.array([1e-3, 2e-3, 3e-3, 4e-3]), np.array([5e-3, 6e-3, 7e-3, 8e-3]))]
    text = rt.format_table("scara", rows)
    assert "| scara_x | 1.00e-03 | 5.00e-03 | 2.00e-03 | 6.00e-03 | 3.00e+00 | 7.00e+00 |" in text
    assert "j3 mm" in text and "j1 rad" in text
    with pytest.raises(ValueError, match="unknown robot"):
        rt.robot_rows("kuka")
