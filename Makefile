# `make demo` and `make test` work on a fresh machine with Rust and Python 3:
# each creates .venv, installs what it needs and builds rotkit into it.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.deps-installed
export VIRTUAL_ENV := $(abspath $(VENV))
export PATH := $(abspath $(VENV))/bin:$(PATH)

.PHONY: demo test build bench accuracy clean

$(STAMP): requirements-dev.txt
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q -U pip
	$(PY) -m pip install -q -r requirements-dev.txt
	touch $@

build: $(STAMP)
	$(VENV)/bin/maturin develop --release -q

demo: build
	$(VENV)/bin/rotkit tour

test: build
	cargo test --workspace
	$(PY) -m pytest

bench: build
	$(PY) -m pip install -q -r benchmarks/requirements.txt
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE $(PY) benchmarks/run.py

accuracy: build
	$(PY) benchmarks/accuracy.py

clean:
	rm -rf $(VENV) target
