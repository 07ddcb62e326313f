r"""The tilting pivot as an input: transfer functions from the platform's tilt to the bobs.

The paper's tilting pivot (Sects. 4-5) is a platform that turns about the point of
suspension, which itself does not move.  The tilt :math:`\alpha` (rad) enters only
through the first hinge spring, :math:`\tfrac12 k_{r1} (\theta_1 - \alpha)^2` (paper eq. 67,
:mod:`pendpaper.nonlinear`), where :math:`\theta_j` are the absolute link angles from the
downward vertical and a positive angle swings a bob towards :math:`+x`: the platform
tilted by :math:`\alpha` wants link 1 at the angle :math:`\alpha`.

Conventions
-----------
* **Horizontal displacement** :math:`x_b`: the bob's horizontal position in the inertial
  (laboratory) frame, measured from the fixed pivot, :math:`x_b = \sum_{j \le b} l_j \sin\theta_j`
  (:func:`pendpaper.model.bob_positions`); to first order :math:`\sum_{j \le b} l_j \theta_j`.
* **Damping** acts on the first hinge as on every other spring
  (:mod:`pendpaper.response`): on the relative angle :math:`\theta_1 - \alpha`.  The hinge
  torque :math:`s(\omega)\, k_{r1} (\theta_1 - \alpha)` -- with :math:`s = 1 + i \omega \beta` for
  :class:`~pendpaper.response.ViscousLinks` (a dashpot :math:`\beta k_{r1}` across the hinge)
  and :math:`s = 1 + i \eta` for :class:`~pendpaper.response.Structural` -- leaves the
  forcing :math:`s\, k_{r1} \alpha` on :math:`\theta_1`.  In the horizontal positions of
  :mod:`pendpaper.model` that is a force :math:`s\, k_{r1} \alpha / l_1` on bob 1 alone,
  and :math:`(s K - \omega^2 M)\, x = s\, k_{r1} \alpha\, e_1 / l_1`.
* **Platform-frame sensor reading** :math:`r_b`: what a displacement sensor fixed to the
  platform measures.  The platform's axes turn with it: its "down" axis is
  :math:`(\sin\alpha, -\cos\alpha)`, its horizontal axis :math:`e = (\cos\alpha, \sin\alpha)`.
  The sensor reads the bob's coordinate along :math:`e` relative to the point of the
  frame where the bob hangs at rest, :math:`P_b = \Lambda_b (\sin\alpha, -\cos\alpha)`, with
  :math:`\Lambda_b = l_1 + \ldots + l_b`.  :math:`P_b` lies on the frame's down axis, so
  :math:`P_b \cdot e = 0` and exactly :math:`r_b = x_b \cos\alpha + y_b \sin\alpha` (:math:`y_b` the
  bob's height, negative below the pivot); to first order :math:`r_b = x_b - \Lambda_b \alpha`.
  With the platform held level and translated by :math:`x_0` the same sensor
  reads :math:`x_b - x_0` (:func:`pendpaper.response.ground_transmissibility`).

Low-frequency limits (exact; :math:`\omega \to 0`)
--------------------------------------------------
The chain follows the tilted equilibrium :math:`K \theta = k_{r1} \alpha\, e_1`.  In the
angles this is a ladder: link :math:`j` is tied to the vertical by :math:`g l_j T_j` and to
its neighbours by the hinges, so :math:`\theta_j = \alpha \rho_1 \cdots \rho_j` with, from the
bottom up, :math:`\rho_n = \frac{k_{rn}}{k_{rn} + g l_n T_n}` and
:math:`\rho_j = \frac{k_{rj}}{k_{rj} + g l_j T_j + k_{r,j+1} (1 - \rho_{j+1})}`; hence

.. math::

    \frac{x_b}{\alpha} \to \sum_{j \le b} l_j \rho_1 \cdots \rho_j,

between 0 (no first hinge: the chain hangs plumb) and :math:`\Lambda_b` (rigid hinges:
the chain tilts with the platform).  Since :math:`K \mathbf 1 = g\, (l T) + k_{r1} e_1`, the
complement :math:`\phi = 1 - \theta / \alpha` solves :math:`K \phi = g\, (l T)`, the angles of the
chain in a frame accelerating at :math:`-g`: the sensor's static reading is

.. math::

    \frac{r_b}{\alpha} \to -g c_b,

with :math:`c_b` the inertial sensor's acceleration sensitivity
(:func:`pendpaper.response.acceleration_sensitivity`: :math:`x_b - x_0 \to -c_b a_0` for a
ground acceleration :math:`a_0`).  A slow tilt :math:`\alpha` therefore reads exactly as a
horizontal acceleration :math:`g \alpha`, whatever the masses, lengths and hinges
(:func:`tilt_apparent_acceleration` tends to :math:`g`): the tilt-horizontal coupling
that no passive pendulum escapes at low frequency.  For a fixed-like chain
(:math:`c_b = \Lambda_b / g`) the reading is :math:`-\Lambda_b \alpha`.

High frequencies
----------------
The bobs stay put in inertial space: :math:`x_b / \alpha` falls as :math:`\omega^{-2p}`,
:math:`p = 1 + \lceil (b - 1) / 2 \rceil` when no hinge is slack (a hinge couples a bob to
the bob two stages up, so the tilt skips stages; a ground translation, which enters
on bobs 1 and 2, falls as :math:`\omega^{-2 \lceil b / 2 \rceil}` for the same reason), and the
sensor reads the frame turning beneath the bob, :math:`r_b / \alpha \to -\Lambda_b`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import integer, positive
from ..modal import reduced_chain
from ..model import Chain, bob_positions
from ..nonlinear import simulate
from ._damping import Damping, Structural
from ._dynamics import Dynamics, driven, dynamics, finite, frequencies, scaled, solve
from ._ground import inertial_sensor_response


def _tilt_chain(chain: Chain, damping: object, bob: int | None) -> int:
    return driven(chain, damping, bob, ("tilt",), "a platform tilt input")


def _tilt_response(chain: Chain, w: NDArray[np.float64], damping: Damping, bob: int) -> NDArray[np.complex128]:
    """``x_b / alpha`` (m/rad) for a checked tilt chain at checked angular frequencies ``w`` (rad/s)."""
    d = dynamics(chain, w, damping)
    assert d.hinge is not None
    # the hinge torque b_1 k_r1 (theta_1 - alpha) leaves b_1 k_r1 alpha on theta_1: a force b_1 k_r1 alpha / l_1
    rhs = np.zeros((w.size, chain.n), dtype=complex)
    rhs[:, 0] = d.hinge[:, 0] / d.lengths[0]
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        x = solve(d, rhs)[:, bob - 1]
    # in reduced units the force is 2**-(mass + length + 2 time) and Z 2**-(mass + 2 time) times the given one
    return finite(scaled(x, int(d.units.length[0])), w)


@set_module("pendpaper.response")
def tilt_transmissibility(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None, unit: str = "rad/s"
) -> NDArray[np.complex128]:
    r"""Horizontal displacement of a bob per radian of platform tilt, :math:`x_b / \alpha` in m/rad.

    Steady state under :math:`\alpha(t) = A e^{i \omega t}`: the platform turns about the
    fixed pivot and acts on the chain through the first hinge spring,
    :math:`\tfrac12 k_{r1} (\theta_1 - \alpha)^2` (paper eq. 67), whose damping acts on
    :math:`\theta_1 - \alpha`: in horizontal positions a force :math:`s\, k_{r1} \alpha / l_1` on bob 1
    alone, :math:`(s K - \omega^2 M)\, x = s\, k_{r1} \alpha\, e_1 / l_1`.  :math:`x_b` is the bob's
    horizontal position in the inertial frame, measured from the pivot, to first order
    :math:`\sum_{j \le b} l_j \theta_j` (positive where a positive tilt swings the chain).

    Parameters
    ----------
    chain : Chain
        A chain with pivot ``"tilt"`` (the other pivots have no tilt).
    omega : float or array_like
        Frequencies in ``unit``, >= 0 (scalar or 1-D).
    damping : ViscousLinks or Structural
        The damping model (:mod:`pendpaper.response`).
    bob : int, optional
        Which bob, 1-based (top = 1); default the bottom one, ``n``.
    unit : {"rad/s", "Hz"}
        The unit of ``omega``: angular frequency (the default) or ordinary frequency.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        At :math:`\omega = 0` the static tilt of the chain, :math:`\sum_{j \le b} l_j \rho_1 \cdots \rho_j`,
        for either damping model, with from the bottom up :math:`\rho_n = \frac{k_{rn}}{k_{rn} + g l_n T_n}` and
        :math:`\rho_j = \frac{k_{rj}}{k_{rj} + g l_j T_j + k_{r,j+1} (1 - \rho_{j+1})}`: between 0 (no first
        hinge: the chain hangs plumb) and :math:`\Lambda_b = l_1 + \ldots + l_b` (rigid hinges).  Far above
        the resonances it falls to 0, as :math:`\omega^{-2p}` with :math:`p = 1 + \lceil (b - 1) / 2 \rceil`
        when no hinge is slack.

    Raises
    ------
    ValueError
        For a chain that is not a tilt chain, a bob outside ``1..n``, a bad
        ``omega`` or damping, or an ``omega`` at which the response overflows.

    Examples
    --------
    >>> import pendpaper as pp
    >>> one = pp.Chain.tilt([1.0], [1.0], stiffness=1.0)  # static: l k / (k + m g l)
    >>> x = pp.response.tilt_transmissibility(one, 0.0, pp.response.Structural(0.0))
    >>> f"{x[0].real:.6f}", f"{1 / (1 + 9.81):.6f}"
    ('0.092507', '0.092507')
    """
    b = _tilt_chain(chain, damping, bob)
    return _tilt_response(chain, frequencies(omega, positive=False, unit=unit), damping, b)


@set_module("pendpaper.response")
def tilt_sensor_reading(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None, unit: str = "rad/s"
) -> NDArray[np.complex128]:
    r"""What a displacement sensor fixed to the tilting platform reads, per radian of tilt (m/rad).

    The reading is the bob's coordinate along the platform's tilted horizontal axis,
    relative to the point of the platform where the bob hangs at rest,
    :math:`r_b = x_b \cos\alpha + y_b \sin\alpha` (:math:`y_b` the bob's height, negative below the
    pivot); to first order

    .. math::

        \frac{r_b}{\alpha} = \frac{x_b}{\alpha} - \Lambda_b, \qquad \Lambda_b = l_1 + \ldots + l_b.

    The same sensor, with the platform level and translated by :math:`x_0`, reads :math:`x_b - x_0`.

    Parameters
    ----------
    chain, omega, damping, bob, unit
        As for :func:`tilt_transmissibility`.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        :math:`-g c_b` at :math:`\omega = 0`, with :math:`c_b` the inertial sensor's
        acceleration sensitivity (:func:`pendpaper.response.acceleration_sensitivity`):
        a slow tilt reads as the acceleration :math:`g \alpha`.  :math:`-\Lambda_b` far above
        the resonances, where the bob stays put and the frame turns beneath it.

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.Chain.uniform(3, "tilt")
    >>> r0 = pp.response.tilt_sensor_reading(c, 0.0, pp.response.Structural(0.0))[0].real
    >>> f"{r0:.6f}", f"{-c.g * pp.response.acceleration_sensitivity(c):.6f}"
    ('-2.966519', '-2.966519')
    """
    b = _tilt_chain(chain, damping, bob)
    w = frequencies(omega, positive=False, unit=unit)
    d, rhs = _tilted_frame(chain, w, damping)
    return finite(scaled(solve(d, rhs)[:, b - 1], int(d.units.length[0])), w)


def _tilted_frame(chain: Chain, w: NDArray[np.float64], damping: Damping
                  ) -> tuple[Dynamics, NDArray[np.complex128]]:
    """``Z`` and the forcing of ``v = x - Lambda alpha``, the bobs relative to the tilted frame (reduced units).

    In ``x = Lambda alpha`` the chain is turned rigidly with the platform: its hinges are
    unbent (the first one's forcing cancels exactly), link ``j``'s spring is stretched by
    ``l_j alpha`` and the bobs accelerate.  So ``Z v = omega^2 M Lambda alpha - g (a_i T_i -
    a_(i+1) T_(i+1)) alpha``, with ``a_i T_i - a_(i+1) T_(i+1) = a_i m_i + (a_i - a_(i+1)) T_(i+1)``:
    every term is formed from the elements themselves, so the reading keeps its relative
    accuracy where ``x_b`` and ``Lambda_b alpha`` nearly cancel (far below the resonances).
    """
    d = dynamics(chain, w, damping)
    unit, _ = reduced_chain(chain)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        a = d.factor
        loss = np.concatenate((a - 1, np.zeros((w.size, 1))), axis=1)
        hanging = np.concatenate((np.cumsum(unit.masses[::-1])[::-1], [0.0]))
        gravity = unit.g * (a * unit.masses[None, :] + (loss[:, :-1] - loss[:, 1:]) * hanging[None, 1:])
        depth = np.cumsum(unit.lengths)
        rhs = (np.ldexp(w, -int(d.units.time[0])) ** 2)[:, None] * (unit.masses * depth)[None, :] - gravity
    return d, rhs


@set_module("pendpaper.response")
def tilt_apparent_acceleration(
    chain: Chain, omega: ArrayLike, damping: Damping, *, bob: int | None = None, unit: str = "rad/s"
) -> NDArray[np.complex128]:
    r"""The ground acceleration that the platform sensor cannot tell from one radian of tilt, (m/s^2)/rad.

    A translation of the level platform with acceleration :math:`a_0` makes the sensor of
    :func:`tilt_sensor_reading` read :math:`x_b - x_0 = -S a_0`, with :math:`S` from
    :func:`pendpaper.response.inertial_sensor_response`; a tilt :math:`\alpha` makes it
    read :math:`r_b`.  The ratio

    .. math::

        \frac{a_\text{apparent}}{\alpha} = -\frac{r_b}{S \alpha}

    is the tilt-horizontal coupling of the sensor read as an accelerometer.

    Parameters
    ----------
    chain, omega, damping, bob, unit
        The tilt chain, the frequencies (in ``unit``, default rad/s), the damping model and the bob
        (1-based, default the bottom one), as for :func:`tilt_transmissibility`.

    Returns
    -------
    complex ndarray, shape (len(omega),)
        In (m/s^2)/rad: exactly :math:`g` at :math:`\omega = 0` for every tilt chain, whatever its hinges,
        undamped or with viscous link damping (:math:`g (1 + i \eta)` with structural
        damping, whose loss does not vanish at zero frequency); :math:`-\Lambda_b \omega^2`
        far above the resonances, where the sensor reads displacement.

    Examples
    --------
    >>> import pendpaper as pp
    >>> a = pp.response.tilt_apparent_acceleration(pp.Chain.uniform(3, "tilt"), [0.0, 1e-4],
    ...                                            pp.response.ViscousLinks(0.01))
    >>> [f"{x.real:.6f}" for x in a]
    ['9.810000', '9.810000']
    """
    b = _tilt_chain(chain, damping, bob)
    w = frequencies(omega, positive=False, unit=unit)
    reading = tilt_sensor_reading(chain, w, damping, bob=b)
    sensitivity = inertial_sensor_response(chain, w, damping, bob=b)
    with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
        return finite(-reading / sensitivity, w)


@set_module("pendpaper.response")
def simulated_tilt_response(
    chain: Chain, omega: ArrayLike, *, amplitude: float = 1e-4, periods: int = 10, bob: int | None = None,
    unit: str = "rad/s",
) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    r""":math:`x_b / \alpha` and :math:`r_b / \alpha` measured on the nonlinear, undamped simulation.

    For each ``omega`` the full equations of motion (:func:`pendpaper.nonlinear.simulate`)
    are driven by :math:`\alpha(t) = A \sin(\omega t)` (:math:`A` the ``amplitude``), starting from the
    linear steady state (:math:`\theta = 0`, :math:`\dot\theta = A \omega \Theta` with
    :math:`(K - \omega^2 M)\, \Theta = k_{r1} e_1`) so that no free oscillation is excited to first order.
    The exact :math:`x_b = \sum_j l_j \sin\theta_j` and :math:`r_b = x_b \cos\alpha + y_b \sin\alpha`
    are fitted by least squares with :math:`P \sin(\omega t) + Q \cos(\omega t)` over
    ``periods`` whole periods (64 samples each), and :math:`(P + i Q) / A` is
    returned: the counterpart of :func:`tilt_transmissibility` and
    :func:`tilt_sensor_reading` with ``Structural(0.0)``, to within :math:`O(A^2)`
    (the equations are odd in the angles and the tilt).

    Parameters
    ----------
    chain : Chain
        A tilt chain.
    omega : float or array_like
        Drive frequencies in ``unit`` (default rad/s), > 0, away from the natural frequencies (the
        model is undamped).
    amplitude : float
        Tilt amplitude in rad, > 0 (small: the result is the linear one to
        :math:`O(A^2)`).
    periods : int
        Drive periods simulated and fitted, >= 1.
    bob : int, optional
        Which bob, 1-based; default the bottom one.
    unit : {"rad/s", "Hz"}
        The unit of ``omega``.

    Returns
    -------
    x, r : ndarray of complex, shape (len(omega),)
        Per radian of tilt amplitude, in m/rad.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "tilt")
    >>> x, r = pp.response.simulated_tilt_response(chain, [1.0], periods=2)
    >>> linear = pp.response.tilt_transmissibility(chain, [1.0], pp.response.Structural(0.0))
    >>> bool(abs(x[0] / linear[0] - 1) < 1e-6)  # the simulation is the linear response to O(amplitude^2)
    True
    """

    b = _tilt_chain(chain, Structural(0.0), bob)
    w = frequencies(omega, positive=True, unit=unit)
    a0 = positive("amplitude", amplitude)
    periods = integer("periods", periods, low=1)
    assert chain.stiffness is not None
    m, k = chain.mass_matrix(), chain.stiffness_matrix()
    force = np.zeros(chain.n)
    force[0] = chain.stiffness[0]
    x_fit, r_fit = np.empty(w.size, dtype=complex), np.empty(w.size, dtype=complex)
    for i, wi in enumerate(w):
        angles = np.linalg.solve(k - wi**2 * m, force)
        if not np.all(np.isfinite(angles)):
            raise ValueError(f"omega must avoid the natural frequencies of the undamped chain, got {wi!r} rad/s")
        samples = 64 * periods + 1
        tr = simulate(chain, np.zeros(chain.n), a0 * wi * angles, t_end=2 * np.pi * periods / wi, samples=samples,
                      alpha=lambda t, wi=wi: a0 * np.sin(wi * t), rtol=1e-12, atol=1e-16 * a0)
        x, y = bob_positions(chain, tr.q)
        reading = x[:, b] * np.cos(tr.alpha) + y[:, b] * np.sin(tr.alpha)
        basis = np.column_stack((np.sin(wi * tr.t), np.cos(wi * tr.t)))[:-1]  # whole periods: drop the repeated end
        (p, q), (pr, qr) = np.linalg.lstsq(basis, np.column_stack((x[:-1, b], reading[:-1])), rcond=None)[0].T
        x_fit[i], r_fit[i] = (p + 1j * q) / a0, (pr + 1j * qr) / a0
    return x_fit, r_fit
