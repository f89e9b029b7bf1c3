"""docs/fmpy-input-derivatives.md: the FMU2Slave master loop runs as written, and the speed
ramps within every step.

The check is a closed form, not a value the FMU produced before: with the speed ramping from
rest at a constant rate a, the spool angle after T is a T^2 / 2 exactly (the FMU integrates the
angle with the trapezoidal rule, exact for a linear speed; the block prints six decimals). Held over each step instead, the
speed gives a T^2 / 2 (1 - H / T), the figure the page gives for the loop without
setRealInputDerivatives.
"""
import math
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

PAGE = os.path.join(ROOT, "docs", "fmpy-input-derivatives.md")
DERIVATIVES = "    slave.setRealInputDerivatives(speeds, [1, 1], [a, -1.7 * a])  # order 1: the slope\n"
T, H, RPM = 0.5, 1e-3, 3000.0


def page():
    return open(PAGE).read()


def block():
    blocks = re.findall(r"```python\n(.*?)```", page(), re.S)
    assert len(blocks) == 1
    assert "target/fmu/DualRotorCasing.fmu" in blocks[0]
    return blocks[0]


def run(code, fmu):
    code = code.replace("target/fmu/DualRotorCasing.fmu", fmu)
    p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    m = re.fullmatch(r"(\S+) rad\n", p.stdout)
    assert m, p.stdout
    return float(m.group(1))


def documented(pattern):
    """The number the page gives where `pattern` (its spaces any white space) matches."""
    m = re.search(pattern.replace(" ", r"\s+"), page())
    assert m, pattern
    return float(m.group(1))


def test_documented_loop_ramps_the_speed_within_each_step(fmu):
    code = block()
    angle = run(code, fmu)
    a = RPM * math.pi / 30.0 / T
    # The trapezoidal angle of a linear speed is exact: the six printed decimals are the
    # closed form's (0.157 rad apart from the held speed's below).
    assert angle == pytest.approx(a * T * T / 2.0, rel=0, abs=5e-7)
    assert angle == pytest.approx(25.0 * math.pi, rel=0, abs=5e-7)
    # The figure in the block's comment is the printed one (six decimals).
    printed = documented(r"# ([0-9.]+) rad, a T\^2 / 2")
    assert f"{angle:.6f}" == f"{printed:.6f}"


def test_without_derivatives_the_speed_is_held_over_each_step(fmu):
    code = block()
    assert DERIVATIVES in code
    angle = run(code.replace(DERIVATIVES, ""), fmu)
    a = RPM * math.pi / 30.0 / T
    assert angle == pytest.approx(a * T * T / 2.0 * (1.0 - H / T), rel=0, abs=5e-7)
    held = documented(r"removed holds each speed over its step and prints ([0-9.]+) rad")
    assert f"{angle:.6f}" == f"{held:.6f}"
    # The shortfall the page quotes, a T H / 2.
    shortfall = documented(r"for the run below, ([0-9.]+) rad of")
    assert f"{a * T * H / 2.0:.3f}" == f"{shortfall:.3f}"
