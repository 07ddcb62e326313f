"""Public homes for the package's objects, set where each is defined (numpy's ``set_module``).

The implementation lives in private modules (``pendpaper.sweep._vary``, ...); a public namespace is a package
whose ``__init__`` imports its API from them and lists it in ``__all__``.  A public function is decorated
``@set_module("pendpaper.sweep")`` where it is defined, so ``repr``, pickling and the API chapter show the name a
user writes.  A class keeps the module that defines it: on Python 3.11 ``inspect.getsource`` finds a class
through its ``__module__``, so rewriting it would hide the source (``Chain??`` in Jupyter, Sphinx's viewcode).

A namespace that needs an optional dependency imports it through :func:`require`, so a missing one ends in
one line naming the extra that installs it.
"""

from __future__ import annotations

from collections.abc import Callable
from importlib import import_module
from types import ModuleType
from typing import TypeVar

F = TypeVar("F", bound=Callable[..., object])


def set_module(module: str) -> Callable[[F], F]:
    """A decorator: make ``module`` the ``__module__`` of the function it decorates (functions only)."""

    def decorate(obj: F) -> F:
        obj.__module__ = module
        return obj

    return decorate


def require(module: str, user: str, extra: str | None, package: str | None = None) -> ModuleType:
    """Import the optional dependency ``module`` for ``user``, or raise one line naming what installs it.

    Parameters
    ----------
    module : str
        The module to import, e.g. ``"matplotlib"`` or ``"matplotlib.pyplot"``.
    user : str
        What needs it, as the reader writes it: ``"pendpaper.figures"``, ``"Sensitivity.plot()"``.
    extra : str or None
        The package's extra that installs it (``"figures"`` -> ``pip install 'pendpaper[figures]'``), or None
        to name the distribution itself.
    package : str, optional
        The distribution's name when it is not the module's (``"python-control"`` for ``control``).

    Raises
    ------
    ModuleNotFoundError
        ``"pendpaper.figures needs matplotlib: pip install 'pendpaper[figures]'"``, chained from the
        original error; its ``name`` is the missing module's.
    """
    try:
        return import_module(module)
    except ImportError as exc:
        top = module.partition(".")[0]
        wanted = package or top
        install = f"pendpaper[{extra}]" if extra else wanted
        raise ModuleNotFoundError(f"{user} needs {wanted}: pip install '{install}'", name=top) from exc
