#!/usr/bin/env python3
"""Fig. 8: disc 1 orbits at 3000 rev/min for speed ratios eta = -1.9 ... -1.5 (counter-rotation)
and 1.5 ... 1.9 (co-rotation), 10*eta odd and even, rub law on.

The ten cases run in parallel worker processes (concurrent.futures.ProcessPoolExecutor) with a
progress bar on stderr. An FMU step refused for a diverging case (fmi2Discard, raised by fmpy)
or any other exception marks that case as failed with its message; the others go on.
Writes fig8_orbits.png and fig8_speed_ratios.csv (eta, status, peak |disc 1|, peak F_N,
contact fraction, message).

Conclusion 3 (counter-rotation responds less than co-rotation): for each |eta| the peak whirl of
disc 1 under counter-rotation against co-rotation, printed and in fig8_conclusion3.csv. Why it
cannot hold at every ratio: at 3000 rev/min the HP line f2 = |eta| x 50 Hz covers 75-95 Hz; in
counter-rotation it excites the modes whirling backward (relative to the LP spin), in
co-rotation those whirling forward. The lateral natural frequencies of both whirls at 3000
rev/min for each eta (`dual-rotor modal --lp-rpm 3000 --eta X`, the geometry's own Campbell
data) go to fig8_campbell_3000.csv and fig8_campbell.png: the backward branch of Table 1's
94 Hz pair (the 2nd backward mode) sits in that band, so the counter-rotating ratios whose f2
comes close to it resonate. --no-campbell skips this part.

Signal processing: 3 s per case simulated from the linear steady state
(solver.start_steady = true), 1e-4 s communication step; the first 1 s is discarded as
transient (the slowest mode decays at least like exp(-2.5 t): below 10 % after 1 s), the
remaining 2 s (20 000 samples) are plotted as the orbit; peak amplitude is max sqrt(ux^2+uy^2)
over those 2 s. No spectrum is taken (orbits only), so no window or FFT is used.

The period of each orbit is measured, in LP revolutions: the smallest whole number q (up to 40)
for which the orbit shifted by q revolutions differs from itself by less than 1 % of its peak
radius over the kept window. For a response made of f1 and f2 = |eta| f1 with |eta| = p/q in
lowest terms the orbit closes after q LP revolutions: q = 10 when 10*eta is odd, 5 or 2 when it
is even, which is the paper's remark that odd 10*eta gives more loops.
"""
from fractions import Fraction
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import common  # noqa: E402
import geometry_targets  # noqa: E402

ETAS = (-1.9, -1.8, -1.7, -1.6, -1.5, 1.5, 1.6, 1.7, 1.8, 1.9)


def period(s, rpm, qmax=40, tol=0.01):
    """Smallest q <= qmax (LP revolutions) with |u(t + q T1) - u(t)| < tol * max |u|, or 0."""
    u = s["disc[1].ux"] + 1j * s["disc[1].uy"]
    rev = 60.0 / rpm / common.DT  # samples per LP revolution
    for q in range(1, qmax + 1):
        shift = int(round(q * rev))
        if shift >= len(u) // 2:
            break
        if abs(q * rev - shift) < 1e-6 and np.abs(u[shift:] - u[:-shift]).max() < tol * np.abs(u).max():
            return q
    return 0


def case(arg):
    rpm, eta, stop, discard, fmu, sv = arg
    r = common.simulate(rpm, eta, stop, sv,
                        outputs=["disc[1].ux", "disc[1].uy", "rub.contact", "rub.normal_force"], fmu=fmu)
    s = common.steady(r, discard)
    return {"ux": s["disc[1].ux"], "uy": s["disc[1].uy"], "period": period(s, rpm),
            "contact": float(np.mean(s["rub.contact"] > 0.5)), "fn": float(s["rub.normal_force"].max())}


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--rpm", type=float, default=3000.0)
    ap.add_argument("--stop", type=float, default=3.0)
    ap.add_argument("--discard", type=float, default=1.0)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--etas", type=float, nargs="+", default=list(ETAS))
    ap.add_argument("--bin", default=common.BIN, help="path of the dual-rotor tool")
    ap.add_argument("--no-campbell", action="store_true",
                    help="skip the Campbell data at --rpm for conclusion 3")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    res = common.pmap(case, [(a.rpm, e, a.stop, a.discard, a.fmu, common.start(a)) for e in a.etas], a.workers,
                      label="fig8 ")
    p = common.plt()
    n = len(a.etas)
    ncol = min(5, n)
    nrow = (n + ncol - 1) // ncol
    fig, axs = p.subplots(nrow, ncol, figsize=(3.2 * ncol, 3.4 * nrow), squeeze=False)
    lines = ["eta,status,peak_disc1_um,peak_normal_force_N,contact_fraction,period_lp_revs,"
             "expected_period_lp_revs,message"]
    for k, (eta, r) in enumerate(zip(a.etas, res)):
        ax = axs[k // ncol][k % ncol]
        if "error" in r:
            msg = r["error"].replace("\n", " ").replace(",", ";")
            lines.append(f"{eta},failed,,,,,,{msg}")
            ax.text(0.5, 0.5, "failed:\n" + r["error"][:80], transform=ax.transAxes, ha="center",
                    va="center", fontsize=7, wrap=True)
            ax.set_title(f"eta = {eta:+.1f}: FAILED", fontsize=9)
            print(f"eta = {eta:+.1f}: FAILED: {r['error']}")
            continue
        pk = np.hypot(r["ux"], r["uy"]).max() * common.UM
        q = Fraction(abs(eta)).limit_denominator(100).denominator
        lines.append(f"{eta},ok,{pk:.4f},{r['fn']:.4f},{r['contact']:.5f},{r['period']},{q},")
        ax.plot(r["ux"] * common.UM, r["uy"] * common.UM, lw=0.4)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(alpha=0.3)
        per = f"period {r['period']} revs" if r["period"] else "no period <= 40 revs"
        ax.set_title(f"eta = {eta:+.1f}: peak {pk:.0f} um, {per}\ncontact {100 * r['contact']:.1f} %",
                     fontsize=9)
        ax.tick_params(labelsize=7)
        print(f"eta = {eta:+.1f}: peak |disc 1| = {pk:.2f} um, contact {100 * r['contact']:.2f} %, "
              f"peak F_N = {r['fn']:.1f} N, period {r['period']} LP revs (p/q gives {q})")
    for k in range(n, nrow * ncol):
        axs[k // ncol][k % ncol].axis("off")
    fig.suptitle(f"Fig. 8: disc 1 orbits (um) at {a.rpm:.0f} rev/min, {common.clearance_text(a)}, "
                 "for several speed ratios "
                 f"(negative: counter-rotation)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "fig8_orbits.png"), dpi=120)
    with open(os.path.join(a.out, "fig8_speed_ratios.csv"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
    conclusion_3(a, dict(zip(a.etas, res)))
    if not a.no_campbell:
        campbell_figure(a)
    print(f"wrote {a.out}/fig8_orbits.png, fig8_speed_ratios.csv, fig8_conclusion3.csv"
          + ("" if a.no_campbell else ", fig8_campbell_3000.csv, fig8_campbell.png"))
    return 0


def conclusion_3(a, res):
    """Peak disc 1 whirl under counter- against co-rotation for every |eta| run both ways."""
    rows = ["abs_eta,counter_peak_um,co_peak_um,counter_over_co,counter_contact,co_contact,"
            "counter_below_co"]
    for m in sorted({abs(e) for e in res if -abs(e) in res and abs(e) in res}):
        cn, co = res[-m], res[m]
        if "error" in cn or "error" in co:
            rows.append(f"{m},,,,,,failed")
            print(f"|eta| = {m}: a case failed")
            continue
        pn, pc = (np.hypot(r["ux"], r["uy"]).max() * common.UM for r in (cn, co))
        rows.append(f"{m},{pn:.4f},{pc:.4f},{pn / pc:.4f},{cn['contact']:.5f},{co['contact']:.5f},"
                    f"{'yes' if pn < pc else 'no'}")
        print(f"conclusion 3 at |eta| = {m}: counter {pn:.1f} um, co {pc:.1f} um, ratio {pn / pc:.2f}: "
              f"counter-rotation {'below' if pn < pc else 'NOT below'} co-rotation")
    with open(os.path.join(a.out, "fig8_conclusion3.csv"), "w") as fh:
        fh.write("\n".join(rows) + "\n")


def campbell_figure(a):
    """Lateral natural frequencies at --rpm for each eta against the HP line f2 = |eta| f1."""
    g = common.geometry(a)
    data = geometry_targets.campbell_3000(g.cli, a.bin, rpm=a.rpm)
    rows = ["eta,f2_hz,whirl_excited_by_f2,mode_k,frequency_hz"]
    for x in data:
        for whirl in ("backward", "forward"):
            for k, fz in enumerate(x[f"{whirl}_hz"], 1):
                rows.append(f"{x['eta']},{x['f2_hz']:.3f},{x['f2_whirl']},{whirl[0]}{k},{fz:.4f}")
    with open(os.path.join(a.out, "fig8_campbell_3000.csv"), "w") as fh:
        fh.write("\n".join(rows) + "\n")
    p = common.plt()
    fig, axs = p.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    f1 = a.rpm / 60.0
    for ax, sign, whirl, title in ((axs[0], -1, "backward", "counter-rotation: f2 excites backward whirl"),
                                   (axs[1], 1, "forward", "co-rotation: f2 excites forward whirl")):
        xs = [x for x in data if np.sign(x["eta"]) == sign]
        ae = [abs(x["eta"]) for x in xs]
        for k in range(4):
            fk = [x[f"{whirl}_hz"][k] if len(x[f"{whirl}_hz"]) > k else np.nan for x in xs]
            ax.plot(ae, fk, "o-", ms=4, lw=1, label=f"{whirl} mode {k + 1}"
                    + (" (Table 1's 94 Hz pair)" if whirl == "backward" and k == 1 else ""))
        grid = np.linspace(min(ae) - 0.05, max(ae) + 0.05, 2)
        ax.plot(grid, grid * f1, "k--", lw=1.2, label="HP line f2 = |eta| f1")
        ax.axhspan(min(ae) * f1, max(ae) * f1, color="orange", alpha=0.15, lw=0,
                   label=f"band of f2 over the ratios ({min(ae) * f1:.0f}-{max(ae) * f1:.0f} Hz)")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("|eta|")
        ax.set_ylim(0, 200)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left", ncol=2)
        for x in xs:
            print(f"eta = {x['eta']:+.1f}: f2 = {x['f2_hz']:.1f} Hz, nearest {whirl} mode "
                  f"{x['f2_nearest_hz']:.1f} Hz ({x['f2_detuning_pct']:+.1f} %); {whirl} modes "
                  + ", ".join(f"{v:.1f}" for v in x[f"{whirl}_hz"]) + " Hz")
    axs[0].set_ylabel(f"lateral natural frequency at {a.rpm:.0f} rev/min (Hz)")
    fig.suptitle(f"Conclusion 3: {g.name}, lateral modes at {a.rpm:.0f} rev/min and the HP line",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "fig8_campbell.png"), dpi=110)


if __name__ == "__main__":
    sys.exit(main())
