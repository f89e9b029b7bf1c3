#!/usr/bin/env python3
"""Campbell diagrams of the dual-rotor/casing model (co- and counter-rotation).

Runs `dual-rotor campbell` for eta = +1.7 and eta = -1.7, stores the CSV
output, and draws both diagrams side by side in one PNG:

    OUT/campbell_eta+1.7.csv
    OUT/campbell_eta-1.7.csv
    OUT/campbell.png

and prints the critical speeds, where a spool's 1x line crosses a lateral mode that its
unbalance excites (at --rpm-step resolution, interpolated linearly).

The binary is taken from --bin PATH if given, else target/release/dual-rotor
when it is newer than the sources, else it is run through
`cargo run --release --bin dual-rotor --`.
"""

from __future__ import annotations

import argparse
import csv
import io
import os
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VENV_PYTHON = ROOT / ".venv" / "bin" / "python"

# Started by a Python without matplotlib: rerun under the project's venv.
try:
    import matplotlib
except ModuleNotFoundError:
    if VENV_PYTHON.exists() and Path(sys.prefix).resolve() != (ROOT / ".venv").resolve():
        os.execv(str(VENV_PYTHON), [str(VENV_PYTHON), str(Path(__file__).resolve())] + sys.argv[1:])
    sys.exit("plot_campbell: matplotlib not found; run scripts/setup-python first")

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

ETAS = (1.7, -1.7)
HEADER = ["lp_rpm", "mode", "frequency_hz", "type", "structure", "whirl"]

# Line style and colour per mode class (type, whirl).
CLASS_STYLE = {
    ("lateral", "forward"): dict(color="tab:blue", linestyle="-", label="lateral, forward whirl"),
    ("lateral", "backward"): dict(color="tab:red", linestyle="--", label="lateral, backward whirl"),
    ("lateral", "none"): dict(color="tab:gray", linestyle="-", label="lateral, no whirl (standstill)"),
    ("torsional", "none"): dict(color="tab:green", linestyle=":", label="torsional"),
}
FALLBACK_STYLE = dict(color="tab:purple", linestyle="-.", label="other")
# Marker per vibrating structure.
STRUCTURE_MARKER = {"lp": "o", "hp": "s", "casing": "^"}
STRUCTURE_NAME = {"lp": "LP rotor", "hp": "HP rotor", "casing": "casing"}


def eta_label(eta: float) -> str:
    """'+1.7' / '-1.7', as used in file names."""
    return f"{eta:+g}"


def num(x: float) -> str:
    """Plain decimal text for a command-line number (no exponent)."""
    return str(int(x)) if float(x).is_integer() else repr(float(x))


def class_of(row: dict) -> tuple[str, str]:
    kind = row["type"]
    whirl = row["whirl"] if kind == "lateral" else "none"
    return kind, whirl


def style_of(cls: tuple[str, str]) -> dict:
    return CLASS_STYLE.get(cls, FALLBACK_STYLE)


def sources_mtime() -> float:
    """Newest modification time among the files the binary is built from."""
    newest = 0.0
    candidates = [ROOT / "Cargo.toml", ROOT / "Cargo.lock", ROOT / "build.rs"]
    src = ROOT / "src"
    if src.is_dir():
        candidates.extend(p for p in src.rglob("*") if p.is_file())
    for p in candidates:
        try:
            newest = max(newest, p.stat().st_mtime)
        except FileNotFoundError:
            pass
    return newest


def tool_command(bin_override: str | None) -> list[str]:
    if bin_override:
        return [str(Path(bin_override).resolve())]
    built = ROOT / "target" / "release" / "dual-rotor"
    if built.is_file() and os.access(built, os.X_OK) and built.stat().st_mtime >= sources_mtime():
        return [str(built)]
    return ["cargo", "run", "--quiet", "--release", "--bin", "dual-rotor", "--"]


def run_campbell(cmd: list[str], args: argparse.Namespace, eta: float) -> str:
    argv = list(cmd) + ["campbell"]
    if args.geometry:
        argv += ["--geometry", str(Path(args.geometry).resolve())]
    argv += [
        "--eta", num(eta),
        "--rpm-from", num(args.rpm_from),
        "--rpm-to", num(args.rpm_to),
        "--rpm-step", num(args.rpm_step),
        "--modes", str(args.modes),
    ]
    print("plot_campbell: running " + " ".join(argv), file=sys.stderr)
    proc = subprocess.run(argv, cwd=ROOT, stdout=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit(f"plot_campbell: campbell command failed with exit code {proc.returncode}")
    return proc.stdout


def parse_csv(text: str, source: str) -> list[dict]:
    reader = csv.DictReader(io.StringIO(text))
    if reader.fieldnames is None or [f.strip() for f in reader.fieldnames] != HEADER:
        sys.exit(f"plot_campbell: {source}: expected header {','.join(HEADER)}, got {reader.fieldnames}")
    rows = []
    for n, raw in enumerate(reader, start=2):
        try:
            rows.append(
                {
                    "lp_rpm": float(raw["lp_rpm"]),
                    "mode": int(raw["mode"]),
                    "frequency_hz": float(raw["frequency_hz"]),
                    "type": raw["type"].strip(),
                    "structure": raw["structure"].strip(),
                    "whirl": raw["whirl"].strip(),
                }
            )
        except (TypeError, ValueError) as exc:
            sys.exit(f"plot_campbell: {source}: line {n}: {exc}")
    if not rows:
        sys.exit(f"plot_campbell: {source}: no data rows")
    return rows


def line_crossings(rows: list[dict], eta: float) -> list[dict]:
    """The critical speeds: where the LP line f1 = n/60 crosses a forward lateral mode and the
    HP line f2 = |eta| n/60 a mode whirling with the HP spin (scripts/paper/common.py, crossings,
    interpolated linearly between the diagram's speeds)."""
    sys.path.insert(0, str(ROOT / "scripts" / "paper"))
    import common

    return common.crossings(rows, eta)


def draw_panel(ax, rows: list[dict], eta: float, rpm_to: float, fmax: float) -> None:
    by_mode: dict[int, list[dict]] = defaultdict(list)
    for r in rows:
        by_mode[r["mode"]].append(r)

    for mode in sorted(by_mode):
        pts = sorted(by_mode[mode], key=lambda r: r["lp_rpm"])
        # Thin connector through all points of this mode index, so that
        # changes of class along the line (veering) stay connected.
        ax.plot([p["lp_rpm"] for p in pts], [p["frequency_hz"] for p in pts],
                color="0.75", linewidth=0.6, zorder=1)
        # Runs of consecutive points of the same class, in that class's style.
        start = 0
        for i in range(1, len(pts) + 1):
            if i == len(pts) or class_of(pts[i]) != class_of(pts[start]):
                run = pts[start:i]
                st = style_of(class_of(pts[start]))
                ax.plot([p["lp_rpm"] for p in run], [p["frequency_hz"] for p in run],
                        color=st["color"], linestyle=st["linestyle"], linewidth=1.4, zorder=2)
                start = i

    # Small markers at every computed point: colour = class, shape = structure.
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in rows:
        groups[(class_of(r), r["structure"])].append(r)
    for (cls, structure), pts in groups.items():
        ax.plot([p["lp_rpm"] for p in pts], [p["frequency_hz"] for p in pts],
                marker=STRUCTURE_MARKER.get(structure, "x"), markersize=2.2, markeredgewidth=0,
                color=style_of(cls)["color"], linestyle="none", zorder=3)

    # 1x synchronous excitation of the two spools.
    rpm = [0.0, rpm_to]
    ax.plot(rpm, [x / 60.0 for x in rpm], color="black", linestyle="-.", linewidth=1.0, zorder=4)
    ax.plot(rpm, [abs(eta) * x / 60.0 for x in rpm], color="tab:orange", linestyle="-.",
            linewidth=1.0, zorder=4)

    ax.set_xlim(0.0, rpm_to)
    ax.set_ylim(0.0, 1.08 * fmax)
    ax.set_xlabel("LP rotor speed (rev/min)")
    ax.set_ylabel("Frequency (Hz)")
    kind = "Co-rotation" if eta > 0 else "Counter-rotation"
    ax.set_title(f"{kind}, \u03b7 = {eta_label(eta)} (HP speed = {abs(eta):g} \u00d7 LP)")
    ax.grid(True, linewidth=0.4, alpha=0.6)


def legend_handles(all_rows: list[dict], eta_abs: list[float]) -> list[Line2D]:
    classes = {class_of(r) for r in all_rows}
    structures = {r["structure"] for r in all_rows}
    handles = []
    for cls, st in CLASS_STYLE.items():
        if cls in classes:
            handles.append(Line2D([], [], color=st["color"], linestyle=st["linestyle"], label=st["label"]))
    if any(c not in CLASS_STYLE for c in classes):
        handles.append(Line2D([], [], color=FALLBACK_STYLE["color"], linestyle=FALLBACK_STYLE["linestyle"],
                              label=FALLBACK_STYLE["label"]))
    for s, m in STRUCTURE_MARKER.items():
        if s in structures:
            handles.append(Line2D([], [], color="0.3", marker=m, markersize=4, linestyle="none",
                                  label=f"mode mainly in {STRUCTURE_NAME[s]}"))
    handles.append(Line2D([], [], color="black", linestyle="-.", label="LP 1\u00d7: f = n/60"))
    hp = "/".join(f"{e:g}" for e in sorted(set(eta_abs)))
    handles.append(Line2D([], [], color="tab:orange", linestyle="-.", label=f"HP 1\u00d7: f = {hp} n/60"))
    return handles


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default="out", help="output directory (default: out/)")
    ap.add_argument("--geometry", help="geometry JSON file (default: the tool's data/default-geometry.json)")
    ap.add_argument("--rpm-from", type=float, default=0.0, help="first LP speed, rev/min (default 0)")
    ap.add_argument("--rpm-to", type=float, default=6000.0, help="last LP speed, rev/min (default 6000)")
    ap.add_argument("--rpm-step", type=float, default=100.0, help="LP speed step, rev/min (default 100)")
    ap.add_argument("--modes", type=int, default=8, help="number of modes per speed (default 8)")
    ap.add_argument("--bin", help="path of the dual-rotor executable to run")
    args = ap.parse_args(argv)

    if args.rpm_step <= 0 or args.rpm_to <= args.rpm_from or args.modes < 1:
        ap.error("need --rpm-step > 0, --rpm-to > --rpm-from and --modes >= 1")

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cmd = tool_command(args.bin)

    data = {}
    for eta in ETAS:
        text = run_campbell(cmd, args, eta)
        path = out / f"campbell_eta{eta_label(eta)}.csv"
        path.write_text(text)
        data[eta] = parse_csv(text, str(path))
        print(f"plot_campbell: wrote {path}", file=sys.stderr)

    for eta in ETAS:
        for c in sorted(line_crossings(data[eta], eta), key=lambda c: c["rpm"]):
            print(f"eta {eta:+.1f}: {c['line']} x {c['whirl']} lateral mode {c['k']} at "
                  f"{c['rpm']:.0f} rev/min ({c['frequency_hz']:.1f} Hz)")

    fig, axes = plt.subplots(1, 2, figsize=(13, 5.8), sharey=True)
    all_rows = [r for rows in data.values() for r in rows]
    fmax = max(r["frequency_hz"] for r in all_rows)
    for ax, eta in zip(axes, ETAS):
        draw_panel(ax, data[eta], eta, args.rpm_to, fmax)
    axes[1].set_ylabel("")
    fig.legend(handles=legend_handles(all_rows, [abs(e) for e in ETAS]), loc="lower center",
               ncol=4, fontsize=8, frameon=False)
    fig.suptitle(f"Campbell diagram of the dual-rotor/casing system (first {args.modes} modes)")
    fig.tight_layout(rect=(0, 0.1, 1, 0.96))
    png = out / "campbell.png"
    fig.savefig(png, dpi=150)
    plt.close(fig)
    print(f"plot_campbell: wrote {png}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
