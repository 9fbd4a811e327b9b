"""Issue 9, point 6: the 100 ms zoom, the network figure, figures 4.10-4.11, the x-y path
with the Cartesian error, titles that fit, the GIF made by `plot NAME`.

References: closed forms (an exponential's 2 % settling time tau ln 50; the total disturbance
of a computed-torque controller with an exact model is zero) and the data put into the
synthetic results; line data are checked, not pixels.
"""
import json
import math

import numpy as np
import pytest

from pyharness import plots, thesis_figures as tf
from pyharness.reference.arm import forward_kinematics
from pyharness.reference.params import ARM_NOMINAL
from pyharness.regression import write_csv

R1, R2 = 90.0, 220.0
T = np.linspace(0.0, 10.0, 10001)


@pytest.fixture(autouse=True)
def _close_figures():
    import matplotlib.pyplot as plt
    yield
    plt.close("all")


def _line(ax, start):
    for ln in ax.get_lines():
        if str(ln.get_label()).startswith(start):
            return ln
    raise AssertionError(f"no line {start!r}: {[x.get_label() for x in ax.get_lines()]}")


def _net_result(d, name, kind="fel", tau=0.005, description="synthetic"):
    """An arm result with a network: PD outputs decaying as exp(-t/tau) to 0.36 / 0.042 V."""
    ref = 10 * np.clip(T / 5, 0, 1)
    dec = np.exp(-T / tau)
    sig = {"q1": (ref - 0.05) / R1, "q2": (ref - 0.05) / R2, "qm1": ref - 0.05,
           "qm2": ref - 0.05, "qm1_ref": ref, "qm2_ref": ref, "v1": 0 * T, "v2": 0 * T,
           "u_pd1": 0.36 + 2 * dec, "u_pd2": 0.042 + dec, "tau1": np.sin(T),
           "tau2": np.cos(T), "tau_d1": np.where(T >= 5, 2.0, 0.0),
           "tau_d2": np.where(T >= 5, 2.0, 0.0), "nn_y1": 0.1 * T, "nn_y2": -0.1 * T,
           "nn_E": dec ** 2}
    sig["x_ee"], sig["y_ee"] = forward_kinematics(np.vstack([sig["q1"], sig["q2"]]))
    if kind == "otc":
        sig.update(u_ff1=0 * T, u_ff2=0 * T, tau_ctc1=0 * T, tau_ctc2=0 * T)
    write_csv(d / f"{name}.csv", T, sig)
    params = {"plant_r1": R1, "plant_r2": R2, "pd_Kp": 9.42, "dist_startTime": 5.0,
              **{f"plant_{k}": v for k, v in ARM_NOMINAL.as_dict().items()}}
    (d / f"{name}.json").write_text(json.dumps({"description": description,
                                                "parameters": params,
                                                "units": {"nn_y1": "V", "nn_E": "V2"}}))
    return sig


def test_decay_time_of_an_exponential_is_tau_ln_50():
    t = np.linspace(0, 0.1, 100001)
    assert tf.decay_time(t, 3 + 2 * np.exp(-t / 0.005)) == pytest.approx(0.005 * math.log(50),
                                                                          rel=1e-4)
    assert tf.settling_time(t, np.ones_like(t), 1.0, 0.02) == 0.0


def test_zoom_marks_the_thesis_time_and_ours(tmp_path):
    sig = _net_result(tmp_path, "fel_syn")
    t, s, meta = plots.load_result("fel_syn", tmp_path)
    figs = plots.figures_for("fel_syn", t, s, meta)
    assert {"zoom", "network"} <= set(figs)
    ax = figs["zoom"].axes[0]
    assert ax.get_xlim() == pytest.approx((0.0, 100.0))
    ours = _line(ax, "u_pd1 (ours)")
    keep = T <= 0.1
    np.testing.assert_allclose(ours.get_xdata(), 1e3 * T[keep])
    np.testing.assert_allclose(ours.get_ydata(), sig["u_pd1"][keep])
    assert _line(ax, "thesis: within 77 ms").get_xdata()[0] == pytest.approx(77.0)
    assert _line(ax, "thesis: reaches 0.36 V").get_ydata()[0] == pytest.approx(0.36)
    # exp(-t/5 ms) settles (2 % of its decay) at 5 ms ln 50 = 19.6 ms; 1 ms samples
    settled = _line(ax, "ours: 2 % settled").get_xdata()[0]
    assert settled == pytest.approx(5 * math.log(50), abs=1.0)
    assert _line(figs["zoom"].axes[1], "thesis: reaches 0.042 V").get_ydata()[0] == 0.042


def test_otc_zoom_is_of_the_pd_plus_feed_forward_sum(tmp_path):
    _net_result(tmp_path, "otc_syn", kind="otc")
    t, s, meta = plots.load_result("otc_syn", tmp_path)
    ax = tf.zoom_figure("otc_syn", t, s, meta).axes[0]
    _line(ax, "u_pd1 + u_ff1 (ours)")
    assert _line(ax, "thesis: within 9 ms").get_xdata()[0] == pytest.approx(9.0)


def test_no_zoom_or_network_figure_without_a_network(tmp_path):
    _net_result(tmp_path, "x")
    t, s, meta = plots.load_result("x", tmp_path)
    for k in ("nn_y1", "nn_y2", "nn_E"):
        s.pop(k)
    assert tf.zoom_figure("x", t, s, meta) is None and tf.network_figure("x", t, s, meta) is None


def test_network_figure_carries_outputs_and_index(tmp_path):
    sig = _net_result(tmp_path, "fel_syn")
    t, s, meta = plots.load_result("fel_syn", tmp_path)
    fig = tf.network_figure("fel_syn", t, s, meta)
    np.testing.assert_allclose(_line(fig.axes[0], "nn_y2").get_ydata(), sig["nn_y2"])
    np.testing.assert_allclose(_line(fig.axes[1], "nn_E").get_ydata(), sig["nn_E"])
    assert fig.axes[0].get_ylabel() == "network outputs [V]"


def test_total_disturbance_of_an_exact_computed_torque_is_zero():
    """tau_ctc = (tau + tau_d)/r exactly cancels the load on the rotor."""
    tau, tau_d = np.sin(T), np.where(T > 5, 2.0, 0.0)
    sig = {"tau1": tau, "tau_d1": tau_d, "tau_ctc1": (tau + tau_d) / R1}
    meta = {"parameters": {"plant_r1": R1, "plant_r2": R2}}
    np.testing.assert_allclose(tf.total_disturbance(sig, meta, 1), 0.0, atol=1e-15)
    sig["nn_y1"] = 0 * T + 0.01
    np.testing.assert_allclose(tf.total_disturbance(sig, meta, 1), 0.01, atol=1e-15)


def test_figures_4_10_and_4_11_from_two_runs(tmp_path):
    with_net = _net_result(tmp_path, "arm_otc", kind="otc")
    without = _net_result(tmp_path, "arm_ctc_ffc_disturbed", kind="otc")
    paths = plots.plot_all(["arm_otc", "arm_ctc_ffc_disturbed"], tmp_path, gif=None)
    assert tmp_path / "plots" / "arm_otc_total_disturbance.png" in paths
    t, s, meta = plots.load_result("arm_otc", tmp_path)
    fig = tf.disturbance_figure("arm_otc", (t, s, meta), "arm_ctc_ffc_disturbed",
                                plots.load_result("arm_ctc_ffc_disturbed", tmp_path))
    ax = fig.axes[0]
    expected = with_net["tau_ctc1"] + with_net["nn_y1"] - (with_net["tau1"]
                                                         + with_net["tau_d1"]) / R1
    np.testing.assert_allclose(_line(ax, "with network").get_ydata(), expected)
    off = without["tau_ctc1"] + without["nn_y1"] - (without["tau1"] + without["tau_d1"]) / R1
    np.testing.assert_allclose(_line(ax, "without network").get_ydata(), off)
    zoom = fig.axes[1]
    assert zoom.get_xlim() == pytest.approx((4.995, 5.03))
    assert _line(zoom, "thesis: eliminated within 9 ms").get_xdata()[0] == pytest.approx(5.009)


def test_end_effector_xy_and_cartesian_error_in_mm(tmp_path):
    sig = _net_result(tmp_path, "fel_syn")
    t, s, meta = plots.load_result("fel_syn", tmp_path)
    fig = plots.figures_for("fel_syn", t, s, meta)["ee3d"]
    xy, err = fig.axes[1], fig.axes[2]
    np.testing.assert_allclose(_line(xy, "actual").get_xdata(), sig["x_ee"])
    xd, yd = forward_kinematics(np.vstack([sig["qm1_ref"] / R1, sig["qm2_ref"] / R2]))
    np.testing.assert_allclose(_line(xy, "desired").get_ydata(), yd)
    np.testing.assert_allclose(_line(err, "|p - p_d|").get_ydata(),
                               1e3 * np.hypot(sig["x_ee"] - xd, sig["y_ee"] - yd), atol=1e-9)
    assert err.get_ylabel() == "distance [mm]"


def test_titles_fit_their_figures(tmp_path):
    long = ("a description much longer than any title line could hold, " * 4).strip()
    _net_result(tmp_path, "fel_syn", description=long)
    t, s, meta = plots.load_result("fel_syn", tmp_path)
    for key, fig in plots.figures_for("fel_syn", t, s, meta).items():
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        width = fig.bbox.width
        texts = [a.title for a in fig.axes] + ([fig._suptitle] if fig._suptitle else [])
        for txt in texts:
            if txt.get_text():
                box = txt.get_window_extent(renderer)
                assert box.x0 >= -1 and box.x1 <= width + 1, (key, txt.get_text())


def test_motor_angle_marks_the_settling_time(tmp_path):
    t = np.linspace(0, 0.1, 10001)
    sig = {"theta_m": 1 - np.exp(-t / 0.005), "theta_ref": np.ones_like(t)}
    ax = plots.motor_figures("m", t, sig, {})["angle"].axes[0]
    ours = _line(ax, "ours: 2 % settling time").get_xdata()[0]
    assert ours == pytest.approx(5 * math.log(50), rel=1e-3)   # ms
    assert _line(ax, "thesis: t_s = 20 ms").get_xdata()[0] == 20.0


def test_plot_name_animates_that_scenario_large_enough(tmp_path):
    from PIL import Image
    from pyharness.cli import main
    _net_result(tmp_path, "fel_syn")
    assert main(["plot", "fel_syn", "--results", str(tmp_path)]) == 0
    gif = tmp_path / "plots" / "fel_syn_arm.gif"
    with Image.open(gif) as im:
        assert im.size[0] >= 800 and im.size[1] >= 400 and im.n_frames > 10
