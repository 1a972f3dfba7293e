#!/usr/bin/env bash
# The C part of `make reliability` (see RELIABILITY.md):
#   1. the packaged libraries carry no fault-injection hook;
#   2. tests/c/fmu_master.c, a C99 master built with -Wall -Wextra -Wpedantic -Werror, loads
#      both FMUs' shared libraries with dlopen and runs full life cycles (init, closed loop,
#      get/set FMU state, serialize/deserialize, hostile blobs, reset, terminate, free);
#   3. the same under valgrind memcheck (the real check of the Rust code: no error, no
#      definite, indirect or possible leak) and built with AddressSanitizer + UBSan (the
#      master's own memory; LeakSanitizer sees every malloc, the Rust code's included).
# Needs gcc, valgrind and python3. Summaries go to $TARGET/c/reliability/.
set -euo pipefail
cd "$(dirname "$0")/../.."

CARGO=${CARGO:-cargo}
CC=${PFC_CC:-gcc}
PYTHON=${PYTHON:-python3}
CYCLES=${FMU_MASTER_CYCLES:-20}
CFLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -g)

step() { printf '\n== %s\n' "$*"; }

step "cargo build --release --lib -p pneumatic-pfc -p pneumatic-ipa"
"$CARGO" build --release --lib -p pneumatic-pfc -p pneumatic-ipa
. tests/c/cargo_paths.sh
lib_dir="$target_dir/release"
out="$target_dir/c/reliability"
mkdir -p "$out"
pfc_so="$lib_dir/libpneumatic_pfc.so"
ipa_so="$lib_dir/libpneumatic_ipa.so"
guid_of() { sed -n 's/.*guid="\([^"]*\)".*/\1/p' "$1" | head -n 1; }
pfc_guid=$(guid_of modelDescription.xml)
ipa_guid=$(guid_of plant/modelDescription.xml)
for f in "$pfc_so" "$ipa_so" "$fmi_headers/fmi2Functions.h"; do
    [ -f "$f" ] || { echo "missing: $f" >&2; exit 1; }
done
[ -n "$pfc_guid" ] && [ -n "$ipa_guid" ] || { echo "no GUID in a modelDescription.xml" >&2; exit 1; }

step "the packaged libraries carry no fault-injection hook"
for so in "$pfc_so" "$ipa_so"; do
    contents=$(strings -a "$so")
    if [[ "$contents" == *"fault injection"* ]]; then
        echo "$so contains the fault-injection hook: built with --features fault-injection?" >&2
        exit 1
    fi
done
echo "ok"

step "build tests/c/fmu_master.c (C99, -Wall -Wextra -Wpedantic -Werror; plain and ASan+UBSan)"
"$CC" "${CFLAGS[@]}" -isystem "$fmi_headers" tests/c/fmu_master.c -ldl -o "$out/fmu_master"
"$CC" "${CFLAGS[@]}" -O1 -fno-omit-frame-pointer -fsanitize=address,undefined \
    -fno-sanitize-recover=all -isystem "$fmi_headers" tests/c/fmu_master.c -ldl \
    -o "$out/fmu_master_asan"
args=("$pfc_so" "$pfc_guid" "$ipa_so" "$ipa_guid" "$CYCLES")

step "fmu_master: $CYCLES life cycles of both FMUs"
"$out/fmu_master" "${args[@]}"

step "valgrind memcheck (leak check full; errors and definite/indirect/possible leaks fail)"
valgrind --error-exitcode=1 --leak-check=full --show-leak-kinds=all \
    --errors-for-leak-kinds=definite,indirect,possible --log-file="$out/valgrind.txt" \
    "$out/fmu_master" "${args[@]}" > "$out/valgrind_stdout.txt"
cat "$out/valgrind_stdout.txt"
grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|in use at exit|total heap usage|no leaks are possible" \
    "$out/valgrind.txt" | sed 's/^==[0-9]*== *//' | tee "$out/valgrind_summary.txt"

step "AddressSanitizer + UndefinedBehaviorSanitizer (leak check on)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$out/fmu_master_asan" "${args[@]}" 2> "$out/asan.txt" | tee "$out/asan_stdout.txt"
if [ -s "$out/asan.txt" ]; then
    cat "$out/asan.txt" >&2
    exit 1
fi
echo "fmu_master_asan: no ASan/UBSan/LSan report"

step "reliability (C): all checks passed"
