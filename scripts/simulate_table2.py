#!/usr/bin/env python3
"""Simulate the paper's Table 2 case through the packed FMU with fmpy and plot it.

Ma et al. (2018), Table 2: LP 3000 rev/min, eta = -1.7, k_r = 8e6 N/m, mu = 0.3, c = 1e-4 m,
U = 156e-6 kg m on every disc, e = 8e-5 m: all FMU defaults, so only the speeds are set.

Signal processing: 4 s simulated from the linear steady state (solver.start_steady) with a
1e-4 s communication step; the first 1 s is discarded as transient (the slowest mode decays
like exp(-2.5 t), so the start transient is below 10 % of itself by 1 s and the rub response has
settled); the remaining 3 s (30 000 samples) are Hann-windowed, FFT over all of them, frequency
resolution 1/3 Hz. Writes table2.csv, table2_waveform.png, table2_orbit.png and
table2_spectrum.png to --out (default out/).
"""
import argparse
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "fmu", "DualRotorCasing.fmu")

OUTPUTS = ["disc[1].ux", "disc[1].uy", "disc[1].rz", "casing.node[2].ux", "casing.node[2].uy",
           "casing.node[2].ax", "casing.node[2].ay", "rub.normal_force", "rub.friction_force",
           "rub.penetration", "rub.contact", "lp.rub_torque", "lp.drive_torque", "disc[3].rz"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out"))
    ap.add_argument("--fmu", default=FMU)
    ap.add_argument("--rpm", type=float, default=3000.0)
    ap.add_argument("--eta", type=float, default=-1.7)
    ap.add_argument("--stop", type=float, default=4.0)
    ap.add_argument("--discard", type=float, default=1.0)
    a = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from fmpy import simulate_fmu

    w = a.rpm * np.pi / 30
    dt = 1e-4
    r = simulate_fmu(a.fmu, stop_time=a.stop, output_interval=dt,
                     start_values={"lp.speed": w, "hp.speed": a.eta * w, "solver.start_steady": True},
                     output=OUTPUTS)
    os.makedirs(a.out, exist_ok=True)
    names = ["time"] + OUTPUTS
    np.savetxt(os.path.join(a.out, "table2.csv"), np.column_stack([r[n].astype(float) for n in names]),
               delimiter=",", header=",".join(names), comments="")

    keep = r["time"] >= a.discard
    t = r["time"][keep]
    um = 1e6
    f1, f2 = a.rpm / 60, abs(a.eta) * a.rpm / 60
    contact = r["rub.contact"][keep].astype(bool)
    onset = t[1:][np.diff(contact.astype(int)) > 0]

    fig, ax = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
    show = t < a.discard + 0.2
    ax[0].plot(t[show], r["disc[1].ux"][keep][show] * um, label="disc 1 ux")
    ax[0].plot(t[show], r["casing.node[2].ux"][keep][show] * um, label="casing ux (rub plane)")
    ax[1].plot(t[show], r["rub.normal_force"][keep][show], "C3")
    ax[2].plot(t[show], r["disc[1].rz"][keep][show] * 1e3, "C2", label="disc 1 (LP compressor)")
    ax[2].plot(t[show], r["disc[3].rz"][keep][show] * 1e3, "C4", label="disc 3 (HP compressor)")
    for x in onset[onset < a.discard + 0.2]:
        for axi in ax:
            axi.axvline(x, color="r", ls="--", lw=0.6)
    ax[0].set_ylabel("displacement (um)")
    ax[0].legend(loc="upper right")
    ax[1].set_ylabel("normal rub force (N)")
    ax[2].set_ylabel("torsional twist (mrad)")
    ax[2].legend(loc="upper right")
    ax[2].set_xlabel("time (s); red dashed: rub onset")
    fig.suptitle(f"Table 2 case: {a.rpm:.0f} rev/min, eta = {a.eta}")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "table2_waveform.png"), dpi=120)

    fig, ax = plt.subplots(1, 2, figsize=(10, 5))
    ax[0].plot(r["disc[1].ux"][keep] * um, r["disc[1].uy"][keep] * um, lw=0.5)
    ax[0].set_title("disc 1 (LP rotor) orbit")
    ax[1].plot(r["casing.node[2].ux"][keep] * um, r["casing.node[2].uy"][keep] * um, "C1", lw=0.5)
    ax[1].set_title("casing orbit at the rub plane")
    for axi in ax:
        axi.set_aspect("equal", adjustable="datalim")
        axi.set_xlabel("x (um)")
        axi.set_ylabel("y (um)")
        axi.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "table2_orbit.png"), dpi=120)

    x = r["disc[1].ux"][keep]
    win = np.hanning(len(x))
    amp = 2 * np.abs(np.fft.rfft((x - x.mean()) * win)) / np.sum(win)
    freq = np.fft.rfftfreq(len(x), dt)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    band = freq <= 4 * f2
    ax.semilogy(freq[band], amp[band] * um, lw=0.8)
    lines = {"f1": f1, "f2": f2, "f2-f1": f2 - f1, "2f1-f2": abs(2 * f1 - f2), "2f1": 2 * f1,
             "f1+f2": f1 + f2, "2f2": 2 * f2, "f2/2": f2 / 2}
    for k, (name, f) in enumerate(lines.items()):
        ax.axvline(f, color="0.6", ls=":", lw=0.8)
        ax.text(f, ax.get_ylim()[1], name, rotation=90, va="top", ha="right", fontsize=8)
    ax.set_xlabel(f"frequency (Hz), resolution {freq[1]:.3f} Hz")
    ax.set_ylabel("disc 1 ux amplitude (um)")
    ax.set_title("Spectrum of disc 1 ux with rub (Hann window, transient discarded)")
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "table2_spectrum.png"), dpi=120)

    print(f"contact in {100 * contact.mean():.1f} % of samples; peak normal force "
          f"{r['rub.normal_force'][keep].max():.1f} N; RMS {np.sqrt(np.mean(r['rub.normal_force'][keep] ** 2)):.2f} N")
    print(f"wrote {a.out}/table2.csv and table2_{{waveform,orbit,spectrum}}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
