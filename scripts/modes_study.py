#!/usr/bin/env python3
"""How many modes the reduced model needs: error and cost against `solver.modes`.

For the Table 2 case (LP 3000 rev/min, eta = -1.7, the paper's rub and unbalance values, the
default geometry unless --geometry), each number of fixed-interface modes K runs through the
packed FMU with fmpy, K = 0 (the full model) first:
- accuracy: 3 s simulated from the linear steady state at a 1e-4 s output interval, the first
  1 s discarded; the RMS rub normal force and the disc-1 ux spectrum lines f1, f2, f2-f1,
  2f1-f2, f1+f2 (Hann window over the last 2 s, 0.5 Hz bins; a line is the largest bin within
  one bin of its frequency), each as its relative error against K = 0;
- cost: the wall time per internal step of the fmi2DoStep calls alone (no output read), over
  --cost-seconds of simulated time at a 1e-3 s communication step, the fastest of --repeat runs,
  the values of K timed in turn within each repeat so that all see the same machine load.
Writes modes.csv and modes.png into --out (default out/modes/) and prints the table and the
smallest K whose errors all stay below --tolerance (default 0.5 %).
"""
import csv
import math
import os
import shutil
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "paper"))
import common  # noqa: E402

LINES = ("f1", "f2", "f2-f1", "2f1-f2", "f1+f2")
RPM, ETA = 3000.0, -1.7
OUTPUTS = ["disc[1].ux", "rub.normal_force", "rub.contact"]


def accuracy(a, k):
    """RMS normal force (N), contact fraction and the line amplitudes (m) with K modes."""
    r = common.simulate(RPM, ETA, a.stop, common.start(a, **{"solver.modes": k}),
                        outputs=OUTPUTS, fmu=a.fmu)
    s = common.steady(r, a.discard)
    f, amp = common.spectrum(s["disc[1].ux"])
    lines = common.freq_lines(RPM, ETA)
    out = {"rms_normal_force_n": float(np.sqrt(np.mean(s["rub.normal_force"] ** 2))),
           "contact_fraction": float(np.mean(s["rub.contact"] > 0.5))}
    for name in LINES:
        out[f"amp_{name}_m"] = common.line_amplitude(f, amp, lines[name])
    return out


def cost(a, modes):
    """Wall time per internal step (us) of the doStep calls for each K, fastest of a.repeat."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(a.fmu)
    vr = {v.name: v for v in md.modelVariables}
    step = float(vr["solver.step"].start)
    comm = 1e-3
    n_comm = round(a.cost_seconds / comm)
    steps = n_comm * math.ceil(comm / step - 1e-9)
    unzipdir = extract(a.fmu)
    best = {k: math.inf for k in modes}
    try:
        for _ in range(a.repeat):
            for k in modes:
                fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                                modelIdentifier=md.coSimulation.modelIdentifier,
                                instanceName=f"modes{k}")
                fmu.instantiate()
                try:
                    fmu.setupExperiment(startTime=0.0, stopTime=a.cost_seconds)
                    w_lp, w_hp = common.speeds(RPM, ETA)
                    values = {"lp.speed": w_lp, "hp.speed": w_hp,
                              **common.start(a, **{"solver.modes": k})}
                    for name, value in values.items():
                        v = vr[name]
                        if v.type == "Boolean":
                            fmu.setBoolean([v.valueReference], [bool(value)])
                        elif v.type == "Integer":
                            fmu.setInteger([v.valueReference], [int(value)])
                        elif v.type == "String":
                            fmu.setString([v.valueReference], [str(value)])
                        else:
                            fmu.setReal([v.valueReference], [float(value)])
                    fmu.enterInitializationMode()
                    fmu.exitInitializationMode()
                    t0 = time.perf_counter()
                    for i in range(n_comm):
                        fmu.doStep(currentCommunicationPoint=i * comm, communicationStepSize=comm)
                    wall = time.perf_counter() - t0
                    fmu.terminate()
                finally:
                    fmu.freeInstance()
                best[k] = min(best[k], wall / steps * 1e6)
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    return best


def main():
    ap = common.parser(__doc__)
    ap.set_defaults(out=os.path.join(common.ROOT, "out", "modes"))
    ap.add_argument("--modes", default="4,6,8,10,12,16,20,30",
                    help="comma-separated numbers of modes K > 0 (K = 0, the full model, is "
                         "always run)")
    ap.add_argument("--stop", type=float, default=3.0, help="simulated time per case, s")
    ap.add_argument("--discard", type=float, default=1.0, help="transient dropped, s")
    ap.add_argument("--cost-seconds", type=float, default=2.0,
                    help="simulated time of each cost run, s")
    ap.add_argument("--repeat", type=int, default=3, help="cost runs per K (fastest kept)")
    ap.add_argument("--tolerance", type=float, default=0.5, help="error bound, percent")
    ap.add_argument("--img", default=None, help="also copy the figure to this path")
    a = ap.parse_args()
    modes = [0] + sorted({int(x) for x in a.modes.split(",") if x.strip()} - {0})
    os.makedirs(a.out, exist_ok=True)

    results = common.pmap(lambda_accuracy, [(a, k) for k in modes], label="accuracy ")
    for k, r in zip(modes, results):
        if "error" in r:
            raise SystemExit(f"solver.modes = {k}: {r['error']}")
    us = cost(a, modes)
    full = results[0]
    keys = ["rms_normal_force_n"] + [f"amp_{n}_m" for n in LINES]
    rows = []
    for k, r in zip(modes, results):
        row = {"modes": k, **r, "us_per_step": us[k], "speedup": us[0] / us[k]}
        for key in keys:
            ref = full[key]
            row[f"err_{key}_pct"] = 100.0 * abs(r[key] - ref) / abs(ref) if ref else math.nan
        row["max_err_pct"] = max(row[f"err_{key}_pct"] for key in keys)
        rows.append(row)
    path = os.path.join(a.out, "modes.csv")
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    print(f"{'modes':>5} {'max_err_%':>9} {'F_N_rms_N':>10} {'us/step':>8} {'speedup':>7}")
    for row in rows:
        print(f"{row['modes']:>5} {row['max_err_pct']:>9.3f} {row['rms_normal_force_n']:>10.3f} "
              f"{row['us_per_step']:>8.3f} {row['speedup']:>7.2f}")
    good = [row for row in rows[1:] if row["max_err_pct"] < a.tolerance]
    if good:
        best = good[0]
        print(f"smallest solver.modes with every error below {a.tolerance} %: {best['modes']} "
              f"(largest error {best['max_err_pct']:.3f} %, {best['speedup']:.2f}x the full "
              f"model's speed)")
    else:
        print(f"no solver.modes in {modes[1:]} keeps every error below {a.tolerance} %")

    p = common.plt()
    fig, (ax1, ax2) = p.subplots(1, 2, figsize=(11, 4.2))
    ks = [row["modes"] for row in rows[1:]]
    labels = {"rms_normal_force_n": "RMS normal force"} | {f"amp_{n}_m": f"line {n}"
                                                             for n in LINES}
    for key, label in labels.items():
        e = [max(row[f"err_{key}_pct"], 1e-4) for row in rows[1:]]
        ax1.semilogy(ks, e, "o-", ms=3, label=label)
    ax1.axhline(a.tolerance, color="k", ls="--", lw=0.8)
    ax1.text(ks[-1], a.tolerance, f" {a.tolerance} %", va="bottom", ha="right", fontsize=8)
    ax1.set_xlabel("solver.modes (fixed-interface modes)")
    ax1.set_ylabel("error against the full model, % (below 1e-4 %: drawn at 1e-4 %)")
    ax1.set_title("Table 2 case, disc 1: accuracy", fontsize=10)
    ax1.legend(fontsize=7)
    ax2.plot(ks, [row["us_per_step"] for row in rows[1:]], "o-", ms=3, label="reduced model")
    ax2.axhline(rows[0]["us_per_step"], color="C3", ls="--", label="full model")
    ax2.set_ylim(bottom=0)
    ax2.set_xlabel("solver.modes (fixed-interface modes)")
    ax2.set_ylabel("fmi2DoStep wall time per internal step, us")
    ax2.set_title("cost (fastest of %d runs, one core)" % a.repeat, fontsize=10)
    ax2.legend(fontsize=8)
    fig.suptitle(f"Reduced-order model against solver.modes, {common.clearance_text(a)}",
                 fontsize=10)
    fig.tight_layout()
    img = os.path.join(a.out, "modes.png")
    fig.savefig(img, dpi=120)
    if a.img:
        shutil.copyfile(img, a.img)
    print(f"wrote {path} and {img}")


def lambda_accuracy(arg):
    a, k = arg
    return accuracy(a, k)


if __name__ == "__main__":
    main()
