"""The full nonlinear equations of motion, time integration, spectra and backbone curves.

The paper linearizes its Lagrangians (eqs. 26-28, 69-70) and studies only the
small-oscillation frequencies.  Here the Lagrangians are kept whole.

Coordinates are the paper's: the link angles ``theta_1 ... theta_n`` from the
downward vertical (absolute angles, top link first), preceded for the cart pivot
by the cart position ``theta_0`` in metres.  For the tilt pivot the angle of link
1 is its absolute angle ``theta'_1 = theta_1 + alpha`` (eq. 59), which is the
paper's ``theta_1`` at zero tilt.  With ``T_j = m_j + ... + m_n``:

* kinetic energy ``T = qdot^T M(q) qdot / 2`` with
  ``M_ij = l_i l_j T_max(i,j) cos(theta_i - theta_j)`` and, for the cart,
  ``M_00 = m_0 + sum m`` and ``M_0j = l_j T_j cos(theta_j)`` (eqs. 23, 62);
* potential energy, zero in the hanging rest state,
  ``V = g sum_j l_j T_j (1 - cos theta_j)`` (eqs. 24, 66), plus for the tilt
  pivot the hinge springs
  ``k_r1 (theta_1 - alpha)^2 / 2 + sum_{i>=2} k_ri (theta_i - theta_{i-1})^2 / 2``
  (eq. 67), with the platform tilt ``alpha(t)`` a prescribed input (default 0:
  free vibration).

The Euler-Lagrange equations are ``M(q) qddot = f(q, qdot, t)`` with

* ``f_j = -sum_k l_j l_k T_max(j,k) sin(theta_j - theta_k) thetadot_k^2
  - g l_j T_j sin(theta_j) - dV_hinge/dtheta_j`` for the angles,
* ``f_0 = sum_j l_j T_j sin(theta_j) thetadot_j^2`` for the cart.

At ``q = 0`` the matrix ``M(q)`` and the Hessian of ``V`` are the paper's linear
``M`` and ``K`` (:mod:`pendpaper.matrices`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.integrate
import scipy.optimize
import scipy.special
from numpy.typing import ArrayLike, NDArray
from scipy.linalg.lapack import dposv

from ._validation import finite, integer, positive
from .chain import Chain
from .matrices import hinge_difference
from .modal import modes as linear_modes
from .modal import natural_frequencies

Alpha = float | Callable[[float], float]
"""A platform tilt: a constant angle in rad, or a function of time ``alpha(t)``."""

METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
BOTTOM_X = "bottom-x"
KAISER_BETA = 14.0
"""Shape of the Kaiser window of :func:`spectrum`: side lobes below -105 dB."""
MAIN_LOBE = 4.6
"""Half-width of that window's main lobe (its first zero), in resolution bins ``2 pi / duration``."""


# ---------------------------------------------------------------------------- validation
def _check_chain(chain: object) -> Chain:
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a pendpaper.Chain, got {chain!r}")
    return chain


def _vector(name: str, value: object, size: int) -> NDArray[np.float64]:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be {size} real numbers, got {value!r}") from exc
    if arr.shape != (size,) or not np.isfinite(arr).all():
        raise ValueError(f"{name} must be {size} finite real numbers (one per coordinate), got {value!r}")
    return arr


def _check_alpha(chain: Chain, alpha: object) -> Alpha:
    if callable(alpha):
        if chain.pivot != "tilt":
            raise ValueError(f"alpha (the platform tilt) applies only to pivot='tilt', got a function for "
                             f"pivot={chain.pivot!r}")
        return alpha  # type: ignore[return-value]
    angle = finite("alpha", alpha)
    if angle != 0 and chain.pivot != "tilt":
        raise ValueError(f"alpha (the platform tilt) applies only to pivot='tilt', got {alpha!r} for "
                         f"pivot={chain.pivot!r}")
    return angle


def _tilt_of(alpha: Alpha) -> Callable[[float], float]:
    """``alpha(t)`` as a checked function of time: a :class:`ValueError` for a value that is not a finite angle."""
    if not callable(alpha):
        return lambda t: alpha

    def tilt(t: float) -> float:
        return finite(f"alpha(t) at t = {float(t)!r}", alpha(t))

    return tilt


# ---------------------------------------------------------------------------- the model
class _Model:
    """The chain's constants, arranged for fast evaluation of ``M(q)``, ``f`` and the energies.

    Every method broadcasts over leading axes: ``q`` and ``qdot`` have shape ``(..., ndof)``.
    """

    def __init__(self, chain: Chain) -> None:
        idx = np.arange(chain.n)
        tail = chain.hanging_mass
        self.cart = int(chain.pivot == "cart")
        self.ndof = chain.ndof
        self.lengths = chain.lengths
        self.inertia = np.outer(chain.lengths, chain.lengths) * tail[np.maximum.outer(idx, idx)]
        self.moment = chain.lengths * tail  # l_j T_j
        self.weight = chain.g * self.moment  # g l_j T_j
        self.total = (chain.cart_mass or 0.0) + chain.total_mass
        self.masses = chain.masses
        self.cart_mass = chain.cart_mass or 0.0
        self.stiffness = chain.stiffness

    def _hinge_stretch(self, theta: NDArray[np.float64], alpha: ArrayLike) -> NDArray[np.float64]:
        """``theta_i - theta_{i-1}`` with ``theta_0 = alpha``: the angle across each hinge."""
        stretch = theta.copy()
        stretch[..., 1:] -= theta[..., :-1]
        stretch[..., 0] -= alpha
        return stretch

    def dynamics(
        self, q: NDArray[np.float64], qdot: NDArray[np.float64], alpha: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``M(q)`` and ``f(q, qdot)``, sharing the trigonometry (this is the integrator's inner loop)."""
        theta, rate2 = q[..., self.cart :], qdot[..., self.cart :] ** 2
        across = theta[..., :, None] - theta[..., None, :]
        m_theta = self.inertia * np.cos(across)
        sin_theta = np.sin(theta)
        f = -((self.inertia * np.sin(across)) @ rate2[..., None])[..., 0] - self.weight * sin_theta
        if self.stiffness is not None:
            torque = self.stiffness * self._hinge_stretch(theta, alpha)
            f[..., :-1] += torque[..., 1:]
            f -= torque
        if not self.cart:
            return m_theta, f
        m = np.empty((*q.shape[:-1], self.ndof, self.ndof))
        m[..., 0, 0] = self.total
        m[..., 0, 1:] = m[..., 1:, 0] = self.moment * np.cos(theta)
        m[..., 1:, 1:] = m_theta
        f0 = (sin_theta * rate2) @ self.moment
        return m, np.concatenate((f0[..., None], f), axis=-1)

    def potential(self, q: NDArray[np.float64], alpha: ArrayLike) -> NDArray[np.float64]:
        theta = q[..., self.cart:]
        v = np.sum(self.weight * (1.0 - np.cos(theta)), axis=-1)
        if self.stiffness is not None:
            v = v + 0.5 * np.sum(self.stiffness * self._hinge_stretch(theta, alpha) ** 2, axis=-1)
        return v

    def kinetic(self, q: NDArray[np.float64], qdot: NDArray[np.float64]) -> NDArray[np.float64]:
        """From the bob velocities (eqs. 22-23), independently of :meth:`dynamics`."""
        theta, rate = q[..., self.cart:], qdot[..., self.cart:]
        vx = np.cumsum(self.lengths * rate * np.cos(theta), axis=-1)
        vy = np.cumsum(self.lengths * rate * np.sin(theta), axis=-1)
        t = 0.0
        if self.cart:
            vx = vx + qdot[..., :1]
            t = 0.5 * self.cart_mass * qdot[..., 0] ** 2
        return t + 0.5 * np.sum(self.masses * (vx**2 + vy**2), axis=-1)


def _states(chain: Chain, y: ArrayLike, name: str = "y") -> NDArray[np.float64]:
    arr = np.asarray(y, dtype=float)
    if arr.ndim < 1 or arr.shape[-1] != 2 * chain.ndof:
        raise ValueError(f"{name} must have last axis 2*ndof = {2 * chain.ndof} (q then qdot), got shape {arr.shape}")
    return arr


def _configurations(chain: Chain, q: ArrayLike, name: str = "q") -> NDArray[np.float64]:
    arr = np.asarray(q, dtype=float)
    if arr.ndim < 1 or arr.shape[-1] != chain.ndof:
        raise ValueError(f"{name} must have last axis ndof = {chain.ndof}, got shape {arr.shape}")
    return arr


# ---------------------------------------------------------------------------- public model API
def mass_matrix_at(chain: Chain, q: ArrayLike) -> NDArray[np.float64]:
    """The configuration-dependent mass matrix ``M(q)``.

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (..., ndof)
        Configurations in the paper's coordinates.

    Returns
    -------
    ndarray, shape (..., ndof, ndof)
        Symmetric positive definite; equal to ``chain.mass_matrix()`` at ``q = 0``.
    """
    chain = _check_chain(chain)
    q = _configurations(chain, q)
    return _Model(chain).dynamics(q, np.zeros_like(q), 0.0)[0]


def stiffness_matrix_at(chain: Chain, q: ArrayLike) -> NDArray[np.float64]:
    """The tangent stiffness, the Hessian of :func:`potential_energy`: ``K(q) = d^2 V / dq^2``.

    Gravity contributes ``g l_j T_j cos(theta_j)`` on the diagonal (it weakens as a
    link swings out and changes sign past the horizontal); the hinge springs
    contribute the constant ``D^T diag(k_r) D`` of eq. (77).

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (..., ndof)

    Returns
    -------
    ndarray, shape (..., ndof, ndof)
        Equal to ``chain.stiffness_matrix()`` at ``q = 0``.
    """
    chain = _check_chain(chain)
    q = _configurations(chain, q)
    cart = int(chain.pivot == "cart")
    out = np.zeros((*q.shape[:-1], chain.ndof, chain.ndof))
    if chain.stiffness is not None:
        d = hinge_difference(chain.n)
        out[..., cart:, cart:] = d.T @ (chain.stiffness[:, None] * d)
    idx = np.arange(cart, chain.ndof)
    out[..., idx, idx] += chain.g * chain.lengths * chain.hanging_mass * np.cos(q[..., cart:])
    return out


def potential_energy(chain: Chain, q: ArrayLike, alpha: ArrayLike = 0.0) -> NDArray[np.float64]:
    """Gravity plus hinge-spring potential energy in J, zero in the hanging rest state at zero tilt.

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (..., ndof)
    alpha : float or array_like broadcastable to ``q.shape[:-1]``
        Platform tilt in rad (tilt pivot only).
    """
    chain = _check_chain(chain)
    return _Model(chain).potential(_configurations(chain, q), alpha)


def energy(chain: Chain, y: ArrayLike, alpha: ArrayLike = 0.0) -> NDArray[np.float64]:
    """Total mechanical energy (kinetic + gravity + hinge springs) in J.

    Parameters
    ----------
    chain : Chain
    y : array_like, shape (..., 2 * ndof)
        States ``(q, qdot)`` along the last axis (the layout of :func:`equations_of_motion`).
    alpha : float or array_like
        Platform tilt in rad at each state (tilt pivot only).

    Returns
    -------
    ndarray
        One value per state (shape ``y.shape[:-1]``); conserved when the tilt is
        constant.  The kinetic part is computed from the bob velocities,
        independently of :func:`mass_matrix_at`.
    """
    chain = _check_chain(chain)
    y = _states(chain, y)
    model = _Model(chain)
    q, qdot = y[..., : chain.ndof], y[..., chain.ndof :]
    return model.kinetic(q, qdot) + model.potential(q, alpha)


def bob_positions(chain: Chain, q: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Horizontal and vertical positions of the pivot and the bobs (eqs. 21, 60).

    Returns
    -------
    x, y : ndarray, shape (..., n + 1)
        Point 0 is the pivot (the cart's position for the cart pivot), points
        ``1 ... n`` the bobs; ``y`` is negative below the pivot.
    """
    chain = _check_chain(chain)
    q = _configurations(chain, q)
    cart = int(chain.pivot == "cart")
    theta = q[..., cart:]
    x0 = q[..., :1] if cart else np.zeros((*q.shape[:-1], 1))
    x = np.concatenate((x0, x0 + np.cumsum(chain.lengths * np.sin(theta), axis=-1)), axis=-1)
    y = np.concatenate((np.zeros_like(x0), -np.cumsum(chain.lengths * np.cos(theta), axis=-1)), axis=-1)
    return x, y


def equations_of_motion(chain: Chain, alpha: Alpha = 0.0) -> Callable[[float, NDArray[np.float64]], NDArray]:
    """The first-order system ``y' = rhs(t, y)``, ``y = (q, qdot)``, for :func:`scipy.integrate.solve_ivp`.

    Parameters
    ----------
    chain : Chain
    alpha : float or callable
        Platform tilt in rad, constant or a function ``alpha(t)`` (tilt pivot only;
        default 0, free vibration).

    Returns
    -------
    callable
        ``rhs(t, y) -> dy/dt``, ``y`` of shape ``(2 * ndof,)``.
    """
    chain = _check_chain(chain)
    alpha = _check_alpha(chain, alpha)
    model, nd = _Model(chain), chain.ndof
    tilt_of = _tilt_of(alpha)

    def rhs(t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        if not np.isfinite(y).all():  # an integrator would shrink its step for ever
            raise ValueError(f"y must be finite, got {y!r} at t = {float(t)!r} (the integration diverged)")
        q, qdot = y[:nd], y[nd:]
        # M(q) is symmetric positive definite: Cholesky (LAPACK dposv), far cheaper than np.linalg.solve here
        with np.errstate(over="ignore", invalid="ignore"):
            _, qddot, info = dposv(*model.dynamics(q, qdot, tilt_of(t)))
        if info:
            raise RuntimeError(f"mass matrix not positive definite at t = {t!r}, q = {q!r}")
        if not np.isfinite(qddot).all():
            raise ValueError(f"q and qdot must keep the accelerations finite, got q = {q!r}, qdot = {qdot!r} at "
                             f"t = {float(t)!r}, where they overflow")
        return np.concatenate((qdot, qddot))

    return rhs


# ---------------------------------------------------------------------------- integration
@dataclass(frozen=True, eq=False)
class Trajectory:
    """A computed motion, sampled uniformly in time.

    Attributes
    ----------
    chain : Chain
    t : ndarray, shape (samples,)
        Times in s, uniformly spaced from 0.
    q, qdot : ndarray, shape (samples, ndof)
        Coordinates and their rates (paper's coordinates, ``theta_0`` first for the cart).
    alpha : ndarray, shape (samples,)
        Platform tilt in rad at each sample (zero except for a tilted tilt pivot).
    """

    chain: Chain
    t: NDArray[np.float64]
    q: NDArray[np.float64]
    qdot: NDArray[np.float64]
    alpha: NDArray[np.float64]

    @property
    def y(self) -> NDArray[np.float64]:
        """States ``(q, qdot)``, shape ``(samples, 2 * ndof)``."""
        return np.hstack((self.q, self.qdot))

    @property
    def duration(self) -> float:
        """Length of the record in s."""
        return float(self.t[-1] - self.t[0])

    @property
    def resolution(self) -> float:
        """Frequency resolution ``2 pi / duration`` of the record's spectrum, rad/s."""
        return 2.0 * np.pi / self.duration

    def energy(self) -> NDArray[np.float64]:
        """Total mechanical energy at each sample, J; see :func:`energy`."""
        return energy(self.chain, self.y, self.alpha)

    def bottom_x(self) -> NDArray[np.float64]:
        """Horizontal position of the bottom bob at each sample, m."""
        return bob_positions(self.chain, self.q)[0][:, -1]


def simulate(
    chain: Chain,
    q0: ArrayLike,
    qdot0: ArrayLike | None = None,
    *,
    t_end: float,
    samples: int = 4096,
    alpha: Alpha = 0.0,
    rtol: float = 1e-11,
    atol: float = 1e-12,
    method: str = "DOP853",
) -> Trajectory:
    """Integrate the nonlinear equations of motion from ``(q0, qdot0)`` over ``[0, t_end]``.

    Parameters
    ----------
    chain : Chain
    q0 : array_like, shape (ndof,)
        Initial configuration (rad; the cart position in m).
    qdot0 : array_like, shape (ndof,), optional
        Initial rates; default at rest.
    t_end : float
        End time in s (> 0).
    samples : int
        Number of uniformly spaced output times, including 0 and ``t_end`` (>= 2).
    alpha : float or callable
        Platform tilt (tilt pivot only); see :func:`equations_of_motion`.
    rtol, atol : float
        Integrator tolerances (> 0).
    method : str
        A :func:`scipy.integrate.solve_ivp` method; the default DOP853 is an
        explicit Runge-Kutta method of order 8.

    Returns
    -------
    Trajectory

    Examples
    --------
    >>> import pendpaper as pp
    >>> from pendpaper.simulate import simulate
    >>> tr = simulate(pp.Chain.uniform(2, "cart"), [0, 0.1, 0.1], t_end=1.0, samples=11)
    >>> tr.q.shape
    (11, 3)
    """
    chain = _check_chain(chain)
    q0 = _vector("q0", q0, chain.ndof)
    qdot0 = np.zeros(chain.ndof) if qdot0 is None else _vector("qdot0", qdot0, chain.ndof)
    t_end = positive("t_end", t_end)
    samples = integer("samples", samples, low=2)
    rtol, atol = positive("rtol", rtol), positive("atol", atol)
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    alpha = _check_alpha(chain, alpha)
    t = np.linspace(0.0, t_end, samples)
    sol = scipy.integrate.solve_ivp(
        equations_of_motion(chain, alpha), (0.0, t_end), np.concatenate((q0, qdot0)),
        method=method, t_eval=t, rtol=rtol, atol=atol,
    )
    if sol.status != 0:
        raise RuntimeError(f"integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
    tilt = np.array([_tilt_of(alpha)(ti) for ti in t]) if callable(alpha) else np.full(samples, alpha)
    nd = chain.ndof
    return Trajectory(chain, sol.t, sol.y[:nd].T.copy(), sol.y[nd:].T.copy(), tilt)


# ---------------------------------------------------------------------------- spectra
class Spectrum(NamedTuple):
    """One-sided amplitude spectrum: a sinusoid of amplitude ``a`` shows as a peak of height ``a``."""

    frequencies: NDArray[np.float64]
    """Angular frequencies, rad/s."""
    amplitude: NDArray[np.float64]
    """Amplitude, in the unit of the analysed signal."""


def _signal(trajectory: Trajectory, coordinate: int | str | ArrayLike) -> NDArray[np.float64]:
    nd = trajectory.chain.ndof
    if isinstance(coordinate, str):
        if coordinate != BOTTOM_X:
            raise ValueError(f"coordinate must be {BOTTOM_X!r}, an index 0..{nd - 1} or {nd} weights, "
                             f"got {coordinate!r}")
        return trajectory.bottom_x()
    if np.ndim(coordinate) == 0:
        return trajectory.q[:, integer("coordinate", coordinate, low=0, high=nd - 1)]
    return trajectory.q @ _vector("coordinate", coordinate, nd)


def spectrum(trajectory: Trajectory, coordinate: int | str | ArrayLike = BOTTOM_X, *, pad: int = 8) -> Spectrum:
    """Amplitude spectrum of one coordinate of a trajectory (Kaiser window, ``beta = 14``).

    Parameters
    ----------
    trajectory : Trajectory
        From :func:`simulate`.  Its sampling must resolve the chain's highest
        natural frequency (Nyquist frequency above it).
    coordinate : int, "bottom-x" or array_like
        What to analyse: a coordinate index (0-based, paper order), the bottom
        bob's horizontal position, or a linear combination ``q @ weights`` (e.g.
        ``M @ phi_k`` for the modal coordinate of mode ``phi_k``).
    pad : int
        Zero-padding factor (>= 1): the spectrum is sampled ``pad`` times finer
        than the resolution ``trajectory.resolution``.
    """
    if not isinstance(trajectory, Trajectory):
        raise ValueError(f"trajectory must be a Trajectory from simulate(), got {trajectory!r}")
    pad = integer("pad", pad, low=1)
    dt = trajectory.t[1] - trajectory.t[0]
    highest = natural_frequencies(trajectory.chain)[-1]
    if highest >= np.pi / dt:
        raise ValueError(f"trajectory sampling is too coarse: Nyquist frequency {np.pi / dt:.4g} rad/s is below "
                         f"the highest natural frequency {highest:.4g} rad/s; simulate with more samples")
    x = _signal(trajectory, coordinate)
    window = np.kaiser(x.size, KAISER_BETA)
    size = pad * x.size
    centred = x - (window @ x) / window.sum()  # no DC in the windowed record
    amp = 2.0 * np.abs(np.fft.rfft(centred * window, n=size)) / window.sum()
    return Spectrum(2.0 * np.pi * np.fft.rfftfreq(size, dt), amp)


def peak_frequencies(
    trajectory: Trajectory, count: int | None = None, coordinate: int | str | ArrayLike = BOTTOM_X, *, pad: int = 8
) -> NDArray[np.float64]:
    """The ``count`` largest spectral peaks, refined by parabolic interpolation of the log spectrum.

    A local maximum closer than the window's main-lobe half-width to a larger
    peak is its side lobe and is skipped; peaks closer than that are not resolved.

    Parameters
    ----------
    trajectory, coordinate, pad
        As for :func:`spectrum`.
    count : int, optional
        How many peaks (>= 1); default ``chain.n``, the number of oscillating modes.

    Returns
    -------
    ndarray, shape (count,)
        Peak frequencies in rad/s, ascending.
    """
    spec = spectrum(trajectory, coordinate, pad=pad)
    count = trajectory.chain.n if count is None else integer("count", count, low=1)
    a = spec.amplitude
    inner = np.flatnonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:])) + 1
    lobe = MAIN_LOBE * pad
    top: list[int] = []
    for i in inner[np.argsort(a[inner])[::-1]]:
        if all(abs(i - j) > lobe for j in top):
            top.append(int(i))
            if len(top) == count:
                break
    else:
        raise ValueError(f"count={count} but the spectrum has only {len(top)} resolved peaks")
    top = np.sort(top)
    y0, y1, y2 = (np.log(a[top + s]) for s in (-1, 0, 1))
    shift = 0.5 * (y0 - y2) / (y0 - 2.0 * y1 + y2)
    step = spec.frequencies[1]
    return spec.frequencies[top] + shift * step


# ---------------------------------------------------------------------------- initial states, backbones
def _mode_index(chain: Chain, mode: int) -> int:
    """Column of mode ``mode`` (1-based, non-zero modes) in :func:`pendpaper.modes`."""
    return integer("mode", mode, low=1, high=chain.n) - (chain.pivot != "cart")


def excite_modes(chain: Chain, amplitude: float, modes: ArrayLike | None = None) -> NDArray[np.float64]:
    """A configuration superposing linear mode shapes, each scaled to the same largest link angle.

    Parameters
    ----------
    chain : Chain
    amplitude : float
        Largest link angle of each mode's contribution, rad (> 0).
    modes : sequence of int, optional
        Mode numbers (1-based, the non-zero modes); default all ``1 ... n``.

    Returns
    -------
    ndarray, shape (ndof,)
        Initial angles (and cart position) for :func:`simulate`: released from
        rest there, a small-amplitude response shows every selected mode.
    """
    chain = _check_chain(chain)
    amplitude = positive("amplitude", amplitude)
    chosen = range(1, chain.n + 1) if modes is None else np.atleast_1d(modes).tolist()
    shapes = linear_modes(chain).shapes
    cart = int(chain.pivot == "cart")
    q0 = np.zeros(chain.ndof)
    for k in chosen:
        phi = shapes[:, _mode_index(chain, k)]
        q0 += amplitude * phi / np.abs(phi[cart:]).max()
    return q0


def simple_pendulum_ratio(amplitude: ArrayLike) -> NDArray[np.float64]:
    """Exact ``omega(A) / omega_0 = pi / (2 K(sin^2(A/2)))`` of a single pendulum on a fixed pivot.

    ``K`` is the complete elliptic integral of the first kind (parameter ``m``);
    for small ``A`` the ratio is ``1 - A^2/16 + ...``.  ``amplitude`` in rad, in [0, pi).
    """
    a = np.asarray(amplitude, dtype=float)
    if not (np.isfinite(a).all() and (a >= 0).all() and (a < np.pi).all()):
        raise ValueError(f"amplitude must be angles in [0, pi) rad, got {amplitude!r}")
    return np.pi / (2.0 * scipy.special.ellipk(np.sin(a / 2.0) ** 2))


class Backbone(NamedTuple):
    """Frequency of a nonlinear normal mode against amplitude, from :func:`backbone`."""

    amplitude: NDArray[np.float64]
    """Amplitude in rad: the largest link angle, or the chosen link's angle."""
    frequency: NDArray[np.float64]
    """Angular frequency of the periodic motion, rad/s."""
    q0: NDArray[np.float64]
    """Shape (len(amplitude), ndof): the turning-point configuration of each periodic motion.

    For the cart pivot the cart is placed so that the centre of mass is at ``x = 0``;
    half a period later the configuration is then exactly ``-q0``."""


MAX_STEP = 0.1
"""Largest amplitude step (rad) of the backbone continuation."""


@dataclass(frozen=True)
class _Shooting:
    """Periodic motions from rest: the angles at the turning point and the half period ``tau pi / omega``."""

    chain: Chain
    omega: float
    rtol: float
    atol: float

    def orbit(self, a: float, pin: int, guess: NDArray[np.float64], tau: float) -> tuple[NDArray, float] | None:
        """Solve for the periodic motion with ``|angle[pin]| = a`` near ``guess``; ``None`` if not found."""
        chain, cart = self.chain, int(self.chain.pivot == "cart")
        rhs, nd = equations_of_motion(chain), chain.ndof
        free, sign = np.delete(np.arange(chain.n), pin), np.sign(guess[pin])

        def angles(z: NDArray[np.float64]) -> NDArray[np.float64]:
            out = np.empty(chain.n)
            out[pin], out[free] = sign * a, a * z[:-1]
            return out

        def residual(z: NDArray[np.float64]) -> NDArray[np.float64]:
            y0 = np.zeros(2 * nd)
            y0[cart:nd] = angles(z)
            sol = scipy.integrate.solve_ivp(rhs, (0.0, z[-1] * np.pi / self.omega), y0, method="DOP853",
                                            rtol=self.rtol, atol=self.atol)
            return sol.y[nd + cart :, -1] / (a * self.omega)

        sol = scipy.optimize.root(residual, np.append(guess[free] / a, tau), method="hybr", options={"xtol": 1e-10})
        if np.abs(sol.fun).max() > 1e-8 or sol.x[-1] <= 0:
            return None
        return angles(sol.x), float(sol.x[-1])


def backbone(
    chain: Chain,
    mode: int,
    amplitudes: ArrayLike,
    *,
    link: int | None = None,
    rtol: float = 1e-11,
    atol: float = 1e-13,
) -> Backbone:
    """Backbone curve: the frequency of mode ``mode`` against its amplitude.

    For each amplitude ``A`` the periodic motion (nonlinear normal mode) that
    continues the linear mode is found by shooting: released from rest in a
    configuration of amplitude ``A`` (first guess: the linear mode shape scaled
    to ``A``), the angles and the half period ``T/2`` are adjusted until every
    velocity vanishes again at ``T/2``.  By time reversibility the motion is
    then periodic with period ``T``; the frequency is ``2 pi / T``.  The branch
    is followed from ``A = 0`` in steps of at most :data:`MAX_STEP` rad, each
    predicted from the previous two.

    Parameters
    ----------
    chain : Chain
    mode : int
        Mode number, 1 ... n (the non-zero modes, ascending).
    amplitudes : array_like
        Amplitudes in rad, each in [0, pi); 0 gives the linear frequency.
    link : int, optional
        Link whose angle at the turning point is the amplitude (1-based).  Default:
        the largest link angle (a link's own amplitude can reach a maximum along
        the branch, where the largest angle keeps growing).
    rtol, atol : float
        Integrator tolerances.

    Returns
    -------
    Backbone
        In the order of ``amplitudes``.

    Raises
    ------
    RuntimeError
        If the continuation cannot follow the branch (it may end or fold back).

    Examples
    --------
    >>> import numpy as np, pendpaper as pp
    >>> from pendpaper.simulate import backbone
    >>> b = backbone(pp.Chain.fixed([1], [1]), 1, [np.pi / 2])
    >>> (b.frequency / np.sqrt(9.81)).round(4)   # 1 - A^2/16 + ... : the simple pendulum at 90 degrees
    array([0.8472])
    """
    chain = _check_chain(chain)
    column = _mode_index(chain, mode)
    if link is not None:
        link = integer("link", link, low=1, high=chain.n)
    amps = np.atleast_1d(np.asarray(amplitudes, dtype=float))
    if amps.ndim != 1 or not (np.isfinite(amps).all() and (amps >= 0).all() and (amps < np.pi).all()):
        raise ValueError(f"amplitudes must be angles in [0, pi) rad, got {amplitudes!r}")
    lin = linear_modes(chain)
    cart = int(chain.pivot == "cart")
    omega, phi = lin.frequencies[column], lin.shapes[cart:, column]
    if link is not None and abs(phi[link - 1]) < 1e-9 * np.abs(phi).max():
        raise ValueError(f"link {link} does not move in mode {mode}; measure the amplitude on another link")
    shooting = _Shooting(chain, omega, positive("rtol", rtol), positive("atol", atol))

    def measure(angles: NDArray[np.float64]) -> float:
        return float(np.abs(angles).max() if link is None else abs(angles[link - 1]))

    # branch points (amplitude, angles / amplitude, tau); the first is the linear mode
    branch = [(0.0, phi / measure(phi), 1.0)]
    freq, q0s = np.empty(amps.size), np.zeros((amps.size, chain.ndof))
    step = MAX_STEP
    for i in np.argsort(amps):
        while branch[-1][0] < amps[i]:
            a = min(amps[i], branch[-1][0] + step)
            (a1, u1, t1), (a0, u0, t0) = branch[-1], branch[max(len(branch) - 2, 0)]
            slope = 0.0 if a1 == a0 else (a - a1) / (a1 - a0)
            u, tau = u1 + slope * (u1 - u0), t1 + slope * (t1 - t0)
            pin = int(np.argmax(np.abs(u))) if link is None else link - 1
            found = shooting.orbit(a, pin, a * u, tau)
            if found is not None and abs(measure(found[0]) - a) > 1e-9 * a:  # another link outgrew the pinned one
                pin = int(np.argmax(np.abs(found[0])))
                found = shooting.orbit(a, pin, found[0] * a / measure(found[0]), found[1])
            near = found is not None and max(np.abs(found[0] / a - u).max(), abs(found[1] - tau)) < 0.05
            if not near:
                step /= 2
                if step < 1e-4:
                    raise RuntimeError(f"backbone of mode {mode} cannot be continued beyond amplitude "
                                       f"{branch[-1][0]:.6g} rad (asked for {amps[i]:.6g} rad)")
                continue
            branch.append((a, found[0] / a, found[1]))
            step = min(MAX_STEP, 1.5 * step)
        a, u, tau = branch[-1] if amps[i] > 0 else (0.0, branch[0][1], 1.0)
        freq[i] = omega / tau
        q0s[i, cart:] = a * u
        if cart:
            x = bob_positions(chain, q0s[i])[0][1:]
            q0s[i, 0] = -chain.masses @ x / (chain.cart_mass + chain.total_mass)
    return Backbone(amps, freq, q0s)
