r"""Active damping of a hanging suspension: velocity feedback at its top stage, its Q and its noise.

Detectors damp their suspensions' resonances with sensors and actuators on the top stage.  Here an inertial
velocity sensor on the sensed mass (the top bob of a chain hung from the ground, or the cart of a cart chain)
drives an actuator on the same mass with ``F = -c (v + n')``, ``c`` the gain in N s/m and ``n`` the sensor's
noise as a displacement: a damper to inertial space ("sky-hook" damping) that also pushes the sensor's noise
into the chain.  In the paper's coordinates ``q``, with ``b`` the sensed mass's displacement per coordinate
(``l_1`` on :math:`\theta_1`, or 1 on the cart's :math:`\theta_0`), ``d`` the bottom bob's and ``m_g = (l_j T_j)`` the
coupling of a ground displacement ``x_g`` (chains hung from the ground),

    (K - omega^2 M + i omega c b b^T) q = omega^2 m_g x_g - i omega c b (x_g + n),   x_bottom = d^T q (+ x_g),

so the sensor's noise reaches the bottom bob through ``-i omega c d^T Z^-1 b`` and the ground through
``1 + d^T Z^-1 (omega^2 m_g - i omega c b)``.  The gain lowers every mode's Q (until, very high, it clamps the
sensed mass and the modes of the rest ring again) and raises the noise in proportion.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit, to_angular
from .._namespace import set_module
from .._validation import ArgumentTypeError, finite_array, one_of, positive
from .._validation import chain as check_chain
from ..model import Chain

SENSED = ("top", "cart")
"""Where :func:`active_damping` senses and pushes: the top bob (a chain hung from the ground) or the cart."""


def _spectrum(name: str, value: ArrayLike, size: int) -> NDArray[np.float64]:
    try:
        raw = np.atleast_1d(np.asarray(value))
    except (TypeError, ValueError):
        raw = np.array([object()])
    if isinstance(value, (str, bytes)) or raw.dtype == bool or not np.issubdtype(raw.dtype, np.number) \
            or np.iscomplexobj(raw):
        raise ArgumentTypeError(f"{name} must be a spectrum in m/sqrt(Hz), real numbers, got {value!r}")
    arr = raw.astype(float)
    if arr.ndim != 1 or not np.all(np.isfinite(arr)) or np.any(arr < 0) or arr.size not in (1, size):
        raise ValueError(f"{name} must be a spectrum >= 0 in m/sqrt(Hz), one number or one per frequency, got "
                         f"{value!r}")
    return np.broadcast_to(arr, (size,))


@dataclass(frozen=True, eq=False)
class ActiveDamping:
    """Velocity feedback on one mass of a hanging chain, for a range of gains (:func:`active_damping`).

    Attributes
    ----------
    chain : Chain
    at : {"top", "cart"}
        The sensed and pushed mass.
    gains : ndarray, shape (G,)
        The gains ``c``, N s/m.

    Examples
    --------
    >>> import pendpaper as pp
    >>> d = pp.feedback.active_damping(pp.Chain.uniform(3, "fixed"), [1.0])
    >>> gain = d.balanced_gain(10.0, 1e-10, 1e-9)  # at 10 Hz: sensor noise 1e-10, ground 1e-9 m/sqrt(Hz)
    >>> bool(abs(d.noise_to_bottom(10.0, 1e-10, gain)[0] / d.ground_to_bottom(10.0, 1e-9, gain)[0] - 1) < 1e-9)
    True
    """

    chain: Chain
    at: str
    gains: NDArray[np.float64]

    def _vectors(self) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """``b`` (sensed mass), ``d`` (bottom bob) and ``m_g`` (ground coupling) over the paper's coordinates."""
        c = self.chain
        cart = int(c.pivot == "cart")
        b = np.zeros(c.ndof)
        b[0 if self.at == "cart" else cart] = 1.0 if self.at == "cart" else c.lengths[0]
        d = np.r_[np.ones(cart), c.lengths]
        ground = np.r_[np.zeros(cart), c.lengths * c.hanging_mass]
        return b, d, ground

    def poles(self, gain: float) -> NDArray[np.complex128]:
        """The closed loop's eigenvalues at ``gain`` (N s/m), 1/s."""
        c = positive("gain", gain, allow_zero=True)
        m, k = self.chain.mass_matrix(), self.chain.stiffness_matrix()
        b = self._vectors()[0]
        nd = self.chain.ndof
        a = np.zeros((2 * nd, 2 * nd))
        a[:nd, nd:] = np.eye(nd)
        a[nd:, :nd] = -np.linalg.solve(m, k)
        a[nd:, nd:] = -np.linalg.solve(m, c * np.outer(b, b))
        return np.linalg.eigvals(a)

    def quality(self) -> NDArray[np.float64]:
        """The quality factor ``Q = |s| / (2 |Re s|)`` of every mode at every gain, shape ``(G, n)``.

        Modes are matched to the undamped ones by frequency; an overdamped mode (no oscillating root left) is
        ``nan``, an undamped one ``inf``.  The cart's rigid-body mode is not counted.
        """
        m, k = self.chain.mass_matrix(), self.chain.stiffness_matrix()
        w2 = np.sort(np.linalg.eigvals(np.linalg.solve(m, k)).real)
        open_loop = np.sqrt(np.clip(w2, 0.0, None))[-self.chain.n:]
        out = np.full((self.gains.size, self.chain.n), np.nan)
        for g, c in enumerate(self.gains):
            s = self.poles(float(c))
            s = list(s[s.imag > 1e-9 * max(1.0, float(np.abs(s).max()))])
            for j, w in enumerate(open_loop):
                if not s:
                    break
                near = int(np.argmin([abs(abs(x) - w) for x in s]))
                x = s.pop(near)
                undamped = abs(x.real) <= 1e-12 * abs(x)  # round-off of an undamped mode
                out[g, j] = np.inf if undamped else abs(x) / (2 * abs(x.real))
        return out

    def _response(self, gain: float, omega: NDArray[np.float64]) -> tuple[NDArray[np.complex128], ...]:
        b, d, ground = self._vectors()
        m, k = self.chain.mass_matrix(), self.chain.stiffness_matrix()
        noise, seismic = [], []
        for w in omega:
            z = k - w**2 * m + 1j * w * gain * np.outer(b, b)
            noise.append(-1j * w * gain * (d @ np.linalg.solve(z, b)))
            if self.chain.pivot != "cart":
                seismic.append(1.0 + d @ np.linalg.solve(z, w**2 * ground - 1j * w * gain * b))
        return np.array(noise), np.array(seismic)

    def noise_to_bottom(self, frequencies: ArrayLike, sensor_noise: ArrayLike, gain: float, *,
                        unit: str = "Hz") -> NDArray[np.float64]:
        """The bottom bob's motion from the sensor's noise, m/sqrt(Hz), at ``frequencies`` (in ``unit``).

        ``sensor_noise`` is the sensor's displacement noise, m/sqrt(Hz): one number (white) or one per frequency.
        """
        omega = np.atleast_1d(np.asarray(to_angular(finite_array("frequencies", np.atleast_1d(frequencies)),
                                                    check_unit(unit)), dtype=float))
        n = _spectrum("sensor_noise", sensor_noise, omega.size)
        return np.abs(self._response(positive("gain", gain, allow_zero=True), omega)[0]) * n

    def ground_to_bottom(self, frequencies: ArrayLike, ground: ArrayLike, gain: float, *,
                         unit: str = "Hz") -> NDArray[np.float64]:
        """The bottom bob's motion from the ground's, m/sqrt(Hz) (``ground`` in m/sqrt(Hz)); chains hung from
        the ground only (not the cart's)."""
        if self.chain.pivot == "cart":
            raise ValueError("ground applies only to a chain hung from the ground (pivot 'fixed' or 'tilt'), got "
                             "pivot='cart'")
        omega = np.atleast_1d(np.asarray(to_angular(finite_array("frequencies", np.atleast_1d(frequencies)),
                                                    check_unit(unit)), dtype=float))
        x = _spectrum("ground", ground, omega.size)
        return np.abs(self._response(positive("gain", gain, allow_zero=True), omega)[1]) * x

    def balanced_gain(self, frequency: float, sensor_noise: float, ground: float, *, unit: str = "Hz") -> float:
        r"""The gain, N s/m, at which the sensor's noise and the ground move the bottom bob equally at
        ``frequency``: below it the ground's motion dominates there, above it the sensor's noise.

        Raises
        ------
        ValueError
            If no gain from 1e-6 to 1e6 times :math:`m_{total}\, \omega_1` balances them.
        """
        f = positive("frequency", frequency)
        n, x = positive("sensor_noise", sensor_noise), positive("ground", ground)
        m = self.chain.mass_matrix()
        scale = self.chain.total_mass * float(np.sqrt(np.abs(np.linalg.eigvals(
            np.linalg.solve(m, self.chain.stiffness_matrix()))).max()))

        def excess(log_gain: float) -> float:
            c = float(np.exp(log_gain))
            return float(np.log(self.noise_to_bottom(f, n, c, unit=unit)[0] / self.ground_to_bottom(f, x, c,
                                                                                                    unit=unit)[0]))

        lo, hi = np.log(scale * 1e-6), np.log(scale * 1e6)
        if excess(lo) * excess(hi) > 0:
            raise ValueError(f"no gain from {np.exp(lo):.3g} to {np.exp(hi):.3g} N s/m balances the sensor noise "
                             f"{sensor_noise!r} and the ground {ground!r} at {frequency!r} {unit}")
        return float(np.exp(scipy.optimize.brentq(excess, lo, hi, xtol=1e-12, rtol=1e-12)))


@set_module("pendpaper.feedback")
def active_damping(chain: Chain, gains: ArrayLike, *, at: str | None = None) -> ActiveDamping:
    """Velocity feedback on the top stage of a hanging chain (or on its cart): Q and noise against the gain.

    Parameters
    ----------
    chain : Chain
        The hanging chain.
    gains : array_like, 1-D
        Feedback gains ``c`` >= 0, N s/m (the force ``F = -c v`` on the sensed mass).
    at : {"top", "cart"}, optional
        The sensed and pushed mass: the top bob (default for a chain hung from the ground) or the cart (default,
        and the only choice, for a cart chain).

    Returns
    -------
    ActiveDamping
        ``.quality()`` (every mode's Q at every gain), ``.noise_to_bottom()``, ``.ground_to_bottom()`` and
        ``.balanced_gain()``.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> d = pp.feedback.active_damping(pp.Chain.uniform(2, "fixed"), [0.0, 1.0, 5.0])
    >>> d.quality().round(2)
    array([[  inf,   inf],
           [16.41,  6.76],
           [ 3.55,  1.27]])
    """
    chain = check_chain("chain", chain)
    where = one_of("at", at, SENSED) if at is not None else ("cart" if chain.pivot == "cart" else "top")
    if (where == "cart") != (chain.pivot == "cart"):
        raise ValueError(f"at={where!r} needs {'a cart chain' if where == 'cart' else 'a chain without a cart'}, "
                         f"got pivot={chain.pivot!r}")
    g = finite_array("gains", np.atleast_1d(gains))
    if np.any(g < 0):
        raise ValueError(f"gains must be >= 0 (N s/m), got {gains!r}")
    return ActiveDamping(chain, where, g)
