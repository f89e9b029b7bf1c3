"""Shared helpers for the figure scripts of scripts/paper/.

- simulate(): one case through the packed FMU with fmpy (LP speed from rev/min, HP = eta * LP,
  optional extra start values, 1e-4 s output interval).
- spectrum(): single-sided Hann-windowed amplitude spectrum (amplitude-corrected: a sinusoid of
  amplitude A reads A at its bin).
- campbell() / crossings(): the Campbell diagram from the `dual-rotor campbell` tool and the
  speeds at which a spool line crosses a natural frequency of the whirl it excites.
- pmap(): parallel map over cases with concurrent.futures.ProcessPoolExecutor and a text
  progress bar on stderr; an exception in a case is returned as {"error": message}, it does not
  stop the other cases.
"""
import argparse
import concurrent.futures as cf
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FMU = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "fmu",
                   "DualRotorCasing.fmu")
BIN = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "release",
                   "dual-rotor")
DEFAULT_OUT = os.path.join(ROOT, "out", "paper")
DT = 1e-4
R_DISC = 0.2331  # m, rim radius of disc 1 (paper, Table 2)
UM = 1e6

OUTPUTS = ["disc[1].ux", "disc[1].uy", "disc[1].rz", "disc[3].rz", "casing.node[2].ux",
           "casing.node[2].uy", "casing.node[2].ax", "casing.node[2].ay", "rub.normal_force",
           "rub.friction_force", "rub.penetration", "rub.contact"]


def parser(doc, **defaults):
    """Argument parser with --out and --fmu (plus per-script options added by the caller)."""
    ap = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="output directory (default out/paper/)")
    ap.add_argument("--fmu", default=FMU, help="path of DualRotorCasing.fmu")
    ap.add_argument("--clearance", type=float, default=None,
                    help="rub clearance c in m (default: the FMU's, 1e-4 m as in Table 2)")
    return ap


def clearance_text(a):
    """'c = 100 um' (the default) or the --clearance given, for titles."""
    c = getattr(a, "clearance", None)
    return f"c = {(1e-4 if c is None else c) * 1e6:g} um"


def start(a, **extra):
    """Start values shared by the figure scripts: the linear steady state as initial condition,
    the --clearance option if given, and any extra name=value pairs."""
    sv = {"solver.start_steady": True}
    if getattr(a, "clearance", None) is not None:
        sv["rub.clearance"] = a.clearance
    sv.update(extra)
    return sv


def speeds(rpm, eta):
    w = rpm * np.pi / 30.0
    return w, eta * w


class FMUFailure(RuntimeError):
    """The FMU refused a step or reported an error. str() is the first message the FMU logged
    with status >= 2; `status` is that message's FMI status (2 discard, 3 error, 4 fatal)."""

    def __init__(self, status, message):
        super().__init__(message)
        self.status = status


def simulate(rpm, eta, stop=3.0, start_values=None, outputs=OUTPUTS, fmu=FMU, dt=DT):
    """Simulate one case; returns fmpy's structured result array (field 'time' + outputs).

    If the FMU refuses a step (fmi2Discard: the response diverged) or reports an error, the
    exception raised is an FMUFailure carrying the FMU's own message and status, not only
    fmpy's status code."""
    from fmpy import simulate_fmu
    w_lp, w_hp = speeds(rpm, eta)
    sv = {"lp.speed": w_lp, "hp.speed": w_hp}
    if start_values:
        sv.update(start_values)
    problems = []

    def logger(_env, _name, status, _category, message):
        if status >= 2:  # fmi2Discard, fmi2Error, fmi2Fatal
            problems.append((status, message.decode(errors="replace")
                             if isinstance(message, bytes) else str(message)))

    try:
        return simulate_fmu(fmu, stop_time=stop, output_interval=dt, start_values=sv,
                            output=list(outputs), debug_logging=True, logger=logger)
    except Exception as e:
        if problems:  # the first is the cause: fmpy steps on after a discard, which errors
            raise FMUFailure(*problems[0]) from e
        raise


def steady(r, discard):
    """Columns of r after the transient (time >= discard) as a dict of float arrays."""
    keep = r["time"] >= discard - 1e-9
    return {n: np.asarray(r[n][keep], dtype=float) for n in r.dtype.names}


def spectrum(x, dt=DT):
    """Hann-windowed single-sided amplitude spectrum over all samples of x (mean removed).

    Returns (freq_hz, amplitude); resolution 1 / (len(x) * dt)."""
    x = np.asarray(x, dtype=float)
    win = np.hanning(len(x))
    amp = 2.0 * np.abs(np.fft.rfft((x - x.mean()) * win)) / np.sum(win)
    return np.fft.rfftfreq(len(x), dt), amp


def line_amplitude(f, A, fl):
    """Amplitude of a spectral line at fl: the largest bin within one bin of fl (the Hann main
    lobe is +-2 bins wide, so a line between two bins is still read at its peak)."""
    i = int(round(fl / f[1]))
    return float(A[max(i - 1, 0):i + 2].max())


def freq_lines(rpm, eta):
    """Characteristic frequencies (Hz) of the paper: f1 LP, f2 HP and their combinations."""
    f1, f2 = rpm / 60.0, abs(eta) * rpm / 60.0
    return {"f1": f1, "f2": f2, "f2-f1": f2 - f1, "f2/2": f2 / 2, "2f1-f2": abs(2 * f1 - f2),
            "2f1": 2 * f1, "f1+f2": f1 + f2, "2f2": 2 * f2}


def campbell(eta, rpm_from, rpm_to, rpm_step, modes=12, bin_path=BIN):
    """Rows of `dual-rotor campbell` as dicts (lp_rpm, mode, frequency_hz as floats/ints)."""
    import csv
    import io
    import subprocess
    out = subprocess.run([bin_path, "campbell", "--eta", str(eta), "--rpm-from", str(rpm_from),
                          "--rpm-to", str(rpm_to), "--rpm-step", str(rpm_step), "--modes",
                          str(modes)], check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    for r in rows:
        r["lp_rpm"] = float(r["lp_rpm"])
        r["mode"] = int(r["mode"])
        r["frequency_hz"] = float(r["frequency_hz"])
    return rows


def crossings(rows, eta, lateral_modes=4):
    """Speeds (rev/min) where f1 = n/60 or f2 = |eta| n/60 crosses a lateral natural frequency.

    An unbalance on a spool whirls with that spool, so f1 excites the modes whirling forward
    (relative to the LP spin, as the modes are labelled) and f2 those whirling with the HP:
    forward if eta > 0, backward if eta < 0. Within one whirl direction the lateral modes are
    numbered by frequency at each speed (the k-th forward mode, ...), the first `lateral_modes`
    of each are tracked, and a crossing is located by linear interpolation of (f_mode - f_line)
    between two speeds of the diagram. Returns a list of dicts line, whirl, k, rpm, frequency_hz.
    """
    rpms = sorted({r["lp_rpm"] for r in rows})
    out = []
    for line, factor, whirl in (("f1", 1.0, "forward"),
                                ("f2", abs(eta), "forward" if eta > 0 else "backward")):
        table = []
        for n in rpms:
            fs = sorted(r["frequency_hz"] for r in rows
                        if r["lp_rpm"] == n and r["type"] == "lateral" and r["whirl"] == whirl)
            table.append(fs[:lateral_modes])
        depth = min(len(fs) for fs in table)
        for k in range(depth):
            g = [fs[k] - factor * n / 60.0 for n, fs in zip(rpms, table)]
            for i in range(len(rpms) - 1):
                if g[i] > 0 >= g[i + 1]:
                    n = rpms[i] + (rpms[i + 1] - rpms[i]) * g[i] / (g[i] - g[i + 1])
                    out.append({"line": line, "whirl": whirl, "k": k + 1, "rpm": n,
                                "frequency_hz": factor * n / 60.0})
    return out


def onsets(t, contact):
    """Times at which the contact flag turns true."""
    c = np.asarray(contact).astype(int)
    return t[1:][np.diff(c) > 0]


def progress(done, total, t0, width=40, label=""):
    frac = done / total if total else 1.0
    n = int(round(width * frac))
    el = time.time() - t0
    sys.stderr.write(f"\r{label}[{'#' * n}{'.' * (width - n)}] {done}/{total} {el:6.1f} s")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def _guarded(fn_arg):
    fn, arg = fn_arg
    try:
        return fn(arg)
    except Exception as e:  # noqa: BLE001 - any failure of one case is recorded, not raised
        return {"error": f"{type(e).__name__}: {e}".strip()}


def pmap(fn, cases, workers=None, label=""):
    """Map fn over cases in worker processes (results in input order), progress bar on stderr.

    fn must be a module-level function; a case that raises comes back as {"error": message}."""
    cases = list(cases)
    workers = workers or os.cpu_count() or 1
    results = [None] * len(cases)
    t0 = time.time()
    progress(0, len(cases), t0, label=label)
    with cf.ProcessPoolExecutor(max_workers=workers) as ex:
        futs = {ex.submit(_guarded, (fn, c)): i for i, c in enumerate(cases)}
        for k, f in enumerate(cf.as_completed(futs), 1):
            results[futs[f]] = f.result()
            progress(k, len(cases), t0, label=label)
    return results


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p


def save_csv(path, cols):
    """Write a dict name -> 1-D array as CSV with a header line."""
    names = list(cols)
    np.savetxt(path, np.column_stack([np.asarray(cols[n], dtype=float) for n in names]),
               delimiter=",", header=",".join(names), comments="")


def mark_lines(ax, lines, fmax):
    ymax = ax.get_ylim()[1]
    for name, f in lines.items():
        if 0 < f <= fmax:
            ax.axvline(f, color="0.6", ls=":", lw=0.8)
            ax.text(f, ymax, name, rotation=90, va="top", ha="right", fontsize=7)


def spec_plot(ax, f, A, *args, **kw):
    """semilogy of a spectrum; linear axis (and a note) if the signal is identically zero."""
    if np.any(A > 0):
        ax.semilogy(f, A, *args, **kw)
    else:
        ax.plot(f, A, *args, **kw)
        ax.text(0.5, 0.92, f"{kw.get('label', 'signal')} identically zero", transform=ax.transAxes,
                ha="center", va="top", fontsize=8)
