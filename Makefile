# pendpaper: `make book` builds the HTML book, `make test` runs every test.
# Both set up (idempotently) a virtual environment in .venv from requirements.txt.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.pendpaper-installed
export PATH := $(CURDIR)/$(BIN):$(PATH)
export MPLBACKEND := Agg
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: setup book test lint figures benchmark clean

setup: $(STAMP)

$(STAMP): requirements.txt pyproject.toml tools/setup-system.sh
	bash tools/setup-system.sh
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	test -x $(BIN)/uv || $(BIN)/python -m pip install --quiet --disable-pip-version-check "$$(grep '^uv==' requirements.txt)"
	$(BIN)/uv pip install --quiet --python $(BIN)/python -r requirements.txt
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps --no-build-isolation -e .
	touch $(STAMP)

book: setup
	$(BIN)/jupyter-book build --all -W -n --keep-going .

# Test files run in TEST_JOBS parallel workers, each file (notebook) whole on one worker; the browser test
# builds the book strictly from the committed outputs (nbval re-executes the notebooks in the same run).
TEST_JOBS ?= 2
test: setup
	$(BIN)/python -m pytest -n $(TEST_JOBS) --dist loadfile

lint: setup
	$(BIN)/ruff check src tests benchmarks tools book

figures: setup
	$(BIN)/python -m pendpaper figures --out figures-out

benchmark: setup
	$(BIN)/python benchmarks/bench_solvers.py

clean:
	rm -rf _build figures-out .pytest_cache test-artifacts
