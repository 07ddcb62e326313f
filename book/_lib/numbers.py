"""Numbers as the book's prose writes them: ``1.3 × 10⁻⁵``, not ``1.3e-05``."""

from __future__ import annotations

import math

SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def scientific(value: float, digits: int = 1) -> str:
    """``value`` with ``digits`` decimals in the mantissa and a superscript power of ten: ``"1.3 × 10⁻⁵"``.

    Raises
    ------
    ValueError
        If ``value`` is not finite and nonzero, or ``digits`` is negative.
    """
    if not math.isfinite(value) or value == 0:
        raise ValueError(f"value must be finite and nonzero, got {value!r}")
    if digits < 0:
        raise ValueError(f"digits must be >= 0, got {digits!r}")
    mantissa, exponent = f"{value:.{digits}e}".split("e")
    return f"{mantissa} × 10{str(int(exponent)).translate(SUPERSCRIPTS)}"
