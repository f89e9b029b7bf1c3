"""scripts/plot_campbell.py draws the paper's Fig. 3 from the dual-rotor campbell command."""
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "target", "release", "dual-rotor")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_campbell_plot_and_data(tmp_path):
    subprocess.run(
        [sys.executable, os.path.join(ROOT, "scripts", "plot_campbell.py"), "--out", str(tmp_path),
         "--bin", BIN, "--rpm-to", "3000", "--rpm-step", "500", "--modes", "6"],
        check=True,
    )
    png = tmp_path / "campbell.png"
    assert png.stat().st_size > 20_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    co = read(tmp_path / "campbell_eta+1.7.csv")
    counter = read(tmp_path / "campbell_eta-1.7.csv")
    assert len(co) == len(counter) == 7 * 6
    # The same speeds, different diagrams away from rest, identical at rest.
    f = lambda rows, rpm: [float(r["frequency_hz"]) for r in rows if float(r["lp_rpm"]) == rpm]
    assert f(co, 0) == f(counter, 0)
    assert max(abs(a - b) for a, b in zip(f(co, 3000), f(counter, 3000))) > 1.0
    # Torsion modes are flat in speed.
    tors = [float(r["frequency_hz"]) for r in co if r["type"] == "torsional" and r["structure"] == "lp"]
    assert len(tors) == 7 and max(tors) - min(tors) < 1e-6
