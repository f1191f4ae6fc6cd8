# `make demo` and `make test` work on a fresh machine with Rust and Python 3:
# each creates .venv, installs what it needs and builds rotkit into it.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.deps-installed
export VIRTUAL_ENV := $(abspath $(VENV))
export PATH := $(abspath $(VENV))/bin:$(PATH)

.PHONY: demo test lint build bench accuracy clean test-aarch64

$(STAMP): requirements-dev.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q -U pip
	$(PY) -m pip install -q -r requirements-dev.txt
	touch $@

build: $(STAMP)
	$(VENV)/bin/maturin develop --release -q

demo: build
	$(VENV)/bin/rotkit tour

# The lint gates, then every test on the CPU's SIMD backend and again on the portable
# one (ROTKIT_SIMD=portable): the two must give the same bits (tests/backends.rs,
# tests/test_backends.py compare them in one process too).
test: build lint
	cargo test --workspace
	cargo test -p rotkit --all-features --test api
	ROTKIT_SIMD=portable cargo test -p rotkit --test batch_kernels --test backends --test fuzz_like
	$(PY) -m pytest
	ROTKIT_SIMD=portable $(PY) -m pytest -q -p no:cacheprovider

lint: build
	$(VENV)/bin/ruff check python tests
	$(VENV)/bin/mypy
	$(PY) -m mypy.stubtest rotkit --allowlist stubtest-allowlist.txt --mypy-config-file pyproject.toml
	cargo fmt --all -- --check
	cargo fmt --manifest-path fuzz/Cargo.toml -- --check
	cargo clippy --workspace --all-targets -- -D warnings -W clippy::undocumented_unsafe_blocks
	cargo clippy -p rotkit --all-targets --all-features -- -D warnings
	cargo clippy -p rotkit --no-default-features -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc -p rotkit --all-features --no-deps

# The batch kernels on aarch64 (NEON and portable) under qemu: needs the rustup target
# and Debian's gcc-aarch64-linux-gnu and qemu-user-static (not part of make test).
test-aarch64:
	rustup target add aarch64-unknown-linux-gnu
	CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc \
	CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64-static -L /usr/aarch64-linux-gnu" \
	cargo test -p rotkit --target aarch64-unknown-linux-gnu --test backends --test batch_kernels --test fuzz_like --test api

bench: build
	$(PY) -m pip install -q -r benchmarks/requirements.txt
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE $(PY) benchmarks/run.py

accuracy: build
	$(PY) benchmarks/accuracy.py

clean:
	rm -rf $(VENV) target
