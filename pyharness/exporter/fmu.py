"""Packaging: from a translated model (:mod:`translate`) to a validated FMI 2.0 FMU (ME +
CS in one): modelDescription.xml, gcc with the runtime, zip, fmpy's validator."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from . import ast as A
from .errors import CompilerFailure, ValidationFailure
from .library import Library
from .translate import translate

__all__ = ["build_fmu", "sanitize_identifier", "RUNTIME_DIR", "fmi_headers_dir", "TOOL_NAME"]

RUNTIME_DIR = Path(__file__).with_name("runtime")
RUNTIME_SOURCES = ["fmi2_runtime.c", "integrator.c", "linalg.c"]
TOOL_NAME = "pyharness builtin exporter"


def fmi_headers_dir() -> Path:
    import fmpy
    return Path(fmpy.__file__).with_name("c-code")


def sanitize_identifier(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_]", "_", name)


class _Var:
    def __init__(self, name, vr, type_, causality, variability, initial=None, start=None,
                 description="", unit=None, derivative_of=None, min_=None, max_=None,
                 nominal=None, quantity=None, display_unit=None):
        self.__dict__.update(locals())
        del self.__dict__["self"]


def _attr_text(v, name):
    src = v.attrs.get(name)
    if src is None:
        return None
    e = src[0]
    if isinstance(e, A.Str):
        return e.value
    return None


def build_model(lib: Library, model: str, identifier=None, notes=None):
    """Translate one model (:func:`translate.translate`) and describe it: returns the flat
    model, its analysis, the identifier, the GUID, the C code and modelDescription.xml.
    ``notes`` (a list) receives what the description had to leave out."""
    identifier = identifier or sanitize_identifier(model)
    tr = translate(lib, model, identifier)
    fm, an, table = tr.fm, tr.an, tr.an.values
    deriv_index = {d: s for s, d in zip(an.states, an.derivatives)}
    xml = model_description(fm, an, identifier, tr.guid, table.values, table.info,
                            deriv_index, set(an.states), set(an.freed), table.calc_start,
                            notes=notes)
    return fm, an, identifier, tr.guid, tr.c_text, xml


def _der_unit(base):
    """Unit of a time derivative: rad -> rad/s, rad/s -> rad/s2, m/s2 -> m/s3."""
    if not base or base == "1":
        return "1/s" if base else None
    for suffix, nxt in (("/s3", "/s4"), ("/s2", "/s3"), ("/s", "/s2")):
        if base.endswith(suffix):
            return base[: -len(suffix)] + nxt
    return f"{base}/s"


def _display_unit(unit, display, displays, notes):
    """``display`` when its conversion from ``unit`` is known (then kept in ``displays``:
    unit -> {display: (factor, offset)}), else None and one note per unit and display."""
    from ..units import UnitError, display_conversion
    if not display or display == unit:   # the default display unit is the unit itself
        return None
    if display in displays.get(unit, {}):
        return display
    try:
        conv = display_conversion(unit, display) if unit else None
    except UnitError as exc:
        conv, why = None, str(exc)
    else:
        why = "the variable has no unit"
    if conv is None:
        note = (f"displayUnit '{display}' of unit '{unit or ''}' left out of "
                f"modelDescription.xml: its conversion is not known ({why})")
        if notes is not None and note not in notes:
            notes.append(note)
        return None
    displays.setdefault(unit, {})[display] = conv
    return display


def _unit_definitions(units, displays):
    """<UnitDefinitions>: every unit, with its <DisplayUnit> factor and offset
    (FMI 2.0 section 2.2.2: display value = factor * value + offset)."""
    if not units:
        return []
    out = ["  <UnitDefinitions>"]
    for u in sorted(units):
        shown = displays.get(u)
        if not shown:
            out.append(f"    <Unit name={quoteattr(u)}/>")
            continue
        out.append(f"    <Unit name={quoteattr(u)}>")
        out += [f'      <DisplayUnit name={quoteattr(d)} factor="{f!r}" offset="{o!r}"/>'
                for d, (f, o) in sorted(shown.items())]
        out.append("    </Unit>")
    out.append("  </UnitDefinitions>")
    return out


def model_description(fm, an, identifier, guid, values, pinfo, deriv_index, state_set,
                      freed=frozenset(), calc_start=frozenset(), notes=None):
    rows = []
    index = {}
    units = set()
    displays = {}       # unit -> {displayUnit: (factor, offset)}
    enums = {}          # name -> enumeration ClassDef of a variable (FMI 2.0 section 2.2.3)
    disc = an.discrete
    for v in fm.vars:
        if v.hidden and not any(s in deriv_index or s in state_set
                                for s in v.symbols.reshape(-1)):
            continue
        if v.type == "String":
            continue
        unit = _attr_text(v, "unit") if not v.name.startswith("der(") else None
        if v.name.startswith("der(") and getattr(v, "der_unit", None) is not None:
            base = v.der_unit[0].value if isinstance(v.der_unit[0], A.Str) else None
            unit = _der_unit(base)
        quantity = display = None
        if v.type == "Real" and not v.name.startswith("der("):
            quantity = _attr_text(v, "quantity") or None
            display = _display_unit(unit, _attr_text(v, "displayUnit"), displays, notes)
        for k, (name, s) in enumerate(zip(v.element_names(), v.symbols.reshape(-1))):
            vr = v.vr + k
            start = None
            deriv_of = None
            if vr in pinfo:
                caus, var_, initial, start = pinfo[vr]
            elif v.causality == "input" and v.top_level:
                caus, var_, initial = "input", ("continuous" if v.type == "Real" and
                                                s not in disc else "discrete"), None
                start = values[vr]
            elif v.causality == "independent":       # time, in a model without variables
                caus, var_, initial = "independent", "continuous", None
            else:
                caus = "output" if (v.causality == "output" and v.top_level) else "local"
                var_ = "discrete" if (s in disc or v.type != "Real") else "continuous"
                if s in state_set and s in freed:
                    initial, start = "approx", values[vr]   # set by initial equations
                elif s in state_set:
                    initial = "calculated" if v.name in calc_start else "exact"
                    start = None if initial == "calculated" else values[vr]
                elif s in disc:
                    initial = "calculated" if v.name in calc_start else "exact"
                    start = None if initial == "calculated" else values[vr]
                else:
                    initial = "calculated"
                if s in deriv_index:
                    deriv_of = deriv_index[s]
            index[s] = len(rows) + 1
            rows.append(_Var(name, vr, v.type, caus, var_, initial, start, v.description, unit,
                             deriv_of, _attr_text(v, "min"), _attr_text(v, "max"),
                             quantity=quantity, display_unit=display))
            if v.enum is not None:
                rows[-1].type_, rows[-1].declared = "Enumeration", v.enum.full_name
                enums[v.enum.full_name] = v.enum
            if unit:
                units.add(unit)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<fmiModelDescription fmiVersion="2.0" modelName={quoteattr(fm.name)} '
             f'guid={quoteattr(guid)} description={quoteattr(fm.description)} '
             f'generationTool={quoteattr(TOOL_NAME)} variableNamingConvention="structured" '
             f'numberOfEventIndicators="{len(fm.relations)}">',
             f'  <ModelExchange modelIdentifier="{identifier}" '
             'canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" '
             'canSerializeFMUstate="true" providesDirectionalDerivative="true">',
             '    <SourceFiles>',
             *[f'      <File name="{n}"/>' for n in ["model.c"] + RUNTIME_SOURCES],
             '    </SourceFiles>',
             '  </ModelExchange>',
             f'  <CoSimulation modelIdentifier="{identifier}" '
             'canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" '
             'maxOutputDerivativeOrder="0" canRunAsynchronuously="false" '
             'canNotUseMemoryManagementFunctions="false" canGetAndSetFMUstate="true" '
             'canSerializeFMUstate="true" providesDirectionalDerivative="true">',
             '    <SourceFiles>',
             *[f'      <File name="{n}"/>' for n in ["model.c"] + RUNTIME_SOURCES],
             '    </SourceFiles>',
             '  </CoSimulation>']
    lines += _unit_definitions(units, displays)
    lines += _type_definitions(enums)
    exp = fm.experiment
    attrs = f'startTime="{exp.get("StartTime", 0.0)!r}" stopTime="{exp.get("StopTime", 1.0)!r}"'
    attrs += f' tolerance="{exp.get("Tolerance", 1e-6)!r}"'
    if "Interval" in exp:
        attrs += f' stepSize="{exp["Interval"]!r}"'
    lines.append(f"  <DefaultExperiment {attrs}/>")
    lines.append("  <ModelVariables>")
    for row in rows:
        a = (f'name={quoteattr(row.name)} valueReference="{row.vr}" '
             f'description={quoteattr(row.description)} '
             f'causality="{row.causality}" variability="{row.variability}"')
        if row.initial is not None and row.causality not in ("input",):
            a += f' initial="{row.initial}"'
        t = ""
        if row.start is not None:
            if row.type_ == "Boolean":
                t += f' start="{"true" if row.start else "false"}"'
            elif row.type_ in ("Integer", "Enumeration"):
                t += f' start="{int(row.start)}"'
            else:
                t += f' start="{float(row.start)!r}"'
        if row.type_ == "Real" and row.quantity:
            t = f" quantity={quoteattr(row.quantity)}" + t
        if row.unit and row.type_ == "Real":
            t += f" unit={quoteattr(row.unit)}"
        if row.type_ == "Real" and row.display_unit:
            t += f" displayUnit={quoteattr(row.display_unit)}"
        if row.type_ == "Enumeration":
            t = f" declaredType={quoteattr(row.declared)}" + t
        if row.derivative_of is not None:
            t += f' derivative="{index[row.derivative_of]}"'
        lines.append(f"    <ScalarVariable {a}><{row.type_}{t}/></ScalarVariable>")
    lines.append("  </ModelVariables>")
    outputs = [r for r in rows if r.causality == "output"]
    derivs = [r for r in rows if r.derivative_of is not None]
    init_unknowns = set()
    for r in rows:
        if (r.causality == "output" and r.initial in ("approx", "calculated")) or \
                r.causality == "calculatedParameter":
            init_unknowns.add(index_of(rows, r))
        if r.derivative_of is not None:
            if r.initial in ("approx", "calculated", None):
                init_unknowns.add(index_of(rows, r))
            st = rows[index[r.derivative_of] - 1]
            if st.initial in ("approx", "calculated"):
                init_unknowns.add(index[r.derivative_of])
    lines.append("  <ModelStructure>")
    for tag, idxs in (("Outputs", [index_of(rows, r) for r in outputs]),
                      ("Derivatives", [index_of(rows, r) for r in derivs]),
                      ("InitialUnknowns", sorted(init_unknowns))):
        if idxs:   # the schema forbids empty lists
            lines.append(f"    <{tag}>")
            lines += [f'      <Unknown index="{i}"/>' for i in idxs]
            lines.append(f"    </{tag}>")
    lines.append("  </ModelStructure>")
    lines.append("</fmiModelDescription>")
    return "\n".join(lines) + "\n"


def _type_definitions(enums):
    """<TypeDefinitions> with one <SimpleType><Enumeration> per enumeration type of the
    variables, its items numbered 1..n like the ordinals the model computes with (FMI 2.0
    section 2.2.3; Modelica 4.9.5.2: Integer(E.e1) = 1)."""
    if not enums:
        return []
    out = ["  <TypeDefinitions>"]
    for name in sorted(enums):
        cls = enums[name]
        out.append(f"    <SimpleType name={quoteattr(name)} "
                   f"description={quoteattr(cls.description)}>")
        out.append("      <Enumeration>")
        out += [f"        <Item name={quoteattr(lit)} value=\"{k}\" "
                f"description={quoteattr(desc)}/>"
                for k, (lit, desc) in enumerate(cls.enum_literals, 1)]
        out.append("      </Enumeration>")
        out.append("    </SimpleType>")
    out.append("  </TypeDefinitions>")
    return out


def index_of(rows, r):
    return rows.index(r) + 1


def compile_shared(c_path: Path, out_so: Path, cc=None):
    cc = cc or os.environ.get("CC", "gcc")
    cmd = [cc, "-shared", "-fPIC", "-O2", "-Wall", "-Werror", "-Wno-unused-but-set-variable",
           "-Wno-unused-variable", "-Wno-unused-function",
           f"-I{fmi_headers_dir()}", f"-I{RUNTIME_DIR}", str(c_path),
           *[str(RUNTIME_DIR / s) for s in RUNTIME_SOURCES], "-lm", "-o", str(out_so)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except FileNotFoundError:
        raise CompilerFailure(c_path, f"C compiler '{cc}' not found")
    if proc.returncode != 0:
        raise CompilerFailure(c_path, proc.stderr.strip() or proc.stdout.strip())


def build_fmu(mo_file, model, out_dir, identifier=None, validate=True, work_dir=None,
              extra_paths=(), log=None):
    """Export ``model`` defined in (or reachable from) ``mo_file`` as ``out_dir/<id>.fmu``.

    Parameters
    ----------
    mo_file : path
        A ``.mo`` file; when it lies inside a package directory the whole package is loaded.
    model : str
        Full class name, e.g. ``ArmTracking.Scenarios.MotorStep``.
    out_dir : path
        Directory for the FMU.
    identifier : str, optional
        FMI model identifier; defaults to the class name with dots as underscores.
    validate : bool
        Run fmpy's validator on the result and raise :class:`ValidationFailure` on problems.
    log : callable, optional
        Receives one line per thing the modelDescription.xml leaves out (a displayUnit
        whose conversion is not known, once per unit); default: printed on stderr.

    Returns
    -------
    pathlib.Path
        The FMU written.
    """
    lib = Library()
    lib.load(mo_file)
    for p in extra_paths:
        lib.load(p)
    notes = []
    fm, an, ident, guid, c_text, xml = build_model(lib, model, identifier, notes=notes)
    if log is None:
        import sys

        def log(line):
            print(line, file=sys.stderr)
    for line in notes:
        log(f"{model}: {line}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    work = Path(work_dir) if work_dir else out_dir / ".build" / ident
    if work.exists():
        shutil.rmtree(work)
    (work / "sources").mkdir(parents=True)
    (work / "binaries" / "linux64").mkdir(parents=True)
    c_path = work / "sources" / "model.c"
    c_path.write_text(c_text)
    for s in RUNTIME_SOURCES + ["model_interface.h", "integrator.h"]:
        shutil.copy(RUNTIME_DIR / s, work / "sources" / s)
    (work / "modelDescription.xml").write_text(xml)
    compile_shared(c_path, work / "binaries" / "linux64" / f"{ident}.so")
    fmu_path = out_dir / f"{ident}.fmu"
    tmp = fmu_path.with_suffix(".fmu.tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for p in sorted(work.rglob("*")):
            if p.is_file():
                z.write(p, p.relative_to(work).as_posix())
    if validate:
        from fmpy.validation import validate_fmu
        problems = validate_fmu(str(tmp))
        if problems:
            tmp.unlink()
            raise ValidationFailure(fmu_path, problems)
    os.replace(tmp, fmu_path)
    return fmu_path
