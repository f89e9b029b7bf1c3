"""binaries/linux64 of the packed FMU loads on glibc 2.17 and newer (RHEL 7/8, Ubuntu 20.04).

A shared library states the symbol versions it needs from each library in its ELF section
SHT_GNU_verneed (`.gnu.version_r`, what `readelf -V` prints): the dynamic loader refuses the
library when the system's glibc lacks one of them. This reads that section from the .so inside
the .fmu and fails on any GLIBC_x.y above the baseline that scripts/build-fmu links against.
"""
import re
import shutil
import struct
import subprocess
import zipfile

import pytest

BASELINE = (2, 17)
SO = "binaries/linux64/DualRotorCasing.so"
SHT_GNU_VERNEED = 0x6FFFFFFE
# The libraries of glibc itself; anything else (libgcc_s, libstdc++) is not on every system.
GLIBC_LIBS = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1", "ld-linux-x86-64.so.2"}


def version_needs(elf):
    """[(library, version name)] from the ELF64 little-endian image `elf`'s SHT_GNU_verneed."""
    assert elf[:4] == b"\x7fELF" and elf[4] == 2 and elf[5] == 1, "not an ELF64 little-endian file"
    shoff, = struct.unpack_from("<Q", elf, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", elf, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", elf, shoff + i * shentsize) for i in range(shnum)]
    needs = []
    for _name, sh_type, _flags, _addr, off, _size, link, info, _align, _entsize in sections:
        if sh_type != SHT_GNU_VERNEED:
            continue
        strtab = sections[link][4]

        def string(at):
            end = elf.index(b"\0", strtab + at)
            return elf[strtab + at:end].decode()

        vn = off
        for _ in range(info):
            _version, cnt, file, aux, nxt = struct.unpack_from("<HHIII", elf, vn)
            va = vn + aux
            for _ in range(cnt):
                _hash, _vflags, _other, name, vnext = struct.unpack_from("<IHHII", elf, va)
                needs.append((string(file), string(name)))
                va += vnext
            vn += nxt
    return needs


def test_linux64_needs_nothing_above_the_glibc_baseline(fmu):
    with zipfile.ZipFile(fmu) as z:
        elf = z.read(SO)
    needs = version_needs(elf)
    glibc = [(lib, v) for lib, v in needs if v.startswith("GLIBC_") and v[6:7].isdigit()]
    assert glibc, f"no GLIBC_ version needs read from {SO}: {needs}"
    above = [(lib, v) for lib, v in glibc if tuple(int(x) for x in v[6:].split(".")) > BASELINE]
    assert above == [], f"{SO} needs glibc newer than {BASELINE[0]}.{BASELINE[1]}: {above}"
    assert {lib for lib, _ in needs} <= GLIBC_LIBS, f"{SO} needs versions from non-glibc libraries: {needs}"


def test_the_reader_agrees_with_readelf(fmu, tmp_path):
    """The ELF reader above against binutils' `readelf -V` on the same library."""
    readelf = shutil.which("readelf")
    if readelf is None:
        pytest.skip("readelf (binutils) not installed")
    with zipfile.ZipFile(fmu) as z:
        elf = z.read(SO)
    so = tmp_path / "DualRotorCasing.so"
    so.write_bytes(elf)
    out = subprocess.run([readelf, "-V", "-W", str(so)], check=True, capture_output=True, text=True).stdout
    section = out[out.index(".gnu.version_r"):]
    want, lib = [], None
    for line in section.splitlines():
        m = re.search(r"File: (\S+)", line)
        if m:
            lib = m.group(1)
        m = re.search(r"Name: (\S+)\s+Flags", line)
        if m:
            want.append((lib, m.group(1)))
    assert want and sorted(version_needs(elf)) == sorted(want)
