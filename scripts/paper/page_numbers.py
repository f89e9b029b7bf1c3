#!/usr/bin/env python3
"""The numbers of docs/paper-reproduction.md: every target of the paper for the geometry run
(default: the FMU's default) with a second geometry's as a comparison column (default: the
shipped engine-scale geometry), rendered as markdown.

    scripts/paper/page_numbers.py [--geometry G] [--compare G] [--out DIR] [--docs]

Runs scripts/geometry_targets.py's evaluate() for both geometries (modal and Campbell analyses
with `dual-rotor`, then 61 FMU runs of 2 s each from the linear steady state, judged on the last
0.5 s: the 800-5800 rev/min sweep, the ten speed ratios of Fig. 8 at 3000 rev/min and the
point-mass casing at 2300 rev/min; see that script's docstring for every definition), and writes
DIR/numbers.md (the tables), DIR/numbers-<geometry stem>.json and DIR/numbers-<compare stem>.json.
If DIR holds the outputs of fig6_torsion.py (fig6_summary.json, the 3 s run at 2300 rev/min, 0.5 Hz
resolution), its twist lines are quoted too. With --docs the tables replace the block between
`<!-- numbers:begin -->` and `<!-- numbers:end -->` in docs/paper-reproduction.md.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import common  # noqa: E402
import geometry_targets as gt  # noqa: E402

UM = 1e6
PAGE = os.path.join(common.ROOT, "docs", "paper-reproduction.md")
BEGIN, END = "<!-- numbers:begin -->", "<!-- numbers:end -->"


def v(ok):
    return "**met**" if ok else "missed"


def failed(c):
    return c.get("failed") or "error" in c


def cells(s):
    """One column of the summary table: (measured text, verdict) per row key."""
    t1, rz = s["table1"], s["resonances"]
    out = {}
    hz = ", ".join(f"{m['hz']:.3f}" for m in t1["modes"])
    out["table1"] = (f"max {t1['max_abs_error_pct']:.3f} % ({hz} Hz), types "
                     f"{'match' if t1['types_match'] else 'differ'}", v(t1["met"]))
    out["B"] = (f"{gt.fmt(rz['point_B_rpm'], '.0f')} rev/min", v(rz["point_B_met"]))
    out["A"] = (f"{gt.fmt(rz['point_A_rpm'], '.0f')} rev/min", v(rz["point_A_met"]))
    sec = [x for x in rz["crossings"] if x["k"] == 2]
    out["second"] = ("; ".join(f"{x['line']} x {x['whirl']} 2 at {x['rpm']:.0f}" for x in sec)
                     or "none", v(rz["second_mode_met"]))

    def rub(c):
        if failed(c):
            return "step refused"
        return (f"contact {100 * c['contact']:.1f} %, RMS F_N {c['fn_rms']:.2f} N, whirl "
                f"{c['whirl_peak'] * UM:.0f} um" + (", runaway" if c["runaway"] else ""))
    out["rub2300"] = (rub(s["c2300"]), v(s["rub_2300"]["met"]))
    out["rub3000"] = (rub(s["c3000"]) + (f", {100 * s['c3000']['backward_fraction']:.0f} % "
                                         "backward" if not failed(s["c3000"]) else ""),
                      v(s["rub_3000"]["met"]))
    sw = s["sweep"]
    out["sweep"] = (f"refused: {len(sw['refused'])}, runaway: {len(sw['runaway'])}; rubs at "
                    f"{sw['rubbing']} of {len(sw['rpm'])} speeds; max relative whirl "
                    f"{sw['max_rel_whirl'] * UM:.0f} um ({sw['max_rel_whirl_rpm']:.0f} rev/min)",
                    v(sw["met"]))
    out["bands"] = ("; ".join(f"{b['rubbing']} of {b['speeds']} in {b['from']:.0f}-{b['to']:.0f}"
                              for b in sw["bands"]), "-")
    ra = s["ratios"]
    out["ratios"] = (f"{ra['rubbing']} of 10 (" + ", ".join(f"{e:+.1f}" for e in ra["rubbing_etas"])
                     + ")", v(ra["met"]))
    tw = s["twist_2300"]
    out["twist"] = ((f"{tw['rim_twist_peak'] * UM:.1f} against {tw['whirl_peak'] * UM:.1f} um: "
                     f"{tw['ratio']:.2f}") if "ratio" in tw else "case failed", v(tw["met"]))
    hp = s["hp_twist_2300"]
    out["hp"] = ((f"{hp['peak']:.2e} rad; lines {common.lines_text(hp['lines'][:3])}"
                  if hp["peak"] > 0 else "identically zero") if "peak" in hp else "case failed",
                 v(hp["met"]))
    pm = s.get("point_mass_2300")
    out["pm"] = ((f"{pm['point_mass_whirl'] * UM:.1f} against {pm['beam_whirl'] * UM:.1f} um "
                  f"({100 * (pm['point_mass_whirl'] / pm['beam_whirl'] - 1):+.1f} %), contact "
                  f"{100 * pm['point_mass_contact']:.1f} against {100 * pm['beam_contact']:.1f} %")
                 if pm else "case failed",
                 ("smaller" if pm["smaller"] else "not smaller") if pm else "-")
    c3 = s["conclusion3"]
    out["c3"] = (", ".join(f"{x['abs_eta']}: {x['ratio']:.2f}" if x["holds"] is not None
                           else f"{x['abs_eta']}: failed" for x in c3["per_eta"])
                 + f" (counter/co peak whirl)",
                 f"holds at {c3['holds']} of 5 (" + (", ".join(f"{m}" for m in c3["holds_at"])
                                                     or "none") + ")")
    return out


ROWS = (
    ("table1", "Table 1: first six natural frequencies at rest, undamped, same mode types",
     "within 0.3 %"),
    ("B", "Fig. 4 point B: f1 x 1st forward lateral mode", "2300 +- 100 rev/min"),
    ("A", "Fig. 4 point A: f2 x a 1st-order mode", "below 1700 rev/min"),
    ("second", "Fig. 4: the 2nd lateral pair crossed by a spool line", "a crossing in 3500-5800"),
    ("rub2300", "Fig. 5: rub at 2300 rev/min", "contact"),
    ("rub3000", "Table 2 / Fig. 9: rub at 3000 rev/min", "contact"),
    ("sweep", "Fig. 4 sweep 800-5800 rev/min, 100 rev/min steps", "bounded everywhere"),
    ("bands", "Fig. 4 sweep: speeds that rub in 1700-2300 (\"rubbing appears frequently\") and "
     "4000-5800 rev/min (\"rubbing becomes very strong\")", "reported"),
    ("ratios", "Fig. 8: rub at 3000 rev/min, eta = +-1.5 ... +-1.9", ">= 8 of 10"),
    ("twist", "Fig. 6 / conclusion 2: disc 1 rim twist R_d (theta - mean) against whirl radius, "
     "2300 rev/min", "twist > whirl"),
    ("hp", "Fig. 6: HP compressor disc twist (peak abs(theta - mean)), 2300 rev/min", "nonzero"),
    ("pm", "Fig. 7: point-mass against beam casing, disc 1 peak whirl, 2300 rev/min",
     "paper: smaller"),
    ("c3", "Conclusion 3: counter-rotation below co-rotation, each abs(eta) at 3000 rev/min",
     "every abs(eta)"),
)


def render(main, comp, fig6=None):
    a, b = cells(main), cells(comp)
    n1, n2 = main["geometry"], comp["geometry"]
    lines = [f"Measured by `scripts/paper/page_numbers.py` (through `scripts/paper/all --docs`): Table 2 "
             f"parameters (c = 1e-4 m, x_m = 8e-5 m, k_r = 8e6 N/m, mu = 0.3, U = 156e-6 kg m on "
             f"each disc), eta = -1.7 unless said; each FMU run {main['stop_s']:g} s from the linear "
             f"steady state, judged on the last {main['keep_s']:g} s.", "",
             f"| paper's figure: target | required | default (`{n1}`) | verdict | "
             f"engine-scale (`{n2}`) | verdict |", "|---|---|---|---|---|---|"]
    for key, text, req in ROWS:
        lines.append(f"| {text} | {req} | {a[key][0]} | {a[key][1]} | {b[key][0]} | {b[key][1]} |")
    lines += ["", "Conclusion 3 per speed ratio (3000 rev/min; peak whirl of disc 1, contact):", "",
              "| abs(eta) | counter (um) | co (um) | counter/co | contact counter / co (%) | "
              "holds | engine-scale counter/co | holds |", "|---:|---:|---:|---:|---:|---|---:|---|"]
    for x, y in zip(main["conclusion3"]["per_eta"], comp["conclusion3"]["per_eta"]):
        if x["holds"] is None:
            lines.append(f"| {x['abs_eta']} | failed | | | | | | |")
            continue
        yr = f"{y['ratio']:.2f} | {'yes' if y['holds'] else 'no'}" if y["holds"] is not None else "failed |"
        lines.append(f"| {x['abs_eta']} | {x['counter_whirl'] * UM:.1f} | {x['co_whirl'] * UM:.1f} | "
                     f"{x['ratio']:.2f} | {100 * x['counter_contact']:.1f} / {100 * x['co_contact']:.1f} | "
                     f"{'yes' if x['holds'] else 'no'} | {yr} |")
    lines += ["", f"The Campbell data behind it (`{n1}`, lateral natural frequencies at 3000 rev/min, "
              "`dual-rotor modal --lp-rpm 3000 --eta X`; f2 = abs(eta) x 50 Hz excites the backward "
              "modes in counter-rotation, the forward ones in co-rotation):", "",
              "| eta | f2 (Hz) | modes of the whirl f2 excites (Hz) | nearest to f2 (Hz) | detuning (%) | "
              "2nd backward (94 Hz pair) (Hz) |", "|---:|---:|---|---:|---:|---:|"]
    for x in main["campbell_3000"]:
        modes = x["backward_hz"] if x["eta"] < 0 else x["forward_hz"]
        lines.append(f"| {x['eta']:+.1f} | {x['f2_hz']:.0f} | {x['f2_whirl']}: "
                     f"{', '.join(f'{f:.1f}' for f in modes)} | {x['f2_nearest_hz']:.1f} | "
                     f"{x['f2_detuning_pct']:+.1f} | {gt.fmt(x['second_backward_hz'], '.1f')} |")
    if fig6:
        lines += ["", f"Twist at 2300 rev/min from `fig6_torsion.py` (3 s, last 2 s, 0.5 Hz resolution, "
                  f"`{fig6['geometry']}`): disc 1 rim twist {fig6['rim_twist_peak'] * UM:.1f} um against "
                  f"whirl {fig6['whirl_peak'] * UM:.1f} um ({fig6['ratio']:.2f}); disc 1 lines "
                  f"{common.lines_text(fig6['disc1_lines'])}; HP compressor disc peak "
                  f"{fig6['disc3_twist_peak']:.2e} rad, lines {common.lines_text(fig6['disc3_lines'])}."]
    return "\n".join(lines) + "\n"


def main():
    ap = common.parser(__doc__)
    ap.add_argument("--compare", default="engine-scale-geometry.json",
                    help="geometry of the comparison column (default engine-scale-geometry.json)")
    ap.add_argument("--bin", default=common.BIN)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--docs", action="store_true", help="update docs/paper-reproduction.md's block")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    res = {}
    for key, spec in (("main", a.geometry), ("compare", a.compare)):
        g = common.Geometry(spec)
        res[key] = gt.evaluate(g, fmu=a.fmu, bin_path=a.bin, workers=a.workers,
                               label=f"{g.name} ")
        stem = os.path.splitext(os.path.basename(g.path))[0]
        with open(os.path.join(a.out, f"numbers-{stem}.json"), "w") as fh:
            json.dump(res[key], fh, indent=1, default=float)
    f6 = os.path.join(a.out, "fig6_summary.json")
    fig6 = json.load(open(f6)) if os.path.exists(f6) else None
    text = render(res["main"], res["compare"], fig6)
    with open(os.path.join(a.out, "numbers.md"), "w") as fh:
        fh.write(text)
    print(text)
    if a.docs:
        page = open(PAGE).read()
        i, j = page.find(BEGIN), page.find(END)
        if i < 0 or j < i:
            print(f"{PAGE}: no {BEGIN} ... {END} block; numbers.md not pasted", file=sys.stderr)
            return 1
        with open(PAGE, "w") as fh:
            fh.write(page[:i + len(BEGIN)] + "\n" + text + page[j:])
        print(f"updated the numbers block of {PAGE}", file=sys.stderr)
    print(f"wrote {a.out}/numbers.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
