#!/usr/bin/env python3
"""Fig. 4: spectrum cascade of disc 1 ux over LP speed 800 ... 5800 rev/min (eta = -1.7, rub
law on), drawn as a colour map (LP speed vs frequency, log10 amplitude) with the lines f1, f2,
f2-f1, f2/2, 2f1-f2, 2f1, f1+f2 and 2f2 over it.

The speeds (step --rpm-step, default 200 rev/min) run in parallel worker processes
(concurrent.futures.ProcessPoolExecutor) with a progress bar on stderr; a case whose FMU step is
refused (fmi2Discard) or that raises is reported as failed and left blank in the map.
Writes fig4_cascade.png and fig4_cascade.csv (long format rpm,frequency_hz,amplitude_m, up to
--fmax, default 500 Hz) and fig4_cases.csv (rpm, status, contact fraction, message).

Signal processing: each case is kept short, 2 s simulated from the linear steady state
(solver.start_steady = true) at a 1e-4 s communication step, first 1 s discarded as transient:
starting from the steady unbalance response only the rub-induced disturbance has to settle, and
the slowest mode decays at least like exp(-2.5 t), below 10 % by 1 s, which is enough for a
cascade whose colour scale spans decades. The remaining 1 s (10 000 samples) is Hann-windowed
and transformed in one 10 000-point FFT: frequency resolution 1 Hz (Hann main lobe +-2 Hz).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402


def case(arg):
    rpm, eta, stop, discard, fmu, fmax = arg
    r = common.simulate(rpm, eta, stop, {"solver.start_steady": True},
                        outputs=["disc[1].ux", "rub.contact"], fmu=fmu)
    s = common.steady(r, discard)
    f, A = common.spectrum(s["disc[1].ux"])
    band = f <= fmax
    return {"f": f[band], "A": A[band], "contact": float(np.mean(s["rub.contact"] > 0.5))}


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--rpm-from", type=float, default=800.0)
    ap.add_argument("--rpm-to", type=float, default=5800.0)
    ap.add_argument("--rpm-step", type=float, default=200.0)
    ap.add_argument("--eta", type=float, default=-1.7)
    ap.add_argument("--stop", type=float, default=2.0)
    ap.add_argument("--discard", type=float, default=1.0)
    ap.add_argument("--fmax", type=float, default=500.0, help="highest frequency kept, Hz")
    ap.add_argument("--workers", type=int, default=None)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rpms = np.arange(a.rpm_from, a.rpm_to + 1e-6, a.rpm_step)
    res = common.pmap(case, [(float(n), a.eta, a.stop, a.discard, a.fmu, a.fmax) for n in rpms],
                      a.workers, label="fig4 ")
    ok = [r for r in res if "error" not in r]
    if not ok:
        print("all cases failed:", res[0]["error"])
        return 1
    f = ok[0]["f"]
    Z = np.full((len(rpms), len(f)), np.nan)
    cases = ["rpm,status,contact_fraction,message"]
    with open(os.path.join(a.out, "fig4_cascade.csv"), "w") as fh:
        fh.write("rpm,frequency_hz,amplitude_m\n")
        for i, (n, r) in enumerate(zip(rpms, res)):
            if "error" in r:
                msg = r["error"].replace("\n", " ").replace(",", ";")
                cases.append(f"{n:.0f},failed,,{msg}")
                print(f"{n:.0f} rev/min: FAILED: {r['error']}")
                continue
            Z[i] = r["A"]
            cases.append(f"{n:.0f},ok,{r['contact']:.5f},")
            fh.write("".join(f"{n:.0f},{fi:.4f},{ai:.6e}\n" for fi, ai in zip(r["f"], r["A"])))
    with open(os.path.join(a.out, "fig4_cases.csv"), "w") as fh:
        fh.write("\n".join(cases) + "\n")
    rub = [(n, r["contact"]) for n, r in zip(rpms, res) if "error" not in r and r["contact"] > 0]
    print("rubbing speeds (rev/min: contact %): " +
          (", ".join(f"{n:.0f}: {100 * c:.1f}" for n, c in rub) if rub else "none"))

    p = common.plt()
    fig, ax = p.subplots(figsize=(10, 7))
    L = np.log10(np.maximum(Z * common.UM, 1e-6))
    vmax = np.nanmax(L)
    m = ax.pcolormesh(f, rpms, L,
                      shading="nearest", cmap="viridis", vmin=vmax - 5, vmax=vmax)
    fig.colorbar(m, ax=ax, label="log10 amplitude of disc 1 ux (um)")
    sp = np.linspace(rpms[0], rpms[-1], 200)
    e = abs(a.eta)
    lines = {"f1": sp / 60, "f2": e * sp / 60, "f2-f1": (e - 1) * sp / 60, "f2/2": e * sp / 120,
             "2f1-f2": abs(2 - e) * sp / 60, "2f1": 2 * sp / 60, "f1+f2": (1 + e) * sp / 60,
             "2f2": 2 * e * sp / 60}
    for k, (name, fl) in enumerate(lines.items()):
        ax.plot(fl, sp, color="w", ls="--", lw=0.7, alpha=0.8)
        j = np.searchsorted(fl, a.fmax) if fl[-1] > a.fmax else len(fl) - 1
        j = max(min(j, len(fl) - 1), 0)
        ax.text(min(fl[j], a.fmax * 0.98), sp[j], name, color="w", fontsize=8, ha="right", va="bottom")
    ax.set_xlim(0, a.fmax)
    ax.set_xlabel(f"frequency (Hz), resolution {f[1]:.2f} Hz")
    ax.set_ylabel("LP speed (rev/min)")
    ax.set_title(f"Fig. 4: cascade of disc 1 ux, eta = {a.eta}, rub on "
                 f"(rub at {len(rub)} of {len(rpms)} speeds)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "fig4_cascade.png"), dpi=120)
    print(f"wrote {a.out}/fig4_cascade.png, fig4_cascade.csv, fig4_cases.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
