"""The nonlinear model: its mass matrix ``M(q)``, its energies and the right-hand side of ``M(q) qddot = f``.

The coordinates and the Lagrangian are described in :mod:`pendpaper.nonlinear`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg.lapack import dposv

from .._namespace import set_module
from .._validation import ArgumentTypeError, finite, last_axis
from .._validation import chain as check_chain
from ..model import Chain, angle_mass_matrix, gravity_stiffness, hinge_stiffness

Alpha = float | Callable[[float], float]
r"""A platform tilt: a constant angle in rad, or a function of time :math:`\alpha(t)`."""


# ---------------------------------------------------------------------------- validation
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
        tail = chain.hanging_mass
        self.cart = int(chain.pivot == "cart")
        self.ndof = chain.ndof
        self.lengths = chain.lengths
        self.inertia = angle_mass_matrix(chain)  # the linear M's angle block: M(q) is it times cos(theta_i - theta_j)
        self.moment = chain.lengths * tail  # l_j T_j
        self.weight = chain.g * self.moment  # g l_j T_j
        self.g = chain.g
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
        self, q: NDArray[np.float64], qdot: NDArray[np.float64], alpha: ArrayLike, lift: float = 0.0
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``M(q)`` and ``f(q, qdot)``, sharing the trigonometry (this is the integrator's inner loop).

        ``lift`` is the pivot's vertical acceleration ``y0''`` (m/s², upward): in the pivot's frame gravity
        is ``g + y0''``, so it scales the gravity torques by ``1 + y0''/g``.
        """
        theta, rate2 = q[..., self.cart :], qdot[..., self.cart :] ** 2
        across = theta[..., :, None] - theta[..., None, :]
        m_theta = self.inertia * np.cos(across)
        sin_theta = np.sin(theta)
        weight = self.weight if lift == 0.0 else self.weight * (1.0 + lift / self.g)
        f = -((self.inertia * np.sin(across)) @ rate2[..., None])[..., 0] - weight * sin_theta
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
    return last_axis(name, y, 2 * chain.ndof, f"2*ndof = {2 * chain.ndof} (q then qdot)")


def _configurations(chain: Chain, q: ArrayLike, name: str = "q") -> NDArray[np.float64]:
    return last_axis(name, q, chain.ndof, f"ndof = {chain.ndof}")


# ---------------------------------------------------------------------------- public model API
@set_module("pendpaper.nonlinear")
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

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> bool(np.array_equal(pp.nonlinear.mass_matrix_at(chain, [0.0, 0.0]), chain.mass_matrix()))
    True
    >>> pp.nonlinear.mass_matrix_at(chain, [0.0, 1.0]).round(6)
    array([[2.      , 0.540302],
           [0.540302, 1.      ]])
    """
    chain = check_chain("chain", chain)
    q = _configurations(chain, q)
    return _Model(chain).dynamics(q, np.zeros_like(q), 0.0)[0]


@set_module("pendpaper.nonlinear")
def stiffness_matrix_at(chain: Chain, q: ArrayLike) -> NDArray[np.float64]:
    r"""The tangent stiffness, the Hessian of the potential energy: :math:`K(q) = \partial^2 V / \partial q^2`.

    Gravity contributes :math:`g l_j T_j \cos\theta_j` on the diagonal (it weakens as a
    link swings out and changes sign past the horizontal); the hinge springs
    contribute the constant :math:`D^T \operatorname{diag}(k_r)\, D` of eq. (77).

    Parameters
    ----------
    chain : Chain
    q : array_like, shape (..., ndof)

    Returns
    -------
    ndarray, shape (..., ndof, ndof)
        Equal to ``chain.stiffness_matrix()`` at ``q = 0``.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> bool(np.array_equal(pp.nonlinear.stiffness_matrix_at(chain, [0.0, 0.0]), chain.stiffness_matrix()))
    True
    >>> pp.nonlinear.stiffness_matrix_at(chain, [0.5, 0.0]).round(6)
    array([[17.21817,  0.     ],
           [ 0.     ,  9.81   ]])
    """
    chain = check_chain("chain", chain)
    q = _configurations(chain, q)
    cart = int(chain.pivot == "cart")
    out = np.zeros((*q.shape[:-1], chain.ndof, chain.ndof))
    hinges = hinge_stiffness(chain)
    if hinges is not None:
        out[..., cart:, cart:] = hinges
    idx = np.arange(cart, chain.ndof)
    out[..., idx, idx] += gravity_stiffness(chain) * np.cos(q[..., cart:])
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
    chain = check_chain("chain", chain)
    return _Model(chain).potential(_configurations(chain, q), alpha)


@set_module("pendpaper.nonlinear")
def energy(chain: Chain, y: ArrayLike, alpha: ArrayLike = 0.0) -> NDArray[np.float64]:
    """Total mechanical energy (kinetic + gravity + hinge springs) in J.

    Parameters
    ----------
    chain : Chain
    y : array_like, shape (..., 2 * ndof)
        States ``(q, qdot)`` along the last axis (the layout of :func:`simulate`'s ``q`` and ``qdot``).
    alpha : float or array_like
        Platform tilt in rad at each state (tilt pivot only).

    Returns
    -------
    ndarray
        One value per state (shape ``y.shape[:-1]``); conserved when the tilt is
        constant.  The kinetic part is computed from the bob velocities,
        independently of :func:`mass_matrix_at`.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(1, "fixed")
    >>> trajectory = pp.nonlinear.simulate(chain, [1.0], t_end=5.0, samples=11)
    >>> e = pp.nonlinear.energy(chain, np.concatenate([trajectory.q, trajectory.qdot], axis=-1))
    >>> f"{e[0]:.6f}", bool(np.ptp(e) < 1e-9)
    ('4.509634', True)
    """
    chain = check_chain("chain", chain)
    y = _states(chain, y)
    model = _Model(chain)
    q, qdot = y[..., : chain.ndof], y[..., chain.ndof :]
    return model.kinetic(q, qdot) + model.potential(q, alpha)


Lift = Callable[[float], float]
"""The pivot's vertical acceleration ``y0''(t)``, m/s², upward positive: a function of time."""
CartForce = Callable[[float, NDArray[np.float64]], float]
"""A horizontal force on the cart, N: a function ``force(t, y)`` of time and the state ``y = (q, qdot)``."""


def _check_lift(lift: object) -> Lift | None:
    if lift is not None and not callable(lift):
        raise ArgumentTypeError(f"lift (the pivot's vertical acceleration y0''(t), m/s^2) must be a function of "
                                f"time or None, got {lift!r}")
    return lift  # type: ignore[return-value]


def _check_force(chain: Chain, force: object) -> CartForce | None:
    if force is None:
        return None
    if not callable(force):
        raise ArgumentTypeError(f"force (on the cart, N) must be a function force(t, y) or None, got {force!r}")
    if chain.pivot != "cart":
        raise ValueError(f"force (on the cart) applies only to pivot='cart', got pivot={chain.pivot!r}")
    return force  # type: ignore[return-value]


def equations_of_motion(chain: Chain, alpha: Alpha = 0.0, *, lift: Lift | None = None,
                        force: CartForce | None = None) -> Callable[[float, NDArray[np.float64]], NDArray]:
    r"""The first-order system ``y' = rhs(t, y)``, ``y = (q, qdot)``, for :func:`scipy.integrate.solve_ivp`.

    Parameters
    ----------
    chain : Chain
    alpha : float or callable
        Platform tilt in rad, constant or a function :math:`\alpha(t)` (tilt pivot only;
        default 0, free vibration).
    lift : callable, optional
        The pivot's vertical acceleration ``y0''(t)`` in m/s² (upward positive), for a pivot driven
        vertically; in the pivot's frame gravity becomes ``g + y0''(t)``.  Default: none.
    force : callable, optional
        A horizontal force on the cart in N, ``force(t, y)`` (cart pivot only): the generalized force of
        :math:`\theta_0`.  Default: none.

    Returns
    -------
    callable
        ``rhs(t, y) -> dy/dt``, ``y`` of shape ``(2 * ndof,)``.
    """
    chain = check_chain("chain", chain)
    alpha = _check_alpha(chain, alpha)
    lift = _check_lift(lift)
    force = _check_force(chain, force)
    model, nd = _Model(chain), chain.ndof
    tilt_of = _tilt_of(alpha)

    def rhs(t: float, y: NDArray[np.float64]) -> NDArray[np.float64]:
        if not np.isfinite(y).all():  # an integrator would shrink its step for ever
            raise ValueError(f"y must be finite, got {y!r} at t = {float(t)!r} (the integration diverged)")
        q, qdot = y[:nd], y[nd:]
        m, f = model.dynamics(q, qdot, tilt_of(t), 0.0 if lift is None else finite(f"lift(t) at t = {float(t)!r}",
                                                                                    lift(t)))
        if force is not None:
            f[0] += finite(f"force(t, y) at t = {float(t)!r}", force(t, y))
        # M(q) is symmetric positive definite: Cholesky (LAPACK dposv), far cheaper than np.linalg.solve here (and,
        # not a ufunc, it warns of no overflow: the check below reports one)
        _, qddot, info = dposv(m, f)
        if info:
            raise RuntimeError(f"mass matrix not positive definite at t = {t!r}, q = {q!r}")
        if not np.isfinite(qddot).all():
            raise ValueError(f"q and qdot must keep the accelerations finite, got q = {q!r}, qdot = {qdot!r} at "
                             f"t = {float(t)!r}, where they overflow")
        return np.concatenate((qdot, qddot))

    return rhs
