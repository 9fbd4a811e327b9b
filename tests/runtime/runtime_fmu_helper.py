"""Build test FMUs from a hand-written model C file and the shared runtime.

The compiler call is the exporter's build line; the modelDescription.xml
is written from a short variable table given by each test.
"""
from __future__ import annotations

import subprocess
import zipfile
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import fmpy

REPO = Path(__file__).resolve().parents[2]
RUNTIME_DIR = REPO / "pyharness" / "exporter" / "runtime"
MODELS_DIR = Path(__file__).resolve().parent / "models"
FMI_HEADERS = Path(fmpy.__file__).resolve().parent / "c-code"
RUNTIME_SOURCES = ["fmi2_runtime.c", "integrator.c", "linalg.c"]


@dataclass
class Var:
    name: str
    vr: int
    causality: str = "local"
    variability: str = "continuous"
    initial: str | None = None
    type: str = "Real"
    start: float | int | bool | None = None
    derivative_of: str | None = None  # name of the state for der() variables


def build_command(model_c: Path, out_so: Path) -> list[str]:
    return (["gcc", "-shared", "-fPIC", "-O2", "-Wall", "-Werror",
             f"-I{FMI_HEADERS}", f"-I{RUNTIME_DIR}", str(model_c)]
            + [str(RUNTIME_DIR / s) for s in RUNTIME_SOURCES]
            + ["-lm", "-o", str(out_so)])


def model_description(identifier: str, guid: str, variables: list[Var],
                      n_event_indicators: int, start_time: float = 0.0,
                      stop_time: float = 1.0, tolerance: float = 1e-6,
                      step_size: float | None = None) -> str:
    index = {v.name: i + 1 for i, v in enumerate(variables)}
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<fmiModelDescription fmiVersion="2.0" modelName={quoteattr(identifier)} '
        f'guid={quoteattr(guid)} generationTool="runtime tests" '
        f'variableNamingConvention="structured" '
        f'numberOfEventIndicators="{n_event_indicators}">',
        f'  <ModelExchange modelIdentifier="{identifier}" '
        f'canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="false" '
        f'canSerializeFMUstate="false" providesDirectionalDerivative="true"/>',
        f'  <CoSimulation modelIdentifier="{identifier}" '
        f'canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" '
        f'maxOutputDerivativeOrder="0" canRunAsynchronuously="false" '
        f'canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="false" '
        f'canSerializeFMUstate="false" providesDirectionalDerivative="true"/>',
        '  <DefaultExperiment startTime="%r" stopTime="%r" tolerance="%r"%s/>' % (
            start_time, stop_time, tolerance,
            "" if step_size is None else ' stepSize="%r"' % step_size),
        '  <ModelVariables>',
    ]
    for v in variables:
        attrs = (f'name={quoteattr(v.name)} valueReference="{v.vr}" '
                 f'causality="{v.causality}" variability="{v.variability}"')
        if v.initial is not None:
            attrs += f' initial="{v.initial}"'
        tattrs = ""
        if v.start is not None:
            s = v.start
            if v.type == "Boolean":
                s = "true" if s else "false"
            tattrs += f' start="{s!r}"' if v.type == "Real" else f' start="{s}"'
        if v.derivative_of is not None:
            tattrs += f' derivative="{index[v.derivative_of]}"'
        lines.append(f'    <ScalarVariable {attrs}><{v.type}{tattrs}/></ScalarVariable>')
    lines.append('  </ModelVariables>')

    outputs = [v for v in variables if v.causality == "output"]
    derivs = [v for v in variables if v.derivative_of is not None]
    initial_unknowns = set()
    for v in outputs:
        if v.initial in ("approx", "calculated"):
            initial_unknowns.add(v.name)
    for v in variables:
        if v.causality == "calculatedParameter":
            initial_unknowns.add(v.name)
    for d in derivs:
        for name in (d.name, d.derivative_of):
            w = variables[index[name] - 1]
            if w.initial in ("approx", "calculated"):
                initial_unknowns.add(name)

    lines.append('  <ModelStructure>')
    lines.append('    <Outputs>')
    lines += [f'      <Unknown index="{index[v.name]}"/>' for v in outputs]
    lines.append('    </Outputs>')
    lines.append('    <Derivatives>')
    lines += [f'      <Unknown index="{index[v.name]}"/>' for v in derivs]
    lines.append('    </Derivatives>')
    lines.append('    <InitialUnknowns>')
    lines += [f'      <Unknown index="{i}"/>'
              for i in sorted(index[n] for n in initial_unknowns)]
    lines.append('    </InitialUnknowns>')
    lines.append('  </ModelStructure>')
    lines.append('</fmiModelDescription>')
    return "\n".join(lines) + "\n"


def build_fmu(model_c: Path, identifier: str, xml: str, workdir: Path) -> Path:
    """Compile model_c with the runtime and zip it into <workdir>/<identifier>.fmu."""
    workdir.mkdir(parents=True, exist_ok=True)
    so = workdir / f"{identifier}.so"
    proc = subprocess.run(build_command(model_c, so), capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"build of {model_c.name} failed:\n{proc.stderr}")
    fmu = workdir / f"{identifier}.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("modelDescription.xml", xml)
        zf.write(so, f"binaries/linux64/{identifier}.so")
    return fmu


class LogCollector:
    """fmi2 logger callback for fmpy.simulate_fmu(logger=...) keeping messages."""

    def __init__(self):
        self.records: list[tuple[int, str, str]] = []

    def __call__(self, env, instance_name, status, category, message):
        self.records.append((status, category.decode(), message.decode()))

    def text(self) -> str:
        return "\n".join(m for _, _, m in self.records)


def open_fmu(path: Path, kind: str, log: LogCollector, instance_name: str = "inst"):
    """Instantiate an FMU directly (fmpy's low-level classes) with a logger.

    kind is 'ModelExchange' or 'CoSimulation'.  Returns the fmpy FMU object.
    """
    from ctypes import byref

    from fmpy import calloc, free
    from fmpy.fmi2 import (FMU2Model, FMU2Slave, fmi2CallbackAllocateMemoryTYPE,
                           fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    md = fmpy.read_model_description(str(path))
    unzipdir = fmpy.extract(str(path))
    cls = FMU2Slave if kind == "CoSimulation" else FMU2Model
    ident = (md.coSimulation if kind == "CoSimulation" else md.modelExchange).modelIdentifier
    fmu = cls(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=ident,
              instanceName=instance_name)
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    fmu.instantiate(callbacks=cb)
    fmu._test_callbacks = cb  # keep the ctypes callbacks alive
    fmu.model_description = md
    return fmu
