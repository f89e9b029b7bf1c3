#!/usr/bin/env python3
"""Fig. 5: response at 2300 rev/min, eta = -1.7 (counter-rotation), rub law on.

Waveforms of disc 1 ux and casing node 2 ux (rub plane) with every rub onset (rub.contact
turning true) marked by a red dashed line, the orbits of disc 1 and of the casing at the rub
plane, and the amplitude spectra of both.

Signal processing: 3 s simulated from the linear steady unbalance response
(solver.start_steady = true) with a 1e-4 s communication step; the first 1 s is discarded as
transient. Starting from the steady state, only the disturbance caused by the rub law (if any)
has to die out; the slowest mode decays like exp(-2.5 t) at least (Rayleigh alpha / 2 ~ 3.9 1/s),
so after 1 s it is below 10 % of its initial size and the remaining record is stationary to
plotting accuracy. The remaining 2 s (20 000 samples) are Hann-windowed and transformed in one
FFT of 20 000 points: frequency resolution 1 / 2 s = 0.5 Hz (Nyquist 5 kHz).

At 2300 rev/min the default model's linear response may stay below the clearance, so the case
may not rub; the title and stdout say whether contact occurred and the contact fraction.
Writes fig5_2300rpm.csv, fig5_waveform.png, fig5_orbit.png, fig5_spectrum.png.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402


def add_args(ap, rpm=2300.0):
    ap.add_argument("--rpm", type=float, default=rpm)
    ap.add_argument("--eta", type=float, default=-1.7)
    ap.add_argument("--stop", type=float, default=3.0)
    ap.add_argument("--discard", type=float, default=1.0)
    ap.add_argument("--show", type=float, default=0.2, help="length of waveform shown, s")


def contact_note(c):
    frac = float(np.mean(c))
    if frac > 0:
        return frac, f"rub: yes, contact {100 * frac:.2f} % of samples"
    return frac, "rub: NO contact (response below clearance)"


def draw(s, a, axw, axo, axs, label):
    """Waveform, orbit and spectrum panels for one run s (dict of steady-state columns)."""
    p = common.plt()
    t = s["time"]
    on = common.onsets(t, s["rub.contact"] > 0.5)
    show = t < t[0] + a.show
    axw[0].plot(t[show], s["disc[1].ux"][show] * common.UM, lw=0.8)
    axw[0].set_ylabel("disc 1 ux (um)")
    axw[1].plot(t[show], s["casing.node[2].ux"][show] * common.UM, "C1", lw=0.8)
    axw[1].set_ylabel("casing node 2 ux (um)")
    axw[1].set_xlabel("time (s); red dashed: rub onset")
    for x in on[on < t[0] + a.show]:
        for ax in axw:
            ax.axvline(x, color="r", ls="--", lw=0.6)
    axo[0].plot(s["disc[1].ux"] * common.UM, s["disc[1].uy"] * common.UM, lw=0.5)
    axo[0].set_title(f"{label}disc 1 orbit", fontsize=9)
    axo[1].plot(s["casing.node[2].ux"] * common.UM, s["casing.node[2].uy"] * common.UM, "C1", lw=0.5)
    axo[1].set_title(f"{label}casing orbit (rub plane)", fontsize=9)
    for ax in axo:
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (um)")
        ax.set_ylabel("y (um)")
        ax.grid(alpha=0.3)
    lines = common.freq_lines(a.rpm, a.eta)
    fmax = 1.2 * lines["2f2"]
    for ax, name, col in ((axs[0], "disc[1].ux", "C0"), (axs[1], "casing.node[2].ux", "C1")):
        f, A = common.spectrum(s[name])
        band = (f > 0) & (f <= fmax)
        common.spec_plot(ax, f[band], A[band] * common.UM, col, lw=0.7)
        ax.set_ylabel(f"{name} (um)", fontsize=8)
        ax.grid(alpha=0.3, which="both")
        common.mark_lines(ax, lines, fmax)
    axs[1].set_xlabel(f"frequency (Hz), resolution {f[1]:.3f} Hz")
    return p


def run(a):
    r = common.simulate(a.rpm, a.eta, a.stop, common.start(a), fmu=a.fmu)
    return common.steady(r, a.discard), r


def main():
    ap = common.parser(__doc__)
    add_args(ap)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    s, r = run(a)
    common.save_csv(os.path.join(a.out, "fig5_2300rpm.csv"), {n: r[n] for n in r.dtype.names})
    frac, note = contact_note(s["rub.contact"] > 0.5)
    head = f"{a.rpm:.0f} rev/min, eta = {a.eta}, {common.clearance_text(a)}: {note}"
    p = common.plt()
    fig, axw = p.subplots(2, 1, figsize=(10, 6), sharex=True)
    fig2, axo = p.subplots(1, 2, figsize=(10, 5))
    fig3, axs = p.subplots(2, 1, figsize=(10, 6), sharex=True)
    draw(s, a, axw, axo, axs, "")
    for fg, nm in ((fig, "waveform"), (fig2, "orbit"), (fig3, "spectrum")):
        fg.suptitle(f"Fig. 5 {nm}: {head}", fontsize=10)
        fg.tight_layout()
        fg.savefig(os.path.join(a.out, f"fig5_{nm}.png"), dpi=120)
    print(head)
    print(f"peak |disc 1| = {np.hypot(s['disc[1].ux'], s['disc[1].uy']).max() * common.UM:.2f} um, "
          f"peak |casing| = {np.hypot(s['casing.node[2].ux'], s['casing.node[2].uy']).max() * common.UM:.3f} um, "
          f"peak F_N = {s['rub.normal_force'].max():.2f} N")
    print(f"wrote {a.out}/fig5_2300rpm.csv, fig5_{{waveform,orbit,spectrum}}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
