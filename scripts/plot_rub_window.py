#!/usr/bin/env python3
"""Linear rub check over speed: the steady unbalance whirl of disc 1 relative to the casing
(`dual-rotor response`, rub row) against the clearance, for co- and counter-rotation.

Where the curve lies above the clearance the linear model predicts contact, so the nonlinear
model rubs there. Writes rub_window.png and rub_window.csv to --out (default out/).
"""
import argparse
import csv
import io
import os
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def rub_amplitude(args):
    binary, geometry, rpm, eta = args
    cmd = [binary, "response", "--lp-rpm", repr(rpm), "--eta", repr(eta)]
    if geometry:
        cmd += ["--geometry", geometry]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    for row in csv.reader(io.StringIO(out)):
        if row[0] == "rub":
            return rpm, eta, float(row[3])
    raise RuntimeError("no rub row in the response output")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "target", "release", "dual-rotor"))
    ap.add_argument("--geometry")
    ap.add_argument("--out", default=os.path.join(ROOT, "out"))
    ap.add_argument("--rpm-from", type=float, default=500.0)
    ap.add_argument("--rpm-to", type=float, default=6000.0)
    ap.add_argument("--rpm-step", type=float, default=25.0)
    ap.add_argument("--clearance", type=float, default=1e-4, help="m (paper Table 2: 1e-4)")
    a = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = int(round((a.rpm_to - a.rpm_from) / a.rpm_step))
    rpms = [a.rpm_from + i * a.rpm_step for i in range(n + 1)]
    jobs = [(a.bin, a.geometry, r, eta) for eta in (1.7, -1.7) for r in rpms]
    with ProcessPoolExecutor() as pool:
        results = list(pool.map(rub_amplitude, jobs, chunksize=8))
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "rub_window.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["lp_rpm", "eta", "relative_amplitude_m"])
        w.writerows(results)

    fig, ax = plt.subplots(figsize=(9, 4.5))
    for eta, style in ((1.7, "C0-"), (-1.7, "C3-")):
        xs = [r for r, e, _ in results if e == eta]
        ys = [v * 1e6 for _, e, v in results if e == eta]
        ax.semilogy(xs, ys, style, label=f"eta = {eta:+.1f}")
        above = [r for r, y in zip(xs, ys) if y > a.clearance * 1e6]
        if above:
            print(f"eta {eta:+.1f}: linear amplitude above the clearance at {len(above)} of {len(xs)} "
                  f"speeds, {min(above):.0f}-{max(above):.0f} rev/min")
        else:
            print(f"eta {eta:+.1f}: linear amplitude never above the clearance")
    ax.axhline(a.clearance * 1e6, color="k", ls="--", label=f"clearance c = {a.clearance * 1e6:.0f} um")
    ax.axvline(3000, color="0.5", ls=":", label="Table 2 case, 3000 rev/min")
    ax.set_xlabel("LP speed (rev/min)")
    ax.set_ylabel("disc 1 whirl relative to casing (um, peak)")
    ax.set_title("Linear unbalance response at the rub plane (Table 2 unbalances)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "rub_window.png"), dpi=130)
    print(f"wrote {os.path.join(a.out, 'rub_window.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
