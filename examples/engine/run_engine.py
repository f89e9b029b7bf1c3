#!/usr/bin/env python3
"""Co-simulation master for the engine run-up: rebuilds the system from engine.ssp (its
components, connections and parameter sets) and runs it with fmpy's FMU2Slave.

Coupling scheme: fixed communication steps H. At each step every component advances from t to
t + H on a guess of its inputs at t + H (the first guess extrapolates linearly from the last two
accepted values). A component that can interpolate inputs (canInterpolateInputs, the rotor) gets
the input at t and its slope towards the guess (fmi2SetRealInputDerivatives); the others (the
spools) get the mean of the input at t and the guess, held over the step. After the step, the
outputs at t + H are compared with the guesses. If any coupling signal misses its guess by more
than atol + rtol * |value| (atol per unit, below), the step is rejected: every component is
rolled back to the FMU state saved at t (fmi2GetFMUstate / fmi2SetFMUstate) and the step is
redone from t with the new outputs as guesses, up to --max-iter times (a fixed-point iteration
on the step, the communication grid stays fixed). A step a component refuses (fmi2Discard or
fmi2Error, e.g. a diverging rotor response) is rolled back and ends the run with the FMU's own
message; the accepted steps are kept.

Writes DIR/engine_run.csv (every accepted communication point: all connectors, iterations per
step) and prints a summary. Usage: run_engine.py [--ssp FILE] [--out DIR] [--stop T] [--step H]
[--set component.variable=value ...] [--tag NAME]
"""
import argparse
import contextlib
import csv
import math
import os
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from ctypes import byref

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_SSP = os.path.join(ROOT, "out", "engine", "engine.ssp")
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
# Coupling tolerance: absolute part per unit, relative part for all.
ATOL = {"rad/s": 1e-3, "N.m": 0.05}
RTOL = 0.02


class StepRefused(Exception):
    pass


def parse_value(text):
    low = text.lower()
    if low in ("true", "false"):
        return low == "true"
    try:
        return float(text)
    except ValueError:
        return text  # a String parameter (e.g. rotor.model.geometry)


def read_ssp(path, workdir):
    """The system in an SSP 1.0 package: components (name, FMU path, parameter values),
    connections (start component, connector, end component, connector) and the stop time."""
    with zipfile.ZipFile(path) as z:
        z.extractall(workdir)
    root = ET.parse(os.path.join(workdir, "SystemStructure.ssd")).getroot()
    system = root.find("ssd:System", NS)
    comps = {}
    for c in system.find("ssd:Elements", NS).findall("ssd:Component", NS):
        params = {}
        for b in c.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            ps = ET.parse(os.path.join(workdir, b.get("source"))).getroot()
            for p in ps.findall("ssv:Parameters/ssv:Parameter", NS):
                value = next(iter(p))
                params[p.get("name")] = parse_value(value.get("value"))
        units = {con.get("name"): next(iter(con)).get("unit")
                 for con in c.findall("ssd:Connectors/ssd:Connector", NS)}
        comps[c.get("name")] = {"fmu": os.path.join(workdir, c.get("source")), "params": params,
                                "units": units}
    conns = [(k.get("startElement"), k.get("startConnector"), k.get("endElement"),
              k.get("endConnector")) for k in system.findall("ssd:Connections/ssd:Connection", NS)]
    de = root.find("ssd:DefaultExperiment", NS)
    stop = float(de.get("stopTime")) if de is not None and de.get("stopTime") else 10.0
    return comps, conns, stop


class Component:
    """One FMU of the system, through fmpy's FMU2Slave, with a logger that keeps messages."""

    def __init__(self, name, fmu, workdir):
        from fmpy import calloc, extract, free, read_model_description
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy
        self.name = name
        self.md = read_model_description(fmu)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.messages = []
        self._cb = fmi2CallbackFunctions()
        self._cb.logger = fmi2CallbackLoggerTYPE(self._log)
        self._cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self._cb))
        d = extract(fmu, os.path.join(workdir, "unzipped", name))
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=d, instanceName=name,
                               modelIdentifier=self.md.coSimulation.modelIdentifier)
        self.interpolates = bool(self.md.coSimulation.canInterpolateInputs)
        self.slave.instantiate(callbacks=self._cb, loggingOn=True)

    def _log(self, _env, _instance, status, _category, message):
        text = message.decode(errors="replace") if isinstance(message, bytes) else str(message)
        if status >= 1:  # warnings and worse are kept (the debug stream is not)
            self.messages.append((status, text))

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, name, value):
        v = self.vars[name]
        with self.refusal():
            if v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "Integer":
                self.slave.setInteger([v.valueReference], [int(value)])
            elif v.type == "String":
                self.slave.setString([v.valueReference], [str(value)])
            else:
                self.slave.setReal([v.valueReference], [float(value)])

    @contextlib.contextmanager
    def refusal(self):
        """Turn a refused FMI call into StepRefused carrying the FMU's last message."""
        from fmpy.fmi1 import FMICallException
        try:
            yield
        except FMICallException as e:
            last = self.messages[-1][1] if self.messages else str(e)
            raise StepRefused(f"{self.name}: {last}") from e

    def get(self, name):
        v = self.vars[name]
        if v.type == "Boolean":
            return float(self.slave.getBoolean([v.valueReference])[0])
        if v.type == "Integer":
            return float(self.slave.getInteger([v.valueReference])[0])
        return self.slave.getReal([v.valueReference])[0]

    def step(self, t, h):
        with self.refusal():
            self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)


class Master:
    def __init__(self, ssp, workdir, overrides=()):
        comps, self.conns, self.stop_default = read_ssp(ssp, workdir)
        self.units = {name: c["units"] for name, c in comps.items()}
        self.c = {name: Component(name, c["fmu"], workdir) for name, c in comps.items()}
        self.params = {name: dict(c["params"]) for name, c in comps.items()}
        for item in overrides:
            key, value = item.split("=", 1)
            comp, var = key.split(".", 1)
            if comp not in self.c or var not in self.c[comp].vars:
                raise SystemExit(f"--set {item}: no variable {var!r} in component {comp!r}")
            self.params[comp][var] = parse_value(value)
        self.sources = sorted({(sc, sn) for sc, sn, _, _ in self.conns})
        self.record = {name: [n for n in self.units[name]] for name in self.c}

    def initialise(self, t0, stop):
        for name, comp in self.c.items():
            comp.slave.setupExperiment(startTime=t0, stopTime=stop)
            comp.slave.enterInitializationMode()
            for var, value in self.params[name].items():
                comp.set(var, value)
        # In the SSD's order, each component's inputs are set from the components already
        # initialised (their initial outputs are known once they leave initialisation mode).
        done = set()
        for name in self.c:
            for sc, sn, ec, en in self.conns:
                if ec == name and sc in done:
                    self.c[ec].set(en, self.c[sc].get(sn))
            self.c[name].slave.exitInitializationMode()
            done.add(name)

    def outputs(self):
        return {s: self.c[s[0]].get(s[1]) for s in self.sources}

    def tolerance(self, src, value):
        return ATOL.get(self.units[src[0]].get(src[1]), 1e-9) + RTOL * abs(value)

    def apply_inputs(self, y0, guess, h):
        for sc, sn, ec, en in self.conns:
            comp = self.c[ec]
            u0, u1 = y0[(sc, sn)], guess[(sc, sn)]
            if comp.interpolates and comp.vars[en].type == "Real":
                comp.set(en, u0)
                comp.slave.setRealInputDerivatives([comp.vr(en)], [1], [(u1 - u0) / h])
            else:
                comp.set(en, 0.5 * (u0 + u1))

    def run(self, stop, h, max_iter=6, on_step=None):
        t = 0.0
        self.initialise(t, stop)
        y = self.outputs()
        y_prev = dict(y)
        rows = [self.snapshot(t, 0)]
        stats = {"steps": 0, "rejected": 0, "unconverged": 0, "refused": None}
        n_steps = int(round(stop / h))
        for k in range(n_steps):
            guess = {s: 2 * y[s] - y_prev[s] for s in y}
            states = {n: c.slave.getFMUstate() for n, c in self.c.items()}
            try:
                for it in range(1, max_iter + 1):
                    self.apply_inputs(y, guess, h)
                    for comp in self.c.values():
                        comp.step(t, h)
                    y_new = self.outputs()
                    miss = [s for s in y_new if abs(y_new[s] - guess[s]) > self.tolerance(s, y_new[s])]
                    if not miss:
                        break
                    if it == max_iter:
                        stats["unconverged"] += 1
                        break
                    stats["rejected"] += 1
                    for n, c in self.c.items():
                        c.slave.setFMUstate(states[n])
                    guess = y_new
            except StepRefused as e:
                # Roll back what can be rolled back (after fmi2Error an FMU only allows
                # fmi2Reset or fmi2FreeInstance), keep the accepted steps, stop.
                for n, c in self.c.items():
                    with contextlib.suppress(Exception):
                        c.slave.setFMUstate(states[n])
                stats["refused"] = f"t = {t:.4f} s: {e}"
                break
            finally:
                for n, c in self.c.items():
                    c.slave.freeFMUstate(states[n])
            y_prev, y = y, y_new
            t = (k + 1) * h
            stats["steps"] += 1
            rows.append(self.snapshot(t, it))
            if on_step:
                on_step(k + 1, n_steps)
        for comp in self.c.values():
            with contextlib.suppress(Exception):  # an instance in error may refuse it
                comp.slave.terminate()
            comp.slave.freeInstance()
        return rows, stats

    def snapshot(self, t, iterations):
        row = {"time": t, "iterations": iterations}
        for name, names in self.record.items():
            for n in names:
                row[f"{name}.{n}"] = self.c[name].get(n)
        return row


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def progress(done, total, width=40):
    if done % max(total // 100, 1) and done != total:
        return
    n = int(width * done / total)
    sys.stderr.write(f"\r[{'#' * n}{'.' * (width - n)}] {done}/{total} steps")
    if done == total:
        sys.stderr.write("\n")


def simulate(ssp, stop=None, step=1e-3, overrides=(), max_iter=6, quiet=False):
    with tempfile.TemporaryDirectory() as work:
        m = Master(ssp, work, overrides)
        stop = m.stop_default if stop is None else stop
        return m.run(stop, step, max_iter, None if quiet else progress)


def main():
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("--ssp", default=DEFAULT_SSP)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "engine"))
    ap.add_argument("--stop", type=float, default=None, help="stop time, s (default: the SSP's)")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step H, s")
    ap.add_argument("--max-iter", type=int, default=6)
    ap.add_argument("--set", action="append", default=[], metavar="COMP.VAR=VALUE",
                    help="override a parameter of the SSP's parameter sets")
    ap.add_argument("--tag", default="run", help="output file stem: engine_TAG.csv")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows, stats = simulate(a.ssp, a.stop, a.step, a.set, a.max_iter)
    path = os.path.join(a.out, f"engine_{a.tag}.csv")
    write_csv(path, rows)
    rpm = [r["spools.lp.speed"] * 30 / math.pi for r in rows]
    fn = [r["rotor.rub.normal_force"] for r in rows]
    contact = [r for r in rows if r["rotor.rub.contact"] > 0.5]
    print(f"{stats['steps']} steps of {a.step} s accepted, {stats['rejected']} rejected and redone "
          f"after rollback, {stats['unconverged']} accepted unconverged")
    print(f"LP speed {rpm[0]:.0f} -> {rpm[-1]:.0f} rev/min; peak rub normal force {max(fn):.1f} N")
    if contact:
        lo = min(r["spools.lp.speed"] for r in contact) * 30 / math.pi
        hi = max(r["spools.lp.speed"] for r in contact) * 30 / math.pi
        print(f"contact in {len(contact)} of {len(rows)} samples, LP speed {lo:.0f}-{hi:.0f} rev/min")
    if stats["refused"]:
        print(f"run ended early: step refused at {stats['refused']}")
    print(f"wrote {path}")
    return 3 if stats["refused"] else 0


if __name__ == "__main__":
    sys.exit(main())
