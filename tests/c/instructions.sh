#!/usr/bin/env bash
# Instructions per FMI co-simulation cycle (fmi2SetReal + fmi2DoStep + fmi2GetReal, the C
# master's loop included), counted by valgrind --tool=callgrind with the C master
# bench/c/fmi_instructions.c through dlopen: (I(2N cycles) - I(N cycles)) / N, so startup
# and initialisation cancel out. Instruction counts do not depend on machine load.
# The FMI 3 cycle (fmi3SetFloat64 + fmi3DoStep + fmi3GetFloat64, bench/c/fmi3_instructions.c)
# beside it, on the libraries of make fmu's FMI 3 FMUs (target/fmu/fmi3/, unzipped), rows
# pfc3_* and ipa3; required when the tree has the FMI 3 glue (fmi3-slave/).
#
#   bash tests/c/instructions.sh           prints one line per FMU and observer
#   bash tests/c/instructions.sh --check   also fails when a count exceeds its budget
#                                          (tests/c/instruction_budget.txt)
#   bash tests/c/instructions.sh --json    prints a JSON object (bench/report.py)
#   bash tests/c/instructions.sh --time    the same masters natively, no valgrind: wall-clock
#                                          ns per cycle, (T(2N) - T(N)) / N, the median of 5,
#                                          N = PFC_TIME_CYCLES (1000000); load-dependent, so
#                                          for make bench only (--time-json: bench/report.py)
#
# Needs gcc, valgrind and python3. Callgrind files go to $TARGET/c/instructions/, where
# `callgrind_annotate FILE` shows the per-function costs.
set -euo pipefail
cd "$(dirname "$0")/../.."

CARGO=${CARGO:-cargo}
CC=${PFC_CC:-gcc}
PYTHON=${PYTHON:-python3}
N=${PFC_ICOUNT_CYCLES:-100000}
mode=${1:-}
timing=0
case "$mode" in
    --time|--time-json) timing=1; N=${PFC_TIME_CYCLES:-1000000} ;;
esac

"$CARGO" build --release --lib -p pneumatic-pfc -p pneumatic-ipa >&2
. tests/c/cargo_paths.sh
lib_dir="$target_dir/release"
out="$target_dir/c/instructions"
mkdir -p "$out"
"$CC" -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -isystem "$fmi_headers" \
    bench/c/fmi_instructions.c -ldl -o "$out/fmi_instructions"
"$CC" -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror bench/c/floor.c -lm -o "$out/floor"
"$CC" -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror -isystem "$fmi3_headers" -I tests/c \
    bench/c/fmi3_instructions.c -ldl -o "$out/fmi3_instructions"

guid_of() { sed -n 's/.*guid="\([^"]*\)".*/\1/p' "$1" | head -n 1; }
vr_of() { sed -n "s/.*name=\"$2\" valueReference=\"\([0-9]*\)\".*/\1/p" "$1" | head -n 1; }
pfc_md=modelDescription.xml
ipa_md=plant/modelDescription.xml

# Total instructions (with --time: nanoseconds) of one run: name, cycles, command (CYCLES
# in it is replaced).
count() {
    local name=$1 cycles=$2
    shift 2
    local file="$out/$name.$cycles.callgrind" args=("$@") start end
    args=("${args[@]/#CYCLES/$cycles}")
    if [ "$timing" = 1 ]; then
        start=$(date +%s%N)
        "${args[@]}" > /dev/null 2> "$out/$name.$cycles.log" \
            || { cat "$out/$name.$cycles.log" >&2; exit 1; }
        end=$(date +%s%N)
        echo $((end - start))
        return
    fi
    valgrind --tool=callgrind --callgrind-out-file="$file" "${args[@]}" \
        > /dev/null 2> "$out/$name.$cycles.log" || { cat "$out/$name.$cycles.log" >&2; exit 1; }
    sed -n 's/^totals: *\([0-9]*\).*/\1/p; s/^summary: *\([0-9]*\).*/\1/p' "$file" | head -n 1
}

# Instructions (with --time: ns, the median of 5) per cycle of a command: name, command
# with CYCLES for the count.
per_cycle() {
    local name=$1
    shift
    local one two
    if [ "$timing" = 1 ]; then
        local runs=() i
        for i in 1 2 3 4 5; do
            one=$(count "$name" "$N" "$@")
            two=$(count "$name" $((2 * N)) "$@")
            runs+=($((two - one)))
        done
        printf '%s\n' "${runs[@]}" | sort -n | sed -n 3p | awk -v n="$N" '{ printf "%.1f\n", $1 / n }'
        return
    fi
    one=$(count "$name" "$N" "$@")
    two=$(count "$name" $((2 * N)) "$@")
    echo $(( (two - one + N / 2) / N ))
}

master="$out/fmi_instructions"
pfc=("$master" "$lib_dir/libpneumatic_pfc.so" "$(guid_of $pfc_md)" CYCLES 0.01 "$(vr_of $pfc_md u)"
     "$(vr_of $pfc_md setpoint)" "$(vr_of $pfc_md position)")
ipa=("$master" "$lib_dir/libpneumatic_ipa.so" "$(guid_of $ipa_md)" CYCLES 0.01 "$(vr_of $ipa_md position)"
     "$(vr_of $ipa_md u)")
observer=$(vr_of $pfc_md observer)
declare -A counts
counts[pfc_reduced]=$(per_cycle pfc_reduced "${pfc[@]}" --int "$observer=2")
counts[pfc_full]=$(per_cycle pfc_full "${pfc[@]}" --int "$observer=1")
counts[ipa]=$(per_cycle ipa "${ipa[@]}")
# The bare C arithmetic of one update (bench/c/floor.c, sawtooth position), for comparison.
counts[floor_reduced]=$(per_cycle floor_reduced "$out/floor" --only reduced --steps CYCLES)
counts[floor_full]=$(per_cycle floor_full "$out/floor" --only full --steps CYCLES)
names=(pfc_reduced pfc_full ipa floor_reduced floor_full)

# FMI 3: the FMUs' libraries, as a tool finds them after unzipping.
fmi3_fmus="$target_dir/fmu/fmi3"
if [ -d fmi3-slave ] || [ -e "$fmi3_fmus/PneumaticPFC.fmu" ]; then
    attr_of() { sed -n "s/.*$2=\"\([^\"]*\)\".*/\1/p" "$1" | head -n 1; }
    for id in PneumaticPFC PneumaticIPA; do
        [ -e "$fmi3_fmus/$id.fmu" ] || { echo "missing: $fmi3_fmus/$id.fmu (make fmu)" >&2; exit 1; }
        rm -rf "$out/fmi3/$id"
        "$PYTHON" -m zipfile -e "$fmi3_fmus/$id.fmu" "$out/fmi3/$id"
    done
    pfc3_md="$out/fmi3/PneumaticPFC/modelDescription.xml"
    ipa3_md="$out/fmi3/PneumaticIPA/modelDescription.xml"
    lib3_of() { printf '%s/binaries/x86_64-linux/%s.so' "$(dirname "$1")" "$(attr_of "$1" modelIdentifier)"; }
    master3="$out/fmi3_instructions"
    pfc3=("$master3" "$(lib3_of "$pfc3_md")" "$(attr_of "$pfc3_md" instantiationToken)" CYCLES 0.01
          "$(vr_of "$pfc3_md" u)" "$(vr_of "$pfc3_md" setpoint)" "$(vr_of "$pfc3_md" position)")
    ipa3=("$master3" "$(lib3_of "$ipa3_md")" "$(attr_of "$ipa3_md" instantiationToken)" CYCLES 0.01
          "$(vr_of "$ipa3_md" position)" "$(vr_of "$ipa3_md" u)")
    observer3=$(vr_of "$pfc3_md" observer)
    counts[pfc3_reduced]=$(per_cycle pfc3_reduced "${pfc3[@]}" --int64 "$observer3=2")
    counts[pfc3_full]=$(per_cycle pfc3_full "${pfc3[@]}" --int64 "$observer3=1")
    counts[ipa3]=$(per_cycle ipa3 "${ipa3[@]}")
    names+=(pfc3_reduced pfc3_full ipa3)
fi

if [ "$mode" = "--json" ] || [ "$mode" = "--time-json" ]; then
    sep='{'
    for n in "${names[@]}"; do
        printf '%s"%s": %s' "$sep" "$n" "${counts[$n]}"
        sep=', '
    done
    printf '}\n'
    exit 0
fi
what=instructions
[ "$timing" = 1 ] && what=ns
for n in "${names[@]}"; do
    case "$n" in
        floor_*) echo "$what per update, bare C arithmetic ${n#floor_}: ${counts[$n]}" ;;
        *3_*|*3) echo "$what per FMI 3 cycle, $n: ${counts[$n]}" ;;
        *) echo "$what per FMI 2 cycle, $n: ${counts[$n]}" ;;
    esac
done
if [ "$mode" = "--check" ]; then
    status=0
    while read -r n budget; do
        case "$n" in ''|'#'*) continue ;; esac
        if [ -z "${counts[$n]:-}" ]; then
            echo "FAIL: $n has a budget but was not counted (tests/c/instruction_budget.txt)" >&2
            status=1
            continue
        fi
        if [ "${counts[$n]}" -gt "$budget" ]; then
            echo "FAIL: $n takes ${counts[$n]} instructions per cycle, budget $budget" \
                 "(tests/c/instruction_budget.txt)" >&2
            status=1
        fi
    done < tests/c/instruction_budget.txt
    [ "$status" = 0 ] && echo "ok: within tests/c/instruction_budget.txt"
    exit "$status"
fi
