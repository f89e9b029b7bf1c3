"""The packed FMU through fmpy: validity, communication steps, inputs, FMU state, logging,
and physics against independent answers."""
import csv
import io
import os
import shutil
import subprocess
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import BIN

W3000 = 3000 * np.pi / 30  # rad/s
# The Table 2 case as these tests pin it: with the engine-scale geometry, whose rub there is
# partial (about 7 % contact, f1 and f2 dominant). The default geometry's is full annular rub.
TABLE2 = {"lp.speed": W3000, "hp.speed": -1.7 * W3000,
          "model.geometry": "engine-scale-geometry.json"}


def test_validate(fmu):
    assert validate_fmu(fmu) == []


def test_every_real_parameter_and_input_declares_min_and_max(fmu):
    md = read_model_description(fmu)
    reals = [v for v in md.modelVariables if v.type == "Real" and v.causality in ("parameter", "input")]
    assert len(reals) > 40
    for v in reals:
        assert v.min is not None and v.max is not None, v.name
        lo, hi = float(v.min), float(v.max)
        assert lo <= float(v.start) <= hi, (v.name, lo, v.start, hi)
    by_name = {v.name: v for v in reals}
    assert float(by_name["damping.alpha"].max) == 1e3
    assert float(by_name["bearing[1].kxx"].max) == 1e10
    assert float(by_name["solver.step"].min) == 1e-6
    # Of the rest only the Integer parameter solver.modes declares one.
    others = [v for v in md.modelVariables if v not in reals and (v.min is not None or v.max is not None)]
    assert [(v.name, v.type, int(v.min), int(v.max), int(v.start)) for v in others] == [
        ("solver.modes", "Integer", 0, 200, 0)
    ]


def test_output_interval_does_not_change_the_trajectory(fmu):
    # 1e-4 and 1e-3 run the same internal step h = 1e-4 s (n = 1 and 10 sub-steps); 3.3e-4 is
    # not a multiple of solver.step and runs n = ceil(3.3) = 4 sub-steps of 8.25e-5 s. The
    # trajectories then differ by the integrator's discretisation error alone. For the forced
    # response that error is O((w h)^2) relative, with w = 2 pi 85 Hz (the HP line) and
    # h = 1e-4 s: (0.053)^2 = 2.9e-3; linear interpolation of the 1e-4 s reference adds
    # (w dt)^2 / 8 = 3.6e-4. Tolerance: 1 % of the peak amplitude, with rub and without.
    for rub in (False, True):
        runs = {
            dt: simulate_fmu(fmu, stop_time=0.5, output_interval=dt,
                             start_values={**TABLE2, "rub.enabled": rub},
                             output=["disc[1].ux", "rub.normal_force"])
            for dt in (1e-4, 3.3e-4, 1e-3)
        }
        ref = runs[1e-4]
        amp = np.max(np.abs(ref["disc[1].ux"]))
        for dt in (3.3e-4, 1e-3):
            r = runs[dt]
            assert r["time"][-1] == pytest.approx(0.5, abs=1e-12)
            x = np.interp(r["time"], ref["time"], ref["disc[1].ux"])
            err = np.max(np.abs(r["disc[1].ux"] - x)) / amp
            assert err < 0.01, (rub, dt, err)
        # Identical internal steps give identical results.
        x = ref["disc[1].ux"][::10]
        assert np.max(np.abs(runs[1e-3]["disc[1].ux"] - x)) < 1e-9 * amp


def test_speed_ramp_input(fmu):
    # Run-up 0 -> 3000 rev/min in 0.4 s, then constant; HP follows at -1.7.
    t = np.array([0.0, 0.4, 0.6])
    lp = np.array([0.0, W3000, W3000])
    signals = np.array(list(zip(t, lp, -1.7 * lp)),
                       dtype=[("time", np.float64), ("lp.speed", np.float64), ("hp.speed", np.float64)])
    r = simulate_fmu(fmu, stop_time=0.6, output_interval=1e-3, input=signals,
                     output=["lp.angle", "hp.angle", "disc[1].ux", "rub.normal_force"])
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    # The spool angle is the integral of the speed: 0.2 W t_ramp + W (t - t_ramp) at the end.
    expect = 0.5 * W3000 * 0.4 + W3000 * 0.2
    assert r["lp.angle"][-1] == pytest.approx(expect, rel=2e-3)
    assert r["hp.angle"][-1] == pytest.approx(-1.7 * expect, rel=2e-3)
    assert np.max(np.abs(r["disc[1].ux"])) > 1e-6


def _slave(fmu, name="slave"):
    md = read_model_description(fmu)
    unzipdir = extract(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, unzipdir


def test_fmu_state_round_trips_continue_exactly(fmu):
    s, vr, unzipdir = _slave(fmu)
    try:
        s.instantiate()
        s.setReal([vr["lp.speed"], vr["hp.speed"]], [TABLE2["lp.speed"], TABLE2["hp.speed"]])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        t, h = 0.0, 1e-3
        for _ in range(300):
            s.doStep(t, h)
            t += h
        state = s.getFMUstate()
        blob = s.serializeFMUstate(state)
        out = [vr["disc[1].ux"], vr["rub.normal_force"], vr["lp.node[3].rz"], vr["casing.node[2].ax"]]

        def run(t0):
            rec, tt = [], t0
            for _ in range(200):
                s.doStep(tt, h)
                tt += h
                rec.append(s.getReal(out))
            return rec

        first = run(t)
        s.setFMUstate(state)
        assert run(t) == first
        restored = s.deSerializeFMUstate(blob)
        s.setFMUstate(restored)
        assert run(t) == first
        # The rub really acts in this window, so the round trip covers contact.
        assert max(r[1] for r in first) > 0.0
        s.freeFMUstate(state)
        s.freeFMUstate(restored)
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)


def test_call_log_has_no_error(fmu):
    lines = []
    simulate_fmu(fmu, stop_time=0.05, output_interval=1e-3, start_values=TABLE2, fmi_call_logger=lines.append)
    assert any("fmi2DoStep" in line for line in lines)
    bad = [line for line in lines if "fmi2Error" in line or "fmi2Fatal" in line]
    assert bad == []


def _frequency_domain_disc1(rpm, eta):
    out = subprocess.run([BIN, "response", "--lp-rpm", repr(rpm), "--eta", repr(eta)],
                         check=True, capture_output=True, text=True).stdout
    for row in csv.DictReader(io.StringIO(out)):
        if row["structure"] == "lp" and row["node"] == "1":
            return float(row["amplitude_m"])
    raise AssertionError("no disc-1 row")


@pytest.mark.parametrize("rpm", [1000.0, 2000.0, 3000.0, 4500.0])
def test_steady_unbalance_response_matches_frequency_domain(fmu, rpm):
    # Rub off, from rest: after the transient has decayed, the peak whirl radius of disc 1 must
    # equal the frequency-domain solution of the same matrices (dual-rotor response). The
    # slowest mode decays like exp(-zeta w t) with zeta w >= 2.5 1/s, so after 3 s the start
    # transient is below 0.1 %; the last 0.6 s covers a whole period of the two-spool motion
    # (10 LP revolutions at 1000 rev/min).
    eta = -1.7
    w = rpm * np.pi / 30
    r = simulate_fmu(fmu, stop_time=3.6, output_interval=1e-4,
                     start_values={"lp.speed": w, "hp.speed": eta * w, "rub.enabled": False},
                     output=["disc[1].ux", "disc[1].uy"])
    tail = r["time"] >= 3.0
    radius = np.max(np.hypot(r["disc[1].ux"][tail], r["disc[1].uy"][tail]))
    expect = _frequency_domain_disc1(rpm, eta)
    assert radius == pytest.approx(expect, rel=0.01), (rpm, radius, expect)


def test_undamped_free_vibration_conserves_energy(fmu):
    # No damping anywhere, rub off: spin up briefly to excite the rotor, then stop both spools
    # and remove the unbalances (no gyroscopics, no forcing). Newmark's average acceleration
    # conserves the energy of an undamped linear system exactly (Hughes 2000, 9.3), so the
    # vibration energy must stay constant to rounding.
    s, vr, unzipdir = _slave(fmu, "energy")
    try:
        s.instantiate()
        zero = ["damping.alpha", "damping.beta"] + [f"bearing[{j}].c{a}{a}" for j in range(1, 7) for a in "xy"]
        s.setReal([vr[n] for n in zero], [0.0] * len(zero))
        s.setBoolean([vr["rub.enabled"]], [False])
        s.setReal([vr["lp.speed"], vr["hp.speed"]], [W3000, -1.7 * W3000])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        t, h = 0.0, 1e-3
        for _ in range(20):
            s.doStep(t, h)
            t += h
        # The unbalances go too: with the coupling on, an unbalance on a twisting disc exerts
        # forces even at rest (the system would no longer be linear).
        ub = [vr[f"disc[{k}].unbalance"] for k in range(1, 5)]
        s.setReal([vr["lp.speed"], vr["hp.speed"]] + ub, [0.0] * 6)
        energies = []
        for _ in range(500):
            s.doStep(t, h)
            t += h
            energies.append(s.getReal([vr["model.vibration_energy"]])[0])
        e = np.array(energies)
        assert e[0] > 1e-6
        assert np.max(np.abs(e - e[0])) / e[0] < 1e-9
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)


def _amplitude(x, dt, f):
    """Single-bin DFT amplitude of x at f (Hann window, amplitude-corrected)."""
    n = len(x)
    w = np.hanning(n)
    ph = np.exp(-2j * np.pi * f * dt * np.arange(n))
    return 2 * np.abs(np.sum((x - x.mean()) * w * ph)) / np.sum(w)


def test_table2_rub_gives_contact_finite_outputs_and_combination_frequencies(fmu):
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    r = simulate_fmu(fmu, stop_time=3.0, output_interval=1e-4,
                     start_values={**TABLE2, "solver.start_steady": True}, output=outputs)
    for name in outputs:
        assert np.all(np.isfinite(r[name].astype(float))), name
    assert np.any(r["rub.contact"])
    assert np.max(r["rub.normal_force"]) > 0
    # Spectrum of disc-1 ux over the last 2 s (the first second is discarded as transient),
    # 0.5 Hz resolution. f1 = 50 Hz (LP), f2 = 85 Hz (HP).
    x = r["disc[1].ux"][r["time"] >= 1.0]
    dt = 1e-4
    f1, f2 = 50.0, 85.0
    floor = np.median([_amplitude(x, dt, f) for f in np.arange(5.25, 300, 0.5)])
    for f in (f1, f2):
        assert _amplitude(x, dt, f) > 1000 * floor, f
    combos = {"f2-f1": f2 - f1, "2f1-f2": 2 * f1 - f2, "f1+f2": f1 + f2, "2f1": 2 * f1}
    strong = {k: _amplitude(x, dt, f) / floor for k, f in combos.items()}
    assert all(v > 10 for v in strong.values()), strong
