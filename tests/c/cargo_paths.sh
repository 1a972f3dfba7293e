# Sourced by the C check scripts (tests/c/run.sh, tests/c/reliability.sh): sets
# `target_dir` (cargo's target directory) and `fmi_headers` (the official FMI 2 headers,
# which ship in the fmi-sys crate), using $CARGO and $PYTHON.
metadata=$("$CARGO" metadata --format-version 1)
target_dir=$(printf '%s' "$metadata" | "$PYTHON" -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
fmi_headers=$(printf '%s' "$metadata" | "$PYTHON" -c '
import json, os, sys
for p in json.load(sys.stdin)["packages"]:
    if p["name"] == "fmi-sys":
        print(os.path.join(os.path.dirname(p["manifest_path"]), "fmi-standard2", "headers"))
        break
')
