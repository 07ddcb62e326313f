"""Every solution of the multiplicative inverse eigenvalue problem ``eig(D H) = lambda``, by complex homotopy.

Writing ``e_k`` for the elementary symmetric functions, ``eig(D H) = lambda`` is the polynomial system

    ``F_k(d) = sum_{|S| = k} det H[S, S] prod_{j in S} d_j - e_k(lambda) = 0``,  ``k = 1 ... n``,

multilinear in ``d``.  A principal minor of a tridiagonal ``H`` is the product of the determinants of
its runs of consecutive indices, and depends on the off-diagonal only through its squares; so
``H(u) = diag(H) + sqrt(u) offdiag(H)`` gives minors polynomial in ``u``.  At ``u = 0`` the solutions are
``d_j = lambda_sigma(j) / H_jj``, one per permutation ``sigma``: ``n!`` of them, the number the system
has (Friedland 1977).  Each is followed to ``u = 1`` along the complex path
``u(tau) = tau + i BETA tau (1 - tau)``, on which (for all but finitely many ``BETA``) no two paths
meet, so every solution at ``u = 1`` is the end of one path; the real positive ones are the chains.
All paths move together (one step size), by an Euler predictor and Newton's corrector.  Two paths
that end on one simple root betray a jump (a path drawn into a neighbour's basin, as happens where roots
crowd: widely spread chains, targets near a fold); they are followed again with shorter steps, and what still
meets is counted lost, so the count of real positive roots is complete or says it may not be.
"""

from __future__ import annotations

from itertools import permutations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
BETA = 0.7
"""The imaginary detour of the path ``u(tau)``; any value but finitely many works."""
ENDGAME = 1e-8
"""The paths are followed to ``tau = 1 - ENDGAME``, then Newton's method runs at ``u = 1`` (where double roots are).

Small enough that no path's end there is nearer another root than its own: at ``1e-4`` two of the 120 paths of
the issue's widely spread chain (29, item 4) ended on one complex root, eleven times, at ``1e-6`` none."""
MAX_STEP = 0.05
"""The longest step in ``tau``."""
RETRY_SHRINK = 10
"""Paths that ended on one simple root are followed again with steps this many times shorter."""
SIMPLE_COND = 1e8
"""An end whose Jacobian's condition number is below this is a simple root: no two paths can end there."""
COLLISION_RTOL = 1e-8
"""Two ends this close (relative, each stage) are one root: ``eps`` times ``SIMPLE_COND``, the accuracy of a simple
root's end, with a margin of 20."""


def _subsets(n: int) -> NDArray[np.bool_]:
    """Every non-empty subset of ``range(n)`` as a row of membership flags, shape ``(2**n - 1, n)``."""
    codes = np.arange(1, 2**n)
    return (codes[:, None] >> np.arange(n)[None, :]) & 1 == 1


def _minors(h: Array, member: NDArray[np.bool_], u: complex) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """``det H(u)[S, S]`` and its derivative in ``u``, for every subset ``S`` (rows of ``member``)."""
    diag, off2 = np.diag(h).astype(complex), np.diag(h, 1).astype(complex) ** 2
    rows = member.shape[0]
    det, ddet = np.ones(rows, complex), np.zeros(rows, complex)  # of the run ending at the last member seen
    prev, dprev = np.ones(rows, complex), np.zeros(rows, complex)  # of that run without its last index
    for j in range(h.shape[0]):
        inside = member[:, j]
        chained = inside & (member[:, j - 1] if j > 0 else False)
        b2 = off2[j - 1] if j > 0 else 0.0
        new = np.where(chained, diag[j] * det - u * b2 * prev, diag[j] * det)
        dnew = np.where(chained, diag[j] * ddet - b2 * prev - u * b2 * dprev, diag[j] * ddet)
        prev, dprev = np.where(inside, det, prev), np.where(inside, ddet, dprev)
        det, ddet = np.where(inside, new, det), np.where(inside, dnew, ddet)
    return det, ddet


def _system(d: NDArray[np.complex128], member: NDArray[np.bool_], by_size: Array, minors: NDArray[np.complex128],
            target: Array) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """``F / e_k(lambda) - 1`` for every path (rows of ``d``) and its Jacobian in ``d``.

    A monomial's derivative in ``d_j`` is the product of its other factors: the product of those before ``j``
    times that of those after it (running products from either end), so no factor is divided out (``d_j`` may
    be tiny or zero along a path)."""
    factors = np.where(member[None], d[:, None, :], 1.0)  # (paths, subsets, n)
    before = np.ones_like(factors)
    np.cumprod(factors[:, :, :-1], axis=2, out=before[:, :, 1:])
    after = np.ones_like(factors)
    after[:, :, :-1] = np.cumprod(factors[:, :, :0:-1], axis=2)[:, :, ::-1]
    mono = before[:, :, -1] * factors[:, :, -1]
    f = (mono * minors) @ by_size / target - 1.0
    # (paths, subsets, j): the derivative of each monomial in d_j, zero where j is not a member
    slopes = np.where(member[None], before * after, 0.0) * minors[None, :, None]
    jac = by_size.T @ slopes / target[None, :, None]
    return f, jac


def all_solutions(h: Array, lam: Array, *, tol: float = 1e-11) -> tuple[NDArray[np.complex128], int]:
    """The ends at ``u = 1`` of the ``n!`` paths (rows, complex ``d``), and how many paths failed.

    A path fails if it cannot be followed (its corrector does not converge at the least step), if Newton's
    method at ``u = 1`` does not bring its residual below ``1e-12``, or if it ends on a simple root another
    path ended on (``COLLISION_RTOL``, ``SIMPLE_COND``): one of them jumped, and a root is missing.  Such
    paths are followed again with steps ``RETRY_SHRINK`` times shorter; those that still meet are failures,
    one each but the first.  Two paths may end on a double root (equal links of equal masses).

    ``lam`` should be scaled to order 1 (the caller divides by its geometric mean).
    """
    n = h.shape[0]
    member = _subsets(n)
    sizes = member.sum(axis=1)
    by_size = (sizes[:, None] == np.arange(1, n + 1)[None, :]).astype(float)
    # e_k(lam) by the recurrence of prod (1 + lam_j x)
    coefficients = np.zeros(n + 1)
    coefficients[0] = 1.0
    for x in lam:
        coefficients[1:] = coefficients[1:] + x * coefficients[:-1]
    system = (member, by_size, coefficients[1:])
    starts = (np.array([lam[list(p)] for p in permutations(range(n))]) / np.diag(h)[None, :]).astype(complex)
    ends, ok = _follow(h, starts, system, tol, MAX_STEP)
    jumped = _collided(h, ends, ok, system)
    if jumped.any():
        ends[jumped], ok[jumped] = _follow(h, starts[jumped], system, tol, MAX_STEP / RETRY_SHRINK)
        jumped = _collided(h, ends, ok, system)
    kept = ok & ~(jumped & _later(ends, jumped))
    return ends[kept], int(starts.shape[0] - kept.sum())


def _follow(h: Array, starts: NDArray[np.complex128], system: tuple[NDArray[np.bool_], Array, Array], tol: float,
            max_step: float) -> tuple[NDArray[np.complex128], NDArray[np.bool_]]:
    """Every path from ``starts`` to ``u = 1``, steps at most ``max_step`` in ``tau``: the ends, and which ended
    (followed to ``1 - ENDGAME``, then Newton's residual at ``u = 1`` below ``1e-12``)."""
    member, by_size, target = system
    d = starts.copy()
    alive = np.ones(d.shape[0], bool)
    tau, step = 0.0, max_step * 0.4

    def u_of(t: float) -> complex:
        return t + 1j * BETA * t * (1 - t)

    end = 1.0 - ENDGAME
    while tau < end and alive.any():
        step = min(step, end - tau)
        minors, dminors = _minors(h, member, u_of(tau))
        _, jac = _system(d[alive], member, by_size, minors, target)
        du = (1 + 1j * BETA * (1 - 2 * tau)) * step
        rate = _drift(d[alive], member, by_size, dminors, target)
        guess = d[alive] - _solve(jac, rate) * du
        minors_next, _ = _minors(h, member, u_of(tau + step))
        ok, found = _correct(guess, member, by_size, minors_next, target, tol)
        if not ok.all():
            if step > 1e-7:
                step /= 2
                continue
            idx = np.flatnonzero(alive)
            alive[idx[~ok]] = False  # these paths could not be followed (a near-collision): dropped, counted
            found, ok = found[ok], ok[ok]
        d[alive] = found
        tau, step = tau + step, min(2 * step, max_step)
    # endgame: Newton at u = 1 itself, judged by the residual (a double root converges linearly, so allow many steps)
    minors, _ = _minors(h, member, 1.0 + 0j)
    for _ in range(120):
        f, jac = _system(d, member, by_size, minors, target)
        d = d - np.nan_to_num(_solve(jac, f))
    f, _ = _system(d, member, by_size, minors, target)
    return d, alive & (np.max(np.abs(f), axis=1) < 1e-12)


def _collided(h: Array, ends: NDArray[np.complex128], ok: NDArray[np.bool_],
              system: tuple[NDArray[np.bool_], Array, Array]) -> NDArray[np.bool_]:
    """Which ended paths share their end, a simple root, with another (``COLLISION_RTOL``, ``SIMPLE_COND``)."""
    member, by_size, target = system
    _, jac = _system(ends, member, by_size, _minors(h, member, 1.0 + 0j)[0], target)
    with np.errstate(all="ignore"):
        simple = ok & (np.linalg.cond(jac) < SIMPLE_COND)
    near = np.max(np.abs(ends[:, None, :] - ends[None, :, :]), axis=2) <= COLLISION_RTOL * np.max(
        np.abs(ends), axis=1)[:, None]
    np.fill_diagonal(near, False)
    return ok & np.any(near & simple[:, None] & ok[None, :], axis=0)


def _later(ends: NDArray[np.complex128], among: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """Of the paths ``among``, each whose end an earlier one of them shares (all but the first of each root)."""
    later = np.zeros(ends.shape[0], bool)
    rows = np.flatnonzero(among)
    for k, i in enumerate(rows):
        scale = COLLISION_RTOL * np.max(np.abs(ends[i]))
        later[i] = any(np.max(np.abs(ends[j] - ends[i])) <= scale for j in rows[:k])
    return later


def _solve(jac: NDArray[np.complex128], rhs: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """``jac^{-1} rhs`` for every path; NaN for a path whose Jacobian is singular."""
    with np.errstate(all="ignore"):
        try:
            return np.linalg.solve(jac, rhs[..., None])[..., 0]
        except np.linalg.LinAlgError:
            out = np.full_like(rhs, np.nan)
            for i in range(rhs.shape[0]):
                try:
                    out[i] = np.linalg.solve(jac[i], rhs[i])
                except np.linalg.LinAlgError:
                    pass
            return out


def _drift(d: NDArray[np.complex128], member: NDArray[np.bool_], by_size: Array, dminors: NDArray[np.complex128],
           target: Array) -> NDArray[np.complex128]:
    """``dF / du`` for every path."""
    mono = np.where(member[None], d[:, None, :], 1.0).prod(axis=2)
    return (mono * dminors) @ by_size / target


def _correct(d: NDArray[np.complex128], member: NDArray[np.bool_], by_size: Array, minors: NDArray[np.complex128],
             target: Array, tol: float) -> tuple[NDArray[np.bool_], NDArray[np.complex128]]:
    """Newton's corrector on every path: which converged (relative step below ``tol``) within 8 iterations."""
    ok = np.zeros(d.shape[0], bool)
    for _ in range(8):
        f, jac = _system(d, member, by_size, minors, target)
        delta = _solve(jac, f)
        d = d - delta
        size = np.max(np.abs(delta) / np.maximum(np.abs(d), 1e-300), axis=1)
        ok = np.isfinite(size) & (size < tol)
        if ok.all():
            break
    return ok, d
