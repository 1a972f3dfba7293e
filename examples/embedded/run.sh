#!/usr/bin/env bash
# make embedded: builds the no_std PFC library (embedded/) for thumbv7em-none-eabihf
# (Cortex-M4F/M7) and thumbv6m-none-eabi (Cortex-M0+), links the firmware example of this
# folder for both, runs them on emulated boards (QEMU mps2-an386, a Cortex-M4F; the
# Cortex-M0+ build on mps2-an385, a Cortex-M3, which executes ARMv6-M code), and checks:
#   - the header compiles with -std=c99 -Wall -Wextra -Wpedantic -Werror for both targets;
#   - the u checksums of the 2000-sample closed loops equal, bit for bit, those of the same
#     C loop on the host over the host build of the library and those of pfc_core itself
#     (std build, as the FMU and the host C API use it: embedded/examples/u_checksum.rs);
#   - no panic can be reached from the update path (panic_paths.py on both images).
# Prints flash and RAM (arm-none-eabi-size, and the library's share from the link map),
# the controller storage, the stack and the instructions per update (QEMU -icount).
#
# The cross builds use Debian's rustc/cargo in /usr/bin (with the core sources for
# -Zbuild-std) and a target directory of their own, target/embedded; the host build uses
# $CARGO as usual. tools/ensure-system-packages.sh installs every tool used here.
set -euo pipefail
cd "$(dirname "$0")/../.."

CARGO=${CARGO:-cargo}
OUT=target/embedded
FW=$OUT/firmware
SRC=examples/embedded
mkdir -p "$FW"

API=(pfc_config_default pfc_controller_size pfc_controller_init pfc_controller_step
     pfc_controller_reset pfc_controller_set_alpha pfc_controller_set_input_limits
     pfc_controller_state_estimate pfc_controller_disturbance_estimate
     pfc_controller_coincidence_horizon pfc_status_message pfc_version)
# What must provably not panic: the update path and everything that only reads or resets.
NO_PANIC=(pfc_config_default pfc_controller_size pfc_controller_step pfc_controller_reset
          pfc_controller_state_estimate pfc_controller_disturbance_estimate
          pfc_controller_coincidence_horizon pfc_status_message pfc_version)

CFLAGS=(-std=c99 -Wall -Wextra -Wpedantic -Werror -O2 -g -ffp-contract=off)
declare -A RUST_TARGET=([m4f]=thumbv7em-none-eabihf [m0plus]=thumbv6m-none-eabi)
declare -A CPU_FLAGS=([m4f]="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
                      [m0plus]="-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
declare -A BOARD=([m4f]=mps2-an386 [m0plus]=mps2-an385)

# Everything the firmware does not call is kept too, so that sizes and the panic check
# cover the whole API.
KEEP=()
for f in "${API[@]}"; do KEEP+=("-Wl,--undefined=$f"); done

echo "== cross builds (opt-level s, LTO): $(/usr/bin/rustc --version); $(arm-none-eabi-gcc --version | head -1); $(qemu-system-arm --version | head -1)"
for board in m4f m0plus; do
    # Size before speed, as firmware is usually built; one codegen unit and LTO across core.
    env PATH="/usr/bin:$PATH" RUSTC_BOOTSTRAP=1 \
        CARGO_PROFILE_RELEASE_OPT_LEVEL=s CARGO_PROFILE_RELEASE_LTO=fat \
        CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1 \
        /usr/bin/cargo build --quiet --release -p pneumatic-pfc-embedded -Zbuild-std=core \
        --target "${RUST_TARGET[$board]}" --target-dir "$OUT"
    lib=$OUT/${RUST_TARGET[$board]}/release/libpneumatic_pfc_embedded.a
    # shellcheck disable=SC2206
    cpu=(${CPU_FLAGS[$board]})
    printf '#include "pneumatic_pfc_embedded.h"\n' > "$FW/header_only.c"
    arm-none-eabi-gcc "${CFLAGS[@]}" "${cpu[@]}" -Iembedded/include -c "$FW/header_only.c" \
        -o "$FW/header_only_$board.o"
    arm-none-eabi-gcc "${CFLAGS[@]}" "${cpu[@]}" -ffunction-sections -fdata-sections \
        -Iembedded/include "$SRC/firmware.c" "$SRC/control.c" "$SRC/actuator.c" "$lib" \
        -nostartfiles --specs=nano.specs -T "$SRC/mps2.ld" -Wl,--gc-sections "${KEEP[@]}" \
        -Wl,--no-warn-rwx-segments -Wl,-z,noexecstack -Wl,-Map="$FW/$board.map" \
        -o "$FW/$board.elf"
done

echo "== host: the same control loop over the host build of the library, and pfc_core"
"$CARGO" build --quiet --release -p pneumatic-pfc-embedded
gcc "${CFLAGS[@]}" -Iembedded/include "$SRC/host_main.c" "$SRC/control.c" "$SRC/actuator.c" \
    target/release/libpneumatic_pfc_embedded.a -lpthread -ldl -lm -o "$FW/host_closed_loop"
"$FW/host_closed_loop" > "$FW/host_c.txt"
"$CARGO" run --quiet --release -p pneumatic-pfc-embedded --example u_checksum > "$FW/host_rust.txt"

failed=0
passed=0
for board in m4f m0plus; do
    echo "== $board on QEMU ${BOARD[$board]}"
    # -icount shift=0: every instruction advances the virtual clock by 1 ns, so SysTick
    # counts instructions (the firmware calibrates it); sleep=off skips the idle time.
    timeout 300 qemu-system-arm -M "${BOARD[$board]}" -display none -monitor none -serial none \
        -chardev file,id=console,path="$FW/$board.txt" \
        -semihosting-config enable=on,target=native,chardev=console \
        -icount shift=0,sleep=off -kernel "$FW/$board.elf" || {
        cat "$FW/$board.txt"; echo "FAILED: the firmware exited with an error"; exit 1; }
    cat "$FW/$board.txt"
    arm-none-eabi-size "$FW/$board.elf"
    python3 "$SRC/lib_size.py" "$FW/$board.map"
    echo "panic paths:"
    python3 "$SRC/panic_paths.py" "$FW/$board.elf" --must-not-panic "${NO_PANIC[@]}" \
        > "$FW/$board.panic.txt" && proved=1 || proved=0
    cat "$FW/$board.panic.txt"
    # The check must see panics where there are some (the design code of init has bounds
    # checks), or it proves nothing.
    if [ "$proved" = 1 ] && grep -q 'pfc_controller_init: can panic' "$FW/$board.panic.txt"; then
        passed=$((passed + 1))
    else
        echo "FAILED: a panic is reachable from the update path on $board"; failed=$((failed + 1))
    fi
    for reference in host_c host_rust; do
        if diff <(grep 'u checksum' "$FW/$board.txt") <(grep 'u checksum' "$FW/$reference.txt"); then
            passed=$((passed + 1))
        else
            echo "FAILED: the u checksums of $board and $reference differ"; failed=$((failed + 1))
        fi
    done
done
echo "== host references"
cat "$FW/host_c.txt"
echo "(the same from pfc_core with std:)"
cat "$FW/host_rust.txt"
echo "embedded: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
