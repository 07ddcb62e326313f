"""Time integration of the nonlinear equations of motion, and initial states built from the linear modes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.integrate
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import integer, integers, one_of, positive, vector
from ..modal import modes as linear_modes
from ..model import Chain, bob_positions
from ._model import (
    Alpha,
    CartForce,
    Lift,
    _check_alpha,
    _check_force,
    _check_lift,
    _tilt_of,
    energy,
    equations_of_motion,
)

INTEGRATORS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
"""The :func:`scipy.integrate.solve_ivp` methods :func:`simulate` accepts."""


@dataclass(frozen=True, eq=False)
class Trajectory:
    r"""A computed motion, sampled uniformly in time.

    Attributes
    ----------
    chain : Chain
    t : ndarray, shape (samples,)
        Times in s, uniformly spaced from 0.
    q, qdot : ndarray, shape (samples, ndof)
        Coordinates and their rates (paper's coordinates, :math:`\theta_0` first for the cart).
    alpha : ndarray, shape (samples,)
        Platform tilt in rad at each sample (zero except for a tilted tilt pivot).

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(1, "fixed")
    >>> trajectory = pp.nonlinear.simulate(chain, [0.1], t_end=10.0, samples=101)
    >>> trajectory.t.shape, trajectory.q.shape
    ((101,), (101, 1))
    >>> f"{trajectory.q[0, 0]:.6g}"
    '0.1'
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
        r"""Frequency resolution :math:`2\pi / \mathrm{duration}` of the record's spectrum, rad/s."""
        return 2.0 * np.pi / self.duration

    def energy(self) -> NDArray[np.float64]:
        """Total mechanical energy at each sample, J; see :func:`energy`."""
        return energy(self.chain, self.y, self.alpha)

    def bottom_x(self) -> NDArray[np.float64]:
        """Horizontal position of the bottom bob at each sample, m."""
        return bob_positions(self.chain, self.q)[0][:, -1]


@set_module("pendpaper.nonlinear")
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
    lift: Lift | None = None,
    force: CartForce | None = None,
) -> Trajectory:
    r"""Integrate the nonlinear equations of motion from ``(q0, qdot0)`` over ``[0, t_end]``.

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
        Platform tilt (tilt pivot only): a constant angle in rad, or a function of time :math:`\alpha(t)`.
    rtol, atol : float
        Integrator tolerances (> 0).
    method : str
        A :func:`scipy.integrate.solve_ivp` method; the default DOP853 is an
        explicit Runge-Kutta method of order 8.
    lift : callable, optional
        A vertically driven pivot: its vertical acceleration ``y0''(t)`` in m/s², upward positive
        (for :math:`y_0 = a \cos(\Omega t)`, ``lambda t: -a * Omega**2 * np.cos(Omega * t)``).  In the pivot's
        frame gravity is ``g + y0''(t)`` (:mod:`pendpaper.parametric`).  Default: none, the pivot does not
        move vertically.  :meth:`Trajectory.energy` is then the energy in the pivot's frame, which the
        drive does not conserve.
    force : callable, optional
        A horizontal force on the cart in N, ``force(t, y)`` of the time and the state
        ``y = (q, qdot)`` (cart pivot only): a feedback law, as :mod:`pendpaper.feedback` closes the loop.
        Default: none.

    Returns
    -------
    Trajectory

    Examples
    --------
    >>> import pendpaper as pp
    >>> from pendpaper.nonlinear import simulate
    >>> tr = simulate(pp.Chain.uniform(2, "cart"), [0, 0.1, 0.1], t_end=1.0, samples=11)
    >>> tr.q.shape
    (11, 3)

    The inverted pendulum held up by a vertically shaken pivot (Kapitza): 1 m, shaken 5 cm at twice
    Kapitza's frequency, released 0.2 rad from the upward vertical.

    >>> import numpy as np
    >>> omega = 2 * np.sqrt(2 * 9.81 * 1.0) / 0.05
    >>> up = simulate(pp.Chain.fixed([1], [1]), [np.pi - 0.2], t_end=5.0, samples=101,
    ...               lift=lambda t: -0.05 * omega**2 * np.cos(omega * t), rtol=1e-8, atol=1e-10)
    >>> bool(np.all(np.abs(up.q[:, 0] - np.pi) < 0.3))
    True
    """
    chain = check_chain("chain", chain)
    q0 = vector("q0", q0, chain.ndof)
    qdot0 = np.zeros(chain.ndof) if qdot0 is None else vector("qdot0", qdot0, chain.ndof)
    t_end = positive("t_end", t_end)
    samples = integer("samples", samples, low=2)
    rtol, atol = positive("rtol", rtol), positive("atol", atol)
    one_of("method", method, INTEGRATORS)
    alpha = _check_alpha(chain, alpha)
    lift, force = _check_lift(lift), _check_force(chain, force)
    t = np.linspace(0.0, t_end, samples)
    sol = scipy.integrate.solve_ivp(
        equations_of_motion(chain, alpha, lift=lift, force=force), (0.0, t_end), np.concatenate((q0, qdot0)),
        method=method, t_eval=t, rtol=rtol, atol=atol,
    )
    if sol.status != 0:
        raise RuntimeError(f"integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
    tilt = np.array([_tilt_of(alpha)(ti) for ti in t]) if callable(alpha) else np.full(samples, alpha)
    nd = chain.ndof
    return Trajectory(chain, sol.t, sol.y[:nd].T.copy(), sol.y[nd:].T.copy(), tilt)


def _mode_index(chain: Chain, mode: int) -> int:
    """Column of mode ``mode`` (1-based, non-zero modes) in :func:`pendpaper.modal.modes`."""
    return integer("mode", mode, low=1, high=chain.n) - (chain.pivot != "cart")


@set_module("pendpaper.nonlinear")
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

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.nonlinear.excite_modes(pp.Chain.uniform(2, "fixed"), 0.1, modes=[1]).round(6)
    array([0.070711, 0.1     ])
    """
    chain = check_chain("chain", chain)
    amplitude = positive("amplitude", amplitude)
    one = np.ndim(modes) == 0 and not isinstance(modes, (str, bytes))
    chosen = range(1, chain.n + 1) if modes is None else integers("modes", [modes] if one else modes, low=1,
                                                                  high=chain.n, what="a mode number")
    shapes = linear_modes(chain).shapes
    cart = int(chain.pivot == "cart")
    q0 = np.zeros(chain.ndof)
    for k in chosen:
        phi = shapes[:, _mode_index(chain, k)]
        q0 += amplitude * phi / np.abs(phi[cart:]).max()
    return q0
