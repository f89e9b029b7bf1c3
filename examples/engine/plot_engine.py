#!/usr/bin/env python3
"""Plot the engine run-up from run_engine.py: spool speeds against the Campbell critical speeds,
rub forces and torque (with the steps that were rejected and redone after rollback), the casing
response, the disc 1 whirl against the clearance, and the LP speed the rub costs.

The speed loss is the difference between the coupled run with rub (engine_run.csv) and the same
run with the rub law off (engine_norub.csv). It is set beside its linearised prediction from
the spool equation alone: with dw = w_rub - w_norub,
    J dw/dt = -2 c |w| dw + T_rub(t),   c = max_drag_torque / max_speed^2,
integrated exactly over each communication step with T_rub taken as the mean of its values at
the step's ends, as the master hands it to the spools. Only the rub torque that the rotor FMU
reports enters it, so its agreement with the difference of the two co-simulations checks that
the coupling carries the rub torque into the spool dynamics.

Usage: plot_engine.py [--dir DIR] [--out FILE]   (default out/engine/, out/engine/engine.png)
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts", "paper"))
import common  # noqa: E402

RPM = 30 / math.pi


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def predicted_speed_loss(run, inertia, max_speed, max_drag):
    """Linearised LP speed loss (rad/s) from the logged rub torque (see the module docstring)."""
    t, w, T = run["time"], run["spools.lp.speed"], run["rotor.lp.rub_torque"]
    c = max_drag / max_speed ** 2
    dw = np.zeros_like(t)
    for k in range(len(t) - 1):
        h = t[k + 1] - t[k]
        a = 2 * c * abs(w[k]) / inertia
        tm = 0.5 * (T[k] + T[k + 1])
        decay = math.exp(-a * h)
        dw[k + 1] = dw[k] * decay + tm / inertia * (1 - decay) / a
    return dw


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("--dir", default=os.path.join(ROOT, "out", "engine"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--bin", default=common.BIN, help="path of the dual-rotor tool")
    ap.add_argument("--inertia", type=float, default=0.40, help="LP spool inertia (the SSP's)")
    ap.add_argument("--max-speed", type=float, default=4000 / RPM)
    ap.add_argument("--max-drag", type=float, default=48.0)
    a = ap.parse_args()
    run = load(os.path.join(a.dir, "engine_run.csv"))
    norub_path = os.path.join(a.dir, "engine_norub.csv")
    norub = load(norub_path) if os.path.exists(norub_path) else None
    t = run["time"]
    eta = float(np.median(run["spools.hp.speed"] / run["spools.lp.speed"]))
    xs = common.crossings(common.campbell(round(eta, 3), 0, 6000, 20, bin_path=a.bin), eta)
    lo, hi = run["spools.lp.speed"].min() * RPM, run["spools.lp.speed"].max() * RPM
    xs = [c for c in xs if lo <= c["rpm"] <= hi]

    p = common.plt()
    fig, ax = p.subplots(5, 1, figsize=(11, 14), sharex=True)
    ax[0].plot(t, run["spools.lp.speed"] * RPM, label="LP")
    ax[0].plot(t, -run["spools.hp.speed"] * RPM / abs(eta), "--",
               label=f"HP / |eta| (eta = {eta:.2f})")
    for j, c in enumerate(sorted(xs, key=lambda c: c["rpm"])):
        ax[0].axhline(c["rpm"], color="r", lw=0.7, ls=":")
        ax[0].text(t[0], c["rpm"], f" Campbell: {c['line']} x {c['whirl']} mode {c['k']} at "
                   f"{c['rpm']:.0f} rev/min", color="r", fontsize=8,
                   va="top" if j % 2 == 0 else "bottom")
    ax[0].set_ylabel("speed (rev/min)")
    ax[0].legend(fontsize=8, loc="lower right")
    ax[1].plot(t, run["rotor.rub.normal_force"], "C3", lw=0.7, label="normal force (N)")
    ax[1].plot(t, -run["rotor.lp.rub_torque"] * 10, "C4", lw=0.7, label="-10 x LP rub torque (N m)")
    rej = t[run["iterations"] > 1]
    ax[1].plot(rej, np.zeros_like(rej), "k|", ms=10, label="step rejected, rolled back, redone")
    ax[1].set_ylabel("rub")
    ax[1].legend(fontsize=8, loc="upper left")
    ax[2].plot(t, run["rotor.casing.node[2].ux"] * 1e6, "C1", lw=0.5)
    ax[2].set_ylabel("casing ux at the rub (um)")
    ax2 = ax[2].twinx()
    ax2.plot(t, run["rotor.casing.node[2].ax"], "C2", lw=0.3, alpha=0.6)
    ax2.set_ylabel("casing ax (m/s^2)", color="C2")
    ax[3].plot(t, np.hypot(run["rotor.disc[1].ux"], run["rotor.disc[1].uy"]) * 1e6, lw=0.5,
               label="disc 1 whirl radius")
    ax[3].axhline(100, color="k", ls="--", lw=0.8, label="clearance c = 100 um")
    ax[3].set_ylabel("disc 1 (um)")
    ax[3].legend(fontsize=8, loc="upper left")
    if norub is not None:
        loss = (run["spools.lp.speed"] - norub["spools.lp.speed"]) * RPM
        pred = predicted_speed_loss(run, a.inertia, a.max_speed, a.max_drag) * RPM
        ax[4].plot(t, loss, label="co-simulation: with rub - without rub")
        ax[4].plot(t, pred, "--", label="linearised spool equation with the logged rub torque")
        ax[4].legend(fontsize=8, loc="lower left")
    ax[4].set_ylabel("LP speed loss (rev/min)")
    ax[4].set_xlabel("time (s)")
    for axi in ax:
        axi.grid(alpha=0.3)
    fig.suptitle("Engine run-up through the LP critical speed with rub: rotor FMU + spool FMU, "
                 "fixed-step co-simulation with rollback", fontsize=10)
    fig.tight_layout()
    out = a.out or os.path.join(a.dir, "engine.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
