r"""The linearized mass and stiffness matrices in the paper's coordinates.

Coordinates are the link angles :math:`\theta_1 \ldots \theta_n` from the downward
vertical, preceded by the cart displacement :math:`\theta_0` for the cart pivot (the
paper's eq. 40 ordering).  With :math:`T_j = m_j + \ldots + m_n` the mass hanging from
link ``j``:

* mass, eqs. (40), (45), (78): :math:`M_{ij} = l_i l_j T_{\max(i,j)}`, and for the
  cart :math:`M_{00} = m_0 + \sum m`, ``M_0j = l_j T_j``;
* gravity stiffness, eq. (44): ``K_{jj} = g l_j T_j`` (zero for :math:`\theta_0`);
* hinge springs, eq. (77): ``k_r1 theta_1^2 / 2 + sum_i k_ri (theta_i - theta_{i-1})^2 / 2``.

For the tilt pivot these are the matrices at zero tilt: the tilt angle alpha is
a prescribed motion of the platform, not a degree of freedom, so it drops out of
M and K (it enters only as a forcing term).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import integer

if TYPE_CHECKING:
    from ._chain import Chain


@set_module("pendpaper.model")
def hinge_difference(n: int) -> NDArray[np.float64]:
    r"""The ``n x n`` matrix ``D`` with :math:`(D\theta)_1 = \theta_1`, :math:`(D\theta)_i = \theta_i - \theta_{i-1}`.

    ``D theta`` are the angles across the hinges of a tilting pivot at zero tilt (hinge 1 joins the top link
    to the platform), so the hinge springs store
    :math:`\tfrac12 (D\theta)^T \operatorname{diag}(k_r) (D\theta)` (eq. 77).

    Parameters
    ----------
    n : int
        The number of links, >= 1.

    Returns
    -------
    ndarray, shape (n, n)
        Lower bidiagonal: 1 on the diagonal, -1 below it.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.hinge_difference(3)
    array([[ 1.,  0.,  0.],
           [-1.,  1.,  0.],
           [ 0., -1.,  1.]])
    """
    n = integer("n", n, low=1)
    return np.eye(n) - np.eye(n, k=-1)


@set_module("pendpaper.model")
def angle_mass_matrix(chain: Chain) -> NDArray[np.float64]:
    r"""The linearized mass matrix over the link angles only: :math:`M_{ij} = l_i l_j T_{\max(i,j)}` (eq. 78).

    :math:`T_j = m_j + \ldots + m_n` is the mass hanging from link ``j``.  For a fixed or tilting pivot it is
    ``chain.mass_matrix()``; for the cart it is that matrix without the cart's row and column.

    Parameters
    ----------
    chain : Chain
        The system.

    Returns
    -------
    ndarray, shape (n, n)
        Symmetric positive definite, kg m².

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.angle_mass_matrix(pp.Chain.cart([1.0, 1.0], [1.0, 2.0], cart_mass=1.0))
    array([[2., 2.],
           [2., 4.]])
    """
    check_chain("chain", chain)
    idx = np.arange(chain.n)
    tail = chain.hanging_mass[np.maximum.outer(idx, idx)]
    return np.outer(chain.lengths, chain.lengths) * tail


def mass_matrix(chain: Chain) -> NDArray[np.float64]:
    r"""The paper's linearized mass matrix (eqs. 40, 45 for the cart; 78 otherwise).

    Returns
    -------
    ndarray, shape (ndof, ndof)
        Symmetric positive definite; :math:`\theta_0` first for the cart pivot.
    """
    m_theta = angle_mass_matrix(chain)
    if chain.pivot != "cart":
        return m_theta
    assert chain.cart_mass is not None
    coupling = chain.lengths * chain.hanging_mass
    out = np.empty((chain.n + 1, chain.n + 1))
    out[0, 0] = chain.cart_mass + chain.total_mass
    out[0, 1:] = out[1:, 0] = coupling
    out[1:, 1:] = m_theta
    return out


@set_module("pendpaper.model")
def gravity_stiffness(chain: Chain) -> NDArray[np.float64]:
    """:math:`g l_j T_j`: the gravity stiffness of each link angle, the diagonal of eq. (44).

    Parameters
    ----------
    chain : Chain
        The system.

    Returns
    -------
    ndarray, shape (n,)
        N m/rad, top link first.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.gravity_stiffness(pp.Chain.fixed([1.0, 1.0], [1.0, 1.0], g=10.0))
    array([20., 10.])
    """
    check_chain("chain", chain)
    return chain.g * chain.lengths * chain.hanging_mass


@set_module("pendpaper.model")
def hinge_stiffness(chain: Chain) -> NDArray[np.float64] | None:
    r"""The hinge springs' stiffness over the link angles: :math:`D^T \operatorname{diag}(k_r)\, D` (eq. 77; ``D``:
    :func:`hinge_difference`).

    Parameters
    ----------
    chain : Chain
        The system.

    Returns
    -------
    ndarray, shape (n, n), or None
        Symmetric tridiagonal, N m/rad; None for a chain without hinges (a fixed or cart pivot).

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.model.hinge_stiffness(pp.Chain.tilt([1.0, 1.0], [1.0, 1.0], stiffness=[3.0, 2.0]))
    array([[ 5., -2.],
           [-2.,  2.]])
    >>> pp.model.hinge_stiffness(pp.Chain.uniform(2, "fixed")) is None
    True
    """
    if check_chain("chain", chain).stiffness is None:
        return None
    d = hinge_difference(chain.n)
    return d.T @ (chain.stiffness[:, None] * d)


def stiffness_matrix(chain: Chain) -> NDArray[np.float64]:
    """The paper's linearized stiffness matrix (eqs. 40, 44 for the cart; 77 for tilt).

    Returns
    -------
    ndarray, shape (ndof, ndof)
        Symmetric positive semidefinite (singular for the cart: the rigid-body mode).
    """
    k_theta = np.diag(gravity_stiffness(chain))
    hinges = hinge_stiffness(chain)
    if hinges is not None:
        k_theta = k_theta + hinges
    if chain.pivot != "cart":
        return k_theta
    out = np.zeros((chain.n + 1, chain.n + 1))
    out[1:, 1:] = k_theta
    return out
