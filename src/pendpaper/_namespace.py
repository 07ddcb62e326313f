"""Public homes for the package's objects, as numpy gives its own (``numpy.ndarray.__module__ == "numpy"``).

The implementation lives in layered private modules (``pendpaper.modal._solve``,
``pendpaper.studies.sweep``, ...); every public namespace ends with
``publish(__name__, __all__, globals())``, which names that namespace as the
``__module__`` of the functions and classes it exports.  So ``repr``, pickling,
the API chapter and the type hints in signatures all show the name a user
writes (``pendpaper.modal.Modes``, ``pendpaper.sweep.vary``), not the module
that happens to define it.
"""

from __future__ import annotations

from collections.abc import Iterable
from types import FunctionType
from typing import Any

_PUBLISHED: set[str] = set()


def publish(namespace: str, names: Iterable[str], scope: dict[str, Any]) -> None:
    """Make ``namespace`` the ``__module__`` of each function and class ``names`` takes from ``scope``.

    Objects of other packages, constants and modules are left alone; an object
    another namespace has published already keeps its first home.
    """
    _PUBLISHED.add(namespace)
    for name in names:
        obj = scope[name]
        home = getattr(obj, "__module__", "")
        if isinstance(obj, type | FunctionType) and home.startswith("pendpaper.") and home not in _PUBLISHED:
            obj.__module__ = namespace
