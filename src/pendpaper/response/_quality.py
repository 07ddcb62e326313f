"""Every mode's quality factor from the complex eigenvalues of the damped chain (see :func:`quality_factors`)."""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from .._namespace import set_module
from ..model._chain import Chain
from ._damping import Damping, Structural
from ._dynamics import driven, dynamics


def _dense(band: NDArray[np.complex128], bands: int) -> NDArray[np.complex128]:
    """The bobs' block ``Z[1:, 1:]`` of a band-stored ``Z``, as a dense matrix."""
    size = band.shape[1]
    z = np.zeros((size, size), dtype=complex)
    for r in range(size):
        for c in range(max(0, r - bands), min(size, r + bands + 1)):
            z[r, c] = band[bands + r - c, c]
    return z[1:, 1:]


@set_module("pendpaper.response")
def quality_factors(chain: Chain, damping: Damping) -> NDArray[np.float64]:
    """The quality factor ``Q`` of every mode of the damped chain, lowest mode first.

    *Viscous damping* (:class:`ViscousLinks`, :class:`Dashpots`): the free motion
    ``M x'' + C x' + K x = 0`` has the eigenvalues ``lambda`` of the first-order system
    ``(lambda^2 M + lambda C + K) x = 0``, one pair ``lambda = -zeta omega_r +- i omega_r
    sqrt(1 - zeta^2)`` per mode, and ::

        Q = abs(Im lambda) / (2 abs(Re lambda)) = sqrt(1 - zeta^2) / (2 zeta),

    ``1 / (2 zeta)`` for light damping (the resonance's width: ``Q`` is the peak
    frequency over the half-power bandwidth to first order).  *Structural damping*
    (:class:`Structural`): the complex eigenvalues ``omega^2`` of ``(K_c, M)``, ``K_c``
    the stiffness with every link's (and hinge's) loss, give

        Q = Re(omega^2) / Im(omega^2),

    exactly ``1 / eta`` for every mode when one ``eta`` serves every link (``K_c = (1 + i
    eta) K``), and a weighted mean of the links' ``1 / eta_j`` otherwise: a mode's loss
    is that of the links whose springs store its energy.  A lossless mode has ``Q = inf``.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot.
    damping : ViscousLinks, Structural or Dashpots
        The damping model.

    Returns
    -------
    ndarray, shape (n,)
        The modes in ascending order of ``|lambda|`` (of ``Re omega^2`` for structural damping).

    Raises
    ------
    ValueError
        For a chain with a cart, a bad damping model, or damping so heavy that a mode is
        overdamped (its eigenvalues real: no ``Q``).

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> quality_factors(pp.Chain.uniform(3, "fixed"), Structural(1e-3))
    array([1000., 1000., 1000.])
    >>> one = pp.Chain.fixed([2.0], [0.5])  # k = m g / l = 39.24 N/m; Q = sqrt(4 m k - c^2) / (2 c)
    >>> f"{quality_factors(one, pp.response.Dashpots(0.1))[0]:.6f}", f"{np.sqrt(4 * 2 * 39.24 - 0.01) / 0.2:.6f}"
    ('88.587527', '88.587527')
    """
    driven(chain, damping, None, ("fixed", "tilt"), "quality factors")
    masses = np.ldexp(chain.masses, -int(dynamics(chain, np.zeros(1), Structural(0.0)).units.mass[0]))
    if isinstance(damping, Structural):
        if damping.uniform():
            eta = float(np.asarray(damping.eta).flat[0])
            return np.full(chain.n, np.inf if eta == 0 else 1 / eta)
        d = dynamics(chain, np.zeros(1), damping)
        w2 = scipy.linalg.eigvals(_dense(d.band[0], d.bands), np.diag(masses).astype(complex))
        w2 = w2[np.argsort(w2.real)]
        with np.errstate(divide="ignore"):
            return np.where(w2.imag > 0, w2.real / np.where(w2.imag > 0, w2.imag, 1.0), np.inf)
    time = int(dynamics(chain, np.zeros(1), Structural(0.0)).units.time[0])
    d = dynamics(chain, np.array([0.0, np.ldexp(1.0, time)]), damping)  # omega = 0 and omega = 1 in reduced units
    k, c = _dense(d.band[0], d.bands).real, _dense(d.band[1], d.bands).imag
    if not np.any(c):
        return np.full(chain.n, np.inf)
    n = chain.n
    first_order = np.block([[np.zeros((n, n)), np.eye(n)], [-k / masses[:, None], -c / masses[:, None]]])
    lam = scipy.linalg.eigvals(first_order)
    upper = lam[lam.imag > 0]
    if upper.size != n:
        raise ValueError(f"damping must leave every mode underdamped for a quality factor, got {damping!r}: "
                         f"{n - upper.size} of the {n} modes of this chain are overdamped")
    upper = upper[np.argsort(np.abs(upper))]
    return np.abs(upper.imag) / (2 * np.abs(upper.real))
