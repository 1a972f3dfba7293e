#!/usr/bin/env bash
# Installs, from Debian's packages, what the build and `make test` need and a fresh machine
# may lack: libclang (bindgen in the fmi crates), valgrind (the C memory checks), g++ (the
# C++ check of the header) and the Python venv module (the pinned test venv). Nothing is installed when all are present.
set -euo pipefail
need=()
if ! ldconfig -p 2>/dev/null | grep -q 'libclang\(-[0-9.]*\)\?\.so' \
    && ! { [ -n "${LIBCLANG_PATH:-}" ] && ls "$LIBCLANG_PATH"/libclang*.so* >/dev/null 2>&1; }; then
    need+=(libclang-dev)
fi
command -v valgrind >/dev/null || need+=(valgrind)
command -v g++ >/dev/null || need+=(g++)
python3 -c 'import venv, ensurepip' 2>/dev/null || need+=(python3-venv)
# --- make embedded (embedded/, examples/embedded/): the no_std library for Cortex-M and its
# firmware example in an emulator. Debian's rustc-web/cargo-web/rust-web-src give a
# /usr/bin/rustc with the core sources for -Zbuild-std=core (rustup here has the host std
# only); gcc-arm-none-eabi and newlib build the firmware; qemu-system-arm runs it.
[ -x /usr/bin/rustc ] || need+=(rustc-web)
[ -x /usr/bin/cargo ] || need+=(cargo-web)
[ -d /usr/lib/rustlib/src/rust/library/core ] || need+=(rust-web-src)
command -v arm-none-eabi-gcc >/dev/null || need+=(gcc-arm-none-eabi binutils-arm-none-eabi)
[ -f /usr/lib/arm-none-eabi/newlib/libc.a ] || need+=(libnewlib-arm-none-eabi)
command -v qemu-system-arm >/dev/null || need+=(qemu-system-arm)
# --- end make embedded
[ ${#need[@]} -eq 0 ] && exit 0
echo "installing: ${need[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get -o DPkg::Lock::Timeout=900 update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=900 install -y -qq \
    --no-install-recommends "${need[@]}" >/dev/null
