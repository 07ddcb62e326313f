r"""The chain as a line of masses and springs, in horizontal positions with the pivot included.

Write ``u_0`` for the horizontal position of the pivot (the cart, or the point of
suspension of a fixed or tilting pivot) and ``u_i = x_i`` for bob ``i``.  To first
order the link angles are :math:`\theta_j = (u_j - u_{j-1}) / l_j` (the matrix ``G`` of
:func:`link_angles`), so the paper's energies (eqs. 40, 44-45, 77-78) become

* kinetic ``sum m_i u_i'^2 / 2`` (plus ``m_0 u_0'^2 / 2`` for a cart): a diagonal mass;
* potential ``theta^T K_theta theta / 2 = u^T (G^T K_theta G) u / 2``: link ``j`` is a
  spring ``g T_j / l_j`` between ``u_{j-1}`` and ``u_j``, and the hinge springs of a
  tilting pivot add a second band.

Keeping the pivot's position as coordinate 0 -- free for the cart, prescribed for a
fixed or tilting pivot -- is what a forced response needs (:mod:`pendpaper.response`):
the column of ``K`` at ``u_0`` is how ground motion enters.  The batched, factored
forms the solvers use are in :mod:`pendpaper.modal._forms`.

:func:`bob_positions` gives the exact (nonlinear) positions of the bobs at any angles, eqs. (21), (60).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import last_axis, real_array

if TYPE_CHECKING:
    from ._chain import Chain

Array = NDArray[np.float64]


@set_module("pendpaper.model")
def relative_positions(lengths: ArrayLike, theta: ArrayLike) -> Array:
    r"""Bob positions relative to the pivot, to first order: :math:`u_i - u_0 = \sum_{j \le i} l_j \theta_j`.

    Parameters
    ----------
    lengths : array_like, shape (n,)
        The link lengths, m, top first.
    theta : array_like, shape (n, k)
        Link angles in rad, one configuration per column (e.g. the angle rows of mode shapes).

    Returns
    -------
    ndarray, shape (n, k)
        Row ``i`` is bob ``i + 1``'s horizontal offset from the pivot, m.  The entries are not checked to be
        finite (this is the solvers' inner loop): a NaN in gives a NaN out.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.relative_positions([1.0, 2.0], [[0.1], [0.2]])
    array([[0.1],
           [0.5]])
    """
    lengths, theta = real_array("lengths", lengths), real_array("theta", theta)
    if lengths.ndim != 1 or theta.ndim != 2 or theta.shape[0] != lengths.size:
        raise ValueError(f"theta must have shape ({lengths.size}, k) for {lengths.size} lengths, got shape "
                         f"{theta.shape}")
    return np.cumsum(lengths[:, None] * theta, axis=0)


class MassSpringLine(NamedTuple):
    r"""Mass and stiffness of a chain in the horizontal positions :math:`u_0` (pivot), :math:`u_1 \ldots u_n`: what
    :func:`mass_spring_line` returns.

    Attributes
    ----------
    masses : ndarray, shape (n + 1,)
        The diagonal of the mass matrix: the cart mass (0 for a fixed or tilting
        pivot, whose position is not a degree of freedom), then :math:`m_1 \ldots m_n`.
    stiffness : ndarray, shape (n + 1, n + 1)
        Symmetric and banded; it annihilates a rigid translation :math:`u_0 = \ldots = u_n`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> line = pp.model.mass_spring_line(pp.Chain.uniform(1, "cart", cart_mass=3.0))
    >>> line.masses, line.stiffness.shape
    (array([3., 1.]), (2, 2))
    """

    masses: NDArray[np.float64]
    stiffness: NDArray[np.float64]


def link_angles(chain: Chain) -> NDArray[np.float64]:
    r"""The ``n x (n + 1)`` matrix ``G`` with ``theta = G u``: :math:`\theta_j = (u_j - u_{j-1}) / l_j`."""
    n = chain.n
    g = np.zeros((n, n + 1))
    idx = np.arange(n)
    g[idx, idx] = -1.0 / chain.lengths
    g[idx, idx + 1] = 1.0 / chain.lengths
    return g


@set_module("pendpaper.model")
def mass_spring_line(chain: Chain) -> MassSpringLine:
    r"""The chain's mass and stiffness in horizontal positions, pivot first; see :class:`MassSpringLine`.

    To first order the link angles are ``theta = G u``, :math:`\theta_j = (u_j - u_{j-1}) / l_j`; the stiffness is
    :math:`G^T K_\theta G`, with ``K_theta`` the angle block of ``chain.stiffness_matrix()``.

    Parameters
    ----------
    chain : Chain
        The system.

    Returns
    -------
    MassSpringLine
        The diagonal mass (the pivot's entry the cart mass, or 0) and the banded stiffness, ``n + 1`` rows.

    Examples
    --------
    >>> import pendpaper as pp
    >>> line = pp.model.mass_spring_line(pp.Chain.uniform(2, "fixed"))
    >>> line.masses.tolist(), (line.stiffness / 9.81).round(6).tolist()
    ([0.0, 1.0, 1.0], [[2.0, -2.0, 0.0], [-2.0, 3.0, -1.0], [0.0, -1.0, 1.0]])
    """
    g = link_angles(check_chain("chain", chain))
    k_theta = chain.stiffness_matrix()[-chain.n :, -chain.n :]
    masses = np.concatenate(([chain.cart_mass or 0.0], chain.masses))
    return MassSpringLine(masses, g.T @ k_theta @ g)


@set_module("pendpaper.model")
def dof_masses(chain: Chain) -> NDArray[np.float64]:
    """The masses of the degrees of freedom in horizontal positions: the cart (cart pivot only), then the bobs.

    The diagonal mass matrix of :func:`horizontal_displacements`' coordinates, so that, for instance,
    ``dof_masses(chain) @ horizontal_displacements(chain, shapes)`` is each shape's horizontal momentum.

    Parameters
    ----------
    chain : Chain
        The system.

    Returns
    -------
    ndarray, shape (ndof,)
        kg.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.dof_masses(pp.Chain.cart([1.0, 2.0], [1.0, 1.0], cart_mass=5.0))
    array([5., 1., 2.])
    """
    return mass_spring_line(chain).masses[-chain.ndof :]


@set_module("pendpaper.model")
def horizontal_displacements(chain: Chain, shapes: ArrayLike) -> NDArray[np.float64]:
    r"""Horizontal displacements of the degrees of freedom, for shapes given in the paper's coordinates.

    Parameters
    ----------
    chain : Chain
        The system.
    shapes : array_like, shape (ndof,) or (ndof, k)
        Columns in the paper's coordinates (:math:`\theta_0` first for the cart), e.g.
        the ``shapes`` of :class:`pendpaper.modal.Modes`.

    Returns
    -------
    ndarray, shape like ``shapes``
        ``x_0`` (the cart, cart pivot only), then :math:`x_i = x_0 + \sum_{j \le i} l_j \theta_j`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.horizontal_displacements(pp.Chain.uniform(2, "fixed"), [0.1, 0.2]).round(3)
    array([0.1, 0.3])
    """
    check_chain("chain", chain)
    q = real_array("shapes", shapes)
    if q.shape[:1] != (chain.ndof,) or q.ndim > 2:
        raise ValueError(f"shapes must have shape ({chain.ndof},) or ({chain.ndof}, k), got {q.shape}")
    columns = q.reshape(chain.ndof, -1)
    bobs = relative_positions(chain.lengths, columns[-chain.n :])
    if chain.pivot == "cart":
        bobs = np.concatenate((columns[:1], columns[:1] + bobs))
    return bobs.reshape(q.shape)


@set_module("pendpaper.model")
def bob_positions(chain: Chain, q: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Horizontal and vertical positions of the pivot and the bobs at the angles ``q``, exactly (eqs. 21, 60).

    Parameters
    ----------
    chain : Chain
        The system.
    q : array_like, shape (..., ndof)
        Configurations in the paper's coordinates: the cart position :math:`\theta_0` in m first (cart pivot), then
        the link angles in rad from the downward vertical (a mode shape, or a simulated trajectory's ``q``).

    Returns
    -------
    x, y : ndarray, shape (..., n + 1)
        Point 0 is the pivot (the cart's position for the cart pivot), points ``1 ... n`` the bobs, in m;
        ``y`` is negative below the pivot.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> x, y = pp.model.bob_positions(pp.Chain.uniform(2, "fixed"), [0.0, np.pi / 2])  # the lower link level
    >>> x.round(6).tolist(), y.round(6).tolist()
    ([0.0, 0.0, 1.0], [0.0, -1.0, -1.0])
    """
    check_chain("chain", chain)
    q = last_axis("q", q, chain.ndof, f"ndof = {chain.ndof}")
    cart = int(chain.pivot == "cart")
    theta = q[..., cart:]
    x0 = q[..., :1] if cart else np.zeros((*q.shape[:-1], 1))
    x = np.concatenate((x0, x0 + np.cumsum(chain.lengths * np.sin(theta), axis=-1)), axis=-1)
    y = np.concatenate((np.zeros_like(x0), -np.cumsum(chain.lengths * np.cos(theta), axis=-1)), axis=-1)
    return x, y
