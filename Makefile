# Marine-craft pH toolchain. The two commands of README.md, `make generate` and
# `make test`, create .venv from requirements.lock when it is missing.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
VESSEL ?=

.PHONY: generate identities check simulate test deep-test lint bench bench-quick firmware-test pil-test fuzz clean-venv

$(VENV)/.installed: requirements.lock pyproject.toml
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-input --no-deps -r requirements.lock
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-input --no-deps --no-build-isolation -e .
	touch $@

# Every vessel in vessels/, or one with VESSEL=path/to/file.yaml
generate: $(VENV)/.installed
	$(VENV)/bin/marine-ph generate $(VESSEL) --out generated --docs docs

identities: $(VENV)/.installed
	$(VENV)/bin/marine-ph identities $(VESSEL) --docs docs

simulate: $(VENV)/.installed
	$(VENV)/bin/marine-ph simulate $(VESSEL) --docs docs

check: $(VENV)/.installed
	$(VENV)/bin/marine-ph check $(VESSEL)

lint: $(VENV)/.installed
	$(PY) -m ruff check derivations codegen tests bench firmware fuzz

# Two pytest workers (pytest-xdist), one test file at a time on each: the machine's two cores.
PYTEST_WORKERS ?= 2
test: $(VENV)/.installed lint
	$(PY) -m pytest -m "not deep" -n $(PYTEST_WORKERS) --dist loadfile

# The property-based tests of tests/test_random_craft.py (random craft, derived, checked, code-generated) with the
# hypothesis profile "deep": many random examples instead of make test's few derandomized ones (~15-20 min);
# a failure is shrunk and kept in .hypothesis/ so that the next run replays it first. Then the tests marked deep
# (long closed-loop campaigns, e.g. integral action on every shipped craft), which make test deselects.
deep-test: $(VENV)/.installed
	HYPOTHESIS_PROFILE=deep $(PY) -m pytest tests/test_random_craft.py --hypothesis-show-statistics
	$(PY) -m pytest -m deep

# The generated C test program of every vessel on a Cortex-M4F (QEMU mps2-an386); docs/firmware.md.
# (make test runs it too, through tests/test_firmware.py.)
firmware-test: $(VENV)/.installed
	$(PY) -m firmware

# The control step (reference filter, tau_body, tau_inertial) in float on a Cortex-M4F under QEMU, closed on the
# double plant f_body integrated in the firmware, against the same loop in double on the host; docs/firmware.md.
# (make test runs it too, through tests/test_pil.py.)
pil-test: $(VENV)/.installed
	$(PY) -m firmware.pil

# libFuzzer (clang, ASan + UBSan) on tau_body, tau_inertial, the laws with integral action, f_body and reference_step of every generated craft, double and
# float, FUZZ_SECONDS (default 60) s per target, FUZZ_JOBS targets at once; corpus and crashes in build/fuzz/.
# (make test runs a short smoke run, through tests/test_hardening.py.) docs/firmware.md.
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= 1
fuzz: $(VENV)/.installed
	$(PY) fuzz/run.py --seconds $(FUZZ_SECONDS) --jobs $(FUZZ_JOBS)

# Benchmarks against CasADi, SymForce and sympy.lambdify: writes docs/benchmarks.md and docs/figures/bench.png.
# SymForce lives in its own venv, from bench/requirements-symforce.lock, created here on demand.
SF_VENV := .venv-symforce
$(SF_VENV)/.installed: bench/requirements-symforce.lock
	rm -rf $(SF_VENV)
	$(PYTHON) -m venv $(SF_VENV)
	$(SF_VENV)/bin/pip install --quiet --disable-pip-version-check --no-input --no-deps -r bench/requirements-symforce.lock
	touch $@

bench: $(VENV)/.installed $(SF_VENV)/.installed
	$(PY) bench/run.py $(VESSEL)

# Every part with tiny counts on open_frame_uuv, into a temp folder (or BENCH_OUT): tests/test_bench.py runs it.
bench-quick: $(VENV)/.installed $(SF_VENV)/.installed
	$(PY) bench/run.py --quick $(if $(BENCH_OUT),--out $(BENCH_OUT))

clean-venv:
	rm -rf $(VENV)
