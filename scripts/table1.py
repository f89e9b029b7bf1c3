#!/usr/bin/env python3
"""Print the comparison of the default model's first six natural frequencies at 0 rev/min with
the paper's Table 1 (Ma et al. 2018, MATLAB and ANSYS columns) as a Markdown table.

Usage: scripts/table1.py [--bin PATH] [--geometry FILE]
The README's table is this script's output.
"""
import argparse
import csv
import io
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Ma et al. (2018), Table 1 (Hz, 0 rev/min).
MATLAB = [24.277, 35.002, 35.002, 74.714, 94.122, 94.122]
ANSYS = [24.273, 35.102, 35.102, 74.697, 94.265, 94.265]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "target", "release", "dual-rotor"))
    ap.add_argument("--geometry")
    a = ap.parse_args()
    cmd = [a.bin, "modal", "--modes", "6", "--lp-rpm", "0"]
    if a.geometry:
        cmd += ["--geometry", a.geometry]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    print("| mode | paper MATLAB (Hz) | paper ANSYS (Hz) | this model (Hz) | error vs MATLAB | type | structure | whirl |")
    print("|---:|---:|---:|---:|---:|---|---|---|")
    for r, m, s in zip(rows, MATLAB, ANSYS):
        f = float(r["frequency_hz"])
        print(f"| {r['mode']} | {m:.3f} | {s:.3f} | {f:.3f} | {100 * (f - m) / m:+.3f} % "
              f"| {r['type']} | {r['structure']} | {r['whirl']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
