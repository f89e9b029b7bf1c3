#!/usr/bin/env python3
"""Evaluate a geometry against the paper's targets (docs/paper-reproduction.md), print each
with its number, and write a JSON summary.

    .venv/bin/python scripts/geometry_targets.py                 # the FMU's default geometry
    .venv/bin/python scripts/geometry_targets.py engine-scale-geometry.json   # or any file

The geometry is a file's path or the name of a geometry in data/; omitted, the FMU's default
(no `model.geometry` start value, `dual-rotor` without --geometry). evaluate() returns the
summary without printing; scripts/paper/numbers.py and tests/python/test_paper.py use it.

Targets (Table 2 parameters: c = 1e-4 m, x_m = 8e-5 m, y_m = 0, k_r = 8e6 N/m, mu = 0.3,
U = 156e-6 kg m on each of the four discs; eta = -1.7 unless said):

- Table 1: the first six undamped natural frequencies at rest within 0.3 % of 24.277, 35.002 x2,
  74.714, 94.122 x2 Hz, with the paper's mode types (torsion, lateral pair, torsion, lateral pair).
  From `dual-rotor modal --geometry FILE`.
- Fig. 4 resonances, from `dual-rotor campbell --geometry FILE --eta -1.7` (0-6000 rev/min in
  20 rev/min steps, crossings by linear interpolation as scripts/paper/common.py's crossings()
  finds them: the LP line f1 = n/60 excites the modes whirling forward, the HP line
  f2 = |eta| n/60 in counter-rotation those whirling backward, lateral modes numbered by frequency
  within each whirl): point B (f1 x 1st forward) at 2300 +- 100 rev/min; point A (f2 x a 1st
  mode) below 1700 rev/min; a crossing of the second lateral pair (the 2nd lateral mode of
  either whirl, k = 2) with its line in 3500-5800 rev/min.
- Through the FMU (fmpy, `model.geometry` = the file's absolute path, `solver.start_steady`
  true, STOP s simulated, 1e-4 s output interval, statistics over the last KEEP s):
  rub at 2300 rev/min (Fig. 5) and 3000 rev/min (Table 2, Fig. 9) with contact fraction, RMS
  normal force and whirl radius; the 800-5800 rev/min sweep in 100 rev/min steps bounded at every
  speed (no refused step, no runaway dry whip), and how many of its speeds rub in 1700-2300
  rev/min (the paper: "rubbing appears frequently") and in 4000-5800 ("rubbing becomes very
  strong"); rub at >= 8 of the 10 ratios eta = +-1.5 ... +-1.9
  at 3000 rev/min (Fig. 8); at 2300 rev/min the rim twist R_d (theta - mean theta) of disc 1
  against its whirl radius (Fig. 6, conclusion 2); the point-mass casing (`casing.model` = 2)
  against the beam casing at 2300 rev/min (Fig. 7); counter- against co-rotation at each |eta|
  (conclusion 3), with the Campbell frequencies at 3000 rev/min that explain it.

Definitions (all over the kept window): contact fraction = share of samples with rub.contact
true; RMS F_N = sqrt(mean(F_N^2)) over all samples (zeros included); whirl radius = peak of
sqrt(ux^2 + uy^2) of disc 1 (absolute), and relative to the casing node at the rub plane;
rim twist = peak |R_d (theta - mean theta)| of disc 1, R_d the geometry's rub disc radius.
A case is a runaway if the FMU refused a step (fmi2Discard) or if, in near-full contact
(> 50 %), the peak relative whirl of the last quarter of the run exceeds that of the quarter
before by more than 10 %, or if it exceeds 10 clearances.

The HP compressor disc's twist (disc[3].rz) is driven only through the unbalance's
lateral-torsional coupling (torque T_z = U (x'' sin psi - y'' cos psi) on the torsion DOFs): its
peak |theta - mean| and its strongest spectral lines at 2300 rev/min are reported; without the
coupling it is identically zero.

Cases run in parallel worker processes (--workers, default 2). Needs target/fmu/DualRotorCasing.fmu
(scripts/build-fmu) and target/release/dual-rotor (cargo build --release --bin dual-rotor).
"""
import argparse
import csv
import io
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "paper"))
import common  # noqa: E402

TABLE1 = (24.277, 35.002, 35.002, 74.714, 94.122, 94.122)
TABLE1_TYPES = ("torsional", "lateral", "lateral", "torsional", "lateral", "lateral")
TABLE1_TOL = 0.3  # %
TABLE2 = common.TABLE2  # set explicitly so the geometry file's rub section does not matter
CLEARANCE = TABLE2["rub.clearance"]
ETA = -1.7
RATIOS = (-1.9, -1.8, -1.7, -1.6, -1.5, 1.5, 1.6, 1.7, 1.8, 1.9)
SECOND_PAIR = (3500.0, 5800.0)  # rev/min: a crossing of the second lateral pair in this window
# Speed bands of the sweep whose rubbing speeds are counted: the paper's "rubbing appears
# frequently" (1700-2300 rev/min) and "rubbing becomes very strong" (4000-5800 rev/min).
RUB_BANDS = ((1700.0, 2300.0), (4000.0, 5800.0))
OUTPUTS = ["disc[1].ux", "disc[1].uy", "disc[1].rz", "disc[3].rz", "casing.node[2].ux",
           "casing.node[2].uy", "rub.normal_force", "rub.contact"]
UM = 1e6


# ---------------------------------------------------------------- CLI: modal and Campbell

def cli(bin_path, *args, timeout=120):
    """Rows of a `dual-rotor` command's CSV output. A run that does not finish within `timeout`
    seconds raises subprocess.TimeoutExpired (the eigen solver has been seen to stall on a valid
    geometry at exactly 0 rev/min)."""
    out = subprocess.run([bin_path, *map(str, args)], check=True, capture_output=True,
                         text=True, timeout=timeout).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    for r in rows:
        r["mode"] = int(r["mode"])
        r["frequency_hz"] = float(r["frequency_hz"])
        if "lp_rpm" in r:
            r["lp_rpm"] = float(r["lp_rpm"])
    return rows


def undamped(data):
    """A copy of a geometry's data with every damping removed (Rayleigh alpha and beta, the
    bearings' c), for the undamped natural frequencies Table 1 is compared with."""
    g = json.loads(json.dumps(data))
    for k in ("rayleigh_alpha_per_s", "rayleigh_beta_s"):
        if k in g.get("damping", {}):
            g["damping"][k] = 0.0
    for b in g.get("bearings", []):
        for k in ("cxx_N_s_per_m", "cyy_N_s_per_m"):
            if k in b:
                b[k] = 0.0
    return g


def table1(data, bin_path):
    """Table 1 against the undamped natural frequencies at rest (`dual-rotor modal` on the
    geometry with its damping removed; the CLI reports damped frequencies)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
        json.dump(undamped(data), fh)
    try:
        rows = cli(bin_path, "modal", "--geometry", fh.name, "--modes", 8)
    finally:
        os.unlink(fh.name)
    out = []
    for r, ref, typ in zip(rows, TABLE1, TABLE1_TYPES):
        err = 100.0 * (r["frequency_hz"] - ref) / ref
        out.append({"mode": r["mode"], "paper_hz": ref, "hz": r["frequency_hz"], "error_pct": err,
                    "type": r["type"], "structure": r["structure"], "whirl": r["whirl"],
                    "paper_type": typ})
    pairs_ok = all(abs(out[i]["hz"] - out[i + 1]["hz"]) < 1e-6 * out[i]["hz"] for i in (1, 4))
    met = (all(abs(m["error_pct"]) <= TABLE1_TOL for m in out)
           and all(m["type"] == m["paper_type"] for m in out) and pairs_ok)
    return {"modes": out, "max_abs_error_pct": max(abs(m["error_pct"]) for m in out),
            "types_match": all(m["type"] == m["paper_type"] for m in out), "pairs": pairs_ok,
            "seventh_hz": rows[6]["frequency_hz"] if len(rows) > 6 else None, "met": met}


def resonances(gargs, bin_path, eta=ETA, rpm_to=6000, step=20):
    rows = cli(bin_path, "campbell", *gargs, "--eta", eta, "--rpm-from", 0,
               "--rpm-to", rpm_to, "--rpm-step", step, "--modes", 14,
               timeout=900)  # 301 speeds: about 40 s alone, several minutes on a loaded machine
    xs = common.crossings(rows, eta)
    for x in xs:  # the dominant structure of the crossed mode, at the nearest diagram speed
        n = min({r["lp_rpm"] for r in rows}, key=lambda v: abs(v - x["rpm"]))
        cand = [r for r in rows if r["lp_rpm"] == n and r["type"] == "lateral"
                and r["whirl"] == x["whirl"]]
        x["structure"] = min(cand, key=lambda r: abs(r["frequency_hz"] - x["frequency_hz"]))["structure"]
    b = [x for x in xs if x["line"] == "f1" and x["k"] == 1]
    a = [x for x in xs if x["line"] == "f2" and x["k"] == 1]
    second = [x for x in xs if x["k"] == 2]
    second_in = [x for x in second if SECOND_PAIR[0] <= x["rpm"] <= SECOND_PAIR[1]]
    pb = b[0]["rpm"] if b else None
    pa = a[0]["rpm"] if a else None
    return {"eta": eta, "step_rpm": step, "crossings": xs,
            "point_B_rpm": pb, "point_B_met": pb is not None and abs(pb - 2300) <= 100,
            "point_A_rpm": pa, "point_A_met": pa is not None and pa < 1700,
            "second_mode_rpm": [x["rpm"] for x in second],
            "second_mode_in_window": [x["rpm"] for x in second_in],
            "second_mode_met": bool(second_in)}


def campbell_3000(gargs, bin_path, rpm=3000.0):
    """Lateral natural frequencies at 3000 rev/min for each ratio of Fig. 8, and where the two spool
    lines sit against the modes of the whirl they excite (f1: forward; f2: forward for eta > 0,
    backward for eta < 0; whirl relative to the LP spin)."""
    out = []
    for eta in RATIOS:
        rows = [r for r in cli(bin_path, "modal", *gargs, "--lp-rpm", rpm, "--eta", eta,
                               "--modes", 14) if r["type"] == "lateral"]
        fwd = sorted(r["frequency_hz"] for r in rows if r["whirl"] == "forward")
        bwd = sorted(r["frequency_hz"] for r in rows if r["whirl"] == "backward")
        f1, f2 = rpm / 60.0, abs(eta) * rpm / 60.0
        hp_modes = fwd if eta > 0 else bwd
        near2 = min(hp_modes, key=lambda f: abs(f - f2))
        near1 = min(fwd, key=lambda f: abs(f - f1))
        out.append({"eta": eta, "f1_hz": f1, "f2_hz": f2, "forward_hz": fwd[:4],
                    "backward_hz": bwd[:4], "f2_whirl": "forward" if eta > 0 else "backward",
                    "f2_nearest_hz": near2, "f2_detuning_pct": 100.0 * (near2 - f2) / f2,
                    "f1_nearest_hz": near1, "f1_detuning_pct": 100.0 * (near1 - f1) / f1,
                    "second_backward_hz": bwd[1] if len(bwd) > 1 else None,
                    "second_forward_hz": fwd[1] if len(fwd) > 1 else None})
    return out


def plausibility(g):
    """Section walls, disc shapes and bearing damping of the geometry, for the plausibility table:
    for each tube od, id, wall t, od/t and mass per length; for each disc m, Id, Ip, the gyration
    radius r_g = sqrt(Ip/m), the radius sqrt(2 Ip/m) of the uniform disc with that Ip and m, and
    the width w = sqrt(12 (Id - Ip/2)/m) of the uniform disc with that Id (an axisymmetric body has
    Id >= Ip/2); for each bearing its damping."""
    rho = {k: v["rho_kg_per_m3"] for k, v in g["materials"].items()}
    secs = []
    for st in ("lp", "hp", "casing"):
        for i, e in enumerate(g[st]["elements"]):
            od, id_ = e["outer_diameter_m"], e["inner_diameter_m"]
            t = (od - id_) / 2
            secs.append({"structure": st, "segment": i + 1, "elements": e["count"], "od_m": od,
                         "id_m": id_, "wall_m": t, "od_over_t": od / t if t > 0 else None,
                         "mass_per_m": rho[g[st]["material"]] * np.pi / 4 * (od ** 2 - id_ ** 2)})
    discs = []
    for d in g["discs"]:
        m, Id, Ip = d["mass_kg"], d["Id_kg_m2"], d["Ip_kg_m2"]
        w2 = 12 * (Id - Ip / 2) / m
        discs.append({"name": d["name"], "m": m, "Id": Id, "Ip": Ip, "r_g": float(np.sqrt(Ip / m)),
                      "uniform_radius": float(np.sqrt(2 * Ip / m)),
                      "width": float(np.sqrt(max(w2, 0.0))) if w2 >= -1e-6 * Id / m else None})
    bearings = [{"name": b["name"], "k": b["kxx_N_per_m"], "c": b["cxx_N_s_per_m"]}
                for b in g["bearings"]]
    return {"sections": secs, "discs": discs, "bearings": bearings}


def print_plausibility(pl, rd):
    print("## Plausibility of the design (sections, discs, bearings)\n")
    print("| structure | segment | elements | od (mm) | id (mm) | wall (mm) | od/wall | mass per m (kg/m) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for s in pl["sections"]:
        print(f"| {s['structure']} | {s['segment']} | {s['elements']} | {s['od_m'] * 1e3:.2f} | "
              f"{s['id_m'] * 1e3:.2f} | {s['wall_m'] * 1e3:.2f} | {fmt(s['od_over_t'], '.0f')} | "
              f"{s['mass_per_m']:.3f} |")
    print(f"\n| disc | m (kg) | Id (kg m2) | Ip (kg m2) | r_g = sqrt(Ip/m) (m) | uniform-disc radius (m) | "
          f"uniform-disc width from Id (m) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for d in pl["discs"]:
        print(f"| {d['name']} | {d['m']:.3f} | {d['Id']:.5f} | {d['Ip']:.5f} | {d['r_g']:.3f} | "
              f"{d['uniform_radius']:.3f} | {fmt(d['width'], '.3f', 'Id < Ip/2')} |")
    d1 = pl["discs"][0]
    print(f"\ndisc 1 gyration radius {d1['r_g']:.3f} m = {d1['r_g'] / rd:.2f} x its rim radius {rd} m "
          f"({'below' if d1['r_g'] < rd else 'ABOVE'} the rim; a uniform disc has 0.71)")
    print("\n| bearing | k (N/m) | c (N s/m) |")
    print("|---|---:|---:|")
    for b in pl["bearings"]:
        print(f"| {b['name']} | {b['k']:.4g} | {b['c']:.4g} |")
    print()


# ---------------------------------------------------------------- FMU cases

def fmu_case(arg):
    """One FMU run; returns scalar statistics over the last `keep` seconds (or the failure)."""
    sv = {**arg["geometry_sv"], "solver.start_steady": True, **TABLE2, **arg.get("extra", {})}
    if arg.get("casing_model", 1) != 1:
        sv["casing.model"] = arg["casing_model"]
    base = {k: arg[k] for k in ("rpm", "eta", "casing_model")}
    t0 = time.time()
    try:
        r = common.simulate(arg["rpm"], arg["eta"], arg["stop"], sv, outputs=OUTPUTS,
                            fmu=arg["fmu"])
    except common.FMUFailure as e:
        return {**base, "failed": True, "status": e.status, "message": str(e),
                "wall_s": time.time() - t0}
    stop, keep, rd = arg["stop"], arg["keep"], arg["disc_radius"]
    s = common.steady(r, stop - keep)
    t = s["time"]
    ux, uy = s["disc[1].ux"], s["disc[1].uy"]
    cx, cy = s["casing.node[2].ux"], s["casing.node[2].uy"]
    r_abs = np.hypot(ux, uy)
    rel = (ux - cx) + 1j * (uy - cy)
    r_rel = np.abs(rel)
    # whirl direction of the disc relative to the casing: sign of Im(conj(z) z'), LP spin positive
    dz = np.gradient(rel, t)
    backward = float(np.mean(np.imag(np.conj(rel) * dz) < 0))
    q = len(t) // 2
    growth = float(r_rel[q:].max() / max(r_rel[:q].max(), 1e-30))
    contact = float(np.mean(s["rub.contact"] > 0.5))
    fn = s["rub.normal_force"]
    theta = s["disc[1].rz"]
    rim = rd * (theta - theta.mean())
    f, A = common.spectrum(theta)
    band = (f > 1.0) & (f < 400.0)
    twist_f = float(f[band][np.argmax(A[band])]) if np.any(A[band] > 0) else None
    f3, A3 = common.spectrum(s["disc[3].rz"])
    twist3_f = float(f3[band][np.argmax(A3[band])]) if np.any(A3[band] > 0) else None
    fu, Au = common.spectrum(ux)
    lines = common.freq_lines(arg["rpm"], arg["eta"])
    theta3 = s["disc[3].rz"]
    full = np.hypot(np.asarray(r["disc[1].ux"]) - np.asarray(r["casing.node[2].ux"]),
                    np.asarray(r["disc[1].uy"]) - np.asarray(r["casing.node[2].uy"]))
    runaway = (contact > 0.5 and growth > 1.1) or r_rel.max() > 10 * CLEARANCE
    return {**base, "failed": False, "wall_s": time.time() - t0,
            "contact": contact, "fn_rms": float(np.sqrt(np.mean(fn ** 2))), "fn_peak": float(fn.max()),
            "whirl_peak": float(r_abs.max()), "whirl_rms": float(np.sqrt(np.mean(r_abs ** 2))),
            "rel_whirl_peak": float(r_rel.max()), "rel_whirl_max_run": float(full.max()),
            "casing_peak": float(np.hypot(cx, cy).max()), "backward_fraction": backward,
            "growth": growth, "runaway": bool(runaway),
            "twist_mean": float(theta.mean()), "rim_twist_peak": float(np.abs(rim).max()),
            "twist_freq_hz": twist_f, "disc3_twist_peak": float(np.abs(s["disc[3].rz"]).max()),
            "disc3_twist_freq_hz": twist3_f, "disc3_twist_mean": float(theta3.mean()),
            "disc3_twist_vib_peak": float(np.abs(theta3 - theta3.mean()).max()),
            "disc3_twist_lines": common.spectral_lines(theta3, lines),
            "disc1_twist_lines": common.spectral_lines(theta, lines),
            "ux_f1": common.line_amplitude(fu, Au, lines["f1"]),
            "ux_f2": common.line_amplitude(fu, Au, lines["f2"])}


def rubs(c):
    return (not c.get("failed") and "error" not in c) and c["contact"] > 0


def bounded(c):
    return (not c.get("failed") and "error" not in c) and not c["runaway"]


# ---------------------------------------------------------------- report

def fmt(x, spec=".1f", none="-"):
    return none if x is None else format(x, spec)


def case_row(c):
    if "error" in c:
        return f"error: {c['error']}"
    if c.get("failed"):
        return f"REFUSED STEP (status {c['status']}): {c['message'][:120]}"
    return (f"contact {100 * c['contact']:5.1f} %, RMS F_N {c['fn_rms']:7.2f} N (peak {c['fn_peak']:7.1f}), "
            f"whirl {c['whirl_peak'] * UM:6.1f} um (rel. casing {c['rel_whirl_peak'] * UM:6.1f}), "
            f"backward {100 * c['backward_fraction']:3.0f} %"
            + (", RUNAWAY" if c["runaway"] else ""))


def verdict(ok):
    return "met" if ok else "MISSED"


def evaluate(geometry=None, fmu=common.FMU, bin_path=common.BIN, workers=2, stop=2.0, keep=0.5,
             sweep_step=100.0, sweep=True, run_fmu=True, extra=None, label="FMU cases ",
             campbell_step=20):
    """Every target for one geometry (a common.Geometry, a file or data/ name, or None for the
    FMU's default); returns the summary dict (the JSON main() writes). `extra`: more start
    values for every FMU run (e.g. {"model.unbalance_coupling": False})."""
    t_start = time.time()
    g = geometry if isinstance(geometry, common.Geometry) else common.Geometry(geometry)
    gdata, rd = g.data, g.disc_radius
    geom_name = (os.path.relpath(g.path, common.ROOT) if g.path.startswith(common.ROOT)
                 else g.path)
    summary = {"geometry": geom_name, "fmu_default": g.fmu_value is None,
               "title": gdata.get("title"), "stop_s": stop, "keep_s": keep, "table2": TABLE2,
               "extra": extra or {}, "disc_radius": rd, "sweep_step": sweep_step}
    summary["plausibility"] = plausibility(gdata)
    summary["table1"] = table1(g.data, bin_path)
    summary["resonances"] = resonances(g.cli, bin_path, step=campbell_step)
    summary["campbell_3000"] = campbell_3000(g.cli, bin_path)
    if not run_fmu:
        return finish(summary, t_start)

    # FMU cases: the sweep at eta = -1.7 (contains 2300 and 3000), the other ratios at 3000,
    # the point-mass casing at 2300
    base = {"geometry_sv": g.start_values(), "fmu": os.path.abspath(fmu), "stop": stop,
            "keep": keep, "disc_radius": rd, "extra": extra or {}}
    cases = []
    sweep_rpms = ([float(n) for n in np.arange(800.0, 5800.0 + 1e-9, sweep_step)] if sweep
                  else [])
    for n in sorted(set(sweep_rpms) | {2300.0, 3000.0}):
        cases.append({**base, "rpm": n, "eta": ETA, "casing_model": 1})
    for eta in RATIOS:
        if eta != ETA:
            cases.append({**base, "rpm": 3000.0, "eta": eta, "casing_model": 1})
    cases.append({**base, "rpm": 2300.0, "eta": ETA, "casing_model": 2})
    res = common.pmap(fmu_case, cases, workers=workers, label=label)
    for c, r in zip(cases, res):
        r.setdefault("rpm", c["rpm"])
        r.setdefault("eta", c["eta"])
        r.setdefault("casing_model", c["casing_model"])

    def find(rpm, eta, cm=1):
        return next(r for r in res if r["rpm"] == rpm and r["eta"] == eta and r["casing_model"] == cm)

    c2300, c3000, cpm = find(2300.0, ETA), find(3000.0, ETA), find(2300.0, ETA, 2)
    summary["cases"] = res
    summary["c2300"], summary["c3000"], summary["c2300_point_mass"] = c2300, c3000, cpm
    summary["fmu_wall_s"] = sum(r.get("wall_s", 0.0) for r in res)
    summary["rub_2300"] = {"met": rubs(c2300)}
    summary["rub_3000"] = {"met": rubs(c3000)}

    if sweep_rpms:
        sw = [find(n, ETA) for n in sweep_rpms]
        refused = [c["rpm"] for c in sw if c.get("failed") or "error" in c]
        runaway = [c["rpm"] for c in sw if not (c.get("failed") or "error" in c) and c["runaway"]]
        ok = [c for c in sw if not (c.get("failed") or "error" in c)]
        mx = max(ok, key=lambda c: c["rel_whirl_max_run"]) if ok else None
        summary["sweep"] = {"rpm": sweep_rpms, "rubbing": sum(1 for c in sw if rubs(c)),
                            "rubbing_rpm": [c["rpm"] for c in sw if rubs(c)],
                            "refused": refused, "runaway": runaway,
                            "max_rel_whirl": mx["rel_whirl_max_run"] if mx else None,
                            "max_rel_whirl_rpm": mx["rpm"] if mx else None,
                            "bands": [{"from": lo, "to": hi,
                                       "speeds": sum(1 for c in sw if lo <= c["rpm"] <= hi),
                                       "rubbing": sum(1 for c in sw
                                                      if lo <= c["rpm"] <= hi and rubs(c))}
                                      for lo, hi in RUB_BANDS],
                            "met": not refused and not runaway}

    rat = {eta: find(3000.0, eta) for eta in RATIOS}
    summary["ratio_cases"] = {f"{eta:+.1f}": c for eta, c in rat.items()}
    nr = sum(1 for c in rat.values() if rubs(c))
    summary["ratios"] = {"rubbing": nr, "met": nr >= 8,
                         "rubbing_etas": [e for e, c in rat.items() if rubs(c)]}

    c3 = []
    for m in (1.5, 1.6, 1.7, 1.8, 1.9):
        cn, co = rat[-m], rat[m]
        if any(c.get("failed") or "error" in c for c in (cn, co)):
            c3.append({"abs_eta": m, "holds": None})
            continue
        c3.append({"abs_eta": m, "counter_whirl": cn["whirl_peak"], "co_whirl": co["whirl_peak"],
                   "ratio": cn["whirl_peak"] / co["whirl_peak"],
                   "holds": cn["whirl_peak"] < co["whirl_peak"],
                   "counter_contact": cn["contact"], "co_contact": co["contact"],
                   "counter_fn_rms": cn["fn_rms"], "co_fn_rms": co["fn_rms"]})
    summary["conclusion3"] = {"per_eta": c3, "holds": sum(1 for x in c3 if x["holds"]),
                              "holds_at": [x["abs_eta"] for x in c3 if x["holds"]],
                              "fails_at": [x["abs_eta"] for x in c3 if x["holds"] is False]}

    if bounded(c2300):
        ratio = c2300["rim_twist_peak"] / max(c2300["whirl_peak"], 1e-30)
        summary["twist_2300"] = {"rim_twist_peak": c2300["rim_twist_peak"],
                                 "whirl_peak": c2300["whirl_peak"], "ratio": ratio, "met": ratio > 1,
                                 "twist_freq_hz": c2300["twist_freq_hz"],
                                 "disc1_lines": c2300["disc1_twist_lines"],
                                 "disc3_twist_peak": c2300["disc3_twist_peak"],
                                 "disc3_twist_vib_peak": c2300["disc3_twist_vib_peak"],
                                 "disc3_twist_mean": c2300["disc3_twist_mean"],
                                 "disc3_lines": c2300["disc3_twist_lines"]}
        summary["hp_twist_2300"] = {"met": c2300["disc3_twist_vib_peak"] > 0,
                                    "peak": c2300["disc3_twist_vib_peak"],
                                    "lines": c2300["disc3_twist_lines"]}
    else:
        summary["twist_2300"] = {"met": False}
        summary["hp_twist_2300"] = {"met": False}
    if bounded(c2300) and bounded(cpm):
        summary["point_mass_2300"] = {"point_mass_whirl": cpm["whirl_peak"],
                                      "beam_whirl": c2300["whirl_peak"],
                                      "smaller": cpm["whirl_peak"] < c2300["whirl_peak"],
                                      "point_mass_contact": cpm["contact"],
                                      "beam_contact": c2300["contact"],
                                      "point_mass_casing": cpm["casing_peak"],
                                      "beam_casing": c2300["casing_peak"]}
    return finish(summary, t_start)


def finish(summary, t_start):
    targets = {
        "table1": summary["table1"]["met"],
        "point_B": summary["resonances"]["point_B_met"],
        "point_A": summary["resonances"]["point_A_met"],
        "second_pair_3500_5800": summary["resonances"]["second_mode_met"],
    }
    for k, key in (("rub_2300", "rub_2300"), ("rub_3000", "rub_3000"), ("sweep_bounded", "sweep"),
                   ("ratios_8_of_10", "ratios"), ("twist_exceeds_whirl_2300", "twist_2300"),
                   ("hp_twist_nonzero_2300", "hp_twist_2300")):
        if key in summary:
            targets[k] = summary[key]["met"]
    summary["targets"] = targets
    summary["run_time_s"] = time.time() - t_start
    return summary


def report(summary):
    """Print the summary as the markdown tables of docs/paper-fit-geometry-results.md."""
    rd = summary["disc_radius"]
    print(f"# geometry targets: {summary['geometry']}"
          + (" (the FMU's default)" if summary["fmu_default"] else ""))
    print(f"{summary.get('title') or ''}\n")
    print_plausibility(summary["plausibility"], rd)

    t1 = summary["table1"]
    print("## Table 1 (undamped, 0 rev/min)\n")
    print("| mode | paper (Hz) | ours (Hz) | error (%) | type | structure |")
    print("|---:|---:|---:|---:|---|---|")
    for m in t1["modes"]:
        print(f"| {m['mode']} | {m['paper_hz']:.3f} | {m['hz']:.3f} | {m['error_pct']:+.3f} | "
              f"{m['type']}{'' if m['type'] == m['paper_type'] else ' (paper: ' + m['paper_type'] + ')'} "
              f"| {m['structure']} |")
    print(f"\nmax |error| {t1['max_abs_error_pct']:.3f} % (target 0.3 %), types "
          f"{'match' if t1['types_match'] else 'DIFFER'}, 7th mode {fmt(t1['seventh_hz'], '.2f')} Hz: "
          f"{verdict(t1['met'])}\n")

    rz = summary["resonances"]
    print(f"## Fig. 4 resonances (Campbell, eta = {ETA}, {rz['step_rpm']} rev/min steps)\n")
    print("| line | whirl | k | speed (rev/min) | frequency (Hz) | mode's structure |")
    print("|---|---|---:|---:|---:|---|")
    for x in rz["crossings"]:
        print(f"| {x['line']} | {x['whirl']} | {x['k']} | {x['rpm']:.0f} | {x['frequency_hz']:.1f} | "
              f"{x['structure']} |")
    print(f"\npoint B (f1 x 1st forward) {fmt(rz['point_B_rpm'], '.0f')} rev/min, target 2300 +- 100: "
          f"{verdict(rz['point_B_met'])}")
    print(f"point A (f2 x 1st backward) {fmt(rz['point_A_rpm'], '.0f')} rev/min, target < 1700: "
          f"{verdict(rz['point_A_met'])}")
    print(f"2nd lateral mode crossings {', '.join(f'{v:.0f}' for v in rz['second_mode_rpm']) or 'none'}"
          f" rev/min, target one in {SECOND_PAIR[0]:.0f}-{SECOND_PAIR[1]:.0f}: "
          f"{verdict(rz['second_mode_met'])}\n")

    if "cases" in summary:
        print_fmu(summary, rd)
    print_campbell_3000(summary["campbell_3000"])
    print("## Summary\n")
    for k, v in summary["targets"].items():
        print(f"- {k}: {verdict(v)}")
    print(f"\nrun time {summary['run_time_s']:.0f} s")


def print_fmu(summary, rd):
    c2300, c3000, cpm = summary["c2300"], summary["c3000"], summary["c2300_point_mass"]
    print(f"## Rub at 2300 and 3000 rev/min (eta = {ETA}, Table 2 parameters, last "
          f"{summary['keep_s']} s of {summary['stop_s']} s)\n")
    for name, c in (("2300 rev/min (Fig. 5)", c2300), ("3000 rev/min (Table 2)", c3000)):
        print(f"- {name}: {case_row(c)}: rub {verdict(rubs(c))}")
    print()
    if "sweep" in summary:
        sws = summary["sweep"]
        sw = [next(r for r in summary["cases"] if r["rpm"] == n and r["eta"] == ETA
                   and r["casing_model"] == 1) for n in sws["rpm"]]
        print(f"## Fig. 4 sweep, {sws['rpm'][0]:.0f}-{sws['rpm'][-1]:.0f} rev/min in "
              f"{summary['sweep_step']:.0f} rev/min steps (eta = {ETA})\n")
        print("| rev/min | contact (%) | RMS F_N (N) | whirl (um) | rel. casing (um) | max over run (um) | "
              "backward (%) | f1 (um) | f2 (um) | status |")
        print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        for c in sw:
            if c.get("failed") or "error" in c:
                print(f"| {c['rpm']:.0f} | | | | | | | | | refused: {c.get('message', c.get('error'))[:80]} |")
                continue
            print(f"| {c['rpm']:.0f} | {100 * c['contact']:.1f} | {c['fn_rms']:.2f} | "
                  f"{c['whirl_peak'] * UM:.1f} | {c['rel_whirl_peak'] * UM:.1f} | "
                  f"{c['rel_whirl_max_run'] * UM:.1f} | {100 * c['backward_fraction']:.0f} | "
                  f"{c['ux_f1'] * UM:.1f} | {c['ux_f2'] * UM:.1f} | "
                  f"{'runaway' if c['runaway'] else 'bounded'} |")
        mx = sws["max_rel_whirl"]
        print(f"\nrubs at {sws['rubbing']} of {len(sw)} speeds; refused steps (fmi2Discard): "
              f"{sws['refused'] or 'none'}; runaway: {sws['runaway'] or 'none'}; max relative whirl "
              f"over any run {fmt(mx and mx * UM)} um at {fmt(sws['max_rel_whirl_rpm'], '.0f')} "
              f"rev/min: bounded everywhere {verdict(sws['met'])}")
        print("; ".join(f"rubs at {b['rubbing']} of the {b['speeds']} speeds in {b['from']:.0f}-"
                        f"{b['to']:.0f} rev/min" for b in sws["bands"]) + "\n")

    print("## Fig. 8 speed ratios at 3000 rev/min\n")
    print("| eta | contact (%) | RMS F_N (N) | whirl peak (um) | whirl RMS (um) | status |")
    print("|---:|---:|---:|---:|---:|---|")
    for eta in RATIOS:
        c = summary["ratio_cases"][f"{eta:+.1f}"]
        if c.get("failed") or "error" in c:
            print(f"| {eta:+.1f} | | | | | {case_row(c)[:80]} |")
            continue
        print(f"| {eta:+.1f} | {100 * c['contact']:.1f} | {c['fn_rms']:.2f} | {c['whirl_peak'] * UM:.1f} | "
              f"{c['whirl_rms'] * UM:.1f} | {'runaway' if c['runaway'] else 'bounded'} |")
    nr = summary["ratios"]["rubbing"]
    print(f"\nrubs at {nr} of 10 ratios (target >= 8): {verdict(nr >= 8)}\n")

    print("## Conclusion 3: counter- against co-rotation at 3000 rev/min\n")
    print("| abs(eta) | counter whirl (um) | co whirl (um) | counter/co | counter contact (%) | "
          "co contact (%) | counter RMS F_N (N) | co RMS F_N (N) | counter below co |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for x in summary["conclusion3"]["per_eta"]:
        if x["holds"] is None:
            print(f"| {x['abs_eta']} | failed | | | | | | | |")
            continue
        print(f"| {x['abs_eta']} | {x['counter_whirl'] * UM:.1f} | {x['co_whirl'] * UM:.1f} | "
              f"{x['ratio']:.2f} | {100 * x['counter_contact']:.1f} | {100 * x['co_contact']:.1f} | "
              f"{x['counter_fn_rms']:.2f} | {x['co_fn_rms']:.2f} | {'yes' if x['holds'] else 'no'} |")
    print(f"\ncounter-rotation below co-rotation at {summary['conclusion3']['holds']} of 5 |eta|\n")

    print("## Fig. 6 / conclusion 2: rim twist against whirl at 2300 rev/min\n")
    tw = summary["twist_2300"]
    if "ratio" in tw:
        print(f"rim twist R_d (theta - mean) peak {tw['rim_twist_peak'] * UM:.1f} um (R_d = {rd} m, "
              f"mean twist {c2300['twist_mean']:.3e} rad; lines {common.lines_text(tw['disc1_lines'])}) "
              f"against whirl radius {tw['whirl_peak'] * UM:.1f} um: ratio {tw['ratio']:.2f}: twist "
              f"exceeds whirl {verdict(tw['met'])}")
        print(f"HP compressor disc (disc 3) twist: peak |theta - mean| {tw['disc3_twist_vib_peak']:.3e} rad "
              f"(mean {tw['disc3_twist_mean']:.3e} rad); lines {common.lines_text(tw['disc3_lines'])}: "
              f"nonzero {verdict(tw['disc3_twist_vib_peak'] > 0)}\n")
    else:
        print(f"2300 rev/min case failed: {case_row(c2300)}\n")

    print("## Fig. 7: point-mass casing against beam casing at 2300 rev/min\n")
    print("| casing | contact (%) | RMS F_N (N) | disc 1 whirl peak (um) | casing peak (um) | "
          "f1 (um) | f2 (um) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, c in (("beam", c2300), ("point mass", cpm)):
        if c.get("failed") or "error" in c:
            print(f"| {name} | {case_row(c)[:80]} | | | | | |")
            continue
        print(f"| {name} | {100 * c['contact']:.1f} | {c['fn_rms']:.2f} | {c['whirl_peak'] * UM:.1f} | "
              f"{c['casing_peak'] * UM:.2f} | {c['ux_f1'] * UM:.1f} | {c['ux_f2'] * UM:.1f} |")
    if "point_mass_2300" in summary:
        pm = summary["point_mass_2300"]
        print(f"\npoint-mass amplitude {'smaller' if pm['smaller'] else 'NOT smaller'} than with the "
              f"beam casing ({pm['point_mass_whirl'] * UM:.1f} against {pm['beam_whirl'] * UM:.1f} um)\n")


def print_campbell_3000(c3k):
    print("Campbell at 3000 rev/min: lateral natural frequencies (Hz) and the spool lines "
          "(f1 = 50 Hz excites forward modes; f2 = |eta| x 50 Hz excites backward modes in "
          "counter-rotation, forward in co-rotation)\n")
    print("| eta | f2 (Hz) | backward modes (Hz) | forward modes (Hz) | mode nearest f2 (Hz) | "
          "detuning (%) | 2nd backward (Hz) | 2nd backward in 75-95 Hz |")
    print("|---:|---:|---|---|---:|---:|---:|---|")
    for x in c3k:
        sb = x["second_backward_hz"]
        print(f"| {x['eta']:+.1f} | {x['f2_hz']:.0f} | {', '.join(f'{v:.1f}' for v in x['backward_hz'])} | "
              f"{', '.join(f'{v:.1f}' for v in x['forward_hz'])} | {x['f2_nearest_hz']:.1f} "
              f"({x['f2_whirl']}) | {x['f2_detuning_pct']:+.1f} | {fmt(sb, '.1f')} | "
              f"{'yes' if sb is not None and 75 <= sb <= 95 else 'no'} |")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("geometry", nargs="?", default=None,
                    help="geometry file or data/ name (default: the FMU's default geometry)")
    ap.add_argument("--json", default=None,
                    help="summary file (default out/geometry-targets/<geometry stem>.json)")
    ap.add_argument("--fmu", default=common.FMU)
    ap.add_argument("--bin", default=common.BIN)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--stop", type=float, default=2.0, help="simulated time per case, s")
    ap.add_argument("--keep", type=float, default=0.5, help="kept (judged) window, s")
    ap.add_argument("--sweep-step", type=float, default=100.0)
    ap.add_argument("--no-fmu", action="store_true", help="modal and Campbell targets only")
    ap.add_argument("--campbell-step", type=float, default=20,
                    help="rev/min step of the Campbell diagram the crossings are found on")
    ap.add_argument("--no-sweep", action="store_true", help="skip the 800-5800 rev/min sweep")
    a = ap.parse_args()
    g = common.Geometry(a.geometry)
    summary = evaluate(g, fmu=a.fmu, bin_path=a.bin, workers=a.workers, stop=a.stop, keep=a.keep,
                       sweep_step=a.sweep_step, sweep=not a.no_sweep, run_fmu=not a.no_fmu,
                       campbell_step=a.campbell_step)
    report(summary)
    stem = os.path.splitext(os.path.basename(g.path))[0]
    jpath = a.json or os.path.join(common.ROOT, "out", "geometry-targets", f"{stem}.json")
    os.makedirs(os.path.dirname(os.path.abspath(jpath)), exist_ok=True)
    with open(jpath, "w") as fh:
        json.dump(summary, fh, indent=1, default=float)
    print(f"wrote {jpath}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
