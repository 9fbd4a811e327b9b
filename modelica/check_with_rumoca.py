"""Sanity check of the ArmTracking Modelica library with rumoca (independent of the project's exporter).

Usage:  python modelica/check_with_rumoca.py        (from the repository root, rumoca installed)

1. rumoca.validate() on every .mo file (parse + per-file checks);
2. compiles every Example and Scenario model through a Session rooted at modelica/;
3. simulates them and prints the key numbers next to the thesis's.
Exit code = number of problems found.
"""
import glob
import os
import sys

import numpy as np
import rumoca

ROOT = os.path.dirname(os.path.abspath(__file__))
LIB = os.path.join(ROOT, "ArmTracking")

# (package, model, stop time, output step)
MODELS = [
    ("Examples", "MotorNoLoad", 0.5, 1e-4),
    ("Examples", "GearedInertia", 2.0, 1e-3),
    ("Examples", "ArmFreeSwing", 5.0, 1e-3),
    ("Examples", "PickAndPlaceReference", 10.0, 1e-3),
    ("Examples", "CartesianPathIK", 10.0, 1e-3),
    ("Scenarios", "MotorStep", 1.0, 1e-4),
    ("Scenarios", "MotorPDStep", 0.1, 1e-5),
    ("Scenarios", "ArmOpenLoop", 200.0, 1e-2),
    ("Scenarios", "ArmPD", 10.0, 1e-3),
    ("Scenarios", "ArmCTC", 10.0, 1e-3),
    ("Scenarios", "ArmCTCFFC", 10.0, 1e-3),
]

TABLE_3_1_ACCURATE = dict(plant_R=4.0, plant_L=2.4e-3, plant_K=0.053, plant_Jm=4.2e-6, plant_Bm=1e-3,
                          plant_a1=0.35, plant_a2=0.30, plant_m1=2.3, plant_m2=1.2)
UNSTRUCTURED = dict(dist_tau1=2.5, dist_tau2=2.0, dist_startTime=5.0)


def at(res, name, t):
    return float(np.interp(t, np.asarray(res.time), np.asarray(res[name])))


def err(res, i, t):
    return at(res, f"qm{i}_ref", t) - at(res, f"qm{i}", t)


def main():
    problems = 0
    files = sorted(glob.glob(os.path.join(LIB, "**", "*.mo"), recursive=True))
    for f in files:
        diags = rumoca.validate(f)
        if diags:
            problems += 1
            print("DIAGNOSTICS", os.path.relpath(f, ROOT), diags)
    print(f"validate: {len(files)} files, {problems} with diagnostics")

    session = rumoca.Session(roots=[ROOT])
    results = {}
    for pkg, name, stop, dt in MODELS:
        path = os.path.join(LIB, pkg, name + ".mo")
        try:
            model = session.load(path, model=f"ArmTracking.{pkg}.{name}")
            results[name] = (model, model.simulate(t=(0, stop), dt=dt))
            print(f"compiled+simulated {pkg}.{name}: {model.summary()}")
        except Exception as exc:  # report every failure, do not stop at the first
            problems += 1
            print(f"FAILED {pkg}.{name}: {exc}")
    if problems:
        return problems

    r = results["MotorNoLoad"][1]
    print(f"MotorNoLoad      w = {at(r, 'w_m', 0.5):.3f} rad/s (18.37 expected), i = {at(r, 'i_a', 0.5):.4f} A")
    r = results["MotorStep"][1]
    print(f"motor_step       w {at(r, 'w_m', 0.45):.2f} -> {at(r, 'w_m', 1.0):.2f} rad/s (thesis 18.3 -> 4.7); "
          f"i {at(r, 'i_a', 0.45):.3f} -> {at(r, 'i_a', 1.0):.3f} A (0.04 -> 0.22); "
          f"tau_m {at(r, 'tau_m', 0.45):.4f} -> {at(r, 'tau_m', 1.0):.4f} N.m")
    r = results["MotorPDStep"][1]
    t, th = np.asarray(r.time), np.asarray(r["theta_m"])
    outside = np.where(np.abs(th - 1.0) > 0.02)[0]
    ts = t[outside[-1] + 1] if len(outside) else 0.0
    print(f"motor_pd_step    2 % settling {1e3 * ts:.1f} ms (thesis ~20), overshoot {100 * (th.max() - 1):.3f} %")
    r = results["ArmOpenLoop"][1]
    q1 = np.degrees(np.asarray(r["q1"]))
    t = np.asarray(r.time)
    i_first_min = int(np.argmax(np.diff(q1) > 0))
    print(f"arm_open_loop    tau1(0.5) = {at(r, 'tau1', 0.5):.2f} N.m (5.2), tau2(0.5) = {at(r, 'tau2', 0.5):.2f} (0.68), "
          f"q1 first minimum {q1[i_first_min]:.2f} deg at {t[i_first_min]:.1f} s (-83.52 at 22 s), "
          f"q1 in [{q1[t > 30].min():.2f}, {q1[t > 30].max():.2f}] deg after 30 s ([-83.52, -66.2])")
    for name in ("ArmPD", "ArmCTC", "ArmCTCFFC"):
        r = results[name][1]
        print(f"{name:16s} error hold (t=0.9) {err(r, 1, 0.9):.3f} / {err(r, 2, 0.9):.3f} rad, "
              f"move (t=2.0) {err(r, 1, 2.0):.3f} / {err(r, 2, 2.0):.3f} rad")
    model = results["ArmCTCFFC"][0]
    for label, params in (("structured", TABLE_3_1_ACCURATE), ("unstructured", UNSTRUCTURED)):
        r = model.with_params(**params).simulate(t=(0, 10), dt=1e-3)
        print(f"ArmCTCFFC {label:13s} error hold (t=0.9) {err(r, 1, 0.9):.3f} / {err(r, 2, 0.9):.3f}, "
              f"move (t=2.0) {err(r, 1, 2.0):.3f} / {err(r, 2, 2.0):.3f}, hold after 5 s (t=5.9) "
              f"{err(r, 1, 5.9):.3f} / {err(r, 2, 5.9):.3f} rad")
    return problems


if __name__ == "__main__":
    sys.exit(main())
