"""scripts/sweep: a tiny parameter study on a LocalCluster of 2 workers through the packed FMU.

One grid of three cases at LP 3000 rev/min, eta = -1.7 (the Table 2 case) on the engine-scale
geometry (--geometry engine-scale-geometry.json) with the clearances 1e-4 m (Table 2: partial rub,
bounded), 8e-6 m (runs away within a second: fmi2Discard) and -1e-5 m (the FMU rejects it:
fmi2Error), 1.25 s each with 0.25 s discarded, plus a second grid of one 0.5 s case at 2500
rev/min on the default geometry run into the same table. The engine-scale geometry is pinned
because a refused step needs a case that runs away: on the default geometry every case of the
default grid, 8 um at 3000 rev/min included, stays bounded (its Fig. 4 sweep is bounded too).
"""
import csv
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import sweep  # noqa: E402

SWEEP = os.path.join(ROOT, "scripts", "sweep")
GRID_A = ["--rpm", "3000", "--eta", "-1.7", "--clearance", "1e-4,8e-6,-1e-5", "--stop", "1.25",
          "--discard", "0.25", "--geometry", "engine-scale-geometry.json"]
GRID_B = ["--rpm", "2500", "--eta", "-1.7", "--clearance", "1e-4", "--stop", "0.5",
          "--discard", "0.1"]
ENGINE_SCALE = "model.geometry=engine-scale-geometry.json"
TABLE2 = (3000.0, -1.7, 1e-4, 1.25, 0.25, ENGINE_SCALE)
DIVERGES = (3000.0, -1.7, 8e-6, 1.25, 0.25, ENGINE_SCALE)
INVALID = (3000.0, -1.7, -1e-5, 1.25, 0.25, ENGINE_SCALE)
SHORT = (2500.0, -1.7, 1e-4, 0.5, 0.1, "")


def run_sweep(fmu, out, *args):
    p = subprocess.run([SWEEP, "--workers", "2", "--fmu", fmu, "--out", out, *args],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stderr


def rows_by_case(path):
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return rows, {sweep.key(r): r for r in rows}


@pytest.fixture(scope="module")
def swept(fmu, tmp_path_factory):
    out = str(tmp_path_factory.mktemp("sweep") / "table.csv")
    log_a = run_sweep(fmu, out, *GRID_A)
    log_b = run_sweep(fmu, out, *GRID_B)
    return out, log_a, log_b


def test_one_row_per_case_with_finite_summaries(swept):
    out, log_a, log_b = swept
    assert "3 cases: 0 ok and 0 failed already" in log_a and "3 to run" in log_a
    assert "1 cases: 0 ok and 0 failed already" in log_b and "1 to run" in log_b
    with open(out, newline="") as fh:
        assert next(csv.reader(fh)) == sweep.COLUMNS
    rows, by = rows_by_case(out)
    assert len(rows) == 4 and set(by) == {TABLE2, DIVERGES, INVALID, SHORT}
    for k, kept in ((TABLE2, 1.0), (SHORT, 0.4)):
        r = by[k]
        assert r["status"] == "ok" and r["message"] == ""
        v = {c: float(r[c]) if r[c] else math.nan for c in sweep.SUMMARY}
        # Fewer than three spectral maxima leave the third peak empty; everything else is set.
        assert all(math.isfinite(x) for c, x in v.items() if not c.startswith("peak3")), r
        assert 0 < v["disc1_rms_m"] <= v["disc1_peak_m"] < 1e-3
        assert 0 < v["casing_peak_m"] < v["disc1_peak_m"]
        assert 0 <= v["contact_fraction"] <= 1
        assert v["f1_hz"] == k[0] / 60 and v["f2_hz"] == pytest.approx(1.7 * k[0] / 60)
        # The 1x lines of the two spools are the two largest peaks of the disc-1 spectrum
        # (bins of 1 / kept Hz) and the line amplitudes read them.
        f1, f2 = v["f1_hz"], v["f2_hz"]
        assert sorted((v["peak1_hz"], v["peak2_hz"])) == pytest.approx([f1, f2], abs=1 / kept)
        assert {v["amp_f1_m"], v["amp_f2_m"]} == {v["peak1_m"], v["peak2_m"]}
        assert v["peak1_m"] >= v["peak2_m"] > 0
        assert not v["peak3_m"] >= v["peak2_m"]  # smaller, or absent (nan)
        assert max(v["amp_f2-f1_m"], v["amp_2f1-f2_m"], v["amp_f1+f2_m"]) < v["peak2_m"]
        assert 0 < float(r["cpu_s"]) <= float(r["wall_s"]) and r["worker"] and r["finished_utc"]
    # The Table 2 case on the engine-scale geometry rubs, with friction mu = 0.3 fully sliding at
    # the force peak; at 2500 rev/min on the default geometry disc 1 stays clear of the casing
    # (linear whirl below the clearance).
    v = {c: float(by[TABLE2][c]) for c in sweep.SUMMARY}
    assert 0.02 < v["contact_fraction"] < 0.2 and v["normal_force_peak_n"] > 10
    assert v["friction_force_peak_n"] == pytest.approx(0.3 * v["normal_force_peak_n"], rel=0.02)
    assert v["peak3_hz"] == pytest.approx(100, abs=1)  # 2 f1, a harmonic the rub creates
    short = by[SHORT]
    assert float(short["contact_fraction"]) == 0 and float(short["normal_force_peak_n"]) == 0


def test_failed_cases_are_rows_with_the_fmus_message(swept):
    _, by = rows_by_case(swept[0])
    div, bad = by[DIVERGES], by[INVALID]
    assert div["status"] == "discard", div
    assert bad["status"] == "error", bad
    # The messages are the FMU's own log text (fmpy's exception alone says only "status 2/3").
    assert "clearance" in bad["message"] and "-1e-5" in bad["message"].replace("-1e-05", "-1e-5")
    assert "penetration reached" in div["message"] and "`rub.stiffness`" in div["message"], div["message"]
    for r in (div, bad):
        assert all(r[c] == "" for c in sweep.SUMMARY), r
        assert r["finished_utc"]


def test_rerun_skips_finished_cases(swept, fmu):
    out = swept[0]
    before = open(out, "rb").read()
    mtime = os.stat(out).st_mtime_ns
    log = run_sweep(fmu, out, *GRID_A)
    assert "3 cases: 1 ok and 2 failed already" in log and "0 to run" in log
    assert "sweep: ran" not in log  # no cluster started, nothing submitted
    assert open(out, "rb").read() == before and os.stat(out).st_mtime_ns == mtime
    # --retry-failed reruns only the two failed cases: they fail again the same way, the ok
    # rows are untouched, and the table still has one row per case.
    _, old = rows_by_case(out)
    log = run_sweep(fmu, out, *GRID_A, "--retry-failed")
    assert "2 to run" in log and "ran 2 cases (0 ok, 2 failed)" in log
    rows, new = rows_by_case(out)
    assert len(rows) == 4
    for k in (TABLE2, SHORT):
        assert new[k] == old[k]
    for k in (DIVERGES, INVALID):
        assert new[k]["finished_utc"] > old[k]["finished_utc"]
        assert (new[k]["status"], new[k]["message"]) == (old[k]["status"], old[k]["message"])


def test_case_identical_to_a_direct_fmpy_run(swept, fmu):
    _, by = rows_by_case(swept[0])
    rpm, eta, c, stop, discard, _ = SHORT
    w = rpm * np.pi / 30
    r = simulate_fmu(fmu, stop_time=stop, output_interval=1e-4, output=sweep.OUTPUTS,
                     start_values={"lp.speed": w, "hp.speed": eta * w, "rub.clearance": c,
                                   "solver.start_steady": True})
    mine = sweep.summarize(r, rpm, eta, discard)
    row = by[SHORT]
    # Bit for bit: the table holds the shortest text that reads back as each float (repr), so
    # equal text is equal floats (an empty cell: nan, no third spectral peak).
    assert {k: row[k] for k in sweep.SUMMARY} == {k: sweep.fmt(x) for k, x in mine.items()}
    # And the summary means what its columns say, computed here from the raw outputs.
    keep = r["time"] >= discard - 1e-9
    radius = np.hypot(r["disc[1].ux"][keep], r["disc[1].uy"][keep])
    assert float(row["disc1_peak_m"]) == radius.max()
    assert float(row["disc1_rms_m"]) == pytest.approx(np.sqrt(np.mean(radius ** 2)), rel=1e-12)
    assert float(row["contact_fraction"]) == np.count_nonzero(r["rub.contact"][keep]) / keep.sum()
    assert float(row["normal_force_rms_n"]) == pytest.approx(
        np.sqrt(np.mean(r["rub.normal_force"][keep] ** 2)), rel=1e-12)


def test_grid_options_and_dry_run(tmp_path):
    assert sweep.parse_values("2000:4000:500") == [2000, 2500, 3000, 3500, 4000]
    assert sweep.parse_values("-1.9:-1.5:0.1") == [-1.9, -1.8, -1.7, -1.6, -1.5]
    assert sweep.parse_values("1e-4,8e-6,1e-4") == [1e-4, 8e-6]
    with pytest.raises(ValueError):
        sweep.parse_values("4000:2000:500")
    p = subprocess.run([SWEEP, "--dry-run", "--rpm", "2000:4000:500", "--eta", "-1.7,1.7",
                        "--clearance", "1e-4,8e-6", "--stop", "2", "--discard", "1",
                        "--out", str(tmp_path / "t.csv")], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0] == "lp_rpm,eta,clearance_m,stop_s,discard_s,settings,in_table"
    assert len(lines) == 1 + 5 * 2 * 2 and lines[1] == "2000.0,-1.7,0.0001,2.0,1.0,,"
    assert not (tmp_path / "t.csv").exists()


def test_settings_are_part_of_a_case(tmp_path, fmu):
    """--geometry and --set give every case further start values, written sorted into the
    `settings` column: the same grid with other settings is other cases; names and types are
    checked against the FMU before anything runs."""
    assert sweep.settings_text(["rub.friction=0.2", "model.geometry=a.json", "rub.friction=0.25"]) \
        == "model.geometry=a.json;rub.friction=0.25"
    assert sweep.settings_values("model.geometry=a.json;rub.enabled=false;rub.friction=0.2") == \
        {"model.geometry": "a.json", "rub.enabled": False, "rub.friction": 0.2}
    assert sweep.geometry_value("engine-scale-geometry.json") == "engine-scale-geometry.json"
    a = sweep.grid([3000.0], [-1.7], [1e-4], 1.0, 0.5)[0]
    b = sweep.grid([3000.0], [-1.7], [1e-4], 1.0, 0.5, ENGINE_SCALE)[0]
    assert sweep.key(a) != sweep.key(b)
    assert sweep.start_values(b) == {"model.geometry": "engine-scale-geometry.json",
                                     "solver.start_steady": True, "rub.clearance": 1e-4}
    p = subprocess.run([SWEEP, "--dry-run", "--rpm", "3000", "--eta", "-1.7", "--clearance",
                        "1e-4", "--geometry", "engine-scale-geometry.json", "--set",
                        "rub.friction=0.2", "--fmu", fmu, "--out", str(tmp_path / "t.csv")],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.splitlines()[1] == \
        f"3000.0,-1.7,0.0001,2.0,1.0,{ENGINE_SCALE};rub.friction=0.2,"
    for bad, says in ((["--set", "no.such=1"], "not a parameter or input"),
                      (["--set", "rub.enabled=3"], "give true or false"),
                      (["--set", "rub.friction=high"], "give a number"),
                      (["--set", "rub.clearance=1e-5"], "set by the grid"),
                      (["--geometry", "no-such-geometry.json"], "no such geometry")):
        p = subprocess.run([SWEEP, "--dry-run", "--fmu", fmu, "--out", str(tmp_path / "t.csv"),
                            *bad], capture_output=True, text=True)
        assert p.returncode == 2 and says in p.stderr, (bad, p.stderr)


def test_a_row_cut_short_is_dropped_and_rerun(tmp_path):
    path = str(tmp_path / "t.csv")
    case = sweep.grid([3000.0], [-1.7], [1e-4, 2e-4], 1.0, 0.5)
    t = sweep.Table(path)
    t.add(dict(case[0], status="error", message="x"))
    t.close()
    with open(path, "a") as fh:
        fh.write("3000.0,-1.7,0.0002,1.0,0.5,,o")  # an interrupted write: no newline
    todo, ok, failed = sweep.plan(case, path, retry_failed=False)
    assert todo == [case[1]] and ok == [] and failed == [case[0]]
    assert open(path).read().endswith("x,,,,\n")
