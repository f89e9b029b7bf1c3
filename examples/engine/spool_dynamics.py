"""SpoolDynamics: the rigid-body speed dynamics of an engine's LP and HP spools, as an FMI 2.0
Co-Simulation FMU built with pythonfmu (`examples/engine/build_ssp.py` builds it).

Each spool is one rigid inertia J about the engine axis (+z, the LP spin direction), driven by
its turbine torque and loaded by its compressor (an aerodynamic drag torque c * Omega * |Omega|)
and by the rub torque that the rotor FMU reports:

    J_LP dOmega_LP/dt = k_LP * throttle - c_LP * Omega_LP * |Omega_LP| + T_rub,LP
    J_HP dOmega_HP/dt = k_HP * throttle - c_HP * Omega_HP * |Omega_HP| + T_rub,HP

The turbine torques are proportional to one throttle (fuel) command, which ramps linearly from
`throttle.start` to `throttle.end` between `throttle.ramp_start` and `throttle.ramp_start +
throttle.ramp_time`. The coefficients are set from design quantities: the steady speed at full
throttle (`lp.max_speed`, `hp.max_speed`, signed: a negative HP speed is counter-rotation) and
the drag torque there (`lp.max_drag_torque`, `hp.max_drag_torque`), so k = c * Omega_max^2.
With drag, a spool's time constant at speed Omega is J / (2 c |Omega|); the defaults give both
spools the same time constant, so that without rub the speed ratio stays exactly at
hp.max_speed / lp.max_speed through a throttle ramp. The spools start in the steady state of
throttle.start. Inside a communication step the inputs are held and the equations are advanced
by classical Runge-Kutta (4th order) in substeps of at most `solver.step` seconds.
"""
import math
import xml.etree.ElementTree as ET

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real
from pythonfmu.enums import Fmi2Initial

UNITS = {"rad/s": {"rad": "1", "s": "-1"}, "N.m": {"kg": "1", "m": "2", "s": "-2"},
         "kg.m2": {"kg": "1", "m": "2"}, "s": {"s": "1"}, "1": {}}


class UnitReal(Real):
    """A pythonfmu Real that also writes its unit into modelDescription.xml."""

    def __init__(self, name, unit, **kwargs):
        super().__init__(name, **kwargs)
        self.unit = unit

    def to_xml(self):
        node = super().to_xml()
        if self.unit != "1":
            node.find("Real").set("unit", self.unit)
        return node


class SpoolDynamics(Fmi2Slave):
    author = "DualRotorCasing"
    description = "LP and HP spool speed dynamics: turbine torque, compressor drag, rub torque"
    license = "MIT"

    # name: (causality, unit, start, description)
    PARAMETERS = {
        "lp.inertia": ("kg.m2", 0.40, "LP spool polar moment of inertia"),
        "hp.inertia": ("kg.m2", 0.80, "HP spool polar moment of inertia"),
        "lp.max_speed": ("rad/s", 4000 * math.pi / 30, "LP steady speed at throttle 1"),
        "hp.max_speed": ("rad/s", -1.7 * 4000 * math.pi / 30,
                         "HP steady speed at throttle 1 (negative: counter-rotation)"),
        "lp.max_drag_torque": ("N.m", 48.0, "LP compressor drag torque at lp.max_speed"),
        "hp.max_drag_torque": ("N.m", 163.2, "HP compressor drag torque at hp.max_speed"),
        "throttle.start": ("1", (2000 / 4000) ** 2, "throttle before the ramp"),
        "throttle.end": ("1", (2500 / 4000) ** 2, "throttle after the ramp"),
        "throttle.ramp_start": ("s", 1.0, "time at which the throttle ramp starts"),
        "throttle.ramp_time": ("s", 16.0, "duration of the throttle ramp"),
        "solver.step": ("s", 1e-3, "largest Runge-Kutta substep"),
    }
    INPUTS = {
        "lp.rub_torque": ("N.m", 0.0, "rub torque about +z on the LP spool (from the rotor)"),
        "hp.rub_torque": ("N.m", 0.0, "rub torque about +z on the HP spool (from the rotor)"),
    }
    OUTPUTS = {
        "lp.speed": ("rad/s", "LP spool speed about +z"),
        "hp.speed": ("rad/s", "HP spool speed about +z"),
        "throttle": ("1", "throttle command"),
        "lp.turbine_torque": ("N.m", "LP turbine torque about +z"),
        "hp.turbine_torque": ("N.m", "HP turbine torque about +z"),
        "lp.drag_torque": ("N.m", "LP compressor drag torque about +z"),
        "hp.drag_torque": ("N.m", "HP compressor drag torque about +z"),
    }

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._t0 = 0.0
        self.v = {n: spec[1] for n, spec in {**self.PARAMETERS, **self.INPUTS}.items()}
        self.v.update({n: 0.0 for n in self.OUTPUTS})
        for name, (unit, start, doc) in self.PARAMETERS.items():
            self._register(name, unit, doc, Fmi2Causality.parameter, Fmi2Variability.fixed,
                           start)
        for name, (unit, start, doc) in self.INPUTS.items():
            self._register(name, unit, doc, Fmi2Causality.input, Fmi2Variability.continuous,
                           start)
        for name, (unit, doc) in self.OUTPUTS.items():
            self._register(name, unit, doc, Fmi2Causality.output, Fmi2Variability.continuous,
                           None, initial=Fmi2Initial.calculated)

    def _register(self, name, unit, doc, causality, variability, start, initial=None):
        self.register_variable(
            UnitReal(name, unit, causality=causality, variability=variability, description=doc,
                     start=start, initial=initial,
                     getter=lambda n=name: self.v[n],
                     setter=lambda x, n=name: self.v.__setitem__(n, float(x))),
            nested=False)

    def to_xml(self, model_options=dict()):
        root = super().to_xml(model_options)
        defs = ET.Element("UnitDefinitions")
        for name, exps in UNITS.items():
            if name != "1":
                ET.SubElement(ET.SubElement(defs, "Unit", name=name), "BaseUnit", exps)
        children = list(root)
        at = next(i for i, c in enumerate(children) if c.tag in ("LogCategories",
                                                                  "DefaultExperiment",
                                                                  "ModelVariables"))
        root.insert(at, defs)
        # Outputs with initial="calculated" are initial unknowns (FMI 2.0, section 2.2.8).
        structure = root.find("ModelStructure")
        unknowns = ET.SubElement(structure, "InitialUnknowns")
        for u in structure.find("Outputs"):
            ET.SubElement(unknowns, "Unknown", index=u.get("index"))
        return root

    # The equations -------------------------------------------------------------------------
    def _coefficients(self, p):
        c = {s: p[f"{s}.max_drag_torque"] / p[f"{s}.max_speed"] ** 2 for s in ("lp", "hp")}
        k = {s: math.copysign(p[f"{s}.max_drag_torque"], p[f"{s}.max_speed"]) for s in c}
        return c, k

    def _throttle(self, t):
        p = self.v
        x = (t - p["throttle.ramp_start"]) / max(p["throttle.ramp_time"], 1e-12)
        return p["throttle.start"] + (p["throttle.end"] - p["throttle.start"]) * min(max(x, 0), 1)

    def _rates(self, t, w):
        c, k = self._coefficients(self.v)
        thr = self._throttle(t)
        return {s: (k[s] * thr - c[s] * w[s] * abs(w[s]) + self.v[f"{s}.rub_torque"])
                / self.v[f"{s}.inertia"] for s in ("lp", "hp")}

    def _publish(self, t):
        c, k = self._coefficients(self.v)
        thr = self._throttle(t)
        self.v["throttle"] = thr
        for s in ("lp", "hp"):
            w = self.v[f"{s}.speed"]
            self.v[f"{s}.turbine_torque"] = k[s] * thr
            self.v[f"{s}.drag_torque"] = -c[s] * w * abs(w)

    def exit_initialization_mode(self):
        p = self.v
        for s in ("lp", "hp"):
            if not (p[f"{s}.inertia"] > 0 and p[f"{s}.max_drag_torque"] > 0
                    and p[f"{s}.max_speed"] != 0):
                raise ValueError(f"{s}.inertia, {s}.max_drag_torque must be > 0 and "
                                 f"{s}.max_speed nonzero")
            # The steady state of throttle.start: k * thr = c * w * |w|.
            p[f"{s}.speed"] = p[f"{s}.max_speed"] * math.sqrt(max(p["throttle.start"], 0.0))
        self._publish(self._t0)
        return True

    def setup_experiment(self, start_time, stop_time, tolerance):
        self._t0 = start_time

    def do_step(self, current_time, step_size):
        n = max(1, math.ceil(step_size / self.v["solver.step"] - 1e-9))
        h = step_size / n
        w = {s: self.v[f"{s}.speed"] for s in ("lp", "hp")}
        t = current_time
        for _ in range(n):
            k1 = self._rates(t, w)
            k2 = self._rates(t + h / 2, {s: w[s] + h / 2 * k1[s] for s in w})
            k3 = self._rates(t + h / 2, {s: w[s] + h / 2 * k2[s] for s in w})
            k4 = self._rates(t + h, {s: w[s] + h * k3[s] for s in w})
            w = {s: w[s] + h / 6 * (k1[s] + 2 * k2[s] + 2 * k3[s] + k4[s]) for s in w}
            t += h
        for s in w:
            self.v[f"{s}.speed"] = w[s]
        self._publish(current_time + step_size)
        return all(math.isfinite(x) for x in w.values())
