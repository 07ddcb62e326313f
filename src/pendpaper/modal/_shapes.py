"""Mode shapes in the paper's coordinates: M-normalized, signed, with the cart's rigid-body mode."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..model import Chain, relative_positions

Array = NDArray[np.float64]
INVERSE_ITERATION_MAX = 64
"""Mode shapes by inverse iteration up to this many; beyond, by a solver that computes them all."""


class Modes(NamedTuple):
    r"""Natural frequencies and mode shapes, as returned by :func:`modes`.

    Attributes
    ----------
    frequencies : ndarray, shape (k,)
        Angular frequencies in rad/s, ascending.
    shapes : ndarray, shape (ndof, k)
        Mode shapes in the paper's coordinates (:math:`\theta_0` first for the cart),
        one per column, M-orthonormal: ``shapes.T @ M @ shapes = I``.  Each column
        is signed so that its largest-magnitude entry is positive.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> m = pp.modes(chain)
    >>> m.frequencies.round(6)
    array([2.397199, 5.787351])
    >>> bool(np.allclose(m.shapes.T @ chain.mass_matrix() @ m.shapes, np.eye(2)))
    True
    """

    frequencies: Array
    shapes: Array


def _mass_norms(chain: Chain, shapes: Array) -> Array:
    """``sqrt(diag(shapes^T M shapes))`` in ``O(n k)``: the kinetic energy of the bobs (and cart)."""
    u = relative_positions(chain.lengths, shapes[-chain.n :])
    if chain.pivot != "cart":
        return np.sqrt(chain.masses @ u**2)
    assert chain.cart_mass is not None
    return np.sqrt(chain.masses @ (u + shapes[0]) ** 2 + chain.cart_mass * shapes[0] ** 2)


def _paper_shapes(chain: Chain, theta: Array, rigid: bool) -> Array:
    r"""Shapes in the paper's coordinates from the link angles ``theta`` (n, k) of elastic modes.

    For the cart, :math:`\theta_0` follows from conservation of momentum (an elastic mode
    is M-orthogonal to the rigid translation) and the rigid mode is put first if
    ``rigid``.  Columns are M-normalized and signed (largest entry positive).
    """
    theta = np.ldexp(theta, -np.frexp(np.abs(theta).max(axis=0))[1])  # exactly to O(1) first: no overflow in M
    if chain.pivot == "cart":
        assert chain.cart_mass is not None
        moving = chain.cart_mass + chain.total_mass
        cart = -(chain.masses @ relative_positions(chain.lengths, theta)) / moving
        theta = np.vstack((cart, theta))
        if rigid:
            translation = np.zeros((chain.ndof, 1))
            translation[0] = 1.0
            theta = np.hstack((translation, theta))
    return _signed(theta / _mass_norms(chain, theta))


def _signed(shapes: Array) -> Array:
    """Each column signed so that its largest-magnitude entry is positive."""
    big = np.argmax(np.abs(shapes), axis=0)
    return shapes * np.sign(shapes[big, np.arange(shapes.shape[1])])


def _with_rigid(chain: Chain, omega: Array) -> Array:
    return np.concatenate(([0.0], omega)) if chain.pivot == "cart" else omega
