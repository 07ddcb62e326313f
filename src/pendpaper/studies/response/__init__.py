"""Forced response with light damping: to ground motion, to a force on the cart, to the platform's tilt.

Everything is written in horizontal positions (:mod:`pendpaper.model`): the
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
``n`` links on a fixed pivot isolates as ``omega^(-2n)`` (structural damping), and
viscous link damping ends that roll-off above ``omega = 1 / beta``.  The hinge
springs of a tilting platform couple each bob to the one two links up as well, so
its chain rolls off more slowly, and by input: driven by a ground translation
(:func:`ground_transmissibility`) the bottom bob falls as ``omega^(-2 ceil(n/2))``,
driven by the platform's tilt (:func:`tilt_transmissibility`, which acts on bob 1
only) as ``omega^(-2 (floor(n/2) + 1))``.

The inertial sensor (:func:`inertial_sensor_response`) reads the frame's motion
relative to a bob; far below the resonances it reads ``omega^2 L / g`` times the
ground's displacement, exactly, for any chain on a fixed pivot
(:func:`acceleration_sensitivity`).  The tilting platform as an input -- the
platform turning about the fixed pivot, acting through the first hinge -- is in
:func:`tilt_transmissibility`, :func:`tilt_sensor_reading` and
:func:`tilt_apparent_acceleration` (see ``_tilt`` for the conventions and the exact
low-frequency limits), and :func:`simulated_tilt_response` measures the same on the
nonlinear simulation.

The dynamic stiffness is assembled in the reduced units of
:func:`pendpaper.modal.reduced_chain` (powers of two: exact), so extreme masses,
lengths or ``g`` do not overflow; a chain beyond the double range, or an ``omega``
at which the response itself overflows, raises a :class:`ValueError`.  A response
that underflows (far above the resonances) is 0.
"""

from ..._namespace import publish
from ._ground import (
    DAMPING_MODELS,
    Damping,
    Structural,
    ViscousLinks,
    acceleration_sensitivity,
    cart_force_response,
    ground_transmissibility,
    inertial_sensor_response,
    loglog_slope,
)
from ._tilt import simulated_tilt_response, tilt_apparent_acceleration, tilt_sensor_reading, tilt_transmissibility

__all__ = [
    "DAMPING_MODELS",
    "Damping",
    "Structural",
    "ViscousLinks",
    "acceleration_sensitivity",
    "cart_force_response",
    "ground_transmissibility",
    "inertial_sensor_response",
    "loglog_slope",
    "simulated_tilt_response",
    "tilt_apparent_acceleration",
    "tilt_sensor_reading",
    "tilt_transmissibility",
]
publish("pendpaper.response", __all__, globals())
