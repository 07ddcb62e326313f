"""Public homes for the package's objects, set where each is defined (numpy's ``set_module``).

The implementation lives in private modules (``pendpaper.sweep._vary``, ...); a public namespace is a package
whose ``__init__`` imports its API from them and lists it in ``__all__``.  A public function is decorated
``@set_module("pendpaper.sweep")`` where it is defined, so ``repr``, pickling and the API chapter show the name a
user writes.  A class keeps the module that defines it: on Python 3.11 ``inspect.getsource`` finds a class
through its ``__module__``, so rewriting it would hide the source (``Chain??`` in Jupyter, Sphinx's viewcode).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

F = TypeVar("F", bound=Callable[..., object])


def set_module(module: str) -> Callable[[F], F]:
    """A decorator: make ``module`` the ``__module__`` of the function it decorates (functions only)."""

    def decorate(obj: F) -> F:
        obj.__module__ = module
        return obj

    return decorate
