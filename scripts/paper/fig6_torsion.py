#!/usr/bin/env python3
"""Fig. 6: torsional response at 2300 rev/min, eta = -1.7 (the Fig. 5 case).

Waveforms of the torsional twist disc[1].rz (LP compressor disc) and disc[3].rz (HP compressor
disc), and the rim displacement of disc 1, R_d * (theta - mean theta) (R_d the rub disc's
radius from the geometry file, 0.2331 m: the torsional vibration about the static twist that
the mean rub and drag torques set), compared with its
lateral whirl radius |u| = sqrt(ux^2 + uy^2): the comparison the paper's conclusion 2 needs,
since radians and metres do not compare directly. Both are compared as peaks over the kept
window. The HP compressor disc's twist is driven only through the unbalance's
lateral-torsional coupling (the torque U (x'' sin psi - y'' cos psi) that each disc's unbalance
puts on its torsion DOF; the LP rub reaches the HP spool laterally through the inter-shaft
bearing): its amplitude (peak |theta - mean|) and its strongest spectral lines, each named by
the combination frequency it sits on (within two bins), are printed and written to
fig6_summary.json, as are disc 1's.

Signal processing: 3 s simulated from the linear steady state (solver.start_steady = true),
1e-4 s communication step; the first 1 s is discarded as transient (the slowest mode decays at
least like exp(-2.5 t), so the start disturbance is below 10 % by 1 s). The remaining 2 s
(20 000 samples) are Hann-windowed, one FFT of 20 000 points, resolution 0.5 Hz, for the
torsional spectra.
Writes fig6_torsion.csv, fig6_torsion.png, fig6_summary.json.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from fig5_2300rpm import add_args, contact_note, run  # noqa: E402


def main():
    ap = common.parser(__doc__)
    add_args(ap)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    s, _ = run(a)
    t = s["time"]
    rd = common.geometry(a).disc_radius
    theta = s["disc[1].rz"]
    rim = rd * (theta - theta.mean())
    lat = np.hypot(s["disc[1].ux"], s["disc[1].uy"])
    common.save_csv(os.path.join(a.out, "fig6_torsion.csv"),
                    {"time": t, "disc1_rz_rad": s["disc[1].rz"], "disc3_rz_rad": s["disc[3].rz"],
                     "disc1_rim_disp_m": rim, "disc1_lateral_amp_m": lat})
    frac, note = contact_note(s["rub.contact"] > 0.5)
    p = common.plt()
    fig, ax = p.subplots(4, 1, figsize=(10, 10))
    show = t < t[0] + a.show
    ax[0].plot(t[show], s["disc[1].rz"][show] * 1e6, "C2", lw=0.8)
    ax[0].set_ylabel("disc 1 rz (urad)\nLP compressor")
    ax[1].plot(t[show], s["disc[3].rz"][show] * 1e6, "C4", lw=0.8)
    ax[1].set_ylabel("disc 3 rz (urad)\nHP compressor")
    ax[2].plot(t[show], np.abs(rim[show]) * common.UM, "C2", lw=0.8, label="|R_d (theta - mean)| disc 1 rim")
    ax[2].plot(t[show], lat[show] * common.UM, "C0", lw=0.8, label="lateral |u| disc 1")
    if np.any(np.abs(rim) > 0):
        ax[2].set_yscale("log")
    ax[2].set_ylabel("displacement (um)")
    ax[2].set_xlabel("time (s)")
    ax[2].legend(loc="lower right", fontsize=8)
    for x in common.onsets(t, s["rub.contact"] > 0.5):
        if x < t[0] + a.show:
            for axi in ax[:3]:
                axi.axvline(x, color="r", ls="--", lw=0.6)
    lines = common.freq_lines(a.rpm, a.eta)
    fmax = 1.2 * lines["2f2"]
    for name, col in (("disc[1].rz", "C2"), ("disc[3].rz", "C4")):
        f, A = common.spectrum(s[name])
        band = (f > 0) & (f <= fmax)
        common.spec_plot(ax[3], f[band], A[band] * 1e6, col, lw=0.7, label=name)
    ax[3].set_ylabel("twist amplitude (urad)")
    ax[3].set_xlabel(f"frequency (Hz), resolution {f[1]:.3f} Hz")
    ax[3].legend(fontsize=8)
    ax[3].grid(alpha=0.3, which="both")
    common.mark_lines(ax[3], lines, fmax)
    fig.suptitle(f"Fig. 6 torsion: {a.rpm:.0f} rev/min, eta = {a.eta}, {common.clearance_text(a)}: {note}", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "fig6_torsion.png"), dpi=120)
    print(f"{a.rpm:.0f} rev/min, eta = {a.eta}: {note}")
    print(f"peak |disc 1 rz| = {np.abs(s['disc[1].rz']).max():.3e} rad, "
          f"peak |disc 3 rz| = {np.abs(s['disc[3].rz']).max():.3e} rad")
    print(f"mean twist of disc 1 {theta.mean():.3e} rad (rim {rd * theta.mean() * common.UM:.3f} um)")
    ratio = np.abs(rim).max() / max(lat.max(), 1e-30)
    print(f"peak rim vibration R_d*(theta - mean) = {np.abs(rim).max() * common.UM:.4f} um vs "
          f"peak lateral amplitude {lat.max() * common.UM:.3f} um (ratio {ratio:.3f})")
    th3 = s["disc[3].rz"]
    l1, l3 = common.spectral_lines(theta, lines), common.spectral_lines(th3, lines)
    print(f"disc 1 twist lines: {common.lines_text(l1)}")
    print(f"disc 3 (HP compressor) twist: peak |theta - mean| {np.abs(th3 - th3.mean()).max():.3e} rad, "
          f"mean {th3.mean():.3e} rad; lines: {common.lines_text(l3)}")
    summary = {"rpm": a.rpm, "eta": a.eta, "geometry": common.geometry(a).name,
               "contact": frac, "disc_radius": rd, "whirl_peak": float(lat.max()),
               "rim_twist_peak": float(np.abs(rim).max()), "ratio": float(ratio),
               "disc1_twist_mean": float(theta.mean()), "disc1_lines": l1,
               "disc3_twist_peak": float(np.abs(th3 - th3.mean()).max()),
               "disc3_twist_mean": float(th3.mean()), "disc3_lines": l3}
    with open(os.path.join(a.out, "fig6_summary.json"), "w") as fh:
        json.dump(summary, fh, indent=1)
    print(f"wrote {a.out}/fig6_torsion.csv, fig6_torsion.png, fig6_summary.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
