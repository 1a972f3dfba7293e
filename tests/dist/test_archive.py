"""The release FMUs of `make dist` (target/dist/*.fmu for FMI 2.0, target/dist/fmi3/*.fmu for
FMI 3.0), as archives: what they hold, what their binaries export and need. Run by
tests/dist/run.sh, which sets FMI2_HEADERS and FMI3_HEADERS to the official headers;
compares against the host build of `make fmu` (target/fmu, target/fmu/fmi3). Every test is
parametrized by FMI version, FMU and, where it applies, platform. The FMI 3 FMUs are
expected when the tree has the FMI 3 glue (fmi3-slave/)."""

import dataclasses
import os
import pathlib
import re
import struct
import subprocess
import zipfile

import pytest
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
IDS = ["PneumaticPFC", "PneumaticIPA"]

# The manylinux2014 baseline of the x86-64 binaries, and the libraries a Linux binary may
# need (the aarch64 one is linked against the cross glibc; its versions are printed by
# tests/dist/run.sh).
MAX_GLIBC = (2, 17)
LINUX_LIBS = {"libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
              "libgcc_s.so.1"}
LOADERS = {"elf64-x86-64": "ld-linux-x86-64.so.2", "elf64-littleaarch64": "ld-linux-aarch64.so.1"}
# DLLs that every Windows 10 and later has in System32 (and API sets, api-ms-win-*).
WINDOWS_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "ucrtbase.dll", "advapi32.dll",
                "bcrypt.dll", "bcryptprimitives.dll", "ws2_32.dll", "userenv.dll",
                "user32.dll", "shell32.dll", "ole32.dll", "secur32.dll", "synchronization.dll"}


@dataclasses.dataclass(frozen=True)
class Platform:
    """A platform folder of an FMU: its name, the library suffix, how objdump names its
    file format, the objdump that reads it, and whether the glibc baseline applies."""
    folder: str
    suffix: str
    file_format: str
    objdump: str
    glibc_baseline: bool = False

    @property
    def windows(self) -> bool:
        return self.suffix == ".dll"


@dataclasses.dataclass(frozen=True)
class Fmi:
    """One FMI version's release FMUs."""
    version: str
    dist: pathlib.Path
    host: pathlib.Path
    host_platform: str
    platforms: tuple[Platform, ...]

    def __str__(self) -> str:
        return f"fmi{self.version}"


FMI2 = Fmi("2", ROOT / "target" / "dist", ROOT / "target" / "fmu", "linux64", (
    Platform("linux64", ".so", "elf64-x86-64", "objdump", glibc_baseline=True),
    Platform("win64", ".dll", "pei-x86-64", "x86_64-w64-mingw32-objdump"),
))
FMI3 = Fmi("3", ROOT / "target" / "dist" / "fmi3", ROOT / "target" / "fmu" / "fmi3",
           "x86_64-linux", (
    Platform("x86_64-linux", ".so", "elf64-x86-64", "objdump", glibc_baseline=True),
    Platform("x86_64-windows", ".dll", "pei-x86-64", "x86_64-w64-mingw32-objdump"),
    Platform("aarch64-linux", ".so", "elf64-littleaarch64", "aarch64-linux-gnu-objdump"),
))
VERSIONS = [FMI2] + ([FMI3] if (ROOT / "fmi3-slave").is_dir() else [])
FMUS = [pytest.param(v, i, id=f"{v}-{i}") for v in VERSIONS for i in IDS]
BINARIES = [pytest.param(v, i, p, id=f"{v}-{i}-{p.folder}")
            for v in VERSIONS for i in IDS for p in v.platforms]
LINUX = [b for b in BINARIES if not b.values[2].windows]
WINDOWS = [b for b in BINARIES if b.values[2].windows]


def run(*cmd: str) -> str:
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def fmi2_functions() -> set[str]:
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


def fmi3_functions() -> set[str]:
    """Every function fmi3Functions.h declares (`FMI3_Export fmi3XTYPE fmi3X;`): an FMI 3
    FMU exports them all, those of the interfaces it does not implement included (they
    return fmi3Error)."""
    header = pathlib.Path(os.environ["FMI3_HEADERS"]) / "fmi3Functions.h"
    names = set(re.findall(r"^\s*FMI3_Export\s+fmi3\w+TYPE\s+(fmi3\w+)\s*;", header.read_text(),
                           re.MULTILINE))
    assert len(names) == 75, len(names)
    return names


HEADER_FUNCTIONS = {"2": fmi2_functions, "3": fmi3_functions}


def binary(out: pathlib.Path, identifier: str, platform: Platform) -> pathlib.Path:
    return out / "binaries" / platform.folder / f"{identifier}{platform.suffix}"


@pytest.fixture(scope="module")
def unzip(tmp_path_factory):
    """unzip(fmi, identifier): the directory of that release FMU, unzipped once."""
    done: dict[tuple[str, str], pathlib.Path] = {}

    def get(fmi: Fmi, identifier: str) -> pathlib.Path:
        key = (fmi.version, identifier)
        if key not in done:
            out = tmp_path_factory.mktemp(f"{fmi}-{identifier}")
            with zipfile.ZipFile(fmi.dist / f"{identifier}.fmu") as z:
                z.extractall(out)
            done[key] = out
        return done[key]

    return get


@pytest.mark.parametrize("fmi,identifier", FMUS)
def test_validate_fmu(fmi, identifier):
    assert validate_fmu(str(fmi.dist / f"{identifier}.fmu")) == []


@pytest.mark.parametrize("fmi,identifier", FMUS)
def test_archive_holds_exactly_the_host_files_and_every_binary(fmi, identifier):
    with zipfile.ZipFile(fmi.dist / f"{identifier}.fmu") as d, \
            zipfile.ZipFile(fmi.host / f"{identifier}.fmu") as h:
        host_files = {n for n in h.namelist() if not n.startswith("binaries/")}
        assert h.namelist().count(f"binaries/{fmi.host_platform}/{identifier}.so") == 1
        expected = host_files | {f"binaries/{p.folder}/{identifier}{p.suffix}"
                                 for p in fmi.platforms}
        assert sorted(d.namelist()) == sorted(expected)
        assert "modelDescription.xml" in host_files
        assert any(n.startswith("documentation/") for n in host_files)
        for name in host_files:
            assert d.read(name) == h.read(name), f"{name} differs from make fmu's"


def elf_exports(platform: Platform, so: pathlib.Path) -> set[str]:
    exported = set()
    for line in run(platform.objdump, "-T", str(so)).splitlines():
        fields = line.split()
        # value flags... section size [version] name; defined functions only.
        if len(fields) >= 6 and "DF" in fields and "*UND*" not in fields:
            exported.add(fields[-1])
    return exported


def pe_exports_and_imports(dll: pathlib.Path) -> tuple[set[str], set[str]]:
    text = run("x86_64-w64-mingw32-objdump", "-p", str(dll))
    imports = {n.lower() for n in re.findall(r"^\s*DLL Name:\s*(\S+)", text, re.MULTILINE)}
    table = text.split("[Ordinal/Name Pointer] Table", 1)
    assert len(table) == 2, "no export name table"
    exports = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)\s*$", table[1].split("\n\n", 1)[0],
                             re.MULTILINE))
    return exports, imports


@pytest.mark.parametrize("fmi,identifier,platform", BINARIES)
def test_exports_match_the_header(fmi, identifier, platform, unzip):
    lib = binary(unzip(fmi, identifier), identifier, platform)
    assert f"file format {platform.file_format}" in run(platform.objdump, "-f", str(lib))
    if platform.windows:
        exported, _ = pe_exports_and_imports(lib)
    else:
        exported = elf_exports(platform, lib)
    prefix = f"fmi{fmi.version}"
    assert {n for n in exported if n.startswith(prefix)} == HEADER_FUNCTIONS[fmi.version]()


@pytest.mark.parametrize("fmi,identifier,platform", LINUX)
def test_linux_needs_known_libraries_and_x86_64_glibc_2_17(fmi, identifier, platform, unzip):
    so = str(binary(unzip(fmi, identifier), identifier, platform))
    versions = {(int(a), int(b))
                for a, b in re.findall(r"GLIBC_(\d+)\.(\d+)", run(platform.objdump, "-T", so))}
    assert versions, "no GLIBC symbol version found"
    if platform.glibc_baseline:
        assert max(versions) <= MAX_GLIBC, f"needs GLIBC_{max(versions)[0]}.{max(versions)[1]}"
    needed = set(re.findall(r"^\s*NEEDED\s+(\S+)", run(platform.objdump, "-p", so), re.MULTILINE))
    allowed = LINUX_LIBS | {LOADERS[platform.file_format]}
    assert needed and needed <= allowed, f"needs {sorted(needed - allowed)}"


@pytest.mark.parametrize("fmi,identifier,platform", WINDOWS)
def test_windows_imports_only_windows_dlls(fmi, identifier, platform, unzip):
    _, imports = pe_exports_and_imports(binary(unzip(fmi, identifier), identifier, platform))
    assert imports, "no imports found"
    foreign = {n for n in imports if n not in WINDOWS_DLLS and not n.startswith("api-ms-win-")}
    assert not foreign, f"imports DLLs that Windows does not ship: {sorted(foreign)}"


# tools/build-dist.sh's SOURCE_DATE_EPOCH: the date every PE timestamp carries, so that the
# same sources give the same archive bytes.
PE_TIMESTAMP = 315532800  # 1980-01-01


@pytest.mark.parametrize("fmi,identifier,platform", WINDOWS)
def test_windows_timestamps_are_the_fixed_date(fmi, identifier, platform, unzip):
    dll = binary(unzip(fmi, identifier), identifier, platform)
    data = dll.read_bytes()
    pe = struct.unpack_from("<I", data, 0x3C)[0]
    assert data[pe:pe + 4] == b"PE\0\0"
    assert struct.unpack_from("<I", data, pe + 8)[0] == PE_TIMESTAMP  # the COFF header's
    exports = re.findall(r"^Time/Date stamp\s+([0-9a-f]+)\s*$",
                         run("x86_64-w64-mingw32-objdump", "-p", str(dll)), re.MULTILINE)
    assert exports and {int(s, 16) for s in exports} == {PE_TIMESTAMP}
