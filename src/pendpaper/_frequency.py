"""Frequency units: angular frequency in rad/s (the package's own) or ordinary frequency in Hz.

Every public function that takes or returns a frequency has ``unit="rad/s"``
(the default) or ``unit="Hz"``; ``omega = 2 pi f``.  The conversion is here once:
:func:`check_unit` validates the argument, :func:`to_angular` turns frequencies
given in ``unit`` into rad/s, and :func:`from_angular` turns rad/s into ``unit``.

The paper labels its frequencies "Hz"; they are rad/s (``unit="rad/s"``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

UNITS = ("rad/s", "Hz")
"""The frequency units: angular frequency (rad/s) or ordinary frequency (Hz, cycles per second)."""


def check_unit(unit: object) -> str:
    """``unit`` itself, checked to be ``"rad/s"`` or ``"Hz"``.

    Raises
    ------
    ValueError
        ``"unit must be one of ('rad/s', 'Hz'), got ..."``.

    Examples
    --------
    >>> check_unit("Hz")
    'Hz'
    """
    if not isinstance(unit, str) or unit not in UNITS:
        raise ValueError(f"unit must be one of {UNITS}, got {unit!r}")
    return unit


def to_angular(frequency: ArrayLike, unit: str) -> NDArray[np.float64] | ArrayLike:
    """Frequencies given in ``unit`` as angular frequencies in rad/s (``2 pi f`` for Hz; unchanged for rad/s).

    Input in rad/s is returned as given, so that the caller's own validation sees it
    untouched; input in Hz is converted to a float array (a ValueError naming ``omega`` for
    anything that is not a real number or array of them).
    """
    if check_unit(unit) == "rad/s":
        return frequency
    try:
        f = np.asarray(frequency, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"omega must be finite frequencies in Hz (scalar or 1-D), got {frequency!r}") from exc
    return 2 * np.pi * f


def from_angular(omega: NDArray[np.float64], unit: str) -> NDArray[np.float64]:
    """Angular frequencies (rad/s) in ``unit``: ``omega / (2 pi)`` for Hz, unchanged for rad/s."""
    return omega if check_unit(unit) == "rad/s" else omega / (2 * np.pi)
