#!/usr/bin/env python3
"""The front LP bearing b1's damping and the Table 2 rub: the README's b1-damping study.

The Table 2 case (LP 3000 rev/min, eta = -1.7, the paper's rub and unbalance values) runs
through the packed FMU with fmpy, from the linear steady state, for --seconds (default 3 s) at
a 1e-4 s output interval, with b1's damping (`bearing[1].cxx` = `.cyy`) and the friction
coefficient of each case:
- the default geometry with b1 at 6000 N s/m (as shipped), 3000 and 1500 N s/m;
- the engine-scale geometry with b1 at 3000 N s/m (as shipped) and 500 N s/m (the other rotor
  bearings' value), with mu = 0.3 (Table 2) and 0.2.
Each case prints: whether the FMU refused a step (fmi2Discard: the response diverged) and
when; the contact fraction over the last second (1 = full annular rub); the peak whirl radius
of disc 1 over the last second and over the second before it (a growing whirl has a ratio above
1); and the whirl direction of disc 1 over the last second (forward with the LP spin, or
backward). Then, per geometry, the damped natural frequencies at rest with each b1 damping
(`dual-rotor modal` on a copy of the geometry file with b1 changed; the undamped frequencies
do not depend on damping) and their largest relative change against the shipped value.

Writes b1.csv into --out (default out/b1/).
"""
import argparse
import copy
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "paper"))
import common  # noqa: E402

RPM, ETA = 3000.0, -1.7
CASES = [
    # (geometry, b1 damping N s/m, friction coefficient)
    (None, 6000.0, 0.3),
    (None, 3000.0, 0.3),
    (None, 1500.0, 0.3),
    ("engine-scale-geometry.json", 3000.0, 0.3),
    ("engine-scale-geometry.json", 500.0, 0.3),
    ("engine-scale-geometry.json", 500.0, 0.2),
]


def run(case):
    """One case (geometry, b1 damping, friction, seconds, FMU path): its row of the table."""
    geometry, damping, mu, seconds, fmu = case
    g = argparse.Namespace(geometry=geometry, clearance=None)
    sv = common.start(g, **{"bearing[1].cxx": damping, "bearing[1].cyy": damping,
                            "rub.friction": mu})
    row = {"geometry": common.geometry(g).name, "b1_damping_N_s_per_m": damping,
           "friction": mu}
    try:
        r = common.simulate(RPM, ETA, seconds, sv,
                            outputs=["disc[1].ux", "disc[1].uy", "rub.contact"], fmu=fmu)
    except common.FMUFailure as e:
        m = re.search(r"refused at t = ([0-9.e+-]+) s", str(e))
        why = next((w for w in ("penetration", "diverged", "did not converge") if w in str(e)),
                   "refused")
        row.update(refused=f"{why} at {m.group(1) if m else '?'} s", message=str(e))
        return row
    t = r["time"]
    ux, uy = np.asarray(r["disc[1].ux"]), np.asarray(r["disc[1].uy"])
    radius = np.hypot(ux, uy)
    last = t >= t[-1] - 1.0 + 1e-9
    before = (t >= t[-1] - 2.0 + 1e-9) & ~last
    # The orbit's angular rate about +z (the LP spin's sense): ux uy' - uy ux' > 0 forward.
    turn = ux[:-1] * np.diff(uy) - uy[:-1] * np.diff(ux)
    row.update(
        refused="",
        contact_fraction=float(np.mean(np.asarray(r["rub.contact"])[last] > 0.5)),
        peak_whirl_last_um=float(radius[last].max() * 1e6),
        peak_whirl_before_um=float(radius[before].max() * 1e6),
        whirl="forward" if np.mean(turn[last[:-1]]) > 0 else "backward",
    )
    row["growth"] = row["peak_whirl_last_um"] / row["peak_whirl_before_um"]
    return row


def damped_frequencies(geometry, damping, count=10):
    """The first `count` damped frequencies (Hz) at rest of `geometry` (a common.Geometry) with
    b1's damping set to `damping`, from `dual-rotor modes`."""
    data = copy.deepcopy(geometry.data)
    for b in data["bearings"]:
        if b["name"] == "b1":
            b["cxx_N_s_per_m"] = b["cyy_N_s_per_m"] = damping
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
        json.dump(data, fh)
    try:
        out = subprocess.run([common.BIN, "modal", "--geometry", fh.name, "--modes", str(count)],
                             check=True, capture_output=True, text=True).stdout
    finally:
        os.unlink(fh.name)
    lines = [ln for ln in out.splitlines() if ln.strip()]
    header = lines[0].split(",")
    col = next(i for i, h in enumerate(header) if h.startswith("frequency"))
    return [float(ln.split(",")[col]) for ln in lines[1:]]


def main():
    ap = common.parser(__doc__)
    ap.set_defaults(out=os.path.join(common.ROOT, "out", "b1"))
    ap.add_argument("--seconds", type=float, default=3.0, help="simulated time per case (s)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = common.pmap(run, [c + (a.seconds, a.fmu) for c in CASES], label="b1 cases")
    keys = ["geometry", "b1_damping_N_s_per_m", "friction", "refused", "contact_fraction",
            "peak_whirl_before_um", "peak_whirl_last_um", "growth", "whirl"]
    print(f"Table 2 case, {a.seconds:g} s from the linear steady state; the last 1 s and the "
          "1 s before it")
    print("| geometry | b1 (N s/m) | mu | refused | contact fraction | peak whirl before (um) "
          "| peak whirl last (um) | growth | whirl |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---|")
    for row in rows:
        if "error" in row:
            print(f"| error: {row['error']} |")
            continue
        cells = []
        for k in keys:
            v = row.get(k, "")
            cells.append(f"{v:.3g}" if isinstance(v, float) and k not in
                         ("b1_damping_N_s_per_m",) else str(v))
        print("| " + " | ".join(cells) + " |")
    with open(os.path.join(a.out, "b1.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys + ["message"], extrasaction="ignore")
        w.writeheader()
        for row in rows:
            if "error" not in row:
                w.writerow(row)
    print()
    for spec, shipped, others in [(None, 6000.0, [3000.0, 1500.0]),
                                  ("engine-scale-geometry.json", 3000.0, [500.0])]:
        g = common.Geometry(spec)
        ref = damped_frequencies(g, shipped)
        print(f"{g.name}: damped frequencies at rest with b1 = {shipped:g} N s/m: "
              + ", ".join(f"{f:.3f}" for f in ref) + " Hz")
        for d in others:
            f = damped_frequencies(g, d)
            change = max(abs(x - y) / y for x, y in zip(f, ref))
            worst = max(range(len(ref)), key=lambda i: abs(f[i] - ref[i]) / ref[i])
            print(f"  b1 = {d:g} N s/m: " + ", ".join(f"{x:.3f}" for x in f)
                  + f" Hz; largest change {100 * change:.2f} % (the {ref[worst]:.1f} Hz mode)")


if __name__ == "__main__":
    main()
