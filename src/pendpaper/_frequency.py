"""Frequency units: angular frequency in rad/s (the package's own) or ordinary frequency in Hz.

Every public function that takes or returns a frequency has ``unit="rad/s"``
(the default) or ``unit="Hz"``; ``omega = 2 pi f``.  The conversion is here once:
:func:`check_unit` validates the argument, :func:`to_angular` turns frequencies
given in ``unit`` into rad/s, and :func:`from_angular` turns rad/s into ``unit``.

The paper labels its frequencies "Hz"; they are rad/s (``unit="rad/s"``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ._validation import one_of

UNITS = ("rad/s", "Hz")
"""The frequency units: angular frequency (rad/s) or ordinary frequency (Hz, cycles per second)."""


def check_unit(unit: object) -> str:
    """``unit`` checked to be ``"rad/s"`` or ``"Hz"``, in any case (``"hz"``, ``"RAD/S"``); returned as spelled here.

    Raises
    ------
    ArgumentTypeError
        For a ``unit`` that is not a string.
    ValueError
        ``"unit must be one of ('rad/s', 'Hz'), got ..."`` (any case is accepted).

    Examples
    --------
    >>> check_unit("hz")
    'Hz'
    """
    if isinstance(unit, str):
        unit = {name.casefold(): name for name in UNITS}.get(unit.casefold(), unit)
        if unit not in UNITS:
            raise ValueError(f"unit must be one of {UNITS}, got {unit!r}")
    return one_of("unit", unit, UNITS)


def to_angular(frequency: NDArray[np.float64], unit: str) -> NDArray[np.float64]:
    """Frequencies given in ``unit`` (an array of real numbers, checked by the caller) as angular frequencies in
    rad/s: ``2 pi f`` for Hz, unchanged for rad/s."""
    return frequency if check_unit(unit) == "rad/s" else 2 * np.pi * frequency


def from_angular(omega: NDArray[np.float64], unit: str) -> NDArray[np.float64]:
    """Angular frequencies (rad/s) in ``unit``: ``omega / (2 pi)`` for Hz, unchanged for rad/s."""
    return omega if check_unit(unit) == "rad/s" else omega / (2 * np.pi)
