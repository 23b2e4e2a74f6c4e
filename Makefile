# Marine-craft pH toolchain. The two commands of README.md, `make generate` and
# `make test`, create .venv from requirements.lock when it is missing.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
VESSEL ?=

.PHONY: generate identities check simulate test lint bench firmware-test clean-venv

$(VENV)/.installed: requirements.lock
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-input --no-deps -r requirements.lock
	touch $@

# Every vessel in vessels/, or one with VESSEL=path/to/file.yaml
generate: $(VENV)/.installed
	$(PY) -m codegen generate $(VESSEL)

identities: $(VENV)/.installed
	$(PY) -m codegen identities $(VESSEL)

simulate: $(VENV)/.installed
	$(PY) -m codegen simulate $(VESSEL)

check: $(VENV)/.installed
	$(PY) -m codegen check $(VESSEL)

lint: $(VENV)/.installed
	$(PY) -m ruff check derivations codegen tests bench firmware

test: $(VENV)/.installed lint
	$(PY) -m pytest

bench: $(VENV)/.installed
	$(PY) bench/derive.py

# The generated C test program of every vessel on a Cortex-M4F (QEMU mps2-an386); docs/firmware.md.
# (make test runs it too, through tests/test_firmware.py.)
firmware-test: $(VENV)/.installed
	$(PY) -m firmware

clean-venv:
	rm -rf $(VENV)
