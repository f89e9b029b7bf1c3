"""The paper's three conclusions and the Fig. 4 resonances, checked through the packed FMU.

Each conclusion is tested for what our model gives; where that differs from the paper, the test
says so and docs/paper-reproduction.md gives the numbers. All runs start from the linear steady
state (solver.start_steady) and are short, so that CI stays fast.
"""
import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import BIN, ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts", "paper"))
import common  # noqa: E402

DT = 1e-4
STOP, DISCARD = 2.5, 1.0  # s; 1.5 s kept: 0.67 Hz resolution
W = 3000 * np.pi / 30  # rad/s, LP speed of the Table 2 case
OUT = ["disc[1].ux", "disc[1].uy", "disc[1].rz", "rub.normal_force", "rub.contact",
       "lp.rub_torque", "lp.drive_torque"]


def run(fmu, eta, rub=True):
    sv = {"lp.speed": W, "hp.speed": eta * W, "solver.start_steady": True, "rub.enabled": rub}
    r = simulate_fmu(fmu, stop_time=STOP, output_interval=DT, start_values=sv, output=OUT)
    keep = r["time"] >= DISCARD - 1e-9
    return {n: np.asarray(r[n][keep], dtype=float) for n in r.dtype.names}


@pytest.fixture(scope="module")
def cases(fmu):
    return {"rub": run(fmu, -1.7), "free": run(fmu, -1.7, rub=False), "co": run(fmu, +1.7)}


def amplitude(x, f):
    """Hann-windowed amplitude of x at frequency f (Hz), evaluated exactly at f."""
    w = np.hanning(len(x))
    ph = np.exp(-2j * np.pi * f * DT * np.arange(len(x)))
    return 2 * np.abs(np.sum((x - x.mean()) * w * ph)) / np.sum(w)


def floor(x):
    """Spectral floor: the median amplitude over 5 ... 300 Hz, at frequencies offset by a quarter
    Hz from every whole hertz so that none of the lines (all whole hertz at 3000 rev/min) is hit."""
    return np.median([amplitude(x, f) for f in np.arange(5.25, 300, 1.0)])


F1, F2 = 50.0, 85.0  # Hz at 3000 rev/min, eta = -1.7
COMBOS = {"f2-f1": F2 - F1, "2f1-f2": 2 * F1 - F2, "f1+f2": F1 + F2}


def test_conclusion_1_rub_creates_combination_frequencies(cases):
    on, off = cases["rub"]["disc[1].ux"], cases["free"]["disc[1].ux"]
    assert np.any(cases["rub"]["rub.contact"] > 0.5)
    assert not np.any(cases["free"]["rub.contact"] > 0.5)
    fl_on, fl_off = floor(on), floor(off)
    ratio_on = {k: amplitude(on, f) / fl_on for k, f in COMBOS.items()}
    assert all(v >= 10 for v in ratio_on.values()), ratio_on
    # Without rub the system is linear: f1 and f2 stand seven decades above its own floor, and
    # the combinations are absent: below the floor of the rubbing case and a hundred times
    # below their amplitudes there. (What the linear run shows near them, about 1e-9 m, is what
    # is left of the start transient, which decays: the floor of a linear run is not a noise
    # level but the leakage of f1 and f2.)
    off_amp = {k: amplitude(off, f) for k, f in COMBOS.items()}
    assert all(off_amp[k] < fl_on for k in COMBOS), (off_amp, fl_on)
    assert all(off_amp[k] < 1e-2 * amplitude(on, f) for k, f in COMBOS.items()), off_amp
    for f in (F1, F2):
        assert amplitude(off, f) > 1e3 * fl_off


def lp_torsional_compliance():
    """Static twist of LP node 1 per unit torque there, with the LP drive node clamped: the shaft
    elements in series, L / (G J) each, from the geometry file (independent of the FE code)."""
    g = json.load(open(os.path.join(ROOT, "data", "default-geometry.json")))
    mat = g["materials"][g["lp"]["material"]]
    G = mat["E_Pa"] / (2 * (1 + mat["nu"]))
    assert g["torsion"] == "drive_clamped" and g["discs"][0]["node"] == 1
    elements = [e for seg in g["lp"]["elements"] for e in [seg] * seg.get("count", 1)]
    assert g["lp"]["drive_node"] == len(elements) + 1  # the clamp is at the far end
    J = lambda e: np.pi / 32 * (e["outer_diameter_m"] ** 4 - e["inner_diameter_m"] ** 4)
    return sum(e["length_m"] / (G * J(e)) for e in elements)


def test_conclusion_2_torsion_against_lateral_under_rub(cases):
    """Comparison made: the rim displacement of disc 1, R_d * (theta - mean theta), against its
    lateral whirl radius sqrt(ux^2 + uy^2), both as the peak over the kept window.

    The paper (conclusion 2) finds the torsional response larger than the lateral one. Our model
    gives the opposite at the Table 2 case: the rim vibration is about 0.62 of the lateral radius
    (with an 8 um clearance at 2300 rev/min it is 1.9: see docs/paper-reproduction.md).
    This test asserts what our model gives; docs/paper-reproduction.md discusses it."""
    rub, free = cases["rub"], cases["free"]
    theta = rub["disc[1].rz"]
    rim = common.R_DISC * np.abs(theta - theta.mean())
    lateral = np.hypot(rub["disc[1].ux"], rub["disc[1].uy"])
    # Torsion is excited by rub alone: without contact the twist is identically zero.
    assert np.all(free["disc[1].rz"] == 0.0) and np.all(free["lp.rub_torque"] == 0.0)
    assert rim.max() > 1e-6
    ratio = rim.max() / lateral.max()
    assert 0.3 < ratio < 1.0, ratio  # torsional smaller than lateral, but of the same order
    # Independent check of the torsional path: over a stationary window the inertial and
    # damping torques average out, so the mean twist is the static twist of the mean rub torque,
    # and the mean clamp reaction balances the mean rub torque.
    T = rub["lp.rub_torque"].mean()
    assert T < 0  # friction opposes the positive LP spin
    assert theta.mean() == pytest.approx(T * lp_torsional_compliance(), rel=0.02)
    assert rub["lp.drive_torque"].mean() == pytest.approx(-T, rel=0.02)


def test_conclusion_3_counter_against_co_rotation(cases):
    """The paper (conclusion 3) finds the rub response of counter-rotation smaller than that of
    co-rotation. In our model 3000 rev/min with eta = -1.7 sits on two critical speeds at once
    (f1 on the first forward mode at 3015 rev/min, f2 on the second backward mode at 2999
    rev/min, from the Campbell analysis), while with eta = +1.7 no spool line is within 900
    rev/min of a crossing. So counter-rotation rubs and co-rotation does not: the opposite of
    the paper. This test asserts what our model gives and the Campbell reason for it."""
    cr, co = cases["rub"], cases["co"]
    peak = lambda c: np.hypot(c["disc[1].ux"], c["disc[1].uy"]).max()
    rms = lambda c: np.sqrt(np.mean(c["rub.normal_force"] ** 2))
    assert peak(cr) > 2 * peak(co)
    assert rms(cr) > 1.0 and rms(co) == 0.0
    near = lambda eta: [c for c in common.crossings(common.campbell(eta, 0, 6000, 20, bin_path=BIN),
                                                     eta) if abs(c["rpm"] - 3000) < 100]
    assert {(c["line"], c["whirl"], c["k"]) for c in near(-1.7)} == {("f1", "forward", 1),
                                                                      ("f2", "backward", 2)}
    far = [c for c in common.crossings(common.campbell(1.7, 0, 6000, 20, bin_path=BIN), 1.7)
           if abs(c["rpm"] - 3000) < 900]
    assert far == []


def test_fig4_cascade_peaks_at_campbell_resonances(fmu, tmp_path):
    """A short Fig. 4 sweep (50 rev/min steps, 0.6 s per speed) through the figure script; the
    amplitude of f1 and f2 in disc 1 ux peaks where the line crosses the first natural
    frequencies of the Campbell analysis, within one sweep step."""
    step = 50.0
    subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "paper", "fig4_cascade.py"),
                    "--out", str(tmp_path), "--fmu", fmu, "--bin", BIN, "--rpm-from", "800",
                    "--rpm-to", "3400", "--rpm-step", str(step), "--stop", "0.6",
                    "--discard", "0.3"], check=True)
    assert (tmp_path / "fig4_cascade.png").stat().st_size > 50_000
    rows = list(csv.DictReader(open(tmp_path / "fig4_orders.csv")))
    assert len(rows) == 53  # every speed ran
    rpm = np.array([float(r["rpm"]) for r in rows])
    xs = common.crossings(common.campbell(-1.7, 0, 3600, 20, bin_path=BIN), -1.7)
    first = [c for c in xs if (c["line"], c["k"]) in (("f1", 1), ("f2", 1), ("f2", 2))]
    assert len(first) == 3, xs
    for c in first:
        amp = np.array([float(r[c["line"]]) for r in rows])
        window = np.abs(rpm - c["rpm"]) <= 0.15 * c["rpm"]
        i = np.flatnonzero(window)[np.argmax(amp[window])]
        assert abs(rpm[i] - c["rpm"]) <= step, (c, rpm[i])
        # Resonance amplification: the peak stands well above the window's edges.
        edges = amp[np.flatnonzero(window)[[0, -1]]]
        assert amp[i] > 2 * edges.max(), (c, amp[i], edges)


def test_torsion_exceeds_lateral_when_rub_repeats_near_the_torsion_mode(fmu):
    """The 8 um variant at 2300 rev/min (docs/paper-reproduction.md, Fig. 6): the rub impacts
    repeat at f2 - f1 = 26.8 Hz, next to the first LP torsion mode (24.27 Hz, Table 1), and there
    the rim vibration exceeds the lateral whirl, as in the paper's conclusion 2."""
    w = 2300 * np.pi / 30
    sv = {"lp.speed": w, "hp.speed": -1.7 * w, "solver.start_steady": True, "rub.clearance": 8e-6}
    r = simulate_fmu(fmu, stop_time=3.0, output_interval=DT, start_values=sv, output=OUT)
    keep = r["time"] >= 1.0
    theta = np.asarray(r["disc[1].rz"][keep], dtype=float)
    lateral = np.hypot(r["disc[1].ux"][keep], r["disc[1].uy"][keep])
    assert np.any(r["rub.contact"][keep])
    assert common.R_DISC * np.abs(theta - theta.mean()).max() > 1.2 * lateral.max()
    f, A = common.spectrum(theta)
    f12 = 0.7 * 2300 / 60
    assert abs(f[np.argmax(A)] - f12) <= 2 * f[1], (f[np.argmax(A)], f12)
