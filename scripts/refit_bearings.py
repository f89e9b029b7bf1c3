#!/usr/bin/env python3
"""Refit rotor bearing stiffnesses of a geometry so that its undamped natural frequencies at rest
match the paper's Table 1 (24.277, 35.002 x2, 74.714, 94.122 x2 Hz).

    .venv/bin/python scripts/refit_bearings.py data/engine-scale-geometry.json            # report
    .venv/bin/python scripts/refit_bearings.py data/engine-scale-geometry.json --write    # refit

The frequencies come from `target/release/dual-rotor modal --geometry FILE` on the geometry with
its damping removed (scripts/geometry_targets.py's table1()). The named bearings (default b1-b4,
the rotor bearings; kxx = kyy) are scaled by factors exp(p - 1) that scipy's least_squares finds:
residuals are the relative errors of the six frequencies, plus REG times (p - 1), so that of the many
fits of four stiffnesses to two lateral pairs the one nearest the starting values is taken. The
torsion modes do not depend on the bearings. Prints the multipliers, the new stiffnesses and
Table 1 before and after; --write stores the result in the file (also --out FILE).
"""
import argparse
import json
import math
import os
import sys

import numpy as np
from scipy.optimize import least_squares

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import geometry_targets as gt  # noqa: E402

REG = 1e-3
# The tool prints frequencies to 1e-6 Hz (about 3e-8 relative): finite differences of 1e-4 in
# log k resolve the Jacobian well above that.


def with_factors(data, names, p):
    g = json.loads(json.dumps(data))
    for b in g["bearings"]:
        if b["name"] in names:
            f = math.exp(p[names.index(b["name"])] - 1.0)
            for k in ("kxx_N_per_m", "kyy_N_per_m"):
                b[k] *= f
    return g


def residuals(data, names, p, bin_path):
    t = gt.table1(with_factors(data, names, p), bin_path)
    err = [m["error_pct"] / 100.0 for m in t["modes"]]
    if len(err) < len(gt.TABLE1):
        err += [1.0] * (len(gt.TABLE1) - len(err))
    return np.array(err + list(REG * (np.asarray(p) - 1.0)))


def refit(data, names=("b1", "b2", "b3", "b4"), bin_path=None):
    """The geometry data with the named bearings refitted, and the least-squares result."""
    bin_path = bin_path or os.path.join(gt.common.ROOT, "target", "release", "dual-rotor")
    names = list(names)
    # p = 1 + log(k / k_start): scipy's relative finite-difference step needs p away from 0.
    res = least_squares(lambda p: residuals(data, names, p, bin_path), np.ones(len(names)),
                        diff_step=1e-4, xtol=1e-10, ftol=1e-10, gtol=1e-10)
    return with_factors(data, names, res.x), res


def show(title, t):
    print(f"{title}: max |error| {t['max_abs_error_pct']:.4f} %, types match {t['types_match']}")
    for m in t["modes"]:
        print(f"  mode {m['mode']}: {m['hz']:.4f} Hz (paper {m['paper_hz']}, "
              f"{m['error_pct']:+.4f} %, {m['type']})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("geometry", help="geometry JSON file")
    ap.add_argument("--bearings", nargs="+", default=["b1", "b2", "b3", "b4"])
    ap.add_argument("--bin", default=os.path.join(gt.common.ROOT, "target", "release", "dual-rotor"))
    ap.add_argument("--write", action="store_true", help="store the refit in the geometry file")
    ap.add_argument("--out", help="store the refit in this file")
    a = ap.parse_args()
    with open(a.geometry) as fh:
        data = json.load(fh)
    show("before", gt.table1(data, a.bin))
    new, res = refit(data, a.bearings, a.bin)
    after = gt.table1(new, a.bin)
    show("after", after)
    old = {b["name"]: b["kxx_N_per_m"] for b in data["bearings"]}
    for b in new["bearings"]:
        if b["name"] in a.bearings:
            print(f"  {b['name']}: {b['kxx_N_per_m']:.6g} N/m (x{b['kxx_N_per_m'] / old[b['name']]:.4f})")
    out = a.out or (a.geometry if a.write else None)
    if out:
        with open(out, "w") as fh:
            fh.write(json.dumps(new, indent=1))
        print(f"wrote {out}")


if __name__ == "__main__":
    main()
