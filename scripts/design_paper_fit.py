#!/usr/bin/env python3
"""Build the paper-fit default geometry, data/default-geometry.json, from its design parameters.

    .venv/bin/python scripts/design_paper_fit.py                  # writes data/default-geometry.json
    .venv/bin/python scripts/design_paper_fit.py --variant NAME   # a variant, to out/design/NAME.json
    .venv/bin/python scripts/design_paper_fit.py --all-variants   # every variant, with its numbers
    .venv/bin/python scripts/design_paper_fit.py --list           # the variants and what they change

The design (DESIGN below) is a small set of parameters: the shaft and casing sections (outer
diameter and wall), and for each disc its envelope (outer radius R_o, width w, material), its mass
and its polar gyration ratio g = r_g / R_o. The disc inertias follow from them:

    Ip = m (g R_o)^2,    Id = Ip / 2 + m w^2 / 12

(the second is exact for an axisymmetric body whose mass is spread uniformly over its width; Id =
Ip / 2 only for a zero-width plate). Every disc is checked against the bounds the loader enforces
(Ip <= 2 Id, Ip <= m R_o^2, m <= rho pi R_o^2 w) and against the plausibility limits of this design
(g <= 0.8 for a bladed disc, R_o inside the casing bore).

The rotor bearing stiffnesses b2, b3 and b4 are then fitted (b1, which carries the rub disc's
damper, is held; a variant fits it too) to Table 1 of Ma et al. 2018 by scipy's least squares on
`dual-rotor modal` (the undamped frequencies of the two lateral pairs, as Table 1 is compared),
together with point B at 2300 rev/min (the 1st forward lateral mode at that speed, eta = -1.7,
on the LP line f1, from the damped `dual-rotor modal` as in the Campbell diagram), and a weak
pull towards the starting stiffnesses (three bearings are more than the targets need). These are calibration targets: the design is fitted to them.

After the fit the script prints the fast targets (Table 1, points A and B, the crossings of the
second lateral pair, from `dual-rotor modal` at single speeds); the FMU-based rub targets are
evaluated by scripts/geometry_targets.py.

Needs target/release/dual-rotor (cargo build --release --bin dual-rotor) and scipy.
"""
import argparse
import copy
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.optimize import brentq, least_squares

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BIN = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "release",
                   "dual-rotor")
OUT = os.path.join(ROOT, "data", "default-geometry.json")

TABLE1 = (24.277, 35.002, 35.002, 74.714, 94.122, 94.122)
ETA = -1.7
POINT_B = 2300.0  # rev/min

# Materials: E, nu, rho. Steel as in the shipped geometries; titanium (Ti-6Al-4V) and a nickel
# alloy (Inconel 718) for the discs' envelopes (their densities enter the mass bound only).
MATERIALS = {
    "steel": {"E_Pa": 206e9, "nu": 0.3, "rho_kg_per_m3": 7850.0},
    "titanium": {"E_Pa": 114e9, "nu": 0.34, "rho_kg_per_m3": 4430.0},
    "nickel_alloy": {"E_Pa": 200e9, "nu": 0.29, "rho_kg_per_m3": 8200.0},
}

# Casing bore radius: the rub circle R_d + c + e of disc 1 (Table 2: R_d = 0.2331 m, c = 1e-4 m,
# e = 8e-5 m), so the casing encloses the rub disc at any offset direction.
R_DISC = 0.2331
CLEARANCE = 1e-4
OFFSET = 8e-5
BORE_RADIUS = R_DISC + CLEARANCE + OFFSET

# Rotor damping and casing mounts (kept from the first paper-fit design): b1 next to the rub disc
# 6000 N s/m, the other rotor bearings 100 N s/m; the casing mounts per kg of casing tube (so the
# mount frequency does not depend on the casing wall), Rayleigh damping 0.02 at 35 and 300 Hz.
MOUNT_K_PER_KG = 230973467.59975943 / 41.688198123817635  # each of b5, b6, N/m per kg
MOUNT_C_PER_KG = 1910.074576271144 / 41.688198123817635
POINT_MASS_K_PER_KG = 227724995.63598195 / 41.688198123817635
POINT_MASS_C_PER_KG = 3820.149152542288 / 41.688198123817635
B1_DAMPING = 6000.0
ROTOR_BEARING_DAMPING = 100.0
ZETA, F_A, F_B = 0.02, 35.0, 300.0

# ------------------------------------------------------------------------------------- design

# The LP shaft of the first paper-fit design: front, mid and rear sections (count, length m,
# outer diameter m, wall m), od/wall 21 each.
FIRST_LP = [(3, 0.08, 0.050256882174395306, 0.002352297934310723),
            (7, 0.08, 0.021265680339255213, 0.000995350562339629),
            (3, 0.08, 0.03143540676890677, 0.0014713495785530161)]

DESIGN = {
    "name": "default",
    "what": "the shipped default: disc 1 at g = 0.8 of the rub radius, discs 3 and 4 with the first design's inertias at the rim radius, b1 held, b2-b4 fitted",
    # Sections: (count, length m, outer diameter m, wall m).
    "lp": FIRST_LP,
    "hp": [(6, 0.08, 0.0478143377703308, 0.001)],
    "casing_wall": 0.003,
    # Discs: mass (kg), outer radius R_o (m), width w (m), gyration ratio g = r_g / R_o, material.
    "discs": [
        {"name": "disc1 LP compressor", "structure": "lp", "node": 1, "material": "titanium",
         "mass_kg": 1.022, "R_o": R_DISC, "w": 0.09, "g": 0.8},
        {"name": "disc2 LP turbine", "structure": "lp", "node": 14, "material": "nickel_alloy",
         "mass_kg": 1.580, "R_o": 0.05, "w": 0.29, "g": 0.462},
        {"name": "disc3 HP compressor", "structure": "hp", "node": 1, "material": "titanium",
         "mass_kg": 1.504, "R_o": R_DISC, "w": 0.03, "g": 0.858},
        {"name": "disc4 HP turbine", "structure": "hp", "node": 7, "material": "nickel_alloy",
         "mass_kg": 2.86, "R_o": R_DISC, "w": 0.03, "g": 0.956},
    ],
    # Starting rotor bearing stiffnesses (N/m) for the fit.
    "bearings": {"b1": 4.588e6, "b2": 1.015e6, "b3": 6.93e6, "b4": 3.061e6},
    # b1 carries the rub disc's damper (6000 N s/m): held at the first design's stiffness, where
    # the damper bounds the full annular rub; b2-b4 are fitted.
    "fixed_bearings": ("b1",),
    "fit": True,
    # The trade-offs, with the numbers of `scripts/design_paper_fit.py --variant NAME` (modal
    # targets) and `scripts/geometry_targets.py out/design/NAME.json` (FMU targets).
    "tradeoffs": [
        "Plausibility kept short of the target: discs 3 and 4 keep the polar inertias of the "
        "first paper-fit design (Ip 0.0602 and 0.142 kg m2), so at the largest radius the casing "
        "allows (the rim radius 0.2331 m) their gyration ratios are 0.86 and 0.96, above the "
        "0.8 of a bladed disc (a thin ring has 1.0; both pass the loader's bounds). At g = 0.8 "
        "(variant hp-discs-0.8: disc 3 1.733 kg with the same Ip, disc 4 2.86 kg with Ip "
        "0.0995 kg m2) the weaker counter-rotating gyroscopics of disc 4 move point B to "
        "2409 rev/min (target 2300 +- 100) even with b3 fitted to 2.2e8 N/m; keeping disc 4's "
        "Ip at g = 0.8 takes 4.08 kg (variant heavy-disc4), whose first lateral pair cannot "
        "reach Table 1 with any bearing stiffness.",
        "b1 is held at 4.59e6 N/m: it carries the rub disc's damper, which bounds the full "
        "annular rub at 3000-3300 rev/min. Fitted with the others (variant free-b1) it stiffens "
        "to 1.34e7 N/m; Table 1 and point B hold (0.101 %, 2310 rev/min), but the FMU refuses "
        "steps (runaway) at 3000-3300, 3700, 5700 and 5800 rev/min and only 4 of the 10 Fig. 8 "
        "ratios rub.",
        "Disc 2 (LP turbine) is a slender drum (R_o 0.05 m, 0.29 m wide, Ip = 0.073 Id), kept "
        "from the first design, where a disc-like LP turbine moved point B out of its window. "
        "On this design the variant disc2-quarter (R_o 0.06 m, g 0.71, Ip = 0.25 Id) meets the "
        "modal targets too (Table 1 0.101 %, point B 2336 rev/min); its rub targets are not "
        "measured.",
        "Walls: the LP sections have od/t 21 (1.0-2.35 mm), realistic for hollow shafts (od/t "
        "about 10-30); the HP tube od/t 48 (1.0 mm at 47.8 mm) is thinner than usual and kept "
        "from the first design (variant hp-wall-1.5: 1.5 mm at the same torsion constant); "
        "the casing 3.0 mm at 466.56 mm bore (od/t 158) is in the range of engine casings "
        "(od/t about 100-300).",
    ],
}

VARIANTS = {}


def variant(name, what, **changes):
    """A design variant: DESIGN with `changes` (disc changes as discN={key: value})."""
    d = copy.deepcopy(DESIGN)
    d["name"], d["what"] = name, what
    for k, v in changes.items():
        if k.startswith("disc") and k[4:].isdigit():
            d["discs"][int(k[4:]) - 1].update(v)
        else:
            d[k] = v
    VARIANTS[name] = d
    return d


def scaled_section(spec, i, s):
    """Section i of `spec` with outer diameter and wall scaled by s (the same od/wall; bending
    and torsion constants scale by s^4)."""
    spec = list(spec)
    n, L, od, t = spec[i]
    spec[i] = (n, L, od * s, t * s)
    return spec


def same_j_tube(od, t, t_new):
    """Outer diameter of the tube of wall t_new with the torsion constant of (od, t)."""
    j = od ** 4 - (od - 2 * t) ** 4
    return brentq(lambda d: d ** 4 - (d - 2 * t_new) ** 4 - j, 2 * t_new + 1e-6, od)


# The variants tried and not shipped (docs/paper-fit-geometry-results.md gives their numbers).
PLAUSIBLE_DISC3 = {"mass_kg": 1.733, "g": 0.8}  # the default's Ip 0.0602 kg m2 at g = 0.8
PLAUSIBLE_DISC4 = {"mass_kg": 2.86, "g": 0.8}  # the default's mass at g = 0.8: Ip 0.0995 kg m2
variant("free-b1", "b1 fitted too (all four rotor bearings)", fixed_bearings=())
variant("hp-discs-0.8", "discs 3 and 4 at g = 0.8 (disc 3 1.733 kg keeping its Ip, disc 4 "
        "2.86 kg with Ip 0.0995 kg m2)", disc3=PLAUSIBLE_DISC3, disc4=PLAUSIBLE_DISC4)
variant("hp-discs-0.8-free-b1", "discs 3 and 4 at g = 0.8 as hp-discs-0.8, b1 fitted too",
        disc3=PLAUSIBLE_DISC3, disc4=PLAUSIBLE_DISC4, fixed_bearings=())
variant("heavy-disc4", "discs 3 and 4 at g = 0.8, disc 4 keeping the default's Ip 0.142 kg m2 "
        "(4.08 kg)", disc3=PLAUSIBLE_DISC3, disc4={"mass_kg": 4.08, "g": 0.8})
variant("hp-wall-1.5", "HP tube wall 1.5 mm at the same torsion constant (od 42.4 mm)",
        hp=[(6, 0.08, same_j_tube(0.0478143377703308, 0.001, 0.0015), 0.0015)])
variant("disc2-quarter", "disc 2 Ip = 0.25 Id (R_o 0.06 m, g 0.71) instead of the slender drum",
        disc2={"R_o": 0.06, "g": 0.714})


# ------------------------------------------------------------------------------- geometry

def disc_entry(d):
    m, R, w, g = d["mass_kg"], d["R_o"], d["w"], d["g"]
    ip = m * (g * R) ** 2
    id_ = ip / 2 + m * w ** 2 / 12
    return {"name": d["name"], "structure": d["structure"], "node": d["node"], "mass_kg": m,
            "Id_kg_m2": id_, "Ip_kg_m2": ip, "outer_radius_m": R, "width_m": w,
            "material": d["material"], "unbalance_kg_m": 156e-6, "unbalance_phase_rad": 0.0}


def sections(spec):
    return [{"count": n, "length_m": L, "outer_diameter_m": od, "inner_diameter_m": od - 2 * t}
            for n, L, od, t in spec]


def build(design, k=None):
    """The geometry file's content for a design and rotor bearing stiffnesses k (dict b1..b4)."""
    k = k or design["bearings"]
    rho = MATERIALS["steel"]["rho_kg_per_m3"]
    bore = 2 * BORE_RADIUS
    od_c = bore + 2 * design["casing_wall"]
    casing_mass = rho * math.pi / 4 * (od_c ** 2 - bore ** 2) * 15 * 0.08
    w1, w2 = 2 * math.pi * F_A, 2 * math.pi * F_B
    used = sorted({d["material"] for d in design["discs"]} | {"steel"})

    def bearing(name, a, b, kk, c):
        return {"name": name, "a": a, "b": b, "kxx_N_per_m": kk, "kyy_N_per_m": kk,
                "cxx_N_s_per_m": c, "cyy_N_s_per_m": c}

    lp = lambda n: {"structure": "lp", "node": n}  # noqa: E731
    hp = lambda n: {"structure": "hp", "node": n}  # noqa: E731
    cs = lambda n: {"structure": "casing", "node": n}  # noqa: E731
    ground = {"structure": "ground"}
    mk, mc = MOUNT_K_PER_KG * casing_mass, MOUNT_C_PER_KG * casing_mass
    return {
        "title": "",
        "notes": [],
        "materials": {m: MATERIALS[m] for m in used},
        "lp": {"material": "steel", "z_start_m": 0.0, "drive_node": 14,
               "elements": sections(design["lp"])},
        "hp": {"material": "steel", "z_start_m": 0.48, "drive_node": 7,
               "elements": sections(design["hp"])},
        "casing": {"material": "steel", "z_start_m": -0.08,
                   "elements": [{"count": 15, "length_m": 0.08, "outer_diameter_m": od_c,
                                 "inner_diameter_m": bore}],
                   "point_mass": {"mass_kg": casing_mass,
                                  "kxx_N_per_m": POINT_MASS_K_PER_KG * casing_mass,
                                  "kyy_N_per_m": POINT_MASS_K_PER_KG * casing_mass,
                                  "cxx_N_s_per_m": POINT_MASS_C_PER_KG * casing_mass,
                                  "cyy_N_s_per_m": POINT_MASS_C_PER_KG * casing_mass}},
        "discs": [disc_entry(d) for d in design["discs"]],
        "bearings": [bearing("b1", lp(2), cs(3), k["b1"], B1_DAMPING),
                     bearing("b2", hp(1), cs(8), k["b2"], ROTOR_BEARING_DAMPING),
                     bearing("b3", hp(7), lp(13), k["b3"], ROTOR_BEARING_DAMPING),
                     bearing("b4", lp(14), cs(15), k["b4"], ROTOR_BEARING_DAMPING),
                     bearing("b5", cs(1), ground, mk, mc),
                     bearing("b6", cs(16), ground, mk, mc)],
        "damping": {"rayleigh_alpha_per_s": 2 * ZETA * w1 * w2 / (w1 + w2),
                    "rayleigh_beta_s": 2 * ZETA / (w1 + w2)},
        "torsion": "drive_clamped",
        "rub": {"disc": 1, "casing_node": 2, "disc_radius_m": R_DISC, "clearance_m": CLEARANCE,
                "stiffness_N_per_m": 8e6, "friction_coefficient": 0.3,
                "casing_offset_x_m": OFFSET, "casing_offset_y_m": 0.0,
                "friction_regularisation_m_per_s": 0.01},
    }


ENVELOPE_KEYS = ("outer_radius_m", "width_m", "material")


def strip_envelope(g):
    """The geometry without the discs' envelope keys, for a loader that does not know them."""
    g = copy.deepcopy(g)
    for d in g["discs"]:
        for key in ENVELOPE_KEYS:
            d.pop(key, None)
    g["materials"] = {"steel": g["materials"]["steel"]}
    return g


def undamped(g):
    g = copy.deepcopy(g)
    g["damping"] = {"rayleigh_alpha_per_s": 0.0, "rayleigh_beta_s": 0.0}
    for b in g["bearings"]:
        b["cxx_N_s_per_m"] = b["cyy_N_s_per_m"] = 0.0
    return g


# ------------------------------------------------------------------------------ bounds

def disc_checks(g):
    """Each disc's bounds (the loader's) and plausibility limits (this design's), with values."""
    out = []
    for d in g["discs"]:
        m, Id, Ip, R, w = d["mass_kg"], d["Id_kg_m2"], d["Ip_kg_m2"], d["outer_radius_m"], d["width_m"]
        rho = MATERIALS[d["material"]]["rho_kg_per_m3"]
        cap = rho * math.pi * R ** 2 * w
        rg = math.sqrt(Ip / m)
        out.append({
            "name": d["name"], "m": m, "Id": Id, "Ip": Ip, "R_o": R, "w": w,
            "material": d["material"], "r_g": rg, "g": rg / R, "Ip_over_2Id": Ip / (2 * Id),
            "Ip_over_mR2": Ip / (m * R ** 2), "fill": m / cap, "mass_cap": cap,
            "bounds_ok": Ip <= 2 * Id * (1 + 1e-12) and Ip <= m * R ** 2 and m <= cap,
            "plausible": rg / R <= 0.8 + 1e-9 and R <= BORE_RADIUS,
        })
    return out


# ------------------------------------------------------------------------------ evaluation

class Model:
    """`dual-rotor modal` on a geometry dict (through a temporary file)."""

    def __init__(self, bin_path=BIN, envelope=True):
        self.bin, self.envelope = bin_path, envelope

    def modal(self, g, rpm=None, eta=ETA, modes=14):
        g = g if self.envelope else strip_envelope(g)
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as fh:
            json.dump(g, fh)
        args = [self.bin, "modal", "--geometry", fh.name, "--modes", str(modes)]
        if rpm is not None:
            args += ["--lp-rpm", str(rpm), "--eta", str(eta)]
        try:
            out = subprocess.run(args, check=True, capture_output=True, text=True, timeout=60).stdout
        finally:
            os.unlink(fh.name)
        rows = []
        for line in out.strip().splitlines()[1:]:
            mode, f, typ, st, whirl = line.split(",")
            rows.append({"mode": int(mode), "hz": float(f), "type": typ, "structure": st,
                         "whirl": whirl})
        return rows

    def lateral(self, g, rpm, whirl, k, eta=ETA):
        fs = sorted(r["hz"] for r in self.modal(g, rpm, eta) if r["type"] == "lateral"
                    and r["whirl"] == whirl)
        return fs[k - 1]

    def crossing(self, g, whirl, k, factor, lo, hi, step=250.0, eta=ETA):
        """First speed in [lo, hi] (rev/min) where the k-th lateral mode of `whirl` crosses the
        line factor x n / 60 from above, or None."""
        h = lambda n: self.lateral(g, n, whirl, k, eta) - factor * n / 60.0  # noqa: E731
        a, ha = lo, h(lo)
        n = lo
        while n < hi:
            b = min(n + step, hi)
            hb = h(b)
            if ha > 0 >= hb:
                return brentq(h, a, b, xtol=0.02)
            a, ha, n = b, hb, b
        return None


def fast_targets(model, g):
    """Table 1 (undamped), points A and B, the crossings of the second lateral pair."""
    rows = model.modal(undamped(g), modes=8)
    t1 = [{"hz": r["hz"], "type": r["type"], "error_pct": 100 * (r["hz"] - ref) / ref}
          for r, ref in zip(rows, TABLE1)]
    types = tuple(r["type"] for r in rows[:6]) == ("torsional", "lateral", "lateral", "torsional",
                                                   "lateral", "lateral")
    return {
        "table1": t1, "table1_max_pct": max(abs(x["error_pct"]) for x in t1), "types": types,
        "seventh_hz": rows[6]["hz"],
        "point_B": model.crossing(g, "forward", 1, 1.0, 1500, 3500),
        "point_A": model.crossing(g, "backward", 1, abs(ETA), 300, 2500),
        "f1_x_2nd_forward": model.crossing(g, "forward", 2, 1.0, 2500, 6000),
        "f2_x_2nd_backward": model.crossing(g, "backward", 2, abs(ETA), 1500, 6000),
    }


def fit(model, design, verbose=True):
    """Rotor bearing stiffnesses fitted to Table 1 and point B (least squares in log k)."""
    fixed = design.get("fixed_bearings", ())
    names = tuple(n for n in ("b1", "b2", "b3", "b4") if n not in fixed)
    k0 = np.array([design["bearings"][n] for n in names])

    x0 = np.log(k0)  # fitted in log k (absolute, so that scipy's relative difference step acts)

    def geom(x):
        return build(design, {**design["bearings"], **dict(zip(names, np.exp(x)))})

    def residuals(x):
        g = geom(x)
        rows = model.modal(undamped(g), modes=8)
        r = [100 * (rows[i]["hz"] - TABLE1[i]) / TABLE1[i] / 0.05 for i in (1, 4)]
        # point B at 2300 rev/min: the 1st forward mode at that speed on the line f1
        r.append((model.lateral(g, POINT_B, "forward", 1) - POINT_B / 60.0) / design.get("point_B_hz_weight", 0.5))
        r.extend(0.3 * (x - x0))  # the pull towards the starting stiffnesses
        return np.array(r)

    sol = least_squares(residuals, x0, diff_step=3e-4, xtol=1e-4, max_nfev=60)
    if verbose:
        print(f"fit: {sol.message}")
    k = {**design["bearings"], **dict(zip(names, np.exp(sol.x)))}
    if verbose:
        print(f"fit: {sol.nfev} evaluations, cost {sol.cost:.3g}; "
              + ", ".join(f"{n} {v:.4g} N/m (x{v / design['bearings'][n]:.3f})" for n, v in k.items()))
    return k


# ------------------------------------------------------------------------------ report

def report(design, g, ft, checks):
    print(f"## {design['name']}: {design['what']}\n")
    print("| disc | material | m (kg) | R_o (m) | w (m) | Ip (kg m2) | Id (kg m2) | r_g/R_o | "
          "Ip/(2 Id) | Ip/(m R_o^2) | m/(rho pi R_o^2 w) | bounds | plausible |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|")
    for c in checks:
        print(f"| {c['name']} | {c['material']} | {c['m']:.3f} | {c['R_o']:.4f} | {c['w']:.3f} | "
              f"{c['Ip']:.5f} | {c['Id']:.5f} | {c['g']:.3f} | {c['Ip_over_2Id']:.3f} | "
              f"{c['Ip_over_mR2']:.3f} | {c['fill']:.4f} | {'pass' if c['bounds_ok'] else 'FAIL'} | "
              f"{'yes' if c['plausible'] else 'NO'} |")
    print("\n| section | od (mm) | wall (mm) | od/wall |")
    print("|---|---:|---:|---:|")
    for st in ("lp", "hp", "casing"):
        for i, e in enumerate(g[st]["elements"]):
            od, t = e["outer_diameter_m"], (e["outer_diameter_m"] - e["inner_diameter_m"]) / 2
            print(f"| {st} {i + 1} | {od * 1e3:.2f} | {t * 1e3:.2f} | {od / t:.0f} |")
    print("\n| bearing | k (N/m) |")
    print("|---|---:|")
    for b in g["bearings"]:
        print(f"| {b['name']} | {b['kxx_N_per_m']:.4g} |")
    t1 = ", ".join(f"{x['hz']:.3f} ({x['error_pct']:+.3f} %)" for x in ft["table1"])
    f = lambda v: "none" if v is None else f"{v:.0f}"  # noqa: E731
    print(f"\nTable 1 undamped: {t1}; max {ft['table1_max_pct']:.3f} % (target 0.3 %), types "
          f"{'match' if ft['types'] else 'DIFFER'}, 7th mode {ft['seventh_hz']:.2f} Hz")
    print(f"point B (f1 x 1st forward) {f(ft['point_B'])} rev/min (2300 +- 100); point A "
          f"(f2 x 1st backward) {f(ft['point_A'])} (below 1700); second lateral pair: f1 x 2nd "
          f"forward {f(ft['f1_x_2nd_forward'])}, f2 x 2nd backward {f(ft['f2_x_2nd_backward'])} "
          f"rev/min (one in 3500-5800)\n")


def verdicts(ft, checks):
    second = [v for v in (ft["f1_x_2nd_forward"], ft["f2_x_2nd_backward"]) if v is not None]
    return {"bounds": all(c["bounds_ok"] for c in checks),
            "plausible": all(c["plausible"] for c in checks),
            "table1": ft["table1_max_pct"] <= 0.3 and ft["types"],
            "point_B": ft["point_B"] is not None and abs(ft["point_B"] - 2300) <= 100,
            "point_A": ft["point_A"] is not None and ft["point_A"] < 1700,
            "second_pair_3500_5800": any(3500 <= v <= 5800 for v in second)}


def run(design, model, fit_bearings=True):
    k = fit(model, design) if (fit_bearings and design.get("fit", True)) else design["bearings"]
    g = build(design, k)
    ft = fast_targets(model, g)
    checks = disc_checks(g)
    report(design, g, ft, checks)
    return g, ft, checks


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("--variant", help="build a variant instead of the default (see --list)")
    ap.add_argument("--all-variants", action="store_true", help="build and report every variant")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--no-fit", action="store_true", help="use the starting bearing stiffnesses")
    ap.add_argument("--no-envelope", action="store_true",
                    help="run dual-rotor on files without the discs' envelope keys")
    ap.add_argument("--out", help="where to write the geometry (default: data/default-geometry.json "
                                  "for the default, out/design/NAME.json for a variant)")
    ap.add_argument("--bin", default=BIN)
    ap.add_argument("--targets", help="scripts/geometry_targets.py's JSON summary of the default, "
                                      "for the file's notes (out/geometry-targets/default-geometry.json)")
    ap.add_argument("--notes-only", action="store_true",
                    help="keep data/default-geometry.json's values, rewrite its title and notes")
    a = ap.parse_args()
    if a.list:
        for n, d in VARIANTS.items():
            print(f"{n}: {d['what']}")
        return 0
    model = Model(a.bin, envelope=not a.no_envelope)
    if a.notes_only:  # rewrite the default's title and notes from the file as it is
        with open(OUT) as fh:
            g = json.load(fh)
        ft, checks = fast_targets(model, g), disc_checks(g)
        report(DESIGN, g, ft, checks)
        targets = None
        if a.targets:
            with open(a.targets) as fh:
                targets = json.load(fh)
        g["title"], g["notes"] = titles(DESIGN, g, ft, checks, targets)
        with open(OUT, "w") as fh:
            json.dump(g, fh, indent=1)
            fh.write("\n")
        print(f"rewrote the title and notes of {os.path.relpath(OUT, ROOT)}")
        return 0
    todo = (list(VARIANTS.values()) if a.all_variants
            else [VARIANTS[a.variant]] if a.variant else [DESIGN])
    for design in todo:
        g, ft, checks = run(design, model, fit_bearings=not a.no_fit)
        v = verdicts(ft, checks)
        print("verdicts: " + ", ".join(f"{k} {'met' if ok else 'MISSED'}" for k, ok in v.items()) + "\n")
        path = a.out if (a.out and len(todo) == 1) else (
            OUT if design is DESIGN else os.path.join(ROOT, "out", "design", f"{design['name']}.json"))
        targets = None
        if a.targets and design is DESIGN:
            with open(a.targets) as fh:
                targets = json.load(fh)
        g["title"], g["notes"] = titles(design, g, ft, checks, targets)
        if a.no_envelope:
            g = strip_envelope(g)
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w") as fh:
            json.dump(g, fh, indent=1)
            fh.write("\n")
        print(f"wrote {os.path.relpath(path, ROOT)}\n")
    return 0


def titles(design, g, ft, checks, targets=None):
    """The file's title and notes: the design and its trade-offs, every number from this script
    (and, with `targets`, from scripts/geometry_targets.py's JSON summary of the same file)."""
    if design is not DESIGN:
        return (f"Paper-fit design variant '{design['name']}' ({design['what']}), built by "
                "scripts/design_paper_fit.py --variant; not shipped", [])
    f = lambda v: "none" if v is None else f"{v:.0f}"  # noqa: E731
    t1 = ft["table1"]
    discs = "; ".join(
        f"{c['name']}: {c['material'].replace('_', ' ')}, m {c['m']:.3f} kg, R_o {c['R_o']:.4f} m, "
        f"w {c['w']:.3f} m, Ip {c['Ip']:.5f}, Id {c['Id']:.5f} kg m2 (r_g/R_o {c['g']:.2f}, "
        f"Ip/(2 Id) {c['Ip_over_2Id']:.3f}, m/(rho pi R_o^2 w) {c['fill']:.3f})" for c in checks)
    secs = []
    for st in ("lp", "hp", "casing"):
        for e in g[st]["elements"]:
            od, t = e["outer_diameter_m"], (e["outer_diameter_m"] - e["inner_diameter_m"]) / 2
            secs.append(f"{st} od {od * 1e3:.1f} mm / {t * 1e3:.2f} mm (od/t {od / t:.0f})")
    k = {b["name"]: b["kxx_N_per_m"] for b in g["bearings"]}
    notes = [
        "Built by scripts/design_paper_fit.py (rerun it to rebuild this file): the discs from "
        "their envelopes and gyration ratios, the rotor bearings b2-b4 fitted to Table 1 and "
        "point B by least squares on `dual-rotor modal` (b1 held). The paper's numbers are calibration "
        "targets: the design is fitted to them. docs/paper-fit-geometry-results.md gives every "
        "target, the trade-offs and the variants tried (scripts/design_paper_fit.py --list).",
        "Designed, not published: the paper gives no geometry, material, disc or bearing values. "
        "Steel shafts and casing; LP 13 elements (14 nodes), HP 6 (7 nodes), casing 15 (16 "
        "nodes); node, disc and bearing numbering as in engine-scale-geometry.json (disc1 LP "
        "compressor = rub disc, overhung in front of b1; disc2 LP turbine; disc3 HP compressor; "
        "disc4 HP turbine; b1, b4 LP-casing, b2 HP-casing, b3 inter-shaft, b5, b6 "
        "casing-ground). Torsion drive-clamped at the turbine discs (LP node 14, HP node 7).",
        "Discs, each inside an envelope (outer radius R_o, width w, material) with Ip = m "
        "(g R_o)^2 and Id = Ip/2 + m w^2/12 (mass spread uniformly over the width), g = r_g/R_o "
        "<= 0.8 (a bladed disc), R_o inside the casing bore: " + discs + ". The rub disc's "
        "outer radius is the rub radius R_d = 0.2331 m (Table 2).",
        "Sections: " + "; ".join(secs) + ". The casing bore (466.56 mm) is the rub circle "
        "R_d + c + e of disc 1, so the casing encloses the rub disc at any offset direction; "
        "the casing mounts (b5, b6) and the point-mass variant scale with the casing mass.",
        f"Bearings: b1 {k['b1']:.3g} (held), fitted b2 {k['b2']:.3g}, b3 {k['b3']:.3g}, b4 "
        f"{k['b4']:.3g} N/m; casing mounts {k['b5']:.3g} N/m each. Damping: b1 (next to the rub "
        "disc) 6000 N s/m, the other rotor bearings 100 N s/m; Rayleigh damping ratio 0.02 at "
        "35 and 300 Hz.",
        "Undamped at rest (Table 1): " + ", ".join(f"{x['hz']:.3f}" for x in t1)
        + f" Hz (max error {ft['table1_max_pct']:.3f} %, target 0.3 %), 7th mode "
        f"{ft['seventh_hz']:.1f} Hz. eta = -1.7 (`dual-rotor modal` at single speeds): point B "
        f"(LP line x 1st forward) {f(ft['point_B'])} rev/min, point A (HP line x 1st backward) "
        f"{f(ft['point_A'])}, LP line x 2nd forward {f(ft['f1_x_2nd_forward'])}, HP line x 2nd "
        f"backward {f(ft['f2_x_2nd_backward'])} rev/min.",
    ]
    if targets:
        notes.append(targets_note(targets))
    notes += design.get("tradeoffs", [])
    notes.append("Disc radius 0.2331 m and the rub law defaults are the paper's Table 2 "
                 "(c = 1e-4 m, casing offset 8e-5 m, k_r = 8e6 N/m, mu = 0.3).")
    return ("Default dual-rotor-casing model: the paper-fit design (calibrated to Ma et al. 2018: "
            "Table 1, the Fig. 4 resonance speeds and where the rotor rubs in its speed-dependent "
            "study; the paper gives no geometry)", notes)


def targets_note(s):
    """One note from scripts/geometry_targets.py's JSON summary of this file."""
    c23, c30, sw, tw = s["c2300"], s["c3000"], s["sweep"], s["twist_2300"]
    bands = "; ".join(f"{b['rubbing']} of the {b['speeds']} speeds in {b['from']:.0f}-{b['to']:.0f}"
                      for b in sw["bands"])
    return (f"FMU targets (scripts/geometry_targets.py, Table 2 parameters, eta = -1.7, 2 s runs "
            f"judged on the last 0.5 s): rub at 2300 rev/min ({100 * c23['contact']:.1f} % "
            f"contact, whirl {c23['whirl_peak'] * 1e6:.0f} um) and 3000 rev/min "
            f"({100 * c30['contact']:.0f} %, {c30['whirl_peak'] * 1e6:.0f} um); the 800-5800 "
            f"rev/min sweep bounded everywhere: {'yes' if sw['met'] else 'NO'} (rubs at "
            f"{sw['rubbing']} of {len(sw['rpm'])} speeds: {bands}); {s['ratios']['rubbing']} of "
            f"the 10 Fig. 8 ratios rub; rim twist {tw.get('ratio', float('nan')):.2f} x the whirl "
            f"at 2300 rev/min.")


if __name__ == "__main__":
    sys.exit(main())
