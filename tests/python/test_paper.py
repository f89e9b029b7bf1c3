"""The paper's targets (Ma et al. 2018; docs/paper-reproduction.md) for the default model, through the packed FMU.

Each target is one test that asserts the paper's published number or the target's bound, with the
measured number in its message; docs/paper-reproduction.md gives the same numbers. Where the
paper cannot be met (conclusion 3 at some speed ratios), the test asserts the documented
behaviour and its Campbell reason. Most tests share one evaluation, scripts/geometry_targets.py's
evaluate(): the modal and Campbell analyses of `dual-rotor` and 61 FMU runs of 2 s from the
linear steady state, judged on the last 0.5 s (the 800-5800 rev/min sweep in 100 rev/min steps,
the ten speed ratios of Fig. 8, the point-mass casing), in two processes: about a minute.

PAPER_GEOMETRY (a geometry file, or a name in data/) evaluates another geometry than the FMU's
default, e.g. to check a candidate design against the same targets.
"""
import csv
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import BIN, ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts", "paper"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import common  # noqa: E402
import geometry_targets as gt  # noqa: E402

GEOMETRY = common.Geometry(os.environ.get("PAPER_GEOMETRY") or None)
UM = 1e6
DT = 1e-4
# s; 1.5 s kept: 0.67 Hz resolution. The default's full annular rub at 3000 rev/min settles
# slowly, so 2.5 s are discarded.
STOP, DISCARD = 4.0, 2.5
W = 3000 * np.pi / 30  # rad/s, LP speed of the Table 2 case
OUT = ["disc[1].ux", "disc[1].uy", "disc[1].rz", "rub.normal_force", "rub.contact",
       "lp.rub_torque", "lp.drive_torque"]

# What docs/paper-reproduction.md documents for the default geometry where the paper cannot be
# met or where the paper states a direction: conclusion 3 holds at these |eta| and fails at the
# others; the point-mass casing's amplitude at 2300 rev/min is smaller than the beam casing's.
CONCLUSION_3_HOLDS = (1.5, 1.6)
CONCLUSION_3_FAILS = (1.7, 1.8, 1.9)
POINT_MASS_SMALLER = True
# docs/paper-reproduction.md (numbers block) and docs/paper-fit-geometry-results.md: the HP
# compressor disc's peak twist at 2300 rev/min (rad) and the sweep's rubbing speeds per band.
HP_TWIST_2300 = 1.314e-08
DOCUMENTED_RUB_COUNTS = {(1700.0, 2300.0): 1, (4000.0, 5800.0): 1}


@pytest.fixture(scope="module")
def targets(fmu):
    return gt.evaluate(GEOMETRY, fmu=fmu, bin_path=BIN, workers=2)


def num(x, spec=".1f"):
    return "-" if x is None else format(x, spec)


# ---------------------------------------------------------------- modal and Campbell targets

def test_table1_within_0_3_percent_with_the_papers_mode_types(targets):
    t1 = targets["table1"]
    got = ", ".join(f"{m['hz']:.3f} ({m['type']}, {m['error_pct']:+.3f} %)" for m in t1["modes"])
    assert t1["max_abs_error_pct"] <= 0.3, f"Table 1: {got}"
    assert t1["types_match"] and t1["pairs"], f"mode types: {got}"


def test_fig4_point_B_at_2300_rpm(targets):
    b = targets["resonances"]["point_B_rpm"]
    assert b is not None and abs(b - 2300) <= 100, f"point B (f1 x 1st forward) at {num(b, '.0f')} rev/min"


def test_fig4_point_A_below_1700_rpm(targets):
    a = targets["resonances"]["point_A_rpm"]
    assert a is not None and a < 1700, f"point A (f2 x 1st backward) at {num(a, '.0f')} rev/min"


def test_fig4_second_lateral_pair_crossed_in_3500_5800_rpm(targets):
    """The paper excites its second-order frequency somewhere in 4000-5800 rev/min "with strong
    rubbing"; the target accepted for the default (issue 19) is a crossing of the second lateral
    pair (the 2nd lateral mode of either whirl) with its spool line in 3500-5800 rev/min."""
    rz = targets["resonances"]
    xs = [f"{x['line']} x {x['whirl']} 2 at {x['rpm']:.0f}" for x in rz["crossings"] if x["k"] == 2]
    assert gt.SECOND_PAIR == (3500.0, 5800.0)
    assert any(3500 <= n <= 5800 for n in rz["second_mode_rpm"]), f"2nd-mode crossings: {xs}"


# ---------------------------------------------------------------- rub targets

def case_text(c):
    return gt.case_row(c)


def test_fig5_rub_at_2300_rpm(targets):
    c = targets["c2300"]
    assert gt.rubs(c) and gt.bounded(c), f"2300 rev/min: {case_text(c)}"


def test_table2_rub_at_3000_rpm(targets):
    c = targets["c3000"]
    assert gt.rubs(c) and gt.bounded(c), f"3000 rev/min: {case_text(c)}"


def test_fig4_sweep_800_5800_rpm_bounded_everywhere(targets):
    sw = targets["sweep"]
    assert len(sw["rpm"]) == 51 and sw["rpm"][0] == 800 and sw["rpm"][-1] == 5800
    msg = (f"refused steps at {sw['refused']}, runaway at {sw['runaway']}; rubs at {sw['rubbing']} "
           f"of 51 speeds; max relative whirl {num(sw['max_rel_whirl'] and sw['max_rel_whirl'] * UM)} um "
           f"at {num(sw['max_rel_whirl_rpm'], '.0f')} rev/min")
    assert not sw["refused"] and not sw["runaway"], msg
    # bounded in the strict sense too: no run leaves the range of the penalty law (10 clearances)
    assert sw["max_rel_whirl"] < 10 * gt.CLEARANCE, msg


def test_fig4_sweep_rubbing_speeds_in_the_papers_bands(targets):
    """How many of the sweep's 100 rev/min speeds rub in 1700-2300 rev/min (the paper: "rubbing
    appears frequently") and in 4000-5800 rev/min ("rubbing becomes very strong"): the counts
    docs/paper-fit-geometry-results.md documents for the default, within one speed (a speed at
    the margin of contact may tip either way with the integrator's rounding)."""
    bands = {(b["from"], b["to"]): b for b in targets["sweep"]["bands"]}
    got = {k: (b["rubbing"], b["speeds"]) for k, b in bands.items()}
    for band, documented in DOCUMENTED_RUB_COUNTS.items():
        assert bands[band]["speeds"] == {(1700.0, 2300.0): 7, (4000.0, 5800.0): 19}[band], got
        assert abs(bands[band]["rubbing"] - documented) <= 1, (
            f"rubbing speeds in {band[0]:.0f}-{band[1]:.0f} rev/min: {got[band]}, documented "
            f"{documented}")


def test_fig8_rub_at_8_of_the_10_speed_ratios(targets):
    ra = targets["ratios"]
    detail = ", ".join(f"{k}: {100 * c['contact']:.1f} %" if not (c.get("failed") or "error" in c)
                       else f"{k}: failed" for k, c in targets["ratio_cases"].items())
    assert ra["rubbing"] >= 8, f"rub at {ra['rubbing']} of 10 ratios ({detail})"
    assert all(gt.bounded(c) for c in targets["ratio_cases"].values()), detail


# ---------------------------------------------------------------- torsion (Fig. 6, conclusion 2)

def test_fig6_rim_twist_exceeds_whirl_at_2300_rpm(targets):
    """Conclusion 2: the torsional amplitude is larger than the lateral one. Compared as the
    peak rim displacement R_d (theta - mean theta) of disc 1 against its peak whirl radius."""
    tw = targets["twist_2300"]
    assert "ratio" in tw, f"2300 rev/min: {case_text(targets['c2300'])}"
    assert tw["ratio"] > 1, (f"rim twist {tw['rim_twist_peak'] * UM:.1f} um against whirl "
                             f"{tw['whirl_peak'] * UM:.1f} um: {tw['ratio']:.3f}")


def test_fig6_hp_compressor_disc_twists_at_2300_rpm(targets):
    """Fig. 6 shows torsion at the HP compressor disc: driven through the unbalance's
    lateral-torsional coupling, its peak |theta - mean| at 2300 rev/min is the number
    docs/paper-reproduction.md documents (HP_TWIST_2300, printed there to three figures), within
    3 %, with its strongest line at f1 + f2."""
    hp = targets["hp_twist_2300"]
    assert "peak" in hp, f"2300 rev/min: {case_text(targets['c2300'])}"
    msg = (f"disc 3 twist peak |theta - mean| {hp['peak']:.3e} rad (documented "
           f"{HP_TWIST_2300:.3e}), lines {common.lines_text(hp['lines'])}")
    if GEOMETRY.fmu_value is None:
        assert hp["peak"] == pytest.approx(HP_TWIST_2300, rel=0.03), msg
    else:
        assert hp["peak"] > 0, msg
    assert hp["lines"] and hp["lines"][0]["name"] == "f1+f2", msg


# ---------------------------------------------------------------- Fig. 7, conclusion 3

def test_fig7_point_mass_against_beam_casing_at_2300_rpm(targets):
    """The paper finds smaller amplitudes with the point-mass casing; the page reports ours."""
    pm = targets.get("point_mass_2300")
    assert pm, f"point mass: {case_text(targets['c2300_point_mass'])}"
    msg = (f"point-mass casing {pm['point_mass_whirl'] * UM:.1f} um (contact "
           f"{100 * pm['point_mass_contact']:.1f} %) against beam casing {pm['beam_whirl'] * UM:.1f} um "
           f"(contact {100 * pm['beam_contact']:.1f} %)")
    assert pm["point_mass_contact"] > 0 and pm["beam_contact"] > 0, msg
    assert pm["smaller"] == POINT_MASS_SMALLER, msg


def test_conclusion_3_holds_and_fails_where_documented_with_the_campbell_reason(targets):
    """Conclusion 3 (counter-rotation responds less than co-rotation) for every |eta| of Fig. 8.
    It cannot hold at every ratio together with Table 1 and point B (MODEL.md): at 3000 rev/min
    the HP line f2 = |eta| x 50 Hz covers 75-95 Hz, and in counter-rotation it excites the
    backward branch of Table 1's 94 Hz pair, which the weak gyroscopics that point B needs leave
    inside that band. The ratios where it fails are those whose f2 comes near that branch."""
    c3 = targets["conclusion3"]
    table = ", ".join(f"{x['abs_eta']}: {x['counter_whirl'] * UM:.1f} / {x['co_whirl'] * UM:.1f} um"
                      if x["holds"] is not None else f"{x['abs_eta']}: failed"
                      for x in c3["per_eta"])
    assert tuple(c3["holds_at"]) == CONCLUSION_3_HOLDS, f"counter / co peak whirl: {table}"
    assert tuple(c3["fails_at"]) == CONCLUSION_3_FAILS, f"counter / co peak whirl: {table}"
    counter = [x for x in targets["campbell_3000"] if x["eta"] < 0]
    branch = {abs(x["eta"]): x["second_backward_hz"] for x in counter}
    text = ", ".join(f"eta {x['eta']:+.1f}: f2 {x['f2_hz']:.0f} Hz, 2nd backward "
                     f"{x['second_backward_hz']:.1f} Hz" for x in counter)
    assert all(75 <= f <= 95 for f in branch.values()), text
    detune = {m: abs(branch[m] - 50 * m) / (50 * m) for m in branch}
    assert max(detune[m] for m in CONCLUSION_3_FAILS) < min(detune[m] for m in CONCLUSION_3_HOLDS), text


# ---------------------------------------------------------------- conclusion 1, the torsional path

def geometry_sv():
    return GEOMETRY.start_values()


# Start values that switch the unbalance's lateral-torsional coupling off, for a check of the
# rub torque's path alone.
COUPLING_OFF = {"model.unbalance_coupling": False}


def run(fmu, eta, rub=True, extra=None):
    sv = {**geometry_sv(), "lp.speed": W, "hp.speed": eta * W, "solver.start_steady": True,
          **common.TABLE2, "rub.enabled": rub, **(extra or {})}
    r = simulate_fmu(fmu, stop_time=STOP, output_interval=DT, start_values=sv, output=OUT)
    keep = r["time"] >= DISCARD - 1e-9
    return {n: np.asarray(r[n][keep], dtype=float) for n in r.dtype.names}


@pytest.fixture(scope="module")
def cases(fmu):
    return {"rub": run(fmu, -1.7), "free": run(fmu, -1.7, rub=False)}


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
    # docs/paper-reproduction.md: in the default's full annular rub they stand 5.4 (2f1-f2),
    # 6.0 (f1+f2) and 21 (f2-f1) times above the floor; at least 5 is asserted.
    assert all(v >= 5 for v in ratio_on.values()), ratio_on
    # Without rub the system is linear: f1 and f2 stand three decades above its own floor, and
    # the combinations are absent: below the floor of the rubbing case and a hundred times
    # below their amplitudes there.
    off_amp = {k: amplitude(off, f) for k, f in COMBOS.items()}
    assert all(off_amp[k] < fl_on for k in COMBOS), (off_amp, fl_on)
    assert all(off_amp[k] < 1e-2 * amplitude(on, f) for k, f in COMBOS.items()), off_amp
    for f in (F1, F2):
        assert amplitude(off, f) > 1e3 * fl_off


def lp_torsional_compliance(g):
    """Static twist of LP node 1 per unit torque there, with the LP drive node clamped: the shaft
    elements in series, L / (G J) each, from the geometry file (independent of the FE code)."""
    mat = g["materials"][g["lp"]["material"]]
    G = mat["E_Pa"] / (2 * (1 + mat["nu"]))
    assert g["torsion"] == "drive_clamped" and g["discs"][0]["node"] == 1
    elements = [e for seg in g["lp"]["elements"] for e in [seg] * seg.get("count", 1)]
    assert g["lp"]["drive_node"] == len(elements) + 1  # the clamp is at the far end
    J = lambda e: np.pi / 32 * (e["outer_diameter_m"] ** 4 - e["inner_diameter_m"] ** 4)
    return sum(e["length_m"] / (G * J(e)) for e in elements)


def test_rub_torque_twists_the_lp_shaft_by_its_static_compliance(fmu):
    """The torsional path of the rub, checked independently: in the Table 2 case with the
    unbalance's coupling off, the rub is the only torque on the LP shaft; over a stationary
    window the inertial and damping torques average out, so the mean twist of disc 1 is the
    static twist of the mean rub torque, and the mean clamp reaction balances it."""
    rub = run(fmu, -1.7, extra=COUPLING_OFF)
    T = rub["lp.rub_torque"].mean()
    assert T < 0  # friction opposes the positive LP spin
    theta = rub["disc[1].rz"]
    assert theta.mean() == pytest.approx(T * lp_torsional_compliance(GEOMETRY.data), rel=0.02)
    assert rub["lp.drive_torque"].mean() == pytest.approx(-T, rel=0.02)


# ---------------------------------------------------------------- Fig. 4 cascade through its script

def test_fig4_cascade_peaks_at_campbell_resonances(fmu, tmp_path):
    """A short Fig. 4 sweep (50 rev/min steps, 0.6 s per speed) through the figure script with the
    rub law off (the resonances are the linear system's): the amplitude of f1 and f2 in disc 1 ux
    peaks where the line crosses the first natural frequencies of the Campbell analysis, within
    one sweep step."""
    step = 50.0
    subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "paper", "fig4_cascade.py"),
                    "--out", str(tmp_path), "--fmu", fmu, "--bin", BIN, "--rpm-from", "800",
                    "--rpm-to", "3400", "--rpm-step", str(step), "--stop", "0.6",
                    "--discard", "0.3", "--no-rub", "--workers", "2",
                    *(["--geometry", GEOMETRY.path] if GEOMETRY.fmu_value else [])], check=True)
    assert (tmp_path / "fig4_cascade.png").stat().st_size > 50_000
    rows = list(csv.DictReader(open(tmp_path / "fig4_orders.csv")))
    assert len(rows) == 53  # every speed ran
    rpm = np.array([float(r["rpm"]) for r in rows])
    xs = common.crossings(common.campbell(-1.7, 0, 3600, 20, bin_path=BIN,
                                          geometry_args=GEOMETRY.cli), -1.7)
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
