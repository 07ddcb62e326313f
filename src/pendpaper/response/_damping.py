r"""The damping models: loss per link (and hinge), as complex factors on each element's stiffness.

Link :math:`j` of a chain is, in horizontal bob positions (:mod:`pendpaper.model`), a
spring :math:`k_j = g T_j / l_j` between :math:`u_{j-1}` and :math:`u_j` (:math:`u_0` the pivot's
frame); on a tilting pivot hinge :math:`j` adds :math:`\tfrac12 k_{rj} (\theta_j - \theta_{j-1})^2`
(:math:`\theta_0` the platform).  A damping model says how each of these elements
dissipates at the angular frequency :math:`\omega`: the dynamic stiffness is

.. math::

    Z(\omega) = \sum_j a_j(\omega)\, k_j\, e_j e_j^{\mathsf T}
              + \sum_j b_j(\omega)\, k_{rj}\, h_j h_j^{\mathsf T} - \omega^2 M,

with :math:`e_j` the link's relative displacement, :math:`h_j` the hinge's relative angle,
and complex factors :math:`a_j` (the link's spring) and :math:`b_j` (its hinge).  Every
model acts on relative motion only: a rigid translation of the whole chain and
its frame costs nothing, so none couples a bob to inertial space.

* :class:`ViscousLinks` -- a dashpot :math:`\beta_j k` across link :math:`j`'s spring and hinge:
  :math:`a_j = b_j = 1 + i \omega \beta_j`.
* :class:`Structural` -- hysteretic loss: :math:`a_j = b_j = 1 + i \eta_j`.
* :class:`Dashpots` -- a physical dashpot :math:`c_j` (N s/m) on the relative horizontal
  motion of link :math:`j`'s two ends (link 1: the top bob against the pivot's frame):
  :math:`a_j = 1 + i \omega c_j / k_j`, :math:`b_j = 1` (hinges undamped).
* :class:`Anelastic` -- hysteretic loss with one thermoelastic (Debye) relaxation per link,
  :math:`a_j = b_j = 1 + i \left(\eta_j + \delta_j \omega \tau_j / (1 + \omega^2 \tau_j^2)\right)` (Zener's
  standard anelastic solid to first order in the loss): a wire's or a blade's loss angle
  as pygwinc computes it, with the thermoelastic peak at :math:`\omega = 1 / \tau_j`.

A parameter is a scalar (every link alike) or one value per link, top first; the
length is checked against the chain when the model is used.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .._validation import positive, positive_array


def _parameter(name: str, value: object) -> float | NDArray[np.float64]:
    """A scalar ``>= 0`` as a float, or a 1-D array of finite values ``>= 0`` (read-only)."""
    if np.ndim(value) == 0 and not isinstance(value, (str, bytes)):
        return positive(name, value, allow_zero=True)
    arr = positive_array(name, value, allow_zero=True)
    if arr.size == 0:
        raise ValueError(f"{name} must be a scalar or one value per link, got {value!r}")
    arr.setflags(write=False)
    return arr


def _per_link(name: str, value: float | NDArray[np.float64], n: int) -> NDArray[np.float64]:
    """``value`` broadcast to the chain's ``n`` links; a ValueError naming ``name`` for a wrong length."""
    if np.ndim(value) == 0:
        return np.full(n, float(value))
    arr = np.asarray(value)
    if arr.size != n:
        raise ValueError(f"{name} must be a scalar or hold one value per link ({n}), got {arr.size}: {value!r}")
    return arr


def _single(name: str, value: float | NDArray[np.float64]) -> float:
    if np.ndim(value) == 0 or np.ptp(value) == 0:
        return float(np.asarray(value).flat[0])
    raise ValueError(f"{name} must be one value for the whole chain for a single factor s(omega), got {value!r}")


def _repr(name: str, value: float | NDArray[np.float64]) -> str:
    return f"{name}={value!r}" if np.ndim(value) == 0 else f"{name}={np.asarray(value).tolist()!r}"


@dataclass(frozen=True, repr=False)
class ViscousLinks:
    r"""Viscous dashpots in parallel with every link (and hinge) spring: :math:`c_j = \beta_j k_j`.

    Parameters
    ----------
    beta : float or array_like
        Seconds, >= 0: one value for every link, or one per link (top first).  With a
        single ``beta`` the damping is :math:`C = \beta K` and mode :math:`r` has the damping
        ratio :math:`\zeta_r = \beta \omega_r / 2`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.response.ViscousLinks([0.1, 0, 0, 0])  # the top stage damped only
    ViscousLinks(beta=[0.1, 0.0, 0.0, 0.0])
    """

    beta: float | NDArray[np.float64]

    def __post_init__(self) -> None:
        object.__setattr__(self, "beta", _parameter("beta", self.beta))

    def __repr__(self) -> str:
        return f"ViscousLinks({_repr('beta', self.beta)})"

    def factors(self, omega: NDArray[np.float64], springs: NDArray[np.float64],
                lengths: NDArray[np.float64] | None = None) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        r"""``(a, b)``, shape ``(len(omega), n)``: :math:`1 + i \omega \beta_j` for the links and the hinges alike."""
        a = 1 + 1j * omega[:, None] * _per_link("beta", self.beta, springs.size)[None, :]
        return a, a

    def factor(self, omega: NDArray[np.float64]) -> NDArray[np.complex128]:
        r""":math:`s(\omega) = 1 + i \omega \beta` of a single ``beta`` (:math:`Z = s K - \omega^2 M`)."""
        return 1 + 1j * np.asarray(omega) * _single("beta", self.beta)

    def uniform(self) -> bool:
        """Whether every link has the same ``beta``."""
        return bool(np.ptp(self.beta) == 0) if np.ndim(self.beta) else True


@dataclass(frozen=True, repr=False)
class Structural:
    r"""Structural (hysteretic) damping: link :math:`j`'s spring (and hinge) becomes :math:`k_j (1 + i \eta_j)`.

    Parameters
    ----------
    eta : float or array_like
        Loss factor, >= 0: one for every link, or one per link (top first).  With a
        single ``eta`` every mode's quality factor is exactly :math:`Q = 1 / \eta`
        (:func:`pendpaper.response.quality_factors`); the wires' diluted loss
        (:func:`pendpaper.response.diluted_loss`) is a ``Structural`` model with one
        :math:`\eta_j = \phi_j / D_j` per stage.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.response.Structural(1e-3), pp.response.Structural([1e-3, 0.0])
    (Structural(eta=0.001), Structural(eta=[0.001, 0.0]))
    """

    eta: float | NDArray[np.float64]

    def __post_init__(self) -> None:
        object.__setattr__(self, "eta", _parameter("eta", self.eta))

    def __repr__(self) -> str:
        return f"Structural({_repr('eta', self.eta)})"

    def factors(self, omega: NDArray[np.float64], springs: NDArray[np.float64],
                lengths: NDArray[np.float64] | None = None) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        r"""``(a, b)``, shape ``(len(omega), n)``: :math:`1 + i \eta_j` at every frequency."""
        eta = _per_link("eta", self.eta, springs.size)
        a = np.broadcast_to(1 + 1j * eta, (omega.size, springs.size)).copy()
        return a, a

    def factor(self, omega: NDArray[np.float64]) -> NDArray[np.complex128]:
        r""":math:`s(\omega) = 1 + i \eta` of a single ``eta``, at every frequency (:math:`Z = s K - \omega^2 M`)."""
        return np.full(np.shape(omega), 1 + 1j * _single("eta", self.eta))

    def uniform(self) -> bool:
        """Whether every link has the same ``eta``."""
        return bool(np.ptp(self.eta) == 0) if np.ndim(self.eta) else True


@dataclass(frozen=True, repr=False)
class Dashpots:
    r"""Physical dashpots, one per link, on the relative horizontal motion of the link's two ends.

    Dashpot :math:`j` (N s/m) pushes on bob :math:`j` with :math:`-c_j (\dot u_j - \dot u_{j-1})` and on the
    mass above with the opposite force; dashpot 1 acts between the top bob and the
    pivot's frame (the ground, the tilting platform or the cart).  The hinges of a
    tilting pivot stay undamped.

    Parameters
    ----------
    c : float or array_like
        N s/m, >= 0: one for every link, or one per link (top first).

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.response.Dashpots([5.0, 0.0, 0.0, 0.0])  # an eddy-current damper on the top stage only
    Dashpots(c=[5.0, 0.0, 0.0, 0.0])
    """

    c: float | NDArray[np.float64]

    def __post_init__(self) -> None:
        object.__setattr__(self, "c", _parameter("c", self.c))

    def __repr__(self) -> str:
        return f"Dashpots({_repr('c', self.c)})"

    def factors(self, omega: NDArray[np.float64], springs: NDArray[np.float64],
                lengths: NDArray[np.float64] | None = None) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        r"""``(a, b)``: :math:`a_j = 1 + i \omega c_j / k_j` (``springs`` the :math:`k_j` in N/m), :math:`b_j = 1`."""
        c = _per_link("c", self.c, springs.size)
        with np.errstate(over="ignore", under="ignore"):
            a = 1 + 1j * omega[:, None] * (c / springs)[None, :]
        return a, np.ones_like(a)

    def uniform(self) -> bool:
        """Dashpots are never a multiple of the stiffness (the springs differ from link to link)."""
        return False


@dataclass(frozen=True, repr=False)
class Anelastic:
    r"""Structural loss with thermoelastic relaxation: :math:`\eta_j + \delta_j \omega\tau_j / (1 + \omega^2\tau_j^2)`.

    The loss of a wire bending at its clamps, or of a blade spring, as pygwinc computes it
    (``gwinc.suspension.wireTELoss``, ``bladeTELoss``): a frequency-independent part (bulk and
    surface loss) and Zener's thermoelastic peak of height :math:`\delta_j / 2` at :math:`\omega = 1 / \tau_j`.
    Link :math:`j`'s spring (and hinge) becomes :math:`k_j (1 + i \eta_j(\omega))`.

    Parameters
    ----------
    eta : float or array_like
        The frequency-independent loss, >= 0: one value, or one per link (top first).
    delta : float or array_like
        The relaxation strength, >= 0 (for a diluted wire, its thermoelastic :math:`\Delta` over the dilution).
    tau : float or array_like
        The relaxation time in s, >= 0.

    Examples
    --------
    >>> import pendpaper as pp
    >>> loss = pp.response.Anelastic(1e-6, delta=2e-6, tau=1e-2)  # the peak at omega = 100 rad/s
    >>> loss.loss([10.0, 100.0, 1000.0], 1).ravel().round(10).tolist()
    [1.198e-06, 2e-06, 1.198e-06]
    """

    eta: float | NDArray[np.float64]
    delta: float | NDArray[np.float64] = 0.0
    tau: float | NDArray[np.float64] = 0.0

    def __post_init__(self) -> None:
        for name in ("eta", "delta", "tau"):
            object.__setattr__(self, name, _parameter(name, getattr(self, name)))

    def __repr__(self) -> str:
        return f"Anelastic({_repr('eta', self.eta)}, {_repr('delta', self.delta)}, {_repr('tau', self.tau)})"

    def loss(self, omega: object, n: int) -> NDArray[np.float64]:
        r""":math:`\eta_j(\omega)`, shape ``(len(omega), n)``, at angular frequencies ``omega`` (rad/s), ``n`` links."""
        w = np.atleast_1d(np.asarray(omega, dtype=float))[:, None]
        eta, delta, tau = (_per_link(name, getattr(self, name), n)[None, :] for name in ("eta", "delta", "tau"))
        with np.errstate(over="ignore"):
            wt = w * tau
            return eta + delta * np.where(np.isinf(wt), 0.0, wt / (1 + wt**2))

    def factors(self, omega: NDArray[np.float64], springs: NDArray[np.float64],
                lengths: NDArray[np.float64] | None = None) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        r"""``(a, b)``, shape ``(len(omega), n)``: :math:`1 + i \eta_j(\omega)`."""
        a = 1 + 1j * self.loss(omega, springs.size)
        return a, a

    def uniform(self) -> bool:
        """Never: the relaxation makes the loss depend on frequency (a ``Structural`` model is the uniform case)."""
        return False


Damping = ViscousLinks | Structural | Dashpots | Anelastic
"""A damping model: :class:`ViscousLinks`, :class:`Structural`, :class:`Dashpots` or :class:`Anelastic`."""
DAMPING_MODELS = (ViscousLinks, Structural, Dashpots, Anelastic)
"""The damping models, for ``isinstance`` checks."""

