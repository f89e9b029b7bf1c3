import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
FMU = os.path.join(TARGET, "fmu", "DualRotorCasing.fmu")
BIN = os.path.join(TARGET, "release", "dual-rotor")


@pytest.fixture(scope="session")
def fmu():
    """The packed FMU (scripts/test builds it with scripts/build-fmu before pytest)."""
    if not os.path.exists(FMU):
        subprocess.run([os.path.join(ROOT, "scripts", "build-fmu")], check=True)
    return FMU
