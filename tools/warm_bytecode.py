"""Compile, once, the bytecode of the modules the project's processes import, by importing them.

``make setup`` installs the pinned packages without compiling them (``uv pip install`` without
``--compile-bytecode``, which compiles every module of every package: most are never imported here), then runs
this: the modules that the test workers, notebook kernels, the book build and JupyterLab import have their
``__pycache__`` written before the first of those processes starts, so that the parallel ones do not each compile
them again.  Any module left out is compiled at its first import, as Python does.
"""

from __future__ import annotations

import importlib
import sys

MODULES = (
    "pendpaper", "pendpaper.figures", "pendpaper.symbolic", "pendpaper.nonlinear", "pendpaper.parametric",
    "pendpaper.feedback", "pendpaper.response", "pendpaper.design", "pendpaper.claims", "pendpaper.testing",
    "matplotlib.pyplot", "scipy.integrate", "scipy.optimize", "scipy.sparse.linalg", "sympy.physics.mechanics",
    "mpmath", "control", "gwinc", "pydy", "IPython", "ipykernel.kernelapp", "nbformat", "nbclient", "nbconvert",
    "jupyter_cache", "pytest", "xdist", "hypothesis", "nbval.plugin", "playwright.sync_api",
    "jupyter_book.cli.main", "myst_nb", "sphinx.application", "jupyter_server.serverapp", "jupyterlab.labapp",
)


def main() -> int:
    """Import every module of :data:`MODULES` (writing its bytecode); 0."""
    for name in MODULES:
        importlib.import_module(name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
