#!/usr/bin/env python3
"""Packages an FMU: modelDescription.xml, the shared libraries (as
binaries/<platform>/<modelIdentifier>.<so|dll|dylib>) and the documentation (templates *.in
get the variable table), zipped. The defaults package the controller's host build as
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
import xml.etree.ElementTree as ET
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def variable_table(model_description: pathlib.Path) -> str:
    """The variables of modelDescription.xml as an HTML table."""
    root = ET.parse(model_description).getroot()
    rows = ["<table>", "<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>"
            "<th>start</th><th>unit</th><th>description</th></tr>"]
    for sv in root.iter("ScalarVariable"):
        typ = next(iter(sv))
        cells = [sv.get("name"), sv.get("causality", "local"), sv.get("variability", "continuous"),
                 typ.tag, typ.get("start", ""), typ.get("unit", ""), sv.get("description", "")]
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
# Zip entries get this timestamp (the earliest a zip can hold), so that the same inputs
# give the same bytes.
ZIP_DATE = (1980, 1, 1, 0, 0, 0)


def binary_arg(text: str) -> tuple[str, pathlib.Path]:
    """PLATFORM=PATH, PLATFORM one of the FMI 2.0 platform folders."""
    platform, sep, path = text.partition("=")
    if not sep or platform not in SUFFIX or not path:
        raise argparse.ArgumentTypeError(
            f"expected PLATFORM=PATH with PLATFORM one of {', '.join(SUFFIX)}, got {text!r}")
    return platform, pathlib.Path(path)


def add(fmu: zipfile.ZipFile, name: str, data: bytes, mode: int = 0o644) -> None:
    info = zipfile.ZipInfo(name, date_time=ZIP_DATE)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o100000 | mode) << 16
    fmu.writestr(info, data)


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

    binaries = dict(args.binary) if args.binary else {"linux64": args.library}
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
            add(fmu, f"binaries/{platform}/{identifier}{SUFFIX[platform]}",
                binaries[platform].read_bytes(), 0o755)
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
