"""The FMU's win64 binary as a Windows importer loads it: the archive holds both binaries, the
DLL exports the 34 fmi2 functions and imports only DLLs that every Windows 10 has, and a C
driver (tests/win64/driver.c) built with MinGW-w64 and run under wine loads it with LoadLibrary,
runs the Table 2 case for 0.2 s with a Windows-style resource URI, saves and restores an FMU
state, and prints the same outputs as the same driver built natively against the linux64 .so.

Needs x86_64-w64-mingw32-gcc, x86_64-w64-mingw32-objdump and wine64 (scripts/setup-system
installs them; scripts/test runs it first). Wine runs in a private prefix under target/, quiet
(WINEDEBUG=-all).
"""
import csv
import os
import re
import shutil
import subprocess
import urllib.parse
import zipfile

import pytest

from conftest import ROOT, TARGET

WORK = os.path.join(TARGET, "win64-test")
# A space in the path, so that the resource URI carries a %20 for the DLL to decode.
UNPACKED = os.path.join(WORK, "unpacked fmu")
MINGW_GCC = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"

# FMI 2.0.5, 2.3: the common and the Co-Simulation functions.
FMI2_FUNCTIONS = {
    "fmi2" + f
    for f in """GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance
    SetupExperiment EnterInitializationMode ExitInitializationMode Terminate Reset GetReal
    GetInteger GetBoolean GetString SetReal SetInteger SetBoolean SetString GetFMUstate
    SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate
    GetDirectionalDerivative SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep
    GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus""".split()
}

# DLLs the win64 binary may import, all part of every Windows 10 installation. Rust's standard
# library (x86_64-pc-windows-gnu) links these; a new import outside the list fails the test.
ALLOWED_IMPORTS = {
    "kernel32.dll",  # the Win32 base API
    "ntdll.dll",  # the NT native API (NtWriteFile, RtlNtStatusToDosError, ...)
    "msvcrt.dll",  # the system C runtime that MinGW-w64's CRT builds on (in Windows since NT 4)
    "bcryptprimitives.dll",  # ProcessPrng: std's random seed source (Windows 10 and later)
    "userenv.dll",  # GetUserProfileDirectoryW (std::env::home_dir)
    "ws2_32.dll",  # Winsock 2 (std::net), linked by std whether or not it is used
    "advapi32.dll",  # SystemFunction036 / RtlGenRandom, what older std versions seeded from
}
# API sets resolve to system DLLs through the loader (Windows 8 and later); std imports
# api-ms-win-core-synch-l1-2-0.dll for WaitOnAddress / WakeByAddress*.
ALLOWED_API_SET = re.compile(r"api-ms-win-core-[a-z0-9-]+\.dll")


def tool(name):
    path = shutil.which(name)
    if path is None:
        pytest.fail(f"{name} not found: run scripts/setup-system (Debian package "
                    "gcc-mingw-w64-x86-64 / binutils-mingw-w64-x86-64)")
    return path


def wine_loader():
    for p in (shutil.which("wine64"), "/usr/lib/wine/wine64"):
        if p and os.access(p, os.X_OK):
            return p
    pytest.fail("wine64 not found: run scripts/setup-system (Debian package wine64)")


def wine_env():
    env = dict(os.environ)
    env["WINEPREFIX"] = os.path.join(WORK, "wineprefix")
    env["WINEDEBUG"] = "-all"
    # No desktop integration, no Mono/Gecko installer prompts while the prefix is created.
    env["WINEDLLOVERRIDES"] = "mscoree,mshtml=;winemenubuilder.exe=d"
    env.pop("DISPLAY", None)
    return env


def windows_path(path):
    """A Linux path as wine's Z: drive sees it."""
    return "Z:" + os.path.abspath(path).replace("/", "\\")


@pytest.fixture(scope="module")
def unpacked(fmu):
    shutil.rmtree(UNPACKED, ignore_errors=True)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(UNPACKED)
    return UNPACKED


@pytest.fixture(scope="module")
def dll(unpacked):
    return os.path.join(unpacked, "binaries", "win64", "DualRotorCasing.dll")


@pytest.fixture(scope="module")
def drivers():
    """The driver built for Windows (with the test-only bcryptprimitives.dll beside it) and
    for Linux."""
    os.makedirs(WORK, exist_ok=True)
    src = os.path.join(ROOT, "tests", "win64")
    flags = ["-std=c99", "-O1", "-Wall", "-Wextra", "-Werror"]
    exe = os.path.join(WORK, "driver.exe")
    subprocess.run([tool(MINGW_GCC), *flags, "-D__USE_MINGW_ANSI_STDIO=1", "-o", exe,
                    os.path.join(src, "driver.c")], check=True)
    # Wine 8 has no bcryptprimitives.dll; the loader finds this one in the driver's folder.
    subprocess.run([tool(MINGW_GCC), *flags, "-shared", "-o",
                    os.path.join(WORK, "bcryptprimitives.dll"),
                    os.path.join(src, "bcryptprimitives.c"), "-ladvapi32"], check=True)
    native = os.path.join(WORK, "driver")
    subprocess.run(["gcc", *flags, "-o", native, os.path.join(src, "driver.c"), "-ldl", "-lm"],
                   check=True)
    yield exe, native
    # End the wineserver this prefix started, rather than leave it lingering.
    server = shutil.which("wineserver") or "/usr/lib/wine/wineserver64"
    if os.access(server, os.X_OK):
        subprocess.run([server, "-k"], env=wine_env(), check=False)


def run_wine(exe, dll, unpacked, uri):
    return subprocess.run([wine_loader(), exe, windows_path(dll), windows_path(unpacked), uri],
                          env=wine_env(), capture_output=True, text=True, timeout=600)


def rows(text):
    return list(csv.reader(text.splitlines()))


def objdump(dll):
    return subprocess.run([tool(MINGW_OBJDUMP), "-p", dll], check=True, capture_output=True,
                          text=True).stdout


def test_archive_lists_both_binaries(fmu):
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
    assert "binaries/linux64/DualRotorCasing.so" in names
    assert "binaries/win64/DualRotorCasing.dll" in names
    # The wine test's stand-in is never packed.
    assert not [n for n in names if "bcryptprimitives" in n.lower()], names


def test_dll_exports_the_34_fmi2_functions(dll):
    text = objdump(dll)
    table = text.split("[Ordinal/Name Pointer] Table", 1)[1]
    exports = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table, re.M))
    assert len(FMI2_FUNCTIONS) == 34
    assert exports == FMI2_FUNCTIONS


def test_dll_imports_only_windows10_system_dlls(dll):
    imports = [m.lower() for m in re.findall(r"DLL Name: (\S+)", objdump(dll))]
    assert "kernel32.dll" in imports
    unknown = [d for d in imports if d not in ALLOWED_IMPORTS and not ALLOWED_API_SET.fullmatch(d)]
    assert unknown == [], f"the DLL imports {unknown}, which Windows 10 may lack"


@pytest.fixture(scope="module")
def linux_rows(drivers, unpacked):
    native = drivers[1]
    so = os.path.join(unpacked, "binaries", "linux64", "DualRotorCasing.so")
    uri = "file://" + urllib.parse.quote(os.path.join(unpacked, "resources")) + "/"
    r = subprocess.run([native, so, unpacked, uri], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    out = rows(r.stdout)
    assert len(out) == 1 + 20 and len(out[0]) > 100, out[:1]
    return out


def resource_uri(unpacked, form):
    # file:///Z:/.../unpacked%20fmu/resources/ or file:/Z:/... ; wine maps Z: to /.
    path = "/Z:" + urllib.parse.quote(os.path.join(unpacked, "resources")) + "/"
    return {"file:///": "file://" + path, "file:/": "file:" + path}[form]


@pytest.mark.parametrize("form", ["file:///", "file:/"])
def test_wine_run_matches_linux(drivers, dll, unpacked, linux_rows, form):
    uri = resource_uri(unpacked, form)
    assert "%20" in uri
    r = run_wine(drivers[0], dll, unpacked, uri)
    assert r.returncode == 0, f"driver.exe under wine, {uri}: exit {r.returncode}\n{r.stderr}"
    win = rows(r.stdout)
    assert win[0] == linux_rows[0]
    assert len(win) == len(linux_rows)
    assert any(row[1] == "1" for row in win[1:]), "the 0.2 s include rub contact"
    # Within 1e-9 of each output's largest magnitude over the run: the two C runtimes' libm
    # round sin and cos differently, which an output passing near zero shows relative to itself.
    scale = [max(abs(float(row[j])) for row in linux_rows[1:]) for j in range(2, len(win[0]))]
    for w, l in zip(win[1:], linux_rows[1:]):
        assert w[:2] == l[:2], (w[:2], l[:2])
        for name, a, b, s in zip(win[0][2:], w[2:], l[2:], scale):
            a, b = float(a), float(b)
            assert abs(a - b) <= 1e-9 * s, (l[0], name, a, b, s)


def test_wine_run_fails_without_its_resources(drivers, dll, unpacked):
    # The driver's warning check is what proves the URI above was followed: a folder without
    # the geometry makes the FMU fall back to the bundled one, with a warning.
    r = run_wine(drivers[0], dll, unpacked, "file:///Z:/nonexistent%20dir/resources/")
    assert r.returncode == 1, r.stderr
    assert "bundled" in r.stderr and "nonexistent dir" in r.stderr, r.stderr
