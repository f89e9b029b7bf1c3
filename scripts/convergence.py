#!/usr/bin/env python3
"""Convergence of the FMU's integrator against solver.step, through fmpy.

1. Without contact (rub off, Table 2 speeds, from rest, 0.3 s): global error of disc-1 ux
   against a reference run at 1/32 of the largest step, and its observed order.
2. With rub (Table 2 case, 3 s from the linear steady state, first second discarded): RMS normal
   force and the disc-1 ux amplitude spectrum at each step against a 4x finer step. Reported:
   the largest step whose two differences are both below 0.5 %, half the 1 % requirement, as a
   margin for other speeds and parameters than this one case (the criterion the default
   solver.step = 1e-4 s was chosen by).

--geometry NAME|FILE runs another geometry than the FMU's default (model.geometry: a shipped
name such as engine-scale-geometry.json, or a file's path). Writes convergence.csv and
convergence.png to --out (default out/) and prints a Markdown table.
"""
import argparse
import csv
import functools
import os
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FMU = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "fmu", "DualRotorCasing.fmu")
W = 3000 * np.pi / 30
STEPS = [4e-4, 2e-4, 1e-4, 5e-5]
COMM = 4e-4  # a multiple of every step tried
MARGIN = 0.005


def run(args, geometry=None):
    step, rub, stop, steady = args
    from fmpy import simulate_fmu
    sv = {"lp.speed": W, "hp.speed": -1.7 * W, "rub.enabled": rub, "solver.step": step,
          "solver.start_steady": steady}
    if geometry:
        sv["model.geometry"] = geometry
    r = simulate_fmu(FMU, stop_time=stop, output_interval=COMM, start_values=sv,
                     output=["disc[1].ux", "rub.normal_force"])
    return step, rub, r["time"], r["disc[1].ux"], r["rub.normal_force"]


def spectrum(x):
    w = np.hanning(len(x))
    return 2 * np.abs(np.fft.rfft((x - x.mean()) * w)) / np.sum(w)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out"))
    ap.add_argument("--geometry", default=None,
                    help="model.geometry: a shipped geometry's name or a file's path "
                         "(default: the FMU's default geometry)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    geometry = a.geometry
    if geometry and os.path.isfile(geometry):
        geometry = os.path.abspath(geometry)
    runner = functools.partial(run, geometry=geometry)

    free_jobs = [(h, False, 0.3, False) for h in STEPS + [STEPS[0] / 32]]
    rub_jobs = [(h, True, 3.0, True) for h in sorted(set(STEPS + [h / 4 for h in STEPS]))]
    with ProcessPoolExecutor() as pool:
        free = {h: (t, x) for h, _, t, x, _ in pool.map(runner, free_jobs)}
        rubbed = {h: (t, x, f) for h, _, t, x, f in pool.map(runner, rub_jobs)}

    t_ref, x_ref = free[STEPS[0] / 32]
    amp = np.max(np.abs(x_ref))
    free_err = {h: np.max(np.abs(free[h][1] - x_ref)) / amp for h in STEPS}
    orders = {STEPS[i + 1]: np.log(free_err[STEPS[i]] / free_err[STEPS[i + 1]]) / np.log(2)
              for i in range(len(STEPS) - 1)}

    def metrics(h):
        t, x, f = rubbed[h]
        keep = t >= 1.0
        return np.sqrt(np.mean(f[keep] ** 2)), spectrum(x[keep])

    rows = []
    for h in STEPS:
        (rms, spec), (rms4, spec4) = metrics(h), metrics(h / 4)
        d_rms = abs(rms - rms4) / rms4
        d_spec = np.linalg.norm(spec - spec4) / np.linalg.norm(spec4)
        rows.append((h, free_err[h], orders.get(h, float("nan")), rms, rms4, d_rms, d_spec))
    ok = [r[0] for r in rows if r[5] < MARGIN and r[6] < MARGIN]
    chosen = max(ok) if ok else None

    with open(os.path.join(a.out, "convergence.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["solver_step_s", "free_global_error_rel", "observed_order", "rub_rms_normal_force_N",
                    "rub_rms_normal_force_quarter_step_N", "rub_rms_difference_rel", "rub_spectrum_difference_rel"])
        w.writerows(rows)
    print("| solver.step (s) | error without contact | order | RMS F_N (N) | RMS F_N at step/4 (N) | RMS difference | spectrum difference |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for h, e, o, rms, rms4, dr, ds in rows:
        order = f"{o:.2f}" if np.isfinite(o) else "-"
        print(f"| {h:.2e} | {e:.2e} | {order} | {rms:.3f} | {rms4:.3f} | {100 * dr:.2f} % | {100 * ds:.2f} % |")
    print(f"\nlargest step with both rub differences below {100 * MARGIN:g} %: {chosen}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    hs = np.array(STEPS)
    ax[0].loglog(hs, [free_err[h] for h in STEPS], "o-", label="global error, no contact")
    ax[0].loglog(hs, free_err[STEPS[-1]] * (hs / hs[-1]) ** 2, "k--", label="slope 2")
    ax[0].set_xlabel("solver.step (s)")
    ax[0].set_ylabel("max |ux - ux_ref| / max |ux_ref|")
    ax[0].legend()
    ax[0].grid(True, which="both", alpha=0.3)
    ax[1].loglog(hs, [r[5] for r in rows], "o-", label="RMS normal force")
    ax[1].loglog(hs, [r[6] for r in rows], "s-", label="disc-1 ux spectrum")
    ax[1].axhline(0.01, color="k", ls=":", label="1 % requirement")
    ax[1].axhline(MARGIN, color="0.5", ls="--", label="0.5 % (choice)")
    ax[1].set_xlabel("solver.step (s)")
    ax[1].set_ylabel("relative difference to step / 4")
    ax[1].legend()
    ax[1].grid(True, which="both", alpha=0.3)
    fig.suptitle("Integrator convergence (Table 2 case, "
                 f"{os.path.basename(geometry) if geometry else 'default geometry'})")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "convergence.png"), dpi=120)
    return 0 if chosen is not None else 1


if __name__ == "__main__":
    sys.exit(main())
