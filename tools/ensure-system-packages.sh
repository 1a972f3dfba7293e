#!/usr/bin/env bash
# Installs what the build and `make test` need and a fresh machine may lack. Nothing is
# installed when all are present.
#
# From Debian's packages:
#   - libclang (bindgen in the fmi crates), valgrind (the C memory checks), g++ (the C++
#     check of the header), the Python venv module (the pinned test venv);
#   - rustc-web, cargo-web and rust-web-src: a second Rust toolchain (/usr/bin/rustc and
#     /usr/bin/cargo) with the standard library's sources, to build std or core for targets
#     that rustup cannot download here (`make dist`, `make embedded`); the normal build keeps
#     using rustup's toolchain, first on PATH;
#   - for `make dist` and its tests: gcc-mingw-w64-x86-64 (the Windows linker and C
#     compiler), wine64 (runs the win64 DLL in the tests), gcc-aarch64-linux-gnu and
#     libc6-dev-arm64-cross (the aarch64-linux linker, C compiler and glibc), qemu-user
#     (runs the aarch64 C master and library in the tests);
#   - for `make embedded`: gcc-arm-none-eabi, binutils and newlib (the firmware example),
#     qemu-system-arm (runs it on emulated Cortex-M boards).
# From PyPI, pinned in tools/dist-requirements.txt, into the tools venv target/dist-tools:
#   cargo-zigbuild and ziglang (link the linux64 library against glibc 2.17).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
need=()
if ! ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so' \
    && ! { [ -n "${LIBCLANG_PATH:-}" ] && ls "$LIBCLANG_PATH"/libclang*.so* >/dev/null 2>&1; }; then
    need+=(libclang-dev)
fi
command -v valgrind >/dev/null || need+=(valgrind)
command -v g++ >/dev/null || need+=(g++)
python3 -c 'import venv, ensurepip' 2>/dev/null || need+=(python3-venv)
# The cross toolchain (make dist, make embedded), checked by the packages' own files.
[ -x /usr/bin/rustc ] || need+=(rustc-web)
[ -x /usr/bin/cargo ] || need+=(cargo-web)
[ -f /usr/lib/rustlib/src/rust/library/Cargo.lock ] || need+=(rust-web-src)
# make dist
command -v x86_64-w64-mingw32-gcc >/dev/null || need+=(gcc-mingw-w64-x86-64)
[ -x /usr/lib/wine/wine64 ] || need+=(wine64)
command -v aarch64-linux-gnu-gcc >/dev/null || need+=(gcc-aarch64-linux-gnu)
[ -f /usr/aarch64-linux-gnu/lib/libc.so.6 ] || need+=(libc6-dev-arm64-cross)
command -v qemu-aarch64 >/dev/null || need+=(qemu-user)
# make embedded
command -v arm-none-eabi-gcc >/dev/null || need+=(gcc-arm-none-eabi binutils-arm-none-eabi)
[ -f /usr/lib/arm-none-eabi/newlib/libc.a ] || need+=(libnewlib-arm-none-eabi)
command -v qemu-system-arm >/dev/null || need+=(qemu-system-arm)

if [ ${#need[@]} -gt 0 ]; then
    echo "installing: ${need[*]}" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    # Other installs may hold the dpkg lock: wait for it rather than fail.
    $SUDO apt-get -o DPkg::Lock::Timeout=900 update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=900 install -y -qq \
        --no-install-recommends "${need[@]}" >/dev/null
fi

# The tools venv: reinstalled when tools/dist-requirements.txt changes.
tools="$root/target/dist-tools"
requirements="$root/tools/dist-requirements.txt"
if ! cmp -s "$requirements" "$tools/.installed" 2>/dev/null; then
    echo "installing the dist tools venv ($tools)" >&2
    rm -rf "$tools"
    python3 -m venv "$tools"
    "$tools/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements"
    cp "$requirements" "$tools/.installed"
fi
