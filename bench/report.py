"""`make bench`: runs every benchmark of the project once, in one go, and prints one table
(also written to target/bench/bench.md) with each figure beside what it is compared to.

The machine is assumed noisy (shared, few cores): every figure is a median over batches,
and every ratio is taken between figures measured in this same run. The C floor is
measured twice, before and after the Rust core benchmark, and averaged, so drift during
the run affects both sides alike. Speed targets are reported as met or missed, never
asserted; correctness checks (the floor computes what the core computes, the FMU what the
core computes, the allocation counter works) are asserted and stop the run.

Steps (each row of the table names its command):

1. cargo build --release --lib -p pneumatic-pfc (the FMU's shared library)
2. gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror: bench/c/floor.c, core_trace.c,
   fmi_cycle.c into target/bench/
3. checks: floor --trace vs core_trace (the Rust core through the C API), and
   fmi_cycle --trace (the FMU through dlopen) vs core_trace: |u difference| <= 1e-9
4. C floor, criterion core update (cargo bench ... --bench update), C floor again
5. FMI cycle from the C master (fmi_cycle), and in-process (cargo bench ... --bench
   fmi_cycle); initialization times from the C master; instructions per FMI 2 and FMI 3
   cycle (callgrind) and their wall clock through the same minimal C loop
   (tests/c/instructions.sh --json, --time-json)
6. fmpy closed loop vs the same loop with the controller in Python (bench/fmpy_loop.py)
7. tuning throughput: `pfc bench-tune` if the CLI has it, else bench/rust/tune_throughput.rs
8. heap allocations per step (bench/rust/alloc_per_step.rs)

Usage: python3 bench/report.py [--quick]   (--quick: shorter runs, for trying it out)
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import pathlib
import platform
import re
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CARGO = os.environ.get("CARGO", "cargo")
CC = os.environ.get("CC", "gcc")
CFLAGS = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]
VARIANTS = [
    ("reduced", "reduced-order observer"),
    ("full", "full-order observer"),
    ("reduced_offset_free", "reduced-order, offset-free"),
    ("full_offset_free", "full-order, offset-free"),
]
TOLERANCE = 1e-9
CYCLE_TARGET_NS = 50.0
CYCLE_TARGET_RATIO = 10.0


class BenchError(RuntimeError):
    pass


def log(message: str) -> None:
    print(f"bench: {message}", file=sys.stderr, flush=True)


LOG_DIR: pathlib.Path | None = None  # target/bench/logs, set in main()
_LOG_COUNT = 0


def run(cmd, *, cwd=ROOT, env=None) -> str:
    """Runs `cmd` (a list) and returns its stdout. Its whole output (stdout and stderr:
    cargo's and criterion's chatter) goes to a numbered file in target/bench/logs, so that
    `make bench` prints only the table; a non-zero exit stops the run and names the file."""
    global _LOG_COUNT
    _LOG_COUNT += 1
    log("$ " + shown(cmd))
    result = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, text=True,
                            capture_output=True)
    if LOG_DIR is not None:
        name = re.sub(r"[^A-Za-z0-9_.-]+", "_", pathlib.Path(str(cmd[0])).name)
        path = LOG_DIR / f"{_LOG_COUNT:02d}-{name}.txt"
        path.write_text(f"$ {shown(cmd)}\n--- stdout\n{result.stdout}\n--- stderr\n"
                        f"{result.stderr}\n--- exit {result.returncode}\n")
    if result.returncode != 0:
        sys.stderr.write(result.stderr[-4000:])
        raise BenchError(f"{shown(cmd[:4])} ... exited with {result.returncode}"
                         + (f" (output in {path})" if LOG_DIR is not None else ""))
    return result.stdout


def shown(cmd) -> str:
    """A command as the table shows it: paths relative to the repository."""
    parts = []
    for c in cmd:
        c = str(c)
        if c.startswith(str(ROOT) + os.sep):
            c = os.path.relpath(c, ROOT)
        parts.append(shlex.quote(c))
    return " ".join(parts)


def json_lines(text: str) -> list[dict]:
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


# ------------------------------------------------------------------------------- machine


def first_line(cmd) -> str:
    try:
        out = subprocess.run(cmd, text=True, capture_output=True, cwd=ROOT).stdout
    except OSError:
        return "?"
    return out.splitlines()[0].strip() if out.strip() else "?"


def machine() -> list[tuple[str, str]]:
    cpu = "?"
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    logical = os.cpu_count() or 0
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else logical
    try:
        load = " / ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        load = "?"
    commit = first_line(["git", "rev-parse", "--short", "HEAD"])
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                           text=True, capture_output=True).stdout.strip()
    return [
        ("CPU", cpu),
        ("cores", f"{usable} usable ({logical} logical)"),
        ("kernel", f"{platform.system()} {platform.release()}"),
        ("rustc", first_line(["rustc", "--version"])),
        ("C compiler", first_line([CC, "--version"])),
        ("Python", platform.python_version()),
        ("date", datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")),
        ("commit", commit + (" (with uncommitted changes)" if dirty else "")),
        ("load average at start (1/5/15 min)", load),
    ]


# ------------------------------------------------------------------------------- paths


def cargo_metadata() -> dict:
    out = subprocess.run([CARGO, "metadata", "--format-version", "1"], cwd=ROOT, text=True,
                         capture_output=True, check=True).stdout
    return json.loads(out)


def fmi_headers(metadata: dict) -> pathlib.Path:
    for p in metadata["packages"]:
        if p["name"] == "fmi-sys":
            path = pathlib.Path(p["manifest_path"]).parent / "fmi-standard2" / "headers"
            if (path / "fmi2FunctionTypes.h").is_file():
                return path
    raise BenchError("the official FMI 2 headers (crate fmi-sys) were not found")


# ------------------------------------------------------------------------------- steps


def build_c(target: pathlib.Path, headers: pathlib.Path) -> dict[str, pathlib.Path]:
    out = target / "bench"
    out.mkdir(parents=True, exist_ok=True)
    lib_dir = target / "release"
    exe = {name: out / name for name in ("floor", "core_trace", "fmi_cycle")}
    run([CC, *CFLAGS, "bench/c/floor.c", "-lm", "-o", exe["floor"]])
    run([CC, *CFLAGS, "-Iinclude", "bench/c/core_trace.c", f"-L{lib_dir}", "-lpneumatic_pfc",
         f"-Wl,-rpath,{lib_dir}", "-lm", "-o", exe["core_trace"]])
    run([CC, *CFLAGS, "-isystem", headers, "bench/c/fmi_cycle.c", "-ldl", "-o",
         exe["fmi_cycle"]])
    return exe


def traces(text: str) -> dict[str, list[float]]:
    seqs: dict[str, list[float]] = {}
    for line in text.splitlines():
        name, k, u = line.split()
        seq = seqs.setdefault(name, [])
        if int(k) != len(seq):
            raise BenchError(f"trace {name}: sample {k} out of order")
        seq.append(float(u))
    return seqs


def check_traces(exe, lib: pathlib.Path) -> dict[str, float]:
    """The floor and the FMU compute what the Rust core computes (|du| <= 1e-9)."""
    core = traces(run([exe["core_trace"], "--steps", "2000"]))
    floor = traces(run([exe["floor"], "--trace", "--steps", "2000"]))
    fmu = traces(run([exe["fmi_cycle"], "--trace", "--steps", "2000", "--lib", lib,
                      "--md", ROOT / "modelDescription.xml"]))
    worst = {}
    for name, _ in VARIANTS:
        a, b = core.get(name, []), floor.get(name, [])
        if len(a) != 2000 or len(a) != len(b):
            raise BenchError(f"trace {name}: {len(a)} core samples, {len(b)} floor samples")
        worst[name] = max(abs(x - y) for x, y in zip(a, b))
    worst["fmu"] = max(abs(x - y) for x, y in zip(core["reduced"], fmu["reduced"]))
    bad = {k: v for k, v in worst.items() if not v <= TOLERANCE}
    if bad:
        raise BenchError(f"u sequences differ from the Rust core's by more than {TOLERANCE}: {bad}")
    log(f"checks passed: largest |u difference| from the Rust core: {worst}")
    return worst


def criterion_medians(target: pathlib.Path, ids: list[str]) -> dict[str, float]:
    medians = {}
    for bench_id in ids:
        path = target / "criterion" / bench_id / "new" / "estimates.json"
        medians[bench_id] = json.loads(path.read_text())["median"]["point_estimate"]
    return medians


def criterion(target, package, bench, ids, quick):
    for bench_id in ids:  # no stale figure survives a failed run
        stale = target / "criterion" / bench_id / "new" / "estimates.json"
        if stale.exists():
            stale.unlink()
    times = ["--warm-up-time", "1", "--measurement-time", "1" if quick else "3"]
    cmd = [CARGO, "bench", "-q", "-p", package, "--bench", bench, "--", *times]
    run(cmd)
    return criterion_medians(target, ids), shown(cmd)


def floor(exe, quick):
    cmd = [exe["floor"], "--batches", "5" if quick else "15", "--steps", "1000000"]
    return {r["variant"]: r for r in json_lines(run(cmd))}, shown(cmd)


def tune_throughput(quick) -> tuple[dict, str]:
    """`pfc bench-tune` when the CLI offers it, else bench/rust/tune_throughput.rs."""
    seconds = "2" if quick else "4"
    help_cmd = [CARGO, "run", "-q", "--release", "-p", "pfc-cli", "--bin", "pfc", "--", "--help"]
    try:
        log("$ " + shown(help_cmd))
        help_text = subprocess.run(help_cmd, cwd=ROOT, text=True, capture_output=True,
                                   timeout=900).stdout
    except (OSError, subprocess.TimeoutExpired):
        help_text = ""
    if re.search(r"^\s*bench-tune\b", help_text, re.M):
        cmd = help_cmd[:-1] + ["bench-tune", "--seconds", seconds]
        text = run(cmd)
        steps = re.search(r"\((\d+) steps", text)
        rates = [(int(t), float(r)) for t, r in
                 re.findall(r"(\d+) threads?\s*:\s*([\d.]+) simulations/s", text)]
        if rates:
            threads, rate = max(rates)
            single = min(rates)[1]
            return ({"source": "pfc bench-tune (cli/)", "threads": threads, "sims_per_s": rate,
                     "single_thread_sims_per_s": single,
                     "steps": int(steps.group(1)) if steps else None}, shown(cmd))
        log("pfc bench-tune printed nothing this report understands; using bench/rust")
    else:
        log("pfc has no bench-tune subcommand (or does not build); using bench/rust")
    cmd = [CARGO, "bench", "-q", "-p", "pneumatic-pfc", "--bench", "tune_throughput", "--",
           "--seconds", "0.5" if quick else "1", "--rounds", "3"]
    result = json_lines(run(cmd))[-1]
    result["source"] = "bench/rust/tune_throughput.rs (pfc bench-tune unavailable)"
    return result, shown(cmd)


# ------------------------------------------------------------------------------- table


def fmt_ns(v: float) -> str:
    return f"{v:.1f} ns"


def verdict(ok: bool) -> str:
    return "met" if ok else "**missed**"


def table(rows: list[list[str]]) -> str:
    header = ["measurement", "result", "compared with", "ratio", "target", "command"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description="make bench: the speed figures as one table")
    ap.add_argument("--quick", action="store_true", help="shorter runs (not for quoting)")
    args = ap.parse_args()

    info = machine()
    metadata = cargo_metadata()
    target = pathlib.Path(metadata["target_directory"])
    lib = target / "release" / "libpneumatic_pfc.so"
    venv_python = ROOT / ".venv" / "bin" / "python"
    python = venv_python if venv_python.exists() else pathlib.Path(sys.executable)

    global LOG_DIR
    LOG_DIR = target / "bench" / "logs"
    LOG_DIR.mkdir(parents=True, exist_ok=True)
    for old in LOG_DIR.glob("*.txt"):
        old.unlink()
    run([CARGO, "build", "--release", "--lib", "-p", "pneumatic-pfc"])
    exe = build_c(target, fmi_headers(metadata))
    worst = check_traces(exe, lib)

    core_ids = [f"update/{name}" for name, _ in VARIANTS]
    floor_a, floor_cmd = floor(exe, args.quick)
    core, core_cmd = criterion(target, "pneumatic-pfc-core", "update", core_ids, args.quick)
    floor_b, _ = floor(exe, args.quick)
    floor_avg = {
        name: {key: 0.5 * (floor_a[name][key] + floor_b[name][key])
               for key in ("sawtooth_ns", "loop_minus_plant_ns")}
        for name, _ in VARIANTS
    }

    cycle_cmd = [exe["fmi_cycle"], "--lib", lib, "--md", ROOT / "modelDescription.xml",
                 "--batches", "5" if args.quick else "15", "--steps", "1000000",
                 "--init-repeats", "50" if args.quick else "200"]
    cycle = json_lines(run(cycle_cmd))[0]
    cycle_id = "fmi2_SetReal+DoStep+GetReal"
    inproc, inproc_cmd = criterion(target, "pneumatic-pfc", "fmi_cycle", [cycle_id], args.quick)

    fmpy_cmd = [python, ROOT / "bench" / "fmpy_loop.py", "--steps", "10000",
                "--repeats", "3" if args.quick else "5"]
    fmpy = json_lines(run(fmpy_cmd))[0]

    tune, tune_cmd = tune_throughput(args.quick)

    icount_cmd = ["bash", "tests/c/instructions.sh", "--json"]
    icount = json.loads(run(icount_cmd).strip().splitlines()[-1])
    timed_cmd = ["bash", "tests/c/instructions.sh", "--time-json"]
    timed = json.loads(run(timed_cmd).strip().splitlines()[-1])

    alloc_cmd = [CARGO, "bench", "-q", "-p", "pneumatic-pfc", "--bench", "alloc_per_step"]
    alloc = json_lines(run(alloc_cmd))
    probe = [r for r in alloc if r["what"].startswith("probe")]
    if not probe or probe[0]["allocations"] != 1:
        raise BenchError(f"the counting allocator missed the probe allocation: {probe}")
    measured = [r for r in alloc if not r["what"].startswith("probe")]

    # ---- rows
    rows = []
    for name, label in VARIANTS:
        rust = core[f"update/{name}"]
        f = floor_avg[name]
        rows.append([
            f"core control update, {label}",
            fmt_ns(rust),
            f"C floor {fmt_ns(f['sawtooth_ns'])} (closed loop − plant: "
            f"{fmt_ns(f['loop_minus_plant_ns'])})",
            f"{rust / f['sawtooth_ns']:.2f}× floor",
            "—",
            f"`{core_cmd}` (update/{name}); `{floor_cmd}` (before and after)",
        ])
    floor_loop = floor_avg["reduced"]["loop_minus_plant_ns"]
    c_ns = cycle["cycle_ns"]
    c_ratio = c_ns / floor_loop
    rows.append([
        "FMI cycle SetReal(setpoint, position) + DoStep + GetReal(u), C master, dlopen, "
        "closed loop",
        f"{fmt_ns(c_ns)} (open loop, sawtooth input: {fmt_ns(cycle['open_loop_cycle_ns'])})",
        f"C floor, reduced, closed loop − plant: {fmt_ns(floor_loop)}; the Rust core "
        f"update alone (criterion, reduced): {fmt_ns(core['update/reduced'])}",
        f"{c_ratio:.2f}× floor",
        f"≤ {CYCLE_TARGET_NS:.0f} ns: {verdict(c_ns <= CYCLE_TARGET_NS)}; "
        f"≤ {CYCLE_TARGET_RATIO:.0f}× floor: {verdict(c_ratio <= CYCLE_TARGET_RATIO)}",
        f"`{shown(cycle_cmd)}`",
    ])
    # FMI 2 (SetReal + DoStep + GetReal) and, where the FMI 3 FMUs exist, FMI 3 (SetFloat64 +
    # DoStep + GetFloat64) beside it.
    for key, label in (("pfc_reduced", "PneumaticPFC, reduced-order observer"),
                       ("pfc_full", "PneumaticPFC, full-order observer"),
                       ("ipa", "PneumaticIPA (plant)"),
                       ("pfc3_reduced", "PneumaticPFC, reduced-order observer"),
                       ("pfc3_full", "PneumaticPFC, full-order observer"),
                       ("ipa3", "PneumaticIPA (plant)")):
        if key not in icount:
            continue
        version = "FMI 3" if "3" in key else "FMI 2"
        floor_key = "floor_full" if key.endswith("_full") else "floor_reduced"
        rows.append([
            f"instructions per {version} cycle (callgrind, C master through dlopen, loop "
            f"included), {label}",
            f"{icount[key]} instructions",
            f"bare C arithmetic of one update (floor.c, "
            f"{floor_key.removeprefix('floor_')}): {icount[floor_key]} instructions; "
            + (f"FMI 2: {icount[key.replace('3', '')]} instructions" if version == "FMI 3"
               else f"wall clock of the cycle above: {fmt_ns(c_ns)}"),
            f"{icount[key] / icount[floor_key]:.2f}× floor",
            "budget: tests/c/instruction_budget.txt (make c-test)",
            f"`{shown(icount_cmd)}`",
        ])
    # The FMI 3 cycle beside the FMI 2 one, wall clock, through the same minimal C loop.
    for key2, key3, label in (
            ("pfc_reduced", "pfc3_reduced", "PneumaticPFC, reduced-order observer"),
            ("pfc_full", "pfc3_full", "PneumaticPFC, full-order observer"),
            ("ipa", "ipa3", "PneumaticIPA (plant)")):
        if key3 not in timed:
            continue
        rows.append([
            f"FMI 3 cycle SetFloat64 + DoStep + GetFloat64, minimal C master through dlopen, "
            f"{label}",
            fmt_ns(timed[key3]),
            f"FMI 2 SetReal + DoStep + GetReal, the same loop: {fmt_ns(timed[key2])}",
            f"{timed[key3] / timed[key2]:.2f}× FMI 2",
            "—",
            f"`{shown(timed_cmd)}`",
        ])
    ip = inproc[cycle_id]
    rows.append([
        "FMI cycle, in-process Rust caller of the exports (criterion)",
        fmt_ns(ip),
        f"C master above: {fmt_ns(c_ns)}",
        f"{ip / floor_loop:.2f}× floor",
        "—",
        f"`{inproc_cmd}`",
    ])
    rows.append([
        "fmi2Instantiate + SetupExperiment + Enter/ExitInitializationMode, n1 = 8 (default)",
        f"{cycle['init_us_fixed']:.1f} µs",
        f"{cycle['init_us_fixed'] * 1e3 / c_ns:.0f} FMI cycles",
        "—",
        "—",
        f"`{shown(cycle_cmd)}`",
    ])
    rows.append([
        f"the same with the automatic coincidence-horizon search (n1 = 0, chose "
        f"{cycle['n1_auto']})",
        f"{cycle['init_us_auto']:.1f} µs",
        f"fixed n1 = 8: {cycle['init_us_fixed']:.1f} µs",
        f"{cycle['init_us_auto'] / cycle['init_us_fixed']:.1f}× fixed",
        "—",
        f"`{shown(cycle_cmd)}`",
    ])
    fmpy_controller = fmpy["fmpy_us_per_step"] - fmpy["plant_us_per_step"]
    rows.append([
        f"fmpy closed loop against the ARX plant in Python, {fmpy['steps']} steps",
        f"{fmpy['fmpy_us_per_step']:.2f} µs/step",
        f"controller in plain Python {fmpy['python_us_per_step']:.2f} µs/step, in NumPy "
        f"(reference.py) {fmpy['numpy_us_per_step']:.2f} µs/step; plant alone "
        f"{fmpy['plant_us_per_step']:.2f} µs/step",
        f"{fmpy['fmpy_over_python']:.2f}× plain-Python loop, "
        f"{fmpy['fmpy_over_numpy']:.2f}× NumPy loop; the FMU's own cycle is "
        f"{100 * c_ns * 1e-3 / fmpy_controller:.2f} % of the fmpy loop's controller side "
        f"({fmpy_controller:.2f} µs/step)",
        "—",
        f"`{shown(fmpy_cmd)}`",
    ])
    steps = tune.get("steps")
    rows.append([
        f"tuning throughput: closed-loop simulations of {steps or '?'} steps per second, "
        f"{tune['threads']} threads — source: {tune['source']}",
        f"{tune['sims_per_s']:.0f} /s",
        f"1 thread: {tune['single_thread_sims_per_s']:.0f} /s",
        f"{tune['sims_per_s'] / tune['single_thread_sims_per_s']:.2f}× one thread",
        "—",
        f"`{tune_cmd}`",
    ])
    per = ", ".join(f"{r['variant']} {r['allocations']}" for r in measured
                    if r["what"] == "core update")
    fmi = [r for r in measured if r["what"] == "FMI cycle"][0]
    total = sum(r["allocations"] for r in measured)
    rows.append([
        f"heap allocations per step after initialization ({measured[0]['steps']} steps each)",
        f"{total / measured[0]['steps']:g} per step",
        f"core update: {per}; FMI cycle: {fmi['allocations']} (counter probe: 1 Box seen)",
        "—",
        f"0: {verdict(total == 0)}",
        f"`{shown(alloc_cmd)}`",
    ])

    checks = (f"Checks (asserted): the C floor's u sequence equals the Rust core's to "
              f"{TOLERANCE:g} for every variant (largest difference "
              f"{max(worst[n] for n, _ in VARIANTS):.1e}), and so does the FMU's through "
              f"the C master ({worst['fmu']:.1e}).")
    notes = [
        "All figures are medians (of criterion's samples, or of batches of 10^6 steps for "
        "the C programs); ratios are between figures of this run.",
        "Core rows: criterion times `PfcController::update` fed a sawtooth position "
        "(core/benches/update.rs); the floor (bench/c/floor.c) is the same arithmetic in "
        "bare C loops driven the same way, and also timed in a closed loop against the ARX "
        "plant with the plant's own time subtracted.",
        "FMI cycle: the C master (bench/c/fmi_cycle.c) loads "
        "target/release/libpneumatic_pfc.so with dlopen and runs the cycle in a closed loop "
        "against the ARX plant, plant time subtracted (the targets are judged on this "
        "figure); open loop it feeds the criterion benches' sawtooth position instead. The "
        "FMU runs its default configuration (reduced-order observer, n1 = 8).",
        checks,
        f"Every command's full output: {shown([LOG_DIR])}/.",
    ]
    text = "\n".join([
        "## PneumaticPFC benchmarks (`make bench`)",
        "",
        *[f"- {k}: {v}" for k, v in info],
        "",
        table(rows),
        "",
        *[f"- {n}" for n in notes],
        "",
    ])
    out = target / "bench" / "bench.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    print()
    print(text)
    log(f"written to {out}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BenchError as e:
        print(f"bench: error: {e}", file=sys.stderr)
        sys.exit(1)
