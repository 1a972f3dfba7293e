# Sourced by the C check scripts (tests/c/*.sh, tests/dist/run.sh): sets `target_dir`
# (cargo's target directory), `fmi_headers` and `fmi3_headers` (the official FMI 2 and FMI 3
# headers, which ship in the fmi-sys crate), using $CARGO and $PYTHON.
metadata=$("$CARGO" metadata --format-version 1)
target_dir=$(printf '%s' "$metadata" | "$PYTHON" -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
fmi_headers=$(printf '%s' "$metadata" | "$PYTHON" -c '
import json, os, sys
for p in json.load(sys.stdin)["packages"]:
    if p["name"] == "fmi-sys":
        print(os.path.join(os.path.dirname(p["manifest_path"]), "fmi-standard2", "headers"))
        break
')
fmi3_headers=${fmi_headers%/fmi-standard2/headers}/fmi-standard3/headers
