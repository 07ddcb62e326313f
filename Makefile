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
# Bytecode is written once and reused: at set-up for the modules the project's processes import
# (tools/warm_bytecode.py; compiling every module of every package, uv's --compile-bytecode, takes 20 s of CPU
# for modules never imported), the rest at their first import.  A machine that sets PYTHONDONTWRITEBYTECODE would
# otherwise compile every module again in every process (each test worker, notebook kernel and command the tests
# start), much of the test run's time.
unexport PYTHONDONTWRITEBYTECODE

.PHONY: setup book draft test test-portable check fuzz lint notebooks lab figures benchmark dist clean

setup: $(STAMP)

# The project's environment, and its kernelspec "pendpaper" (the same interpreter nbval uses) for `make notebooks`.
$(STAMP): requirements.txt pyproject.toml Makefile
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	test -x $(BIN)/uv || $(BIN)/python -m pip install --quiet --disable-pip-version-check "$$(grep '^uv==' requirements.txt)"
	$(BIN)/uv pip install --quiet --python $(BIN)/python -r requirements.txt
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps --no-build-isolation -e .
	MPLBACKEND=Agg $(BIN)/python tools/warm_bytecode.py
	$(BIN)/python -m ipykernel install --sys-prefix --name pendpaper --display-name "Python (pendpaper)" >/dev/null
	touch $(STAMP)

# One execution cache (Jupyter Book's, jupyter-cache: _build/.jupyter_cache) for `make book` and `make test`.
# `make book` executes, two at a time, every notebook whose code has no result there (all on a fresh clone, none
# after `make test`, which stores its own executions there), then re-measures the performance chapter alone with
# its timing bounds checked (PENDPAPER_CHECK_TIMINGS=1: the timings a reader sees are this build's own), then builds
# strictly from the cache.  A notebook that fails in the cache run is executed again by the build, which reports it.
CACHE := _build/.jupyter_cache
PERFORMANCE := book/performance.ipynb
JCACHE := $(BIN)/jcache
book: setup
	yes y | $(JCACHE) notebook -p $(CACHE) add $(filter-out $(PERFORMANCE),$(wildcard book/*.ipynb)) >/dev/null
	$(JCACHE) project -p $(CACHE) execute --executor local-parallel --timeout 600
	yes y | $(JCACHE) notebook -p $(CACHE) add $(PERFORMANCE) >/dev/null
	PENDPAPER_CHECK_TIMINGS=1 $(JCACHE) notebook -p $(CACHE) execute --force --timeout 600 $(PERFORMANCE)
	$(BIN)/jupyter-book build --all -W -n --keep-going .

# The writing loop: after a `make book`, rebuild only the pages whose source changed, re-executing only notebooks
# whose code changed (the execution cache); a prose edit shows in well under a minute.
draft: setup
	$(BIN)/jupyter-book build -W -n --keep-going .

# Every test, in two runs of pytest (tests/README.md says what each checks):
#  1. unit and property tests, and nbval over book/*.ipynb: each notebook executed once, every cell compared with the
#     committed one (tests/fresh_notebooks.py), the executions stored in the execution cache;
#  2. the browser tests: the book built strictly from those executions (`make book`'s build, which then executes
#     nothing) and opened page by page in Chromium, on a phone and widened to a desktop; test by test on
#     BROWSER_JOBS workers, the JupyterLab tests together on one (xdist_group "lab"), which start first: they need
#     no book, and run while another worker builds it.
# Files run on TEST_JOBS workers, each file (notebook) whole on one; property tests use hypothesis's derandomized
# profile "ci" (tests/profiles.py).  The last line totals both runs.
TEST_JOBS ?= 4
BROWSER_JOBS ?= 3
# The tests run with single-threaded BLAS: they keep four processes busy on the 2 cores, where OpenBLAS's threads
# would wait for each other spinning (a long chain's dense eigenproblem took twice the CPU, and up to ten times as
# long, with its default two threads).  The performance chapter's timings are make book's, which keeps the default.
SERIAL_BLAS := OPENBLAS_NUM_THREADS=1
RESULTS := _build/test-results
# The notebook runs' plugins (tools/nbval.txt): nbval, its kernels over Unix sockets (tests/nbval_ipc.py: no TCP port
# race between workers), and the harness that checks and keeps each execution (tests/fresh_notebooks.py).
NBVAL := $(shell cat tools/nbval.txt)
# The files that hold the browser tests (tools/browser_tests.txt; tests/test_architecture.py holds that no other does):
# the second run collects only these.
BROWSER_TESTS := $(shell cat tools/browser_tests.txt)
test: setup
	bash tools/setup-system.sh
	rm -rf $(RESULTS)
	$(SERIAL_BLAS) $(BIN)/python -m pytest -n $(TEST_JOBS) --dist loadfile --no-loadscope-reorder -m "not browser" $(NBVAL) --junitxml=$(RESULTS)/1-tests.xml
	$(SERIAL_BLAS) $(BIN)/python -m pytest -n $(BROWSER_JOBS) --dist loadgroup --no-loadscope-reorder -m browser $(BROWSER_TESTS) --junitxml=$(RESULTS)/2-browser.xml
	$(BIN)/python tools/test_summary.py $(RESULTS)

# Every test as on another CPU: numpy without its AVX-512 kernels, OpenBLAS with another kernel
# (tools/cpu_features.py), so that the last bits of every result move as they do between machines.
test-portable: setup
	$(BIN)/python tools/cpu_features.py describe
	NPY_DISABLE_CPU_FEATURES="$$($(BIN)/python tools/cpu_features.py numpy)" \
		OPENBLAS_CORETYPE="$$($(BIN)/python tools/cpu_features.py openblas)" $(MAKE) test

# The fast tier, for the edit-test loop: lint (tests/test_lint.py), unit and property tests; no notebook, no browser,
# nothing marked slow.
check: setup
	$(SERIAL_BLAS) $(BIN)/python -m pytest -n 2 --dist load -m "not browser and not slow" tests -q

# Long randomized property runs: fresh examples, twenty times as many (hypothesis profile "fuzz").
fuzz: setup
	HYPOTHESIS_PROFILE=fuzz $(SERIAL_BLAS) $(BIN)/python -m pytest tests -m "not browser" -n $(TEST_JOBS) --dist loadfile $(NBVAL)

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
	env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS=1 PENDPAPER_CHECK_TIMINGS=1 $(BIN)/python benchmarks/bench_solvers.py

# The sdist and the wheel into dist/, built with the pinned setuptools of .venv (no isolated build environment, so
# offline), then checked by twine (the metadata and that the README renders on PyPI).
dist: setup
	rm -rf dist
	$(BIN)/python -m build --no-isolation --outdir dist .
	$(BIN)/twine check --strict dist/*

clean:
	rm -rf _build figures-out .pytest_cache test-artifacts dist build
