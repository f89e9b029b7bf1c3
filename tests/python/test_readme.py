"""The README's fmpy example runs as written and prints the value the README shows."""
import os
import re
import subprocess
import sys

from conftest import ROOT


def printed_value(line):
    """The number a code line's comment shows (`# 799.66... (N)`) and its precision: one unit
    of its last printed digit (so a truncated or a rounded print both fall within it)."""
    m = re.search(r"#\s*(-?\d+)(?:\.(\d+))?", line)
    assert m, f"no printed value in the README's comment: {line!r}"
    decimals = len(m.group(2) or "")
    return float(m.group(0).lstrip("# ")), 10.0 ** -decimals


def test_printed_value_parses():
    assert printed_value("print(x)  # 799.66... (N): rubs") == (799.66, 0.01)
    assert printed_value("print(x)  # 12 (N)") == (12.0, 1.0)


def test_readme_python_example(fmu):
    text = open(os.path.join(ROOT, "README.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    assert "target/fmu/DualRotorCasing.fmu" in blocks[0]
    prints = [ln for ln in blocks[0].splitlines() if ln.startswith("print(")]
    assert len(prints) == 1, prints
    expected, unit = printed_value(prints[0])
    code = blocks[0].replace("target/fmu/DualRotorCasing.fmu", fmu)
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True)
    value = float(out.stdout.strip())
    # The README's number to its printed precision: within one unit of its last digit.
    assert abs(value - expected) < unit, (
        f"the README's example prints {value!r}, the README shows {expected} (to {unit:g})")
