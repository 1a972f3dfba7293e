#!/usr/bin/env bash
# The C checks of the library (`make c-test`):
#   1. include/pneumatic_pfc.h equals the header build.rs generates (cbindgen);
#   2. the fmi2* exports against the official FMI 2 headers (tests/c/fmi2_prototypes.c);
#   3. examples/c/closed_loop.c and tests/c/api_errors.c, built with
#      -std=c99 -Wall -Wextra -Wpedantic -Werror against the static and the shared library;
#   4. the C closed loop equals the Rust core's (closed_loop_reference example) to 1e-12;
#   5. both programs under valgrind memcheck and under AddressSanitizer + UBSan.
# Needs gcc, valgrind and python3 (for cargo's JSON). Artifacts go to $TARGET/c/.
set -euo pipefail
cd "$(dirname "$0")/../.."

CARGO=${CARGO:-cargo}
CC=${PFC_CC:-gcc}
PYTHON=${PYTHON:-python3}
CFLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -g)
STATIC_LIBS=(-lpthread -ldl -lm)
VALGRIND=(valgrind -q --error-exitcode=1 --leak-check=full
          --errors-for-leak-kinds=definite,indirect)

step() { printf '\n== %s\n' "$*"; }

step "cargo build --release --lib -p pneumatic-pfc (static and shared library, headers)"
build_json=$("$CARGO" build --release --lib -p pneumatic-pfc --message-format=json-render-diagnostics)
# The build script's OUT_DIR holds the generated pneumatic_pfc.h and fmi2_exports.h.
out_dir=$(printf '%s\n' "$build_json" | "$PYTHON" -c '
import json, sys
for line in sys.stdin:
    try:
        m = json.loads(line)
    except ValueError:
        continue
    if m.get("reason") == "build-script-executed" and "#pneumatic-pfc@" in m.get("package_id", ""):
        print(m["out_dir"])
')
. tests/c/cargo_paths.sh
lib_dir="$target_dir/release"
out="$target_dir/c"
mkdir -p "$out"
for f in "$out_dir/pneumatic_pfc.h" "$out_dir/fmi2_exports.h" "$fmi_headers/fmi2Functions.h" \
         "$lib_dir/libpneumatic_pfc.a" "$lib_dir/libpneumatic_pfc.so"; do
    [ -f "$f" ] || { echo "missing: $f" >&2; exit 1; }
done

step "include/pneumatic_pfc.h is up to date (else run: make header)"
diff -u include/pneumatic_pfc.h "$out_dir/pneumatic_pfc.h"
echo "ok"

step "the header compiles alone as C99 and as C++11"
printf '#include "pneumatic_pfc.h"\nint main(void) { return PFC_OK; }\n' > "$out/header_only.c"
"$CC" "${CFLAGS[@]}" -Iinclude -c "$out/header_only.c" -o "$out/header_only.o"
command -v g++ >/dev/null || {
    echo "g++ is missing: run tools/ensure-system-packages.sh (make setup)" >&2
    exit 1
}
g++ -std=c++11 -Wall -Wextra -Wpedantic -Werror -Iinclude -x c++ -fsyntax-only "$out/header_only.c"
echo "ok"

step "fmi2* exports vs the official fmi2Functions.h ($fmi_headers)"
"$CC" "${CFLAGS[@]}" -isystem "$fmi_headers" -I "$out_dir" tests/c/fmi2_prototypes.c \
    -L"$lib_dir" -lpneumatic_pfc -Wl,-rpath,"$lib_dir" -o "$out/fmi2_prototypes"
"$out/fmi2_prototypes"

step "build the C programs against the static and the shared library"
for prog in examples/c/closed_loop.c tests/c/api_errors.c; do
    name=$(basename "$prog" .c)
    "$CC" "${CFLAGS[@]}" -Iinclude "$prog" "$lib_dir/libpneumatic_pfc.a" "${STATIC_LIBS[@]}" \
        -o "$out/${name}_static"
    "$CC" "${CFLAGS[@]}" -Iinclude "$prog" -L"$lib_dir" -lpneumatic_pfc -Wl,-rpath,"$lib_dir" -lm \
        -o "$out/${name}_shared"
    "$CC" "${CFLAGS[@]}" -O1 -fno-omit-frame-pointer -fsanitize=address,undefined \
        -fno-sanitize-recover=all -Iinclude "$prog" "$lib_dir/libpneumatic_pfc.a" \
        "${STATIC_LIBS[@]}" -o "$out/${name}_asan"
done
# (Whole outputs are captured first: `cmd | grep -q` fails under pipefail when grep exits early.)
shared_deps=$(ldd "$out/closed_loop_shared")
[[ "$shared_deps" == *"libpneumatic_pfc.so => $lib_dir"* ]] \
    || { echo "closed_loop_shared does not load $lib_dir/libpneumatic_pfc.so" >&2; exit 1; }
static_symbols=$(nm "$out/closed_loop_static")
[[ "$static_symbols" == *" T pfc_controller_step"* ]] \
    || { echo "closed_loop_static does not contain pfc_controller_step" >&2; exit 1; }
echo "static: pfc_* linked in; shared: loads $lib_dir/libpneumatic_pfc.so"

step "examples/c/closed_loop (static)"
"$out/closed_loop_static"

step "api_errors (static, shared)"
"$out/api_errors_static"
"$out/api_errors_shared"

step "the C closed loop equals the Rust core's (static, shared, to 1e-12)"
"$CARGO" run --release --quiet -p pneumatic-pfc-core --example closed_loop_reference \
    > "$out/trace_rust.txt"
"$out/closed_loop_static" --trace > "$out/trace_c_static.txt"
"$out/closed_loop_shared" --trace > "$out/trace_c_shared.txt"
awk -v tol=1e-12 -f tests/c/compare_trace.awk "$out/trace_rust.txt" "$out/trace_c_static.txt"
awk -v tol=1e-12 -f tests/c/compare_trace.awk "$out/trace_rust.txt" "$out/trace_c_shared.txt"

step "valgrind memcheck"
for name in closed_loop_static closed_loop_shared api_errors_static api_errors_shared; do
    args=()
    [ "${name%%_*}" = closed ] && args=(--trace)
    "${VALGRIND[@]}" "$out/$name" "${args[@]}" > "$out/valgrind_$name.txt"
    echo "$name: no memcheck error, no definite or indirect leak"
done

step "AddressSanitizer + UndefinedBehaviorSanitizer (static library, leak check on)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
"$out/closed_loop_asan" --trace > "$out/trace_c_asan.txt"
awk -v tol=1e-12 -f tests/c/compare_trace.awk "$out/trace_rust.txt" "$out/trace_c_asan.txt"
"$out/api_errors_asan"
echo "closed_loop_asan, api_errors_asan: no ASan/UBSan/LSan report"

step "c-test: all C checks passed"
