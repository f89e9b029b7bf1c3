"""The engine-coupling example (examples/engine/): the SSP package against the SSP 1.0 schema
and the standard's rules, and the co-simulation master: coupling, rollback, refused steps."""
import math
import os
import sys
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "examples", "engine"))
import build_ssp  # noqa: E402
import plot_engine  # noqa: E402
import run_engine  # noqa: E402

NS = build_ssp.NS
XSD = os.path.join(ROOT, ".venv", "share", "ssp-1.0")
RPM = 30 / math.pi


@pytest.fixture(scope="module")
def ssp(fmu, tmp_path_factory):
    return build_ssp.build(str(tmp_path_factory.mktemp("engine")), fmu)


@pytest.fixture(scope="module")
def package(ssp, tmp_path_factory):
    d = tmp_path_factory.mktemp("unpacked")
    with zipfile.ZipFile(ssp) as z:
        z.extractall(d)
        names = z.namelist()
    return d, names


def test_ssp_files_validate_against_the_ssp_schemas(package):
    """SystemStructure.ssd and every parameter set against the SSP 1.0 XSDs (fetched from PyPI
    by scripts/setup-python; a missing schema is a failed set-up, not a skipped test)."""
    from lxml import etree
    d, names = package
    ssv = [n for n in names if n.endswith(".ssv")]
    assert ssv, names
    for name, xsd in [("SystemStructure.ssd", "SystemStructureDescription.xsd")] + \
            [(n, "SystemStructureParameterValues.xsd") for n in ssv]:
        schema = etree.XMLSchema(file=os.path.join(XSD, xsd))
        doc = etree.parse(str(d / name))
        assert schema.validate(doc), (name, [str(e) for e in schema.error_log])


def test_ssp_follows_the_standards_rules(package):
    """The rules of SSP 1.0 that a schema cannot express, checked against the FMUs themselves."""
    d, names = package
    assert "SystemStructure.ssd" in names  # the default SSD sits at the package root
    root = ET.parse(d / "SystemStructure.ssd").getroot()
    assert root.get("version") == "1.0"
    units = {u.get("name"): u.find("ssc:BaseUnit", NS).attrib
             for u in root.findall("ssd:Units/ssc:Unit", NS)}
    system = root.find("ssd:System", NS)
    elements = system.findall("ssd:Elements/ssd:Component", NS)
    assert len({e.get("name") for e in elements}) == len(elements)  # unique element names
    connectors = {}
    for e in elements:
        src = e.get("source")
        assert e.get("type") == "application/x-fmu-sharedlibrary" and src in names, src
        fmu = str(d / src)
        assert validate_fmu(fmu) == [], src
        md = {v.name: v for v in read_model_description(fmu).modelVariables}
        cons = e.findall("ssd:Connectors/ssd:Connector", NS)
        assert len({c.get("name") for c in cons}) == len(cons)  # unique connector names
        for c in cons:
            v = md[c.get("name")]  # every connector is a variable of the FMU ...
            assert c.get("kind") == v.causality  # ... with its causality,
            t = next(iter(c))
            assert t.tag == f"{{{NS['ssc']}}}{v.type}"  # its type
            if v.type == "Real":
                assert t.get("unit") == v.unit and (v.unit is None or v.unit in units)  # unit
            connectors[(e.get("name"), c.get("name"))] = (c.get("kind"), t.get("unit"))
        for b in e.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            assert b.get("source") in names
            ps = ET.parse(d / b.get("source")).getroot()
            ps_units = {u.get("name"): u.find("ssc:BaseUnit", NS).attrib
                        for u in ps.findall("ssv:Units/ssc:Unit", NS)}
            for p in ps.findall("ssv:Parameters/ssv:Parameter", NS):
                v = md[p.get("name")]
                assert v.causality == "parameter", p.get("name")
                value = next(iter(p))
                assert value.tag == f"{{{NS['ssv']}}}{v.type}", p.get("name")
                if v.type == "Real" and v.unit:
                    assert value.get("unit") == v.unit and v.unit in ps_units
    ends = []
    for k in system.findall("ssd:Connections/ssd:Connection", NS):
        start = connectors[(k.get("startElement"), k.get("startConnector"))]
        end = connectors[(k.get("endElement"), k.get("endConnector"))]
        assert start[0] in ("output", "calculatedParameter", "parameter", "inout")
        assert end[0] in ("input", "parameter", "inout")
        assert units.get(start[1]) == units.get(end[1])  # same physical unit at both ends
        ends.append((k.get("endElement"), k.get("endConnector")))
    assert len(ends) == len(set(ends))  # an input is driven by one connection at most
    # The loop is closed: both spool speeds drive the rotor, both rub torques load the spools.
    assert set(ends) == {("rotor", "lp.speed"), ("rotor", "hp.speed"),
                         ("spools", "lp.rub_torque"), ("spools", "hp.rub_torque")}
    de = root.find("ssd:DefaultExperiment", NS)
    assert float(de.get("startTime")) < float(de.get("stopTime"))


def test_ssd_tells_omsimulator_the_system_is_a_fixed_step_co_simulation(package):
    """OMSimulator adds a system only with its vendor annotation of the master: a fixed-step
    master whose step is the communication step the project's master takes by default."""
    d, _ = package
    system = ET.parse(d / "SystemStructure.ssd").getroot().find("ssd:System", NS)
    notes = system.findall("ssd:Annotations/ssc:Annotation", NS)
    assert [n.get("type") for n in notes] == ["org.openmodelica"]
    masters = notes[0].findall("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert len(masters) == 1
    m = masters[0].attrib
    assert m["description"] == "oms-ma"
    assert float(m["stepSize"]) == 1e-3 == run_engine.simulate.__defaults__[1]
    assert float(m["absoluteTolerance"]) > 0 and float(m["relativeTolerance"]) > 0


# A short run-up through the rub at the LP line's first forward resonance (point B, 2374 rev/min
# on the default geometry): from 2350 rev/min steady, the throttle ramps in 1 s to the steady
# state of 2550 rev/min; with the spools' 2.8 s time constant the LP spool reaches about 2420
# rev/min in the 2 s run, crossing point B. (The linear steady state it starts from already
# whirls beyond the clearance, so contact starts at once.)
THROTTLE = [f"spools.throttle.start={(2350 / 4000) ** 2}", f"spools.throttle.end={(2550 / 4000) ** 2}",
            "spools.throttle.ramp_start=0.0", "spools.throttle.ramp_time=1.0"]
STOP = 2.0
POINT_B = 2374.0  # rev/min: scripts/plot_campbell.py, f1 x forward lateral mode 1 at eta = -1.7


@pytest.fixture(scope="module")
def runs(ssp):
    rub = run_engine.simulate(ssp, STOP, 1e-3, THROTTLE, quiet=True)
    free = run_engine.simulate(ssp, STOP, 1e-3, THROTTLE + ["rotor.rub.enabled=false"], quiet=True)
    as_arrays = lambda rows: {k: np.array([r[k] for r in rows]) for k in rows[0]}
    return (as_arrays(rub[0]), rub[1]), (as_arrays(free[0]), free[1])


def test_coupled_run_up_rubs_and_rolls_back_at_contact(runs):
    (run, stats), (free, free_stats) = runs
    assert stats["refused"] is None and stats["unconverged"] == 0
    assert stats["steps"] == round(STOP / 1e-3)
    rpm = run["spools.lp.speed"] * RPM
    assert rpm[0] < POINT_B < rpm[-1], (rpm[0], rpm[-1])  # the run-up crosses point B
    assert np.any(run["rotor.rub.contact"] > 0.5) and not np.any(free["rotor.rub.contact"] > 0.5)
    # Rejections come from the rub torque jumping at contact: none without rub, some with it.
    assert free_stats["rejected"] == 0 and stats["rejected"] > 0
    assert np.all(run["iterations"][1:] >= 1)
    # Every rejected step lies at a time when the disc touched or had just left the casing.
    contact_t = run["time"][run["rotor.rub.contact"] > 0.5]
    for t in run["time"][run["iterations"] > 1]:
        assert np.min(np.abs(contact_t - t)) <= 2e-3 + 1e-12, t
    # Each step the rotor starts from the spool speeds of the step's start (it gets their slope
    # towards the step's end as an input derivative).
    for s in ("lp", "hp"):
        assert np.array_equal(run[f"rotor.{s}.speed"][1:], run[f"spools.{s}.speed"][:-1])


def test_rub_torque_slows_the_lp_spool_as_the_spool_equation_predicts(runs):
    """The LP speed the rub costs (with rub minus without) against its linearised prediction
    from the logged rub torque alone (plot_engine.predicted_speed_loss); the HP spool, which the
    rub does not touch, runs identically in both."""
    (run, _), (free, _) = runs
    assert np.array_equal(run["spools.hp.speed"], free["spools.hp.speed"])
    loss = run["spools.lp.speed"] - free["spools.lp.speed"]
    pred = plot_engine.predicted_speed_loss(run, 0.40, 4000 / RPM, 48.0)
    assert loss.min() < -0.05  # rad/s: the rub is felt
    assert np.max(np.abs(loss - pred)) < 0.02 * np.max(np.abs(loss))
    assert np.all(run["rotor.lp.rub_torque"] <= 0)  # friction drags the LP spool


def test_a_refused_step_ends_the_run_with_the_fmus_message(ssp):
    """With the engine-scale geometry and a clearance of 8 um at 3000 rev/min the rub turns into
    full annular rub with friction-driven backward whirl (dry whip): its friction torque, hundreds
    of N m, brakes the
    LP spool hard, until the penetration leaves the range of the penalty law and the rotor
    refuses the step. The master rolls back, keeps the accepted steps and reports the FMU's own
    message, which says what to change."""
    settle = [f"spools.throttle.start={(3000 / 4000) ** 2}", f"spools.throttle.end={(3000 / 4000) ** 2}",
              "rotor.rub.clearance=8e-6", "rotor.model.geometry=engine-scale-geometry.json"]
    rows, stats = run_engine.simulate(ssp, 3.0, 1e-3, settle, quiet=True)
    msg = stats["refused"]
    assert msg is not None and "rotor: " in msg, stats
    assert "rotor: fmi2DoStep" in msg and "`rub.stiffness`" in msg, msg
    assert 0 < stats["steps"] < 3000 and len(rows) == stats["steps"] + 1
    assert all(np.isfinite(v) for r in rows for v in r.values())
    assert min(r["rotor.lp.rub_torque"] for r in rows) < -100  # N m: the dry-whip drag
    assert rows[-1]["spools.lp.speed"] < 0.8 * rows[0]["spools.lp.speed"]  # it brakes the spool
