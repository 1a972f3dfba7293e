#!/usr/bin/env bash
# The FMI 3 C master (`make c-test`), on the FMI 3 FMUs of `make fmu`
# (target/fmu/fmi3/PneumaticPFC.fmu and PneumaticIPA.fmu), unzipped as a tool does:
#   1. tests/c/fmu3_master.c, C99 with -Wall -Wextra -Wpedantic -Werror against the official
#      fmi3Functions.h, loads both binaries/x86_64-linux libraries with dlopen and runs full
#      life cycles (eventModeUsed false, NULL intermediateUpdate; get/set/serialize FMU
#      state; hostile bytes; reset; terminate);
#   2. its --trace closed loops bit-identical to the FMI 2 FMUs' (tests/dist/fmu_trace.c on
#      target/release), the realistic plant included;
#   3. both under valgrind memcheck (errors and definite/indirect/possible leaks fail) and
#      built with AddressSanitizer + UBSan (leak check on).
# When the tree has no FMI 3 glue (fmi3-slave/) there is nothing to test and it says so;
# with the glue, missing FMUs fail. Needs gcc, valgrind and python3; artifacts go to
# $TARGET/c/fmi3/.
set -euo pipefail
cd "$(dirname "$0")/../.."

CARGO=${CARGO:-cargo}
CC=${PFC_CC:-gcc}
PYTHON=${PYTHON:-python3}
CYCLES=${FMU_MASTER_CYCLES:-5}
CFLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -g)

step() { printf '\n== %s\n' "$*"; }
xml_attr() { sed -n "s/.*$2=\"\([^\"]*\)\".*/\1/p" "$1" | head -n 1; }

. tests/c/cargo_paths.sh
fmus="$target_dir/fmu/fmi3"
out="$target_dir/c/fmi3"
if [ ! -d fmi3-slave ] && [ ! -e "$fmus/PneumaticPFC.fmu" ]; then
    echo "fmu3_master: no FMI 3 glue in this tree (fmi3-slave/), nothing to test"
    exit 0
fi
for f in "$fmus/PneumaticPFC.fmu" "$fmus/PneumaticIPA.fmu" "$fmi3_headers/fmi3Functions.h" \
         "$target_dir/release/libpneumatic_pfc.so" "$target_dir/release/libpneumatic_ipa.so" \
         "$fmi_headers/fmi2Functions.h"; do
    [ -e "$f" ] || { echo "missing: $f (make fmu)" >&2; exit 1; }
done
rm -rf "$out/pfc" "$out/ipa"
mkdir -p "$out"
"$PYTHON" -m zipfile -e "$fmus/PneumaticPFC.fmu" "$out/pfc"
"$PYTHON" -m zipfile -e "$fmus/PneumaticIPA.fmu" "$out/ipa"
lib_of() { printf '%s/binaries/x86_64-linux/%s.so' "$1" "$(xml_attr "$1/modelDescription.xml" modelIdentifier)"; }
pfc_so=$(lib_of "$out/pfc")
ipa_so=$(lib_of "$out/ipa")
pfc_token=$(xml_attr "$out/pfc/modelDescription.xml" instantiationToken)
ipa_token=$(xml_attr "$out/ipa/modelDescription.xml" instantiationToken)
[ -n "$pfc_token" ] && [ -n "$ipa_token" ] || { echo "no instantiationToken" >&2; exit 1; }
args=("$pfc_so" "$pfc_token" "$ipa_so" "$ipa_token")

step "build tests/c/fmu3_master.c (C99, -Wall -Wextra -Wpedantic -Werror; plain and ASan+UBSan)"
"$CC" "${CFLAGS[@]}" -isystem "$fmi3_headers" tests/c/fmu3_master.c -ldl -o "$out/fmu3_master"
"$CC" "${CFLAGS[@]}" -O1 -fno-omit-frame-pointer -fsanitize=address,undefined \
    -fno-sanitize-recover=all -isystem "$fmi3_headers" tests/c/fmu3_master.c -ldl \
    -o "$out/fmu3_master_asan"
"$CC" "${CFLAGS[@]}" -isystem "$fmi_headers" -I tests/c tests/dist/fmu_trace.c -ldl \
    -o "$out/fmu_trace"

step "fmu3_master: $CYCLES life cycles of both FMI 3 FMUs"
"$out/fmu3_master" "${args[@]}" "$CYCLES"

step "the FMI 3 closed loops bit-identical to the FMI 2 FMUs' (u and y of every sample)"
"$out/fmu_trace" "$target_dir/release/libpneumatic_pfc.so" "$(xml_attr modelDescription.xml guid)" \
    "$target_dir/release/libpneumatic_ipa.so" "$(xml_attr plant/modelDescription.xml guid)" \
    > "$out/trace_fmi2.txt"
"$out/fmu3_master" --trace "${args[@]}" > "$out/trace_fmi3.txt"
cmp "$out/trace_fmi2.txt" "$out/trace_fmi3.txt"
echo "fmi3: $(wc -l < "$out/trace_fmi3.txt") trace lines bit-identical to FMI 2's"

step "valgrind memcheck (leak check full; errors and definite/indirect/possible leaks fail)"
for mode in cycles trace; do
    run=("$out/fmu3_master" "${args[@]}" 2)
    [ "$mode" = trace ] && run=("$out/fmu3_master" --trace "${args[@]}")
    valgrind -q --error-exitcode=1 --leak-check=full --show-leak-kinds=all \
        --errors-for-leak-kinds=definite,indirect,possible --log-file="$out/valgrind_$mode.txt" \
        "${run[@]}" > "$out/valgrind_${mode}_stdout.txt" \
        || { cat "$out/valgrind_$mode.txt" >&2; exit 1; }
    echo "$mode: no memcheck error, no leak"
done
cmp "$out/trace_fmi3.txt" "$out/valgrind_trace_stdout.txt"

step "AddressSanitizer + UndefinedBehaviorSanitizer (leak check on)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
"$out/fmu3_master_asan" "${args[@]}" "$CYCLES" 2> "$out/asan.txt" | tee "$out/asan_stdout.txt"
if [ -s "$out/asan.txt" ]; then
    cat "$out/asan.txt" >&2
    exit 1
fi
echo "fmu3_master_asan: no ASan/UBSan/LSan report"

step "fmu3_master: all checks passed"
