#!/usr/bin/env bash
# The tests of the release FMUs target/dist/*.fmu (`make dist-test`, part of `make test`).
# What is tested is what the archives hold: they are unzipped, and their binaries loaded.
#   1. the archives: fmpy's validate_fmu, exactly the expected files (modelDescription.xml
#      and documentation byte-identical to `make fmu`'s), each binary's fmi2* exports equal
#      to the official fmi2Functions.h, linux64's glibc symbol versions <= 2.17 and its
#      libraries, win64's imported DLLs (tests/dist/test_archive.py);
#   2. linux64: tests/c/fmu_master.c's full life cycles of both FMUs, and the closed loops of
#      tests/dist/fmu_trace.c with u and y bit-identical to the host build's (target/release);
#   3. win64 under Wine: the same two C masters built with mingw-w64 (LoadLibrary through
#      tests/dist/windows/dlfcn.h), the traces bit-identical to the host build's;
#   4. aarch64-linux under qemu-aarch64: the same two C masters built with
#      aarch64-linux-gnu-gcc on the aarch64 libraries of tools/build-dist.sh, the traces
#      bit-identical to the host build's; the newest GLIBC symbol version they need, printed;
#   5. linux64: the whole fmpy suite (python/tests) on the release FMUs;
#   6. the panic boundary (tests/reliability_panic.rs, feature fault-injection) linked as
#      the linux64 library is, by cargo-zigbuild against glibc 2.17 with zig's unwinder in
#      place of libgcc_s, in a target directory of its own (the feature never reaches an FMU).
# Needs the host build (make fmu), the release FMUs (make dist), the venv (make venv) and
# the tools of tools/ensure-system-packages.sh. Artifacts go to target/dist-build/test/.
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
rm -rf "$out/pfc" "$out/ipa"
mkdir -p "$out"
guid_of() { sed -n 's/.*guid="\([^"]*\)".*/\1/p' "$1" | head -n 1; }
pfc_guid=$(guid_of modelDescription.xml)
ipa_guid=$(guid_of plant/modelDescription.xml)
for f in target/dist/PneumaticPFC.fmu target/dist/PneumaticIPA.fmu \
         "$target_dir/release/libpneumatic_pfc.so" "$target_dir/release/libpneumatic_ipa.so" \
         "$fmi_headers/fmi2Functions.h" "$VPY" "$WINE"; do
    [ -e "$f" ] || { echo "missing: $f (make dist, make fmu, make venv, make setup)" >&2; exit 1; }
done
"$PYTHON" -m zipfile -e target/dist/PneumaticPFC.fmu "$out/pfc"
"$PYTHON" -m zipfile -e target/dist/PneumaticIPA.fmu "$out/ipa"

step "the archives: contents, exports vs fmi2Functions.h, glibc and DLL imports, validate_fmu"
FMI2_HEADERS="$fmi_headers" "$VPY" -m pytest -q -p no:cacheprovider tests/dist/test_archive.py

step "linux64: fmu_master ($CYCLES life cycles of both FMUs) and fmu_trace vs the host build"
gcc "${CFLAGS[@]}" -isystem "$fmi_headers" -I tests/c tests/c/fmu_master.c -ldl -o "$out/fmu_master"
gcc "${CFLAGS[@]}" -isystem "$fmi_headers" -I tests/c tests/dist/fmu_trace.c -ldl -o "$out/fmu_trace"
pfc_so="$out/pfc/binaries/linux64/PneumaticPFC.so"
ipa_so="$out/ipa/binaries/linux64/PneumaticIPA.so"
"$out/fmu_master" "$pfc_so" "$pfc_guid" "$ipa_so" "$ipa_guid" "$CYCLES"
"$out/fmu_trace" "$target_dir/release/libpneumatic_pfc.so" "$pfc_guid" \
    "$target_dir/release/libpneumatic_ipa.so" "$ipa_guid" > "$out/trace_host.txt"
"$out/fmu_trace" "$pfc_so" "$pfc_guid" "$ipa_so" "$ipa_guid" > "$out/trace_linux64.txt"
cmp "$out/trace_host.txt" "$out/trace_linux64.txt"
echo "linux64: $(wc -l < "$out/trace_linux64.txt") trace lines bit-identical to the host build's"

step "win64 under Wine: fmu_master.exe and fmu_trace.exe (mingw-w64, LoadLibrary)"
win="$out/win64"
mkdir -p "$win"
rm -f "$win/bcryptprimitives.dll"
MINGW=(x86_64-w64-mingw32-gcc "${CFLAGS[@]}" -D__USE_MINGW_ANSI_STDIO=1 -isystem "$fmi_headers"
       -I tests/dist/windows)
"${MINGW[@]}" -I tests/c tests/c/fmu_master.c -o "$win/fmu_master.exe"
"${MINGW[@]}" -I tests/c tests/dist/fmu_trace.c -o "$win/fmu_trace.exe"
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
pfc_dll=$(winpath "$out/pfc/binaries/win64/PneumaticPFC.dll")
ipa_dll=$(winpath "$out/ipa/binaries/win64/PneumaticIPA.dll")
"$WINE" "$win/fmu_master.exe" "$pfc_dll" "$pfc_guid" "$ipa_dll" "$ipa_guid" "$CYCLES" \
    > "$out/fmu_master_win64.txt"
tr -d '\r' < "$out/fmu_master_win64.txt"
"$WINE" "$win/fmu_trace.exe" "$pfc_dll" "$pfc_guid" "$ipa_dll" "$ipa_guid" \
    | tr -d '\r' > "$out/trace_win64.txt"
cmp "$out/trace_host.txt" "$out/trace_win64.txt"
echo "win64: $(wc -l < "$out/trace_win64.txt") trace lines bit-identical to the host build's"

step "aarch64-linux under qemu-aarch64: fmu_master and fmu_trace (aarch64-linux-gnu-gcc)"
a64="$out/aarch64"
mkdir -p "$a64"
A64_CC=(aarch64-linux-gnu-gcc "${CFLAGS[@]}" -isystem "$fmi_headers" -I tests/c)
QEMU=(qemu-aarch64 -L /usr/aarch64-linux-gnu)
"${A64_CC[@]}" tests/c/fmu_master.c -ldl -o "$a64/fmu_master"
"${A64_CC[@]}" tests/dist/fmu_trace.c -ldl -o "$a64/fmu_trace"
a64_pfc="$target_dir/dist-build/stripped/aarch64/libpneumatic_pfc.so"
a64_ipa="$target_dir/dist-build/stripped/aarch64/libpneumatic_ipa.so"
for so in "$a64_pfc" "$a64_ipa"; do
    header=$(aarch64-linux-gnu-objdump -f "$so")
    [[ "$header" == *"file format elf64-littleaarch64"* ]] || { echo "$so: not aarch64" >&2; exit 1; }
    glibc=$(aarch64-linux-gnu-objdump -T "$so" | grep -o 'GLIBC_[0-9.]*' | sort -u -V | tail -n 1)
    echo "$(basename "$so"): newest glibc symbol version needed: ${glibc:?none found}"
done
"${QEMU[@]}" "$a64/fmu_master" "$a64_pfc" "$pfc_guid" "$a64_ipa" "$ipa_guid" "$CYCLES"
"${QEMU[@]}" "$a64/fmu_trace" "$a64_pfc" "$pfc_guid" "$a64_ipa" "$ipa_guid" > "$out/trace_aarch64.txt"
cmp "$out/trace_host.txt" "$out/trace_aarch64.txt"
echo "aarch64-linux: $(wc -l < "$out/trace_aarch64.txt") trace lines bit-identical to the host build's"

step "linux64: the fmpy suite (python/tests) on target/dist/*.fmu"
PFC_FMU="$PWD/target/dist/PneumaticPFC.fmu" IPA_FMU="$PWD/target/dist/PneumaticIPA.fmu" \
    "$VPY" -m pytest -q -p no:cacheprovider python/tests

step "the panic boundary with zig's unwinder (cargo-zigbuild test, fault-injection)"
# (From target/dist-build, as in tools/build-dist.sh: zig's paths must reach bindgen absolute.)
root=$PWD
(cd "$target_dir/dist-build" && PATH="$root/target/dist-tools/bin:$PATH" \
    CARGO_TARGET_DIR="$target_dir/dist-build/linux-fault-injection" \
    cargo-zigbuild test --manifest-path "$root/Cargo.toml" -p pneumatic-pfc \
    --features fault-injection --test reliability_panic --target x86_64-unknown-linux-gnu.2.17)

step "dist-test: all checks passed"
