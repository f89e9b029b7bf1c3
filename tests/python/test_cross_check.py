"""The FMI cross-check files of the Table 2 case in the packed FMU's extra/cross-check/: they
follow the cross-check rules (FMPy's validator of an exporter's folder finds no problem), and
simulating the FMU as the options say, with the input file, reproduces the reference outputs."""
import os
import shutil
import sys
import zipfile

import numpy as np
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv

from conftest import ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import cross_check  # noqa: E402

MODEL = "DualRotorCasing"
FILES = [f"{MODEL}_in.csv", f"{MODEL}_ref.csv", f"{MODEL}_ref.opt", f"{MODEL}_cc.opt"]


def unpack(fmu, tmp_path):
    """The cross-check folder fmus/2.0/cs/linux64/<tool>/<version>/<model>/ from the archive."""
    d = tmp_path / "fmus" / "2.0" / "cs" / "linux64" / MODEL / "0.1.0" / MODEL
    d.mkdir(parents=True)
    shutil.copy(fmu, d / f"{MODEL}.fmu")
    with zipfile.ZipFile(fmu) as z:
        for name in FILES:
            (d / name).write_bytes(z.read(f"extra/cross-check/{name}"))
    return d


def test_cross_check_files_follow_the_rules(fmu, tmp_path):
    d = unpack(fmu, tmp_path)
    assert validate_test_fmu(str(d)) == []
    assert (d / f"{MODEL}_ref.opt").read_text() == (d / f"{MODEL}_cc.opt").read_text()


def test_resimulating_per_the_options_reproduces_the_reference(fmu, tmp_path):
    d = unpack(fmu, tmp_path)
    opts = cross_check.read_options(d / f"{MODEL}_cc.opt")
    inputs = read_csv(d / f"{MODEL}_in.csv")
    ref = read_csv(d / f"{MODEL}_ref.csv")
    outputs = list(ref.dtype.names[1:])
    r = cross_check.simulate(str(d / f"{MODEL}.fmu"), inputs, opts, outputs)
    assert np.array_equal(r["time"], ref["time"])
    for name in outputs:
        y, y_ref = r[name].astype(float), ref[name]
        scale = max(np.abs(y_ref).max(), np.finfo(float).tiny)
        err = np.abs(y - y_ref).max() / scale
        assert err <= opts["RelTol"], f"{name}: {err:.3g} of its range"
    assert ref["rub.contact"].any(), "the reference shows no rub"
