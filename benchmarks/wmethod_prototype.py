"""A W-method for the thesis-mode FEL scenario, measured in a prototype (issue 13, lever 2).

RODAS4 (a new Jacobian every step, as the runtime) against ROS34PW2 (Rang & Angermann 2005,
a W-method of order 3(2)) with a new Jacobian every step and with its Jacobian reused across
accepted steps (new only after a rejection), on the arm_fel right-hand side through the
FMU's Model Exchange interface.
Both with the same error norm and controller as the runtime; time events: the step is not
clipped at the 1 ms samples (they are quiet for the continuous part in thesis mode); the
event iteration runs after each step that passed an event (at the step's end), and steps are
clipped at t = 5 s, where the disturbance switches. Counts right-hand sides; accuracy against
a tight-tolerance CS run of the same FMU (steps ending on every time event), over the whole
run and from t = 0.5 s (the prototype's event handling at step ends is approximate in the
first milliseconds).

    PYTHONPATH=. python benchmarks/wmethod_prototype.py [RTOL,RTOL,...]

Not a solver of the project: a measurement that decides whether one is worth building.
"""
import dataclasses
import os
import sys
import time
from ctypes import POINTER, c_double
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import fmpy  # noqa: E402
from fmpy.fmi2 import FMU2Model  # noqa: E402

from pyharness import runner  # noqa: E402
from pyharness import scenarios as sc  # noqa: E402

name = "arm_fel"
sets = sc.load_parameter_sets(sc.DEFAULT_SCENARIO_DIR)
s = sc.load_scenario(name, sc.DEFAULT_SCENARIO_DIR, parameter_sets=sets)
info = runner.read_fmu(sc.DEFAULT_FMU_DIR / f"{s.fmu}.fmu")
md = info.model_description
values, _ = sc.resolve_parameters(s, sets)
unzip = fmpy.extract(str(info.path))
vr = {v.name: v for v in md.modelVariables}
fmu = FMU2Model(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.modelExchange.modelIdentifier, instanceName="p")
fmu.instantiate()
fmu.setupExperiment(startTime=0.0)
for k, v in values.items():
    var = vr[k]
    if var.type == "Real": fmu.setReal([var.valueReference], [float(v)])
    elif var.type in ("Integer", "Enumeration"): fmu.setInteger([var.valueReference], [int(v)])
    elif var.type == "Boolean": fmu.setBoolean([var.valueReference], [bool(v)])
fmu.enterInitializationMode(); fmu.exitInitializationMode()
def event_iter():
    while True:
        r = fmu.newDiscreteStates()
        if not r[0]: return r[5] if r[4] else np.inf
t_next = event_iter()
fmu.enterContinuousTimeMode()
n = len(md.derivatives)
x = np.zeros(n); dx = np.zeros(n)
P = lambda a: a.ctypes.data_as(POINTER(c_double))
fmu.getContinuousStates(P(x), n)
NRHS = [0]
def f(t, y):
    NRHS[0] += 1
    fmu.setTime(t); yy = np.ascontiguousarray(y, dtype=float)
    fmu.setContinuousStates(P(yy), n)
    out = np.zeros(n); fmu.getDerivatives(P(out), n)
    return out
rtol = s.relative_tolerance; atol = rtol
def jac(t, y, f0):
    sq = np.sqrt(np.finfo(float).eps)
    J = np.zeros((n, n))
    for j in range(n):
        d = sq * max(abs(y[j]), 1.0); yt = y.copy(); yt[j] += d; d = yt[j] - y[j]
        J[:, j] = (f(t, yt) - f0) / d
    dt = sq * max(abs(t), 1.0)
    return J, (f(t + dt, y) - f0) / dt

# RODAS4 in the runtime's transformed form
RG = 0.25
RA = np.array([[0,0,0,0,0,0],[1.544,0,0,0,0,0],[0.9466785280815826,0.2557011698983284,0,0,0,0],
 [3.314825187068521,2.896124015972201,0.9986419139977817,0,0,0],
 [1.221224509226641,6.019134481288629,12.53708332932087,-0.6878860361058950,0,0],
 [1.221224509226641,6.019134481288629,12.53708332932087,-0.6878860361058950,1,0]])
RC = np.array([[0,0,0,0,0,0],[-5.6688,0,0,0,0,0],[-2.430093356833875,-0.2063599157091915,0,0,0,0],
 [-0.1073529058151375,-9.594562251023355,-20.47028614809616,0,0,0],
 [7.496443313967647,-10.24680431464352,-33.99990352819905,11.70890893206160,0,0],
 [8.083246795921522,-7.981132988064893,-31.52159432874371,16.31930543123136,-6.058818238834054,0]])
RCT = [0, 0.386, 0.21, 0.63, 1, 1]; RD = [0.25, -0.1043, 0.1035, -0.0362, 0, 0]
def rodas4(t, y, f0, h, J, ft):
    W = np.eye(n) / (RG * h) - J
    lu = np.linalg.inv(W)
    K = np.zeros((6, n))
    for i in range(6):
        if i == 0: fs = f0
        else:
            yt = y + RA[i, :i] @ K[:i]
            fs = f(t + RCT[i] * h, yt)
        K[i] = lu @ (fs + RD[i] * h * ft + (RC[i, :i] / h) @ K[:i])
    ynew = yt + K[5]
    return ynew, K[5], 4

# ROS34PW2 (non-transformed form): (I - g h J) k_i = h f(t + c_i h, y + sum a_ij k_j)
#   + h J sum gam_ij k_j + gs_i h^2 f_t ; y1 = y + sum b_i k_i
G = 0.435866521508459
A = np.array([[0,0,0,0],[0.87173304301691801,0,0,0],[0.84457060015369423,-0.11299064236484185,0,0],[0,0,1,0]])
GM = np.array([[0,0,0,0],[-0.87173304301691801,0,0,0],[-0.90338057013044082,0.054180672388095326,0,0],
 [0.24212380706095346,-1.2232505839045147,0.54526025533510214,0]])
B = np.array([0.24212380706095346,-1.2232505839045147,1.5452602553351020,0.435866521508459])
BH = np.array([0.37810903145819369,-0.096042292212423178,0.5,0.2179332607542295])
C = A.sum(1); GS = G + GM.sum(1)
def ros34pw2(t, y, f0, h, J, ft):
    Minv = np.linalg.inv(np.eye(n) - G * h * J)
    K = np.zeros((4, n))
    for i in range(4):
        fs = f0 if i == 0 else f(t + C[i] * h, y + A[i, :i] @ K[:i])
        K[i] = Minv @ (h * fs + h * (J @ (GM[i, :i] @ K[:i])) + GS[i] * h * h * ft)
    ynew = y + B @ K
    return ynew, (B - BH) @ K, 3

def run(method, reuse, t_end=10.0, grid=1e-3):
    t, y = 0.0, x.copy(); f0 = f(t, y); J, ft = jac(t, y, f0); njac = 1; fresh = True
    h = 1e-4; steps = rej = 0
    tout = np.arange(0, t_end + 1e-12, grid); yout = [y.copy()]; k_out = 1
    tev = t_next
    while t < t_end - 1e-14:
        tgt = min(t_end, 5.0) if t < 5.0 - 1e-14 else t_end
        hh = min(h, tgt - t)
        ynew, e, p = method(t, y, f0, hh, J, ft)
        sc_ = atol + rtol * np.maximum(abs(y), abs(ynew))
        err = np.max(np.abs(e) / sc_)
        if not np.isfinite(err) or err > 1.0:
            rej += 1
            h = hh * max(0.2, 0.9 * (err if np.isfinite(err) else 1e9) ** (-1.0 / p))
            if reuse and not fresh:
                J, ft = jac(t, y, f0); njac += 1; fresh = True
            continue
        steps += 1
        # dense output by cubic Hermite (prototype only)
        t1 = t + hh; f1 = f(t1, ynew)
        while k_out < len(tout) and tout[k_out] <= t1 + 1e-14:
            s_ = (tout[k_out] - t) / hh
            h00 = 2*s_**3 - 3*s_**2 + 1; h10 = s_**3 - 2*s_**2 + s_; h01 = -2*s_**3 + 3*s_**2; h11 = s_**3 - s_**2
            yout.append(h00*y + h10*hh*f0 + h01*ynew + h11*hh*f1); k_out += 1
        fac = min(4.0, max(0.2, 0.9 * err ** (-1.0 / (p)))) if err > 0 else 4.0
        h = hh * fac if hh >= h * 0.999 or fac < 1 else h
        t, y, f0 = t1, ynew, f1
        if tev <= t + 1e-12:
            fmu.setTime(t); fmu.setContinuousStates(P(np.ascontiguousarray(y)), n)
            fmu.enterEventMode(); tev = event_iter(); fmu.enterContinuousTimeMode()
            fmu.getContinuousStates(P(y), n); f0 = f(t, y)
        if not reuse:
            J, ft = jac(t, y, f0); njac += 1; fresh = True
        else:
            fresh = False
    return dict(steps=steps, rejected=rej, jac=njac), np.array(yout)

# truth: the CS solver at rtol 1e-10 (steps ending on every time event)
os.environ["PYHARNESS_RT_SOLVER"] = "land"
truth = runner.run_scenario(dataclasses.replace(s, relative_tolerance=1e-10), write=False)
os.environ.pop("PYHARNESS_RT_SOLVER")
state_names = [d.variable.derivative.name for d in md.derivatives]
print("states", state_names)
rtols = [float(v) for v in (sys.argv[1] if len(sys.argv) > 1 else "1e-7").split(",")]
for rt in rtols:
    for label, meth, reuse in (("RODAS4, J every step", rodas4, False),
                               ("ROS34PW2, J every step", ros34pw2, False),
                               ("ROS34PW2, J reused", ros34pw2, True)):
        rtol = atol = rt
        NRHS[0] = 0
        c0 = time.process_time()
        st, Y = run(meth, reuse)
        cpu = time.process_time() - c0
        err = {}
        for i, nm in enumerate(state_names):
            sig = nm.replace("arm.", "")
            if sig in truth.signals:
                d = np.abs(Y[:, i] - truth[sig][:len(Y)])
                err[sig] = (float(d.max()), float(d[500:].max()))
        print(f"{label:24s} rtol {rt:g}: steps {st['steps']} rejected {st['rejected']} rhs "
              f"{NRHS[0]} jacobians {st['jac']} cpu {cpu:.1f} s; max error (all / t >= 0.5 s) "
              + ", ".join(f"{k} {a:.1e} / {b:.1e}" for k, (a, b) in err.items()))
