# pendpaper: `make book` builds the HTML book, `make test` runs every test.
# Both set up (idempotently) a virtual environment in .venv from requirements.txt; only `make test` needs
# Chromium (the browser test), which tools/setup-system.sh installs from Debian when run as root.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.pendpaper-installed
export PATH := $(CURDIR)/$(BIN):$(PATH)
export MPLBACKEND := Agg
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: setup book draft test fuzz lint notebooks lab figures benchmark dist clean

setup: $(STAMP)

# The project's environment, and its kernelspec "pendpaper" (the same interpreter nbval uses) for `make notebooks`.
$(STAMP): requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	test -x $(BIN)/uv || $(BIN)/python -m pip install --quiet --disable-pip-version-check "$$(grep '^uv==' requirements.txt)"
	$(BIN)/uv pip install --quiet --python $(BIN)/python -r requirements.txt
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps --no-build-isolation -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name pendpaper --display-name "Python (pendpaper)" >/dev/null
	touch $(STAMP)

# The notebooks are first executed two at a time into Jupyter Book's execution cache (jupyter-cache, MyST-NB's own),
# which the strict build then reads; a notebook that fails there is executed again by the build, which reports it.
# The performance chapter is left to the build: its timings run alone (mystnb.execution_mode: force).
CACHE := _build/.jupyter_cache
PARALLEL_NOTEBOOKS := $(filter-out book/performance.ipynb,$(wildcard book/*.ipynb))
book: setup
	yes y | $(BIN)/jcache notebook -p $(CACHE) add $(PARALLEL_NOTEBOOKS) >/dev/null
	$(BIN)/jcache project -p $(CACHE) execute --executor local-parallel --timeout 300
	$(BIN)/jupyter-book build --all -W -n --keep-going .

# The writing loop: after a `make book`, rebuild only the pages whose source changed, re-executing only notebooks
# whose code changed (the execution cache); a prose edit shows in well under a minute.
draft: setup
	$(BIN)/jupyter-book build -W -n --keep-going .

# Test files run in TEST_JOBS parallel workers, each file (notebook) whole on one worker; the browser test
# builds the book strictly from the committed outputs (nbval re-executes the notebooks in the same run).
# Property tests use hypothesis's derandomized "ci" profile (tests/profiles.py): the same examples every run.
TEST_JOBS ?= 3
test: setup
	bash tools/setup-system.sh
	$(BIN)/python -m pytest -n $(TEST_JOBS) --dist loadfile

# Long randomized property runs: fresh examples, twenty times as many (hypothesis profile "fuzz").
fuzz: setup
	HYPOTHESIS_PROFILE=fuzz $(BIN)/python -m pytest tests -m "not browser" -n $(TEST_JOBS) --dist loadfile

lint: setup
	$(BIN)/ruff check src tests benchmarks tools book

# Re-execute notebooks in place, in the canonical stored form (tools/canonical.py): on unchanged code this
# changes no byte.  `make notebooks NOTEBOOKS=book/veering.ipynb` for some.
NOTEBOOKS ?= $(wildcard book/*.ipynb)
notebooks: setup
	$(BIN)/jupyter nbconvert --config tools/nbconvert_config.py --to notebook --execute --inplace $(NOTEBOOKS)

# JupyterLab on this machine only (127.0.0.1), at the repository root with the file browser in book/; the kernels are
# the project's interpreter ("Python 3 (ipykernel)", which the notebooks name, and "Python (pendpaper)").  It prints
# the URL with its token; it opens a browser only where there is a display.  LAB_PORT taken: the next free port.
# MPLBACKEND is unset so that pyplot figures show inline (the book's own figures show either way).
LAB_PORT ?= 8888
lab: setup
	env -u MPLBACKEND $(BIN)/jupyter lab --ServerApp.ip=127.0.0.1 --ServerApp.port=$(LAB_PORT) \
		--ServerApp.root_dir="$(CURDIR)" --LabApp.default_url=/lab/tree/book \
		$$([ -n "$${DISPLAY}$${WAYLAND_DISPLAY}" ] || echo --no-browser) $$([ "$$(id -u)" = 0 ] && echo --allow-root)

figures: setup
	$(BIN)/python -m pendpaper figures --out figures-out

benchmark: setup
	$(BIN)/python benchmarks/bench_solvers.py

# The sdist and the wheel into dist/, built with the pinned setuptools of .venv (no isolated build environment, so
# offline), then checked by twine (the metadata and that the README renders on PyPI).
dist: setup
	rm -rf dist
	$(BIN)/python -m build --no-isolation --outdir dist .
	$(BIN)/twine check --strict dist/*

clean:
	rm -rf _build figures-out .pytest_cache test-artifacts
