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
- geometry(): which geometry a script runs. Every figure script takes --geometry: omitted, the
  FMU's default geometry (its `model.geometry` start value, data/default-geometry.json); else a
  geometry file's path, or the name of a geometry the FMU ships as a resource
  (e.g. engine-scale-geometry.json, found in data/ for the `dual-rotor` tool). The FMU gets the
  file's absolute path as `model.geometry`, the tool `--geometry`; the rim radius R_d and the
  other geometry facts the scripts need are read from the same file.
- TABLE2: the paper's Table 2 rub and unbalance parameters, set explicitly in every run so that a
  geometry file's own rub section does not change the case.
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
DATA = os.path.join(ROOT, "data")
DEFAULT_GEOMETRY = os.path.join(DATA, "default-geometry.json")
DT = 1e-4
R_DISC = 0.2331  # m, rim radius of disc 1 (paper, Table 2)
UM = 1e6
TABLE2 = {
    "rub.enabled": True, "rub.clearance": 1e-4, "rub.casing_offset_x": 8e-5,
    "rub.casing_offset_y": 0.0, "rub.stiffness": 8e6, "rub.friction": 0.3,
    "disc[1].unbalance": 156e-6, "disc[2].unbalance": 156e-6, "disc[3].unbalance": 156e-6,
    "disc[4].unbalance": 156e-6,
}

OUTPUTS = ["disc[1].ux", "disc[1].uy", "disc[1].rz", "disc[3].rz", "casing.node[2].ux",
           "casing.node[2].uy", "casing.node[2].ax", "casing.node[2].ay", "rub.normal_force",
           "rub.friction_force", "rub.penetration", "rub.contact"]


def parser(doc, **defaults):
    """Argument parser with --out and --fmu (plus per-script options added by the caller)."""
    ap = argparse.ArgumentParser(description=doc.strip().splitlines()[0])
    ap.add_argument("--out", default=DEFAULT_OUT, help="output directory (default out/paper/)")
    ap.add_argument("--fmu", default=FMU, help="path of DualRotorCasing.fmu")
    ap.add_argument("--clearance", type=float, default=None,
                    help="rub clearance c in m (default 1e-4 m as in Table 2)")
    ap.add_argument("--geometry", default=None,
                    help="geometry file, or the name of a geometry shipped in data/ "
                         "(default: the FMU's default geometry)")
    return ap


class Geometry:
    """The geometry a script runs: `path` the JSON file (absolute), `fmu_value` what goes into
    `model.geometry` (None: leave the FMU's default), `cli` the `--geometry` arguments of the
    `dual-rotor` tool, `name` for titles, `data` the parsed file, `disc_radius` R_d of the rub
    disc."""

    def __init__(self, spec=None):
        import json
        if spec is None:
            self.path, self.fmu_value, self.name = DEFAULT_GEOMETRY, None, "default geometry"
        else:
            path = spec if os.path.exists(spec) else os.path.join(DATA, spec)
            if not os.path.exists(path):
                raise SystemExit(f"geometry {spec!r}: no such file (nor data/{spec})")
            self.path = os.path.abspath(path)
            self.fmu_value = self.path
            self.name = os.path.basename(self.path)
        if self.fmu_value is not None:
            check_geometry(self.path)
        with open(self.path) as fh:
            self.data = json.load(fh)
        self.cli = [] if self.fmu_value is None else ["--geometry", self.path]
        self.disc_radius = float(self.data.get("rub", {}).get("disc_radius_m", R_DISC))

    def start_values(self):
        return {} if self.fmu_value is None else {"model.geometry": self.fmu_value}


def check_geometry(path, bin_path=BIN):
    """Refuse (SystemExit with the loader's message) a geometry file the model's own loader
    refuses: a field out of range, or a body that cannot exist (a disc beyond its physical
    bounds, a rub radius other than the rub disc's outer radius, a casing bore that does not
    enclose the rub disc; src/model/bounds.rs). The file goes through `dual-rotor modal
    --geometry FILE --modes 1`, so Python never reads a geometry the FMU and the tool would
    refuse."""
    import subprocess
    if not os.path.exists(bin_path):
        raise SystemExit(f"{bin_path}: not built (cargo build --release --bin dual-rotor); "
                         "it checks the geometry file")
    r = subprocess.run([bin_path, "modal", "--geometry", path, "--modes", "1"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"geometry {path}: {r.stderr.strip()}")


def geometry(a):
    """The Geometry of the parsed arguments (its --geometry option)."""
    return Geometry(getattr(a, "geometry", None))


def clearance_text(a):
    """'default geometry, c = 100 um' (the geometry and the clearance run), for titles."""
    c = getattr(a, "clearance", None)
    return f"{geometry(a).name}, c = {(1e-4 if c is None else c) * 1e6:g} um"


def start(a, **extra):
    """Start values shared by the figure scripts: the --geometry option, the linear steady state
    as initial condition, the Table 2 parameters (with --clearance if given), and any extra
    name=value pairs."""
    sv = {**geometry(a).start_values(), "solver.start_steady": True, **TABLE2}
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
                            output=list(outputs), debug_logging=True, logger=logger,
                            model_description=model_description(fmu))
    except Exception as e:
        if problems:  # the first is the cause: fmpy steps on after a discard, which errors
            raise FMUFailure(*problems[0]) from e
        raise


_MODEL_DESCRIPTIONS = {}


def model_description(fmu):
    """fmpy's model description of an FMU file or extracted directory, read once per process
    (parsing it costs about as much as a short simulation)."""
    from fmpy import read_model_description
    key = os.path.abspath(fmu)
    if key not in _MODEL_DESCRIPTIONS:
        _MODEL_DESCRIPTIONS[key] = read_model_description(fmu)
    return _MODEL_DESCRIPTIONS[key]


def extracted(fmu):
    """A context manager: the FMU unzipped once into a temporary directory (its path), for the
    cases of a script to share; removed afterwards."""
    import contextlib
    import shutil

    from fmpy import extract

    @contextlib.contextmanager
    def cm():
        d = extract(fmu)
        try:
            yield d
        finally:
            shutil.rmtree(d, ignore_errors=True)
    return cm()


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


def campbell(eta, rpm_from, rpm_to, rpm_step, modes=12, bin_path=BIN, geometry_args=()):
    """Rows of `dual-rotor campbell` as dicts (lp_rpm, mode, frequency_hz as floats/ints);
    geometry_args: Geometry.cli (empty: the tool's default geometry)."""
    import csv
    import io
    import subprocess
    out = subprocess.run([bin_path, "campbell", *geometry_args, "--eta", str(eta),
                          "--rpm-from", str(rpm_from),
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


def spectral_lines(x, named, n=4, dt=DT, fmin=1.0, fmax=400.0, rel=0.01):
    """The n strongest spectral lines of x in (fmin, fmax) Hz: local maxima of the Hann spectrum
    above rel x the largest, strongest first, as dicts hz, amplitude, name (the entry of `named`,
    a dict name -> Hz, within two bins of the line, else None). Empty if x is identically
    constant."""
    f, A = spectrum(x, dt)
    band = np.flatnonzero((f > fmin) & (f < fmax))
    if band.size < 3 or not np.any(A[band] > 0):
        return []
    a = A[band]
    peaks = [i for i in range(1, len(a) - 1) if a[i] >= a[i - 1] and a[i] > a[i + 1]
             and a[i] >= rel * a.max()]
    peaks.sort(key=lambda i: -a[i])
    out = []
    for i in peaks[:n]:
        hz = float(f[band[i]])
        near = [(abs(v - hz), k) for k, v in named.items() if abs(v - hz) <= 2 * f[1]]
        out.append({"hz": hz, "amplitude": float(a[i]), "name": min(near)[1] if near else None})
    return out


def lines_text(lines, scale=1e6, unit="urad"):
    """'26.0 Hz (f2-f1) 12.3 urad, 85.0 Hz (f2) 4.1 urad' for spectral_lines() output."""
    return ", ".join(f"{x['hz']:.1f} Hz{' (' + x['name'] + ')' if x['name'] else ''} "
                     f"{x['amplitude'] * scale:.3g} {unit}" for x in lines) or "none (zero)"
