"""The linearized mass and stiffness matrices in the paper's coordinates.

Coordinates are the link angles ``theta_1 ... theta_n`` from the downward
vertical, preceded by the cart displacement ``theta_0`` for the cart pivot (the
paper's eq. 40 ordering).  With ``T_j = m_j + ... + m_n`` the mass hanging from
link ``j``:

* mass, eqs. (40), (45), (78): ``M_{ij} = l_i l_j T_{max(i,j)}``, and for the
  cart ``M_00 = m_0 + sum m``, ``M_0j = l_j T_j``;
* gravity stiffness, eq. (44): ``K_{jj} = g l_j T_j`` (zero for ``theta_0``);
* hinge springs, eq. (77): ``k_r1 theta_1^2 / 2 + sum_i k_ri (theta_i - theta_{i-1})^2 / 2``.

For the tilt pivot these are the matrices at zero tilt: the tilt angle alpha is
a prescribed motion of the platform, not a degree of freedom, so it drops out of
M and K (it enters only as a forcing term).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from ._chain import Chain


def hinge_difference(n: int) -> NDArray[np.float64]:
    """The ``n x n`` matrix ``D`` with ``(D theta)_1 = theta_1``, ``(D theta)_i = theta_i - theta_{i-1}``."""
    return np.eye(n) - np.eye(n, k=-1)


def angle_mass_matrix(chain: Chain) -> NDArray[np.float64]:
    """``M_{ij} = l_i l_j T_{max(i,j)}`` over the link angles only (eq. 78)."""
    idx = np.arange(chain.n)
    tail = chain.hanging_mass[np.maximum.outer(idx, idx)]
    return np.outer(chain.lengths, chain.lengths) * tail


def mass_matrix(chain: Chain) -> NDArray[np.float64]:
    """The paper's linearized mass matrix (eqs. 40, 45 for the cart; 78 otherwise).

    Returns
    -------
    ndarray, shape (ndof, ndof)
        Symmetric positive definite; ``theta_0`` first for the cart pivot.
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


def gravity_stiffness(chain: Chain) -> NDArray[np.float64]:
    """``g l_j T_j``, the gravity stiffness of each link angle (eq. 44's diagonal), shape ``(n,)``."""
    return chain.g * chain.lengths * chain.hanging_mass


def hinge_stiffness(chain: Chain) -> NDArray[np.float64] | None:
    """``D^T diag(k_r) D`` over the link angles (eq. 77), or None for a chain without hinges."""
    if chain.stiffness is None:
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
