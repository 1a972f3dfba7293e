# PneumaticPFC — build, test and demo. `make test` installs what it needs itself:
# libclang (for bindgen) when missing, and a local Python venv with pinned packages.

PYTHON ?= python3
VENV   := .venv
VPY    := $(VENV)/bin/python
FMU    := target/fmu/PneumaticPFC.fmu
CARGO  ?= cargo

.PHONY: all fmu test demo bench lint setup venv clean rust-test python-test

all: fmu

setup:
	@bash tools/ensure-libclang.sh

$(VENV)/.installed: python/requirements.txt
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install --quiet --disable-pip-version-check -r python/requirements.txt
	touch $@

venv: $(VENV)/.installed

fmu: setup
	$(CARGO) build --release --lib -p pneumatic-pfc
	$(PYTHON) tools/package_fmu.py

lint: setup
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --workspace --no-deps --quiet

rust-test: fmu
	$(CARGO) build -p pneumatic-pfc-core --no-default-features
	PFC_FMU=$(CURDIR)/$(FMU) $(CARGO) test --workspace

python-test: fmu venv
	$(VPY) -m pytest -q python/tests

test: lint rust-test python-test

demo: fmu venv
	$(VPY) examples/closed_loop.py

bench: setup
	$(CARGO) bench -p pneumatic-pfc-core --bench update -- --warm-up-time 1 --measurement-time 3
	$(CARGO) bench -p pneumatic-pfc --bench fmi_cycle -- --warm-up-time 1 --measurement-time 3

clean:
	$(CARGO) clean
	rm -rf $(VENV)
