#!/usr/bin/env python3
"""Fig. 7: the Fig. 5 case (2300 rev/min, eta = -1.7) with the point-mass casing
(casing.model = 2) next to the beam casing (casing.model = 1).

Side by side for both casing variants: disc 1 ux and casing node 2 ux waveforms (red dashed:
rub onset), disc 1 and casing orbits, spectra. Peak amplitudes and contact fractions are printed
and written to fig7_peaks.csv. (With the point-mass casing all casing.node[i] read the lumped
mass at the rub plane.)

Signal processing: per variant, 3 s simulated from the linear steady state
(solver.start_steady = true) at a 1e-4 s communication step; the first 1 s discarded as
transient (slowest mode decays at least like exp(-2.5 t): below 10 % after 1 s). The remaining
2 s (20 000 samples) are Hann-windowed, one 20 000-point FFT, resolution 0.5 Hz.
Writes fig7_peaks.csv, fig7_waveform.png, fig7_orbit.png, fig7_spectrum.png.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from fig5_2300rpm import add_args, contact_note, draw  # noqa: E402

VARIANTS = ((2, "point-mass casing"), (1, "beam casing"))


def main():
    ap = common.parser(__doc__)
    add_args(ap)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    p = common.plt()
    fw, aw = p.subplots(2, 2, figsize=(14, 6), sharex=True)
    fo, ao = p.subplots(2, 2, figsize=(10, 10))
    fs, asp = p.subplots(2, 2, figsize=(14, 6), sharex=True)
    rows = []
    for j, (model, name) in enumerate(VARIANTS):
        r = common.simulate(a.rpm, a.eta, a.stop, common.start(a, **{"casing.model": model}),
                            fmu=a.fmu)
        s = common.steady(r, a.discard)
        frac, note = contact_note(s["rub.contact"] > 0.5)
        draw(s, a, aw[:, j], ao[j, :], asp[:, j], f"{name}: ")
        aw[0, j].set_title(f"{name}: {note}", fontsize=9)
        asp[0, j].set_title(f"{name}: {note}", fontsize=9)
        pk = dict(casing_model=model,
                  disc1_peak_um=np.hypot(s["disc[1].ux"], s["disc[1].uy"]).max() * common.UM,
                  disc1_ux_pp_um=np.ptp(s["disc[1].ux"]) * common.UM,
                  casing_peak_um=np.hypot(s["casing.node[2].ux"], s["casing.node[2].uy"]).max() * common.UM,
                  casing_ux_pp_um=np.ptp(s["casing.node[2].ux"]) * common.UM,
                  peak_normal_force_N=s["rub.normal_force"].max(), contact_fraction=frac)
        rows.append(pk)
        print(f"{name} (casing.model={model}): {note}; peak |disc 1| {pk['disc1_peak_um']:.3f} um, "
              f"peak |casing| {pk['casing_peak_um']:.3f} um, peak F_N {pk['peak_normal_force_N']:.2f} N")
    common.save_csv(os.path.join(a.out, "fig7_peaks.csv"), {k: [r[k] for r in rows] for k in rows[0]})
    pm, beam = rows[0]["disc1_peak_um"], rows[1]["disc1_peak_um"]
    print(f"point-mass casing: disc 1 peak {pm:.2f} um against {beam:.2f} um with the beam casing: "
          f"{'smaller' if pm < beam else 'NOT smaller'} ({100 * (pm / beam - 1):+.1f} %), as the paper "
          f"finds {'' if pm < beam else 'NOT '}")
    for fg, nm in ((fw, "waveform"), (fo, "orbit"), (fs, "spectrum")):
        fg.suptitle(f"Fig. 7 {nm}: {a.rpm:.0f} rev/min, eta = {a.eta}, {common.clearance_text(a)}; "
                    "point-mass vs beam casing",
                    fontsize=10)
        fg.tight_layout()
        fg.savefig(os.path.join(a.out, f"fig7_{nm}.png"), dpi=120)
    print(f"wrote {a.out}/fig7_peaks.csv, fig7_{{waveform,orbit,spectrum}}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
