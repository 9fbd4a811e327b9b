"""Co-simulation configurations as SSP 1.0 archives (SSP standard, Modelica Association 2019).

What is checked, each against something the writer does not control:
- every .ssd and .ssv of the archive validates against the SSP 1.0 XML schemas that fmpy
  ships, and fmpy's SSP reader opens the archive;
- what fmpy's reader finds (components, FMU sources, connectors with their kind, type and
  unit, connections, bound parameter values) equals the configuration and the FMUs'
  model descriptions;
- ecos, loading the archive with its own SSP parser, computes what the project's master
  computes from the TOML configuration (so the archive carries every connection and
  parameter the system needs);
- the Table 3.1 variant binds the parameter set's values after the configuration's;
- the units' SI base forms follow the definitions of the SI (worked by hand below).
"""
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd, read_ssv

from pyharness import scenarios as sc
from pyharness.cosim import load_config, run_cosim
from pyharness.ecos_engine import load_ecospy
from pyharness.ssp import SSPExportError, write_ssp
from pyharness.units import UnitError, base_unit

CONFIGS = ["arm_pd", "arm_ctc_refaccel"]


@pytest.fixture(scope="module")
def archives(tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    return {c: write_ssp(c, d / f"{c}.ssp") for c in CONFIGS}


@pytest.mark.parametrize("config", CONFIGS)
def test_fmpy_reads_what_the_config_says(config, archives):
    cfg = load_config(config)
    ssd = read_ssd(str(archives[config]), validate=True)
    comps = {c.name: c for c in ssd.system.elements}
    assert set(comps) == set(cfg.fmus)
    with zipfile.ZipFile(archives[config]) as z:
        names = set(z.namelist())
    for name, spec in cfg.fmus.items():
        c = comps[name]
        assert c.source == f"resources/{spec.path.name}"
        assert c.source in names
        md = fmpy.read_model_description(str(spec.path))
        io = {v.name: v for v in md.modelVariables if v.causality in ("input", "output")}
        assert {k.name: k.kind for k in c.connectors} == {n: v.causality
                                                           for n, v in io.items()}
    conns = {(c.startElement + "." + c.startConnector, c.endElement + "." + c.endConnector)
             for c in ssd.system.connections}
    assert conns == {tuple(c) for c in cfg.connections}


def test_connector_units_are_the_fmus(archives):
    from lxml import etree
    with zipfile.ZipFile(archives["arm_pd"]) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
    plant = root.find(".//ssd:Component[@name='plant']", ns)
    units = {c.get("name"): c.find("ssc:Real", ns).get("unit")
             for c in plant.findall("ssd:Connectors/ssd:Connector", ns)}
    assert units["v1"] == "V" and units["qm1"] == "rad" and units["wm1"] == "rad/s"
    assert units["tau1"] == "N.m"
    declared = {u.get("name"): u.find("ssc:BaseUnit", ns).attrib
                for u in root.findall("ssd:Units/ssc:Unit", ns)}
    assert set(units.values()) <= set(declared)
    assert dict(declared["N.m"]) == {"kg": "1", "m": "2", "s": "-2"}


def test_bound_parameters_are_the_resolved_ones(archives):
    sets = sc.load_parameter_sets()
    expected = {}
    for s in ("nominal", "nominal_arm"):
        expected.update(sets[s].values)
    ps = read_ssv(str(archives["arm_pd"]), resource="resources/plant.ssv")
    got = {p.name: float(p.value) for p in ps.parameters}
    assert got == pytest.approx(expected, rel=0, abs=0)
    assert got["plant_m2"] == 0.93  # Table 2.1, typed independently of the sets file


def test_table31_variant_binds_the_accurate_plant_last(archives):
    from lxml import etree
    from fmpy.ssp.ssd import validate_tree
    with zipfile.ZipFile(archives["arm_pd"]) as z:
        assert "table31_accurate_plant.ssd" in z.namelist()
        root = etree.fromstring(z.read("table31_accurate_plant.ssd"))
    validate_tree(root, "SystemStructureDescription.xsd")
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    srcs = [b.get("source") for b in
            root.findall(".//ssd:Component[@name='plant']/ssd:ParameterBindings/"
                         "ssd:ParameterBinding", ns)]
    assert srcs == ["resources/plant.ssv", "resources/sets/table31_accurate_plant_plant.ssv"]
    ps = read_ssv(str(archives["arm_pd"]), resource=srcs[1])
    got = {p.name: float(p.value) for p in ps.parameters}
    # Table 3.1, 'accurate' column (thesis): R 4 Ohm, K 0.053, a1 0.35 m, m1 2.3 kg
    assert got["plant_R"] == 4.0 and got["plant_K"] == 0.053
    assert got["plant_a1"] == 0.35 and got["plant_m1"] == 2.3


@pytest.mark.parametrize("config", CONFIGS)
def test_ecos_runs_the_archive_as_the_master_runs_the_config(config, archives):
    ecospy = load_ecospy()
    cfg = load_config(config)
    h, stop = cfg.step, 1.0
    sim = ecospy.EcosSimulation(step_size=h, ssp_path=str(archives[config]))
    try:
        sim.init(parameter_set="config")
        cols = list(cfg.signals)
        ids = [cfg.signals[c].replace(".", "::", 1) for c in cols]
        rows = [[sim.get_real(i) for i in ids]]
        for _ in range(int(round(stop / h))):
            sim.step(1)
            rows.append([sim.get_real(i) for i in ids])
        sim.terminate()
    finally:
        sim.free()
    ref = run_cosim(config, method="jacobi", stop_time=stop)
    got = np.array(rows)
    for j, c in enumerate(cols):
        span = max(np.ptp(ref[c]), 1e-12)
        # before the stop time: see tests/cosim/test_ecos.py::_max_rel_diff
        assert np.max(np.abs(got[:-1, j] - ref[c][:-1])) / span < 1e-9, c


def test_refuses_a_path_without_ssp_suffix(tmp_path):
    with pytest.raises(SSPExportError, match=r"must end in \.ssp"):
        write_ssp("arm_pd", tmp_path / "arm_pd.zip")
    assert not list(tmp_path.iterdir())


@pytest.mark.parametrize("unit, exponents, factor", [
    ("N.m", {"kg": 1, "m": 2, "s": -2}, 1.0),                 # N = kg.m/s2
    ("N.m.s/rad", {"kg": 1, "m": 2, "s": -1, "rad": -1}, 1.0),
    ("V", {"kg": 1, "m": 2, "s": -3, "A": -1}, 1.0),          # V = W/A
    ("Ohm", {"kg": 1, "m": 2, "s": -3, "A": -2}, 1.0),        # Ohm = V/A
    ("H", {"kg": 1, "m": 2, "s": -2, "A": -2}, 1.0),          # H = Ohm.s
    ("kg.m2", {"kg": 1, "m": 2}, 1.0),
    ("rad/s2", {"rad": 1, "s": -2}, 1.0),
    ("V/(rad/s)", {"kg": 1, "m": 2, "s": -2, "A": -1, "rad": -1}, 1.0),
    ("V2", {"kg": 2, "m": 4, "s": -6, "A": -2}, 1.0),
    ("1", {}, 1.0),
    ("mm", {"m": 1}, 1e-3),
    ("deg", {"rad": 1}, np.pi / 180),
])
def test_base_units(unit, exponents, factor):
    b = base_unit(unit)
    assert b.exponents() == exponents
    assert b.factor == pytest.approx(factor, rel=1e-15)


def test_motor_constants_share_a_dimension():
    """A DC motor's torque constant [N.m/A] and back-emf constant [V.s/rad] are one."""
    a, b = base_unit("N.m/A"), base_unit("V.s/rad")
    assert {k: v for k, v in a.exponents().items()} == {"kg": 1, "m": 2, "s": -2, "A": -1}
    assert b.exponents() == {"kg": 1, "m": 2, "s": -2, "A": -1, "rad": -1}
    # they differ only by the radian, which SI counts as dimensionless (1 rad = 1 m/m)


@pytest.mark.parametrize("bad", ["furlong", "N..m", "N m", "(m", "m)"])
def test_bad_units_are_refused(bad):
    with pytest.raises(UnitError):
        base_unit(bad)
