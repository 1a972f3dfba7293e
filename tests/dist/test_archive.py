"""The release FMUs of `make dist` (target/dist/*.fmu), as archives: what they hold, what
their binaries export and need. Run by tests/dist/run.sh, which sets FMI2_HEADERS to the
official FMI 2.0 headers; compares against the host build of `make fmu` (target/fmu)."""

import os
import pathlib
import re
import subprocess
import zipfile

import pytest
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
IDS = ["PneumaticPFC", "PneumaticIPA"]

# The manylinux2014 baseline, and the libraries a manylinux2014 binary may need.
MAX_GLIBC = (2, 17)
LINUX_LIBS = {"libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
              "libgcc_s.so.1", "ld-linux-x86-64.so.2"}
# DLLs that every Windows 10 and later has in System32 (and API sets, api-ms-win-*).
WINDOWS_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "ucrtbase.dll", "advapi32.dll",
                "bcrypt.dll", "bcryptprimitives.dll", "ws2_32.dll", "userenv.dll",
                "user32.dll", "shell32.dll", "ole32.dll", "secur32.dll", "synchronization.dll"}


def dist(identifier: str) -> pathlib.Path:
    return ROOT / "target" / "dist" / f"{identifier}.fmu"


def host(identifier: str) -> pathlib.Path:
    return ROOT / "target" / "fmu" / f"{identifier}.fmu"


def run(*cmd: str) -> str:
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


@pytest.fixture(scope="module")
def header_functions() -> set[str]:
    """The functions fmi2Functions.h declares (`FMI2_Export fmi2XTYPE fmi2X;`) for an FMU
    that implements Co-Simulation only (both FMUs' modelDescription.xml): the common ones
    and those after the header's "Functions for FMI2 for Co-Simulation", not those after
    "... for Model Exchange"."""
    header = pathlib.Path(os.environ["FMI2_HEADERS"]) / "fmi2Functions.h"
    section, names = "common", {"common": set(), "Model Exchange": set(), "Co-Simulation": set()}
    for line in header.read_text().splitlines():
        heading = re.match(r"^Functions for FMI2 for (Model Exchange|Co-Simulation)\s*$", line)
        # (The header's introduction has the same headings, before any declaration.)
        if heading and names["common"]:
            section = heading.group(1)
        declared = re.match(r"^\s*FMI2_Export\s+fmi2\w+TYPE\s+(fmi2\w+)\s*;", line)
        if declared:
            names[section].add(declared.group(1))
    sizes = {k: len(v) for k, v in names.items()}
    assert sizes == {"common": 25, "Model Exchange": 10, "Co-Simulation": 9}, sizes
    return names["common"] | names["Co-Simulation"]


@pytest.fixture(scope="module", params=IDS)
def unzipped(request, tmp_path_factory):
    """(identifier, directory) of the release FMU unzipped."""
    out = tmp_path_factory.mktemp(request.param)
    with zipfile.ZipFile(dist(request.param)) as z:
        z.extractall(out)
    return request.param, out


@pytest.mark.parametrize("identifier", IDS)
def test_validate_fmu(identifier):
    assert validate_fmu(str(dist(identifier))) == []


@pytest.mark.parametrize("identifier", IDS)
def test_archive_holds_exactly_the_host_files_and_both_binaries(identifier):
    with zipfile.ZipFile(dist(identifier)) as d, zipfile.ZipFile(host(identifier)) as h:
        host_files = {n for n in h.namelist() if not n.startswith("binaries/")}
        assert h.namelist().count(f"binaries/linux64/{identifier}.so") == 1
        expected = host_files | {f"binaries/linux64/{identifier}.so",
                                 f"binaries/win64/{identifier}.dll"}
        assert sorted(d.namelist()) == sorted(expected)
        assert "modelDescription.xml" in host_files
        assert any(n.startswith("documentation/") for n in host_files)
        for name in host_files:
            assert d.read(name) == h.read(name), f"{name} differs from make fmu's"


def test_linux64_exports_match_the_header(unzipped, header_functions):
    identifier, out = unzipped
    so = out / "binaries" / "linux64" / f"{identifier}.so"
    assert "file format elf64-x86-64" in run("objdump", "-f", str(so))
    exported = set()
    for line in run("objdump", "-T", str(so)).splitlines():
        fields = line.split()
        # value flags... section size [version] name; defined functions only.
        if len(fields) >= 6 and "DF" in fields and "*UND*" not in fields:
            exported.add(fields[-1])
    assert {n for n in exported if n.startswith("fmi2")} == header_functions


def test_linux64_needs_glibc_2_17_and_manylinux_libraries_only(unzipped):
    identifier, out = unzipped
    so = str(out / "binaries" / "linux64" / f"{identifier}.so")
    versions = {(int(a), int(b)) for a, b in re.findall(r"GLIBC_(\d+)\.(\d+)", run("objdump", "-T", so))}
    assert versions, "no GLIBC symbol version found"
    assert max(versions) <= MAX_GLIBC, f"needs GLIBC_{max(versions)[0]}.{max(versions)[1]}"
    needed = set(re.findall(r"^\s*NEEDED\s+(\S+)", run("objdump", "-p", so), re.MULTILINE))
    assert needed and needed <= LINUX_LIBS, f"needs {sorted(needed - LINUX_LIBS)}"


def pe_exports_and_imports(dll: pathlib.Path) -> tuple[set[str], set[str]]:
    text = run("x86_64-w64-mingw32-objdump", "-p", str(dll))
    imports = {n.lower() for n in re.findall(r"^\s*DLL Name:\s*(\S+)", text, re.MULTILINE)}
    table = text.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, "no export name table"
    exports = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table[1].split("\n\n", 1)[0],
                             re.MULTILINE))
    return exports, imports


def test_win64_exports_match_the_header(unzipped, header_functions):
    identifier, out = unzipped
    dll = out / "binaries" / "win64" / f"{identifier}.dll"
    assert "file format pei-x86-64" in run("x86_64-w64-mingw32-objdump", "-f", str(dll))
    exports, _ = pe_exports_and_imports(dll)
    assert {n for n in exports if n.startswith("fmi2")} == header_functions


def test_win64_imports_only_windows_dlls(unzipped):
    identifier, out = unzipped
    _, imports = pe_exports_and_imports(out / "binaries" / "win64" / f"{identifier}.dll")
    assert imports, "no imports found"
    foreign = {n for n in imports if n not in WINDOWS_DLLS and not n.startswith("api-ms-win-")}
    assert not foreign, f"imports DLLs that Windows does not ship: {sorted(foreign)}"
