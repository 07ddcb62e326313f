"""Floquet multipliers of periodic motions, branch points and the families that branch off a backbone.

A mode's family has the chain's symmetry ``S: q(t + T/2) = -q(t)`` and two time reversals: the brake
reversor ``R_b`` (at rest at ``t = 0``: ``q(-t) = q(t)``) and the odd one ``R_o`` (every angle zero at
``T/4``).  :func:`backbone` shoots over that quarter period, so it stays on the family by construction.
The monodromy matrix is the square of the *half-period map* ``H = -Phi(T/2)``; where a multiplier pair of
the monodromy passes +1 the pair of ``H`` passes +1 or -1, and the critical vector ``xi`` is even or odd
under ``R_b``.  That decides the family that branches off (:data:`FAMILIES`): ``H`` at -1 (``xi`` has half
the period: the branch breaks ``S``) with ``xi`` even under ``R_b``: "brake"; odd under ``R_b`` (so even
under ``R_o``): "odd"; ``H`` at +1 (the branch keeps ``S``) with ``xi`` odd under both reversors:
"non-reversible".  Two multipliers on the unit circle of opposite Krein signature
(:mod:`pendpaper.nonlinear._krein`) can also meet off +-1 and leave the circle: a Krein collision.
Steps whose shape, period or MAC jump are rejected, and steps shorten as a multiplier nears +1 or -1 or
two multipliers of the half-period map of opposite signature near each other (down to :data:`MIN_STEP`);
where such an approach turns back between three samples, the watched quantity is minimised in between, so a
band narrower than the steps is found too (a band there: a real pair off the circle by more than
:data:`STABILITY_TOL`, not a minimum of zero to rounding).  A Krein band wholly between two samples reverses
the order of the signatures of the half-period map's multipliers on the circle: bisection on that order
finds it, however narrow.  (A band through +-1 is missed only if no sample sees the approach.)
The monodromy matrix comes from the variational equations (analytic
Jacobian).  The trivial multipliers at 1 (time shift, energy; for the cart also translation, momentum)
are removed exactly: the matrix acts on the states of unchanged energy (and momentum) modulo the orbit's
tangent (and the translation).  ``2 (n - 1)`` multipliers are left.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.integrate
import scipy.linalg
import scipy.optimize
from numpy.typing import ArrayLike, NDArray
from scipy.linalg.lapack import dposv, dpotrs

from .._namespace import set_module
from .._validation import ArgumentTypeError, integer, positive, vector
from .._validation import chain as check_chain
from ..modal import modes as linear_modes
from ..model import Chain, bob_positions, hinge_stiffness
from ._integration import _mode_index
from ._krein import KREIN_TOL, _signed
from ._model import _Model

STABILITY_TOL = 1e-6
"""A periodic motion is stable when every nontrivial multiplier has ``|lambda| <= 1 + STABILITY_TOL``."""
RESIDUAL_TOL = 1e-10
"""Largest shooting residual (relative) of an accepted periodic motion."""
MAX_STEP = 0.1
"""Largest amplitude step (rad) of a backbone's continuation."""
MIN_STEP = 1e-3
"""Smallest step (rad) the approach of a multiplier to +-1 (or a Krein collision) asks for."""
SHAPE_JUMP, TAU_JUMP, MAC_MIN = 0.05, 0.02, 0.999
"""Step rejected: shape (angles / amplitude) or ``T / T_linear`` this far off the prediction, or MAC below."""
FAMILIES = ("brake", "odd", "non-reversible", "period-doubling", "Krein")
"""What branches off at a branch point.  At +1: "brake" (at rest at ``t = 0, T/2``; ``S`` broken), "odd"
(``q(0) = q(T/2) = 0``, ``q(-t) = -q(t)``; ``S`` broken) or "non-reversible" (``q(t + T/2) = -q(t)`` kept,
both time reversals broken); at -1: "period-doubling"; off +-1: "Krein" (a complex quadruple)."""


class BranchPoint(NamedTuple):
    """A multiplier pair passing +1 (``kind = 1``) or -1 (``kind = -1``), or two pairs of opposite Krein signature
    meeting on the unit circle and leaving it (or returning to it) off +-1 (``kind = 0``); ``family`` in
    :data:`FAMILIES`."""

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
    """Shape (points, 2 ndof): the state at ``t = 0``: at rest (brake), in the hanging configuration (odd), or
    the largest link at its turning point (non-reversible)."""
    multipliers: NDArray[np.complex128]
    """The nontrivial Floquet multipliers, largest modulus first."""
    stable: NDArray[np.bool_]
    """Every multiplier within :data:`STABILITY_TOL` of the unit circle; at the branch point (``[0]``) every one but
    the critical pair, which is at +1 there."""
    asymmetry: NDArray[np.float64]
    """Largest link angle of the broken symmetry, rad, zero on the backbone: ``(q(t) + q(t + T/2)) / 2`` (brake,
    odd), ``(q(t) - q(-t)) / 2`` (non-reversible)."""


class _Orbits:
    """The flow with its variational equations, and shooting for reversible periodic motions."""

    def __init__(self, chain: Chain, omega: float, rtol: float, atol: float) -> None:
        self.chain, self.omega, self.rtol, self.atol = chain, omega, rtol, atol
        self.model, self.nd, self.cart = _Model(chain), chain.ndof, int(chain.pivot == "cart")
        self.hinge = hinge_stiffness(chain)
        self.reverse = {"brake": np.repeat([1.0, -1.0], self.nd), "odd": np.repeat([-1.0, 1.0], self.nd)}
        self.mass = np.full((self.nd, self.nd), self.model.total)  # M(q) of the cart: its row 0 and column 0 vary

    def accelerations(self, y: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``qddot = M^-1 f`` and its derivative ``d qddot / d(q, qdot) = M^-1 (df - dM qddot)``, shape ``(nd, 2 nd)``,
        at zero tilt: the integrator's inner loop, written out for one state (no broadcasting, one sine and one
        cosine of the angle differences, one Cholesky factorization)."""
        nd, c, mdl = self.nd, self.cart, self.model  # ndarray.dot: less overhead than @ on these tiny arrays
        th, w = y[c:nd], y[nd + c :]
        w2, across, sin_th, cos_th = w * w, np.subtract.outer(th, th), np.sin(th), np.cos(th)
        s, co = mdl.inertia * np.sin(across), mdl.inertia * np.cos(across)
        f = np.empty(nd)
        f[c:] = -s.dot(w2) - mdl.weight * sin_th
        if self.hinge is not None:
            f[c:] -= self.hinge.dot(th)  # the hinge torques at zero tilt
        if c:
            mu_sin, mu_cos, m = mdl.moment * sin_th, mdl.moment * cos_th, self.mass
            m[0, 1:] = m[1:, 0] = mu_cos
            m[1:, 1:] = co
            f[0] = mu_sin.dot(w2)
        else:
            m = co
        chol, a, info = dposv(m, f)
        if info:
            raise RuntimeError(f"mass matrix not positive definite at q = {y[:nd]!r}")
        at, df = a[c:], np.zeros((nd, 2 * nd))  # df: d(f - dM/dq qddot)/d(q, qdot)
        block = co * w2 - s * at  # the angles' block: d f / d theta_m - (dM/dtheta_m qddot), off the diagonal
        diagonal = co.dot(w2) + mdl.weight * cos_th - s.dot(at)
        if c:
            df[0, 1:nd], df[0, nd + 1 :] = mu_cos * w2 + mu_sin * at, 2.0 * mu_sin * w
            diagonal -= mu_sin * a[0]
        block.flat[:: th.size + 1] -= diagonal
        df[c:, c:nd] = block if self.hinge is None else block - self.hinge
        df[c:, nd + c :] = s * (-2.0 * w)
        return a, dpotrs(chol, df)[0]

    def jacobian(self, y: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``dy/dt`` and ``d(dy/dt)/dy`` at zero tilt (:meth:`accelerations`)."""
        nd = self.nd
        a, dqddot = self.accelerations(y)
        jac = np.zeros((2 * nd, 2 * nd))
        jac[:nd, nd:] = np.eye(nd)
        jac[nd:] = dqddot
        return np.concatenate((y[nd:], a)), jac

    def flow(self, y0: NDArray[np.float64], t_end: float, dense: bool = False) -> tuple:
        """``y(t_end)``, the transition matrix ``dy(t_end)/dy0`` and (``dense``) the solution."""
        size, nd = y0.size, self.nd

        def rhs(t: float, z: NDArray[np.float64]) -> NDArray[np.float64]:
            out, (a, dqddot) = np.empty_like(z), self.accelerations(z[:size])
            var, phi = out[size:].reshape(size, size), z[size:].reshape(size, size)
            out[:nd], out[nd:size], var[:nd] = z[nd:size], a, phi[nd:]
            np.dot(dqddot, phi, out=var[nd:])  # d(Phi)/dt = J Phi
            return out

        sol = scipy.integrate.solve_ivp(rhs, (0.0, t_end), np.concatenate((y0, np.eye(size).ravel())),
                                        method="DOP853", rtol=self.rtol, atol=self.atol, dense_output=dense)
        if sol.status != 0:
            raise RuntimeError(f"integration failed: {sol.message}")
        return sol.y[:size, -1], sol.y[size:, -1].reshape(size, size), sol.sol

    def start(self, family: str, x: NDArray[np.float64], pin: int = 0) -> tuple[NDArray[np.float64], NDArray]:
        """State at ``t = 0`` from ``x[:-1]`` and its derivative: brake: the angles; odd: angle rates / omega;
        non-reversible: the angles, then the rates / omega but that of link ``pin`` (zero)."""
        nd, c, n, w = self.nd, self.cart, self.chain.n, self.omega
        lift = np.zeros((2 * nd, x.size - 1))
        if family == "brake":
            lift[c:nd] = np.eye(n)
        elif family == "odd":
            lift[nd + c :] = w * np.eye(n)
        else:
            lift[c:nd, :n], lift[nd + c :, n:] = np.eye(n), w * np.delete(np.eye(n), pin, axis=1)
        y0 = lift @ x[:-1]
        if c and family != "brake":  # zero momentum fixes the cart's rate
            th, rate, mu = y0[c:nd], y0[nd + c :], self.model.moment / self.model.total
            y0[nd] = -(mu * np.cos(th)) @ rate
            lift[nd] = -(mu * np.cos(th)) @ lift[nd + c :] + (mu * np.sin(th) * rate) @ lift[c:nd]
        return y0, lift

    def half(self, family: str, x: NDArray[np.float64], dense: bool = False, pin: int = 0) -> tuple:
        """Residual and Jacobian of ``y(T/2)`` reaching the reversal's fixed set (brake, odd) or ``-y(0)``
        (non-reversible); ``y0``, ``y(T/2)``, Phi, solution."""
        (nd, c, w), (y0, lift) = (self.nd, self.cart, self.omega), self.start(family, x, pin)
        y, phi, sol = self.flow(y0, x[-1] * np.pi / w, dense)
        rate = self.jacobian(y)[0] * np.pi / w
        if family == "non-reversible":
            scale = np.r_[np.ones(self.chain.n), np.full(self.chain.n, 1 / w)]
            rows = np.r_[c:nd, nd + c : 2 * nd]
            jac = np.column_stack(((phi[rows] + np.eye(2 * nd)[rows]) @ lift, rate[rows])) * scale[:, None]
            return (y[rows] + y0[rows]) * scale, jac, y0, y, phi, sol
        rows, scale = (slice(nd + c, None), 1 / w) if family == "brake" else (slice(c, nd), 1.0)
        jac = np.column_stack((phi[rows] @ lift, rate[rows])) * scale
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

    def momentum_jacobian(self, y0: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``M(q)`` and ``d(M(q) qdot) / dq`` at ``y0``: the momenta's derivatives."""
        nd, c, mdl = self.nd, self.cart, self.model
        (q, v), th = (y0[:nd], y0[nd:]), y0[self.cart : nd]
        rate, grad = v[c:], np.zeros((nd, nd))
        s = mdl.inertia * np.sin(th[:, None] - th)
        grad[c:, c:] = s * rate
        grad[c:, c:][np.diag_indices(th.size)] -= s @ rate
        if c:
            grad[0, 1:] = -mdl.moment * np.sin(th) * rate
            grad[1:, 1:][np.diag_indices(th.size)] -= mdl.moment * np.sin(th) * v[0]
        return mdl.dynamics(q, v, 0.0)[0], grad

    def quotient(self, y0: NDArray[np.float64]) -> NDArray[np.float64]:
        """Orthonormal basis of the states of unchanged energy (and momentum) modulo the orbit's tangent (and the
        translation) at ``y0``: it carries the ``2 (n - 1)`` nontrivial multipliers."""
        nd, c, (q, v) = self.nd, self.cart, (y0[: self.nd], y0[self.nd :])
        (m, f), (_, dp) = self.model.dynamics(q, v, 0.0), self.momentum_jacobian(y0)
        rest = self.model.dynamics(q, 0.0 * v, 0.0)[1]  # -dV/dq
        rows = [np.r_[0.5 * v @ dp - rest, m @ v], np.r_[v, np.linalg.solve(m, f)]]  # grad E; the orbit's tangent
        if c:
            rows += [np.r_[dp[0], m[0]], np.eye(2 * nd)[0]]  # grad momentum; the cart's translation
        return scipy.linalg.null_space(np.array([r / np.linalg.norm(r) for r in rows]))

    def form(self, y0: NDArray[np.float64]) -> NDArray[np.float64]:
        """The symplectic form in the coordinates ``(q, qdot)`` at ``y0``: ``P^T J P``, ``P = d(q, p)/d(q, qdot)``."""
        m, dp = self.momentum_jacobian(y0)
        return np.block([[dp - dp.T, m], [-m, np.zeros_like(m)]])

    def multipliers(self, y0: NDArray[np.float64], monodromy: NDArray[np.float64], signed: bool = False) -> tuple:
        """Nontrivial multipliers of the orbit through ``y0``, largest modulus first (``signed``: and their Krein
        signatures, :func:`pendpaper.nonlinear.krein_signatures`)."""
        basis = self.quotient(y0)
        lam, vec = np.linalg.eig(basis.T @ monodromy @ basis)
        lam, sig = _signed(lam, vec, basis.T @ self.form(y0) @ basis, KREIN_TOL)
        return (lam, sig) if signed else lam

    def classify(self, y0: NDArray[np.float64], half_map: NDArray[np.float64]) -> str:
        """The family branching where a multiplier pair passes +1, from the half-period map ``H = -Phi(T/2)`` of
        the backbone orbit at rest in ``y0``: its eigenvalue nearest +-1 and the parity of that eigenvector
        under the brake reversor (module text)."""
        basis = self.quotient(y0)
        mu, vec = np.linalg.eig(-basis.T @ half_map @ basis)
        k = int(np.argmin(np.minimum(np.abs(mu - 1), np.abs(mu + 1))))
        xi, rev = vec[:, k], basis.T @ (self.reverse["brake"][:, None] * basis)
        even = (xi.conj() @ rev @ xi).real / (xi.conj() @ xi).real > 0
        if mu[k].real < 0:
            return "brake" if even else "odd"
        if even:
            raise RuntimeError("the backbone's own shooting problem is singular there (it folds)")
        return "non-reversible"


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


@set_module("pendpaper.nonlinear")
def floquet_multipliers(
    chain: Chain, q0: ArrayLike, frequency: float, *, rtol: float = 1e-11, atol: float = 1e-13
) -> NDArray[np.complex128]:
    r"""Nontrivial Floquet multipliers of the periodic motion released from rest at ``q0`` (no symmetry used).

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
        Largest modulus first; a ``ValueError`` if the motion misses ``q0`` at :math:`2\pi / \mathrm{frequency}`
        by :math:`10^{-6}`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> b = pp.nonlinear.backbone(chain, 1, [0.2])
    >>> m = pp.nonlinear.floquet_multipliers(chain, b.q0[0], b.frequency[0])
    >>> abs(m).round(6)
    array([1., 1.])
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


@set_module("pendpaper.nonlinear")
def branching_family(
    chain: Chain, point: BranchPoint, *, max_amplitude: float = 1.0, step: float = 0.02, max_points: int = 200,
    rtol: float = 1e-11, atol: float = 1e-13,
) -> Branch:
    """The family of periodic motions that branches off a backbone where a multiplier pair passes +1.

    A "brake" or "odd" family is reversible but lacks the symmetry ``q(t + T/2) = -q(t)``; a
    "non-reversible" one keeps that symmetry and breaks both time reversals.  It is
    followed by pseudo-arclength continuation of the half-period shooting problem (for the
    non-reversible family ``y(T/2) = -y(0)``, with the largest link at its turning point at ``t = 0``),
    from the null direction of its Jacobian orthogonal to the backbone, until it meets a symmetric
    motion again, passes ``max_amplitude`` or has ``max_points`` points.  That null direction is fixed up
    to its sign (the null space is two-dimensional at the branch point, so the basis that a decomposition
    returns, and the sign with it, is rounding's choice): the half of the family followed is the one along
    which the unknown of the shooting problem that changes fastest there (an angle or a rate / omega at
    ``t = 0``, or ``T / T_linear``) increases.  The mirror-image half is ``-q(t + T/2)``, or ``q(-t)`` for
    the non-reversible one.  At the branch point itself the critical pair is at +1 (a double multiplier,
    computed only to about the square root of the integration's error): its ``stable`` is that of the
    other multipliers.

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

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> cart2 = pp.Chain.uniform(2, "cart")
    >>> point = pp.nonlinear.backbone(cart2, 1, np.radians([34.0])).branch_points[0]
    >>> point.family, f"{point.amplitude:.4f}"
    ('odd', '0.5681')
    >>> branch = pp.nonlinear.branching_family(cart2, point, max_amplitude=0.6, step=0.04, max_points=2)
    >>> branch.amplitude.round(4), branch.frequency.round(4)
    (array([0.5681, 0.5717]), array([3.3496, 3.3478]))
    """
    chain = check_chain("chain", chain)
    if not isinstance(point, BranchPoint) or np.shape(point.q0) != (chain.ndof,):
        error = ArgumentTypeError if not isinstance(point, BranchPoint) else ValueError
        raise error(f"point must be a BranchPoint of this chain (from backbone().branch_points), got {point!r}")
    if point.kind != 1 or point.family not in FAMILIES[:3]:
        raise ValueError(f"point must be a crossing of +1 (kind = 1), got kind = {point.kind!r}")
    ds = largest = positive("step", step)
    top, most = positive("max_amplitude", max_amplitude), integer("max_points", max_points, low=2)
    cart, nd, family, n = int(chain.pivot == "cart"), chain.ndof, point.family, chain.n
    omega = linear_modes(chain).frequencies[_mode_index(chain, point.mode)]
    orbits = _Orbits(chain, omega, positive("rtol", rtol), positive("atol", atol))
    (angles, pin), ends = (point.q0[cart:], int(np.argmax(np.abs(point.q0[cart:])))), []  # ends: the backbone
    for a in point.amplitude * (1 + np.array([-1e-5, 1e-5])):
        u, tau, quarter, _ = orbits.symmetric(a, pin, angles / point.amplitude, omega / point.frequency)  # either side
        ends.append({"brake": np.r_[a * u, tau], "odd": np.r_[quarter[nd + cart :] / omega, tau],
                     "non-reversible": np.r_[a * u, np.zeros(n - 1), tau]}[family])
    x = 0.5 * (ends[0] + ends[1])

    def half(z: NDArray, dense: bool = False) -> tuple:
        return orbits.half(family, z, dense, pin)

    kernel = np.linalg.svd(half(x)[1])[2][-2:]  # null space (2-dimensional at the branch point)
    along = kernel @ (ends[1] - ends[0])
    t, rows = kernel.T @ np.array([-along[1], along[0]]), []
    t *= np.sign(t[np.argmax(np.abs(t))]) / np.linalg.norm(t)  # the half followed: its largest component grows

    def record(x: NDArray, y0: NDArray, y: NDArray, phi: NDArray, sol: object) -> None:
        q = sol(np.linspace(0.0, sol.t_max, 257))[cart:nd]  # type: ignore[attr-defined]
        even = 0.5 * (q + (-q[:, ::-1] if family == "odd" else q[:, ::-1]))  # the broken symmetry (Branch)
        if family == "non-reversible":
            mono = phi @ phi  # Phi(T) = Phi(T/2)^2: the flow is odd, its Jacobian even
        else:
            rev = orbits.reverse[family][:, None]  # reversible about t = 0: M = R Phi^-1 R Phi
            mono = rev * np.linalg.solve(phi, rev * phi)
        rows.append((np.abs(q).max(), omega / x[-1], y0,
                     orbits.multipliers(y0, mono), np.abs(even).max()))

    record(x, *half(x, dense=True)[2:])
    while len(rows) < most:
        x_pred, z, found = x + ds * t, x + ds * t, None
        for _ in range(10):
            r, jac, *rest = half(z, dense=True)
            if np.abs(r).max() < RESIDUAL_TOL:
                found = z
                break
            z = z + np.linalg.lstsq(np.vstack((jac, t)), -np.r_[r, t @ (z - x_pred)])[0]
        if found is None or np.abs(found - x_pred).max() > 0.5 * ds:
            ds /= 2
            if ds < 1e-6:
                raise RuntimeError(f"the branching family cannot be continued beyond {rows[-1][0]:.6g} rad")
            continue
        t, x = np.linalg.lstsq(np.vstack((jac, t)), np.eye(jac.shape[0] + 1)[-1])[0], found
        t /= np.linalg.norm(t)
        record(x, *rest)
        if rows[-1][0] > top or (len(rows) > 2 and rows[-1][4] < 1e-3 * max(r[4] for r in rows)):
            break  # far enough, or a symmetric motion again
        ds = min(2 * ds, largest)
    amp, freq, y0, lam, gap = (np.array(v) for v in zip(*rows, strict=True))
    stable = np.abs(lam).max(axis=1, initial=0.0) <= 1 + STABILITY_TOL
    others = np.argsort(np.abs(lam[0] - 1))[2:]  # at the branch point: all but the critical pair, at +1
    stable[0] = bool((np.abs(lam[0, others]) <= 1 + STABILITY_TOL).all())
    return Branch(amp, freq, y0, lam, stable, gap)
