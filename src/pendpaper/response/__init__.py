r"""Forced response with light damping: ground motion, a force on a bob or on the cart, platform and ground tilt,
quality factors and thermal noise.

Everything is written in horizontal positions (:mod:`pendpaper.model`): the
mass matrix is diagonal, link :math:`j` is a spring :math:`k_j = g T_j / l_j` between its two
ends, and the hinges of a tilting pivot add a second band.  At an angular frequency
:math:`\omega` (rad/s; every function takes ``unit="Hz"`` for ordinary frequencies) the
dynamic stiffness is assembled element by element,

.. math::

    Z(\omega) = \sum_j a_j(\omega)\, k_j\, e_j e_j^{\mathsf T}
               + \sum_j b_j(\omega)\, k_{rj}\, h_j h_j^{\mathsf T} - \omega^2 M,

with the damping model's complex factors :math:`a_j, b_j`, one value per link or one
for all:

* :class:`ViscousLinks` -- a dashpot :math:`\beta_j k` across every link and hinge; a
  single ``beta`` gives :math:`C = \beta K` and the damping ratio :math:`\beta \omega_r / 2`;
* :class:`Structural` -- hysteretic loss :math:`k_j (1 + i \eta_j)`; a single ``eta`` gives
  :math:`Q = 1 / \eta` for every mode; the wires' dissipation dilution
  (:func:`dilution_factors`, :func:`diluted_loss`, :func:`from_gwinc`) is this model with
  :math:`\eta_j = \phi_j / D_j`;
* :class:`Dashpots` -- physical dashpots :math:`c_j` (N s/m) on the relative horizontal
  motion of each link's two ends (link 1: the top bob against the pivot's frame);
* :class:`Anelastic` -- structural loss with a thermoelastic (Debye) peak,
  :math:`\eta_j(\omega) = \eta_j + \delta_j \omega \tau_j / (1 + (\omega \tau_j)^2)`.

None couples a bob to inertial space, so above the resonances a chain of :math:`n` links
on a fixed pivot isolates as :math:`\omega^{-2n}` (structural damping), and viscous damping
ends that roll-off above :math:`\omega = 1 / \beta`.  The hinge springs of a tilting
platform couple each bob to the one two links up as well, so its chain rolls off more
slowly, and by input: driven by a ground translation (:func:`ground_transmissibility`)
the bottom bob falls as :math:`\omega^{-2 \lceil n/2 \rceil}`, driven by the platform's tilt
(:func:`tilt_transmissibility`, which acts on bob 1 only) as
:math:`\omega^{-2 (\lfloor n/2 \rfloor + 1)}`.  :func:`quality_factors` gives every mode's ``Q``
from the complex eigenvalues of the damped chain (a cart chain's: its oscillating modes,
the free translation left out).

The inputs: ground translation (:func:`ground_transmissibility`; the frame-mounted
inertial sensor, :func:`inertial_sensor_response`, :func:`acceleration_sensitivity`), a
force on a bob (:func:`force_response`) and the thermal noise it implies by the
fluctuation-dissipation theorem (:func:`thermal_noise`), a force on the cart
(:func:`cart_force_response`), the hinged platform's tilt (:func:`tilt_transmissibility`,
:func:`tilt_sensor_reading`, :func:`tilt_apparent_acceleration`,
:func:`simulated_tilt_response`) and the ground's tilt about an axis below a wire-hung
chain (:func:`ground_tilt_response`, :func:`ground_tilt_sensor_reading`,
:func:`ground_tilt_apparent_acceleration`).

Every transfer function keeps its relative accuracy however small it gets: the
hinge-less chain is solved as a ladder (a continued fraction), the others
by banded LU on the element-wise :math:`Z`, refined against the residual formed element by
element in double-double arithmetic (a hinge far stiffer than gravity
bends by a tiny fraction of the angles it joins); sensor readings are solved for directly,
relative to the frame, never as a difference of two responses.  The tests hold them
to :math:`10^{-12}` of a 40-digit solve from a thousandth of the lowest mode to 100 times
the highest, with hinges from 0 to :math:`10^{12}` times their links' gravity stiffness.
Everything is assembled in the reduced units of
:func:`pendpaper.modal.reduced_chain` (powers of two: exact), so extreme masses,
lengths or ``g`` do not overflow; a chain beyond the double range, or an ``omega`` at
which the response itself overflows, raises a :class:`ValueError`.  A response that
underflows (far above the resonances) is 0.

The whole suspension (:class:`Suspension`, read from pygwinc by :func:`from_gwinc`): a
bottom stage of massive fibres (:class:`Fiber`: violin modes, the flexure of their bending
lengths, the dilution that follows), frequency-dependent wire and blade loss
(:class:`Anelastic`: the thermoelastic peak), vertical springs whose chain
(:meth:`Suspension.vertical_chain`) has the bounce modes, and the coupling angle that turns
vertical motion into motion along the beam; :func:`thermal_noise` takes
``direction="horizontal"``, ``"vertical"`` or ``"total"``.

What the model has: point masses on massless links (but the fibres of a :class:`Fiber`),
horizontal motion, hinge springs, and the vertical motion of a :class:`Suspension`.  What it
does not: pitch, yaw and roll, rigid bodies, the steel wires' violin modes, the fibres'
longitudinal waves, and the fibres as a two-ended continuum (like pygwinc, the spring the test
mass sees couples it to the mass above) -- for those, a rigid-body suspension model.
"""

from ._damping import Anelastic, Damping, Dashpots, Structural, ViscousLinks
from ._dilution import diluted_loss, dilution_factors
from ._force import force_response, thermal_noise
from ._ground import (
    acceleration_sensitivity,
    cart_force_response,
    ground_transmissibility,
    inertial_sensor_response,
    loglog_slope,
)
from ._ground_tilt import ground_tilt_apparent_acceleration, ground_tilt_response, ground_tilt_sensor_reading
from ._gwinc import from_gwinc
from ._quality import quality_factors
from ._suspension import Fiber, Suspension
from ._tilt import simulated_tilt_response, tilt_apparent_acceleration, tilt_sensor_reading, tilt_transmissibility

__all__ = [
    "Anelastic",
    "Damping",
    "Dashpots",
    "Fiber",
    "Structural",
    "Suspension",
    "ViscousLinks",
    "acceleration_sensitivity",
    "cart_force_response",
    "diluted_loss",
    "dilution_factors",
    "force_response",
    "from_gwinc",
    "ground_tilt_apparent_acceleration",
    "ground_tilt_response",
    "ground_tilt_sensor_reading",
    "ground_transmissibility",
    "inertial_sensor_response",
    "loglog_slope",
    "quality_factors",
    "simulated_tilt_response",
    "thermal_noise",
    "tilt_apparent_acceleration",
    "tilt_sensor_reading",
    "tilt_transmissibility",
]
