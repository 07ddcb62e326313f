r"""The chain without hinges as a ladder: the continued fraction of its dynamic stiffness, relatively accurate.

On a fixed pivot or a cart (no hinges) :math:`Z` is tridiagonal: link :math:`j` is the complex
spring :math:`a_j k_j` between :math:`u_{j-1}` and :math:`u_j`.  Seen from bob :math:`j`, everything
below it is one complex spring; eliminating from the bottom up, with :math:`E_j = \omega^2 e_j`,

.. math::

    e_n = -m_n, \qquad
    e_j = \frac{a_{j+1} k_{j+1}\, e_{j+1}}{a_{j+1} k_{j+1} + \omega^2 e_{j+1}} - m_j,

and bob :math:`j` follows the one above it as :math:`x_j = \rho_j x_{j-1}`,

.. math::

    \rho_j = \frac{a_j k_j}{a_j k_j + \omega^2 e_j}, \qquad
    1 - \rho_j = \frac{\omega^2 e_j}{a_j k_j + \omega^2 e_j}.

Below the first resonance every :math:`e_j` is negative and every denominator positive,
far above the last one the :math:`-m` terms dominate: in neither is anything cancelled, so
:math:`H_b = \rho_1 \cdots \rho_b` and :math:`1 - H_b = \sum_{i \le b} (1 - \rho_i)\, \rho_1 \cdots \rho_{i-1}`
keep their relative accuracy -- the second without subtracting :math:`H_b` from 1.  Against a
40-digit solve this is about 50 times closer than the banded LU in the sensor's
:math:`1 - H` between the resonances.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ._dynamics import Dynamics

LADDER_MAX_LINKS = 4096
"""Chains without hinges up to this many links use the continued fraction (a loop over the links); longer ones
the banded LU (a loop over the frequencies)."""


def ladder(d: Dynamics, masses: NDArray[np.float64], w: NDArray[np.float64]
           ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """``rho`` and ``(1 - rho) / omega^2``, shape ``(len(w), n)``, for reduced ``masses`` and angular ``w``."""
    spring = d.spring  # a_j k_j, (omega, n)
    n = spring.shape[1]
    with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
        w2 = w**2
        # above omega = 1 (reduced units) the same fractions divided through by omega^2, so that nothing
        # overflows far above the resonances (where omega^2 itself may): k -> a k / omega^2, omega^2 -> 1
        big = (w2 > 1)[:, None]
        inverse = np.where(big, 1 / np.where(big[:, 0], w2, 1.0)[:, None], 1.0)
        springs = np.where(big, spring.real * inverse + 1j * (spring.imag * inverse), spring)
        w2s = np.where(big, 1.0, w2[:, None])
        e = np.empty(spring.shape, dtype=complex)
        e[:, -1] = -masses[-1]
        for j in range(n - 2, -1, -1):
            below = springs[:, j + 1]
            e[:, j] = below * e[:, j + 1] / (below + w2s[:, 0] * e[:, j + 1]) - masses[j]
        denominator = springs + w2s * e
        return springs / denominator, e * inverse / denominator


def follows(rho: NDArray[np.complex128], lag: NDArray[np.complex128], w: NDArray[np.float64], bob: int
            ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """``H_b = x_b / x_0`` and ``(1 - H_b) / omega^2`` from the ladder, for bob ``b`` (1-based)."""
    partial = np.cumprod(rho[:, :bob], axis=1)
    before = np.concatenate((np.ones((rho.shape[0], 1)), partial[:, :-1]), axis=1)
    return partial[:, -1], np.sum(lag[:, :bob] * before, axis=1)
