#!/usr/bin/env python3
"""Rebuild the engine-scale geometry's discs, casing and mounts from their design rules, then refit
its rotor bearings to Table 1 (scripts/refit_bearings.py).

    .venv/bin/python scripts/design_engine_scale.py            # prints the design
    .venv/bin/python scripts/design_engine_scale.py --write    # and stores it in data/

Rules (the file's notes give the resulting numbers):
- Discs keep their mass and polar inertia Ip. Compressor discs (disc1, disc3) are titanium,
  turbine discs (disc2, disc4) nickel alloy. Each is the uniform disc of its material with that
  mass: R_o from Ip = m R_o^2 / 2 (disc1, the rub disc, at the rub radius 0.2331 m), the width
  w = m / (rho pi R_o^2), and Id = Ip/2 + m w^2 / 12 (the uniform disc's own Id, no longer the
  thin-disc limit Ip = 2 Id).
- Casing: steel tube, WALL thick. Elements 1-6 (z -0.08 to 0.40 m, around the rub plane) have
  the rub circle R_d + c + e as their bore; elements 7-15 (0.40 to 1.12 m, around the HP discs)
  a bore of REAR_BORE, which clears the largest HP disc.
- Mounts b5, b6 (stiffness and damping) and the point-mass variant's springs and dampers scale
  with the casing mass (M_new / M_OLD), so the casing's mount frequency is kept; the point mass
  is the casing mass on both mounts in parallel.
- The rotor bearings b1-b4 are refitted so that the undamped frequencies at rest match Table 1.
"""
import argparse
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import geometry_targets as gt  # noqa: E402
import refit_bearings  # noqa: E402

PATH = os.path.join(gt.common.ROOT, "data", "engine-scale-geometry.json")
MATERIALS = {
    "steel": {"E_Pa": 206e9, "nu": 0.3, "rho_kg_per_m3": 7850.0},
    "titanium": {"E_Pa": 113.8e9, "nu": 0.342, "rho_kg_per_m3": 4430.0},  # Ti-6Al-4V
    "nickel_alloy": {"E_Pa": 200e9, "nu": 0.29, "rho_kg_per_m3": 8200.0},  # Inconel 718 class
}
DISC_MATERIAL = {1: "titanium", 2: "nickel_alloy", 3: "titanium", 4: "nickel_alloy"}
WALL = 0.004  # m
REAR_BORE = 0.31  # m, radius
FRONT_ELEMENTS = 6
# The casing before the bore was fixed: od 0.30, id 0.29 m, 15 elements of 0.08 m, steel; its
# mounts 1.19223e8 N/m and 2000 N s/m each.
M_OLD = 7850.0 * math.pi / 4 * (0.30 ** 2 - 0.29 ** 2) * 15 * 0.08
K_MOUNT_OLD = 119223091.32062669
C_MOUNT_OLD = 2000.0


def tube_mass(od, id_, length, rho=7850.0):
    return rho * math.pi / 4 * (od ** 2 - id_ ** 2) * length


def design(g):
    g = json.loads(json.dumps(g))
    g["materials"] = MATERIALS
    rub = g["rub"]
    for i, d in enumerate(g["discs"], start=1):
        mat = DISC_MATERIAL[i]
        rho = MATERIALS[mat]["rho_kg_per_m3"]
        m, ip = d["mass_kg"], d["Ip_kg_m2"]
        r = rub["disc_radius_m"] if i == rub["disc"] else math.sqrt(2 * ip / m)
        w = m / (rho * math.pi * r * r)
        d.update({"Id_kg_m2": ip / 2 + m * w * w / 12, "outer_radius_m": r, "width_m": w,
                  "material": mat})
    circle = rub["disc_radius_m"] + rub["clearance_m"] + math.hypot(rub["casing_offset_x_m"],
                                                                   rub["casing_offset_y_m"])
    el = 0.08
    front = {"count": FRONT_ELEMENTS, "length_m": el, "outer_diameter_m": 2 * (circle + WALL),
             "inner_diameter_m": 2 * circle}
    rear = {"count": 15 - FRONT_ELEMENTS, "length_m": el, "outer_diameter_m": 2 * (REAR_BORE + WALL),
            "inner_diameter_m": 2 * REAR_BORE}
    g["casing"]["elements"] = [front, rear]
    mass = sum(tube_mass(e["outer_diameter_m"], e["inner_diameter_m"], e["count"] * el)
               for e in (front, rear))
    ratio = mass / M_OLD
    k, c = K_MOUNT_OLD * ratio, C_MOUNT_OLD * ratio
    for b in g["bearings"]:
        if b["name"] in ("b5", "b6"):
            b.update({"kxx_N_per_m": k, "kyy_N_per_m": k, "cxx_N_s_per_m": c, "cyy_N_s_per_m": c})
    g["casing"]["point_mass"] = {"mass_kg": mass, "kxx_N_per_m": 2 * k, "kyy_N_per_m": 2 * k,
                                 "cxx_N_s_per_m": 2 * c, "cyy_N_s_per_m": 2 * c}
    return g, {"casing_mass_kg": mass, "old_casing_mass_kg": M_OLD, "mount_ratio": ratio,
               "rub_circle_m": circle}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(gt.common.ROOT, "target", "release", "dual-rotor"))
    ap.add_argument("--write", action="store_true", help=f"store the design in {PATH}")
    a = ap.parse_args()
    with open(PATH) as fh:
        old = json.load(fh)
    g, facts = design(old)
    print(f"casing mass {facts['casing_mass_kg']:.3f} kg (was {facts['old_casing_mass_kg']:.3f}), "
          f"mounts x{facts['mount_ratio']:.4f}, bore at the rub node {facts['rub_circle_m']} m")
    for d in g["discs"]:
        m, r = d["mass_kg"], d["outer_radius_m"]
        print(f"  {d['name']}: {d['material']}, R_o {r:.4f} m, w {1e3 * d['width_m']:.2f} mm, "
              f"Id {d['Id_kg_m2']:.6f} (Ip/2 Id = {d['Ip_kg_m2'] / (2 * d['Id_kg_m2']):.6f}), "
              f"r_g/R_o {math.sqrt(d['Ip_kg_m2'] / m) / r:.3f}")
    refit_bearings.show("before the refit", gt.table1(g, a.bin))
    g, _ = refit_bearings.refit(g, ("b1", "b2", "b3", "b4"), a.bin)
    refit_bearings.show("after the refit", gt.table1(g, a.bin))
    before = {b["name"]: b["kxx_N_per_m"] for b in old["bearings"]}
    for b in g["bearings"]:
        print(f"  {b['name']}: {b['kxx_N_per_m']:.6g} N/m (x{b['kxx_N_per_m'] / before[b['name']]:.4f}), "
              f"{b['cxx_N_s_per_m']:.6g} N s/m")
    if a.write:
        with open(PATH, "w") as fh:
            fh.write(json.dumps(g, indent=1))
        print(f"wrote {PATH}")


if __name__ == "__main__":
    main()
