r"""Ground tilt: a wire-hung chain on ground that turns about an axis a height :math:`h` below the suspension point.

The chain hangs from a fixed pivot (wires: no hinge springs) on a frame that turns by
:math:`\alpha(t)` about a horizontal axis a height :math:`h` below the point of suspension.
A positive :math:`\alpha` carries the suspension point towards :math:`+x`: it moves by
:math:`(h \sin\alpha, -h (1 - \cos\alpha))`, to first order the horizontal translation
:math:`x_0 = h \alpha`.  A wire exerts no torque, so the turning of the frame reaches the
chain only through that translation, and every bob's response is

.. math::

    \frac{x_b}{\alpha} = h\, H_b(\omega) \quad \text{(m/rad)},

:math:`H_b` the ground transmissibility (:func:`pendpaper.response.ground_transmissibility`).

What a frame-mounted sensor reads is another matter.  The sensor of
:func:`pendpaper.response.inertial_sensor_response` -- the chain itself, read as the
bob's position relative to the frame -- measures along the frame's own horizontal
axis, which tips with the ground: :math:`e = (\cos\alpha, -\sin\alpha)`.  Relative to the
frame point :math:`P_b` where bob :math:`b` hangs at rest (a depth :math:`\Lambda_b = l_1 + \ldots + l_b`
below the suspension point along the frame's tipped vertical), the reading is
:math:`r_b = (X_b - P_b) \cdot e`, to first order

.. math::

    \frac{r_b}{\alpha} = \Lambda_b + h\, \omega^2 S_b(\omega),

:math:`S_b` the sensor's response to ground acceleration (s^2).  A translation :math:`x_0` alone
reads :math:`x_b - x_0 = -S_b a_0`; so the sensor, calibrated as an accelerometer, reports
:math:`a_\text{apparent} = -r_b / S_b = a_0 - (\Lambda_b / S_b)\, \alpha`, and far below its resonance,
where :math:`S_b \to \Lambda_b / g` (:func:`pendpaper.response.acceleration_sensitivity`),

.. math::

    a_\text{apparent} \to a_0 - g \alpha:

the tilt-horizontal coupling that no inertial sensor escapes.  As a displacement
(:math:`-a / \omega^2`) the tilt adds :math:`g \alpha / \omega^2`, which swamps the true
translation :math:`h \alpha` below :math:`\omega = \sqrt{g / h}`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import finite as finite_number
from ..model import Chain
from ._damping import Damping
from ._dynamics import driven, finite, frequencies
from ._ground import ground_transmissibility, inertial_sensor_response


def _wire_hung(chain: Chain, damping: object, bob: int | None) -> int:
    return driven(chain, damping, bob, ("fixed",), "a ground tilt (a wire-hung chain)")


@set_module("pendpaper.response")
def ground_tilt_response(
    chain: Chain, omega: ArrayLike, damping: Damping, *, height: float, bob: int | None = None,
    unit: str = "rad/s",
) -> NDArray[np.complex128]:
    r"""Horizontal displacement of a bob per radian of ground tilt about an axis ``height`` below the pivot (m/rad).

    A wire exerts no torque, so the tilt :math:`\alpha` reaches the chain only through the translation of the
    suspension point, :math:`x_0 = h \alpha` to first order: :math:`x_b / \alpha = h H_b(\omega)`, with
    :math:`H_b` the ground transmissibility (:func:`ground_transmissibility`).

    Parameters
    ----------
    chain : Chain
        A wire-hung chain: pivot ``"fixed"``.
    omega : float or array_like
        Frequencies in ``unit``, >= 0.
    damping : ViscousLinks, Structural or Dashpots
        The damping model.
    height : float
        :math:`h` in m: how far below the suspension point the tilt axis lies (negative: above).
    bob : int, optional
        Which bob, 1-based; default the bottom one.
    unit : {"rad/s", "Hz"}
        The unit of ``omega``.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        :math:`h H_b(\omega)`: :math:`h` at :math:`\omega = 0` (the chain follows the translated pivot).

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.response.ground_tilt_response(pp.Chain.fixed([1.0], [1.0]), 0.0, pp.response.Structural(0.0),
    ...                                  height=2.0).round(6)
    array([2.+0.j])
    """
    b = _wire_hung(chain, damping, bob)
    h = finite_number("height", height)
    w = frequencies(omega, positive=False, unit=unit)
    return finite(h * ground_transmissibility(chain, w, damping, bob=b), w)


@set_module("pendpaper.response")
def ground_tilt_sensor_reading(
    chain: Chain, omega: ArrayLike, damping: Damping, *, height: float, bob: int | None = None,
    unit: str = "rad/s",
) -> NDArray[np.complex128]:
    r"""What the chain, read as an inertial sensor on the tilting ground, reads per radian of tilt (m/rad).

    The reading :math:`r_b` is the bob relative to the frame point where it hangs at rest (a depth
    :math:`\Lambda_b = l_1 + \ldots + l_b` below the suspension point), along the frame's tipped horizontal
    axis; to first order

    .. math::

        \frac{r_b}{\alpha} = \Lambda_b + h\, \omega^2 S_b(\omega),

    with :math:`S_b` the sensor's response to ground acceleration (:func:`inertial_sensor_response`, s^2).

    Parameters
    ----------
    chain, omega, damping, height, bob, unit
        As for :func:`ground_tilt_response`.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        :math:`\Lambda_b` at :math:`\omega = 0` (the bob hangs plumb, the frame tips beneath it);
        :math:`\Lambda_b - h` far above the resonances (the bob stays put).

    Examples
    --------
    >>> import pendpaper as pp
    >>> r = pp.response.ground_tilt_sensor_reading(pp.Chain.fixed([1.0], [0.5]), [0.0, 1e6],
    ...                                            pp.response.Structural(0.0), height=2.0)
    >>> r.real.round(6)
    array([ 0.5, -1.5])
    """
    b = _wire_hung(chain, damping, bob)
    h = finite_number("height", height)
    w = frequencies(omega, positive=False, unit=unit)
    depth = float(np.sum(chain.lengths[:b]))
    with np.errstate(over="ignore", invalid="ignore"):
        return finite(depth + h * w**2 * inertial_sensor_response(chain, w, damping, bob=b), w)


@set_module("pendpaper.response")
def ground_tilt_apparent_acceleration(
    chain: Chain, omega: ArrayLike, damping: Damping, *, height: float, bob: int | None = None,
    unit: str = "rad/s",
) -> NDArray[np.complex128]:
    r"""The horizontal acceleration the sensor reports per radian of ground tilt, :math:`-r_b / S_b` in (m/s^2)/rad.

    The true acceleration of the suspension point, :math:`-\omega^2 h`, plus the tilt coupling
    :math:`-\Lambda_b / S_b`, which tends to :math:`-g` far below the sensor's resonances
    (:math:`S_b \to \Lambda_b / g`, :func:`acceleration_sensitivity`): a slow tilt reads as the acceleration
    :math:`g \alpha`.

    Parameters
    ----------
    chain, omega, damping, height, bob, unit
        As for :func:`ground_tilt_response`; :math:`\omega > 0`.

    Returns
    -------
    ndarray of complex, shape (len(omega),)

    Examples
    --------
    >>> import pendpaper as pp
    >>> a = pp.response.ground_tilt_apparent_acceleration(pp.Chain.fixed([1.0, 1.0], [0.5, 0.5]), 1e-3,
    ...                                                   pp.response.Structural(0.0), height=1.0)
    >>> f"{a[0].real:.6f}"  # -g: a slow tilt reads as the acceleration g alpha
    '-9.810000'
    """
    b = _wire_hung(chain, damping, bob)
    w = frequencies(omega, positive=True, unit=unit)
    reading = ground_tilt_sensor_reading(chain, w, damping, height=height, bob=b)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return finite(-reading / inertial_sensor_response(chain, w, damping, bob=b), w)
