#!/usr/bin/env bash
# Installs what the build and `make test` need and a fresh machine may lack. Nothing is
# installed when all are present.
#
# From Debian's packages:
#   - libclang (bindgen in the fmi crates), valgrind (the C memory checks), the Python venv
#     module (the pinned test venv);
#   - for `make dist` (the multi-platform FMUs, tools/build-dist.sh) and its tests:
#     rustc-web, cargo-web and rust-web-src (a second Rust toolchain, /usr/bin/rustc and
#     /usr/bin/cargo, with the standard library's sources, to build std for targets that
#     rustup cannot download here; the normal build keeps using rustup's toolchain, first
#     on PATH), gcc-mingw-w64-x86-64 (the Windows linker and C compiler), wine64 (runs the
#     win64 DLL in the tests).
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
python3 -c 'import venv, ensurepip' 2>/dev/null || need+=(python3-venv)
# make dist: the cross toolchain. (Checked by file: /usr/bin/cargo may be rustup's proxy's
# namesake on other machines, so the package's own files are what count.)
[ -x /usr/bin/rustc ] && [ -x /usr/bin/cargo ] || need+=(rustc-web cargo-web)
[ -f /usr/lib/rustlib/src/rust/library/Cargo.lock ] || need+=(rust-web-src)
command -v x86_64-w64-mingw32-gcc >/dev/null || need+=(gcc-mingw-w64-x86-64)
[ -x /usr/lib/wine/wine64 ] || need+=(wine64)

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
