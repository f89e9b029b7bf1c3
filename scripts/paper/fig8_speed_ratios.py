#!/usr/bin/env python3
"""Fig. 8: disc 1 orbits at 3000 rev/min for speed ratios eta = -1.9 ... -1.5 (counter-rotation)
and 1.5 ... 1.9 (co-rotation), 10*eta odd and even, rub law on.

The ten cases run in parallel worker processes (concurrent.futures.ProcessPoolExecutor) with a
progress bar on stderr. An FMU step refused for a diverging case (fmi2Discard, raised by fmpy)
or any other exception marks that case as failed with its message; the others go on.
Writes fig8_orbits.png and fig8_speed_ratios.csv (eta, status, peak |disc 1|, peak F_N,
contact fraction, message).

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
import common  # noqa: E402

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
    print(f"wrote {a.out}/fig8_orbits.png, fig8_speed_ratios.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
