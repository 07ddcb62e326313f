"""pendpaper: the multiple pendulum on a fixed, translating or tilting pivot.

The reproducible companion of Bondada & Nair, "Dynamics of multiple pendulum
system under a translating and tilting pivot", Arch. Appl. Mech. 93, 3699-3740
(2023).  Frequencies are angular frequencies in rad/s (the paper labels them
"Hz").

The package is layered; each layer uses only the ones above it in this list:

* :mod:`pendpaper.model` -- :class:`~pendpaper.model.Chain` and its matrices, in the paper's link
  angles and in horizontal bob positions;
* :mod:`pendpaper.modal` -- :func:`~pendpaper.modal.natural_frequencies` and :func:`~pendpaper.modal.modes`, by
  structured solvers (LAPACK and dqds kernels: the book's performance chapter);
* the studies -- :mod:`pendpaper.sweep`, :mod:`pendpaper.veering`,
  :mod:`pendpaper.continuum`, :mod:`pendpaper.response`, :mod:`pendpaper.design` -- and the nonlinear
  chain, :mod:`pendpaper.nonlinear`;
* the paper's bookkeeping -- :mod:`pendpaper.published`, :mod:`pendpaper.errata`,
  :mod:`pendpaper.claims`;
* the paper's future work (Sect. 8), loaded on first use -- :mod:`pendpaper.parametric` (the chain on a
  vertically driven pivot) and :mod:`pendpaper.feedback` (control from the cart, with python-control);
* :mod:`pendpaper.testing`, loaded on first use: independent mpmath references to check a solver against;
* :mod:`pendpaper.figures` (matplotlib) and :mod:`pendpaper.symbolic` (sympy), loaded
  on first use, and the command line, ``python -m pendpaper``.

>>> import pendpaper as pp
>>> c = pp.Chain.uniform(2, pivot="cart")
>>> pp.natural_frequencies(c).round(3)
array([0.   , 3.527, 6.813])
"""

import importlib
from types import ModuleType

from . import claims, continuum, design, errata, modal, model, nonlinear, published, response, sweep, veering
from ._checking import CheckFailed, Report
from ._validation import ArgumentTypeError
from .modal import modes, natural_frequencies
from .model import Chain, Pivot

_LAZY = ("feedback", "figures", "parametric", "symbolic", "testing")
"""Namespaces imported when first used, so ``import pendpaper`` stays light: those that need matplotlib, sympy or
python-control, the chain on a vertically driven pivot, and the mpmath references."""

__all__ = [
    "ArgumentTypeError",
    "Chain",
    "CheckFailed",
    "Pivot",
    "Report",
    "claims",
    "continuum",
    "design",
    "errata",
    "feedback",
    "figures",
    "modal",
    "model",
    "modes",
    "natural_frequencies",
    "nonlinear",
    "parametric",
    "published",
    "response",
    "sweep",
    "symbolic",
    "testing",
    "veering",
]
__version__ = "0.1.0"


def __getattr__(name: str) -> ModuleType:
    if name in _LAZY:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
