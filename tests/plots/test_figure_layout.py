"""Legends and references that a person can see: the learning-curve legend lies outside
both panels, and the PUMA 560 line figure shows the reference under the actual curve."""
import numpy as np
import pytest

NAMES = ["arm_pd", "arm_ctc_ffc", "arm_otc", "arm_fel", "arm_otc_online", "arm_fel_online",
         "arm_otc_lm", "arm_fel_lm", "arm_otc_lm_online", "arm_fel_lm_online", "arm_rct",
         "arm_nnlewis"]


def _curves():
    k = np.arange(1, 21)
    return {f"{n}_learning": {"rms": np.array([1.0 / (j + 1) * (1 + 1 / k),
                                              0.5 / (j + 1) * (1 + 1 / k)]),
                              "peak": np.ones((2, 20)), "peak_v": (1.0, 1.0),
                              "wall_time": 1.0}
            for j, n in enumerate(NAMES)}


def _overlap(a, b):
    return not (a.x1 <= b.x0 or b.x1 <= a.x0 or a.y1 <= b.y0 or b.y1 <= a.y0)


def test_the_learning_legend_covers_no_panel(tmp_path):
    import matplotlib.pyplot as plt
    from pyharness.nn_study import learning_figure, plot_learning
    fig = learning_figure(_curves())
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()] == NAMES   # one entry per controller
    box = legend.get_window_extent(r)
    for ax in fig.axes:
        assert not _overlap(box, ax.get_tightbbox(r)), ax.get_title()
        assert ax.get_legend() is None
    fb = fig.bbox
    assert fb.x0 <= box.x0 and box.x1 <= fb.x1 and fb.y0 <= box.y0   # inside the figure
    plt.close(fig)
    assert plot_learning(_curves(), tmp_path / "l.png").stat().st_size > 10_000


def test_the_joint_reference_is_drawn_wide_and_light_under_the_actual_curve(tmp_path,
                                                                            monkeypatch):
    """q = q_ref to 1e-6: the reference must still show (wider, lighter, underneath), and
    the title says by how much they differ."""
    import matplotlib.pyplot as plt
    from pyharness import robot_plots as rp
    t = np.linspace(0, 2, 201)
    sig = {}
    for j in range(1, 7):
        sig[f"q_ref[{j}]"] = 0.1 * j * np.sin(t)
        sig[f"q[{j}]"] = sig[f"q_ref[{j}]"] + 1e-6 * np.cos(t)
        sig[f"e[{j}]"] = sig[f"q_ref[{j}]"] - sig[f"q[{j}]"]
    for k in (1, 2, 3):
        sig[f"p_ref[{k}]"] = 0.1 * k * np.cos(t)
        sig[f"p_ee[{k}]"] = sig[f"p_ref[{k}]"]
    figs = []
    monkeypatch.setattr(plt, "close", lambda fig: figs.append(fig))
    rp.scenario_figure("puma560", "puma560_line", t, sig, tmp_path / "line.png")
    ax = figs[0].axes[0]
    lines = ax.get_lines()
    refs = [ln for ln in lines if ln.get_label().startswith("_")]
    actual = [ln for ln in lines if ln.get_label().startswith("q")]
    assert len(refs) == len(actual) == 6
    for r, a in zip(refs, actual):
        np.testing.assert_array_equal(r.get_ydata(), a.get_ydata() - 1e-6 * np.cos(t))
        assert r.get_linewidth() >= 3 * a.get_linewidth()
        assert r.get_zorder() < a.get_zorder() and r.get_alpha() < 1
        assert r.get_linestyle() == "-"
    assert "differ by at most 1.0e-06" in ax.get_title()
    monkeypatch.undo()
    plt.close("all")
