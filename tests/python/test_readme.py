"""The README's fmpy example runs as written."""
import os
import re
import subprocess
import sys

from conftest import ROOT


def test_readme_python_example(fmu):
    text = open(os.path.join(ROOT, "README.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    assert "target/fmu/DualRotorCasing.fmu" in blocks[0]
    code = blocks[0].replace("target/fmu/DualRotorCasing.fmu", fmu)
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True, capture_output=True, text=True)
    assert float(out.stdout.strip()) > 0.0, "the Table 2 case rubs within 0.5 s"
