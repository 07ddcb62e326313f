"""Natural frequencies and mode shapes.

All frequencies are angular frequencies in rad/s, in ascending order.  The cart
chain has ``n + 1`` of them; the first is the rigid-body translation, exactly 0.
"""

from __future__ import annotations

import numbers
from typing import NamedTuple

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from .chain import Chain

METHODS = ("auto", "dense")


class Modes(NamedTuple):
    """Natural frequencies and mode shapes, as returned by :func:`modes`.

    Attributes
    ----------
    frequencies : ndarray, shape (k,)
        Angular frequencies in rad/s, ascending.
    shapes : ndarray, shape (ndof, k)
        Mode shapes in the paper's coordinates (``theta_0`` first for the cart),
        one per column, M-orthonormal: ``shapes.T @ M @ shapes = I``.  Each column
        is signed so that its largest-magnitude entry is positive.
    """

    frequencies: NDArray[np.float64]
    shapes: NDArray[np.float64]


def _check(chain: Chain, k: int | None, method: str) -> int:
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a pendpaper.Chain, got {chain!r}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if k is None:
        return chain.ndof
    if isinstance(k, bool) or not isinstance(k, numbers.Integral) or not 1 <= k <= chain.ndof:
        raise ValueError(f"k must be an integer in 1..{chain.ndof} (the chain's degrees of freedom), got {k!r}")
    return int(k)


def _dense(chain: Chain, count: int, vectors: bool) -> Modes:
    """Generalized symmetric eigenproblem ``K v = w^2 M v`` in the paper's coordinates.

    For the cart the rigid-body mode is split off exactly: conservation of
    horizontal momentum eliminates ``theta_0`` (a Schur complement of ``M``).
    """
    m, kmat = chain.mass_matrix(), chain.stiffness_matrix()
    rigid = chain.pivot == "cart"
    if rigid:
        m00, m0 = m[0, 0], m[0, 1:]
        m_red, k_red = m[1:, 1:] - np.outer(m0, m0) / m00, kmat[1:, 1:]
    else:
        m_red, k_red = m, kmat
    n_elastic = count - rigid
    if n_elastic > 0:
        sel = (0, n_elastic - 1)
        if vectors:
            lam, y = scipy.linalg.eigh(k_red, m_red, subset_by_index=sel)
        else:
            lam, y = scipy.linalg.eigh(k_red, m_red, subset_by_index=sel, eigvals_only=True), None
        omega = np.sqrt(np.clip(lam, 0.0, None))  # K_red is positive definite; clip rounding only
    else:
        omega, y = np.empty(0), np.empty((chain.n, 0))
    if rigid:
        omega = np.concatenate(([0.0], omega))
    if not vectors:
        return Modes(omega, np.empty((chain.ndof, 0)))
    if rigid:
        assert y is not None
        shapes = np.zeros((chain.ndof, count))
        shapes[0, 0] = 1.0 / np.sqrt(m00)
        shapes[1:, 1:] = y
        shapes[0, 1:] = -(m0 @ y) / m00
    else:
        shapes = y
    big = np.argmax(np.abs(shapes), axis=0)
    shapes = shapes * np.sign(shapes[big, np.arange(shapes.shape[1])])
    return Modes(omega, shapes)


def natural_frequencies(chain: Chain, k: int | None = None, method: str = "auto") -> NDArray[np.float64]:
    """Natural (angular) frequencies of a chain, in rad/s, ascending.

    Parameters
    ----------
    chain : Chain
        The system.
    k : int, optional
        Return only the ``k`` lowest (``1 <= k <= chain.ndof``).
    method : {"auto", "dense"}
        ``"dense"`` solves ``det(K - w^2 M) = 0`` with the paper's matrices.

    Returns
    -------
    ndarray, shape (k,) or (ndof,)
        For the cart pivot the first entry is the rigid-body mode, exactly 0.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.natural_frequencies(pp.Chain.uniform(2, "cart")).round(3)
    array([0.   , 3.527, 6.813])
    """
    count = _check(chain, k, method)
    return _dense(chain, count, vectors=False).frequencies


def modes(chain: Chain, k: int | None = None, method: str = "auto") -> Modes:
    """Natural frequencies and M-orthonormal mode shapes; see :class:`Modes`.

    Parameters are those of :func:`natural_frequencies`.
    """
    count = _check(chain, k, method)
    return _dense(chain, count, vectors=True)
