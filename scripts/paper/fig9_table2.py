#!/usr/bin/env python3
"""Fig. 9: the Table 2 case, LP 3000 rev/min, eta = -1.7 (counter-rotation), rub law on (all
other parameters are the FMU defaults = Table 2).

Waveform of disc 1 ux and casing node 2 ux with rub onsets (red dashed lines where rub.contact
turns true) and the normal rub force, the disc 1 and casing orbits, and the spectra of disc 1 ux
and casing node 2 ux with the combination frequencies marked.

Signal processing (as scripts/simulate_table2.py): 4 s simulated from the linear steady state
(solver.start_steady = true), 1e-4 s communication step; the first 1 s is discarded as
transient (the slowest mode decays at least like exp(-2.5 t), so the start disturbance is below
10 % by 1 s and the rub response has settled into its steady pattern). The remaining 3 s
(30 000 samples) are Hann-windowed and transformed in one 30 000-point FFT: frequency
resolution 1/3 Hz.
Writes fig9_table2.csv, fig9_waveform.png, fig9_orbit.png, fig9_spectrum.png.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from fig5_2300rpm import add_args, contact_note, draw, run  # noqa: E402


def main():
    ap = common.parser(__doc__)
    add_args(ap, rpm=3000.0)
    ap.set_defaults(stop=4.0, show=0.1)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    s, r = run(a)
    common.save_csv(os.path.join(a.out, "fig9_table2.csv"), {n: r[n] for n in r.dtype.names})
    frac, note = contact_note(s["rub.contact"] > 0.5)
    head = f"Table 2 case, {a.rpm:.0f} rev/min, eta = {a.eta}, {common.clearance_text(a)}: {note}"
    p = common.plt()
    fw, aw = p.subplots(3, 1, figsize=(10, 8), sharex=True)
    fo, ao = p.subplots(1, 2, figsize=(10, 5))
    fs, asp = p.subplots(2, 1, figsize=(10, 6), sharex=True)
    draw(s, a, aw[:2], ao, asp, "")
    t = s["time"]
    show = t < t[0] + a.show
    aw[2].plot(t[show], s["rub.normal_force"][show], "C3", lw=0.8)
    aw[2].set_ylabel("normal rub force (N)")
    aw[1].set_xlabel("")
    aw[2].set_xlabel("time (s); red dashed: rub onset")
    for x in common.onsets(t, s["rub.contact"] > 0.5):
        if x < t[0] + a.show:
            aw[2].axvline(x, color="r", ls="--", lw=0.6)
    for fg, nm in ((fw, "waveform"), (fo, "orbit"), (fs, "spectrum")):
        fg.suptitle(f"Fig. 9 {nm}: {head}", fontsize=10)
        fg.tight_layout()
        fg.savefig(os.path.join(a.out, f"fig9_{nm}.png"), dpi=120)
    fn = s["rub.normal_force"]
    print(head)
    print(f"peak |disc 1| = {np.hypot(s['disc[1].ux'], s['disc[1].uy']).max() * common.UM:.2f} um; "
          f"peak F_N = {fn.max():.1f} N, RMS {np.sqrt(np.mean(fn ** 2)):.2f} N")
    f, A = common.spectrum(s["disc[1].ux"])
    for name, fl in common.freq_lines(a.rpm, a.eta).items():
        print(f"  {name:7s} {fl:8.2f} Hz: disc 1 ux amplitude "
              f"{common.line_amplitude(f, A, fl) * common.UM:.3f} um")
    print(f"wrote {a.out}/fig9_table2.csv, fig9_{{waveform,orbit,spectrum}}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
