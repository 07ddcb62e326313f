"""Forced response to ground motion and to a force on the cart; the inertial sensor (see :mod:`pendpaper.response`)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from ..model import Chain
from ._damping import Damping, Structural
from ._dynamics import Dynamics, check, column, driven, dynamics, finite, frequencies, scaled, solve
from ._ladder import LADDER_MAX_LINKS, follows, ladder


def _ladder_applies(chain: Chain) -> bool:
    return chain.stiffness is None and chain.n <= LADDER_MAX_LINKS


def _masses(chain: Chain, d: Dynamics) -> NDArray[np.float64]:
    return np.ldexp(chain.masses, -int(d.units.mass[0]))


def _reduced_w(w: NDArray[np.float64], d: Dynamics) -> NDArray[np.float64]:
    with np.errstate(over="ignore", under="ignore"):
        return np.ldexp(w, -int(d.units.time[0]))


@set_module("pendpaper.response")
def ground_transmissibility(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None, unit: str = "rad/s"
) -> NDArray[np.complex128]:
    r"""Horizontal motion of a bob per unit horizontal motion of the pivot, :math:`x_b / x_0`.

    The pivot (fixed, or the tilting platform held level) is driven horizontally
    with :math:`x_0 = X e^{i \omega t}`; every link spring and dashpot then acts on the
    relative motion of its two ends.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot (a cart is not tied to the
        ground: use :func:`cart_force_response`).
    omega : float or array_like
        Frequencies, >= 0, in ``unit``.
    damping : ViscousLinks, Structural or Dashpots
        The damping model (one value, or one per link).
    bob : int, optional
        Which bob, 1-based (top = 1); default the bottom one, ``n``.
    unit : {"rad/s", "Hz"}
        The unit of ``omega``: angular frequency (the default) or ordinary frequency, :math:`\omega / 2\pi`.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        The transfer function; 1 at :math:`\omega = 0` (the chain follows the pivot).

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> h = pp.response.ground_transmissibility(pp.Chain.uniform(1, "fixed"), [0.0, 100.0],
    ...                                         pp.response.Structural(0.0))
    >>> [f"{x:.4g}" for x in np.abs(h)]  # one pendulum: g / |g - omega^2 l|
    ['1', '0.000982']
    """
    b = driven(chain, damping, bob, ("fixed", "tilt"), "a ground transmissibility")
    w = frequencies(omega, positive=False, unit=unit)
    d = dynamics(chain, w, damping)
    if _ladder_applies(chain):
        return finite(follows(*ladder(d, _masses(chain, d), _reduced_w(w, d)), w, b)[0], w)
    with np.errstate(over="ignore", invalid="ignore"):
        # bobs free, pivot prescribed: Z_ff u = -Z_f0 x_0
        return finite(solve(d, np.zeros((w.size, chain.n), dtype=complex), pivot=1.0)[:, b - 1], w)


@set_module("pendpaper.response")
def cart_force_response(
    chain: Chain, omega: ArrayLike, damping: Damping, *, unit: str = "rad/s"
) -> NDArray[np.complex128]:
    r"""Horizontal displacement of the cart and of every bob per unit horizontal force on the cart (m/N).

    Parameters
    ----------
    chain : Chain
        A chain with pivot ``"cart"``.
    omega : float or array_like
        Frequencies in ``unit``, > 0 (at 0 the free cart drifts away).
    damping : ViscousLinks, Structural or Dashpots
        The damping model; link 1's dashpot acts between the cart and the top bob.
    unit : {"rad/s", "Hz"}
        The unit of ``omega`` (default rad/s).

    Returns
    -------
    ndarray of complex, shape (len(omega), n + 1)
        Column 0 the cart (the driving-point receptance), column ``i`` bob ``i``.
        At low frequency the whole system moves as one free mass,
        :math:`-1 / ((m_0 + \sum_j m_j)\, \omega^2)`; at high frequency the cart alone does,
        :math:`-1 / (m_0 \omega^2)`.  Formed as :math:`x_j = H_j x_0` (the bobs following the cart as
        a chain follows a moving pivot) and :math:`F = -\omega^2 (m_0 + \sum_j m_j H_j)\, x_0` (the momentum of
        the whole system), which keeps the free-body limit's digits.

    Examples
    --------
    >>> import pendpaper as pp
    >>> cart = pp.Chain.cart([1.0], [1.0], cart_mass=2.0)
    >>> x = pp.response.cart_force_response(cart, [1e-3, 1e4], pp.response.Structural(0.0))
    >>> [f"{v:.4g}" for v in x[:, 0].real]  # the cart: -1 / (3 omega^2), then -1 / (2 omega^2)
    ['-3.333e+05', '-5e-09']
    """
    check(chain, damping)
    if chain.pivot != "cart":
        raise ValueError(f"chain must have pivot='cart' for a force on the cart, got pivot={chain.pivot!r}")
    w = frequencies(omega, positive=True, unit=unit)
    d = dynamics(chain, w, damping)
    # the bobs follow the cart as a chain follows a moving pivot, x_j = H_j u_0, and the momentum balance of the
    # whole system gives the cart, F = -omega^2 (m_0 u_0 + sum m_j H_j u_0): no free-body cancellation at low omega
    unit_masses = np.ldexp(np.concatenate(([chain.cart_mass], chain.masses)), -int(d.units.mass[0]))
    with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
        w_reduced = _reduced_w(w, d)
        if _ladder_applies(chain):
            rho = ladder(d, unit_masses[1:], w_reduced)[0]
            follow = np.concatenate((np.ones((w.size, 1)), np.cumprod(rho, axis=1)), axis=1)
        else:
            follow = np.concatenate((np.ones((w.size, 1)), solve(d, -column(d, 0))), axis=1)
        cart = -1 / (w_reduced**2 * (follow @ unit_masses))
        u = follow * cart[:, None]
    return finite(scaled(u, -int(d.units.mass[0] + 2 * d.units.time[0])), w)  # Z^-1: back from reduced units


@set_module("pendpaper.response")
def loglog_slope(omega: ArrayLike, response: ArrayLike, *, unit: str = "rad/s") -> float:
    r"""Least-squares slope of :math:`\log |H|` against :math:`\log \omega`: the roll-off exponent over a band.

    Parameters
    ----------
    omega : array_like
        At least two frequencies in ``unit`` (``"rad/s"`` or ``"Hz"``), > 0; the slope does not depend on the unit.
    response : array_like
        One non-zero value per frequency (complex or real; its modulus is fitted).
    unit : {"rad/s", "Hz"}
        The unit of ``omega``.

    Returns
    -------
    float
        The fitted exponent: :math:`-2n` far above the resonances of :math:`n` stages.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> band = np.geomspace(100.0, 1000.0, 50)
    >>> h = pp.response.ground_transmissibility(chain, band, pp.response.Structural(1e-3))
    >>> round(pp.response.loglog_slope(band, h), 2)
    -4.0
    """
    w = frequencies(omega, positive=True, unit=unit)
    h = np.abs(np.asarray(response))
    if h.shape != w.shape or w.size < 2 or np.any(h == 0):
        raise ValueError(f"response must be non-zero with one value per omega ({w.size}), got shape {h.shape}")
    return float(np.polyfit(np.log(w), np.log(h), 1)[0])


@set_module("pendpaper.response")
def inertial_sensor_response(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None, unit: str = "rad/s"
) -> NDArray[np.complex128]:
    r"""The inertial sensor's reading per unit ground acceleration, :math:`(x_0 - x_b) / a_0` in s^2 (m per m/s^2).

    The frame (the pivot, a tilting platform held level) moves as :math:`x_0 e^{i \omega t}`
    with acceleration :math:`a_0 = -\omega^2 x_0`; a sensor on the frame reads the frame's
    displacement relative to bob :math:`b`, :math:`x_0 - x_b = (1 - H)\, x_0` with :math:`H` from
    :func:`ground_transmissibility`.  It is formed without that subtraction: with
    :math:`x = x_0 + w` the bobs obey :math:`Z w = \omega^2 M \mathbf 1 x_0` (:math:`Z` annihilates a rigid
    translation: every element acts on relative motion), so the result :math:`[Z^{-1} M \mathbf 1]_b`
    keeps its digits down to and at :math:`\omega = 0`.

    Parameters
    ----------
    chain, omega, damping, bob, unit
        The chain (a ``"fixed"`` or ``"tilt"`` pivot), the frequencies (in ``unit``, default rad/s), the
        damping and the bob, as for :func:`ground_transmissibility`.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        In s^2: :func:`acceleration_sensitivity` at :math:`\omega = 0` (divided by :math:`1 + i \eta`
        with a uniform structural damping); :math:`-1 / \omega^2` far above the resonances, where
        the sensor reads displacement, :math:`x_0 - x_b = x_0`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> s = pp.response.inertial_sensor_response(chain, [0.0, 1000.0], pp.response.Structural(0.0))
    >>> [f"{v:.6g}" for v in s.real], f"{pp.response.acceleration_sensitivity(chain):.6g}"
    (['0.203874', '-1e-06'], '0.203874')
    """
    b = driven(chain, damping, bob, ("fixed", "tilt"), "an inertial sensor")
    w = frequencies(omega, positive=False, unit=unit)
    d = dynamics(chain, w, damping)
    masses = _masses(chain, d)
    if _ladder_applies(chain):
        u = -follows(*ladder(d, masses, _reduced_w(w, d)), w, b)[1]  # (x_0 - x_b) / a_0 = -(1 - H_b) / omega^2
    else:
        u = solve(d, np.broadcast_to(masses.astype(complex), (w.size, chain.n)).copy())[:, b - 1]
    return finite(scaled(u, -2 * int(d.units.time[0])), w)  # Z^-1 M is a time squared


@set_module("pendpaper.response")
def acceleration_sensitivity(chain: Chain, *, bob: int | None = None) -> float:
    r"""The inertial sensor's exact low-frequency limit: :math:`x_0 - x_b \to c_b a_0`,
    :math:`1 - H = -c_b \omega^2 + O(\omega^4)`.

    Far below the resonances the chain hangs in the frame as in a steady gravity
    field tipped by the frame's acceleration: every link carries the load
    :math:`-T_j a_0` across the tension :math:`g T_j`.  With a fixed pivot each link then
    leans by :math:`-a_0 / g` whatever the masses, so

    .. math::

        c_b = \frac{l_1 + \ldots + l_b}{g}, \qquad c_n = \frac{L}{g} \quad (L \text{ the chain's total length}),

    exactly, for any chain: the sensor reads :math:`\omega^2 L / g` times the ground
    displacement.  On a tilting platform :math:`c_b = \sum_{j \le b} l_j \phi_j / g` with
    :math:`K \phi = g\, (l T)` (:math:`K` the paper's stiffness in the angles, eq. 77;
    :math:`0 < \phi_j \le 1`).  Only the first hinge spring, :math:`k_{r1}` (platform to link 1),
    resists the lean: the same lean of every link leaves the hinges between links
    unstretched, so with :math:`k_{r1} = 0`, :math:`c_b = \Lambda_b / g` whatever they are, and
    any :math:`k_{r1} > 0` lowers it.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot.
    bob : int, optional
        Which bob, 1-based; default the bottom one.

    Returns
    -------
    float
        :math:`c_b` in s^2: the undamped (and viscous-link) limit of
        :func:`inertial_sensor_response`.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> c = pp.Chain.fixed([3.0, 0.2, 1.0], [0.5, 1.5, 0.25])
    >>> f"{pp.response.acceleration_sensitivity(c) * c.g:.12f}"  # = L
    '2.250000000000'
    """
    return float(inertial_sensor_response(chain, 0.0, Structural(0.0), bob=bob)[0].real)
