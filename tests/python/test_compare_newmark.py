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
import math
import os
import subprocess
import sys

import pytest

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


# ross.utils.newmark's two signatures: 3.x (3.2.0, the current release) takes the system and the
# right-hand side functions, 2.x one function. Stand-ins with each signature return the force the
# system function gives at each time, so the forces reaching ROSS can be checked against
# U Omega^2 cos(Omega t) at the communication points; CI has no ROSS.
FAKE_ROSS = {
    "3.2.0": "def newmark(system_func, rhs_func, t, y_size, newmark_type='simple', **options):\n"
             "    assert rhs_func(1).shape == (y_size,)\n",
    "2.3.0": "def newmark(func, t, y_size, **options):\n"
             "    system_func = func\n",
}
FAKE_BODY = """    import numpy as np
    out = np.zeros((len(t), y_size))
    for step in range(1, len(t)):
        m, c, k, rhs = system_func(step, time_step=t[step] - t[step - 1])
        assert m.shape == c.shape == k.shape == (y_size, y_size)
        out[step] = rhs
    return out
"""
PROBE = """import json, math, sys
import numpy as np
sys.path.insert(0, sys.argv[1])
import compare_newmark as cn
n = 4
z = np.zeros((n, n))
system = dict(M=np.eye(n), K=np.eye(n), C=z, G_LP=z, G_HP=z,
              dofs={("lp", 1, "ux"): 0, ("lp", 1, "uy"): 1, ("hp", 2, "ux"): 2, ("hp", 2, "uy"): 3},
              discs=[dict(structure="lp", node=1, unbalance=2e-4, phase=0.0),
                     dict(structure="hp", node=2, unbalance=1e-4, phase=0.5)])
ux, wall, steps = cn.ross_newmark(system, (100.0, -170.0), 0.01, record=0)
print(json.dumps(dict(ux=list(ux), steps=steps)))
"""


@pytest.mark.parametrize("version", sorted(FAKE_ROSS))
def test_both_ross_newmark_apis_get_the_same_forces(version, tmp_path):
    pkg = tmp_path / "ross"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(f"__version__ = {version!r}\n")
    (pkg / "utils.py").write_text(FAKE_ROSS[version] + FAKE_BODY)
    p = subprocess.run([sys.executable, "-c", PROBE, os.path.join(ROOT, "scripts")],
                       env=dict(os.environ, PYTHONPATH=str(tmp_path)), capture_output=True,
                       text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    res = json.loads(p.stdout)
    assert res["steps"] == 100  # 0.01 s of 1e-4 s steps
    # One value per 1e-3 s communication point, t = 1e-3 .. 1e-2 s: the LP disc's x force.
    want = [2e-4 * 100.0**2 * math.cos(100.0 * 1e-3 * (i + 1)) for i in range(10)]
    assert res["ux"] == pytest.approx(want, rel=1e-12, abs=0)
