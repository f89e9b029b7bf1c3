#!/usr/bin/env python3
"""The FMU against a numpy Newmark (and ROSS's, if installed) on the same matrices: time per step.

The Table 2 linear case: LP 3000 rev/min, eta = -1.7 (HP = -1.7 x LP), the default unbalances
(156e-6 kg m at phase 0 on every disc), rub off, `model.unbalance_coupling` off (the unbalance
forces are known loads `U Omega^2 (cos, sin)(Omega t + phase)` on the discs' ux, uy),
`solver.hht_alpha` = 0 (Newmark's average acceleration), internal step 1e-4 s, from rest with
the consistent start acceleration `M a0 = f(0)`, default geometry (beam casing, drive-clamped
torsion). The matrices come from `dual-rotor matrices` (the library's assembly, exactly).

- **FMU**: fmpy's FMU2Slave, fmi2DoStep with a 1e-3 s communication step (10 internal steps
  each), disc 1's ux read after each; the time of the doStep calls alone.
- **numpy**: `M a + (C + Omega_L G_LP + Omega_H G_HP) v + K u = f(t)` by Newmark's average
  acceleration in the same increment form as the FMU, `S du = f1 - K ut - D vt` with
  `S = 4/h^2 M + 2/h D + K`, factorised once: LU (`scipy.linalg.lu_factor`, then LAPACK's
  `getrs` per step) and,
  as a second variant, the inverse of S (one matrix-vector product per step); `[K | D]` is one
  matrix, so a step is two matrix-vector products and the solve. BLAS on one thread (as the
  FMU), set before numpy is imported unless OPENBLAS_NUM_THREADS is given.
- **ROSS** (`ross-rotordynamics`, only if `import ross` works): `ross.utils.newmark` on the same
  matrices and forces, its own way (a Newton loop on the accelerations with a dense solve of the
  effective matrix each iteration, starting from zero acceleration, so its start transient
  differs slightly); its numba JIT compilation is done before timing. Both APIs, told apart by
  the signature: ROSS 3.x's `newmark(system_func, rhs_func, t, y_size)` (3.2.0 is the current
  release) and 2.x's `newmark(func, t, y_size)`.

Prints the wall time per internal step of each, the ratios to the FMU, and the largest
difference of disc 1's ux between each numpy variant and the FMU relative to the amplitude
(the same equations, the same method and start: rounding level). `--json FILE` writes the
numbers too. Timing only, from one run (the fastest of `--repeat` for the FMU and numpy);
the agreement is what tests/python/test_compare_newmark.py checks.
"""
import argparse
import contextlib
import csv
import inspect
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import warnings

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
FMU = os.path.join(TARGET, "fmu", "DualRotorCasing.fmu")
BIN = os.path.join(TARGET, "release", "dual-rotor")

STEP = 1e-4
COMM = 1e-3
RPM = 3000.0
ETA = -1.7


def load_system(binary=BIN):
    """The default model's matrices, DOF table and discs from `dual-rotor matrices`."""
    out = tempfile.mkdtemp(prefix="dual-rotor-matrices-")
    try:
        subprocess.run([binary, "matrices", "--out", out], check=True, stdout=subprocess.DEVNULL)
        sys_ = {name: np.load(os.path.join(out, f"{name}.npy"))
                for name in ("M", "K", "C", "G_LP", "G_HP")}
        with open(os.path.join(out, "dofs.csv"), newline="") as fh:
            dofs = {(r["structure"], int(r["node"]), r["dof"]): int(r["index"])
                    for r in csv.DictReader(fh)}
        with open(os.path.join(out, "discs.csv"), newline="") as fh:
            discs = [dict(structure=r["structure"], node=int(r["node"]),
                          unbalance=float(r["unbalance_kg_m"]),
                          phase=float(r["unbalance_phase_rad"])) for r in csv.DictReader(fh)]
    finally:
        shutil.rmtree(out, ignore_errors=True)
    sys_["dofs"], sys_["discs"] = dofs, discs
    return sys_


class Loads:
    """The unbalance forces on the discs' ux, uy at the spool angles phi (LP, HP)."""

    def __init__(self, system, omega):
        discs = system["discs"]
        dofs = system["dofs"]
        self.ix = np.array([dofs[(d["structure"], d["node"], "ux")] for d in discs])
        self.iy = np.array([dofs[(d["structure"], d["node"], "uy")] for d in discs])
        self.spool = np.array([0 if d["structure"] == "lp" else 1 for d in discs])
        self.phase = np.array([d["phase"] for d in discs])
        w = np.asarray(omega)[self.spool]
        self.amp = np.array([d["unbalance"] for d in discs]) * (w * w)
        self.n = system["M"].shape[0]

    def add(self, r, phi):
        """r += f at the spool angles phi."""
        ang = np.asarray(phi)[self.spool] + self.phase
        r[self.ix] += self.amp * np.cos(ang)
        r[self.iy] += self.amp * np.sin(ang)
        return r

    def vector(self, phi):
        return self.add(np.zeros(self.n), phi)


def numpy_newmark(system, omega, seconds, solve="lu", h=STEP, comm=COMM, record=None):
    """Newmark average acceleration from rest; u[record] at every communication point and the
    wall time of the stepping (the factorisation and the start acceleration not included)."""
    m, k = system["M"], system["K"]
    d = system["C"] + omega[0] * system["G_LP"] + omega[1] * system["G_HP"]
    n = m.shape[0]
    loads = Loads(system, omega)
    c0, c1 = 1.0 / (0.25 * h * h), 0.5 / (0.25 * h)
    s = c0 * m + c1 * d + k
    if solve == "lu":
        from scipy.linalg import get_lapack_funcs, lu_factor
        lu, piv = lu_factor(s, check_finite=False)
        # LAPACK's getrs itself: scipy's lu_solve wrapper costs as much again per call here.
        (getrs,) = get_lapack_funcs(("getrs",), (lu,))

        def solve_s(r):
            return getrs(lu, piv, r)[0]
    else:
        s_inv = np.linalg.inv(s)

        def solve_s(r):
            return s_inv @ r
    kd = np.hstack([k, d])  # [K | D] [ut; vt] in one product
    nsub = max(1, math.ceil(comm / h - 1e-9))
    h = comm / nsub
    n_comm = round(seconds / comm)
    phi = np.zeros(2)
    w = np.asarray(omega, dtype=float)
    u, v = np.zeros(n), np.zeros(n)
    a = np.linalg.solve(m, loads.vector(phi))
    x = np.empty(2 * n)  # [ut; vt]
    ut, vt = x[:n], x[n:]
    hh, h2 = h * h * 0.25, h * 0.5
    out = np.empty(n_comm)
    t0 = time.perf_counter()
    for c in range(n_comm):
        for _ in range(nsub):
            phi = phi + 0.5 * h * (w + w)
            np.multiply(a, hh, out=ut)
            ut += u
            ut += h * v
            np.multiply(a, h2, out=vt)
            vt += v
            r = kd @ x
            np.negative(r, out=r)
            du = solve_s(loads.add(r, phi))
            np.add(ut, du, out=u)
            np.multiply(du, c0, out=a)
            np.add(vt, h2 * a, out=v)
        out[c] = u[record]
    wall = time.perf_counter() - t0
    return out, wall, n_comm * nsub


@contextlib.contextmanager
def quiet():
    """Silence stdout and stderr, of C libraries too (ROSS's dependencies print notices about
    optional libraries on import) and Python's warnings."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            yield
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in saved + [null]:
            os.close(fd)


def ross_newmark(system, omega, seconds, h=STEP, comm=COMM, record=None):
    """ross.utils.newmark on the same matrices; None if ROSS is not installed."""
    try:
        with quiet():
            from ross.utils import newmark
    except Exception:  # ImportError, or a ROSS that fails to import with its dependencies
        return None
    m, k = system["M"], system["K"]
    d = system["C"] + omega[0] * system["G_LP"] + omega[1] * system["G_HP"]
    loads = Loads(system, omega)
    w = np.asarray(omega, dtype=float)
    nsub = max(1, math.ceil(comm / h - 1e-9))
    h = comm / nsub
    steps = round(seconds / comm) * nsub
    t = np.arange(steps + 1) * h

    def rotor_system(step, **_state):
        return m, d, k, loads.vector(w * t[step])

    def rhs(step, **_state):
        return loads.vector(w * t[step])

    if "rhs_func" in inspect.signature(newmark).parameters:
        # ROSS 3.x: newmark(system_func, rhs_func, t, y_size); its default "simple" scheme
        # takes the forces from system_func, rhs_func serves the "robust" one.
        def run(times):
            return newmark(rotor_system, rhs, times, m.shape[0])
    else:
        # ROSS 2.x: newmark(func, t, y_size).
        def run(times):
            return newmark(rotor_system, times, m.shape[0])

    run(t[:4])  # JIT compilation, not timed
    t0 = time.perf_counter()
    y = run(t)
    wall = time.perf_counter() - t0
    return y[nsub::nsub, record], wall, steps


def fmu_run(fmu, omega, seconds, comm=COMM):
    """The FMU through fmpy's FMU2Slave: disc 1's ux at every communication point and the wall
    time of the doStep calls."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="compare")
    n_comm = round(seconds / comm)
    out = np.empty(n_comm)
    ux = [vr["disc[1].ux"]]
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=0.0, stopTime=n_comm * comm)
        slave.setReal([vr["lp.speed"], vr["hp.speed"], vr["solver.step"], vr["solver.hht_alpha"]],
                      [omega[0], omega[1], STEP, 0.0])
        slave.setBoolean([vr["rub.enabled"], vr["model.unbalance_coupling"]], [False, False])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        wall = 0.0
        for c in range(n_comm):
            t0 = time.perf_counter()
            slave.doStep(currentCommunicationPoint=c * comm, communicationStepSize=comm)
            wall += time.perf_counter() - t0
            out[c] = slave.getReal(ux)[0]
        slave.terminate()
    finally:
        slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    nsub = max(1, math.ceil(comm / STEP - 1e-9))
    return out, wall, n_comm * nsub


def compare(fmu=FMU, binary=BIN, seconds=2.0, repeat=3, with_ross=True):
    """Every run; a dict of per-step times (s), ratios and relative differences."""
    system = load_system(binary)
    d1 = system["discs"][0]
    record = system["dofs"][(d1["structure"], d1["node"], "ux")]
    lp = RPM * math.pi / 30.0
    omega = (lp, ETA * lp)

    def best(fn):
        runs = [fn() for _ in range(max(1, repeat))]
        return min(runs, key=lambda r: r[1])

    ref, wall, steps = best(lambda: fmu_run(fmu, omega, seconds))
    amp = float(np.max(np.abs(ref)))
    res = {"seconds": seconds, "steps": steps, "amplitude_m": amp,
           "per_step_s": {"fmu": wall / steps}, "ratio": {}, "relative_difference": {}}
    variants = ["lu", "inverse"]
    try:
        import scipy.linalg  # noqa: F401
    except ImportError:
        variants = ["inverse"]
    for solve in variants:
        name = f"numpy_{solve}"
        ux, wall, _ = best(lambda: numpy_newmark(system, omega, seconds, solve, record=record))
        res["per_step_s"][name] = wall / steps
        res["relative_difference"][name] = float(np.max(np.abs(ux - ref))) / amp
    if with_ross:
        r = ross_newmark(system, omega, seconds, record=record)
        if r is None:
            res["ross"] = "not installed"
        else:
            with quiet():
                import ross
            ux, wall, _ = r
            res["ross"] = ross.__version__
            res["per_step_s"]["ross"] = wall / steps
            res["relative_difference"]["ross"] = float(np.max(np.abs(ux - ref))) / amp
    for name, t in res["per_step_s"].items():
        if name != "fmu":
            res["ratio"][name] = t / res["per_step_s"]["fmu"]
    return res


LABELS = {"fmu": "FMU (fmpy doStep)", "numpy_lu": "numpy Newmark, LU once",
          "numpy_inverse": "numpy Newmark, S^-1 once", "ross": "ROSS ross.utils.newmark"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=2.0, help="simulated time (default 2 s)")
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of the FMU and numpy, the fastest counts (default 3)")
    ap.add_argument("--no-ross", action="store_true", help="skip ROSS even if installed")
    ap.add_argument("--fmu", default=FMU)
    ap.add_argument("--bin", default=BIN, help="the dual-rotor tool (default target/release)")
    ap.add_argument("--json", help="also write the numbers to this file")
    a = ap.parse_args()
    if not (a.seconds >= COMM and math.isfinite(a.seconds)):
        ap.error(f"--seconds must be at least {COMM}")
    for path, how in ((a.fmu, "scripts/build-fmu"), (a.bin, "cargo build --release")):
        if not os.path.exists(path):
            sys.exit(f"compare_newmark.py: {path} not found; build it with {how}")
    res = compare(a.fmu, a.bin, a.seconds, a.repeat, not a.no_ross)
    print(f"Table 2 linear case: LP {RPM:g} rev/min, eta {ETA}, rub off, no unbalance coupling, "
          f"Newmark average acceleration, step {STEP:g} s, {a.seconds:g} s from rest "
          f"({res['steps']} steps); disc 1 ux amplitude {res['amplitude_m']:.4e} m")
    print(f"{'':<28}{'us/step':>10}{'x FMU':>9}{'max |ux - FMU| / amplitude':>29}")
    for name, t in res["per_step_s"].items():
        ratio = res["ratio"].get(name, 1.0)
        diff = res["relative_difference"].get(name)
        diff = "" if diff is None else f"{diff:.2e}"
        print(f"{LABELS[name]:<28}{t * 1e6:>10.2f}{ratio:>9.1f}{diff:>29}")
    if res.get("ross") == "not installed":
        print("ROSS not installed, skipped (pip install ross-rotordynamics in another venv "
              "and run this script with its python)")
    elif "ross" in res:
        print(f"(ROSS {res['ross']}: starts from zero acceleration, so its start transient "
              "differs from the consistent start of the other two)")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(res, fh, indent=1)


if __name__ == "__main__":
    main()
