#!/usr/bin/env python3
"""Proves on a linked firmware image that the update path of the PFC library cannot panic.

Reads the disassembly (arm-none-eabi-objdump -d) of the ELF, builds the call graph of its
functions from the direct calls and tail calls (bl, b, b.w, cbz/cbnz to another function)
and prints, for every exported pfc_* function, whether any panic can be reached from it: a
function of core's panicking module, the panic handler or the firmware's pfc_panic. A
function that makes an indirect call (blx/bx through a register other than lr, or loads pc)
is counted as reaching a panic, since the target cannot be followed.

Exits 1 when a function in --must-not-panic can reach a panic (or is missing).

  panic_paths.py ELF --objdump arm-none-eabi-objdump --must-not-panic pfc_controller_step ...
"""
import argparse
import re
import subprocess
import sys

FUNC = re.compile(r"^([0-9a-f]+) <(.+)>:$")
# "    9dda:	f7fe ba01 	b.w	81e0 <sym>" (objdump tab-separated)
INSN = re.compile(r"^\s*[0-9a-f]+:\t[0-9a-f ]+\t(\S+)\s*(.*)$")
TARGET = re.compile(r"<([^>+]+)(\+0x[0-9a-f]+)?>")
BRANCHES = {"bl", "blx", "b", "b.w", "b.n", "cbz", "cbnz"}
PANIC = re.compile(r"panicking|panic_fmt|rust_begin_unwind|^pfc_panic$|panic_bounds_check"
                   r"|slice_index|slice_end_index|slice_start_index|unwrap_failed|expect_failed")


def demangle(names):
    try:
        out = subprocess.run(["c++filt"], input="\n".join(names), capture_output=True,
                             text=True, check=True).stdout.splitlines()
        return dict(zip(names, out))
    except (OSError, subprocess.CalledProcessError):
        return {n: n for n in names}


def call_graph(disassembly):
    calls, indirect, current = {}, set(), None
    for line in disassembly.splitlines():
        m = FUNC.match(line)
        if m:
            current = m.group(2)
            calls.setdefault(current, set())
            continue
        m = INSN.match(line)
        if not m or current is None:
            continue
        op, args = m.group(1), m.group(2)
        base = op.split(".")[0]
        # conditional forms: beq.n, bne.w, ... are intra-function unless they name another
        is_branch = op in BRANCHES or (base.startswith("b") and len(base) == 3
                                       and base not in ("bic", "bkpt"))
        t = TARGET.search(args)
        if (is_branch or base in ("cbz", "cbnz")) and t:
            if t.group(1) != current:
                calls[current].add(t.group(1))
        elif op in ("blx", "bx") and not t and args.strip() != "lr":
            indirect.add(current)  # a call or jump through a register
        elif re.match(r"^(ldr|mov)", op) and args.replace(" ", "").startswith("pc,"):
            indirect.add(current)  # a jump through a loaded address (pop {.., pc} returns)
    return calls, indirect


def reaches_panic(start, calls, indirect, names):
    seen, stack, path = set(), [(start, [start])], None
    while stack:
        f, trail = stack.pop()
        if f in seen:
            continue
        seen.add(f)
        if PANIC.search(names.get(f, f)) or f in indirect:
            return trail
        for g in calls.get(f, ()):
            stack.append((g, trail + [g]))
    return path


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("elf")
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    ap.add_argument("--must-not-panic", nargs="*", default=[])
    args = ap.parse_args()
    dis = subprocess.run([args.objdump, "-d", "--no-show-raw-insn", args.elf],
                         capture_output=True, text=True, check=True).stdout
    # --no-show-raw-insn drops the hex column; make INSN accept both layouts
    dis = re.sub(r"^(\s*[0-9a-f]+:)\t", r"\1\t0 \t", dis, flags=re.M)
    calls, indirect = call_graph(dis)
    names = demangle(sorted(calls))
    exported = sorted(f for f in calls if f.startswith("pfc_") and f != "pfc_panic")
    failed = False
    for f in exported:
        trail = reaches_panic(f, calls, indirect, names)
        verdict = "can panic" if trail else "cannot panic"
        line = f"  {f}: {verdict}"
        if trail:
            last = trail[-1]
            why = "indirect call in" if last in indirect and not PANIC.search(names.get(last, last)) else "via"
            line += f" ({why} {names.get(last, last)[:80]})"
        if trail and f in args.must_not_panic:
            line += "  <- REQUIRED NOT TO"
            failed = True
        print(line)
    for f in args.must_not_panic:
        if f not in calls:
            print(f"  {f}: not in the image")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
