"""Helpers of the harness tests: a hand-written FMU with MotorStep's interface.

The real FMUs under fmus/ come from `make fmus`; tests that need them skip
with a reason when they are missing (CI builds them first).
"""
import shutil
import subprocess
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import fmpy
import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
RUNTIME_DIR = REPO / "pyharness" / "exporter" / "runtime"
FMI_HEADERS = Path(fmpy.__file__).resolve().parent / "c-code"
REAL_FMU_DIR = REPO / "fmus"
SCENARIO_DIR = REPO / "scenarios"

# name, vr, causality, variability, initial, start, unit, description, extra attrs
_P = ("parameter", "fixed", "exact")
_OUT = ("output", "continuous", "calculated")
VARIABLES = [
    ("motor.i", 0, "local", "continuous", "exact", 0.0, "A", "armature current state", {}),
    ("motor.w", 1, "local", "continuous", "exact", 0.0, "rad/s", "rotor speed state", {}),
    ("motor.phi", 2, "local", "continuous", "exact", 0.0, "rad", "rotor angle state", {}),
    ("der(motor.i)", 3, "local", "continuous", "calculated", None, "A/s", "", {"derivative": 1}),
    ("der(motor.w)", 4, "local", "continuous", "calculated", None, "rad/s2", "", {"derivative": 2}),
    ("der(motor.phi)", 5, "local", "continuous", "calculated", None, "rad/s", "", {"derivative": 3}),
    ("theta_m", 6, *_OUT, None, "rad", "Motor angle", {}),
    ("w_m", 7, *_OUT, None, "rad/s", "Motor angular velocity", {}),
    ("i_a", 8, *_OUT, None, "A", "Armature current", {}),
    ("tau_m", 9, *_OUT, None, "N.m", "Motor torque", {}),
    ("v", 10, *_OUT, None, "V", "Motor voltage", {}),
    ("tau_L", 11, *_OUT, None, "N.m", "Load torque", {}),
    ("plant_R", 12, *_P, 3.5, "Ohm", "Plant: armature resistance", {}),
    ("plant_L", 13, *_P, 1.3e-3, "H", "Plant: armature inductance", {}),
    ("plant_K", 14, *_P, 0.047, "N.m/A", "Plant: motor constant", {}),
    ("plant_Jm", 15, *_P, 3.3e-6, "kg.m2", "Plant: rotor inertia", {}),
    ("plant_Bm", 16, *_P, 1e-4, "N.m.s/rad", "Plant: rotor damping", {}),
    ("plant_r", 17, *_P, 50.0, "1", "Gear ratio", {}),
    ("step_v", 18, *_P, 1.0, "V", "Voltage step height", {"min": -24.0, "max": 24.0}),
    ("step_startTime", 19, *_P, 0.0, "s", "Voltage step time", {}),
    ("load_tau", 20, *_P, 0.5, "N.m", "Load torque", {}),
    ("load_startTime", 21, *_P, 0.5, "s", "Load torque time", {}),
    ("i_max", 22, *_P, 100.0, "A", "Fuse: the model fails above this current", {}),
    ("plant_mL", 23, *_P, 0.0, "kg", "Payload mass (unused, default 0)", {}),
    ("w_noload", 24, "calculatedParameter", "fixed", "calculated", None, "rad/s",
     "No-load speed", {}),
]
IDENT = "HarnessMotor"
GUID = "{4a7e0c11-5b2d-4c3e-9f10-4a12e55b0001}"


def model_description():
    units = sorted({v[6] for v in VARIABLES})
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<fmiModelDescription fmiVersion="2.0" modelName="HarnessMotor" guid="{GUID}" '
        'generationTool="harness test fixture" variableNamingConvention="structured" '
        'numberOfEventIndicators="2">',
        f'  <ModelExchange modelIdentifier="{IDENT}"/>',
        f'  <CoSimulation modelIdentifier="{IDENT}" canHandleVariableCommunicationStepSize="true"/>',
        '  <UnitDefinitions>',
        *[f'    <Unit name={quoteattr(u)}/>' for u in units],
        '  </UnitDefinitions>',
        '  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-08" stepSize="0.0001"/>',
        '  <ModelVariables>',
    ]
    for name, vr, caus, var, init, start, unit, desc, extra in VARIABLES:
        attrs = (f'name={quoteattr(name)} valueReference="{vr}" causality="{caus}" '
                 f'variability="{var}" initial="{init}" description={quoteattr(desc)}')
        t = f' unit={quoteattr(unit)}'
        if start is not None:
            t += f' start="{start!r}"'
        for k, x in extra.items():
            t += f' {k}="{x!r}"'
        lines.append(f'    <ScalarVariable {attrs}><Real{t}/></ScalarVariable>')
    index = {v[0]: i + 1 for i, v in enumerate(VARIABLES)}
    outs = [v[0] for v in VARIABLES if v[2] == "output"]
    ders = [v[0] for v in VARIABLES if v[0].startswith("der(")]
    init = sorted(index[n] for n in outs + ders + ["w_noload"])
    lines += ['  </ModelVariables>', '  <ModelStructure>', '    <Outputs>',
              *[f'      <Unknown index="{index[n]}"/>' for n in outs],
              '    </Outputs>', '    <Derivatives>',
              *[f'      <Unknown index="{index[n]}"/>' for n in ders],
              '    </Derivatives>', '    <InitialUnknowns>',
              *[f'      <Unknown index="{i}"/>' for i in init],
              '    </InitialUnknowns>', '  </ModelStructure>', '</fmiModelDescription>']
    return "\n".join(lines) + "\n"


def build_fixture_fmu(workdir: Path) -> Path:
    workdir.mkdir(parents=True, exist_ok=True)
    so = workdir / f"{IDENT}.so"
    cmd = (["gcc", "-shared", "-fPIC", "-O2", "-Wall", f"-I{FMI_HEADERS}", f"-I{RUNTIME_DIR}",
            str(HERE / "harness_motor.c")]
           + [str(RUNTIME_DIR / s) for s in ("fmi2_runtime.c", "integrator.c", "linalg.c")]
           + ["-lm", "-o", str(so)])
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"build of the harness fixture FMU failed:\n{proc.stderr}")
    fmu = workdir / f"{IDENT}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("modelDescription.xml", model_description())
        zf.write(so, f"binaries/linux64/{IDENT}.so")
    return fmu



def write_scenario(d: Path, name: str, text: str) -> Path:
    p = d / f"{name}.toml"
    p.write_text(text)
    return p


MOTOR_SCENARIO = '''\
description = "fixture motor step"
fmu = "HarnessMotor"
stop_time = 1.0
relative_tolerance = 1e-8
output_interval = 1e-3
signals = ["theta_m", "w_m", "i_a", "tau_m", "v", "tau_L"]
parameter_sets = ["nominal"]
'''


def require_real_fmu(stem):
    """Path of fmus/STEM.fmu, or skip when `make fmus` has not built it."""
    p = REAL_FMU_DIR / f"{stem}.fmu"
    if not p.is_file():
        pytest.skip(f"{p.relative_to(REPO)} not built (run `make fmus`)")
    return p
