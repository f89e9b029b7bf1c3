"""scripts/setup-system without root: it installs nothing, lets the main job through when what
it needs is there, and says exactly what to install when it is not.

The script runs on a PATH of its own (symbolic links to bash, ls, apt-get and, where the case has
them, the compilers) with an `id` that reports an ordinary user and no sudo, so it cannot install
anything, even when the tests run as root. The C library's start files and libclang are looked
for at fixed paths, present wherever the tests run.
"""
import os
import shutil
import subprocess

import pytest

from conftest import ROOT

SCRIPT = os.path.join(ROOT, "scripts", "setup-system")
APT = "apt-get install --no-install-recommends"


def run(tmp_path, purpose, tools):
    bindir = tmp_path / "bin"
    bindir.mkdir()
    for name in ("bash", "ls", "apt-get", *tools):
        path = shutil.which(name)
        assert path, f"{name} is not installed"
        (bindir / name).symlink_to(path)
    (bindir / "id").write_text("#!/bin/sh\necho 1000\n")
    (bindir / "id").chmod(0o755)
    p = subprocess.run([SCRIPT, "--for", purpose], env={"PATH": str(bindir)},
                       capture_output=True, text=True, timeout=60)
    return p.returncode, p.stderr


def test_run_goes_on_without_mingw_and_says_how_to_add_win64(tmp_path):
    rc, err = run(tmp_path, "run", ["cc"])
    assert rc == 0, err
    assert "binaries/linux64 alone" in err, err
    assert f"{APT} gcc-mingw-w64-x86-64, and rerun" in err, err
    assert "error" not in err, err


def test_run_without_a_c_linker_names_the_package(tmp_path):
    rc, err = run(tmp_path, "run", [])
    assert rc == 1, err
    assert "error: missing for --for run: gcc (no root and no password-less sudo)" in err, err
    assert f"{APT} gcc\n" in err, err


@pytest.mark.parametrize("purpose", ["run", "test"])
def test_nothing_is_missing_when_everything_is_there(tmp_path, purpose):
    tools = ["cc", "gcc", "x86_64-w64-mingw32-gcc", "x86_64-w64-mingw32-objdump", "valgrind"]
    if not all(shutil.which(t) for t in tools):
        pytest.fail("scripts/setup-system --for test installs " + ", ".join(tools))
    rc, err = run(tmp_path, purpose, tools)
    assert rc == 0, err
    assert err == f"setup-system: system packages for --for {purpose} present\n"


def test_the_tests_need_mingw_and_valgrind(tmp_path):
    rc, err = run(tmp_path, "test", ["gcc"])
    assert rc == 1, err
    missing = err.split("missing for --for test: ")[1].split(" (")[0].split()
    assert {"gcc-mingw-w64-x86-64", "binutils-mingw-w64-x86-64", "valgrind"} <= set(missing), err
    assert "gcc" not in missing, err
    assert f"{APT} {' '.join(missing)}\n" in err, err
