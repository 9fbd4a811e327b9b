"""A co-simulation configuration as an SSP 1.0 archive (System Structure and Parameterization).

:func:`write_ssp` turns a :class:`~pyharness.cosim.CosimConfig` into a ``.ssp`` file that
other co-simulation tools open (ecos, fmpy's SSP reader, OMSimulator):

``SystemStructure.ssd``
    One ``ssd:Component`` per FMU (``source="resources/<fmu file>"``) with every input and
    output of the FMU as a typed ``ssd:Connector`` (``ssc:Real`` with its unit,
    ``ssc:Integer``, ``ssc:Boolean``), the configuration's connections, the units in SI
    base form (``ssd:Units``, from :mod:`pyharness.units`) and the configuration's start and
    stop times as ``ssd:DefaultExperiment``.
``resources/<component>.ssv``
    The component's parameter values as the configuration resolves them (its parameter sets
    of ``scenarios/parameter_sets.toml`` in order, then its ``parameters`` table), bound to
    the component by an ``ssd:ParameterBinding``. The parameter set is named ``"config"`` in
    every file.
``resources/sets/<set>.ssv`` and ``<set>.ssd``
    Every other parameter set of ``parameter_sets.toml`` whose names all belong to one or
    more of the FMUs (Table 3.1's structured cases, the disturbance torques): its values for
    each such component as an SSV file, and a variant of the system (SSP 1.0 section 5.1:
    further ``.ssd`` files at the root are variants) that binds it after the
    configuration's values, so that it wins (later bindings override earlier ones).
``resources/<fmu file>``
    The FMUs.

Every ``.ssd`` and ``.ssv`` is validated against the SSP 1.0 schemas shipped with fmpy before
the archive is written, and the archive is read back with :func:`fmpy.ssp.ssd.read_ssd`.
What SSP 1.0 cannot carry is kept in an ``ssc:Annotation`` of type
``org.pyharness.cosim`` on the system: the coupling method and order, the communication
step, the initialization sweeps, the solver tolerance and the recorded signals.
"""

from __future__ import annotations

import os
import tempfile
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

from . import scenarios as _sc
from .cosim_config import CosimConfig, _parameter_values, load_config
from .errors import CosimConfigError, SSPExportError, UnitError
from .fmu import read_fmu
from .units import base_unit

__all__ = ["SSPExportError", "write_ssp", "ANNOTATION_TYPE"]

ANNOTATION_TYPE = "org.pyharness.cosim"
"""``type`` of the annotation carrying the master's settings."""

_NS = ('xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
       'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
       'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"')
_TYPES = ("Real", "Integer", "Boolean", "String")
_TOOL = "pyharness"


def _num(v):
    return repr(float(v))


def _units_xml(units, indent):
    pad = indent + "  "
    out = []
    for u in sorted(units):
        b = base_unit(u)
        attrs = " ".join(f'{k}="{v}"' for k, v in b.exponents().items())
        if b.factor != 1.0:
            attrs += f' factor="{b.factor!r}"'
        if b.offset:
            attrs += f' offset="{b.offset!r}"'
        out.append(f"{indent}<ssc:Unit name={quoteattr(u)}>\n"
                   f"{pad}<ssc:BaseUnit {attrs.strip()}/>\n{indent}</ssc:Unit>")
    return "\n".join(out)


def _unit_of(var):
    u = getattr(var, "unit", None)
    if u is None and getattr(var, "declaredType", None) is not None:
        u = var.declaredType.unit
    return u


def _ssv(name, params, variables, where):
    """SSV text of one parameter set; params: name -> value; variables: name -> fmpy var."""
    units = set()
    rows = []
    for pname, value in params.items():
        var = variables.get(pname)
        if var is None:
            raise SSPExportError(f"{where}: parameter '{pname}' is not a variable of the FMU")
        t = var.type
        if t == "Real":
            unit = _unit_of(var)
            ua = f" unit={quoteattr(unit)}" if unit else ""
            if unit:
                units.add(unit)
            rows.append(f'    <ssv:Parameter name={quoteattr(pname)}>'
                        f'<ssv:Real value="{_num(value)}"{ua}/></ssv:Parameter>')
        elif t in ("Integer", "Enumeration"):
            rows.append(f'    <ssv:Parameter name={quoteattr(pname)}>'
                        f'<ssv:Integer value="{int(value)}"/></ssv:Parameter>')
        elif t == "Boolean":
            b = "true" if (value is True or str(value).lower() in ("1", "true", "1.0")) \
                else "false"
            rows.append(f'    <ssv:Parameter name={quoteattr(pname)}>'
                        f'<ssv:Boolean value="{b}"/></ssv:Parameter>')
        else:
            rows.append(f'    <ssv:Parameter name={quoteattr(pname)}>'
                        f'<ssv:String value={quoteattr(str(value))}/></ssv:Parameter>')
    text = (f'<?xml version="1.0" encoding="UTF-8"?>\n'
            f'<ssv:ParameterSet {_NS} version="1.0" name={quoteattr(name)}>\n'
            f'  <ssv:Parameters>\n' + "\n".join(rows) + "\n  </ssv:Parameters>\n")
    if units:
        text += "  <ssv:Units>\n" + _units_xml(units, "    ") + "\n  </ssv:Units>\n"
    return text + "</ssv:ParameterSet>\n"


def _connectors(info, units):
    rows = []
    for v in info.model_description.modelVariables:
        if v.causality not in ("input", "output"):
            continue
        t = v.type if v.type in _TYPES else ("Integer" if v.type == "Enumeration" else None)
        if t is None:
            continue
        ua = ""
        if t == "Real":
            unit = _unit_of(v)
            if unit:
                units.add(unit)
                ua = f" unit={quoteattr(unit)}"
        rows.append(f'          <ssd:Connector name={quoteattr(v.name)} kind="{v.causality}">'
                    f'<ssc:{t}{ua}/></ssd:Connector>')
    return rows


def _ssd(cfg, infos, bindings, variant=None):
    """SystemStructure text; bindings: component -> list of SSV resource paths."""
    units = set()
    comps = []
    for name, info in infos.items():
        rows = _connectors(info, units)
        block = [f'      <ssd:Component name={quoteattr(name)} '
                 f'type="application/x-fmu-sharedlibrary" '
                 f'source={quoteattr("resources/" + info.path.name)}>']
        if rows:
            block += ["        <ssd:Connectors>", *rows, "        </ssd:Connectors>"]
        if bindings.get(name):
            block.append("        <ssd:ParameterBindings>")
            block += [f'          <ssd:ParameterBinding source={quoteattr(src)}/>'
                      for src in bindings[name]]
            block.append("        </ssd:ParameterBindings>")
        block.append("      </ssd:Component>")
        comps.append("\n".join(block))
    conns = []
    for src, dst in cfg.connections:
        se, sc = src.split(".", 1)
        de, dc = dst.split(".", 1)
        conns.append(f'      <ssd:Connection startElement={quoteattr(se)} '
                     f'startConnector={quoteattr(sc)} endElement={quoteattr(de)} '
                     f'endConnector={quoteattr(dc)}/>')
    settings = [f'method={quoteattr(cfg.method)}', f'step="{_num(cfg.step)}"',
                f'order={quoteattr(" ".join(cfg.order))}',
                f'initIterations="{cfg.init_iterations}"']
    if cfg.relative_tolerance is not None:
        settings.append(f'relativeTolerance="{_num(cfg.relative_tolerance)}"')
    if cfg.output_interval is not None:
        settings.append(f'outputInterval="{_num(cfg.output_interval)}"')
    sig = "\n".join(f'            <pyh:Signal column={quoteattr(c)} variable={quoteattr(r)}/>'
                    for c, r in cfg.signals.items())
    name = cfg.name if variant is None else f"{cfg.name}:{variant}"
    desc = cfg.description or cfg.name
    if variant is not None:
        desc += f" (variant: parameter set '{variant}' applied after the configuration's)"
    text = [f'<?xml version="1.0" encoding="UTF-8"?>',
            f'<ssd:SystemStructureDescription {_NS} version="1.0" name={quoteattr(name)} '
            f'generationTool="{_TOOL}">',
            f'  <ssd:System name={quoteattr(cfg.name)} description={quoteattr(desc)}>',
            "    <ssd:Elements>", *comps, "    </ssd:Elements>"]
    if conns:
        text += ["    <ssd:Connections>", *conns, "    </ssd:Connections>"]
    text += ["    <ssd:Annotations>",
             f'      <ssc:Annotation type="{ANNOTATION_TYPE}">',
             f'        <pyh:Master xmlns:pyh="urn:pyharness:cosim" {" ".join(settings)}>',
             "          <pyh:Signals>", *([sig] if sig else []), "          </pyh:Signals>",
             "        </pyh:Master>",
             "      </ssc:Annotation>",
             "    </ssd:Annotations>",
             "  </ssd:System>"]
    if units:
        text += ["  <ssd:Units>", _units_xml(units, "    "), "  </ssd:Units>"]
    text += [f'  <ssd:DefaultExperiment startTime="{_num(cfg.start_time)}" '
             f'stopTime="{_num(cfg.stop_time)}"/>',
             "</ssd:SystemStructureDescription>", ""]
    return "\n".join(text)


def _validate(text, schema, what):
    from lxml import etree
    from fmpy.ssp.ssd import validate_tree
    try:
        root = etree.fromstring(text.encode())
        validate_tree(root, schema)
    except Exception as exc:  # fmpy raises a plain Exception listing the schema errors
        raise SSPExportError(f"{what} does not validate against {schema}: {exc}") from exc


def _variant_sets(sets, infos, used):
    """Parameter sets not used by the config whose names all belong to some FMUs."""
    out = {}
    for sname, pset in sets.items():
        if sname in used or not pset.values:
            continue
        per = {}
        rest = set(pset.values)
        for comp, info in infos.items():
            mine = {k: v for k, v in pset.values.items()
                    if k in info.variables and info.variables[k].causality == "parameter"}
            if mine:
                per[comp] = mine
                rest -= set(mine)
        if per and not rest:
            out[sname] = per
    return out


def write_ssp(config, path, *, fmu_dir=None, cosim_dir=None, scenario_dir=None,
              variants=True):
    """Write a co-simulation configuration as an SSP 1.0 archive.

    Parameters
    ----------
    config : CosimConfig or str or path-like
        A configuration, or a file (path or stem in ``cosim/``).
    path : path-like
        The ``.ssp`` file to write; replaced atomically.
    fmu_dir, cosim_dir, scenario_dir : path-like, optional
        As in :func:`pyharness.cosim.run_cosim`.
    variants : bool
        Also write the parameter sets the configuration does not use as variants
        (``<set>.ssd`` + ``resources/sets/<set>.ssv``).

    Returns
    -------
    Path
        The archive.

    Raises
    ------
    SSPExportError
        A unit without an SI form, an SSD or SSV that fails the SSP 1.0 schemas, a path
        that does not end in ``.ssp``.
    CosimConfigError
        The configuration itself is invalid (unknown parameter set, ...).
    """
    if not isinstance(config, CosimConfig):
        config = load_config(config, cosim_dir=cosim_dir, fmu_dir=fmu_dir)
    cfg = config
    path = Path(path)
    if path.suffix != ".ssp":
        raise SSPExportError(f"{path}: an SSP archive must end in .ssp", source=cfg.name)
    infos = {name: read_fmu(spec.path) for name, spec in cfg.fmus.items()}
    names = [i.path.name for i in infos.values()]
    if len(set(names)) != len(names):
        raise SSPExportError("two components use FMU files of the same name; SSP keeps "
                             "them under resources/<file>", source=cfg.name)
    sets = _sc.load_parameter_sets(scenario_dir)
    values, _origin, problems = _parameter_values(cfg, sets)
    if problems:
        raise CosimConfigError(problems, source=cfg.name)

    files = {}
    bindings = {}
    try:
        for comp, vals in values.items():
            if vals:
                res = f"resources/{comp}.ssv"
                files[res] = _ssv("config", vals, infos[comp].variables, f"fmus.{comp}")
                bindings[comp] = [res]
        files["SystemStructure.ssd"] = _ssd(cfg, infos, bindings)
        if variants:
            used = {s for spec in cfg.fmus.values() for s in spec.parameter_sets}
            for sname, per in _variant_sets(sets, infos, used).items():
                vb = {c: list(b) for c, b in bindings.items()}
                for comp, vals in per.items():
                    res = f"resources/sets/{sname}_{comp}.ssv"
                    files[res] = _ssv(sname, vals, infos[comp].variables,
                                      f"parameter set {sname}")
                    vb.setdefault(comp, []).append(res)
                files[f"{sname}.ssd"] = _ssd(cfg, infos, vb, variant=sname)
    except UnitError as exc:
        raise SSPExportError(str(exc), source=cfg.name) from exc
    for fname, text in files.items():
        schema = ("SystemStructureDescription.xsd" if fname.endswith(".ssd")
                  else "SystemStructureParameterValues.xsd")
        _validate(text, schema, fname)

    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            for fname, text in files.items():
                z.writestr(fname, text)
            for info in infos.values():
                z.write(info.path, f"resources/{info.path.name}")
        from fmpy.ssp.ssd import read_ssd
        try:
            read_ssd(tmp, validate=True)
        except Exception as exc:  # fmpy's reader raises plain exceptions
            raise SSPExportError(f"{path}: fmpy's SSP reader refuses the archive: {exc}",
                                 source=cfg.name) from exc
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def _umask():
    m = os.umask(0)
    os.umask(m)
    return m
