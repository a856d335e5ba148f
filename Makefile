# Every target that runs the project's tools depends on `venv`, which makes
# .venv on first use and reinstalls into it whenever pyproject.toml changes.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV).stamp

.PHONY: venv check-examples test test-quick explore lint verify-proofs bench soak

venv: $(STAMP)

$(VENV)/pyvenv.cfg:
	$(PYTHON) -m venv $(VENV)

$(STAMP): pyproject.toml $(VENV)/pyvenv.cfg
	$(BIN)/python -m pip install --disable-pip-version-check -e '.[dev]'
	touch $@

check-examples: venv
	$(BIN)/frob-check check examples/ --expected --jobs 2

test: venv
	$(BIN)/python -m pytest -q

test-quick: venv
	$(BIN)/python -m pytest -q -m "not slow"

# fresh random inputs for the property-based tests (the default run is derandomised)
explore: venv
	HYPOTHESIS_PROFILE=explore $(BIN)/python -m pytest -q -m "not slow" tests/

lint: venv
	$(BIN)/ruff check .
	$(BIN)/mypy frob_spec checker runtime

verify-proofs: venv
	$(BIN)/frob-check verify-proofs proofs/

# the differential soak: 20,000 drawn specs on 2 local workers, resumable (out/soak/state.json)
soak: venv
	$(BIN)/python bench/soak_differential.py --specs 20000 --jobs 2 --out out/soak

bench: venv
	@$(BIN)/python -c "import py_trees" 2>/dev/null || $(BIN)/python -m pip install --disable-pip-version-check -q -e '.[bench]'
	@set -e; found=0; \
	for f in bench/bench_*.py; do \
		[ -e "$$f" ] || continue; \
		found=1; echo "== $$f"; $(BIN)/python "$$f"; \
	done; \
	[ $$found = 1 ] || echo "no benchmarks in bench/"
