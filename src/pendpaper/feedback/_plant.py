r"""The cart chain as a plant: its linear state-space model about the hanging or the upright state.

The state is the paper's coordinates then their rates, ``x = (theta_0, theta_1 ... theta_n, theta_0', ...)``:
the cart's position in m, then each link's angle from the vertical in rad.  About the upright state the angles
are measured from the upward vertical, ``phi_j = pi - theta_j`` (positive on the side of ``+x``, as the hanging
chain's): the mass matrix is then the hanging one and gravity's stiffness changes sign.  The input is the
horizontal force on the cart, N, whose generalized force acts on :math:`\theta_0` alone:

    M x'' + K x = e_0 F,   K = +-diag(0, g l_j T_j)   (+ hanging, - upright).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._namespace import require
from ..model import Chain, gravity_stiffness


def require_control() -> Any:
    """:mod:`control` (python-control), or a ModuleNotFoundError naming the extra that installs it."""
    return require("control", "pendpaper.feedback", "control", package="python-control")


def matrices(chain: Chain, upright: bool) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``M`` and ``K`` of the cart chain about the hanging (``upright=False``) or the upright state."""
    mass = chain.mass_matrix()
    gravity = gravity_stiffness(chain)
    stiffness = np.zeros_like(mass)
    stiffness[np.arange(1, chain.ndof), np.arange(1, chain.ndof)] = -gravity if upright else gravity
    return mass, stiffness


def state_space(chain: Chain, upright: bool) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``A`` and ``B`` of ``x' = A x + B F``, shape ``(2 ndof, 2 ndof)`` and ``(2 ndof, 1)``."""
    mass, stiffness = matrices(chain, upright)
    nd = chain.ndof
    a = np.zeros((2 * nd, 2 * nd))
    a[:nd, nd:] = np.eye(nd)
    a[nd:, :nd] = -np.linalg.solve(mass, stiffness)
    b = np.zeros((2 * nd, 1))
    b[nd:, 0] = np.linalg.solve(mass, np.eye(nd)[:, 0])
    return a, b


def to_state(chain: Chain, y: NDArray[np.float64], upright: bool) -> NDArray[np.float64]:
    """The controller's state from the nonlinear chain's ``y = (q, qdot)`` (:mod:`pendpaper.nonlinear`)."""
    if not upright:
        return y
    nd = chain.ndof
    x = y.copy()
    x[..., 1:nd] = np.pi - y[..., 1:nd]
    x[..., nd + 1:] = -y[..., nd + 1:]
    return x


def from_state(chain: Chain, x: NDArray[np.float64], upright: bool) -> NDArray[np.float64]:
    """The nonlinear chain's ``y = (q, qdot)`` from the controller's state (the inverse of :func:`to_state`)."""
    return to_state(chain, x, upright)  # phi = pi - theta is its own inverse
