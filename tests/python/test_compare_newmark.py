"""scripts/compare_newmark.py: the FMU and an independent numpy Newmark on the library's matrices
(`dual-rotor matrices`) integrate the Table 2 linear case to rounding level.

Both use Newmark's average acceleration with the same step from rest with the consistent start
acceleration, but nothing else is shared: numpy solves the dense system assembled from the
exported .npy files with LAPACK's LU (and with the inverse), the FMU its own RCM-banded
factorisation through fmi2DoStep. 0.1 s is 1000 steps, five LP revolutions from rest: the
whole start transient, where any difference in the forces, the start or the method would
show at the 1e-3 level or more. Timing is printed but not asserted.
"""
import json
import os
import subprocess
import sys

from conftest import BIN, ROOT

SCRIPT = os.path.join(ROOT, "scripts", "compare_newmark.py")


def test_numpy_newmark_agrees_with_the_fmu(fmu, tmp_path):
    out = tmp_path / "compare.json"
    p = subprocess.run([sys.executable, SCRIPT, "--seconds", "0.1", "--repeat", "1", "--no-ross",
                        "--fmu", fmu, "--bin", BIN, "--json", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    res = json.loads(out.read_text())
    assert res["steps"] == 1000
    # Disc 1 whirls about 0.2 mm in the first 0.1 s (the full Table 2 response is 0.3 mm).
    assert 5e-5 < res["amplitude_m"] < 1e-3, res
    diffs = res["relative_difference"]
    assert "numpy_inverse" in diffs and "numpy_lu" in diffs, res
    for name, d in diffs.items():
        assert d < 1e-10, f"{name}: max |ux - FMU| = {d:.3e} of the amplitude"
    for name in ("fmu", "numpy_lu", "numpy_inverse"):
        assert res["per_step_s"][name] > 0
        assert name.split("_")[0] in p.stdout.lower()
    assert "x FMU" in p.stdout
