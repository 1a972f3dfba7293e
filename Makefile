# PneumaticPFC — build, test and demo. `make test` installs what it needs itself:
# libclang (for bindgen) when missing, and a local Python venv with pinned packages.

PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
FMU    := target/fmu/PneumaticPFC.fmu
PLANT_FMU := target/fmu/PneumaticIPA.fmu
FMU3   := target/fmu/fmi3/PneumaticPFC.fmu
PLANT_FMU3 := target/fmu/fmi3/PneumaticIPA.fmu
CARGO  ?= cargo
# rustup's toolchain (with clippy and rustfmt) builds and tests the project. Debian's
# rustc-web, which `make setup` installs for the cross builds of `make dist` as /usr/bin/cargo
# and /usr/bin/rustc, must not shadow it when ~/.cargo/bin comes late on PATH (or not at all).
ifneq ($(wildcard $(HOME)/.cargo/bin/cargo),)
export PATH := $(HOME)/.cargo/bin:$(PATH)
endif

.PHONY: all fmu test demo bench lint setup venv clean rust-test python-test install

all: fmu

setup:
	@bash tools/ensure-system-packages.sh

$(VENV)/.installed: python/requirements.txt | setup
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install --quiet --disable-pip-version-check -r python/requirements.txt
	touch $@

venv: $(VENV)/.installed

# One release build for everything a user runs: both FMU libraries and `pfc`.
fmu: setup
	$(CARGO) build --release --lib -p pneumatic-pfc -p pneumatic-ipa
	$(CARGO) build --release -p pfc-cli --bin pfc
	$(PYTHON) tools/package_fmu.py
	$(PYTHON) tools/package_fmu.py --library target/release/libpneumatic_ipa.so \
	    --model-description plant/modelDescription.xml --documentation plant/documentation \
	    --out $(PLANT_FMU)
	$(PYTHON) tools/package_fmu.py --model-description fmi3/modelDescription.xml --out $(FMU3)
	$(PYTHON) tools/package_fmu.py --library target/release/libpneumatic_ipa.so \
	    --model-description plant/fmi3/modelDescription.xml --documentation plant/documentation \
	    --out $(PLANT_FMU3)

# fmi3/modelDescription.xml and plant/fmi3/modelDescription.xml are generated from the FMI 2
# modelDescription.xml by the build (fmi3_slave::codegen), which refuses a stale copy;
# `make fmi3-xml` rewrites them.
.PHONY: fmi3-xml
fmi3-xml:
	PFC_WRITE_FMI3=1 $(CARGO) build --lib -p pneumatic-pfc -p pneumatic-ipa

lint: setup
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --workspace --no-deps --quiet

rust-test: fmu
	$(CARGO) build -p pneumatic-pfc-core --no-default-features
	PFC_FMU=$(CURDIR)/$(FMU) IPA_FMU=$(CURDIR)/$(PLANT_FMU) PFC_FMU3=$(CURDIR)/$(FMU3) \
	    IPA_FMU3=$(CURDIR)/$(PLANT_FMU3) $(CARGO) test --workspace

# The docs test runs the README's `pfc` sessions with the installed layout's pfc on PATH.
python-test: fmu venv
	$(MAKE) --no-print-directory install PREFIX=$(CURDIR)/target/install
	PFC_INSTALLED=$(CURDIR)/target/install $(VPY) -m pytest -q python/tests

# `pfc` in $(PREFIX)/bin and both FMUs in $(PREFIX)/share/pneumatic-pfc (their FMI 3 versions
# in .../fmi3), where an installed `pfc fmu` finds its base FMU (cli/src/base_fmu.rs).
PREFIX ?= $(HOME)/.local
install: fmu
	install -d $(PREFIX)/bin $(PREFIX)/share/pneumatic-pfc
	install -m 755 target/release/pfc $(PREFIX)/bin/pfc
	install -m 644 $(FMU) $(PLANT_FMU) $(PREFIX)/share/pneumatic-pfc/
	install -d $(PREFIX)/share/pneumatic-pfc/fmi3
	install -m 644 $(FMU3) $(PLANT_FMU3) $(PREFIX)/share/pneumatic-pfc/fmi3/

test: lint rust-test python-test c-test reliability fuzz-build embedded dist-test

demo: fmu venv
	$(VPY) examples/demo.py

# Every speed figure in one table, also written to target/bench/bench.md: bench/report.py
# runs the criterion benches, the C floor and C master (bench/c), the fmpy loop, the tuning
# throughput and the allocation count, and names the command of each row.
bench: fmu venv
	$(CARGO) run --release --quiet -p pfc-cli --bin pfc -- bench-tune --seconds 3
	CARGO="$(CARGO)" $(VPY) bench/report.py

clean:
	$(CARGO) clean
	rm -rf $(VENV)

# C API: include/pneumatic_pfc.h and embedded/include/pneumatic_pfc_embedded.h are generated
# by cbindgen in build.rs; `make header` rewrites the checked-in copies. `make c-test` builds
# the C example and tests against the static and the shared library and runs them, also under
# valgrind and ASan/UBSan (see tests/c/run.sh); tests/c/fmu3_master.sh runs the FMI 3 C master
# on make fmu's FMI 3 FMUs the same way.
.PHONY: header c-test

header: setup
	PFC_WRITE_HEADER=1 $(CARGO) build --lib -p pneumatic-pfc

c-test: setup fmu
	CARGO="$(CARGO)" PYTHON="$(PYTHON)" bash tests/c/run.sh
	CARGO="$(CARGO)" PYTHON="$(PYTHON)" bash tests/c/fmu3_master.sh
	CARGO="$(CARGO)" PYTHON="$(PYTHON)" bash tests/c/instructions.sh --check

# Reliability (RELIABILITY.md): the state-machine model test, hostile bytes, threads and the
# long run in release; the panic boundary with the test-only feature fault-injection, built
# in a target directory of its own so that it never reaches the packaged FMU; the C master
# tests/c/fmu_master.c under valgrind and ASan/UBSan. `make fuzz` runs each cargo-fuzz
# target for FUZZ_SECONDS (not part of `make test`; installs cargo-fuzz when missing).
.PHONY: reliability fuzz fuzz-build
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := deserialize deserialize_resealed parameters plant_deserialize

reliability: setup
	$(CARGO) test --release -p pneumatic-pfc --test reliability_state_machine \
	    --test reliability_hostile --test reliability_threads --test reliability_long_run \
	    --test reliability_fmi3_state_machine -- --nocapture
	CARGO_TARGET_DIR="$(CURDIR)/target/fault-injection" $(CARGO) test -p pneumatic-pfc \
	    --features fault-injection --test reliability_panic --test reliability_panic_fmi3
	CARGO="$(CARGO)" PYTHON="$(PYTHON)" bash tests/c/reliability.sh

# The fuzz targets compiled (not run) with plain cargo, so that `make test` catches them
# rotting without cargo-fuzz or a nightly compiler; their own workspace, target/fuzz.
fuzz-build: setup
	$(CARGO) build --manifest-path fuzz/Cargo.toml --target-dir target/fuzz --bins

fuzz: setup
	@command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked
	cd fuzz && for t in $(FUZZ_TARGETS); do \
	    RUSTC_BOOTSTRAP=1 $(CARGO) fuzz run $$t -- -max_total_time=$(FUZZ_SECONDS) \
	        -print_final_stats=1 || exit 1; \
	done

# On a microcontroller (README): the no_std C library embedded/ for thumbv7em-none-eabihf
# and thumbv6m-none-eabi, the firmware example examples/embedded/ on emulated Cortex-M
# boards (QEMU), its u checksums compared bit for bit with the host's, the panic-path check,
# and the flash/RAM sizes and instructions per update (examples/embedded/run.sh).
# `make embedded-header` (the same as `make header`) rewrites the checked-in headers.
.PHONY: embedded embedded-header

embedded: setup
	CARGO="$(CARGO)" bash examples/embedded/run.sh

embedded-header: header

# Release FMUs for every desktop: `make dist` writes target/dist/PneumaticPFC.fmu and
# target/dist/PneumaticIPA.fmu with binaries/linux64 (glibc >= 2.17) and binaries/win64
# (Windows 10+), and their FMI 3 twins in target/dist/fmi3/ with binaries/x86_64-linux,
# x86_64-windows and aarch64-linux, cross-built by tools/build-dist.sh in target
# directories of their own (target/dist-build/), so `make fmu` stays the fast host-only
# build. `make dist-test` tests what the archives hold (tests/dist/run.sh): contents and
# exports, the C masters of both FMI versions on every platform (Windows under Wine,
# aarch64 under qemu-aarch64) bit-identical to the host build's, the linux64 FMUs through
# the whole fmpy suite, and the panic boundary with zig's unwinder.
.PHONY: dist dist-test

dist: setup
	PYTHON="$(PYTHON)" bash tools/build-dist.sh

dist-test: fmu dist venv
	CARGO="$(CARGO)" PYTHON="$(PYTHON)" VPY="$(VPY)" bash tests/dist/run.sh
