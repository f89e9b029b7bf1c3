"""scripts/setup-python: an interpreter chosen for one script (PYTHON, as
`PYTHON=ross-venv/bin/python scripts/compare-newmark` sets it) never rebuilds .venv/.

The script runs on a copy of itself and of requirements.txt in a temporary tree with an
up-to-date .venv/ (a stamp in the format the script documents: the sha256 of the requirements'
sha256 and the line `python X.Y.Z`), so a regression cannot touch the project's own .venv/.
PYTHON points at a stand-in interpreter that only records that it was called. Nothing is
installed and nothing is fetched: the script must see that .venv/ is up to date.
"""
import hashlib
import os
import shutil
import subprocess
import sys

from conftest import ROOT


def _tree(tmp_path):
    root = tmp_path / "repo"
    (root / "scripts").mkdir(parents=True)
    for name in ("setup-python", "requirements.txt"):
        shutil.copy2(os.path.join(ROOT, "scripts", name), root / "scripts" / name)
    venv = root / ".venv"
    (venv / "bin").mkdir(parents=True)
    (venv / "bin" / "python").symlink_to(sys.executable)
    schema = venv / "share" / "ssp-1.0" / "SystemStructureDescription.xsd"
    schema.parent.mkdir(parents=True)
    schema.write_text("<xs:schema/>\n")
    return root, venv


def _stamp(requirements, version):
    req = hashlib.sha256(requirements.read_bytes()).hexdigest()
    return hashlib.sha256(f"{req}\npython {version}\n".encode()).hexdigest() + "\n"


def _snapshot(venv):
    return {str(p.relative_to(venv)): (p.lstat().st_ino, p.lstat().st_mtime_ns)
            for p in [venv, *venv.rglob("*")]}


def test_python_for_one_script_leaves_the_venv_alone(tmp_path):
    root, venv = _tree(tmp_path)
    # The interpreter setup-python uses: python3 on PATH, here the one running this test.
    bindir = tmp_path / "bin"
    bindir.mkdir()
    (bindir / "python3").symlink_to(sys.executable)
    version = "%d.%d.%d" % sys.version_info[:3]
    (venv / ".requirements.sha256").write_text(_stamp(root / "scripts" / "requirements.txt",
                                                      version))
    stamp_before = (venv / ".requirements.sha256").read_text()
    before = _snapshot(venv)

    # A different interpreter that would, if used, leave a mark (and give another version).
    marker = tmp_path / "other-python-was-run"
    other = tmp_path / "other-python"
    other.write_text(f"#!/bin/sh\ntouch '{marker}'\necho 2.7.0\n")
    other.chmod(0o755)

    env = {k: v for k, v in os.environ.items() if k != "SETUP_PYTHON"}
    env["PATH"] = f"{bindir}{os.pathsep}{env.get('PATH', '/usr/bin:/bin')}"
    env["PYTHON"] = str(other)
    p = subprocess.run([str(root / "scripts" / "setup-python")], env=env, capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert f"up to date (.venv, Python {version})" in p.stderr, p.stderr
    assert not marker.exists(), "setup-python ran the interpreter given in PYTHON"
    assert (venv / ".requirements.sha256").read_text() == stamp_before
    assert _snapshot(venv) == before, "setup-python changed .venv/"


def test_setup_python_interpreter_is_chosen_by_its_own_variable(tmp_path):
    """SETUP_PYTHON does choose the interpreter: one of another version than the venv's
    recreates .venv/ (in the temporary tree; the stand-in creates nothing, so the run then
    fails at the pip install, before any network access)."""
    root, venv = _tree(tmp_path)
    version = "%d.%d.%d" % sys.version_info[:3]
    (venv / ".requirements.sha256").write_text(_stamp(root / "scripts" / "requirements.txt",
                                                      version))
    marker = tmp_path / "setup-python-interpreter-was-run"
    other = tmp_path / "other-python"
    other.write_text(f"#!/bin/sh\ntouch '{marker}'\necho 2.7.0\n")
    other.chmod(0o755)
    env = dict(os.environ, SETUP_PYTHON=str(other))
    p = subprocess.run([str(root / "scripts" / "setup-python")], env=env, capture_output=True,
                       text=True, timeout=60, stdin=subprocess.DEVNULL)
    assert marker.exists(), p.stderr
    assert f"recreating .venv (was Python {version}, now 2.7.0)" in p.stderr, p.stderr
    assert p.returncode != 0
