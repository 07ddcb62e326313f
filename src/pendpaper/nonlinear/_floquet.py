"""Floquet multipliers of periodic motions, branch points and the families that branch off a backbone.

A mode's family has the chain's symmetry ``q(t + T/2) = -q(t)``; with time reversal every angle is zero
at ``T/4``.  :func:`backbone` shoots over that quarter period, so it stays on the family by construction:
where a multiplier pair passes +1 (an internal resonance) the families that branch off break the
symmetry.  Steps whose shape, period or MAC jump are also rejected, and steps shorten as a multiplier
nears +1 or -1, so that no unstable band is stepped over.  The monodromy matrix comes from the
variational equations (analytic Jacobian).  The trivial multipliers at 1 (time shift, energy; for the
cart also translation, momentum) are removed exactly: the matrix acts on the states of unchanged energy
(and momentum) modulo the orbit's tangent (and the translation).  ``2 (n - 1)`` multipliers are left.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.integrate
import scipy.linalg
import scipy.optimize
from numpy.typing import ArrayLike, NDArray
from scipy.linalg.lapack import dposv, dpotrs

from .._validation import chain as check_chain
from .._validation import integer, positive, vector
from ..modal import modes as linear_modes
from ..model import Chain, hinge_difference
from ._integration import _mode_index
from ._model import _Model, bob_positions

STABILITY_TOL = 1e-6
"""A periodic motion is stable when every nontrivial multiplier has ``|lambda| <= 1 + STABILITY_TOL``."""
RESIDUAL_TOL = 1e-10
"""Largest shooting residual (relative) of an accepted periodic motion."""
MAX_STEP, MIN_STEP = 0.1, 1e-3
"""Largest amplitude step (rad); smallest step the approach of a multiplier to +1 or -1 asks for."""
SHAPE_JUMP, TAU_JUMP, MAC_MIN = 0.05, 0.02, 0.999
"""Step rejected: shape (angles / amplitude) or ``T / T_linear`` this far off the prediction, or MAC below."""
FAMILIES = ("brake", "odd", "period-doubling")
"""Branching at +1: "brake" (at rest at ``t = 0, T/2``) or "odd" (``q(0) = q(T/2) = 0``, ``q(-t) = -q(t)``)."""


class BranchPoint(NamedTuple):
    """A multiplier pair passing +1 (``kind = 1``) or -1 (``kind = -1``); ``family`` in :data:`FAMILIES`."""

    mode: int
    amplitude: float
    frequency: float
    q0: NDArray[np.float64]
    kind: int
    family: str


class Branch(NamedTuple):
    """A family of periodic motions branching off a backbone (amplitude: over the whole motion), from
    :func:`branching_family`."""

    amplitude: NDArray[np.float64]
    """The largest link angle over the whole motion, rad."""
    frequency: NDArray[np.float64]
    """Angular frequency of the periodic motion, rad/s."""
    y0: NDArray[np.float64]
    """Shape (points, 2 ndof): the state at ``t = 0``, at rest (brake) or in the hanging configuration (odd)."""
    multipliers: NDArray[np.complex128]
    """The nontrivial Floquet multipliers, largest modulus first."""
    stable: NDArray[np.bool_]
    asymmetry: NDArray[np.float64]
    """Largest link angle of ``(q(t) + q(t + T/2)) / 2``, rad: zero on the backbone."""


class _Orbits:
    """The flow with its variational equations, and shooting for reversible periodic motions."""

    def __init__(self, chain: Chain, omega: float, rtol: float, atol: float) -> None:
        self.chain, self.omega, self.rtol, self.atol = chain, omega, rtol, atol
        self.model, self.nd, self.cart = _Model(chain), chain.ndof, int(chain.pivot == "cart")
        d, k = hinge_difference(chain.n), chain.stiffness
        self.hinge = None if k is None else d.T @ (k[:, None] * d)
        self.reverse = {"brake": np.repeat([1.0, -1.0], self.nd), "odd": np.repeat([-1.0, 1.0], self.nd)}

    def jacobian(self, y: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``dy/dt`` and ``d(dy/dt)/dy`` at zero tilt: ``qddot = M^-1 f``, ``d qddot = M^-1 (df - dM qddot)``."""
        nd, c, mdl, mu = self.nd, self.cart, self.model, self.model.moment
        (m, f), th, w = mdl.dynamics(y[:nd], y[nd:], 0.0), y[c:nd], y[nd + c :]
        s, co = mdl.inertia * np.sin(th[:, None] - th), mdl.inertia * np.cos(th[:, None] - th)
        chol, a, info = dposv(m, f)
        if info:
            raise RuntimeError(f"mass matrix not positive definite at q = {y[:nd]!r}")
        at, diag = a[c:], np.diag_indices(th.size)
        (dfq, dfv, dma), block = np.zeros((3, nd, nd)), co * w**2
        block[diag] -= co @ w**2 + mdl.weight * np.cos(th)
        dfq[c:, c:] = block if self.hinge is None else block - self.hinge
        dfv[c:, c:] = -2.0 * s * w
        g = s * at  # (dM/dq_m qddot)_i
        g[diag] -= s @ at
        if c:
            dfq[0, 1:], dfv[0, 1:] = mu * np.cos(th) * w**2, 2.0 * mu * np.sin(th) * w
            dma[0, 1:] = -mu * np.sin(th) * at
            g[diag] -= mu * np.sin(th) * a[0]
        dma[c:, c:] = g
        jac = np.block([[np.zeros((nd, nd)), np.eye(nd)], [dpotrs(chol, np.hstack((dfq - dma, dfv)))[0]]])
        return np.concatenate((y[nd:], a)), jac

    def flow(self, y0: NDArray[np.float64], t_end: float, dense: bool = False) -> tuple:
        """``y(t_end)``, the transition matrix ``dy(t_end)/dy0`` and (``dense``) the solution."""
        size = y0.size

        def rhs(t: float, z: NDArray[np.float64]) -> NDArray[np.float64]:
            ydot, jac = self.jacobian(z[:size])
            return np.concatenate((ydot, (jac @ z[size:].reshape(size, size)).ravel()))

        sol = scipy.integrate.solve_ivp(rhs, (0.0, t_end), np.concatenate((y0, np.eye(size).ravel())),
                                        method="DOP853", rtol=self.rtol, atol=self.atol, dense_output=dense)
        if sol.status != 0:
            raise RuntimeError(f"integration failed: {sol.message}")
        return sol.y[:size, -1], sol.y[size:, -1].reshape(size, size), sol.sol

    def start(self, family: str, x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """State at ``t = 0`` from ``x[:-1]`` (brake: the angles; odd: angle rates / omega), and its derivative."""
        nd, c, eye = self.nd, self.cart, np.eye(self.chain.n)
        lift = np.zeros((2 * nd, self.chain.n))
        if family == "brake":
            lift[c:nd] = eye
        else:
            lift[nd + c :] = self.omega * eye
            if c:  # zero momentum fixes the cart's rate
                lift[nd] = -self.omega * self.model.moment / self.model.total
        return lift @ x[:-1], lift

    def half(self, family: str, x: NDArray[np.float64], dense: bool = False) -> tuple:
        """Residual and Jacobian of ``y(T/2)`` reaching the reversal's fixed set; ``y0``, ``y(T/2)``, Phi, solution."""
        (nd, c, w), (y0, lift) = (self.nd, self.cart, self.omega), self.start(family, x)
        y, phi, sol = self.flow(y0, x[-1] * np.pi / w, dense)
        rows, scale = (slice(nd + c, None), 1 / w) if family == "brake" else (slice(c, nd), 1.0)
        jac = np.column_stack((phi[rows] @ lift, self.jacobian(y)[0][rows] * np.pi / w)) * scale
        return y[rows] * scale, jac, y0, y, phi, sol

    def symmetric(self, a: float, pin: int, u: NDArray[np.float64], tau: float) -> tuple | None:
        """Newton for ``angles(T/4) = 0``, ``angles[pin]`` fixed: ``u, tau, y(T/4), Phi(T/2) = R A^-1 R A``."""
        c, nd, u = self.cart, self.nd, u * (1.0 / abs(u[pin]))
        free = np.delete(np.arange(u.size), pin)
        for _ in range(12):
            y, big_a, _ = self.flow(self.start("brake", np.r_[a * u, 0.0])[0], tau * np.pi / (2 * self.omega))
            r = y[c:nd] / a
            if np.abs(r).max() < RESIDUAL_TOL:
                rev = self.reverse["brake"][:, None]
                return u, tau, y, rev * np.linalg.solve(big_a, rev * big_a)
            jac = np.column_stack((big_a[c:nd, c + free], y[nd + c :] * np.pi / (2.0 * self.omega) / a))
            dz = np.linalg.lstsq(jac, -r)[0]
            u, tau = u + np.insert(dz[:-1], pin, 0.0), tau + dz[-1]
            if not (np.isfinite(u).all() and 0.2 < tau < 5.0):
                return None
        return None

    def multipliers(self, y0: NDArray[np.float64], monodromy: NDArray[np.float64]) -> NDArray[np.complex128]:
        """Nontrivial multipliers of the orbit through ``y0`` (at rest, or in the hanging configuration)."""
        nd, c, (q, v) = self.nd, self.cart, (y0[: self.nd], y0[self.nd :])
        (m, f), f_rest = self.model.dynamics(q, v, 0.0), self.model.dynamics(q, 0 * v, 0.0)[1]
        rows = [np.r_[-f_rest, m @ v], np.r_[v, np.linalg.solve(m, f)]]  # grad E; the orbit's tangent
        if c:
            rows += [np.r_[np.zeros(nd), m[0]], np.eye(2 * nd)[0]]  # grad momentum; the cart's translation
        basis = scipy.linalg.null_space(np.array([r / np.linalg.norm(r) for r in rows]))
        lam = np.linalg.eigvals(basis.T @ monodromy @ basis)
        return lam[np.lexsort((-lam.imag, -np.round(np.abs(lam), 12)))]


def _crossing(lam: NDArray[np.complex128], kind: int) -> float:
    """``prod(1 - kind lambda)``: changes sign exactly when a multiplier pair passes through ``kind``."""
    return float(np.prod(1.0 - kind * lam).real)


def _place_cart(chain: Chain, angles: NDArray[np.float64]) -> NDArray[np.float64]:
    """The configuration with the cart placed so that the centre of mass is at ``x = 0``."""
    cart, q = int(chain.pivot == "cart"), np.zeros(chain.ndof)
    q[cart:] = angles
    if cart:
        q[0] = -chain.masses @ bob_positions(chain, q)[0][1:] / (chain.cart_mass + chain.total_mass)
    return q


def floquet_multipliers(
    chain: Chain, q0: ArrayLike, frequency: float, *, rtol: float = 1e-11, atol: float = 1e-13
) -> NDArray[np.complex128]:
    """Nontrivial Floquet multipliers of the periodic motion released from rest at ``q0`` (no symmetry used).

    Parameters
    ----------
    chain : Chain
    q0 : array_like, shape (ndof,)
        Turning-point configuration (the cart position does not matter).
    frequency : float
        Angular frequency of the motion, rad/s (> 0).
    rtol, atol : float
        As for :func:`backbone`.

    Returns
    -------
    ndarray, shape (2 (n - 1),)
        Largest modulus first; a ``ValueError`` if the motion misses ``q0`` at ``2 pi / frequency`` by 1e-6.
    """
    chain = check_chain("chain", chain)
    q, frequency = vector("q0", q0, chain.ndof), positive("frequency", frequency)
    orbits = _Orbits(chain, frequency, positive("rtol", rtol), positive("atol", atol))
    y0 = orbits.start("brake", np.r_[q[orbits.cart :], 0.0])[0]
    y, mono, _ = orbits.flow(y0, 2.0 * np.pi / frequency)
    if (miss := np.abs(y - y0)[orbits.cart :].max()) > 1e-6:
        raise ValueError(f"q0 and frequency must give a periodic motion, got q0 = {q0!r}, frequency = "
                         f"{frequency!r}: the state is off by {miss:.3g} after a period")
    return orbits.multipliers(y0, mono)


def branching_family(
    chain: Chain, point: BranchPoint, *, max_amplitude: float = 1.0, step: float = 0.02, max_points: int = 200,
    rtol: float = 1e-11, atol: float = 1e-13,
) -> Branch:
    """The family of periodic motions that branches off a backbone where a multiplier pair passes +1.

    Its motions are reversible but lack the symmetry ``q(t + T/2) = -q(t)`` (:data:`FAMILIES`).  It is
    followed by pseudo-arclength continuation of the half-period shooting problem, from the null
    direction of its Jacobian orthogonal to the backbone, until it meets a symmetric motion again,
    passes ``max_amplitude`` or has ``max_points`` points.  (The mirror-image half of the family is
    ``-q(t + T/2)``.)

    Parameters
    ----------
    chain : Chain
    point : BranchPoint
        From ``backbone(chain, ...).branch_points``, with ``kind = 1``.
    max_amplitude : float
        Stop past this largest link angle, rad (> 0).
    step : float
        Largest arclength step (> 0), in rad of the angles (or of angle rates / omega).
    max_points : int
        Most points computed (>= 2).
    rtol, atol : float
        As for :func:`backbone`.

    Returns
    -------
    Branch
        Starting at the branch point; a ``RuntimeError`` if it cannot be followed.
    """
    chain = check_chain("chain", chain)
    if not isinstance(point, BranchPoint) or np.shape(point.q0) != (chain.ndof,):
        raise ValueError(f"point must be a BranchPoint of this chain (from backbone().branch_points), got {point!r}")
    if point.kind != 1 or point.family not in FAMILIES[:2]:
        raise ValueError(f"point must be a crossing of +1 (kind = 1), got kind = {point.kind!r}")
    ds = largest = positive("step", step)
    top, most = positive("max_amplitude", max_amplitude), integer("max_points", max_points, low=2)
    cart, nd, family = int(chain.pivot == "cart"), chain.ndof, point.family
    omega = linear_modes(chain).frequencies[_mode_index(chain, point.mode)]
    orbits = _Orbits(chain, omega, positive("rtol", rtol), positive("atol", atol))
    (angles, pin), ends = (point.q0[cart:], int(np.argmax(np.abs(point.q0[cart:])))), []  # ends: the backbone
    for a in point.amplitude * (1 + np.array([-1e-5, 1e-5])):
        u, tau, quarter, _ = orbits.symmetric(a, pin, angles / point.amplitude, omega / point.frequency)  # either side
        ends.append(np.r_[a * u, tau] if family == "brake" else np.r_[quarter[nd + cart :] / omega, tau])
    x = 0.5 * (ends[0] + ends[1])
    kernel = np.linalg.svd(orbits.half(family, x)[1])[2][-2:]  # null space (2-dimensional at the branch point)
    along = kernel @ (ends[1] - ends[0])
    t, rows = kernel.T @ np.array([-along[1], along[0]]), []
    t /= np.linalg.norm(t)

    def record(x: NDArray, y0: NDArray, y: NDArray, phi: NDArray, sol: object) -> None:
        q = sol(np.linspace(0.0, sol.t_max, 257))[cart:nd]  # type: ignore[attr-defined]
        even = 0.5 * (q + (q[:, ::-1] if family == "brake" else -q[:, ::-1]))  # (q(t) + q(t + T/2)) / 2
        rev = orbits.reverse[family][:, None]  # reversible about t = 0: M = R Phi^-1 R Phi
        rows.append((np.abs(q).max(), omega / x[-1], y0, orbits.multipliers(y0, rev * np.linalg.solve(phi, rev * phi)),
                     np.abs(even).max()))

    record(x, *orbits.half(family, x, dense=True)[2:])
    while len(rows) < most:
        x_pred, z, found = x + ds * t, x + ds * t, None
        for _ in range(10):
            r, jac, *rest = orbits.half(family, z, dense=True)
            if np.abs(r).max() < RESIDUAL_TOL:
                found = z
                break
            z = z + np.linalg.solve(np.vstack((jac, t)), -np.r_[r, t @ (z - x_pred)])
        if found is None or np.abs(found - x_pred).max() > 0.5 * ds:
            ds /= 2
            if ds < 1e-6:
                raise RuntimeError(f"the branching family cannot be continued beyond {rows[-1][0]:.6g} rad")
            continue
        t, x = np.linalg.solve(np.vstack((jac, t)), np.eye(chain.n + 1)[-1]), found
        t /= np.linalg.norm(t)
        record(x, *rest)
        if rows[-1][0] > top or (len(rows) > 2 and rows[-1][4] < 1e-3 * max(r[4] for r in rows)):
            break  # far enough, or a symmetric motion again
        ds = min(2 * ds, largest)
    amp, freq, y0, lam, gap = (np.array(v) for v in zip(*rows, strict=True))
    return Branch(amp, freq, y0, lam, np.abs(lam).max(axis=1, initial=0.0) <= 1 + STABILITY_TOL, gap)
