"""Forced response to ground motion and to a force on the cart; the inertial sensor (see :mod:`pendpaper.response`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import solve_banded

from ..._validation import chain as check_chain
from ..._validation import integer, positive
from ...modal import Units, reduced_chain
from ...model import Chain, MassSpringLine, mass_spring_line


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
"""A damping model: :class:`ViscousLinks` or :class:`Structural`."""
DAMPING_MODELS = (ViscousLinks, Structural)
"""The damping models, for ``isinstance`` checks."""


def _frequencies(omega: ArrayLike, *, positive: bool) -> NDArray[np.float64]:
    """``omega`` as a 1-D array of angular frequencies (rad/s), ``> 0`` or ``>= 0``; a ValueError for anything else."""
    bound = "> 0" if positive else ">= 0"
    message = f"omega must be finite angular frequencies {bound} rad/s (scalar or 1-D), got {omega!r}"
    try:
        w = np.asarray(omega, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(message) from exc
    if w.ndim > 1 or not np.all(np.isfinite(w)) or np.any(w < 0) or (positive and np.any(w == 0)):
        raise ValueError(message)
    return np.atleast_1d(w)


def _driven(chain: Chain, damping: object, bob: int | None, pivots: tuple[str, ...], what: str) -> int:
    """Check a chain driven as ``what`` (its pivot in ``pivots``) and its damping; return the 1-based bob."""
    _check(chain, damping)
    if chain.pivot not in pivots:
        raise ValueError(f"chain must have pivot in {pivots} for {what}, got pivot={chain.pivot!r}")
    return chain.n if bob is None else integer("bob", bob, low=1, high=chain.n, what="a bob number")


def _check(chain: Chain, damping: object) -> None:
    check_chain("chain", chain)
    if not isinstance(damping, DAMPING_MODELS):
        raise ValueError(f"damping must be a ViscousLinks or Structural model, got {damping!r}")


def _reduced(chain: Chain, omega: NDArray[np.float64]) -> tuple[MassSpringLine, NDArray[np.float64], Units]:
    """The chain's mass-spring line and ``omega`` in the reduced units of :func:`pendpaper.modal.reduced_chain`.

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
    b = _driven(chain, damping, bob, ("fixed", "tilt"), "a ground transmissibility")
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


def inertial_sensor_response(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None
) -> NDArray[np.complex128]:
    """The inertial sensor's reading per unit ground acceleration, ``(x_0 - x_b) / a_0`` in s^2 (m per m/s^2).

    The frame (the pivot, a tilting platform held level) moves as ``x_0 e^{i omega t}``
    with acceleration ``a_0 = -omega^2 x_0``; a sensor on the frame reads the frame's
    displacement relative to bob ``b``, ``x_0 - x_b = (1 - H) x_0`` with ``H`` from
    :func:`ground_transmissibility`.  It is formed without that subtraction: with
    ``x = x_0 + w`` the bobs obey ``Z w = omega^2 M 1 x_0`` (``K`` annihilates a rigid
    translation), so the result ``[Z^-1 M 1]_b`` keeps its digits down to and at
    ``omega = 0``.

    Parameters
    ----------
    chain, omega, damping, bob
        The chain (a ``"fixed"`` or ``"tilt"`` pivot), the frequencies, the damping and the bob, as for
        :func:`ground_transmissibility`.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        In s^2: :func:`acceleration_sensitivity` at ``omega = 0`` (divided by ``1 + i eta``
        with structural damping); ``-1 / omega^2`` far above the resonances, where
        the sensor reads displacement, ``x_0 - x_b = x_0``.
    """
    b = _driven(chain, damping, bob, ("fixed", "tilt"), "an inertial sensor")
    w = _frequencies(omega, positive=False)
    pm, w_reduced, units = _reduced(chain, w)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        u = _solve(pm.stiffness[1:, 1:], pm.masses[1:], damping.factor(w), w_reduced, pm.masses[1:].astype(complex))
        scale = -2 * int(units.time[0])  # Z^-1 M is a time squared: 2**-2time times the reduced one
        u = np.ldexp(u[:, b - 1].real, scale) + 1j * np.ldexp(u[:, b - 1].imag, scale)
    return _finite(u, w)


def acceleration_sensitivity(chain: Chain, *, bob: int | None = None) -> float:
    """The inertial sensor's exact low-frequency limit: ``x_0 - x_b -> c_b a_0``, ``1 - H = -c_b omega^2 + O(omega^4)``.

    Far below the resonances the chain hangs in the frame as in a steady gravity
    field tipped by the frame's acceleration: every link carries the load
    ``-T_j a_0`` across the tension ``g T_j``.  With a fixed pivot each link then
    leans by ``-a_0 / g`` whatever the masses, so

        c_b = (l_1 + ... + l_b) / g,   c_n = L / g (L the chain's total length),

    exactly, for any chain: the sensor reads ``omega^2 L / g`` times the ground
    displacement.  On a tilting platform ``c_b = sum_{j<=b} l_j phi_j / g`` with
    ``K phi = g (l T)`` (``K`` the paper's stiffness in the angles, eq. 77;
    ``0 < phi_j <= 1``).  Only the first hinge spring, ``k_r1`` (platform to link 1),
    resists the lean: the same lean of every link leaves the hinges between links
    unstretched, so with ``k_r1 = 0`` ``c_b = Lambda_b / g`` whatever they are, and
    any ``k_r1 > 0`` lowers it.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot.
    bob : int, optional
        Which bob, 1-based; default the bottom one.

    Returns
    -------
    float
        ``c_b`` in s^2: the undamped (and viscous-link) limit of
        :func:`inertial_sensor_response`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.Chain.fixed([3.0, 0.2, 1.0], [0.5, 1.5, 0.25])
    >>> f"{acceleration_sensitivity(c) * c.g:.12f}"  # = L
    '2.250000000000'
    """
    return float(inertial_sensor_response(chain, 0.0, Structural(0.0), bob=bob)[0].real)
