r"""A force on a bob: the receptance :math:`x_b / F_a`, and the thermal noise it implies (fluctuation-dissipation)."""

from __future__ import annotations

import numpy as np
import scipy.constants
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import ArgumentTypeError, positive
from ..model import Chain
from ._damping import Damping
from ._dynamics import dissipation, driven, dynamics, finite, frequencies, refined, scaled
from ._suspension import Suspension

BOLTZMANN = scipy.constants.k
"""The Boltzmann constant, J/K (exact in the SI)."""
DIRECTIONS = ("horizontal", "vertical", "total")
"""The directions of :func:`thermal_noise`."""


def _receptance(chain: Chain, w: NDArray[np.float64], damping: Damping, at: int):
    """The dynamics and the bobs' positions (reduced units, pivot first) under a unit force on bob ``at``, as the
    unevaluated sum of the solve and its last correction (:func:`~pendpaper.response._dynamics.refined`)."""
    d = dynamics(chain, w, damping)
    force = np.zeros((w.size, chain.n), dtype=complex)
    force[:, at - 1] = 1.0
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        x, tail = refined(d, force)
    zero = np.zeros((w.size, 1))
    return d, np.concatenate((zero, x), axis=1), np.concatenate((zero, tail), axis=1)


@set_module("pendpaper.response")
def force_response(
    chain: Chain, omega: ArrayLike, damping: Damping, *, at: int | None = None, bob: int | None = None,
    unit: str = "rad/s",
) -> NDArray[np.complex128]:
    r"""Horizontal displacement of bob ``bob`` per unit horizontal force on bob ``at``, :math:`x_b / F_a` in m/N.

    The pivot (fixed, or the tilting platform) stays put; the force :math:`F e^{i \omega t}`
    acts on one bob (a coil-magnet actuator between that stage and its cage, say).
    The matrix of these receptances is :math:`Z(\omega)^{-1}`: symmetric (reciprocity,
    :math:`x_i / F_j = x_j / F_i`), equal to the static compliance :math:`K^{-1}` at :math:`\omega = 0`
    (for a fixed pivot :math:`[K^{-1}]_{ij} = \sum_{l \le \min(i, j)} 1 / k_l`, the link springs in
    series), and :math:`-1 / (m_b \omega^2)` on the diagonal far above the resonances.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot.
    omega : float or array_like
        Frequencies in ``unit``, >= 0.
    damping : ViscousLinks, Structural or Dashpots
        The damping model.
    at, bob : int, optional
        The driven bob and the observed bob, 1-based (top = 1); each defaults to the bottom one, ``n``.
    unit : {"rad/s", "Hz"}
        The unit of ``omega``.

    Returns
    -------
    ndarray of complex, shape (len(omega),)
        In m/N.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> one = pp.Chain.fixed([1.0], [1.0])  # k = m g / l = 9.81 N/m
    >>> h = pp.response.force_response(one, [0.0, 100.0], pp.response.Structural(0.0))
    >>> [f"{x.real:.6g}" for x in h], f"{1 / 9.81:.6g}", f"{1 / (9.81 - 100.0**2):.6g}"
    (['0.101937', '-0.000100098'], '0.101937', '-0.000100098')
    """
    b = driven(chain, damping, bob, ("fixed", "tilt"), "a force on a bob")
    a = driven(chain, damping, at, ("fixed", "tilt"), "a force on a bob", name="at")
    w = frequencies(omega, positive=False, unit=unit)
    d, u, tail = _receptance(chain, w, damping, a)
    return finite(scaled(u[:, b] + tail[:, b], -int(d.units.mass[0] + 2 * d.units.time[0])), w)


def _horizontal_noise(chain: Chain, w: NDArray[np.float64], damping: Damping, temperature: float, bob: int
                      ) -> NDArray[np.float64]:
    """The one-sided PSD of bob ``bob``'s horizontal thermal motion, m^2/Hz, by the FDT (``w`` in rad/s)."""
    d, u, tail = _receptance(chain, w, damping, bob)
    with np.errstate(over="ignore", under="ignore"):
        loss = np.ldexp(dissipation(d, u, tail), -int(d.units.mass[0] + 2 * d.units.time[0]))  # -Im(x_b / F_b), m/N
        return finite((4 * BOLTZMANN * temperature * loss / w).astype(complex), w).real


@set_module("pendpaper.response")
def thermal_noise(
    chain: Chain, omega: ArrayLike, damping: Damping | Suspension, *, temperature: float = 293.15,
    bob: int | None = None, unit: str = "rad/s", direction: str = "horizontal",
) -> NDArray[np.float64]:
    r"""The thermal motion of a bob: its displacement amplitude spectral density in m/sqrt(Hz).

    By the fluctuation-dissipation theorem the one-sided power spectral density of
    :math:`x_b` is :math:`S_x = 4 k_B T\, |\operatorname{Im}(x_b / F_b)| / \omega` (:math:`\omega` in rad/s; per Hz),
    and this returns :math:`\sqrt{S_x}`.  :math:`\operatorname{Im}(x_b / F_b)` is formed from the dissipation
    itself: with :math:`x = Z^{-1} e_b`, :math:`-\operatorname{Im} x_b = x^{\mathsf H} \operatorname{Im}(Z)\, x`,
    the sum of every element's loss times its deformation squared (:math:`\ge 0`), rather than as the small
    imaginary part of the complex receptance -- so a loss angle of :math:`10^{-10}` is resolved to its
    own digits, not to :math:`10^{-16} / 10^{-10}`.

    Parameters
    ----------
    chain : Chain
        A chain with a ``"fixed"`` or ``"tilt"`` pivot.
    omega : float or array_like
        Frequencies in ``unit``, > 0.
    damping : ViscousLinks, Structural, Dashpots, Anelastic or Suspension
        The loss model: :class:`~pendpaper.response.Structural` (e.g. the wires' diluted loss,
        :func:`~pendpaper.response.diluted_loss`) for internal friction, whose thermal noise
        falls as :math:`\omega^{-5/2}` above the resonances; the viscous models for velocity damping;
        a :class:`~pendpaper.response.Suspension` (:func:`~pendpaper.response.from_gwinc`) for the
        whole suspension, massive fibre and vertical springs.
    temperature : float
        In K, > 0 (default 293.15 K, 20 C).
    bob : int, optional
        Which bob, 1-based; default the bottom one (the test mass).
    unit : {"rad/s", "Hz"}
        The unit of ``omega``; the result is per sqrt(Hz) either way.
    direction : {"horizontal", "vertical", "total"}
        ``"horizontal"``: the bob's horizontal motion :math:`x`; ``"vertical"``: its vertical motion :math:`z`
        (the chain of :meth:`Suspension.vertical_chain <pendpaper.response.Suspension.vertical_chain>`);
        ``"total"``: its motion along a beam tilted by the suspension's ``coupling`` angle :math:`\theta`,
        :math:`\sqrt{S_x + \theta^2 S_z}`.  The last two need a ``Suspension`` with vertical springs.

    Returns
    -------
    ndarray, shape (len(omega),)
        In m/sqrt(Hz); 0 for a lossless chain.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> from scipy.constants import k as k_B
    >>> one = pp.Chain.fixed([40.0], [0.6])  # far above the resonance: sqrt(4 k_B T eta k / (m^2 omega^5))
    >>> k, w = 40.0 * 9.81 / 0.6, 2 * np.pi * 10.0
    >>> x = pp.response.thermal_noise(one, 10.0, pp.response.Structural(1e-6), temperature=290.0, unit="Hz")[0]
    >>> f"{x:.4e}", f"{np.sqrt(4 * k_B * 290.0 * 1e-6 * k / ((k - 40.0 * w**2) ** 2 + (1e-6 * k) ** 2) / w):.4e}"
    ('2.5963e-18', '2.5963e-18')
    >>> sus = pp.response.Suspension(pp.response.Structural(1e-6), vertical=[4e4],
    ...                              vertical_loss=pp.response.Structural(1e-4), coupling=1e-3)
    >>> h, z, t = (pp.response.thermal_noise(one, 10.0, sus, temperature=290.0, unit="Hz", direction=d)[0]
    ...            for d in ("horizontal", "vertical", "total"))
    >>> f"{t:.4e}", f"{np.hypot(h, 1e-3 * z):.4e}"
    ('2.6104e-18', '2.6104e-18')
    """
    if not isinstance(direction, str):
        raise ArgumentTypeError(f"direction must be one of {DIRECTIONS}, got {direction!r}")
    if direction not in DIRECTIONS:
        raise ValueError(f"direction must be one of {DIRECTIONS}, got {direction!r}")
    b = driven(chain, damping, bob, ("fixed", "tilt"), "a thermal noise")
    t = positive("temperature", temperature)
    w = frequencies(omega, positive=True, unit=unit)
    if direction != "horizontal" and not (isinstance(damping, Suspension) and damping.vertical is not None):
        raise ValueError(f"direction={direction!r} needs damping to be a Suspension with vertical springs, got "
                         f"{damping!r}")
    power = np.zeros(w.size)
    if direction != "vertical":
        power = _horizontal_noise(chain, w, damping, t, b)
    if direction != "horizontal":
        if direction == "total" and np.isnan(damping.coupling):
            raise ValueError("direction='total' needs the suspension's coupling angle, got coupling=nan (give "
                             "from_gwinc the whole ifo, or coupling=)")
        vertical, loss = damping.vertical_chain(chain)
        z = _horizontal_noise(vertical, w, loss, t, b)
        power = z if direction == "vertical" else power + damping.coupling**2 * z
    return np.sqrt(power)
