"""Every mode's quality factor from the complex eigenvalues of the damped chain (see :func:`quality_factors`)."""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from .._namespace import set_module
from ..model import Chain
from ._damping import Anelastic, Damping, Structural
from ._dynamics import driven, dynamics
from ._suspension import Suspension


def _dense(band: NDArray[np.complex128], bands: int) -> NDArray[np.complex128]:
    """The bobs' block ``Z[1:, 1:]`` of a band-stored ``Z``, as a dense matrix."""
    size = band.shape[1]
    z = np.zeros((size, size), dtype=complex)
    for r in range(size):
        for c in range(max(0, r - bands), min(size, r + bands + 1)):
            z[r, c] = band[bands + r - c, c]
    return z[1:, 1:]


def _mass(chain: Chain, masses: NDArray[np.float64], cart: float) -> NDArray[np.float64]:
    """The bobs' mass matrix in their positions relative to the pivot's frame (reduced units).

    On a fixed or tilting pivot ``diag(m)``.  On a cart the free translation is eliminated: with no net momentum
    the cart moves as ``u_0 = -sum m_j q_j / M`` (``q_j = u_j - u_0``, ``M`` the whole system's mass) and the
    kinetic energy is ``q'^T (diag(m) - m m^T / M) q' / 2``; every element acts on relative motion, so the
    stiffness and the damping are the bobs' block of ``Z`` in ``q``.  The diagonal ``m_j (M - m_j) / M`` is
    formed from the other masses' sum, without cancellation.
    """
    if chain.pivot != "cart":
        return np.diag(masses)
    above = np.concatenate(([0.0], np.cumsum(masses)[:-1]))
    below = np.concatenate((np.cumsum(masses[::-1])[::-1][1:], [0.0]))
    others = cart + above + below  # M - m_j
    total = cart + np.sum(masses)
    mass = -np.outer(masses, masses) / total
    np.fill_diagonal(mass, masses * others / total)
    return mass


@set_module("pendpaper.response")
def quality_factors(chain: Chain, damping: Damping) -> NDArray[np.float64]:
    r"""The quality factor :math:`Q` of every mode of the damped chain, lowest mode first.

    *Viscous damping* (:class:`ViscousLinks`, :class:`Dashpots`): the free motion
    :math:`M \ddot x + C \dot x + K x = 0` has the eigenvalues :math:`\lambda` of the first-order system
    :math:`(\lambda^2 M + \lambda C + K)\, x = 0`, one pair
    :math:`\lambda = -\zeta \omega_r \pm i \omega_r \sqrt{1 - \zeta^2}` per mode, and

    .. math::

        Q = \frac{|\operatorname{Im} \lambda|}{2\, |\operatorname{Re} \lambda|} = \frac{\sqrt{1 - \zeta^2}}{2 \zeta},

    :math:`1 / (2 \zeta)` for light damping (the resonance's width: :math:`Q` is the peak
    frequency over the half-power bandwidth to first order).  *Structural damping*
    (:class:`Structural`): the complex eigenvalues :math:`\omega^2` of :math:`(K_c, M)`, :math:`K_c`
    the stiffness with every link's (and hinge's) loss, give

    .. math::

        Q = \frac{\operatorname{Re}(\omega^2)}{\operatorname{Im}(\omega^2)},

    exactly :math:`1 / \eta` for every mode when one ``eta`` serves every link
    (:math:`K_c = (1 + i \eta) K`), and a weighted mean of the links' :math:`1 / \eta_j` otherwise: a mode's
    loss is that of the links whose springs store its energy.  A lossless mode has :math:`Q = \infty`.

    Parameters
    ----------
    chain : Chain
        Any chain: a ``"fixed"``, ``"tilt"`` or ``"cart"`` pivot.
    damping : ViscousLinks, Structural or Dashpots
        The damping model.

    Returns
    -------
    ndarray, shape (n,)
        The ``n`` oscillating modes in ascending order of :math:`|\lambda|` (of :math:`\operatorname{Re} \omega^2`
        for structural damping).  A cart chain's free translation (its mode at frequency 0, which
        no element stretches: undamped and not oscillating, so without a ``Q``) is left out:
        its ``Q`` are aligned with ``pp.modal.natural_frequencies(chain)[1:]``, found with the
        translation eliminated (the cart moving so that the system's momentum stays zero).

    Raises
    ------
    ValueError
        For a bad damping model, or damping so heavy that a mode is overdamped (its
        eigenvalues real: no ``Q``).

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> pp.response.quality_factors(pp.Chain.uniform(3, "fixed"), pp.response.Structural(1e-3)).round(6)
    array([1000., 1000., 1000.])
    >>> one = pp.Chain.fixed([2.0], [0.5])  # k = m g / l = 39.24 N/m; Q = sqrt(4 m k - c^2) / (2 c)
    >>> q = pp.response.quality_factors(one, pp.response.Dashpots(0.1))
    >>> f"{q[0]:.6f}", f"{np.sqrt(4 * 2 * 39.24 - 0.01) / 0.2:.6f}"
    ('88.587527', '88.587527')
    >>> cart = pp.Chain.cart([2.0], [0.5], cart_mass=6.0)  # reduced mass m m_0 / (m + m_0) = 1.5 kg
    >>> q = pp.response.quality_factors(cart, pp.response.Dashpots(0.1))
    >>> f"{q[0]:.6f}", f"{np.sqrt(4 * 1.5 * 39.24 - 0.01) / 0.2:.6f}"
    ('76.718642', '76.718642')
    """
    driven(chain, damping, None, ("fixed", "tilt", "cart"), "quality factors")
    if isinstance(damping, (Anelastic, Suspension)):
        raise ValueError(f"damping must not depend on frequency for quality factors (a ViscousLinks, Structural or "
                         f"Dashpots model), got {damping!r}: evaluate its loss at the mode's frequency, "
                         f"Structural(loss.loss(omega, n)[0])")
    units = dynamics(chain, np.zeros(1), Structural(0.0)).units
    masses = np.ldexp(chain.masses, -int(units.mass[0]))
    mass = _mass(chain, masses, float(np.ldexp(chain.cart_mass or 0.0, -int(units.mass[0]))))
    if isinstance(damping, Structural):
        if damping.uniform():
            eta = float(np.asarray(damping.eta).flat[0])
            return np.full(chain.n, np.inf if eta == 0 else 1 / eta)
        d = dynamics(chain, np.zeros(1), damping)
        w2 = scipy.linalg.eigvals(_dense(d.band[0], d.bands), mass.astype(complex))
        w2 = w2[np.argsort(w2.real)]
        with np.errstate(divide="ignore"):
            return np.where(w2.imag > 0, w2.real / np.where(w2.imag > 0, w2.imag, 1.0), np.inf)
    time = int(units.time[0])
    d = dynamics(chain, np.array([0.0, np.ldexp(1.0, time)]), damping)  # omega = 0 and omega = 1 in reduced units
    k, c = _dense(d.band[0], d.bands).real, _dense(d.band[1], d.bands).imag
    if not np.any(c):
        return np.full(chain.n, np.inf)
    n = chain.n
    if chain.pivot == "cart":
        k, c = np.linalg.solve(mass, k), np.linalg.solve(mass, c)
    else:
        k, c = k / masses[:, None], c / masses[:, None]
    first_order = np.block([[np.zeros((n, n)), np.eye(n)], [-k, -c]])
    lam = scipy.linalg.eigvals(first_order)
    upper = lam[lam.imag > 0]
    if upper.size != n:
        raise ValueError(f"damping must leave every mode underdamped for a quality factor, got {damping!r}: "
                         f"{n - upper.size} of the {n} modes of this chain are overdamped")
    upper = upper[np.argsort(np.abs(upper))]
    return np.abs(upper.imag) / (2 * np.abs(upper.real))
