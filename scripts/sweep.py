"""Parameter study through the packed FMU on a Dask cluster: LP speeds x speed ratios
eta = HP/LP x rub clearances, one summary row per case in one CSV table.

Run it as scripts/sweep (which sets up the venv and the FMU first); scripts/sweep --help lists
the options. Each case is one fmpy simulation from the linear steady state
(solver.start_steady = true) at a 1e-4 s communication step; the first --discard seconds are
dropped as transient and the rest is summarised (see summarize()). Every other parameter is the
FMU's default (the default geometry, data/default-geometry.json, and Table 2's rub values) unless
given with --geometry NAME (a geometry the FMU ships, e.g. engine-scale-geometry.json, or a file's
path) or --set NAME=VALUE (any parameter or input start value of the FMU, repeatable); these are
the case's `settings`, part of its identity.

Default grid, LP 2000, 3000, 4000 rev/min x eta = -1.7, +1.7 x c = 100 um, 8 um on the default
geometry: 2000 rev/min lies below point B (the LP line's first forward resonance, 2374 rev/min),
3000 rev/min is the Table 2 case (full annular rub at eta = -1.7) and 4000 rev/min lies just
below the LP line's crossing of the second forward mode (4068 rev/min; marginal rub at
eta = -1.7, partial at +1.7); the 8 um clearance shows how the rub grows as the gap closes
(the README's "Parameter sweeps" says what the default grid gives).

Default time, 2 s simulated with the first 1 s discarded (as scripts/paper/fig4_cascade.py):
starting from the steady unbalance response only the rub-induced disturbance has to settle, and
the slowest mode decays at least like exp(-2.5 t), below 10 % by 1 s. The remaining 1 s
(10 000 samples) is Hann-windowed and transformed in one FFT: 1 Hz resolution (Hann main lobe
+-2 Hz). A line's amplitude is the largest bin within one bin of its frequency, so a line
between two bins loses at most the Hann scalloping loss (15 %).

The table is written row by row as results arrive (flushed after each), so an interrupted sweep
loses only the cases still running. A case is identified by (lp_rpm, eta, clearance_m, stop_s,
discard_s, settings); running again into the same table skips every case already in it, ok or failed
(--retry-failed redoes the failed ones). Failed cases are rows too: status `discard` (the FMU
refused a step, fmi2Discard: the response ran away), `error` (the FMU reported an error, for
example for an invalid parameter value) or `exception` (anything else, for instance a worker
that died), with the FMU's own message (from a logger callback with debug_logging, messages of
status >= 2) or the exception's text in `message`.
"""
import argparse
import csv
import math
import os
import signal
import socket
import sys
import time
from datetime import datetime, timezone

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "paper"))
import common  # noqa: E402

DEFAULT_OUT = os.path.join(common.ROOT, "out", "sweep.csv")
DEFAULT_GRID = {"rpm": "2000:4000:1000", "eta": "-1.7,1.7", "clearance": "1e-4,8e-6"}
OUTPUTS = ["disc[1].ux", "disc[1].uy", "casing.node[2].ux", "casing.node[2].uy",
           "rub.normal_force", "rub.friction_force", "rub.contact"]
LINES = ("f1", "f2", "f2-f1", "2f1-f2", "f1+f2")
N_PEAKS = 3

NUMERIC_KEY = ["lp_rpm", "eta", "clearance_m", "stop_s", "discard_s"]
KEY = NUMERIC_KEY + ["settings"]
SUMMARY = (["disc1_peak_m", "disc1_rms_m", "casing_peak_m", "normal_force_peak_n",
            "normal_force_rms_n", "friction_force_peak_n", "contact_fraction"]
           + [f"peak{i}_{u}" for i in range(1, N_PEAKS + 1) for u in ("hz", "m")]
           + ["f1_hz", "f2_hz"] + [f"amp_{k}_m" for k in LINES])
COLUMNS = KEY + ["status"] + SUMMARY + ["message", "wall_s", "cpu_s", "worker", "finished_utc"]
FAILED = ("discard", "error", "exception")
FMI_STATUS = {2: "discard", 3: "error", 4: "error"}  # fmi2Fatal reads as error


# -- the grid ---------------------------------------------------------------------------------

def parse_values(text):
    """'2000:4000:500' (inclusive range), '-1.7,1.7' (list) or a mix: '1e-4,2e-5:4e-5:1e-5'.

    Values are rounded to 12 significant digits so that a range's steps land on the numbers
    one would type (0.1 * 3 reads 0.3)."""
    out = []
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        parts = item.split(":")
        if len(parts) == 1:
            out.append(float(parts[0]))
        elif len(parts) == 3:
            a, b, s = (float(p) for p in parts)
            if s <= 0 or b < a:
                raise ValueError(f"range {item!r}: need start <= stop and step > 0")
            n = int(math.floor((b - a) / s + 1e-9))
            out.extend(float(f"{a + i * s:.12g}") for i in range(n + 1))
        else:
            raise ValueError(f"{item!r}: expected a number or start:stop:step")
    if not out:
        raise ValueError(f"{text!r}: no values")
    if any(not math.isfinite(v) for v in out):
        raise ValueError(f"{text!r}: values must be finite")
    return list(dict.fromkeys(out))  # unique, in order


def grid(rpms, etas, clearances, stop, discard, settings=""):
    """The cases, LP speed outermost: a list of dicts with the KEY fields (settings: the text
    of settings_text())."""
    return [dict(zip(KEY, (n, e, c, float(stop), float(discard), settings)))
            for n in rpms for e in etas for c in clearances]


def key(row):
    return tuple(float(row[k]) for k in NUMERIC_KEY) + (row.get("settings") or "",)


# -- settings: further start values of every case ---------------------------------------------

class SettingError(ValueError):
    """A --set or --geometry the sweep cannot pass on: `item` as given, `reason` why."""

    def __init__(self, item, reason):
        super().__init__(f"{item!r}: {reason}")
        self.item, self.reason = item, reason


def geometry_value(spec):
    """What --geometry SPEC puts into `model.geometry`: the name of a geometry the FMU ships
    (data/ holds them: the FMU finds the name in its resources, on every worker) as given, else
    an existing file's absolute path."""
    if os.sep not in spec and os.path.isfile(os.path.join(common.DATA, spec)):
        return spec
    if os.path.isfile(spec):
        return os.path.abspath(spec)
    raise SettingError(spec, f"no such geometry file, nor a shipped one (data/{spec})")


def settings_text(items):
    """'NAME=VALUE' items as the case's settings text: sorted by name, ';'-separated, each name
    once (the last given wins), so that the same settings always read the same."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        name, value = name.strip(), value.strip()
        if not sep or not name:
            raise SettingError(item, "expected NAME=VALUE")
        if ";" in item:
            raise SettingError(item, "';' separates settings in the table; it cannot be in one")
        if name in ("lp.speed", "hp.speed", "rub.clearance", "solver.start_steady"):
            raise SettingError(item, "set by the grid itself (--rpm, --eta, --clearance)")
        out[name] = value
    return ";".join(f"{n}={out[n]}" for n in sorted(out))


def parse_setting(value):
    """A setting's text as an FMU start value: true/false a Boolean, a number a Real (fmpy
    converts it for an Integer variable), anything else a String."""
    low = value.lower()
    if low in ("true", "false"):
        return low == "true"
    try:
        return float(value)
    except ValueError:
        return value


def settings_values(text):
    """The settings text back as {name: start value}."""
    return {n: parse_setting(v) for n, _, v in (i.partition("=") for i in text.split(";") if i)}


def check_settings(text, fmu):
    """Every setting names a parameter or input of the FMU, of a type its value can be: fail
    early, before a cluster starts, rather than with one error row per case."""
    from fmpy import read_model_description
    variables = {v.name: v for v in read_model_description(fmu).modelVariables}
    for item in text.split(";"):
        name, _, raw = item.partition("=")
        value = parse_setting(raw)
        v = variables.get(name)
        if v is None or v.causality not in ("parameter", "input"):
            raise SettingError(item, "not a parameter or input of the FMU")
        if v.type == "Boolean" and not isinstance(value, bool):
            raise SettingError(item, f"{name} is a Boolean: give true or false")
        if v.type in ("Real", "Integer") and (isinstance(value, bool)
                                              or not isinstance(value, float)):
            raise SettingError(item, f"{name} is a {v.type}: give a number")


# -- one case ---------------------------------------------------------------------------------

def spectral_peaks(f, A, n=N_PEAKS):
    """The n largest local maxima of the amplitude spectrum above 0 Hz, largest first, as
    (frequency, amplitude) pairs (a line's Hann side bins are not maxima, so each line counts
    once); padded with (nan, nan) if there are fewer."""
    i = np.arange(1, len(A) - 1)
    i = i[(A[i] > A[i - 1]) & (A[i] >= A[i + 1])]
    i = i[np.argsort(-A[i], kind="stable")][:n]
    pairs = [(float(f[j]), float(A[j])) for j in i]
    return pairs + [(math.nan, math.nan)] * (n - len(pairs))


def summarize(r, rpm, eta, discard, dt=common.DT):
    """Summary of one simulated case (fmpy result r) over time >= discard.

    Whirl amplitudes are radii sqrt(ux^2 + uy^2): disc 1 (absolute) and casing node 2 (the rub
    plane); RMS over the kept samples. The spectrum is that of disc-1 ux (common.spectrum); the
    lines f1 = LP and f2 = |eta| LP rotation frequencies and their combinations are read with
    common.line_amplitude."""
    s = common.steady(r, discard)
    disc = np.hypot(s["disc[1].ux"], s["disc[1].uy"])
    casing = np.hypot(s["casing.node[2].ux"], s["casing.node[2].uy"])
    fn = s["rub.normal_force"]
    out = {"disc1_peak_m": float(disc.max()),
           "disc1_rms_m": float(np.sqrt(np.mean(disc ** 2))),
           "casing_peak_m": float(casing.max()),
           "normal_force_peak_n": float(fn.max()),
           "normal_force_rms_n": float(np.sqrt(np.mean(fn ** 2))),
           "friction_force_peak_n": float(np.abs(s["rub.friction_force"]).max()),
           "contact_fraction": float(np.mean(s["rub.contact"] > 0.5))}
    f, A = common.spectrum(s["disc[1].ux"], dt)
    for i, (fp, ap) in enumerate(spectral_peaks(f, A), 1):
        out[f"peak{i}_hz"], out[f"peak{i}_m"] = fp, ap
    lines = common.freq_lines(rpm, eta)
    out["f1_hz"], out["f2_hz"] = lines["f1"], lines["f2"]
    for k in LINES:
        out[f"amp_{k}_m"] = common.line_amplitude(f, A, lines[k])
    return out


def start_values(case):
    return {**settings_values(case.get("settings") or ""), "solver.start_steady": True,
            "rub.clearance": case["clearance_m"]}


def run_case(case, fmu):
    """Simulate and summarise one case; never raises: a failure is a row with its status."""
    t0, c0 = time.perf_counter(), time.thread_time()
    row = dict(case)
    try:
        r = common.simulate(case["lp_rpm"], case["eta"], case["stop_s"], start_values(case),
                            outputs=OUTPUTS, fmu=fmu)
        row.update(summarize(r, case["lp_rpm"], case["eta"], case["discard_s"]))
        row["status"], row["message"] = "ok", ""
    except common.FMUFailure as e:
        row["status"], row["message"] = FMI_STATUS.get(e.status, "error"), str(e)
    except Exception as e:  # noqa: BLE001 - recorded in the table, the sweep goes on
        row["status"], row["message"] = "exception", f"{type(e).__name__}: {e}"
    row["message"] = " ".join(row["message"].split())
    row["wall_s"] = time.perf_counter() - t0
    row["cpu_s"] = time.thread_time() - c0  # below wall_s when other processes take the cores
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    row["finished_utc"] = datetime.now(timezone.utc).isoformat(timespec="milliseconds")
    return row


# -- the table --------------------------------------------------------------------------------

def fmt(v):
    if isinstance(v, float):
        return "" if math.isnan(v) else repr(v)  # repr: the shortest text that reads back exactly
    return "" if v is None else str(v)


def read_table(path):
    """Rows of an existing table (dicts of strings). A last line cut short by an interruption
    (no newline at its end) is dropped from the file, so that its case runs again."""
    if not os.path.exists(path) or os.path.getsize(path) == 0:
        return []
    with open(path, "rb") as fh:
        data = fh.read()
    if not data.endswith(b"\n"):
        keep = data.rfind(b"\n") + 1
        with open(path, "r+b") as fh:
            fh.truncate(keep)
        data = data[:keep]
    text = data.decode()
    rows = list(csv.DictReader(text.splitlines()))
    header = text.splitlines()[0].split(",") if text else []
    if header and header != COLUMNS:
        raise SystemExit(f"sweep: {path} has other columns than this version writes; "
                         "give another --out")
    return rows


def write_table(path, rows):
    """Rewrite the table with these rows (atomically: a temporary file, then a rename)."""
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([r.get(c, "") for c in COLUMNS])
    os.replace(tmp, path)


class Table:
    """Append-only CSV writer: one row per finished case, flushed at once."""

    def __init__(self, path):
        new = not os.path.exists(path) or os.path.getsize(path) == 0
        self.fh = open(path, "a", newline="")
        self.w = csv.writer(self.fh, lineterminator="\n")
        if new:
            self.w.writerow(COLUMNS)
            self.fh.flush()

    def add(self, row):
        self.w.writerow([fmt(row.get(c)) for c in COLUMNS])
        self.fh.flush()

    def close(self):
        self.fh.close()


def plan(cases, path, retry_failed):
    """Split cases into (to_run, done_ok, done_failed) against the table at path; with
    retry_failed the failed rows of cases in this grid are removed from the table."""
    rows = read_table(path)
    have = {key(r): r for r in rows}
    ok = [c for c in cases if key(c) in have and have[key(c)]["status"] == "ok"]
    failed = [c for c in cases if key(c) in have and have[key(c)]["status"] != "ok"]
    todo = [c for c in cases if key(c) not in have]
    if retry_failed and failed:
        redo = {key(c) for c in failed}
        write_table(path, [r for r in rows if key(r) not in redo])
        todo, failed = todo + failed, []
    return todo, ok, failed


# -- the cluster ------------------------------------------------------------------------------

def make_client(workers=None, scheduler=None):
    """A dask.distributed Client: connected to a running scheduler, or on a LocalCluster of
    `workers` single-threaded worker processes (each case is single-threaded CPU work)."""
    import cloudpickle
    from distributed import Client, LocalCluster
    # The case code travels with the tasks, so workers need the venv and the FMU, not this
    # repository.
    cloudpickle.register_pickle_by_value(common)
    if __name__ != "__main__":
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
    if scheduler:
        return Client(scheduler)
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None)
    return Client(cluster)


def close_client(client):
    cluster = client.cluster
    client.close()
    if cluster is not None:
        cluster.close()


def check_workers(client, fmu):
    """Every worker must see the FMU at the same path: fail early, naming those that do not."""
    seen = client.run(os.path.isfile, fmu)
    if not seen:
        sys.stderr.write("sweep: no workers yet; cases wait until one joins\n")
    missing = [w for w, ok in seen.items() if not ok]
    if missing:
        raise SystemExit(f"sweep: {fmu} not found on worker(s) {', '.join(missing)}; "
                         "give --fmu as the path on the workers")


def execute(client, cases, table, fmu, label="sweep "):
    """Run cases on the client, writing each row to the table as it arrives; returns the rows
    (in order of completion). A task lost with its worker is recorded as an exception row."""
    from distributed import as_completed
    futs = {client.submit(run_case, c, fmu, pure=False): c for c in cases}
    rows = []
    t0 = time.time()
    common.progress(0, len(cases), t0, label=label)
    for fut in as_completed(futs):
        try:
            row = fut.result()
        except Exception as e:  # noqa: BLE001 - e.g. KilledWorker: recorded, not raised
            row = dict(futs[fut], status="exception", message=f"{type(e).__name__}: {e}",
                       finished_utc=datetime.now(timezone.utc).isoformat(timespec="milliseconds"))
        table.add(row)
        rows.append(row)
        common.progress(len(rows), len(cases), t0, label=label)
    return rows


# -- the command ------------------------------------------------------------------------------

def join_negative(argv, options):
    """argparse takes '-1.7,1.7' for an option; '--eta -1.7,1.7' becomes '--eta=-1.7,1.7'."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if (a in options and i + 1 < len(argv) and len(argv[i + 1]) > 1
                and argv[i + 1][0] == "-" and (argv[i + 1][1].isdigit() or argv[i + 1][1] == ".")):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
        else:
            out.append(a)
            i += 1
    return out


def interrupted(_signum, _frame):
    raise KeyboardInterrupt


def parser():
    ap = argparse.ArgumentParser(
        prog="scripts/sweep",
        description="Parameter study through the FMU on a Dask cluster: LP speeds x speed ratios "
                    "x rub clearances, one summary row per case in one CSV table.",
        epilog="Values: a list a,b,c, an inclusive range start:stop:step, or both mixed.")
    ap.add_argument("--rpm", default=DEFAULT_GRID["rpm"],
                    help=f"LP speeds in rev/min (default {DEFAULT_GRID['rpm']})")
    ap.add_argument("--eta", default=DEFAULT_GRID["eta"],
                    help=f"speed ratios HP/LP, negative: counter-rotation "
                         f"(default {DEFAULT_GRID['eta']})")
    ap.add_argument("--clearance", default=DEFAULT_GRID["clearance"],
                    help=f"rub clearances in m (default {DEFAULT_GRID['clearance']})")
    ap.add_argument("--geometry", default=None, metavar="NAME|FILE",
                    help="model.geometry of every case: a geometry the FMU ships "
                         "(engine-scale-geometry.json) or a file's path (default: the FMU's "
                         "default geometry)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a further start value of every case (a parameter or input of the "
                         "FMU, e.g. rub.friction=0.2); repeatable")
    ap.add_argument("--stop", type=float, default=2.0,
                    help="simulated time per case, s (default 2)")
    ap.add_argument("--discard", type=float, default=1.0,
                    help="transient discarded before the summary, s (default 1)")
    ap.add_argument("--out", default=DEFAULT_OUT, help="the table, CSV (default out/sweep.csv)")
    ap.add_argument("--fmu", default=common.FMU,
                    help="path of DualRotorCasing.fmu, as the workers see it")
    ap.add_argument("--workers", type=int, default=None,
                    help="worker processes of the LocalCluster (default: one per core)")
    ap.add_argument("--scheduler", default=None,
                    help="address of a running dask scheduler (tcp://host:8786) instead of a "
                         "LocalCluster")
    ap.add_argument("--retry-failed", action="store_true",
                    help="run again the cases that failed in an earlier run into the same table")
    ap.add_argument("--dry-run", action="store_true",
                    help="list the cases (and which the table already has); run nothing")
    return ap


def main(argv=None):
    ap = parser()
    a = ap.parse_args(join_negative(sys.argv[1:] if argv is None else argv,
                                    ("--rpm", "--eta", "--clearance")))
    try:
        rpms, etas, cls = parse_values(a.rpm), parse_values(a.eta), parse_values(a.clearance)
        items = list(a.set)
        if a.geometry is not None:
            items.append(f"model.geometry={geometry_value(a.geometry)}")
        settings = settings_text(items)
    except ValueError as e:
        ap.error(str(e))
    if not 0 <= a.discard < a.stop:
        ap.error("need 0 <= --discard < --stop")
    if a.workers is not None and a.workers < 1:
        ap.error("--workers must be at least 1")
    out = os.path.abspath(a.out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if settings and os.path.isfile(a.fmu):
        try:
            check_settings(settings, a.fmu)
        except SettingError as e:
            ap.error(f"--set {e}")
    cases = grid(rpms, etas, cls, a.stop, a.discard, settings)
    if a.dry_run:
        rows = {key(r): r for r in read_table(out)}
        w = csv.writer(sys.stdout, lineterminator="\n")
        w.writerow(KEY + ["in_table"])
        for c in cases:
            r = rows.get(key(c))
            w.writerow([fmt(c[k]) for k in KEY] + [r["status"] if r else ""])
        sys.stderr.write(f"sweep: {len(cases)} cases, {sum(key(c) in rows for c in cases)} "
                         f"already in {out}\n")
        return 0
    todo, ok, failed = plan(cases, out, a.retry_failed)
    where = f"scheduler {a.scheduler}" if a.scheduler else \
        f"a LocalCluster of {a.workers or os.cpu_count()} workers"
    sys.stderr.write(f"sweep: {len(cases)} cases: {len(ok)} ok and {len(failed)} failed already "
                     f"in {out}, {len(todo)} to run" + (f" on {where}" if todo else "") + "\n")
    if not todo:
        return 0
    if not a.scheduler and not os.path.isfile(a.fmu):
        ap.error(f"{a.fmu} not found (scripts/build-fmu builds it)")
    t0 = time.time()
    signal.signal(signal.SIGTERM, interrupted)  # kill PID: as Ctrl-C, the cluster shuts down
    client = make_client(a.workers, a.scheduler)
    table = None
    try:
        check_workers(client, a.fmu)
        table = Table(out)
        rows = execute(client, todo, table, a.fmu)
    except KeyboardInterrupt:
        sys.stderr.write(f"\nsweep: interrupted; finished cases are in {out}, run again to go on\n")
        return 130
    finally:
        if table is not None:
            table.close()
        close_client(client)
    n_ok = sum(r["status"] == "ok" for r in rows)
    sys.stderr.write(f"sweep: ran {len(rows)} cases ({n_ok} ok, {len(rows) - n_ok} failed) in "
                     f"{time.time() - t0:.1f} s; table {out}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
