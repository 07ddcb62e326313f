"""Argument checks shared by the package: each returns the value normalized, or raises naming the argument.

One contract at every public entry:

* a value of the wrong type (a string for a number, a float for a count, a list for a chain, a number for a
  name) raises :class:`ArgumentTypeError`, a :class:`TypeError` -- and not a :class:`ValueError`, so that
  ``except ValueError`` never swallows a wrong type;
* a value of the right type that is out of range (a negative mass, a NaN, a link number past the end, an
  unknown name) raises a :class:`ValueError`.

Every message names the parameter and quotes the bad value, e.g.
``k must be a link number in 1..3, got 4`` or
``masses must be > 0, got -2.0 at index 1 of [1, -2]``.

Integers are Python ints, NumPy integers (``np.int64``, ...) and 0-d integer
arrays; ``bool`` is not an integer here, and neither is a float, even an
integral-valued one such as ``2.0``: a count or an index given as a float is
taken for a mistake, not rounded.  Real numbers are Python or NumPy ints and
floats (and 0-d arrays of them), again not ``bool``.  Arrays of real numbers are
anything :func:`numpy.asarray` makes an integer or floating array of.

This module is one of the package's shared internals (beside ``_frequency``, ``_memory``, ``_namespace``,
``_checking``): it imports no namespace of the package, so every namespace may use it.  It recognizes a
:class:`~pendpaper.model.Chain` by the class attribute ``_is_chain`` rather than by importing the class.
"""

from __future__ import annotations

import numbers
from collections.abc import Collection, Hashable, Iterable, Sequence
from typing import TYPE_CHECKING, TypeVar

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from .model import Chain

T = TypeVar("T")


class ArgumentTypeError(TypeError):
    """An argument of the wrong type, as every public function of the package raises it.

    A :class:`TypeError` (and not a :class:`ValueError`: a wrong value raises that) whose message names the
    argument and quotes the value.  ``except TypeError`` catches it; ``except pendpaper.ArgumentTypeError``
    catches only the package's own checks, not a ``TypeError`` from deeper down.

    Examples
    --------
    >>> import pendpaper as pp
    >>> try:
    ...     pp.natural_frequencies(pp.Chain.uniform(2, "cart"), k=1.0)
    ... except pp.ArgumentTypeError as error:
    ...     print(error)
    k must be an integer in 1..3, got 1.0
    >>> issubclass(pp.ArgumentTypeError, ValueError)
    False
    """


def _scalar(value: object) -> object:
    """A 0-d array as its element (``np.array(3)`` -> ``np.int64(3)``); anything else unchanged."""
    return value[()] if isinstance(value, np.ndarray) and value.ndim == 0 else value


def _is_number(value: object, kind: type) -> bool:
    return isinstance(value, kind) and not isinstance(value, (bool, np.bool_))


def integer(name: str, value: object, *, low: int | None = None, high: int | None = None,
            what: str = "an integer") -> int:
    """``value`` as an ``int``, checked to lie in ``low..high`` (either bound optional).

    Parameters
    ----------
    name : str
        The parameter's name, for the message.
    value : object
        A Python or NumPy integer, or a 0-d integer array.
    low, high : int, optional
        Inclusive bounds.
    what : str
        What the value is, for the message: ``"an integer"``, ``"a link number"``, ...

    Returns
    -------
    int

    Raises
    ------
    ValueError
        ``"{name} must be {what} in {low}..{high}, got {value!r}"`` (or ``>= low``,
        ``<= high``) for a non-integer or out-of-range value.

    Examples
    --------
    >>> integer("k", np.int64(2), low=1, high=3)
    2
    """
    x = _scalar(value)
    wrong_type = not _is_number(x, numbers.Integral)
    if wrong_type or (low is not None and x < low) or (high is not None and x > high):
        error = ArgumentTypeError if wrong_type else ValueError
        raise error(f"{name} must be {what}{_bound(low, high)}, got {value!r}")
    return int(x)  # type: ignore[call-overload]


def _bound(low: int | None, high: int | None) -> str:
    if low is not None and high is not None:
        return f" in {low}..{high}"
    if low is not None or high is not None:
        return f" >= {low}" if low is not None else f" <= {high}"
    return ""


def integers(name: str, value: object, *, low: int | None = None, high: int | None = None,
             what: str = "an integer") -> list[int]:
    """``value``, a collection (a list, tuple, set, range or one-dimensional array) of integers, as a list of
    ``int``, each checked by :func:`integer` as ``name[i]``.

    Raises
    ------
    ArgumentTypeError
        ``"{name} must be a sequence of integers..., got ..."`` for a string, a scalar or anything not a sequence,
        or as :func:`integer` for an entry.
    ValueError
        As :func:`integer`, for an entry out of range.

    Examples
    --------
    >>> integers("counts", np.arange(3), low=0)
    [0, 1, 2]
    """
    if (isinstance(value, (str, bytes)) or not isinstance(value, Collection)
            or (isinstance(value, np.ndarray) and value.ndim != 1)):
        plural = what.removeprefix("an ").removeprefix("a ") + "s"
        raise ArgumentTypeError(f"{name} must be a sequence of {plural}{_bound(low, high)}, got {value!r}")
    return [integer(f"{name}[{i}]", v, low=low, high=high, what=what) for i, v in enumerate(value)]  # type: ignore[arg-type]


def strings(name: str, value: object, *, what: str = "a string") -> list[str]:
    """``value``, an iterable of strings (not a string itself), as a list.

    Raises
    ------
    ArgumentTypeError
        ``"{name} must be a sequence of ..., got ..."`` for a string or a non-iterable, ``"{name}[i] must be ...``
        for an entry that is not a string.

    Examples
    --------
    >>> strings("ids", ("a", "b"))
    ['a', 'b']
    """
    if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
        raise ArgumentTypeError(f"{name} must be a sequence of {what.removeprefix('a ')}s, got {value!r}")
    items = list(value)
    for i, item in enumerate(items):
        instance(f"{name}[{i}]", item, str, what)
    return items


def instance(name: str, value: T, kind: type | tuple[type, ...], what: str) -> T:
    """``value`` itself, checked to be an instance of ``kind`` (``what`` it must be, for the message).

    Raises
    ------
    ArgumentTypeError
        ``"{name} must be {what}, got ..."``.

    Examples
    --------
    >>> instance("sweep", 3, int, "an int")
    3
    """
    if not isinstance(value, kind):
        raise ArgumentTypeError(f"{name} must be {what}, got {value!r}")
    return value


def finite(name: str, value: object) -> float:
    """``value`` as a finite ``float``.

    Raises
    ------
    ArgumentTypeError
        ``"{name} must be a real number, got ..."`` (a string, ``bool``, complex, ...).
    ValueError
        ``"{name} must be finite, got ..."`` (``nan``, ``inf``).
    """
    x = _scalar(value)
    if not _is_number(x, numbers.Real):
        raise ArgumentTypeError(f"{name} must be a real number, got {value!r}")
    out = float(x)  # type: ignore[arg-type]
    if not np.isfinite(out):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return out


def positive(name: str, value: object, *, allow_zero: bool = False) -> float:
    """``value`` as a finite ``float`` that is ``> 0`` (``>= 0`` with ``allow_zero``).

    Raises
    ------
    ValueError
        As :func:`finite`, or ``"{name} must be > 0, got ..."`` (``>= 0``).
    """
    x = finite(name, value)
    if x < 0 or (x == 0 and not allow_zero):
        raise ValueError(f"{name} must be {'>= 0' if allow_zero else '> 0'}, got {value!r}")
    return x


def _numbers(name: str, value: object, what: str, kinds: tuple[type, ...]) -> NDArray:
    """``value`` as an array whose dtype is a subtype of one of ``kinds``: an :class:`ArgumentTypeError` otherwise."""
    if isinstance(value, (str, bytes)):
        raise ArgumentTypeError(f"{name} must be {what}, got {value!r}")
    try:
        arr = np.asarray(value)
    except (ValueError, TypeError) as exc:  # ragged input
        raise ValueError(f"{name} must be {what} (not ragged), got {value!r}") from exc
    if arr.dtype == bool or not any(np.issubdtype(arr.dtype, kind) for kind in kinds):
        raise ArgumentTypeError(f"{name} must be {what}, got {value!r}")
    return arr


def real_array(name: str, value: object, *, what: str = "real numbers") -> NDArray[np.float64]:
    """``value`` as a ``float64`` array of any shape, its entries not checked to be finite.

    A ``float64`` array is returned as it is (no copy), so the check costs ``O(1)`` on arrays the package made.

    Raises
    ------
    ArgumentTypeError
        ``"{name} must be {what}, got ..."`` for a string, ``bool``, complex or non-numeric entries.
    ValueError
        For a ragged sequence.
    """
    return _numbers(name, value, what, (np.integer, np.floating)).astype(np.float64, copy=False)


def complex_array(name: str, value: object, *, what: str = "real or complex numbers") -> NDArray[np.complex128]:
    """:func:`real_array` for real or complex entries: a ``complex128`` array."""
    return _numbers(name, value, what, (np.integer, np.floating, np.complexfloating)).astype(np.complex128,
                                                                                             copy=False)


def _first_non_finite(name: str, arr: NDArray[np.float64], value: object) -> None:
    bad = ~np.isfinite(arr)
    if bad.any():
        i = np.unravel_index(int(np.flatnonzero(bad)[0]), arr.shape)
        at = int(i[0]) if arr.ndim == 1 else tuple(map(int, i))
        raise ValueError(f"{name} must be finite, got {float(arr[i])!r} at index {at} of {value!r}")


def finite_array(name: str, value: object, *, what: str = "one value per link") -> NDArray[np.float64]:
    """``value`` as a one-dimensional ``float64`` array of finite numbers (a copy; ``what`` they are, for the
    message).

    Raises
    ------
    ArgumentTypeError
        As :func:`real_array`.
    ValueError
        For a ragged sequence, a shape other than one-dimensional, or a non-finite entry (the message gives its
        index).
    """
    arr = real_array(name, value, what="a sequence of real numbers")
    if arr.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional ({what}), got shape {arr.shape}: {value!r}")
    _first_non_finite(name, arr, value)
    return arr.copy() if arr is value else arr


def last_axis(name: str, value: object, size: int, what: str) -> NDArray[np.float64]:
    """``value`` as a ``float64`` array of finite numbers whose last axis has ``size`` entries (``what`` they are).

    Raises
    ------
    ArgumentTypeError
        As :func:`real_array`.
    ValueError
        ``"{name} must have last axis {what}, got shape ..."``, or for a non-finite entry.
    """
    arr = real_array(name, value)
    if arr.ndim < 1 or arr.shape[-1] != size:
        raise ValueError(f"{name} must have last axis {what}, got shape {arr.shape}")
    _first_non_finite(name, arr, value)
    return arr


def positive_array(name: str, value: object, *, allow_zero: bool = False) -> NDArray[np.float64]:
    """:func:`finite_array` with every entry ``> 0`` (``>= 0`` with ``allow_zero``)."""
    arr = finite_array(name, value)
    bad = arr < 0 if allow_zero else arr <= 0
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{name} must be {'>= 0' if allow_zero else '> 0'}, got {float(arr[i])!r} at index {i} "
                         f"of {value!r}")
    return arr


def vector(name: str, value: object, size: int, *, what: str = "one per coordinate") -> NDArray[np.float64]:
    """:func:`finite_array` of exactly ``size`` entries (``what`` says what they are, for the message)."""
    arr = finite_array(name, value)
    if arr.size != size:
        raise ValueError(f"{name} must hold {size} numbers ({what}), got {arr.size}: {value!r}")
    return arr


def angles(name: str, value: object) -> NDArray[np.float64]:
    """``value`` as a ``float64`` array (any shape) of angles in ``[0, pi)`` rad, the amplitudes a pendulum can have.

    Raises
    ------
    ArgumentTypeError
        As :func:`real_array`, for a string, ``bool``, complex or non-numeric entries.
    ValueError
        ``"{name} must be angles in [0, pi) rad, got ..."`` for ``nan``, a negative angle, half a turn or more.
    """
    arr = real_array(name, value, what="angles in [0, pi) rad")
    if not (np.isfinite(arr).all() and (arr >= 0).all() and (arr < np.pi).all()):
        raise ValueError(f"{name} must be angles in [0, pi) rad, got {value!r}")
    return arr


def one_of(name: str, value: T, choices: Sequence[T]) -> T:
    """``value`` itself, checked to be one of ``choices`` (strings, usually).

    Raises
    ------
    ValueError
        ``"{name} must be one of {choices}, got {value!r}"``.
    """
    if not isinstance(value, Hashable) or value not in choices:
        kinds = {type(c) for c in choices}
        wrong_type = len(kinds) == 1 and not isinstance(value, next(iter(kinds)))  # e.g. a number for a name
        error = ArgumentTypeError if wrong_type else ValueError
        raise error(f"{name} must be one of {tuple(choices)}, got {value!r}")
    return value


def chain(name: str, value: object, *, pivots: Sequence[str] | None = None) -> Chain:
    """``value``, checked to be a :class:`~pendpaper.model.Chain` (with one of ``pivots``, if given).

    A chain is recognized by its class attribute ``_is_chain`` (set by :class:`~pendpaper.model.Chain`), so that
    this module need not import :mod:`pendpaper.model`, which imports it.

    Raises
    ------
    ArgumentTypeError
        ``"{name} must be a pendpaper.Chain, got ..."``.
    ValueError
        ``"{name} must have pivot in (...), got pivot='...'"``.
    """
    if not getattr(type(value), "_is_chain", False):
        raise ArgumentTypeError(f"{name} must be a pendpaper.Chain, got {value!r}")
    if pivots is not None and value.pivot not in pivots:
        raise ValueError(f"{name} must have pivot in {tuple(pivots)}, got pivot={value.pivot!r}")
    return value
