#!/usr/bin/env bash
# The tests of the release FMUs target/dist/*.fmu (FMI 2.0) and target/dist/fmi3/*.fmu
# (FMI 3.0) (`make dist-test`, part of `make test`). What is tested is what the archives
# hold: they are unzipped, and their binaries loaded.
#   1. the archives: fmpy's validate_fmu, exactly the expected files (modelDescription.xml,
#      documentation and icon byte-identical to `make fmu`'s), each binary's fmi2*/fmi3*
#      exports equal to the official fmi2Functions.h/fmi3Functions.h, the x86-64 Linux
#      glibc symbol versions <= 2.17, the Linux libraries needed, the Windows DLLs imported
#      (tests/dist/test_archive.py, parametrized by FMI version, FMU and platform);
#   2. on each platform the C masters: tests/c/fmu_master.c (FMI 2) and tests/c/fmu3_master.c
#      (FMI 3) run full life cycles of both FMUs, tests/dist/fmu_trace.c and
#      fmu3_master --trace closed loops whose u and y are bit-identical to the host build's
#      FMI 2 trace (target/release):
#        x86-64 Linux natively; x86-64 Windows under Wine, built with mingw-w64 (LoadLibrary
#        through tests/dist/windows/dlfcn.h); aarch64 Linux under qemu-aarch64, built with
#        aarch64-linux-gnu-gcc (FMI 2: the aarch64 libraries of tools/build-dist.sh, which
#        the FMI 2 archives do not hold), with the newest GLIBC symbol version printed;
#   3. linux64: the whole fmpy suite (python/tests) on the release FMUs;
#   4. the panic boundary (tests/reliability_panic.rs, feature fault-injection) linked as
#      the linux64 library is, by cargo-zigbuild against glibc 2.17 with zig's unwinder in
#      place of libgcc_s, in a target directory of its own (the feature never reaches an FMU).
# The FMI 3 parts run when the tree has the FMI 3 glue (fmi3-slave/). Needs the host build
# (make fmu), the release FMUs (make dist), the venv (make venv) and the tools of
# tools/ensure-system-packages.sh. Artifacts go to target/dist-build/test/.
set -euo pipefail
cd "$(dirname "$0")/../.."

CARGO=${CARGO:-cargo}
PYTHON=${PYTHON:-python3}
VPY=${VPY:-.venv/bin/python}
CYCLES=${FMU_MASTER_CYCLES:-5}
CFLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -g)
WINE=${WINE:-/usr/lib/wine/wine64}

step() { printf '\n== %s\n' "$*"; }

. tests/c/cargo_paths.sh
out="$target_dir/dist-build/test"
rm -rf "$out/pfc" "$out/ipa" "$out/fmi3"
mkdir -p "$out"
xml_attr() { sed -n "s/.*$2=\"\([^\"]*\)\".*/\1/p" "$1" | head -n 1; }
pfc_guid=$(xml_attr modelDescription.xml guid)
ipa_guid=$(xml_attr plant/modelDescription.xml guid)
# The FMI 3 archives are tested when the tree has the FMI 3 glue (then they must exist).
fmi3=0
[ -d fmi3-slave ] && fmi3=1
need=(target/dist/PneumaticPFC.fmu target/dist/PneumaticIPA.fmu
      "$target_dir/release/libpneumatic_pfc.so" "$target_dir/release/libpneumatic_ipa.so"
      "$fmi_headers/fmi2Functions.h" "$VPY" "$WINE")
[ "$fmi3" = 1 ] && need+=(target/dist/fmi3/PneumaticPFC.fmu target/dist/fmi3/PneumaticIPA.fmu
                          "$fmi3_headers/fmi3Functions.h")
for f in "${need[@]}"; do
    [ -e "$f" ] || { echo "missing: $f (make dist, make fmu, make venv, make setup)" >&2; exit 1; }
done
"$PYTHON" -m zipfile -e target/dist/PneumaticPFC.fmu "$out/pfc"
"$PYTHON" -m zipfile -e target/dist/PneumaticIPA.fmu "$out/ipa"
if [ "$fmi3" = 1 ]; then
    "$PYTHON" -m zipfile -e target/dist/fmi3/PneumaticPFC.fmu "$out/fmi3/pfc"
    "$PYTHON" -m zipfile -e target/dist/fmi3/PneumaticIPA.fmu "$out/fmi3/ipa"
    pfc_token=$(xml_attr "$out/fmi3/pfc/modelDescription.xml" instantiationToken)
    ipa_token=$(xml_attr "$out/fmi3/ipa/modelDescription.xml" instantiationToken)
fi

step "the archives: contents, exports vs fmi2Functions.h and fmi3Functions.h, glibc and DLL imports, validate_fmu"
FMI2_HEADERS="$fmi_headers" FMI3_HEADERS="$fmi3_headers" \
    "$VPY" -m pytest -q -p no:cacheprovider tests/dist/test_archive.py

# build_masters DIR EXE LIBS CC...: tests/c/fmu_master.c, tests/dist/fmu_trace.c and (FMI 3)
# tests/c/fmu3_master.c, built by the C compiler command CC into DIR, names ending in EXE,
# linked with LIBS (-ldl, or nothing on Windows).
build_masters() {
    local dir=$1 exe=$2 libs=()
    [ -n "$3" ] && libs=("$3")
    shift 3
    mkdir -p "$dir"
    "$@" -isystem "$fmi_headers" -I tests/c tests/c/fmu_master.c "${libs[@]}" -o "$dir/fmu_master$exe"
    "$@" -isystem "$fmi_headers" -I tests/c tests/dist/fmu_trace.c "${libs[@]}" -o "$dir/fmu_trace$exe"
    if [ "$fmi3" = 1 ]; then
        "$@" -isystem "$fmi3_headers" -I tests/c tests/c/fmu3_master.c "${libs[@]}" \
            -o "$dir/fmu3_master$exe"
    fi
}

# run_masters PLATFORM DIR EXE PFC2 IPA2 PFC3 IPA3 [RUNNER...]: the masters of DIR, run by
# RUNNER (none: natively): $CYCLES life cycles of the FMI 2 libraries PFC2 and IPA2 and of
# the FMI 3 ones PFC3 and IPA3, and the closed-loop traces through both, each byte for byte
# the FMI 2 host build's.
run_masters() {
    local platform=$1 dir=$2 exe=$3 pfc2=$4 ipa2=$5 pfc3=$6 ipa3=$7
    shift 7
    "$@" "$dir/fmu_master$exe" "$pfc2" "$pfc_guid" "$ipa2" "$ipa_guid" "$CYCLES" | tr -d '\r'
    "$@" "$dir/fmu_trace$exe" "$pfc2" "$pfc_guid" "$ipa2" "$ipa_guid" | tr -d '\r' \
        > "$out/trace_$platform.txt"
    cmp "$out/trace_host.txt" "$out/trace_$platform.txt"
    echo "$platform, FMI 2: $(wc -l < "$out/trace_$platform.txt") trace lines bit-identical to the host build's"
    [ "$fmi3" = 1 ] || return 0
    "$@" "$dir/fmu3_master$exe" "$pfc3" "$pfc_token" "$ipa3" "$ipa_token" "$CYCLES" | tr -d '\r'
    "$@" "$dir/fmu3_master$exe" --trace "$pfc3" "$pfc_token" "$ipa3" "$ipa_token" | tr -d '\r' \
        > "$out/trace_${platform}_fmi3.txt"
    cmp "$out/trace_host.txt" "$out/trace_${platform}_fmi3.txt"
    echo "$platform, FMI 3: $(wc -l < "$out/trace_${platform}_fmi3.txt") trace lines bit-identical to the host build's FMI 2"
}

step "x86-64 Linux: the C masters ($CYCLES life cycles of each FMU) and traces vs the host build"
build_masters "$out" "" -ldl gcc "${CFLAGS[@]}"
"$out/fmu_trace" "$target_dir/release/libpneumatic_pfc.so" "$pfc_guid" \
    "$target_dir/release/libpneumatic_ipa.so" "$ipa_guid" > "$out/trace_host.txt"
run_masters linux64 "$out" "" \
    "$out/pfc/binaries/linux64/PneumaticPFC.so" "$out/ipa/binaries/linux64/PneumaticIPA.so" \
    "$out/fmi3/pfc/binaries/x86_64-linux/PneumaticPFC.so" \
    "$out/fmi3/ipa/binaries/x86_64-linux/PneumaticIPA.so"

step "x86-64 Windows under Wine: the C masters built with mingw-w64 (LoadLibrary)"
win="$out/win64"
mkdir -p "$win"
rm -f "$win/bcryptprimitives.dll"
MINGW=(x86_64-w64-mingw32-gcc "${CFLAGS[@]}" -D__USE_MINGW_ANSI_STDIO=1 -I tests/dist/windows)
build_masters "$win" .exe "" "${MINGW[@]}"
# Wine before 9 lacks bcryptprimitives.dll (ProcessPrng), which Windows 10+ has and Rust's
# std imports: a test-only stand-in goes next to the test programs, not into the FMU.
wine_dlls=$(dirname "$(dirname "$WINE")")/x86_64-linux-gnu/wine/x86_64-windows
[ -d "$wine_dlls" ] || wine_dlls=/usr/lib/x86_64-linux-gnu/wine/x86_64-windows
if [ ! -e "$wine_dlls/bcryptprimitives.dll" ]; then
    echo "this Wine has no bcryptprimitives.dll: using tests/dist/windows/bcryptprimitives.c"
    "${MINGW[@]}" -shared tests/dist/windows/bcryptprimitives.c -lbcrypt \
        -o "$win/bcryptprimitives.dll"
fi
export WINEPREFIX="$target_dir/dist-build/wine" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
if [ ! -f "$WINEPREFIX/system.reg" ]; then
    "$WINE" wineboot --init > "$out/wineboot.txt" 2>&1 || { cat "$out/wineboot.txt" >&2; exit 1; }
fi
winpath() { printf 'Z:%s' "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
run_masters win64 "$win" .exe \
    "$(winpath "$out/pfc/binaries/win64/PneumaticPFC.dll")" \
    "$(winpath "$out/ipa/binaries/win64/PneumaticIPA.dll")" \
    "$( [ "$fmi3" = 1 ] && winpath "$out/fmi3/pfc/binaries/x86_64-windows/PneumaticPFC.dll")" \
    "$( [ "$fmi3" = 1 ] && winpath "$out/fmi3/ipa/binaries/x86_64-windows/PneumaticIPA.dll")" \
    "$WINE"

step "aarch64 Linux under qemu-aarch64: the C masters built with aarch64-linux-gnu-gcc"
# The FMI 2 archives have no aarch64 folder: their aarch64 libraries are tools/build-dist.sh's.
a64_pfc="$target_dir/dist-build/stripped/aarch64/libpneumatic_pfc.so"
a64_ipa="$target_dir/dist-build/stripped/aarch64/libpneumatic_ipa.so"
for so in "$a64_pfc" "$a64_ipa"; do
    header=$(aarch64-linux-gnu-objdump -f "$so")
    [[ "$header" == *"file format elf64-littleaarch64"* ]] || { echo "$so: not aarch64" >&2; exit 1; }
    glibc=$(aarch64-linux-gnu-objdump -T "$so" | grep -o 'GLIBC_[0-9.]*' | sort -u -V | tail -n 1)
    echo "$(basename "$so"): newest glibc symbol version needed: ${glibc:?none found}"
done
build_masters "$out/aarch64" "" -ldl aarch64-linux-gnu-gcc "${CFLAGS[@]}"
run_masters aarch64 "$out/aarch64" "" "$a64_pfc" "$a64_ipa" \
    "$out/fmi3/pfc/binaries/aarch64-linux/PneumaticPFC.so" \
    "$out/fmi3/ipa/binaries/aarch64-linux/PneumaticIPA.so" \
    qemu-aarch64 -L /usr/aarch64-linux-gnu

step "linux64: the fmpy suite (python/tests) on target/dist/*.fmu and target/dist/fmi3/*.fmu"
fmi3_env=()
[ "$fmi3" = 1 ] && fmi3_env=(PFC_FMU3="$PWD/target/dist/fmi3/PneumaticPFC.fmu"
                             IPA_FMU3="$PWD/target/dist/fmi3/PneumaticIPA.fmu")
env PFC_FMU="$PWD/target/dist/PneumaticPFC.fmu" IPA_FMU="$PWD/target/dist/PneumaticIPA.fmu" \
    "${fmi3_env[@]}" "$VPY" -m pytest -q -p no:cacheprovider python/tests

step "the panic boundary with zig's unwinder (cargo-zigbuild test, fault-injection)"
# (From target/dist-build, as in tools/build-dist.sh: zig's paths must reach bindgen absolute.)
root=$PWD
(cd "$target_dir/dist-build" && PATH="$root/target/dist-tools/bin:$PATH" \
    CARGO_TARGET_DIR="$target_dir/dist-build/linux-fault-injection" \
    cargo-zigbuild test --manifest-path "$root/Cargo.toml" -p pneumatic-pfc \
    --features fault-injection --test reliability_panic --target x86_64-unknown-linux-gnu.2.17)

step "dist-test: all checks passed"
