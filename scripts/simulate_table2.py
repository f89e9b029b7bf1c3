#!/usr/bin/env python3
"""Simulate the paper's Table 2 case through the packed FMU with fmpy and plot it.

Ma et al. (2018), Table 2: LP 3000 rev/min, eta = -1.7, k_r = 8e6 N/m, mu = 0.3, c = 1e-4 m,
U = 156e-6 kg m on every disc, e = 8e-5 m: all FMU defaults, so only the speeds are set.

Signal processing: 4 s simulated from the linear steady state (solver.start_steady) with a
1e-4 s communication step; the first 1 s is discarded as transient (the slowest mode decays
like exp(-2.5 t), so the start transient is below 10 % of itself by 1 s and the rub response has
settled); the remaining 3 s (30 000 samples) are Hann-windowed, FFT over all of them, frequency
resolution 1/3 Hz. The spectrum is the full spectrum of disc 1's whirl x + i y: a circular
component r e^(i 2 pi f t) appears at f > 0 when it whirls forward (with the LP spin) and at
f < 0 when it whirls backward, with its radius r as amplitude. Its largest lines are named from
the computed spectrum (the spool combination n1 f1 + n2 f2 in signed frequencies, HP negative
in counter-rotation, that they sit on, or none), and printed. Writes table2.csv, table2_waveform.png, table2_orbit.png and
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


def full_spectrum(z, dt):
    """Signed frequencies (Hz) and amplitudes of the circular components r e^(i 2 pi f t) of the
    complex whirl z = x + i y (Hann window, mean removed): f > 0 whirls forward."""
    w = np.hanning(len(z))
    spec = np.fft.fftshift(np.fft.fft((z - z.mean()) * w)) / np.sum(w)
    return np.fft.fftshift(np.fft.fftfreq(len(z), dt)), np.abs(spec)


def line_amplitude(freq, amp, f, bins=2):
    """The largest amplitude within `bins` bins of f."""
    near = np.abs(freq - f) <= bins * (freq[1] - freq[0])
    return amp[near].max()


def spectral_lines(freq, amp, f_lp, f_hp, count=6, floor=0.01):
    """The largest local peaks (at most `count`, above `floor` of the largest), largest first,
    as (signed frequency, amplitude, name). A line is named by the combination of signed
    frequencies n1 f1 + n2 f2 + n3 fw (|n1| + |n2| + |n3| <= 3) it sits on within two bins, fw
    being the largest line when it is no spool combination (a whirl whose frequency the rub
    sets); None if there is none."""
    res = freq[1] - freq[0]
    inner = (amp[1:-1] > amp[:-2]) & (amp[1:-1] >= amp[2:])
    idx = np.flatnonzero(inner) + 1
    idx = idx[np.argsort(amp[idx])[::-1]]
    idx = idx[amp[idx] >= floor * amp[idx[0]]]
    kept = []
    for i in idx:
        # A line's Hann-window side lobes are not lines of their own.
        if all(abs(freq[i] - freq[j]) > 4 * res for j in kept):
            kept.append(i)
        if len(kept) == count:
            break
    generators = [("f1", f_lp), ("f2", f_hp)]
    if combination(freq[kept[0]], generators, res) is None:
        generators.append(("fw", freq[kept[0]]))
    return [(freq[i], amp[i], combination(freq[i], generators, res)) for i in kept]


def combination(f, generators, res):
    """The name of the lowest-order combination of the generators' signed frequencies within
    two bins of f (order at most 3), or None."""
    import itertools
    best = None
    for ns in itertools.product(range(-3, 4), repeat=len(generators)):
        order = sum(abs(n) for n in ns)
        if not 0 < order <= 3:
            continue
        value = sum(n * g for n, (_, g) in zip(ns, generators))
        if abs(value - f) <= 2 * res and (best is None or order < best[0]):
            best = (order, ns)
    if best is None:
        return None
    # Positive terms first: "2fw - f2", "2f2 - fw", "-f2".
    terms = sorted((n, name) for n, (name, _) in zip(best[1], generators) if n)[::-1]
    text = ""
    for k, (n, name) in enumerate(terms):
        sign = ("-" if n < 0 else "") if k == 0 else (" - " if n < 0 else " + ")
        text += sign + (f"{abs(n)}" if abs(n) > 1 else "") + name
    return text


def describe(f, name):
    """`backward whirl at 51.7 Hz (fw)` or `forward whirl at 50.0 Hz (f1)`: the name in signed
    frequencies (f2 < 0 in counter-rotation), fw the rub's whirl."""
    sense = "forward" if f > 0 else "backward"
    if name == "fw":
        return f"{sense} whirl at {abs(f):.1f} Hz (fw, no spool line: the rub's whirl)"
    return f"{sense} whirl at {abs(f):.1f} Hz ({name or 'no combination'})"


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

    z = r["disc[1].ux"][keep] + 1j * r["disc[1].uy"][keep]
    freq, amp = full_spectrum(z, dt)
    res = freq[1] - freq[0]
    # Signed spool frequencies: positive turns with the LP spin (forward whirl), negative
    # against it (backward); the HP line is negative in counter-rotation.
    f_lp, f_hp = f1, a.eta * f1
    peaks = spectral_lines(freq, amp, f_lp, f_hp)
    fig, ax = plt.subplots(figsize=(10, 5))
    band = np.abs(freq) <= 2.5 * f2
    ax.semilogy(freq[band], amp[band] * um, lw=0.8)
    top = peaks[0][1] * um
    ax.set_ylim(top * 1e-5, top * 5)
    for name, f in [("f1 (LP)", f_lp), ("f2 (HP)", f_hp)]:
        ax.axvline(f, color="0.6", ls=":", lw=0.8)
        ax.text(f, top * 4, name, rotation=90, va="top", ha="right", fontsize=8, color="0.4")
    for f, m, name in peaks:
        ax.plot(f, m * um, "v", color="C3", ms=4)
        ax.annotate(name or "?", (f, m * um), textcoords="offset points", xytext=(0, 6),
                    ha="center", fontsize=8, color="C3")
    ax.text(0.01, 0.02, "\n".join(f"{describe(f, name)}: {m * um:.3g} um" for f, m, name in peaks),
            transform=ax.transAxes, fontsize=7, va="bottom", ha="left",
            bbox=dict(facecolor="white", alpha=0.8, edgecolor="0.8"))
    ax.axvline(0.0, color="k", lw=0.5)
    ax.set_xlabel(f"frequency (Hz): > 0 forward whirl (with the LP spin), < 0 backward; "
                  f"resolution {res:.3f} Hz")
    ax.set_ylabel("disc 1 whirl amplitude (um)")
    ax.set_title("Full spectrum of disc 1's whirl x + i y with rub (Hann window, transient discarded)")
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "table2_spectrum.png"), dpi=120)

    f, m, name = peaks[0]
    print(f"disc 1 whirl, dominant line: {describe(f, name)} ({m * um:.1f} um); "
          f"LP synchronous f1 = {f_lp:.1f} Hz forward: {line_amplitude(freq, amp, f_lp) * um:.2f} um; "
          f"HP synchronous f2 = {abs(f_hp):.1f} Hz {'backward' if f_hp < 0 else 'forward'}: "
          f"{line_amplitude(freq, amp, f_hp) * um:.2f} um")
    print("lines above 1 % of the dominant one: " + "; ".join(
        f"{describe(f, name)} {m * um:.3g} um" for f, m, name in peaks))
    print(f"contact in {100 * contact.mean():.1f} % of samples; peak normal force "
          f"{r['rub.normal_force'][keep].max():.1f} N; RMS {np.sqrt(np.mean(r['rub.normal_force'][keep] ** 2)):.2f} N")
    print(f"wrote {a.out}/table2.csv and table2_{{waveform,orbit,spectrum}}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
