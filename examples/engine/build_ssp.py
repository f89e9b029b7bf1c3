#!/usr/bin/env python3
"""Build the engine run-up system as an SSP 1.0 package (System Structure and Parameterization):

    engine.ssp
      SystemStructure.ssd         components, connectors (with units), connections, units,
                                  default experiment, and OMSimulator's annotation of the
                                  system's fixed-step master (communication step 1 ms)
      resources/DualRotorCasing.fmu   the rotor-casing FMU (scripts/build-fmu)
      resources/SpoolDynamics.fmu     the spool dynamics, built here from spool_dynamics.py
                                      with pythonfmu
      resources/rotor-table2.ssv      the rotor's parameter set: the paper's Table 2 rub case
      resources/spools-runup.ssv      the spools' parameter set: the throttle run-up

The connectors of each component are read from its FMU's modelDescription.xml (name, kind,
type, unit), so the SSP cannot drift from the FMUs. The connections close the loop: the spool
speeds drive the rotor, the rotor's rub torques load the spools.

Usage: build_ssp.py [--out DIR] [--fmu PATH]; writes DIR/engine.ssp (default out/engine/).
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
ROTOR_FMU = os.path.join(TARGET, "fmu", "DualRotorCasing.fmu")

NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
      "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"}
for _p, _u in NS.items():
    ET.register_namespace(_p, _u)

# SI base-unit exponents of every unit the package uses (SSP 1.0, ssc:BaseUnit).
BASE_UNITS = {"rad/s": {"rad": "1", "s": "-1"}, "N.m": {"kg": "1", "m": "2", "s": "-2"},
              "N": {"kg": "1", "m": "1", "s": "-2"}, "m": {"m": "1"},
              "m/s2": {"m": "1", "s": "-2"}, "N/m": {"kg": "1", "s": "-2"},
              "kg.m": {"kg": "1", "m": "1"}, "kg.m2": {"kg": "1", "m": "2"}, "s": {"s": "1"},
              "m/s": {"m": "1", "s": "-1"}}

# (start component, start connector) -> (end component, end connector)
CONNECTIONS = [
    (("spools", "lp.speed"), ("rotor", "lp.speed")),
    (("spools", "hp.speed"), ("rotor", "hp.speed")),
    (("rotor", "lp.rub_torque"), ("spools", "lp.rub_torque")),
    (("rotor", "hp.rub_torque"), ("spools", "hp.rub_torque")),
]
# Further connectors exposed (recorded by the master, not connected).
EXPOSED = {
    "rotor": ["disc[1].ux", "disc[1].uy", "casing.node[2].ux", "casing.node[2].uy",
              "casing.node[2].ax", "casing.node[2].ay", "rub.normal_force",
              "rub.friction_force", "rub.contact", "lp.drive_torque", "hp.drive_torque"],
    "spools": ["throttle", "lp.turbine_torque", "hp.turbine_torque", "lp.drag_torque",
               "hp.drag_torque"],
}
# Parameter sets: the paper's Table 2 rub case for the rotor (stated explicitly, although they
# are the FMU's defaults, so that the system does not depend on them), the run-up for the spools.
ROTOR_TABLE2 = {"rub.enabled": True, "rub.stiffness": 8e6, "rub.friction": 0.3,
                "rub.clearance": 1e-4, "rub.casing_offset_x": 8e-5, "rub.casing_offset_y": 0.0,
                "solver.start_steady": True}
# (The unbalances, 156e-6 kg m on each disc in Table 2, are inputs of the rotor FMU, not
# parameters; unconnected, they stay at their start values, which are Table 2's.)
STOP_TIME = 20.0
# The communication step of the co-simulation (run_engine.py's default --step). OMSimulator
# reads it, with the tolerances of its fixed-step master, from a vendor annotation of the
# system; without one it cannot tell that the system is a co-simulation and refuses to add it.
COMM_STEP = 1e-3
OMS_TOLERANCE = 1e-4
# In initialisation order: the spools' initial speeds (their steady state) set the rotor's.
COMPONENTS = {"spools": "resources/SpoolDynamics.fmu", "rotor": "resources/DualRotorCasing.fmu"}
PARAMETER_SETS = {"rotor": "resources/rotor-table2.ssv", "spools": "resources/spools-runup.ssv"}


def q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


def build_spools_fmu(dest):
    """SpoolDynamics.fmu from spool_dynamics.py with pythonfmu (state get/set enabled)."""
    exe = os.path.join(os.path.dirname(sys.executable), "pythonfmu")
    subprocess.run([exe, "build", "-f", os.path.join(HERE, "spool_dynamics.py"),
                    "--handle-state", "-d", dest], check=True, stdout=subprocess.DEVNULL)
    return os.path.join(dest, "SpoolDynamics.fmu")


def variables(fmu):
    from fmpy import read_model_description
    return {v.name: v for v in read_model_description(fmu).modelVariables}


def add_units(parent, tag_prefix, names):
    units = ET.SubElement(parent, q(tag_prefix, "Units"))
    for name in sorted(names):
        u = ET.SubElement(units, q("ssc", "Unit"), name=name)
        ET.SubElement(u, q("ssc", "BaseUnit"), BASE_UNITS[name])


def type_element(parent, v, unit_attr=True):
    tag = {"Real": "Real", "Integer": "Integer", "Boolean": "Boolean", "String": "String"}[v.type]
    el = ET.SubElement(parent, q("ssc", tag))
    if unit_attr and v.type == "Real" and v.unit:
        el.set("unit", v.unit)
    return el


def parameter_set(name, values, md_vars):
    root = ET.Element(q("ssv", "ParameterSet"), version="1.0", name=name)
    params = ET.SubElement(root, q("ssv", "Parameters"))
    used = set()
    for pname, value in values.items():
        v = md_vars[pname]
        p = ET.SubElement(params, q("ssv", "Parameter"), name=pname)
        if v.type == "Boolean":
            ET.SubElement(p, q("ssv", "Boolean"), value="true" if value else "false")
        elif v.type == "Integer":
            ET.SubElement(p, q("ssv", "Integer"), value=str(int(value)))
        else:
            attrs = {"value": repr(float(value))}
            if v.unit:
                attrs["unit"] = v.unit
                used.add(v.unit)
            ET.SubElement(p, q("ssv", "Real"), attrs)
    if used:
        add_units(root, "ssv", used)
    return root


def system_description(md):
    root = ET.Element(q("ssd", "SystemStructureDescription"), version="1.0", name="EngineRunUp",
                      description="Dual-rotor-casing rub model coupled with LP/HP spool dynamics")
    system = ET.SubElement(root, q("ssd", "System"), name="Engine")
    elements = ET.SubElement(system, q("ssd", "Elements"))
    used = set()
    for comp, source in COMPONENTS.items():
        c = ET.SubElement(elements, q("ssd", "Component"), name=comp,
                          type="application/x-fmu-sharedlibrary", source=source)
        cons = ET.SubElement(c, q("ssd", "Connectors"))
        names = [n for (sc, n), _ in CONNECTIONS if sc == comp]
        names += [n for _, (ec, n) in CONNECTIONS if ec == comp]
        names += EXPOSED[comp]
        for n in dict.fromkeys(names):
            v = md[comp][n]
            con = ET.SubElement(cons, q("ssd", "Connector"), name=n, kind=v.causality)
            type_element(con, v)
            if v.type == "Real" and v.unit:
                used.add(v.unit)
        pb = ET.SubElement(c, q("ssd", "ParameterBindings"))
        ET.SubElement(pb, q("ssd", "ParameterBinding"), source=PARAMETER_SETS[comp],
                      type="application/x-ssp-parameter-set")
    conns = ET.SubElement(system, q("ssd", "Connections"))
    for (sc, sn), (ec, en) in CONNECTIONS:
        ET.SubElement(conns, q("ssd", "Connection"), startElement=sc, startConnector=sn,
                      endElement=ec, endConnector=en)
    simulation_information(system)
    add_units(root, "ssd", used)
    ET.SubElement(root, q("ssd", "DefaultExperiment"), startTime="0.0", stopTime=repr(STOP_TIME))
    return root


def simulation_information(system):
    """OMSimulator's annotation of a co-simulated system (SSP 1.0 allows vendor annotations in
    ssc:Annotation, named by their type): its fixed-step master with the communication step and
    tolerances. Other tools ignore it."""
    notes = ET.SubElement(system, q("ssd", "Annotations"))
    note = ET.SubElement(notes, q("ssc", "Annotation"), type="org.openmodelica")
    info = ET.SubElement(ET.SubElement(note, q("oms", "Annotations")),
                         q("oms", "SimulationInformation"))
    ET.SubElement(info, q("oms", "FixedStepMaster"), description="oms-ma",
                  stepSize=repr(COMM_STEP), absoluteTolerance=repr(OMS_TOLERANCE),
                  relativeTolerance=repr(OMS_TOLERANCE))


def write(tree_root, path):
    ET.indent(tree_root)
    ET.ElementTree(tree_root).write(path, xml_declaration=True, encoding="UTF-8")


def build(out_dir, rotor_fmu=ROTOR_FMU):
    os.makedirs(out_dir, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        res = os.path.join(tmp, "resources")
        os.makedirs(res)
        shutil.copy(rotor_fmu, os.path.join(res, "DualRotorCasing.fmu"))
        shutil.copy(build_spools_fmu(tmp), os.path.join(res, "SpoolDynamics.fmu"))
        md = {comp: variables(os.path.join(tmp, src)) for comp, src in COMPONENTS.items()}
        spools = {n: v.start for n, v in md["spools"].items() if v.causality == "parameter"}
        write(parameter_set("rotor-table2", ROTOR_TABLE2, md["rotor"]),
              os.path.join(tmp, PARAMETER_SETS["rotor"]))
        write(parameter_set("spools-runup", {n: float(s) for n, s in spools.items()}, md["spools"]),
              os.path.join(tmp, PARAMETER_SETS["spools"]))
        write(system_description(md), os.path.join(tmp, "SystemStructure.ssd"))
        ssp = os.path.join(out_dir, "engine.ssp")
        with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
            for name in ["SystemStructure.ssd", *PARAMETER_SETS.values(), *COMPONENTS.values()]:
                z.write(os.path.join(tmp, name), name)
    return ssp


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "engine"))
    ap.add_argument("--fmu", default=ROTOR_FMU, help="path of DualRotorCasing.fmu")
    a = ap.parse_args()
    if not os.path.exists(a.fmu):
        print(f"build_ssp: {a.fmu} not found; run scripts/build-fmu first", file=sys.stderr)
        return 1
    print(f"wrote {build(a.out, a.fmu)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
