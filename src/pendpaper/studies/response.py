"""Forced response with light damping: ground transmissibility and the cart's response to a force.

Everything is written in horizontal positions (:mod:`pendpaper.massspring`): the
mass matrix is diagonal, the stiffness ``K`` couples neighbours only (link ``j`` a
spring ``g T_j / l_j``; the hinges of a tilting pivot add a second band).  At an
angular frequency ``omega`` (rad/s) the dynamic stiffness is

    Z(omega) = s(omega) K - omega^2 M,

where the damping model gives the complex factor ``s``:

* :class:`ViscousLinks` -- a dashpot across every link and hinge, ``c = beta k``,
  i.e. ``C = beta K``: ``s = 1 + i omega beta``.  Damping acts on relative
  motion only, as a real suspension's does; mode ``r`` has damping ratio
  ``beta omega_r / 2``.
* :class:`Structural` -- hysteretic (loss-factor) damping, ``K (1 + i eta)``:
  ``s = 1 + i eta``; every mode has quality factor ``1 / eta``.

Neither couples a bob to the ground directly, so above the resonances a chain of
``n`` links isolates as ``omega^(-2n)`` (structural damping), and viscous link
damping ends that roll-off above ``omega = 1 / beta``.

The dynamic stiffness is assembled in the reduced units of
:func:`pendpaper.positions.reduced_chain` (powers of two: exact), so extreme masses,
lengths or ``g`` do not overflow; a chain beyond the double range, or an ``omega``
at which the response itself overflows, raises a :class:`ValueError`.  A response
that underflows (far above the resonances) is 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import solve_banded

from .._namespace import publish
from .._validation import chain as check_chain
from .._validation import integer, positive
from ..modal import Units, reduced_chain
from ..model import Chain, MassSpringLine, mass_spring_line


@dataclass(frozen=True)
class ViscousLinks:
    """Viscous dashpots in parallel with every link (and hinge) spring: ``C = beta K``.

    Parameters
    ----------
    beta : float
        Seconds, >= 0.  Mode ``r`` gets the damping ratio ``zeta_r = beta omega_r / 2``.
    """

    beta: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "beta", positive("beta", self.beta, allow_zero=True))

    def factor(self, omega: NDArray[np.float64]) -> NDArray[np.complex128]:
        """``s(omega) = 1 + i omega beta``."""
        return 1 + 1j * omega * self.beta


@dataclass(frozen=True)
class Structural:
    """Structural (hysteretic) damping: the stiffness becomes ``K (1 + i eta)``.

    Parameters
    ----------
    eta : float
        Loss factor, >= 0; every mode's quality factor is ``Q = 1 / eta``.
    """

    eta: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "eta", positive("eta", self.eta, allow_zero=True))

    def factor(self, omega: NDArray[np.float64]) -> NDArray[np.complex128]:
        """``s(omega) = 1 + i eta`` at every frequency."""
        return np.full(omega.shape, 1 + 1j * self.eta)


Damping = ViscousLinks | Structural
DAMPING_MODELS = (ViscousLinks, Structural)


def _frequencies(omega: ArrayLike, *, positive: bool) -> NDArray[np.float64]:
    w = np.asarray(omega, dtype=float)
    if w.ndim > 1 or not np.all(np.isfinite(w)) or np.any(w < 0) or (positive and np.any(w == 0)):
        bound = "> 0" if positive else ">= 0"
        raise ValueError(f"omega must be finite angular frequencies {bound} rad/s (scalar or 1-D), got {omega!r}")
    return np.atleast_1d(w)


def _check(chain: Chain, damping: object) -> None:
    check_chain("chain", chain)
    if not isinstance(damping, DAMPING_MODELS):
        raise ValueError(f"damping must be a ViscousLinks or Structural model, got {damping!r}")


def _reduced(chain: Chain, omega: NDArray[np.float64]) -> tuple[MassSpringLine, NDArray[np.float64], Units]:
    """The chain's mass-spring line and ``omega`` in the reduced units of :func:`pendpaper.positions.reduced_chain`.

    There the stiffness is ``2**-(mass + 2 time)`` times the given one, the masses ``2**-mass`` times, and
    ``omega`` is ``2**-time`` times: the dynamic stiffness is scaled by ``2**-(mass + 2 time)`` as a whole,
    which keeps a chain of 1e308 kg bobs or with ``g = 1e308`` in range.
    """
    unit, units = reduced_chain(chain)
    with np.errstate(over="ignore", under="ignore"):
        return mass_spring_line(unit), np.ldexp(omega, -units.time[0]), units


def _finite(response: NDArray[np.complex128], omega: NDArray[np.float64]) -> NDArray[np.complex128]:
    bad = ~np.isfinite(response).reshape(omega.size, -1).all(axis=1)
    if bad.any():
        raise ValueError(f"omega must keep the response within the double range, got {omega[bad][0]!r} rad/s, where "
                         f"it overflows (omega, or omega times the damping, far beyond the chain's frequencies)")
    return response


def _solve(stiffness: NDArray[np.float64], masses: NDArray[np.float64], factor: NDArray[np.complex128],
           omega: NDArray[np.float64], rhs: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Solve ``(s K - omega^2 M) u = rhs`` at every frequency, ``K`` banded; returns ``(len(omega), ndof)``."""
    size = stiffness.shape[0]
    bands = 2 if np.any(np.diag(stiffness, 2)) else 1
    ab = np.zeros((2 * bands + 1, size))
    for d in range(-bands, bands + 1):  # LAPACK band storage: ab[bands + i - j, j] = K[i, j]
        ab[bands - d, max(d, 0) : size + min(d, 0)] = np.diag(stiffness, d)
    out = np.empty((omega.size, size), dtype=complex)
    with np.errstate(over="ignore", invalid="ignore"):  # an overflow is refused by _finite
        for i, (w, s) in enumerate(zip(omega, factor, strict=True)):
            z = s * ab
            z[bands] -= w**2 * masses
            out[i] = solve_banded((bands, bands), z, rhs[i] if rhs.ndim == 2 else rhs, check_finite=False)
    return out


def ground_transmissibility(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None
) -> NDArray[np.complex128]:
    """Horizontal motion of a bob per unit horizontal motion of the pivot, ``x_bob / x_pivot``.

    The pivot (fixed, or the tilting platform held level) is driven horizontally
    with ``x_0 = X e^{i omega t}``; every link spring and dashpot then acts on the
    relative motion of its two ends.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot (a cart is not tied to the
        ground: use :func:`cart_force_response`).
    omega : float or array_like
        Angular frequencies in rad/s, >= 0.
    damping : ViscousLinks or Structural
        The damping model.
    bob : int, optional
        Which bob, 1-based (top = 1); default the bottom one, ``n``.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        The transfer function; 1 at ``omega = 0`` (the chain follows the pivot).

    Examples
    --------
    >>> import pendpaper as pp
    >>> h = ground_transmissibility(pp.Chain.uniform(1, "fixed"), [0.0, 100.0], Structural(0.0))
    >>> [f"{x:.4g}" for x in np.abs(h)]  # one pendulum: g / |g - omega^2 l|
    ['1', '0.000982']
    """
    _check(chain, damping)
    if chain.pivot == "cart":
        raise ValueError("chain must have a 'fixed' or 'tilt' pivot for a ground transmissibility, got pivot='cart'")
    b = chain.n if bob is None else integer("bob", bob, low=1, high=chain.n, what="a bob number")
    w = _frequencies(omega, positive=False)
    pm, w_reduced, _ = _reduced(chain, w)
    with np.errstate(over="ignore", invalid="ignore"):
        s = damping.factor(w)
        # bobs free, pivot prescribed: Z_ff u = -Z_f0 x_0, and Z_f0 = s K_f0 (the pivot carries no mass here)
        rhs = -s[:, None] * pm.stiffness[1:, 0][None, :]
    return _finite(_solve(pm.stiffness[1:, 1:], pm.masses[1:], s, w_reduced, rhs)[:, b - 1], w)


def cart_force_response(chain: Chain, omega: ArrayLike, damping: Damping) -> NDArray[np.complex128]:
    """Horizontal displacement of the cart and of every bob per unit horizontal force on the cart (m/N).

    Parameters
    ----------
    chain : Chain
        A chain with pivot ``"cart"``.
    omega : float or array_like
        Angular frequencies in rad/s, > 0 (at 0 the free cart drifts away).
    damping : ViscousLinks or Structural
        The damping model.

    Returns
    -------
    ndarray of complex, shape (len(omega), n + 1)
        Column 0 the cart (the driving-point receptance), column ``i`` bob ``i``.
        At low frequency the whole system moves as one free mass,
        ``-1 / ((m_0 + sum m) omega^2)``; at high frequency the cart alone does,
        ``-1 / (m_0 omega^2)``.
    """
    _check(chain, damping)
    if chain.pivot != "cart":
        raise ValueError(f"chain must have pivot='cart' for a force on the cart, got pivot={chain.pivot!r}")
    w = _frequencies(omega, positive=True)
    pm, w_reduced, units = _reduced(chain, w)
    force = np.zeros(chain.ndof, dtype=complex)
    force[0] = 1.0
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        u = _solve(pm.stiffness, pm.masses, damping.factor(w), w_reduced, force)
        scale = -int(units.mass[0] + 2 * units.time[0])  # back from the reduced units of the dynamic stiffness
        u = np.ldexp(u.real, scale) + 1j * np.ldexp(u.imag, scale)
    return _finite(u, w)


def loglog_slope(omega: ArrayLike, response: ArrayLike) -> float:
    """Least-squares slope of ``log |response|`` against ``log omega``: the roll-off exponent over a band."""
    w = _frequencies(omega, positive=True)
    h = np.abs(np.asarray(response))
    if h.shape != w.shape or w.size < 2 or np.any(h == 0):
        raise ValueError(f"response must be non-zero with one value per omega ({w.size}), got shape {h.shape}")
    return float(np.polyfit(np.log(w), np.log(h), 1)[0])


__all__ = [
    "DAMPING_MODELS",
    "Damping",
    "Structural",
    "ViscousLinks",
    "cart_force_response",
    "ground_transmissibility",
    "loglog_slope",
]
publish("pendpaper.response", __all__, globals())
