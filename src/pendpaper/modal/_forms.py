r"""The linearized chain in bob-position coordinates, where its structure shows.

The paper writes the linearized equations in the link angles ``theta``: there the
stiffness is diagonal (tridiagonal with hinge springs) and the mass matrix dense.
In the horizontal bob positions :math:`u_i = x_i` (:math:`u_0` the cart) it is the other
way round, and both matrices become sparse:

* kinetic energy :math:`\tfrac12 \sum_i m_i \dot u_i^2`: the mass matrix is diagonal;
* link ``j`` (length :math:`l_j`, carrying the weight :math:`g T_j` of the bobs below it)
  acts as a horizontal spring of stiffness :math:`d_j = g T_j / l_j` between
  ``u_{j-1}`` and :math:`u_j`, since :math:`\theta_j = (u_j - u_{j-1}) / l_j`;
* a hinge spring :math:`\tfrac12 k_{rj} (\theta_j - \theta_{j-1})^2` (tilt pivot) couples
  :math:`u_{j-2}, u_{j-1}, u_j`.

So :math:`K = B^T \operatorname{diag}(d)\, B` with ``B`` the (bidiagonal) difference matrix, and the
natural frequencies of a fixed or cart chain are the singular values of the
bidiagonal :math:`C = \operatorname{diag}(d)^{1/2} B M^{-1/2}`; with hinges :math:`M^{-1/2} K M^{-1/2}`
is pentadiagonal.

Every function here works on :class:`~pendpaper.model.ChainArrays`, whose parameter arrays carry
a leading batch axis (one row per parameter point), so a parameter sweep builds
all its factors at once.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
import scipy.linalg.lapack as lapack
from numpy.typing import NDArray

from ..model import Chain, ChainArrays, relative_positions

Array = NDArray[np.float64]


def link_springs(arrays: ChainArrays) -> Array:
    """:math:`d_j = g T_j / l_j`: the horizontal stiffness of link ``j``, shape (p, n)."""
    return arrays.g[:, None] * arrays.hanging_mass / arrays.lengths


def _link_edges(arrays: ChainArrays) -> Array:
    """``-sqrt(d_j / m_{j-1}), sqrt(d_j / m_j)`` interleaved, link by link, shape (p, 2n); ``m_0`` the cart.

    For a fixed pivot (an immovable :math:`u_0`) the first entry is 0.
    """
    d, m = link_springs(arrays), arrays.masses
    cart = np.full((m.shape[0], 1), np.inf) if arrays.cart_mass is None else arrays.cart_mass[:, None]
    edges = np.empty((m.shape[0], 2 * m.shape[1]))
    edges[:, 0::2] = -np.sqrt(d / np.concatenate((cart, m[:, :-1]), axis=1))
    edges[:, 1::2] = np.sqrt(d / m)
    return edges


def golub_kahan_path(arrays: ChainArrays) -> Array:
    r"""Off-diagonal of the Golub-Kahan form of :math:`C = \operatorname{diag}(d)^{1/2} B M^{-1/2}`.

    The symmetric tridiagonal :math:`\begin{pmatrix} 0 & C \\ C^T & 0 \end{pmatrix}`, with its rows and columns
    interleaved along the chain, has zero diagonal and eigenvalues :math:`\pm\omega`.
    Its vertex order is ``bob 0 (cart), link 1, bob 1, link 2, ..., link n, bob n``
    for the cart (length ``2n`` off-diagonal) and ``link 1, bob 1, ..., link n, bob n``
    otherwise (length ``2n - 1``): link ``j`` couples to bob ``j-1`` with
    :math:`-\sqrt{d_j / m_{j-1}}` and to bob ``j`` with :math:`\sqrt{d_j / m_j}`.

    Returns
    -------
    ndarray, shape (p, 2n) or (p, 2n - 1)
        ``(p, 2n)`` for the cart, ``(p, 2n - 1)`` otherwise.
    """
    edges = _link_edges(arrays)
    return edges if arrays.cart_mass is not None else edges[:, 1:]


def link_gram(arrays: ChainArrays) -> tuple[Array, Array]:
    """The tridiagonal :math:`C C^T` over the links: its eigenvectors are the left singular vectors of ``C``.

    Returns
    -------
    diagonal : ndarray, shape (p, n)
    offdiagonal : ndarray, shape (p, n - 1)
    """
    edges = _link_edges(arrays)
    above, below = edges[:, 0::2], edges[:, 1::2]
    return above**2 + below**2, below[:, :-1] * above[:, 1:]


def bidiagonal(arrays: ChainArrays) -> tuple[Array, Array]:
    """A square upper bidiagonal whose singular values are the natural frequencies.

    Read along the Golub-Kahan path, the weights alternate between the diagonal
    and the super-diagonal.  The cart's path has an even number of weights: a zero
    is appended as the last diagonal entry, which carries the rigid-body mode
    (singular value exactly 0).

    Returns
    -------
    diagonal : ndarray, shape (p, N)
        ``N = n + 1`` for the cart, ``n`` otherwise.
    superdiagonal : ndarray, shape (p, N - 1)
    """
    weights = np.abs(golub_kahan_path(arrays))
    if weights.shape[1] % 2 == 0:
        weights = np.concatenate((weights, np.zeros((weights.shape[0], 1))), axis=1)
    return weights[:, 0::2], weights[:, 1::2]


def _add_gram(band: Array, weights: Array, coefficients: list[Array]) -> None:
    """Add ``sum_j w_j r_j r_j^T`` to ``band`` (lower band storage, (p, bands, n)).

    Row ``r_j`` has ``coefficients[s][:, j]`` at column ``j - s``; columns before the
    first belong to the fixed pivot and are dropped.
    """
    n = weights.shape[1]
    for s, cs in enumerate(coefficients):
        for t in range(s, len(coefficients)):
            band[:, t - s, : n - t] += (weights * cs * coefficients[t])[:, t:]


def hinged_band(arrays: ChainArrays) -> Array:
    r""":math:`M^{-1/2} K M^{-1/2}` of the tilt chain in bob positions: pentadiagonal, lower band storage.

    Gravity contributes :math:`d_j (u_j - u_{j-1})^2` and hinge ``j`` contributes
    :math:`k_{rj} (\theta_j - \theta_{j-1})^2` with :math:`\theta_j = (u_j - u_{j-1}) / l_j` and
    :math:`\theta_0 = 0` (the platform at zero tilt).

    Returns
    -------
    ndarray, shape (p, 3, n)
        ``band[:, q, i]`` is the entry ``(i + q, i)``.
    """
    if arrays.stiffness is None:
        raise ValueError(f"hinged_band needs the tilt pivot, got pivot={arrays.pivot!r}")
    inv_l = 1.0 / arrays.lengths
    inv_l_above = np.concatenate((np.zeros((inv_l.shape[0], 1)), inv_l[:, :-1]), axis=1)
    ones = np.ones_like(inv_l)
    band = np.zeros((inv_l.shape[0], 3, inv_l.shape[1]))
    _add_gram(band, link_springs(arrays), [ones, -ones])
    _add_gram(band, arrays.stiffness, [inv_l, -(inv_l + inv_l_above), inv_l_above])
    root_m = np.sqrt(arrays.masses)
    for q in range(3):
        band[:, q, : band.shape[2] - q] /= root_m[:, q:] * root_m[:, : root_m.shape[1] - q]
    return band


def stiffness_pivots(arrays: ChainArrays) -> Array:
    r"""Pivots :math:`p_j` of :math:`K_\theta = L\,\mathrm{diag}(p)\,L^T`, subtraction-free (:func:`angle_stiffness`).

    :math:`K_\theta = \mathrm{diag}(a) + (\text{hinge Laplacian})`, :math:`a_j = g l_j T_j`, is a diagonally
    dominant M-matrix, and :math:`p_j = s_j + k_{j+1}` with :math:`s_1 = a_1 + k_1` and
    :math:`s_j = a_j + k_j s_{j-1} / (s_{j-1} + k_j)`: sums and ratios of positive
    numbers, so every pivot comes out to ``O(j eps)`` relative, however stiff the
    hinges (LAPACK's ``dpttrf`` subtracts :math:`k_j^2 / p_{j-1}` from ``K_jj``, which
    cancels when a hinge is much stiffer than the links it joins: it can even find
    such a matrix indefinite).  A loop over the links, about 0.1 s for a million.

    Returns
    -------
    ndarray, shape (p, n)
    """
    if arrays.stiffness is None:
        raise ValueError(f"stiffness_pivots needs the tilt pivot, got pivot={arrays.pivot!r}")
    gravity, stiffness = arrays.g[:, None] * arrays.lengths * arrays.hanging_mass, arrays.stiffness
    pivots = np.array([np.fromiter(itertools.accumulate(zip(a[1:].tolist(), k[1:].tolist(), strict=True),
                                                        lambda s, ak: ak[0] + ak[1] * s / (s + ak[1]),
                                                        initial=float(a[0] + k[0])), np.float64, a.size)
                       for a, k in zip(gravity, stiffness, strict=True)]).reshape(gravity.shape)
    pivots[:, :-1] += stiffness[:, 1:]
    return pivots


def hinged_tridiagonal(arrays: ChainArrays) -> tuple[Array, Array, Array]:
    r"""A tridiagonal ``T`` whose singular values are the tilt chain's natural frequencies.

    In the link angles the stiffness is the tridiagonal ``K_theta``
    (:func:`angle_stiffness`), whose Cholesky factor ``R`` (upper bidiagonal, from
    :func:`stiffness_pivots`) gives :math:`K = B^T \operatorname{diag}(1/l)\, R^T R \operatorname{diag}(1/l)\, B` in bob
    positions, ``B`` the difference matrix.  So :math:`M^{-1/2} K M^{-1/2} = T^T T` with
    :math:`T = R \operatorname{diag}(1/l)\, B M^{-1/2}`, the product of an upper and a lower bidiagonal:
    the frequencies are the singular values of ``T``, not the square roots of an
    eigenvalue of its square.  Every entry of ``T`` is a sum of two products of the
    same sign, so it comes out to a few ulps.  Without hinges ``T`` is the fixed
    chain's :math:`C^T`.

    Returns
    -------
    diagonal : ndarray, shape (p, n)
    superdiagonal : ndarray, shape (p, n - 1)
        ``T[j, j + 1]``.
    subdiagonal : ndarray, shape (p, n - 1)
        ``T[j + 1, j]``.
    """
    if arrays.stiffness is None:
        raise ValueError(f"hinged_tridiagonal needs the tilt pivot, got pivot={arrays.pivot!r}")
    pivots = stiffness_pivots(arrays)
    root_p, root_m, lengths = np.sqrt(pivots), np.sqrt(arrays.masses), arrays.lengths
    coupling = arrays.stiffness[:, 1:] / (root_p[:, :-1] * lengths[:, 1:])  # -R[j, j+1] / l_{j+1}
    t_diagonal = root_p / (lengths * root_m)
    t_diagonal[:, :-1] += coupling / root_m[:, :-1]
    return t_diagonal, -coupling / root_m[:, 1:], -root_p[:, 1:] / (lengths[:, 1:] * root_m[:, :-1])


def angle_stiffness(arrays: ChainArrays) -> tuple[Array, Array]:
    """The paper's stiffness over the link angles as a tridiagonal (eqs. 44, 77).

    Returns
    -------
    diagonal : ndarray, shape (p, n)
        :math:`g l_j T_j + k_{rj} + k_{r(j+1)}`.
    offdiagonal : ndarray, shape (p, n - 1)
        :math:`-k_{r(j+1)}` (zero without hinges).
    """
    diagonal = arrays.g[:, None] * arrays.lengths * arrays.hanging_mass
    if arrays.stiffness is None:
        return diagonal, np.zeros((diagonal.shape[0], diagonal.shape[1] - 1))
    k = arrays.stiffness
    diagonal = diagonal + k
    diagonal[:, :-1] += k[:, 1:]
    return diagonal, -k[:, 1:]


class Flexibility(NamedTuple):
    """The inverse of a chain's eigenproblem, for Lanczos (see :func:`flexibility`)."""

    apply: Callable[[Array], Array]
    """``H z`` for ``z`` of shape (n, k)."""
    angles: Callable[[Array], Array]
    r"""``K^{-1} F^T z``: the link angles of the mode ``z`` (times its eigenvalue :math:`1 / \omega^2`)."""


def flexibility(chain: Chain) -> Flexibility:
    r"""The symmetric operator :math:`H = F K^{-1} F^T`, whose eigenvalues are :math:`1 / \omega^2`.

    In the link angles the paper's pencil is :math:`K \theta = \omega^2 M \theta` with
    ``K`` tridiagonal (:func:`angle_stiffness`) and :math:`M = F^T F`,
    :math:`F = \operatorname{diag}(m)^{1/2} S \operatorname{diag}(l)`, ``S`` the running sum from the top (angles to
    bob positions).  ``H`` costs ``O(n)``: two running sums and a tridiagonal solve
    (LAPACK ``dpttrs`` on the pivots of :func:`stiffness_pivots`; a division without hinges).

    For a chain on a pivot that does not move (fixed or tilt): Lanczos serves only
    long tilt chains, and the fixed and cart chains have their own bidiagonal solver.
    """
    if chain.cart_mass is not None:
        raise ValueError(f"chain must hang from a pivot that does not move for its flexibility, got {chain!r}")
    arrays = ChainArrays.from_chain(chain)
    diagonal, offdiagonal = (a[0] for a in angle_stiffness(arrays))
    if offdiagonal.any():
        pivots = stiffness_pivots(arrays)[0]
        multipliers = offdiagonal / pivots[:-1]

        def solve(x: Array) -> Array:
            return lapack.dpttrs(pivots, multipliers, x)[0]
    else:
        def solve(x: Array) -> Array:
            return x / diagonal[:, None]

    root_m, lengths = np.sqrt(chain.masses)[:, None], chain.lengths[:, None]

    def angles(z: Array) -> Array:
        return solve(lengths * np.cumsum((root_m * z)[::-1], axis=0)[::-1])

    def apply(z: Array) -> Array:
        return root_m * relative_positions(chain.lengths, angles(z))

    return Flexibility(apply, angles)
