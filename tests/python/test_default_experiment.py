"""A first simulation as a new user runs it: the FMU's defaults and its DefaultExperiment, no
start values and no input. The inputs start at the paper's Table 2 case (LP 3000 rev/min,
HP -1.7 x LP) and the default geometry rubs: the README gives the time of the first contact
and of the start of full annular rub (contact in every sample), and this test reads both
from the README and asserts them to the README's printed precision."""
import os
import re

import numpy as np
from conftest import ROOT
from fmpy import read_model_description, simulate_fmu


def documented():
    """(first contact, start of full annular rub) in s, each with its tolerance: half a unit of
    the last printed digit ("about 0.025 s": 0.0245-0.0255 s)."""
    text = " ".join(open(os.path.join(ROOT, "README.md")).read().split())
    m = re.search(r"first contact at about (\d+\.(\d+)) s, full annular rub from about "
                  r"(\d+\.(\d+)) s \(`tests/python/test_default_experiment\.py`\)", text)
    assert m, "the README's sentence on the DefaultExperiment's rub is not where this test reads it"
    return ((float(m.group(1)), 0.5 * 10.0 ** -len(m.group(2))),
            (float(m.group(3)), 0.5 * 10.0 ** -len(m.group(4))))


def test_defaults_show_the_table2_rub(fmu):
    md = read_model_description(fmu)
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("lp.speed", "hp.speed")}
    w = 3000 * np.pi / 30
    assert start == {"lp.speed": w, "hp.speed": -1.7 * w}
    stop = float(md.defaultExperiment.stopTime)

    r = simulate_fmu(fmu, output=["rub.contact", "rub.normal_force", "lp.speed"])
    assert r["time"][-1] == stop
    assert np.all(r["lp.speed"] == w)
    t = r["time"]
    contact = r["rub.contact"].astype(bool)
    assert contact.any(), "no rub contact in the default experiment"
    (first, first_tol), (full, full_tol) = documented()
    t_first = t[contact][0]
    assert abs(t_first - first) <= first_tol, f"first contact at {t_first} s, README: about {first} s"
    # Full annular rub: in contact at every sample from its start to the end of the experiment.
    gaps = np.flatnonzero(~contact)
    t_full = t[gaps[-1] + 1] if gaps.size else t[0]
    assert gaps.size == 0 or gaps[-1] + 1 < len(t), "not in contact at the end"
    assert abs(t_full - full) <= full_tol, f"full annular rub from {t_full} s, README: about {full} s"
    late = t >= t_full
    assert np.all(r["rub.normal_force"][late] > 0.0)
