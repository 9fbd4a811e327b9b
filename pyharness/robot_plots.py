"""Figures of the n-joint robots' scenarios (matplotlib, Agg backend): the thesis's figure set
per scenario - joint angles with their references, tracking errors, the end effector's 3D path
beside the desired one - and a 3D animation of each robot (GIF, PillowWriter).

The desired end-effector path of a joint-space scenario is the forward kinematics of q_ref
(the Robotics Toolbox's, :mod:`pyharness.reference.manipulators`); a line scenario records its
own (``p_ref``). The link polylines of the animation are the origins of the toolbox's
``fkine_all`` frames.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

__all__ = ["DEFAULT_SCENARIOS", "scenario_figure", "animate", "contact_sheet", "main"]

DEFAULT_SCENARIOS = ("pd", "ctc_structured", "ctc_ffc_unstructured", "line",
                     "otc_unstructured", "fel_structured")
"""Cases drawn by default for each robot (``--scenarios`` chooses others)."""


def _joint_array(sig, base):
    n = len([k for k in sig if k.startswith(f"{base}[")])
    return np.column_stack([sig[f"{base}[{j}]"] for j in range(1, n + 1)])


def _desired_path(robot, sig, stride=10):
    if "p_ref[1]" in sig:
        return _joint_array(sig, "p_ref")
    q_ref = _joint_array(sig, "q_ref")[::stride]
    return np.array([robot.fkine(q).t for q in q_ref])


def scenario_figure(robot_name, name, t, sig, path, length_ratio=1.0):
    """One PNG of a scenario: joint coordinates and references, |errors| (log scale), 3D path
    (the desired one by the forward kinematics of the plant, whose lengths are
    ``length_ratio`` times the robot's in the structured cases).

    Returns
    -------
    Path
    """
    from .reference import manipulators as rm
    robot = rm.scaled_body(rm.ROBOTS[robot_name](), 1.0, length_ratio)
    q, q_ref, e = (_joint_array(sig, k) for k in ("q", "q_ref", "e"))
    p = _joint_array(sig, "p_ee")
    pd = _desired_path(robot, sig)
    fig = plt.figure(figsize=(16, 4.8))
    ax1 = fig.add_subplot(1, 3, 1)
    colors = plt.cm.tab10(np.arange(q.shape[1]))
    for j in range(q.shape[1]):
        # the reference wide and light underneath, the actual curve thin on top: both
        # stay visible where they coincide (a dashed reference vanished under the curve)
        ax1.plot(t, q_ref[:, j], color=colors[j], lw=4.5, alpha=0.3, zorder=1,
                 solid_capstyle="butt")
        ax1.plot(t, q[:, j], color=colors[j], lw=1.2, zorder=2, label=f"q{j + 1}")
    ax1.set(xlabel="time [s]", ylabel="joint coordinate [rad or m]",
            title=f"joint coordinates (wide, light: reference)\nthey differ by at most "
                  f"{np.max(np.abs(q_ref - q)):.1e}")
    ax1.legend(fontsize=7, ncol=2)
    ax2 = fig.add_subplot(1, 3, 2)
    for j in range(e.shape[1]):
        ax2.semilogy(t, np.maximum(np.abs(e[:, j]), 1e-14), color=colors[j], label=f"|e{j + 1}|")
    ax2.set(xlabel="time [s]", ylabel="|q_ref - q| [rad or m]", title="tracking errors",
            ylim=(1e-12, None))
    ax2.legend(fontsize=7, ncol=2)
    ax3 = fig.add_subplot(1, 3, 3, projection="3d")
    ax3.plot(pd[:, 0], pd[:, 1], pd[:, 2], color="k", lw=5, alpha=0.25,
             label="desired (wide, light)")
    ax3.plot(p[:, 0], p[:, 1], p[:, 2], color="tab:red", lw=1.3, label="end effector")
    ax3.scatter(*p[0], color="tab:green", s=20, label="start")
    ax3.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m]", title="end-effector path")
    ax3.legend(fontsize=7)
    fig.suptitle(f"{name}: max |e| = {np.max(np.abs(e)):.2e}, "
                 f"max |p_desired - p| = {_path_error(pd, p, sig):.2e} m")
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def _path_error(pd, p, sig, stride=10):
    if "p_ref[1]" in sig:
        return float(np.max(np.abs(pd - p)))
    return float(np.max(np.abs(pd - p[::stride])))


def _link_points(robot, q):
    """Origins of the DH frames with, between frames j-1 and j, the point d_j along z_(j-1):
    every link drawn as its offset along the joint axis, then its length along x_j."""
    frames = robot.fkine_all(q)
    pts = [frames[0].t]
    for j, link in enumerate(robot.links):
        d = link.d if link.isrevolute else link.offset + q[j]
        pts.append(frames[j].t + d * frames[j].R[:, 2])
        pts.append(frames[j + 1].t)
    return np.array(pts)


def animate(robot_name, t, sig, path, frames=30, fps=10):
    """GIF of the robot's links (origins of its DH frames) following q, with the end
    effector's trace.

    Returns
    -------
    Path
    """
    from matplotlib.animation import PillowWriter
    from .reference import manipulators as rm
    robot = rm.ROBOTS[robot_name]()
    q = _joint_array(sig, "q")
    p = _joint_array(sig, "p_ee")
    idx = np.linspace(0, len(t) - 1, frames).round().astype(int)
    pts = [_link_points(robot, q[i]) for i in idx]
    allp = np.vstack(pts + [p])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    mid, half = (lo + hi) / 2, max(hi - lo) / 2 + 0.05
    fig = plt.figure(figsize=(5.5, 5.5))
    ax = fig.add_subplot(projection="3d")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = PillowWriter(fps=fps)
    with writer.saving(fig, str(path), dpi=70):
        for k, i in enumerate(idx):
            ax.cla()
            ax.plot(*pts[k].T, "-o", color="tab:blue", lw=3, ms=4)
            ax.plot(*p[: i + 1].T, color="tab:red", lw=1)
            ax.set(xlim=(mid[0] - half, mid[0] + half), ylim=(mid[1] - half, mid[1] + half),
                   zlim=(max(0.0, mid[2] - half), mid[2] + half), xlabel="x [m]",
                   ylabel="y [m]", zlabel="z [m]")
            ax.set_title(f"{robot_name}  t = {t[i]:.2f} s")
            writer.grab_frame()
    plt.close(fig)
    return path


def contact_sheet(gif, path, columns=6):
    """Every frame of a GIF side by side in one PNG (to look at all of them at once)."""
    from PIL import Image, ImageSequence
    frames = [f.convert("RGB") for f in ImageSequence.Iterator(Image.open(gif))]
    w, h = frames[0].size
    rows = -(-len(frames) // columns)
    sheet = Image.new("RGB", (columns * w, rows * h), "white")
    for k, f in enumerate(frames):
        sheet.paste(f, ((k % columns) * w, (k // columns) * h))
    sheet = sheet.resize((columns * w // 2, rows * h // 2))
    sheet.save(path)
    return Path(path), len(frames)


def main(robot, *, scenarios=None, out="docs/figures/robots", fmu_dir=None, animation="ctc"):
    """Run the scenarios of ``robot``, write their figures and the robot's animation.

    Parameters
    ----------
    robot : {'puma560', 'scara'}
    scenarios : sequence of str, optional
        Cases (``pd``, ``ctc``, ``ctc_structured``, ..., ``line``, and the study cases
        ``otc``, ``fel``, ``motor_pd`` of ``scenarios/studies/``); default
        :data:`DEFAULT_SCENARIOS`.
    out : path-like
        Folder of the PNGs and the GIF.
    animation : str
        Case animated (``<robot>_<case>.gif``); '' for none.

    Returns
    -------
    int
        0.
    """
    from .runner import run_scenario
    from .scenarios import load_named_scenario
    out = Path(out)
    cases = list(scenarios or DEFAULT_SCENARIOS)
    if animation and animation not in cases:
        cases.append(animation)
    for case in cases:
        name = f"{robot}_{case}"
        s = load_named_scenario(name)
        r = run_scenario(s, write=False, fmu_dir=fmu_dir)
        if case in (scenarios or DEFAULT_SCENARIOS):
            ratio = float(dict(s.parameters).get("plant_length_ratio", 1.0))
            print(scenario_figure(robot, name, r.time, r.signals, out / f"{name}.png",
                                  length_ratio=ratio))
        if case == animation:
            gif = animate(robot, r.time, r.signals, out / f"{name}.gif")
            print(gif)
    return 0
