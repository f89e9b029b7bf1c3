"""A first simulation as a new user runs it: the FMU's defaults and its DefaultExperiment, no
start values and no input. The inputs start at the paper's Table 2 case (LP 3000 rev/min,
HP -1.7 x LP) and the default geometry rubs: first contact within about 0.03 s of rest, full
annular rub (contact in every sample) after a transient of about 0.4 s."""
import numpy as np
from fmpy import read_model_description, simulate_fmu


def test_defaults_show_the_table2_rub(fmu):
    md = read_model_description(fmu)
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("lp.speed", "hp.speed")}
    w = 3000 * np.pi / 30
    assert start == {"lp.speed": w, "hp.speed": -1.7 * w}
    stop = float(md.defaultExperiment.stopTime)

    r = simulate_fmu(fmu, output=["rub.contact", "rub.normal_force", "lp.speed"])
    assert r["time"][-1] == stop
    assert np.all(r["lp.speed"] == w)
    contact = r["rub.contact"].astype(bool)
    assert contact.any(), "no rub contact in the default experiment"
    assert r["time"][contact][0] < 0.05
    # The last half of the experiment is full annular rub: in contact at every sample.
    late = r["time"] >= stop / 2
    assert contact[late].all()
    assert np.all(r["rub.normal_force"][late] > 0.0)
