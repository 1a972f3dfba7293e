#!/usr/bin/env python3
"""Packages an FMU: modelDescription.xml, the shared library (as
binaries/linux64/<modelIdentifier>.so) and the documentation (templates *.in get the
variable table), zipped. The defaults package the controller as
target/fmu/PneumaticPFC.fmu. Standard library only.

usage: package_fmu.py [--library PATH] [--model-description PATH] [--documentation DIR] [--out PATH]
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", default=ROOT / "target/release/libpneumatic_pfc.so", type=pathlib.Path)
    parser.add_argument("--model-description", default=ROOT / "modelDescription.xml", type=pathlib.Path)
    parser.add_argument("--documentation", default=ROOT / "fmu/documentation", type=pathlib.Path)
    parser.add_argument("--out", default=ROOT / "target/fmu/PneumaticPFC.fmu", type=pathlib.Path)
    args = parser.parse_args()

    for path in (args.library, args.model_description, args.documentation):
        if not path.exists():
            print(f"package_fmu: {path} does not exist (build with `cargo build --release` first)", file=sys.stderr)
            return 2
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".fmu.tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as fmu:
        fmu.write(args.model_description, "modelDescription.xml")
        identifier = ET.parse(args.model_description).getroot().find("CoSimulation").get("modelIdentifier")
        fmu.write(args.library, f"binaries/linux64/{identifier}.so")
        for doc in sorted(args.documentation.rglob("*")):
            name = "documentation/" + doc.relative_to(args.documentation).as_posix()
            if doc.suffix == ".in":
                fmu.writestr(name.removesuffix(".in"), documentation(doc, args.model_description))
            elif doc.is_file():
                fmu.write(doc, name)
    tmp.replace(args.out)
    print(f"wrote {args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
