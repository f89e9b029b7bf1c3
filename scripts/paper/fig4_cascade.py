#!/usr/bin/env python3
"""Fig. 4: spectrum cascade of disc 1 ux over LP speed 800 ... 5800 rev/min (eta = -1.7, rub
law on), drawn as a colour map (LP speed vs frequency, log10 amplitude) with the lines f1, f2,
f2-f1, f2/2, 2f1-f2, 2f1, f1+f2 and 2f2 over it and the resonance points marked: the speeds at
which f1 or f2 crosses a lateral natural frequency of the whirl it excites, from the Campbell
analysis (`dual-rotor campbell`, 20 rev/min steps). A second panel tracks the line amplitudes
(orders) over speed, with the same resonance speeds drawn as vertical lines.

The speeds (step --rpm-step, default 100 rev/min) run in parallel worker processes
(concurrent.futures.ProcessPoolExecutor) with a progress bar on stderr; a case whose FMU step is
refused (fmi2Discard: the response diverged) or that raises is reported as failed and drawn as a
grey band. `--modes K` runs every speed with the reduced-order model (`solver.modes` = K); the
wall time of the cases is printed.
Writes fig4_cascade.png, fig4_cascade.csv (long format rpm,frequency_hz,amplitude_m up to
--fmax, default 500 Hz), fig4_orders.csv (per speed: contact fraction and the amplitude of each
line), fig4_resonances.csv (the Campbell crossings) and fig4_cases.csv (rpm, status, message).

Signal processing: each case is kept short, 2 s simulated from the linear steady state
(solver.start_steady = true) at a 1e-4 s communication step (--dt), first 1 s discarded as
transient: starting from the steady unbalance response only the rub-induced disturbance has
to settle, and the slowest mode decays at least like exp(-2.5 t), below 10 % by 1 s, which is
enough for a cascade whose colour scale spans decades. The remaining 1 s (10 000 samples) is
Hann-windowed and transformed in one 10 000-point FFT: frequency resolution 1 Hz (Hann main
lobe +-2 Hz). A line's amplitude is the largest bin within one bin of its frequency.
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

ORDERS = ("f1", "f2", "f2-f1", "f2/2", "2f1-f2", "2f1", "f1+f2", "2f2")
STYLE = {"f1": ("w", "-"), "f2": ("w", "-"), "f2-f1": ("#ff7f0e", "--"),
         "f2/2": ("#d62728", ":"), "2f1-f2": ("#e377c2", "--"), "2f1": ("#bcbd22", "-."),
         "f1+f2": ("#17becf", "--"), "2f2": ("#aec7e8", "-.")}


def case(arg):
    rpm, eta, stop, discard, fmu, fmax, sv, dt = arg
    r = common.simulate(rpm, eta, stop, sv, outputs=["disc[1].ux", "rub.contact"], fmu=fmu, dt=dt)
    s = common.steady(r, discard)
    f, A = common.spectrum(s["disc[1].ux"], dt)
    orders = {k: common.line_amplitude(f, A, fl) for k, fl in common.freq_lines(rpm, eta).items()}
    band = f <= fmax
    return {"f": f[band], "A": A[band], "orders": orders,
            "contact": float(np.mean(s["rub.contact"] > 0.5))}


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--rpm-from", type=float, default=800.0)
    ap.add_argument("--rpm-to", type=float, default=5800.0)
    ap.add_argument("--rpm-step", type=float, default=100.0)
    ap.add_argument("--eta", type=float, default=-1.7)
    ap.add_argument("--stop", type=float, default=2.0)
    ap.add_argument("--discard", type=float, default=1.0)
    ap.add_argument("--fmax", type=float, default=500.0, help="highest frequency kept, Hz")
    ap.add_argument("--no-rub", action="store_true", help="rub.enabled = false (linear cascade)")
    ap.add_argument("--bin", default=common.BIN, help="path of the dual-rotor tool")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--modes", type=int, default=0,
                    help="solver.modes: fixed-interface modes of the reduced model (default 0, "
                         "the full model)")
    ap.add_argument("--dt", type=float, default=common.DT,
                    help="output interval, s (default 1e-4 s, the internal step)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    sv = common.start(a, **({"rub.enabled": False} if a.no_rub else {}))
    if a.modes:
        sv["solver.modes"] = a.modes
    rpms = np.arange(a.rpm_from, a.rpm_to + 1e-6, a.rpm_step)
    t0 = time.perf_counter()
    with common.extracted(a.fmu) as fmu_dir:
        res = common.pmap(case, [(float(n), a.eta, a.stop, a.discard, fmu_dir, a.fmax, sv, a.dt)
                                 for n in rpms], a.workers, label="fig4 ")
    wall = time.perf_counter() - t0
    print(f"{len(rpms)} speeds x {a.stop:g} s simulated in {wall:.2f} s wall with "
          f"{a.workers or os.cpu_count()} worker processes, solver.modes = {a.modes} "
          f"({'the full model' if a.modes == 0 else 'reduced model'}), output interval {a.dt:g} s")
    ok = [r for r in res if "error" not in r]
    if not ok:
        print("all cases failed:", res[0]["error"])
        return 1
    f = ok[0]["f"]
    Z = np.full((len(rpms), len(f)), np.nan)
    cases = ["rpm,status,message"]
    orders = ["rpm,contact_fraction," + ",".join(ORDERS)]
    failed = []
    with open(os.path.join(a.out, "fig4_cascade.csv"), "w") as fh:
        fh.write("rpm,frequency_hz,amplitude_m\n")
        for i, (n, r) in enumerate(zip(rpms, res)):
            if "error" in r:
                msg = r["error"].replace("\n", " ").replace(",", ";")
                cases.append(f"{n:.0f},failed,{msg}")
                failed.append(n)
                print(f"{n:.0f} rev/min: FAILED: {r['error']}")
                continue
            Z[i] = r["A"]
            cases.append(f"{n:.0f},ok,")
            orders.append(f"{n:.0f},{r['contact']:.5f}," +
                          ",".join(f"{r['orders'][k]:.6e}" for k in ORDERS))
            fh.write("".join(f"{n:.0f},{fi:.4f},{ai:.6e}\n" for fi, ai in zip(r["f"], r["A"])))
    for name, rows in (("fig4_cases.csv", cases), ("fig4_orders.csv", orders)):
        with open(os.path.join(a.out, name), "w") as fh:
            fh.write("\n".join(rows) + "\n")
    xs = [c for c in common.crossings(common.campbell(a.eta, 0, a.rpm_to + 200, 20, bin_path=a.bin,
                                                      geometry_args=common.geometry(a).cli),
                                      a.eta) if a.rpm_from <= c["rpm"] <= a.rpm_to]
    with open(os.path.join(a.out, "fig4_resonances.csv"), "w") as fh:
        fh.write("line,whirl,k,campbell_rpm,frequency_hz\n")
        fh.write("".join(f"{c['line']},{c['whirl']},{c['k']},{c['rpm']:.1f},{c['frequency_hz']:.3f}\n"
                         for c in xs))
    rub = [(n, r["contact"]) for n, r in zip(rpms, res) if "error" not in r and r["contact"] > 0]
    print("rubbing speeds (rev/min: contact %): " +
          (", ".join(f"{n:.0f}: {100 * c:.1f}" for n, c in rub) if rub else "none"))
    print("resonances (Campbell): " + ", ".join(f"{c['line']} x {c['whirl']} mode {c['k']} at "
                                               f"{c['rpm']:.0f} rev/min ({c['frequency_hz']:.1f} Hz)"
                                               for c in xs))

    p = common.plt()
    fig, (ax, axo) = p.subplots(1, 2, figsize=(15, 7.5), gridspec_kw={"width_ratios": [3, 2]})
    L = np.log10(np.maximum(Z * common.UM, 1e-6))
    vmax = np.nanmax(L)
    m = ax.pcolormesh(f, rpms, L, shading="nearest", cmap="viridis", vmin=vmax - 5, vmax=vmax)
    fig.colorbar(m, ax=ax, label="log10 amplitude of disc 1 ux (um)", pad=0.01)
    for n in failed:
        ax.axhspan(n - a.rpm_step / 2, n + a.rpm_step / 2, color="0.6")
        if n - a.rpm_step not in failed:  # one label per band of adjacent failed speeds
            ax.text(a.fmax * 0.98, n, "step refused: diverged", ha="right", va="bottom", fontsize=7)
    sp = np.array([rpms[0], rpms[-1]])
    for name in ORDERS:
        col, ls = STYLE[name]
        fl = [common.freq_lines(n, a.eta)[name] for n in sp]
        ax.plot(fl, sp, color=col, ls=ls, lw=0.9, alpha=0.9, label=name)
    for c in xs:
        ax.plot(c["frequency_hz"], c["rpm"], "o", mfc="none", mec="r", mew=1.5, ms=10)
    ax.plot([], [], "o", mfc="none", mec="r", mew=1.5, label="resonance (Campbell)")
    ax.legend(loc="lower right", fontsize=8, facecolor="0.3", labelcolor="w", framealpha=0.8)
    ax.set_xlim(0, a.fmax)
    ax.set_ylim(rpms[0] - a.rpm_step / 2, rpms[-1] + a.rpm_step / 2)
    ax.set_xlabel(f"frequency (Hz), resolution {f[1]:.2f} Hz")
    ax.set_ylabel("LP speed (rev/min)")
    ax.set_title(f"cascade of disc 1 ux, eta = {a.eta}, "
                 f"{'rub off' if a.no_rub else 'rub on, ' + common.clearance_text(a)} "
                 f"(contact at {len(rub)} of {len(rpms)} speeds"
                 + (f", step refused at {len(failed)})" if failed else ")"), fontsize=10)
    n_ok = [n for n, r in zip(rpms, res) if "error" not in r]
    for name in ("f1", "f2", "f2-f1", "2f1-f2", "f1+f2", "2f1"):
        amp = [r["orders"][name] * common.UM for r in res if "error" not in r]
        axo.semilogy(n_ok, amp, ".-", lw=0.9, ms=3, label=name)
    for j, c in enumerate(sorted(xs, key=lambda c: c["rpm"])):
        axo.axvline(c["rpm"], color="r", lw=0.7, ls=":")
        axo.text(c["rpm"], 0.99 - 0.06 * (j % 2), f"{c['line']} x {c['whirl'][0]}{c['k']} ",
                 transform=axo.get_xaxis_transform(), rotation=90, va="top", ha="right",
                 fontsize=7, color="r")
    for n, _ in rub:
        axo.axvspan(n - a.rpm_step / 2, n + a.rpm_step / 2, color="orange", alpha=0.15, lw=0)
    axo.set_xlabel("LP speed (rev/min); red: Campbell resonance speeds; shaded: contact")
    axo.set_ylabel("line amplitude in disc 1 ux (um)")
    axo.grid(alpha=0.3, which="both")
    axo.legend(fontsize=8, loc="lower right")
    fig.suptitle("Fig. 4: spectrum cascade and order tracks", fontsize=11)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "fig4_cascade.png"), dpi=110)
    print(f"wrote {a.out}/fig4_cascade.png, fig4_cascade.csv, fig4_orders.csv, "
          "fig4_resonances.csv, fig4_cases.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
