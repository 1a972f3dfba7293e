#!/usr/bin/env python3
"""Sums, from a GNU ld map file, the bytes the PFC library (libpneumatic_pfc_embedded.a,
core and compiler_builtins included) puts into flash (.text, .rodata, .ARM.exidx, .data's
initial values) and into RAM (.data, .bss) of the linked image. Prints one line.

  lib_size.py firmware.map
"""
import re
import sys

SECTION = re.compile(
    r"^ (\.[^\s]+)\s*\n?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$", re.M)


def main(path):
    text = open(path, encoding="utf-8", errors="replace").read()
    text = text[text.index("Linker script and memory map"):]
    flash = ram = 0
    for name, _addr, size, source in SECTION.findall(text):
        if "libpneumatic_pfc_embedded.a" not in source:
            continue
        size = int(size, 16)
        if name.startswith((".text", ".rodata", ".ARM.exidx", ".ARM.extab")):
            flash += size
        elif name.startswith(".data"):
            flash += size
            ram += size
        elif name.startswith(".bss") or name.startswith("COMMON"):
            ram += size
    print(f"library's share: flash {flash} bytes, RAM {ram} bytes (static; the controller "
          f"lives in the caller's storage)")


if __name__ == "__main__":
    main(sys.argv[1])
