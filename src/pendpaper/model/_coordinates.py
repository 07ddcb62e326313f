"""The chain as a line of masses and springs, in horizontal positions with the pivot included.

Write ``u_0`` for the horizontal position of the pivot (the cart, or the point of
suspension of a fixed or tilting pivot) and ``u_i = x_i`` for bob ``i``.  To first
order the link angles are ``theta_j = (u_j - u_{j-1}) / l_j`` (the matrix ``G`` of
:func:`link_angles`), so the paper's energies (eqs. 40, 44-45, 77-78) become

* kinetic ``sum m_i u_i'^2 / 2`` (plus ``m_0 u_0'^2 / 2`` for a cart): a diagonal mass;
* potential ``theta^T K_theta theta / 2 = u^T (G^T K_theta G) u / 2``: link ``j`` is a
  spring ``g T_j / l_j`` between ``u_{j-1}`` and ``u_j``, and the hinge springs of a
  tilting pivot add a second band.

Keeping the pivot's position as coordinate 0 -- free for the cart, prescribed for a
fixed or tilting pivot -- is what a forced response needs (:mod:`pendpaper.response`):
the column of ``K`` at ``u_0`` is how ground motion enters.  The batched, factored
forms the solvers use are in :mod:`pendpaper.modal._forms`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module

if TYPE_CHECKING:
    from ._chain import Chain

Array = NDArray[np.float64]


def relative_positions(lengths: Array, theta: Array) -> Array:
    """Bob positions relative to the pivot, ``u_i - u_0 = sum_{j<=i} l_j theta_j``; ``theta`` shape (n, k)."""
    return np.cumsum(lengths[:, None] * theta, axis=0)


class MassSpringLine(NamedTuple):
    """Mass and stiffness of a chain in the horizontal positions ``u_0 (pivot), u_1 ... u_n``.

    Attributes
    ----------
    masses : ndarray, shape (n + 1,)
        The diagonal of the mass matrix: the cart mass (0 for a fixed or tilting
        pivot, whose position is not a degree of freedom), then ``m_1 ... m_n``.
    stiffness : ndarray, shape (n + 1, n + 1)
        Symmetric and banded; it annihilates a rigid translation ``u_0 = ... = u_n``.
    """

    masses: NDArray[np.float64]
    stiffness: NDArray[np.float64]


def link_angles(chain: Chain) -> NDArray[np.float64]:
    """The ``n x (n + 1)`` matrix ``G`` with ``theta = G u``: ``theta_j = (u_j - u_{j-1}) / l_j``."""
    n = chain.n
    g = np.zeros((n, n + 1))
    idx = np.arange(n)
    g[idx, idx] = -1.0 / chain.lengths
    g[idx, idx + 1] = 1.0 / chain.lengths
    return g


def mass_spring_line(chain: Chain) -> MassSpringLine:
    """The chain's mass and stiffness in horizontal positions, pivot first; see :class:`MassSpringLine`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> line = mass_spring_line(pp.Chain.uniform(2, "fixed"))
    >>> line.masses.tolist(), (line.stiffness / 9.81).round(6).tolist()
    ([0.0, 1.0, 1.0], [[2.0, -2.0, 0.0], [-2.0, 3.0, -1.0], [0.0, -1.0, 1.0]])
    """
    g = link_angles(chain)
    k_theta = chain.stiffness_matrix()[-chain.n :, -chain.n :]
    masses = np.concatenate(([chain.cart_mass or 0.0], chain.masses))
    return MassSpringLine(masses, g.T @ k_theta @ g)


def dof_masses(chain: Chain) -> NDArray[np.float64]:
    """The masses of the degrees of freedom in horizontal positions: the cart (cart pivot only), then the bobs."""
    return mass_spring_line(chain).masses[-chain.ndof :]


@set_module("pendpaper.model")
def horizontal_displacements(chain: Chain, shapes: ArrayLike) -> NDArray[np.float64]:
    """Horizontal displacements of the degrees of freedom, for shapes given in the paper's coordinates.

    Parameters
    ----------
    chain : Chain
        The system.
    shapes : array_like, shape (ndof,) or (ndof, k)
        Columns in the paper's coordinates (``theta_0`` first for the cart), e.g.
        the ``shapes`` of :class:`pendpaper.modal.Modes`.

    Returns
    -------
    ndarray, shape like ``shapes``
        ``x_0`` (the cart, cart pivot only), then ``x_i = x_0 + sum_{j<=i} l_j theta_j``.
    """
    q = np.asarray(shapes, dtype=float)
    if q.shape[:1] != (chain.ndof,) or q.ndim > 2:
        raise ValueError(f"shapes must have shape ({chain.ndof},) or ({chain.ndof}, k), got {q.shape}")
    columns = q.reshape(chain.ndof, -1)
    bobs = relative_positions(chain.lengths, columns[-chain.n :])
    if chain.pivot == "cart":
        bobs = np.concatenate((columns[:1], columns[:1] + bobs))
    return bobs.reshape(q.shape)
