#!/usr/bin/env python3
"""Write the FMI cross-check files of the paper's Table 2 case, simulated through the packed FMU
with fmpy.

The layout of the FMI cross-check repository (fmus/2.0/cs/<platform>/<tool>/<version>/<model>/):
DualRotorCasing_in.csv (the inputs, constant: LP 3000 rev/min, HP -1.7 x LP, the disc
unbalances at their start values),
DualRotorCasing_ref.csv (the reference outputs), DualRotorCasing_ref.opt (StartTime, StopTime,
StepSize, RelTol; the current rules' name) and DualRotorCasing_cc.opt (the same options under the
name of the earlier rules). CSVs: comma-separated, a header of variable names, time first,
Booleans as 0/1, every value with 17 significant digits.

The run is the DefaultExperiment's span from rest, 0 to 1 s, at a 1 ms communication step (the
FMU sub-steps internally): first contact at about 0.025 s, full annular rub from about 0.4 s.
The files go to --out (default data/cross-check/); scripts/build-fmu packs them into the
archive's extra/cross-check/. Rerun this script after a change of the physics, then
scripts/build-fmu; tests/python/test_cross_check.py checks that they still reproduce.
"""
import argparse
import os

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "fmu", "DualRotorCasing.fmu")
MODEL = "DualRotorCasing"

W3000 = 3000 * np.pi / 30
# The Table 2 speeds; every other input (the disc unbalances, U = 156e-6 kg m in Table 2) at its
# start value.
SPEEDS = {"lp.speed": W3000, "hp.speed": -1.7 * W3000}
OPTIONS = {"StartTime": 0.0, "StopTime": 1.0, "StepSize": 1e-3, "RelTol": 1e-4}
OUTPUTS = ["disc[1].ux", "disc[1].uy", "disc[3].ux", "disc[3].uy", "casing.node[2].ux",
           "casing.node[2].uy", "rub.penetration", "rub.normal_force", "rub.friction_force",
           "rub.contact", "lp.rub_torque", "lp.drive_torque"]


def write_table(path, rows):
    """Write a structured array as a cross-check CSV."""
    names = rows.dtype.names
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in rows:
            f.write(",".join(repr(int(v)) if isinstance(v, np.bool_) else "%.17g" % v for v in row) + "\n")


def read_options(path):
    """The options file: one `Name, value` per line."""
    opts = {}
    with open(path) as f:
        for line in f:
            name, value = line.split(",")
            opts[name.strip()] = float(value)
    return opts


def simulate(fmu, inputs, opts, outputs):
    """Simulate `fmu` as the options say, with the structured array `inputs` as input."""
    from fmpy import simulate_fmu
    return simulate_fmu(fmu, start_time=opts["StartTime"], stop_time=opts["StopTime"],
                        step_size=opts["StepSize"], output_interval=opts["StepSize"],
                        relative_tolerance=opts["RelTol"], input=inputs, output=outputs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=FMU)
    ap.add_argument("--out", default=os.path.join(ROOT, "data", "cross-check"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    from fmpy import read_model_description
    values = {v.name: SPEEDS.get(v.name, float(v.start))
              for v in read_model_description(a.fmu).modelVariables if v.causality == "input"}
    inputs = np.array([(OPTIONS[t], *values.values()) for t in ("StartTime", "StopTime")],
                      dtype=[("time", np.float64)] + [(n, np.float64) for n in values])
    write_table(os.path.join(a.out, f"{MODEL}_in.csv"), inputs)
    for suffix in ("_ref.opt", "_cc.opt"):
        with open(os.path.join(a.out, MODEL + suffix), "w") as f:
            f.writelines(f"{k}, {v!r}\n" for k, v in OPTIONS.items())
    r = simulate(a.fmu, inputs, OPTIONS, OUTPUTS)
    write_table(os.path.join(a.out, f"{MODEL}_ref.csv"), r[["time"] + OUTPUTS])
    print(f"wrote {MODEL}_in.csv, {MODEL}_ref.csv ({len(r)} rows), {MODEL}_ref.opt and {MODEL}_cc.opt to {a.out}")


if __name__ == "__main__":
    main()
