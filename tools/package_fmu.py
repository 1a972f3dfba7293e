#!/usr/bin/env python3
"""Packages an FMU: modelDescription.xml, the shared libraries (as
binaries/<platform>/<modelIdentifier>.<so|dll|dylib>) and the documentation (templates *.in
get the variable table), zipped; an FMI 3.0 modelDescription.xml gets FMI 3 platform folders
(binaries/x86_64-linux/...) and terminalsAndIcons/icon.png, a block icon drawn here. The
defaults package the controller's host build as
target/fmu/PneumaticPFC.fmu; `make dist` passes one --binary per platform. The archive is
reproducible: entries in a fixed order, fixed timestamps and permissions. Standard library
only.

usage: package_fmu.py [--library PATH | --binary PLATFORM=PATH ...] [--model-description PATH]
                      [--documentation DIR] [--out PATH]
"""
import argparse
import html
import pathlib
import sys
import struct
import xml.etree.ElementTree as ET
import zipfile
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent


def variable_table(model_description: pathlib.Path) -> str:
    """The variables of modelDescription.xml as an HTML table."""
    root = ET.parse(model_description).getroot()
    rows = ["<table>", "<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>"
            "<th>start</th><th>unit</th><th>description</th></tr>"]
    fmi3 = root.get("fmiVersion", "").startswith("3")
    for sv in (root.find("ModelVariables") if fmi3 else root.iter("ScalarVariable")):
        typ = sv if fmi3 else next(iter(sv))
        dimension = sv.find("Dimension") if fmi3 else None
        tag = typ.tag if dimension is None else f"{typ.tag}[{dimension.get('start')}]"
        unit = typ.get("unit", "")
        if fmi3 and not unit and sv.get("declaredType"):
            # FMI 3: the unit of the variable's Float64Type.
            declared = root.find(f"TypeDefinitions/Float64Type[@name='{sv.get('declaredType')}']")
            unit = declared.get("unit", "") if declared is not None else ""
        cells = [sv.get("name"), sv.get("causality", "local"), sv.get("variability", "continuous"),
                 tag, typ.get("start", ""), unit, sv.get("description", "")]
        rows.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
    rows.append("</table>")
    return "\n".join(rows)


def documentation(template: pathlib.Path, model_description: pathlib.Path) -> str:
    """index.html: the template with the variable table and version filled in."""
    version = ET.parse(model_description).getroot().get("version", "")
    text = template.read_text(encoding="utf-8")
    return text.replace("{{variables}}", variable_table(model_description)).replace("{{version}}", version)


# FMI 2.0 platform folders and their shared-library suffixes (FMI 2.0.4, section 2.1.5).
SUFFIX = {"linux64": ".so", "linux32": ".so", "win64": ".dll", "win32": ".dll",
          "darwin64": ".dylib"}
# FMI 3.0 platform tuples (FMI 3.0.2, section 2.5.1.4).
SUFFIX3 = {"x86_64-linux": ".so", "aarch64-linux": ".so", "x86_64-windows": ".dll",
           "x86_64-darwin": ".dylib", "aarch64-darwin": ".dylib"}
# The FMI 2 platform folder of the host build and its FMI 3 name.
FMI3_PLATFORM = {"linux64": "x86_64-linux", "win64": "x86_64-windows"}
# Zip entries get this timestamp (the earliest a zip can hold), so that the same inputs
# give the same bytes.
ZIP_DATE = (1980, 1, 1, 0, 0, 0)


def binary_arg(text: str) -> tuple[str, pathlib.Path]:
    """PLATFORM=PATH, PLATFORM one of the FMI 2.0 platform folders."""
    platform, sep, path = text.partition("=")
    if not sep or platform not in {**SUFFIX, **SUFFIX3} or not path:
        raise argparse.ArgumentTypeError(
            f"expected PLATFORM=PATH with PLATFORM one of {', '.join({**SUFFIX, **SUFFIX3})}, got {text!r}")
    return platform, pathlib.Path(path)


def add(fmu: zipfile.ZipFile, name: str, data: bytes, mode: int = 0o644) -> None:
    info = zipfile.ZipInfo(name, date_time=ZIP_DATE)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o100000 | mode) << 16
    fmu.writestr(info, data)


def png(width: int, height: int, pixel) -> bytes:
    """An RGBA PNG of width x height whose pixel (x, y) is pixel(x, y) = (r, g, b, a)."""
    rows = b"".join(b"\0" + b"".join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def icon(identifier: str) -> bytes:
    """A 64 x 64 block icon: a rounded blue block with a white step response for the
    controller, a white piston and rod for the plant."""
    size = 64

    def pixel(x: int, y: int):
        inside = 4 <= x < 60 and 4 <= y < 60
        corner = min(x - 4, 59 - x) < 6 and min(y - 4, 59 - y) < 6
        if corner:
            cx = 10 if x < 32 else 53
            cy = 10 if y < 32 else 53
            inside = inside and (x - cx) ** 2 + (y - cy) ** 2 <= 36
        if not inside:
            return (0, 0, 0, 0)
        if identifier == "PneumaticPFC":
            # The step response y = 1 - exp(-t), with the set point dashed above it.
            t = (x - 10) / 44
            curve = 50 - int(34 * (1 - 2.718281828 ** (-4 * t))) if 10 <= x <= 54 else None
            if curve is not None and abs(y - curve) <= 1:
                return (255, 255, 255, 255)
            if y == 15 and 10 <= x <= 54 and (x // 4) % 2 == 0:
                return (255, 210, 80, 255)
        else:
            if 14 <= y <= 40 and (x in (12, 13, 50, 51) or y in (14, 15, 39, 40)) and 12 <= x <= 51:
                return (255, 255, 255, 255)
            if 28 <= x <= 32 and 18 <= y <= 36 or 30 <= x <= 31 and 36 < y <= 52:
                return (255, 255, 255, 255)
        return (30, 90, 170, 255)

    return png(size, size, pixel)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", default=ROOT / "target/release/libpneumatic_pfc.so", type=pathlib.Path,
                        help="the linux64 library, when no --binary is given")
    parser.add_argument("--binary", action="append", type=binary_arg, default=[],
                        metavar="PLATFORM=PATH", help="a platform's library (repeatable)")
    parser.add_argument("--model-description", default=ROOT / "modelDescription.xml", type=pathlib.Path)
    parser.add_argument("--documentation", default=ROOT / "fmu/documentation", type=pathlib.Path)
    parser.add_argument("--out", default=ROOT / "target/fmu/PneumaticPFC.fmu", type=pathlib.Path)
    args = parser.parse_args()

    fmi3 = ET.parse(args.model_description).getroot().get("fmiVersion", "").startswith("3")
    binaries = dict(args.binary) if args.binary else {"linux64": args.library}
    if fmi3:
        binaries = {FMI3_PLATFORM.get(p, p): path for p, path in binaries.items()}
    suffix = SUFFIX3 if fmi3 else SUFFIX
    if any(p not in suffix for p in binaries):
        print(f"package_fmu: platforms must be among {', '.join(suffix)} for this FMI version", file=sys.stderr)
        return 2
    if len(binaries) != len(args.binary or [None]):
        print("package_fmu: a platform is given twice", file=sys.stderr)
        return 2
    for path in (*binaries.values(), args.model_description, args.documentation):
        if not path.exists():
            print(f"package_fmu: {path} does not exist (build with `cargo build --release` first)", file=sys.stderr)
            return 2
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".fmu.tmp")
    with zipfile.ZipFile(tmp, "w") as fmu:
        add(fmu, "modelDescription.xml", args.model_description.read_bytes())
        identifier = ET.parse(args.model_description).getroot().find("CoSimulation").get("modelIdentifier")
        for platform in sorted(binaries):
            add(fmu, f"binaries/{platform}/{identifier}{suffix[platform]}",
                binaries[platform].read_bytes(), 0o755)
        if fmi3:
            add(fmu, "terminalsAndIcons/icon.png", icon(identifier))
        for doc in sorted(args.documentation.rglob("*")):
            name = "documentation/" + doc.relative_to(args.documentation).as_posix()
            if doc.suffix == ".in":
                add(fmu, name.removesuffix(".in"),
                    documentation(doc, args.model_description).encode("utf-8"))
            elif doc.is_file():
                add(fmu, name, doc.read_bytes())
    tmp.replace(args.out)
    print(f"wrote {args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
