"""Controllability from the cart, and the linear-quadratic regulator that balances the chain on it.

**Which chains can the cart control?**  Every one.  In the bobs' horizontal positions ``u`` (the cart first)
the chain's mass matrix is diagonal and positive and its stiffness is tridiagonal with the nonzero couplings
``-g T_j / l_j`` (:mod:`pendpaper.model`), so ``D^-1/2 K D^-1/2`` is an irreducible Jacobi matrix: its
eigenvalues are simple and every eigenvector has a nonzero first entry, the cart's.  The force on the cart
therefore reaches every mode, hanging or upright (upright the stiffness changes sign and the modes stay the
same), and the Popov-Belevitch-Hautus test ``rank [A - lambda I, B] = 2 (n + 1)`` holds at every eigenvalue,
the cart's double zero included.  A chain loses controllability only in a limit the model excludes (a link
without mass or length).  What does fall with ``n`` is *how much* the cart reaches the high modes: their
cart entries shrink, and the Kalman matrix ``[B, AB, ..., A^{2n+1} B]`` becomes so ill-conditioned that its
numerical rank drops below full for long chains although the chain is controllable (the PBH margins, each
mode's distance to losing rank, stay clear of round-off).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import ArgumentTypeError, finite_array, integer, positive
from .._validation import chain as check_chain
from ..model import Chain
from ..nonlinear import Trajectory, simulate
from ._plant import from_state, require_control, state_space, to_state

PBH_TOL = 1e-10
"""A mode is uncontrollable where ``sigma_min([A - lambda I, B]) / sigma_max`` falls below this."""
RECOVERED = 0.01
"""A start is recovered when every angle ends within this of the vertical, rad, having never passed 90 deg."""
RTOL = 1e-9
"""The relative tolerance of the closed loop's integration (:func:`pendpaper.nonlinear.simulate`)."""


class _Fallen(Exception):
    """Raised inside the integration when a link passes 90 degrees from the vertical."""


@dataclass(frozen=True, eq=False)
class Controllability:
    """Controllability of a cart chain from the force on its cart.

    Attributes
    ----------
    eigenvalues : ndarray of complex, shape (2 ndof,)
        The open-loop eigenvalues of ``A`` (upright: a real unstable pair per mode).
    pbh : ndarray, shape (2 ndof,)
        Each eigenvalue's PBH margin ``sigma_min([A - lambda I, B]) / sigma_max([A - lambda I, B])``: zero for an
        uncontrollable mode.
    kalman_rank : int
        The numerical rank of the Kalman matrix (``control.ctrb``), NumPy's default tolerance.
    kalman_condition : float
        Its condition number (2-norm).
    states : int
        ``2 ndof``: the rank of a controllable system.

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.feedback.controllable(pp.Chain.uniform(8, "cart"))
    >>> c.controllable, c.kalman_rank < c.states  # controllable, though the Kalman matrix is too ill-conditioned
    (True, True)
    """

    eigenvalues: NDArray[np.complex128]
    pbh: NDArray[np.float64]
    kalman_rank: int
    kalman_condition: float
    states: int

    @property
    def controllable(self) -> bool:
        """By the PBH test: every margin above :data:`PBH_TOL`."""
        return bool(np.all(self.pbh > PBH_TOL))


@set_module("pendpaper.feedback")
def controllable(chain: Chain, *, upright: bool = True) -> Controllability:
    """Can the force on the cart steer every mode of the chain?  The Kalman rank and the PBH test per mode.

    Parameters
    ----------
    chain : Chain
        A cart chain (``pivot="cart"``).
    upright : bool
        About the upright state (default) or the hanging one.

    Returns
    -------
    Controllability

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> c = pp.feedback.controllable(pp.Chain.uniform(2, "cart"))
    >>> c.controllable, c.kalman_rank, c.states
    (True, 6, 6)
    """
    chain = check_chain("chain", chain, pivots=("cart",))
    control = require_control()
    a, b = state_space(chain, bool(upright))
    kalman = np.asarray(control.ctrb(a, b))
    eigenvalues = np.linalg.eigvals(a)
    margins = []
    for lam in eigenvalues:
        s = np.linalg.svd(np.hstack((a - lam * np.eye(a.shape[0]), b)), compute_uv=False)
        margins.append(s[-1] / s[0])
    return Controllability(eigenvalues, np.array(margins), int(np.linalg.matrix_rank(kalman)),
                           float(np.linalg.cond(kalman)), a.shape[0])


@dataclass(frozen=True, eq=False)
class ClosedLoop:
    """A simulated motion of the nonlinear chain under a controller's force.

    Attributes
    ----------
    trajectory : Trajectory
        The nonlinear chain's motion in its own coordinates (angles from the downward vertical).
    state : ndarray, shape (samples, 2 ndof)
        The same in the controller's coordinates (:class:`Controller`).
    force : ndarray, shape (samples,)
        The force on the cart, N (clipped to the force limit, if any).

    Examples
    --------
    >>> import pendpaper as pp
    >>> run = pp.feedback.lqr(pp.Chain.uniform(1, "cart")).simulate([0.0, 0.2], 10.0, samples=11)
    >>> run.recovered, run.state.shape
    (True, (11, 4))
    """

    trajectory: Trajectory
    state: NDArray[np.float64]
    force: NDArray[np.float64]

    @property
    def t(self) -> NDArray[np.float64]:
        """The sample times, s."""
        return self.trajectory.t

    @property
    def recovered(self) -> bool:
        """Every link ends within :data:`RECOVERED` rad of the vertical and never passed 90 degrees from it."""
        nd = self.trajectory.chain.ndof
        angles = np.abs(self.state[:, 1:nd])
        return bool(angles.max() < np.pi / 2 and angles[-1].max() < RECOVERED)


@dataclass(frozen=True, eq=False)
class Controller:
    r"""A linear-quadratic regulator ``F = -K x`` for a chain on a cart, from :func:`lqr`.

    The state ``x`` is the paper's coordinates then their rates: the cart's position :math:`\theta_0` (m), each
    link's angle from the vertical :math:`\theta_1 \ldots \theta_n` (rad; upright: from the upward vertical, positive
    on the side of ``+x``), then :math:`\dot\theta_0 \ldots \dot\theta_n`.

    Attributes
    ----------
    chain : Chain
    upright : bool
    a, b : ndarray
        The linear plant ``x' = A x + B F``.
    q, r : ndarray
        The weights of the cost :math:`\int (x^T Q x + F^T R F)\, dt`.
    gain : ndarray, shape (2 ndof,)
        ``K``, N per unit of each state.
    riccati : ndarray, shape (2 ndof, 2 ndof)
        The solution ``S`` of the algebraic Riccati equation (:math:`K = R^{-1} B^T S`).
    poles : ndarray of complex, shape (2 ndof,)
        The closed-loop eigenvalues, those of ``A - B K``, 1/s.

    Examples
    --------
    >>> import pendpaper as pp
    >>> k = pp.feedback.lqr(pp.Chain.uniform(1, "cart"))
    >>> float(k.force([0.0, 0.1, 0.0, 0.0])) > 0  # leaning toward +x: push the cart toward +x, under it
    True
    """

    chain: Chain
    upright: bool
    a: NDArray[np.float64]
    b: NDArray[np.float64]
    q: NDArray[np.float64]
    r: NDArray[np.float64]
    gain: NDArray[np.float64]
    riccati: NDArray[np.float64]
    poles: NDArray[np.complex128]
    _plant: Any = field(repr=False)

    @property
    def plant(self) -> Any:
        """The open-loop plant as a python-control ``StateSpace`` (every state an output)."""
        return self._plant

    def force(self, state: ArrayLike, force_limit: float | None = None) -> NDArray[np.float64]:
        """``-K x`` for each state (last axis), N, clipped to ``+-force_limit``."""
        f = -(np.asarray(state, dtype=float) @ self.gain)
        return f if force_limit is None else np.clip(f, -force_limit, force_limit)

    def simulate(self, initial: ArrayLike, t: float, *, force_limit: float | None = None,
                 samples: int = 1001) -> ClosedLoop:
        """The nonlinear chain (:func:`pendpaper.nonlinear.simulate`) under this controller, from ``initial``.

        Parameters
        ----------
        initial : array_like
            The initial state in the controller's coordinates: ``2 ndof`` numbers, or ``ndof`` (at rest).
        t : float
            The duration, s.
        force_limit : float, optional
            The largest force the cart's actuator gives, N (the linear law is clipped); default unlimited.
        samples : int
            Output times, uniform from 0 to ``t``.

        Returns
        -------
        ClosedLoop
        """
        nd = self.chain.ndof
        x0 = finite_array("initial", initial)
        if x0.size == nd:
            x0 = np.concatenate((x0, np.zeros(nd)))
        if x0.size != 2 * nd:
            raise ValueError(f"initial must hold {nd} or {2 * nd} numbers (the state), got {x0.size}: {initial!r}")
        limit = None if force_limit is None else positive("force_limit", force_limit)
        samples = integer("samples", samples, low=2)
        y0 = from_state(self.chain, x0, self.upright)

        def law(_: float, y: NDArray[np.float64]) -> float:
            return float(self.force(to_state(self.chain, y, self.upright), limit))

        run = simulate(self.chain, y0[:nd], y0[nd:], t_end=positive("t", t), samples=samples, force=law,
                       rtol=RTOL, atol=RTOL / 10)
        state = to_state(self.chain, run.y, self.upright)
        return ClosedLoop(run, state, self.force(state, limit))

    def largest_recovered_tilt(self, *, force_limit: float | None = None, t: float = 10.0,
                               resolution: float = 0.005) -> float:
        """The largest lean, rad, from which the controller brings the chain back: bisection on the start.

        The chain starts straight, every link at the same angle from the vertical, at rest, the cart at 0;
        it is recovered when :attr:`ClosedLoop.recovered` holds after ``t`` seconds.  The search starts at
        0.05 rad and doubles to a failure (or 1.5 rad), then halves the bracket to ``resolution`` rad.
        """
        nd = self.chain.ndof
        res = positive("resolution", resolution)

        limit = None if force_limit is None else positive("force_limit", force_limit)

        def recovers(angle: float) -> bool:
            start = np.r_[0.0, np.full(nd - 1, angle), np.zeros(nd)]

            def law(_: float, y: NDArray[np.float64]) -> float:
                x = to_state(self.chain, y, self.upright)
                if np.abs(x[1:nd]).max() >= np.pi / 2:
                    raise _Fallen
                return float(self.force(x, limit))

            y0 = from_state(self.chain, start, self.upright)
            try:
                run = simulate(self.chain, y0[:nd], y0[nd:], t_end=positive("t", t), samples=201, force=law,
                               rtol=RTOL, atol=RTOL / 10)
            except _Fallen:  # a link passed 90 degrees: lost, no need to follow it further
                return False
            return bool(np.abs(to_state(self.chain, run.y, self.upright)[-1, 1:nd]).max() < RECOVERED)

        good, bad = 0.0, 0.05
        while bad < 1.5 and recovers(bad):
            good, bad = bad, min(2 * bad, 1.5)
        if bad >= 1.5 and recovers(bad):
            return bad
        while bad - good > res:
            mid = 0.5 * (good + bad)
            good, bad = (mid, bad) if recovers(mid) else (good, mid)
        return good


@set_module("pendpaper.feedback")
def lqr(chain: Chain, *, Q: ArrayLike | None = None, R: float = 1.0,
        upright: bool = True) -> Controller:
    r"""The linear-quadratic regulator that holds a chain on a cart upright (or hanging) by the force on the cart.

    Minimizes :math:`\int (x^T Q x + R F^2)\, dt` for the linearized chain on its cart,
    with python-control: the plant ``control.ss``, the gain ``control.lqr``.

    Parameters
    ----------
    chain : Chain
        A cart chain.
    Q : array_like, optional
        The state weight, ``(2 ndof, 2 ndof)`` symmetric positive semidefinite, or its diagonal; default the
        identity.
    R : float
        The weight of the force (> 0), per N².
    upright : bool
        Balance the upright chain (default) or steady the hanging one.

    Returns
    -------
    Controller
        With ``.gain`` (``F = -K x``), ``.poles`` and ``.simulate()``.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> k = pp.feedback.lqr(pp.Chain.uniform(2, "cart"))
    >>> bool(np.all(k.poles.real < 0)), k.gain.shape
    (True, (6,))
    """
    chain = check_chain("chain", chain, pivots=("cart",))
    control = require_control()
    a, b = state_space(chain, bool(upright))
    size = a.shape[0]
    if Q is None:
        q = np.eye(size)
    else:
        try:
            q = np.asarray(Q)
        except (TypeError, ValueError):
            q = np.array(object())
        if isinstance(Q, (str, bytes)) or q.dtype == bool or not np.issubdtype(q.dtype, np.number) \
                or np.iscomplexobj(q):
            raise ArgumentTypeError(f"Q must be a real matrix (or its diagonal), got {Q!r}")
        q = q.astype(float)
        if q.ndim == 1 and q.size == size:
            q = np.diag(q)
        if q.shape != (size, size) or not np.all(np.isfinite(q)) or not np.allclose(q, q.T):
            raise ValueError(f"Q must be a symmetric {size} x {size} matrix or its diagonal, got {Q!r}")
        if np.linalg.eigvalsh(q).min() < -1e-12 * max(1.0, np.abs(q).max()):
            raise ValueError(f"Q must be positive semidefinite, got {Q!r}")
    r = np.array([[positive("R", R)]])
    plant = control.ss(a, b, np.eye(size), np.zeros((size, 1)))
    gain, riccati, poles = control.lqr(plant, q, r)
    return Controller(chain, bool(upright), a, b, q, r, np.asarray(gain, dtype=float)[0],
                      np.asarray(riccati, dtype=float), np.asarray(poles, dtype=complex), plant)
