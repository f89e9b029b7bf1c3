#!/usr/bin/env python3
"""Convergence of the FMU's integrator against solver.step, through fmpy.

1. Without contact (rub off, Table 2 speeds, from rest, 0.3 s): global error of disc-1 ux
   against a reference run at 1/32 of the largest step, and its observed order.
2. With rub (Table 2 case, 3 s from the linear steady state, first second discarded): RMS normal
   force and the disc-1 ux amplitude spectrum at each step against a 4x finer step. Reported:
   the largest step whose two differences are both below 0.5 %, half the 1 % requirement, as a
   margin for other speeds and parameters than this one case (the criterion the default
   solver.step = 1e-4 s was chosen by).
3. Transient with rub (Table 2 case from rest, 0.2 s, output at every internal step): each
   impact's peak normal force, and the RMS normal force and disc-1 ux RMS over 50 ms windows
   (sampled every 1e-4 s), at 1e-4, 5e-5, 2.5e-5 and 1e-5 s against a reference at 1e-6 s.
   Reported: the first impact's and the grazing (weakest) impact's peak differences, the
   largest over all impacts and windows, and the largest step whose transient differences are
   all below 1 %.

The last lines printed state the default step's errors and whether it meets the 0.5 % rule;
the README and docs/sweeps-performance.md quote them.

--geometry NAME|FILE runs another geometry than the FMU's default (model.geometry: a shipped
name such as engine-scale-geometry.json, or a file's path). Writes convergence.csv,
convergence_transient.csv and convergence.png to --out (default out/) and prints a Markdown table.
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
DEFAULT_STEP = 1e-4
TRANSIENT_STEPS = [1e-4, 5e-5, 2.5e-5, 1e-5]
TRANSIENT_REF = 1e-6
TRANSIENT_STOP = 0.2
WINDOW = 0.05
SAMPLE = 1e-4  # the windows' sampling, a multiple of every transient step
TRANSIENT_LIMIT = 0.01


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


def run_transient(step, geometry=None):
    """From rest with rub, output at every internal step."""
    from fmpy import simulate_fmu
    sv = {"lp.speed": W, "hp.speed": -1.7 * W, "rub.enabled": True, "solver.step": step,
          "solver.start_steady": False}
    if geometry:
        sv["model.geometry"] = geometry
    r = simulate_fmu(FMU, stop_time=TRANSIENT_STOP, output_interval=step, start_values=sv,
                     output=["disc[1].ux", "rub.normal_force", "rub.contact"])
    return step, r["time"], r["disc[1].ux"], r["rub.normal_force"], r["rub.contact"].astype(bool)


def impacts(t, f, contact):
    """(onset time, peak normal force) of each contact episode."""
    edge = np.diff(contact.astype(int))
    on = np.flatnonzero(edge > 0) + 1
    if contact[0]:
        on = np.concatenate([[0], on])
    off = np.flatnonzero(edge < 0) + 1
    out = []
    for a in on:
        later = off[off > a]
        b = later[0] if len(later) else len(f)
        out.append((t[a], np.max(f[a:b])))
    return out


def windowed(t, x):
    """RMS of x over each WINDOW, from the samples on the SAMPLE grid."""
    k = t / SAMPLE
    grid = np.abs(k - np.round(k)) < 1e-6
    tg, xg = t[grid], x[grid]
    edges = np.arange(0.0, TRANSIENT_STOP + WINDOW / 2, WINDOW)
    return np.array([np.sqrt(np.mean(xg[(tg > a + 1e-9) & (tg <= b + 1e-9)] ** 2))
                     for a, b in zip(edges[:-1], edges[1:])])


def transient_metrics(runs):
    """Per step: (step, first impact peak difference, grazing impact peak difference, largest
    impact peak difference, largest windowed RMS F_N difference, largest windowed RMS ux
    difference), all relative to the reference; and the reference's impacts."""
    _, t_r, x_r, f_r, c_r = runs[TRANSIENT_REF]
    ref = impacts(t_r, f_r, c_r)
    if not ref:
        return [], ref, None
    wf_r, wx_r = windowed(t_r, f_r), windowed(t_r, x_r)
    weakest = int(np.argmin([p for _, p in ref]))
    rows = []
    for h in TRANSIENT_STEPS:
        _, t, x, f, c = runs[h]
        imp = impacts(t, f, c)
        if len(imp) != len(ref):
            raise SystemExit(f"step {h:g}: {len(imp)} impacts in {TRANSIENT_STOP} s, the reference "
                             f"has {len(ref)}: the transient case does not compare")
        peak = [abs(p - pr) / pr for (_, p), (_, pr) in zip(imp, ref)]
        d_wf = np.max(np.abs(windowed(t, f) - wf_r) / wf_r)
        d_wx = np.max(np.abs(windowed(t, x) - wx_r) / wx_r)
        rows.append((h, peak[0], peak[weakest], max(peak), d_wf, d_wx))
    return rows, ref, weakest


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
        transient = {r[0]: r for r in pool.map(functools.partial(run_transient, geometry=geometry),
                                                 TRANSIENT_STEPS + [TRANSIENT_REF])}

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

    trows, ref, weakest = transient_metrics(transient)
    with open(os.path.join(a.out, "convergence_transient.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["solver_step_s", "first_impact_peak_difference_rel", "grazing_impact_peak_difference_rel",
                    "largest_impact_peak_difference_rel", "largest_window_rms_normal_force_difference_rel",
                    "largest_window_rms_ux_difference_rel"])
        w.writerows(trows)
    d = {r[0]: r for r in rows}[DEFAULT_STEP]
    meets = d[5] < MARGIN and d[6] < MARGIN
    summary = (f"default solver.step = {DEFAULT_STEP:g} s: error without contact {d[1]:.2e} (order {d[2]:.2f}); "
               f"steady rub against a 4x finer step: RMS normal force {100 * d[5]:.2f} %, spectrum "
               f"{100 * d[6]:.2f} % ({'meets' if meets else 'misses'} the {100 * MARGIN:g} % rule)")
    if not ref:
        print(f"\nTransient from rest with rub: no contact in {TRANSIENT_STOP:g} s, nothing to compare")
    else:
        (t0, p0), (tg, pg) = ref[0], ref[weakest]
        print(f"\nTransient from rest with rub, {TRANSIENT_STOP:g} s, against solver.step = {TRANSIENT_REF:g} s: "
              f"{len(ref)} impacts, the first at {t0:.4f} s (peak {p0:.1f} N), the grazing one at {tg:.4f} s "
              f"(peak {pg:.1f} N); RMS over {1e3 * WINDOW:g} ms windows.\n")
        print("| solver.step (s) | first impact peak | grazing impact peak | largest impact peak | largest window RMS F_N | largest window RMS ux |")
        print("|---:|---:|---:|---:|---:|---:|")
        for h, *diff in trows:
            print(f"| {h:.2e} | " + " | ".join(f"{100 * v:.2f} %" for v in diff) + " |")
        fine = [r[0] for r in trows if max(r[1:]) < TRANSIENT_LIMIT]
        transient_ok = max(fine) if fine else None
        print(f"\nlargest step with every transient difference below {100 * TRANSIENT_LIMIT:g} %: {transient_ok}")
        td = {r[0]: r for r in trows}[DEFAULT_STEP]
        summary += (f"; transient from rest: first impact peak {100 * td[1]:.2f} %, grazing impact peak "
                    f"{100 * td[2]:.2f} %, windowed RMS normal force {100 * td[4]:.2f} %, windowed RMS ux "
                    f"{100 * td[5]:.2f} %")
    # The default step's errors, as the README and the docs quote them.
    print("\n" + summary)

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
