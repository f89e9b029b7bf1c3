#!/usr/bin/env python3
"""Fig. 3: Campbell diagrams for co-rotation (eta = +1.7) and counter-rotation (eta = -1.7).

Runs the existing scripts/plot_campbell.py --out DIR, which computes the whirl and torsional
natural frequencies of the linear model over the LP speed range and writes
campbell_eta+1.7.csv, campbell_eta-1.7.csv and campbell.png, for the --geometry given (default: the FMU's
default geometry).

Signal processing: none. The frequencies are eigenvalues of the linear model at each speed (no
time simulation, so there is no transient, window or FFT).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--rpm-step", type=float, default=100.0, help="LP speed step, rev/min")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    script = os.path.join(common.ROOT, "scripts", "plot_campbell.py")
    cmd = [sys.executable, script, "--out", a.out, "--rpm-step", str(a.rpm_step),
           *common.geometry(a).cli]
    print(" ".join(cmd), flush=True)
    return subprocess.call(cmd)


if __name__ == "__main__":
    sys.exit(main())
