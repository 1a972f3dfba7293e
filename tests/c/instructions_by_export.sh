#!/usr/bin/env bash
# Instructions per cycle of each exported FMI function, from the callgrind files that
# tests/c/instructions.sh leaves in $TARGET/c/instructions/ (run it first): the inclusive
# cost of the export in the run of 2N cycles minus that in the run of N cycles, over N, and
# the master's own loop (the row's count less its exports). One line per row and export:
#   pfc_reduced fmi2DoStep 136
#
#   bash tests/c/instructions.sh && bash tests/c/instructions_by_export.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
CARGO=${CARGO:-cargo}
PYTHON=${PYTHON:-python3}
N=${PFC_ICOUNT_CYCLES:-100000}
. tests/c/cargo_paths.sh
out="$target_dir/c/instructions"

# The inclusive instructions of function $2 in callgrind file $1.
inclusive() {
    callgrind_annotate --inclusive=yes "$1" |
        awk -v f="$2" '$0 ~ ":" f " " { gsub(",", "", $1); print $1; exit }'
}
# The total instructions of callgrind file $1.
total() {
    sed -n 's/^totals: *\([0-9]*\).*/\1/p; s/^summary: *\([0-9]*\).*/\1/p' "$1" | head -n 1
}

for row in pfc_reduced pfc_full ipa pfc3_reduced pfc3_full ipa3; do
    one="$out/$row.$N.callgrind"
    two="$out/$row.$((2 * N)).callgrind"
    [ -e "$one" ] && [ -e "$two" ] || { echo "missing: $one (run tests/c/instructions.sh)" >&2; exit 1; }
    case "$row" in
        *3_*|*3) exports=(fmi3SetFloat64 fmi3DoStep fmi3GetFloat64) ;;
        *) exports=(fmi2SetReal fmi2DoStep fmi2GetReal) ;;
    esac
    rest=$(( $(total "$two") - $(total "$one") ))
    for f in "${exports[@]}"; do
        a=$(inclusive "$one" "$f")
        b=$(inclusive "$two" "$f")
        [ -n "$a" ] && [ -n "$b" ] || { echo "no $f in $one" >&2; exit 1; }
        echo "$row $f $(( (b - a + N / 2) / N ))"
        rest=$(( rest - (b - a) ))
    done
    echo "$row master-loop $(( (rest + N / 2) / N ))"
done
