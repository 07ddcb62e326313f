"""Independent references to check a solver against: frequencies to any number of digits, with mpmath.

The chain is rebuilt in mpmath arithmetic and each eigenvalue pinned down by bisection on Sylvester's inertia
count; nothing is shared with the double-precision solvers of :mod:`pendpaper.modal`.  Needs ``mpmath``
(``pip install mpmath``, a dependency of SymPy), imported on first use.
"""

from ._multiprecision import hanging_chain_limit, long_chain_reference, reference_frequencies

__all__ = [
    "hanging_chain_limit",
    "long_chain_reference",
    "reference_frequencies",
]
