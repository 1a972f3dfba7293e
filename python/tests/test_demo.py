"""`make demo`'s master script (examples/demo.py), in its short form: it runs, prints both
tables with numbers that match the paper where they should, and writes its CSV files."""

import csv
import pathlib
import subprocess
import sys

from pfc_testing.fmus import ipa_fmu, pfc_fmu, require

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_demo_quick_run_prints_the_tables_and_writes_csv(tmp_path):
    require(pfc_fmu())
    require(ipa_fmu())
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples/demo.py"), "--quick", "--out", str(tmp_path),
         "--pfc", str(pfc_fmu().path), "--ipa", str(ipa_fmu().path)],
        capture_output=True, text=True, timeout=120,
    )
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "Table 1 (simulation)" in out and "Table 2 pattern" in out
    # The alpha = 0.90 reduced-order row of Table 1: Tr within 5 % of the paper's 0.5665 s.
    row = next(line for line in out.splitlines() if line.strip().startswith("0.90  reduced"))
    tr = float(row.split("|")[1].split()[0])
    assert abs(tr / 0.5665 - 1) < 0.05, row
    files = sorted(p.name for p in tmp_path.glob("*.csv"))
    assert "sim_step_reduced_a0.90.csv" in files and "real_step_full_a0.99_offset_free.csv" in files
    with open(tmp_path / "sim_step_reduced_a0.90.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2001 and abs(float(rows[-1]["position"]) - 100.0) < 0.01
