r"""The linearized chain on a vertically driven pivot: ``M q'' + (K_h + s (1 + y0''/g) K_g) q = 0``.

The pivot moves as ``y0(t) = a cos(Omega t)``.  In the pivot's frame gravity is ``g + y0''(t)``, which scales
the gravity stiffness ``K_g = diag(g l_j T_j)`` of the link angles and leaves the hinge springs ``K_h`` (tilt
pivot) alone.  ``s = +1`` about the hanging state and ``s = -1`` about the upright one (every link above
the pivot, the angles from the upward vertical, positive on the side of ``+x`` as in the hanging chain: the
paper's ``theta_j = pi - phi_j``), where the mass matrix is the same and gravity's stiffness changes sign.

For a cart the cart's own equation has no stiffness and no drive, so :math:`\theta_0` is eliminated: with the
cart's momentum zero, ``theta_0'' = -(c . theta'') / M_00`` (``c_j = M_0j = l_j T_j``) and the link angles
keep the mass matrix ``M_theta - c c^T / M_00``, the Schur complement; the cart's rigid-body pair of
multipliers (+1, +1: a drift at constant momentum) is left out.

With ``M = L L^T`` (Cholesky) and ``x = L^T q``, in the drive's phase ``tau = Omega t`` the chain is the
Hill equation

    x'' + (P0 - P1 cos tau) x = 0,   P0 = (A_h + s A_g) / Omega^2,   P1 = s (a / g) A_g,

with ``A_h = L^-1 K_h L^-T`` and ``A_g = L^-1 K_g L^-T`` symmetric: the system :mod:`._floquet` solves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ..model import Chain, gravity_stiffness, hinge_stiffness


@dataclass(frozen=True, eq=False)
class Linear:
    """The chain's linearized parts in the link angles, the cart eliminated, and their congruent forms.

    Attributes
    ----------
    mass : ndarray, shape (n, n)
        The angle mass matrix (the Schur complement for a cart).
    hinge : ndarray, shape (n, n)
        The hinge springs' stiffness ``K_h`` (zero but for the tilt pivot), N m/rad.
    gravity : ndarray, shape (n,)
        :math:`g l_j T_j`, the gravity stiffness of each angle at rest, N m/rad.
    a_hinge, a_gravity : ndarray, shape (n, n)
        ``L^-1 K_h L^-T`` and ``L^-1 K_g L^-T`` (``M = L L^T``), s^-2.
    g : float
        Gravity, m/s².
    """

    mass: NDArray[np.float64]
    hinge: NDArray[np.float64]
    gravity: NDArray[np.float64]
    a_hinge: NDArray[np.float64]
    a_gravity: NDArray[np.float64]
    g: float

    @property
    def n(self) -> int:
        """The number of link angles."""
        return self.gravity.size

    def stiffness(self, upright: bool) -> NDArray[np.float64]:
        """``A_h + s A_g`` (``s = -1`` upright): the congruent stiffness without the drive, s^-2."""
        return self.a_hinge - self.a_gravity if upright else self.a_hinge + self.a_gravity

    def hanging_frequencies(self) -> NDArray[np.float64]:
        """The hanging chain's natural frequencies without the drive (the cart's 0 left out), rad/s, ascending."""
        return np.sqrt(np.clip(np.linalg.eigvalsh(self.stiffness(False)), 0.0, None))

    def hill(self, amplitude: NDArray[np.float64], frequency: NDArray[np.float64],
             upright: bool) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``P0`` and ``P1`` for every pair of ``amplitude`` (m) and ``frequency`` (rad/s), shape ``(n, n, B)``."""
        sign = -1.0 if upright else 1.0
        p0 = self.stiffness(upright)[:, :, None] / frequency**2
        p1 = sign * self.a_gravity[:, :, None] * (amplitude / self.g)
        return p0, np.broadcast_to(p1, p0.shape)

    def kapitza(self, amplitude: float) -> float:
        """The averaged (Kapitza) threshold of the upright chain, rad/s: the smallest drive frequency at which
        ``A_h - A_g + (a Omega / g)^2 A_g^2 / 2`` is positive definite; 0 when the hinges alone hold it up."""
        softening = self.a_gravity - self.a_hinge
        curvature = self.a_gravity @ self.a_gravity / (2.0 * self.g**2)
        s = scipy.linalg.eigh(softening, curvature, eigvals_only=True)
        return float(np.sqrt(s[-1]) / amplitude) if s[-1] > 0 else 0.0


def linear(chain: Chain) -> Linear:
    """The :class:`Linear` parts of ``chain`` (any pivot), from the paper's matrices."""
    mass = chain.mass_matrix()
    if chain.pivot == "cart":
        coupling = mass[0, 1:]
        mass = mass[1:, 1:] - np.outer(coupling, coupling) / mass[0, 0]
    gravity = gravity_stiffness(chain)
    hinge = hinge_stiffness(chain)
    hinge = np.zeros((chain.n, chain.n)) if hinge is None else hinge
    lower = np.linalg.cholesky(mass)

    def congruent(k: NDArray[np.float64]) -> NDArray[np.float64]:
        half = scipy.linalg.solve_triangular(lower, k, lower=True)
        out = scipy.linalg.solve_triangular(lower, half.T, lower=True)
        return (out + out.T) / 2.0

    return Linear(mass, hinge, gravity, congruent(hinge), congruent(np.diag(gravity)), float(chain.g))
