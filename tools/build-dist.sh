#!/usr/bin/env bash
# `make dist`: the release FMUs target/dist/PneumaticPFC.fmu and target/dist/PneumaticIPA.fmu
# (FMI 2.0), each with
#   binaries/linux64/<id>.so   x86_64-unknown-linux-gnu, linked by cargo-zigbuild against
#                              glibc 2.17 stubs (the manylinux2014 baseline), rustup's toolchain;
#   binaries/win64/<id>.dll    x86_64-pc-windows-gnu, std built from source (-Zbuild-std) by
#                              Debian's rustc-web, linked by mingw-w64 with libgcc and the C
#                              runtime's extras inside: it needs only DLLs of Windows 10+;
# and the modelDescription.xml and documentation of `make fmu` (tools/package_fmu.py);
# and their FMI 3.0 twins target/dist/fmi3/PneumaticPFC.fmu and PneumaticIPA.fmu, with the
# same libraries (they export the fmi2* and the fmi3* functions) as
#   binaries/x86_64-linux/<id>.so, binaries/x86_64-windows/<id>.dll and
#   binaries/aarch64-linux/<id>.so  aarch64-unknown-linux-gnu, std built from source by
#                              Debian's rustc-web, linked by aarch64-linux-gnu-gcc against
#                              Debian 12's cross glibc (the FMI 2 archives have no aarch64
#                              folder; tests/dist/run.sh runs these libraries under qemu).
# Each target has a target directory of its own under target/dist-build/, so these builds
# never invalidate the host build's cache, and rebuilds are incremental.
# The tools come from tools/ensure-system-packages.sh (`make setup`).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

PYTHON=${PYTHON:-python3}
# Reproducible archives: the PE timestamps that the mingw-w64 linker and strip write (the
# only bytes of a library that would change from one build to the next) are this date,
# 1980-01-01, the zip entries' date.
export SOURCE_DATE_EPOCH=${SOURCE_DATE_EPOCH:-315532800}
build=target/dist-build
tools=target/dist-tools
packages=(-p pneumatic-pfc -p pneumatic-ipa)

step() { printf '\n== %s\n' "$*"; }

for f in "$tools/bin/cargo-zigbuild" /usr/bin/cargo /usr/bin/rustc \
         /usr/lib/rustlib/src/rust/library/Cargo.lock; do
    [ -e "$f" ] || { echo "missing $f: run make setup" >&2; exit 1; }
done
command -v x86_64-w64-mingw32-gcc >/dev/null || { echo "no mingw-w64: run make setup" >&2; exit 1; }
command -v aarch64-linux-gnu-gcc >/dev/null || { echo "no aarch64-linux-gnu-gcc: run make setup" >&2; exit 1; }

step "linux64: cargo zigbuild --target x86_64-unknown-linux-gnu.2.17"
# zig comes from the ziglang package in the tools venv (cargo-zigbuild runs `python3 -m
# ziglang`), cargo and rustc stay rustup's. Run from $build: cargo-zigbuild passes zig's
# header directories to bindgen relative to the working directory when they lie below it,
# and build scripts run elsewhere.
mkdir -p "$build"
(cd "$build" && PATH="$root/$tools/bin:$PATH" CARGO_TARGET_DIR="$root/$build/linux" \
    cargo zigbuild --manifest-path "$root/Cargo.toml" --release --lib "${packages[@]}" \
    --target x86_64-unknown-linux-gnu.2.17)
linux_dir="$build/linux/x86_64-unknown-linux-gnu/release"

# bindgen (fmi-sys, through the fmi crate) parses the FMI headers for the target with
# libclang, which does not find its own resource directory (mm_malloc.h) for mingw: pass it.
resource_dir=$(ls -d /usr/lib/llvm-*/lib/clang/*/ 2>/dev/null | sort -V | tail -n 1)
[ -n "$resource_dir" ] || { echo "no clang resource directory under /usr/lib/llvm-*" >&2; exit 1; }
# build_std TARGET DIR LINKER: both libraries for TARGET, std built from source
# (-Zbuild-std) by Debian's rustc-web, linked by LINKER, in the target directory $build/DIR.
build_std() {
    local triple=$1 dir=$2 linker=$3 var=${1//-/_}
    env PATH="/usr/bin:$PATH" RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1 \
        CARGO_TARGET_DIR="$PWD/$build/$dir" "CARGO_TARGET_${var^^}_LINKER=$linker" \
        "BINDGEN_EXTRA_CLANG_ARGS_$var=-resource-dir=${resource_dir%/}" \
        /usr/bin/cargo build --release --lib "${packages[@]}" \
        -Zbuild-std=std,panic_unwind --target "$triple"
}

step "win64: cargo build -Zbuild-std --target x86_64-pc-windows-gnu (Debian's rustc-web)"
build_std x86_64-pc-windows-gnu windows x86_64-w64-mingw32-gcc
windows_dir="$build/windows/x86_64-pc-windows-gnu/release"

step "aarch64-linux: cargo build -Zbuild-std --target aarch64-unknown-linux-gnu (Debian's rustc-web)"
# Linked by Debian's cross gcc; bindgen's libclang finds the cross glibc's headers under
# /usr/aarch64-linux-gnu by itself.
build_std aarch64-unknown-linux-gnu aarch64 aarch64-linux-gnu-gcc
aarch64_dir="$build/aarch64/aarch64-unknown-linux-gnu/release"

step "strip the symbol tables (the dynamic symbols and the DLL exports stay)"
# What FMU exporters ship in release archives. Done on copies after the link, so that the
# builds' caches stay valid.
stripped="$build/stripped"
mkdir -p "$stripped"
for lib in pneumatic_pfc pneumatic_ipa; do
    strip --strip-all -o "$stripped/lib$lib.so" "$linux_dir/lib$lib.so"
    x86_64-w64-mingw32-strip --strip-all -o "$stripped/$lib.dll" "$windows_dir/$lib.dll"
    mkdir -p "$stripped/aarch64"
    aarch64-linux-gnu-strip --strip-all -o "$stripped/aarch64/lib$lib.so" "$aarch64_dir/lib$lib.so"
done
ls -l "$stripped"

step "package target/dist/PneumaticPFC.fmu and target/dist/PneumaticIPA.fmu"
"$PYTHON" tools/package_fmu.py --out target/dist/PneumaticPFC.fmu \
    --binary "linux64=$stripped/libpneumatic_pfc.so" --binary "win64=$stripped/pneumatic_pfc.dll"
"$PYTHON" tools/package_fmu.py --out target/dist/PneumaticIPA.fmu \
    --model-description plant/modelDescription.xml --documentation plant/documentation \
    --binary "linux64=$stripped/libpneumatic_ipa.so" --binary "win64=$stripped/pneumatic_ipa.dll"

step "package target/dist/fmi3/PneumaticPFC.fmu and target/dist/fmi3/PneumaticIPA.fmu"
# package_fmi3 ID LIBRARY MODEL_DESCRIPTION [package_fmu.py options]
package_fmi3() {
    "$PYTHON" tools/package_fmu.py --out "target/dist/fmi3/$1.fmu" --model-description "$3" \
        --binary "x86_64-linux=$stripped/lib$2.so" --binary "x86_64-windows=$stripped/$2.dll" \
        --binary "aarch64-linux=$stripped/aarch64/lib$2.so" "${@:4}"
}
package_fmi3 PneumaticPFC pneumatic_pfc fmi3/modelDescription.xml
package_fmi3 PneumaticIPA pneumatic_ipa plant/fmi3/modelDescription.xml \
    --documentation plant/documentation
