"""Plots: files produced, their count, and the data of known lines (Line2D, not pixels)."""
import json

import numpy as np
import pytest
from matplotlib.lines import Line2D

from pyharness import plots
from pyharness.reference.arm import forward_kinematics
from pyharness.reference.params import ARM_NOMINAL
from pyharness.regression import write_csv

T = np.linspace(0.0, 10.0, 1001)


@pytest.fixture(autouse=True)
def _close_figures():
    import matplotlib.pyplot as plt
    yield
    plt.close("all")

R1, R2 = 90.0, 220.0


def _arm_result(d, name="arm_syn", ffc=True):
    """A synthetic arm result with known signals (references ramp, motors lag)."""
    ref = 10 * np.clip(T / 5, 0, 1)
    sig = {"q1": (ref - 0.05) / R1, "q2": (ref - 0.05) / R2, "qm1": ref - 0.05,
           "qm2": ref - 0.05, "qm1_ref": ref, "qm2_ref": ref, "v1": 0.4 + 0 * T,
           "v2": 0.3 + 0 * T, "u_pd1": 0.4 + 0 * T, "u_pd2": 0.3 + 0 * T,
           "tau1": np.sin(T), "tau2": np.cos(T)}
    sig["x_ee"], sig["y_ee"] = forward_kinematics(np.vstack([sig["q1"], sig["q2"]]))
    if ffc:
        sig.update(tau_ctc1=0.01 * T, tau_ctc2=0.02 * T, u_ff1=0 * T, u_ff2=0 * T,
                   tau_d1=np.where(T >= 5, 2.5, 0.0), tau_d2=np.where(T >= 5, 2.0, 0.0))
    write_csv(d / f"{name}.csv", T, sig)
    params = {"plant_r1": R1, "plant_r2": R2, "pd_Kp": 9.42,
              **{f"plant_{k}": v for k, v in ARM_NOMINAL.as_dict().items()}}
    (d / f"{name}.json").write_text(json.dumps({"description": "synthetic",
                                                "parameters": params}))
    return sig


def _motor_result(d, name="motor_syn"):
    t = np.linspace(0, 0.1, 1001)
    sig = {"theta_m": 1 - np.exp(-t / 0.005), "w_m": np.exp(-t / 0.005) / 0.005,
           "i_a": 0.1 * np.exp(-t / 0.002), "tau_m": 0.0047 * np.exp(-t / 0.002),
           "v": 9.42 * np.exp(-t / 0.005), "theta_ref": np.ones_like(t)}
    write_csv(d / f"{name}.csv", t, sig)
    return t, sig


def _line(ax, label):
    for ln in ax.get_lines():
        if ln.get_label() == label:
            return ln
    raise AssertionError(f"no line {label!r}: {[x.get_label() for x in ax.get_lines()]}")


def test_arm_files_count_and_size(tmp_path):
    _arm_result(tmp_path)
    paths = plots.plot_scenario("arm_syn", tmp_path)
    assert sorted(p.name for p in paths) == sorted(
        f"arm_syn_{k}.png" for k in ("angles", "errors", "control", "torques",
                                      "disturbance", "ee3d"))
    for p in paths:
        assert p.parent == tmp_path / "plots" and p.stat().st_size > 10_000


def test_arm_without_ffc_has_no_disturbance_figure(tmp_path):
    _arm_result(tmp_path, "arm_pd_syn", ffc=False)
    names = {p.name for p in plots.plot_scenario("arm_pd_syn", tmp_path)}
    assert "arm_pd_syn_disturbance.png" not in names and len(names) == 5


def test_angle_and_error_lines_carry_the_data(tmp_path):
    sig = _arm_result(tmp_path)
    t, s, meta = plots.load_result("arm_syn", tmp_path)
    figs = plots.figures_for("arm_syn", t, s, meta)
    ax1 = figs["angles"].axes[0]
    ln = _line(ax1, "qm1 (motor 1)")
    assert isinstance(ln, Line2D)
    np.testing.assert_allclose(ln.get_xdata(), T)
    np.testing.assert_allclose(ln.get_ydata(), sig["qm1"])
    np.testing.assert_allclose(_line(ax1, "qm1_ref (reference)").get_ydata(), sig["qm1_ref"])
    assert ax1.get_xlim() == (0.0, 10.0)
    assert "[rad]" in ax1.get_ylabel()
    e = _line(figs["errors"].axes[1], "e2 = qm2_ref - qm2")
    np.testing.assert_allclose(e.get_ydata(), 0.05, atol=1e-9)
    d = figs["disturbance"].axes[0]
    assert d.get_ylim()[1] > 2.5 and d.get_ylim()[0] < 0


def test_ee3d_desired_path_is_forward_kinematics_of_the_references(tmp_path):
    sig = _arm_result(tmp_path)
    t, s, meta = plots.load_result("arm_syn", tmp_path)
    ax = plots.figures_for("arm_syn", t, s, meta)["ee3d"].axes[0]
    des = _line(ax, "desired (FK of references)")
    x, y, z = des.get_data_3d()
    xd, yd = forward_kinematics(np.vstack([sig["qm1_ref"] / R1, sig["qm2_ref"] / R2]))
    np.testing.assert_allclose(x, xd)
    np.testing.assert_allclose(y, yd)
    np.testing.assert_allclose(z, T)
    act = _line(ax, "actual end effector")
    np.testing.assert_allclose(act.get_data_3d()[0], sig["x_ee"], rtol=1e-9)
    assert ax.get_zlim() == pytest.approx((0.0, 10.0))
    assert "time" in ax.get_zlabel()


def test_motor_step_figures(tmp_path):
    t, sig = _motor_result(tmp_path)
    paths = plots.plot_scenario("motor_syn", tmp_path, tmp_path / "p")
    assert sorted(p.name for p in paths) == sorted(
        f"motor_syn_{k}.png" for k in ("angle", "speed", "current", "torque", "voltage"))
    figs = plots.figures_for("motor_syn", t, sig, {})
    ax = figs["angle"].axes[0]
    ln = _line(ax, "theta_m")
    np.testing.assert_allclose(ln.get_xdata(), 1e3 * t)          # milliseconds
    np.testing.assert_allclose(ln.get_ydata(), sig["theta_m"])
    assert ax.get_xlim() == pytest.approx((0.0, 100.0))
    tq = _line(figs["torque"].axes[0], "tau_m")
    np.testing.assert_allclose(tq.get_ydata(), 1e3 * sig["tau_m"])  # mN m


def test_gif_is_small_and_animated(tmp_path):
    from PIL import Image
    _arm_result(tmp_path)
    p = plots.animate_arm("arm_syn", tmp_path, duration=2.0, fps=10)
    assert p.name == "arm_syn_arm.gif" and 0 < p.stat().st_size < 2_000_000
    with Image.open(p) as im:
        assert im.n_frames == 20


def test_plot_cli_writes_pngs_and_gif(tmp_path, capsys):
    from pyharness.cli import main
    _arm_result(tmp_path)
    _motor_result(tmp_path)
    code = main(["plot", "--results", str(tmp_path), "--gif", "arm_syn"])
    assert code == 0
    out = sorted(p.name for p in (tmp_path / "plots").iterdir())
    assert len([n for n in out if n.endswith(".png")]) == 6 + 5
    assert "arm_syn_arm.gif" in out
    assert "12 files written" in capsys.readouterr().out


def test_unknown_result_is_an_error(tmp_path):
    with pytest.raises(plots.PlotError, match="no result"):
        plots.plot_scenario("nothing", tmp_path)


def test_real_results_produce_the_full_set(tmp_path):
    """Every scenario FMU run plotted: 6 figures per CTC+FFC arm scenario etc."""
    from pyharness import runner, scenarios as sc
    from pyharness.scenarios import REPO_ROOT
    fmu = REPO_ROOT / "fmus" / "ArmTracking_Scenarios_ArmCTCFFC.fmu"
    if not fmu.is_file():
        pytest.skip("fmus/ not built (run `make fmus`)")
    runner.run_scenario("arm_ctc_ffc_unstructured", out_dir=tmp_path)
    runner.run_scenario("arm_open_loop", out_dir=tmp_path)
    paths = plots.plot_all(None, tmp_path)
    names = sorted(p.name for p in paths)
    assert len([n for n in names if n.startswith("arm_ctc_ffc_unstructured_")
                and n.endswith(".png")]) == 6
    assert len([n for n in names if n.startswith("arm_open_loop_")]) == 3
    assert "arm_ctc_ffc_unstructured_arm.gif" in names
    gif = tmp_path / "plots" / "arm_ctc_ffc_unstructured_arm.gif"
    assert gif.stat().st_size < 2_000_000


def test_manipulator_result_gives_joint_figures_and_desired_path(tmp_path):
    # a synthetic SCARA result: the 3D view's desired path is the toolbox's forward
    # kinematics of q_ref (independent of the plotted p_ee, which is offset by 1 cm here)
    from pyharness.reference.manipulators import scara
    t = np.linspace(0.0, 2.0, 201)
    q_ref = np.column_stack([0.5 * t, -0.3 * t, 0.05 + 0.02 * t, t])
    robot = scara()
    p = np.array([robot.fkine(q).t for q in q_ref]) + 0.01
    sig = {}
    for j in range(4):
        sig[f"q[{j + 1}]"] = q_ref[:, j] - 0.001
        sig[f"q_ref[{j + 1}]"] = q_ref[:, j]
        sig[f"e[{j + 1}]"] = 0.001 + 0 * t
        sig[f"tau[{j + 1}]"] = np.sin(t + j)
    for k in range(3):
        sig[f"p_ee[{k + 1}]"] = p[:, k]
    write_csv(tmp_path / "scara_syn.csv", t, sig)
    (tmp_path / "scara_syn.json").write_text(json.dumps({
        "description": "synthetic", "fmu": {"model_name": "ArmTracking.Manipulators.Scenarios.ScaraPD"}}))
    paths = plots.plot_scenario("scara_syn", tmp_path, tmp_path / "out")
    assert sorted(x.name for x in paths) == ["scara_syn_angles.png", "scara_syn_ee3d.png",
                                             "scara_syn_errors.png", "scara_syn_torques.png"]
    figs = plots.figures_for("scara_syn", *plots.load_result("scara_syn", tmp_path))
    assert len(figs["angles"].axes) == 4
    lines = {ln.get_label(): ln for ln in figs["ee3d"].axes[0].get_lines()}
    desired = np.array(lines["desired (fkine of q_ref)"].get_data_3d()).T
    assert np.allclose(desired, p[:len(desired)] - 0.01, atol=1e-12)
    actual = np.array(lines["end-effector"].get_data_3d()).T
    assert np.allclose(actual, p, atol=1e-12)


def test_an_initial_torque_spike_is_kept_off_scale(tmp_path):
    # one t = 0 sample of -172 N.m (OTC's first step) must not flatten a +-1 N.m torque
    sig = _arm_result(tmp_path)
    sig["tau1"][0] = -172.0
    write_csv(tmp_path / "arm_syn.csv", T, sig)
    t, s, meta = plots.load_result("arm_syn", tmp_path)
    ax = plots.figures_for("arm_syn", t, s, meta)["torques"].axes[0]
    lo, hi = ax.get_ylim()
    assert -1.3 < lo < -1.0 and 1.0 < hi < 1.3  # the sine's +-1 with a margin
    notes = [c.get_text() for c in ax.texts]
    assert any("initial transient to -172 N m" in n for n in notes), notes
    # the data itself is untouched: the spike is still the first sample of the line
    assert _line(ax, "tau1 (shoulder)").get_ydata()[0] == -172.0


def test_no_spike_no_rescaling(tmp_path):
    _arm_result(tmp_path)
    t, s, meta = plots.load_result("arm_syn", tmp_path)
    ax = plots.figures_for("arm_syn", t, s, meta)["torques"].axes[0]
    assert not ax.texts
    lo, hi = ax.get_ylim()
    assert lo <= -1.0 and hi >= 1.0


def test_open_loop_angles_in_two_panels_as_figures_2_13_and_2_14(tmp_path):
    # the elbow turns hundreds of degrees, the shoulder swings within 90: one panel each
    q1, q2 = -1.4 * (1 - np.exp(-T)), 0.8 * T
    sig = {"q1": q1, "q2": q2, "qm1_ref": 0 * T, "qm2_ref": 0 * T, "tau1": 0 * T,
           "tau2": 0 * T}
    sig["x_ee"], sig["y_ee"] = forward_kinematics(np.vstack([q1, q2]))
    write_csv(tmp_path / "ol.csv", T, sig)
    t, s, meta = plots.load_result("ol", tmp_path)
    ax1, ax2 = plots.figures_for("ol", t, s, meta)["angles"].axes
    np.testing.assert_allclose(_line(ax1, "q1 (shoulder; thesis figure 2.13)").get_ydata(),
                               np.degrees(q1))
    np.testing.assert_allclose(_line(ax2, "q2 (elbow; thesis figure 2.14)").get_ydata(),
                               np.degrees(q2))
    assert ax1.get_ylim()[1] - ax1.get_ylim()[0] < 100  # not the elbow's 460 degrees


def test_a_run_written_as_parquet_only_is_plotted(tmp_path):
    """`run --format parquet` writes no CSV; `plot` reads the Parquet table."""
    from pyharness.results import Result, write_results
    sig = _arm_result(tmp_path, "arm_csv")
    meta = json.loads((tmp_path / "arm_csv.json").read_text())
    write_results(Result("arm_pq", T, sig, meta), tmp_path / "pq", formats=("parquet",))
    assert not (tmp_path / "pq" / "arm_pq.csv").exists()
    t, s, m = plots.load_result("arm_pq", tmp_path / "pq")
    np.testing.assert_array_equal(s["qm1"], sig["qm1"])
    paths = plots.plot_scenario("arm_pq", tmp_path / "pq", tmp_path / "out")
    assert "arm_pq_angles.png" in {p.name for p in paths}
