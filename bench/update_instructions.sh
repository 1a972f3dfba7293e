#!/usr/bin/env bash
# Instructions per core update (PfcController::update on the paper's model, n = 3) for each
# observer: plain (offset_free false) and offset-free without and with the hold logic
# (hold_band 0 and 0.01 mm), counted by valgrind --tool=callgrind on
# core/examples/update_loop.rs: (I(2N updates) - I(N updates)) / N, so start-up and
# configuration cancel out. Instruction counts do not depend on machine load, unlike the
# criterion times of `make bench`. One line per case:
#   plain update, reduced-order observer: 80 instructions
#   offset-free update, reduced-order observer, hold_band 0: 100 instructions
#
#   bash bench/update_instructions.sh
set -euo pipefail
cd "$(dirname "$0")/.."
CARGO=${CARGO:-cargo}
N=${PFC_ICOUNT_UPDATES:-100000}
"$CARGO" build --quiet --release -p pneumatic-pfc-core --example update_loop
target_dir=$("$CARGO" metadata --format-version 1 --no-deps |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')
bin="$target_dir/release/examples/update_loop"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {
    valgrind --tool=callgrind --callgrind-out-file="$out/cg" "$bin" "$@" 2>&1 >/dev/null |
        sed -n 's/.*refs: *\([0-9,]*\).*/\1/p' | tr -d ,
}
per_update() {
    local one two
    one=$(count "$@" "$N")
    two=$(count "$@" $((2 * N)))
    echo $(((two - one) / N))
}
for observer in reduced full; do
    echo "plain update, $observer-order observer: $(per_update "$observer" plain 0) instructions"
done
for observer in reduced full; do
    for band in 0 0.01; do
        echo "offset-free update, $observer-order observer, hold_band $band:" \
            "$(per_update "$observer" offset-free "$band") instructions"
    done
done
