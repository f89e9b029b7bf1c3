#!/usr/bin/env python3
"""Linear rub check over speed: the steady unbalance whirl of disc 1 relative to the casing
(`dual-rotor response`, rub row) against the clearance, for co- and counter-rotation.

Where the curve lies above the clearance the linear model predicts contact, so the nonlinear
model rubs there. Prints each speed range above the clearance with its peak and the amplitude
at 3000 rev/min; writes rub_window.png and rub_window.csv to --out (default out/).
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


def windows(xs, ys, level):
    """The speed ranges (first, last, peak speed, peak value) where ys lies above level."""
    out, cur = [], None
    for x, y in zip(xs, ys):
        if y > level:
            if cur is None:
                cur = [x, x, x, y]
            cur[1] = x
            if y > cur[3]:
                cur[2], cur[3] = x, y
        elif cur is not None:
            out.append(tuple(cur))
            cur = None
    if cur is not None:
        out.append(tuple(cur))
    return out


def report(xs, ys, clearance_um, eta):
    """Lines of text: each speed range above the clearance with its peak, the amplitude at the
    Table 2 speed (3000 rev/min) and the resonance peaks that stay below the clearance."""
    above = windows(xs, ys, clearance_um)
    n = sum(y > clearance_um for y in ys)
    lines = [f"eta {eta:+.1f}: linear amplitude above the clearance at {n} of {len(xs)} speeds"
             + ("" if above else " (never)")]
    for lo, hi, at, peak in above:
        lines.append(f"  {lo:.0f}-{hi:.0f} rev/min, peak {peak:.0f} um at {at:.0f} rev/min")
    if 3000 in xs:
        lines.append(f"  at 3000 rev/min: {ys[xs.index(3000)]:.0f} um")
    for i in range(1, len(ys) - 1):
        if ys[i - 1] < ys[i] >= ys[i + 1] and ys[i] <= clearance_um:
            lines.append(f"  resonance peak below the clearance: {ys[i]:.0f} um at {xs[i]:.0f} "
                         "rev/min")
    return lines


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
        for line in report(xs, ys, a.clearance * 1e6, eta):
            print(line)
    ax.axhline(a.clearance * 1e6, color="k", ls="--", label=f"clearance c = {a.clearance * 1e6:.0f} um")
    ax.axvline(3000, color="0.5", ls=":", label="Table 2 case, 3000 rev/min")
    ax.axvline(2300, color="0.5", ls="-.", label="the paper's Figs. 5-7, 2300 rev/min")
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
