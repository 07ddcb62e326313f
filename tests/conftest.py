"""Test configuration: the hypothesis profiles, the browser tests' fixtures, no timing checks, the order of the files.

``make test``'s first run takes the files on four workers (on two cores: while a notebook's kernel computes, its
worker waits; and beside another busy process, more workers get more of the cores), each file whole on one (``--dist
loadfile``), a file to whichever worker is free; the browser tests run test by test on three (``--dist loadgroup``),
the JupyterLab ones together. The longest files are handed out first (longest processing time first), so that no
long file starts last and runs on alone: the order below, which xdist keeps (``--no-loadscope-reorder``; by default
it would hand out the files with most tests first).

The timing bounds of the book (``pendpaper._prose.glue(..., timing=...)``) are checked only where
``PENDPAPER_CHECK_TIMINGS=1`` (``make book``, ``make benchmark``); it is removed here, before any notebook kernel
starts (kernels inherit the environment), so that no clock can fail a test.
"""

import os
from pathlib import Path

import profiles  # noqa: F401  (registers and loads the profile)
import pytest
from book_site import book, browser, chromium, desktop_chromium, phone, playwright_driver, server  # noqa: F401

from pendpaper._prose import TIMINGS

os.environ.pop(TIMINGS, None)

LONGEST_FIRST = ("test_lab_roundtrip.py", "test_book_browser.py",  # the browser run's
                 "test_figures_phone.py", "test_modal_structured.py", "test_backbones.py", "test_design.py",
                 "nonlinear.ipynb", "test_parametric.py", "test_wheel.py", "test_cli.py", "test_dqds.py",
                 "test_examples.py", "test_symbolic.py", "parametric.ipynb", "performance.ipynb", "test_simulate.py",
                 "test_tilt_response.py", "06-1-translating-pivot.ipynb", "test_response_accuracy.py",
                 "test_claims.py", "test_prose.py")
"""The longest test files, longest first (``--durations`` on the 2-core machine); the others keep their order."""


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    early = [item.nodeid for item in items if "book" in getattr(item, "fixturenames", ())
             and item.get_closest_marker("browser") is None]
    if early:  # it would build the book before the notebooks' one execution is cached, and so execute them again
        raise pytest.UsageError(f"tests that use the built book must be marked browser (the second run): {early}")
    def rank(item: pytest.Item) -> int:
        name = Path(str(item.path)).name
        return LONGEST_FIRST.index(name) if name in LONGEST_FIRST else len(LONGEST_FIRST)

    items.sort(key=rank)  # stable: within a file, and among the rest, the collection order stays
