r"""Floquet multipliers of the Hill equation ``x'' + (P0 - P1 cos tau) x = 0``, two independent ways.

**Monodromy** (the default).  ``P`` is even in ``tau``, so the system is reversible: with ``R = diag(I, -I)``,
``Phi(-tau) = R Phi(tau) R``, and the monodromy over one drive period is ``Phi(2 pi) = R Phi(pi)^-1 R Phi(pi)``:
half a period is integrated.  With ``Phi(pi) = [[A, B], [C, D]]`` (the positions and rates of the solutions
that start at ``x = e_i`` and at ``x' = e_i``), an eigenvector ``(u, v)`` of ``Phi(2 pi)`` with multiplier
:math:`\lambda` satisfies ``mu A u + B v = 0`` and ``C u + mu D v = 0`` with ``mu = (1 - lambda) / (1 + lambda)``,
so ``mu^2`` are the ``n`` eigenvalues of

    W = D^-1 C A^-1 B

and each gives the pair ``lambda = (1 - mu) / (1 + mu)``, ``1 / lambda``: the multipliers come out in exact
reciprocal pairs.  A multiplier pair is on the unit circle when its ``w = mu^2`` is real and negative; it
leaves the circle through +1 where ``w`` passes 0 and through -1 where ``1/w`` does (for one link,
``-1 < B C < 0`` is the classical ``|trace| < 2``).  ``Phi(pi)`` comes from a sixth-order symplectic
integrator (Yoshida's composition of the Stormer-Verlet step, with time advanced in the drifts): a fixed
number of steps, chosen from the fastest local frequency ``sqrt(|P0| + |P1|)``, vectorized over every
(amplitude, frequency) pair at once.  Its global error is below ``1e-11`` in the multipliers; where ``A`` or
``D`` is singular (a multiplier at -1, to round-off) the eigenvalues of ``Phi(2 pi)`` are taken instead.

**Hill's method** (``method="hill"``): the Floquet solutions ``x = exp(nu tau) sum_k c_k exp(i k tau)``, the
harmonics ``|k| <= K``, make the first-order system an eigenvalue problem for ``nu``; of its ``2n (2K + 1)``
eigenvalues the ``2n`` distinct ones (modulo ``i``) whose eigenvectors sit most in the central harmonics are
the exponents, and ``lambda = exp(2 pi nu)``.  It shares nothing with the integration but ``P0`` and ``P1``; its
truncation error falls faster than any power of ``K``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

YOSHIDA6 = (0.784513610477560, 0.235573213359357, -1.17767998417887)
"""Yoshida's (1990) sixth-order composition, solution A: the outer weights; the middle one makes them sum to 1."""
_WEIGHTS = (*YOSHIDA6, 1.0 - 2.0 * sum(YOSHIDA6), *YOSHIDA6[::-1])
PHASE_STEP = 0.05
"""Largest step of the integrator, in radians of the fastest local oscillation ``sqrt(|P0| + |P1|)``."""
MIN_STEPS = 32
"""Fewest integrator steps per half period."""
SINGULAR = 1e12
"""Condition number of ``A`` or ``D`` above which the multipliers come from ``Phi(2 pi)`` directly."""


def _norm(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """The spectral norm of each symmetric ``p[:, :, b]`` (its largest absolute eigenvalue)."""
    return np.abs(np.linalg.eigvalsh(np.moveaxis(p, -1, 0))).max(axis=-1)


def steps(p0: NDArray[np.float64], p1: NDArray[np.float64]) -> NDArray[np.int64]:
    """Integrator steps over half a period for each system of the batch, rounded up to ``MIN_STEPS * 2^(k/2)``
    (a few step counts, so that the batch is integrated in a few vectorized groups)."""
    fastest = np.sqrt(_norm(p0) + _norm(p1))
    needed = np.maximum(MIN_STEPS, np.pi * fastest / PHASE_STEP)
    level = np.ceil(2 * np.log2(needed / MIN_STEPS) - 1e-9) / 2
    return np.ceil(MIN_STEPS * 2.0**level).astype(np.int64)


def _half_period(p0: NDArray[np.float64], p1: NDArray[np.float64], count: int) -> NDArray[np.float64]:
    """``Phi(pi)`` for the batch (``p0``, ``p1`` of shape ``(n, n, B)``): shape ``(B, 2n, 2n)``."""
    n, _, size = p0.shape
    x = np.zeros((n, 2 * n, size))
    v = np.zeros((n, 2 * n, size))
    x[np.arange(n), np.arange(n)] = 1.0
    v[np.arange(n), n + np.arange(n)] = 1.0
    h, t = np.pi / count, 0.0
    for _ in range(count):
        for weight in _WEIGHTS:
            d = weight * h
            x += 0.5 * d * v
            t += 0.5 * d
            p = p0 - np.cos(t) * p1
            for i in range(n):  # v -= d P x, one row at a time: n is small, the batch is long
                v[i] -= d * np.einsum("jb,jkb->kb", p[i], x)
            x += 0.5 * d * v
            t += 0.5 * d
    return np.moveaxis(np.concatenate((x, v), axis=0), -1, 0)


def half_period_maps(p0: NDArray[np.float64], p1: NDArray[np.float64]) -> NDArray[np.float64]:
    """``Phi(pi)`` for every system of the batch, each with its own step count (grouped), ``(B, 2n, 2n)``."""
    n, _, size = p0.shape
    count = steps(p0, p1)
    out = np.empty((size, 2 * n, 2 * n))
    for c in np.unique(count):
        group = np.flatnonzero(count == c)
        out[group] = _half_period(p0[:, :, group], p1[:, :, group], int(c))
    return out


def _pairs(w: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """The multiplier pairs ``(1 - mu)/(1 + mu)`` and their reciprocals for ``mu = sqrt(w)``, ``(..., 2n)``."""
    mu = np.sqrt(w.astype(complex))
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = (1.0 - mu) / (1.0 + mu)
        lam = np.where(np.isfinite(lam), lam, -1.0)
    return np.concatenate((lam, 1.0 / lam), axis=-1)


def monodromy_multipliers(p0: NDArray[np.float64], p1: NDArray[np.float64]) -> NDArray[np.complex128]:
    """The ``2n`` multipliers of every system of the batch, shape ``(B, 2n)``, by the half-period map."""
    n = p0.shape[0]
    s = half_period_maps(p0, p1)
    a, b, c, d = s[:, :n, :n], s[:, :n, n:], s[:, n:, :n], s[:, n:, n:]
    cond = np.maximum(np.linalg.cond(a), np.linalg.cond(d))
    fine = np.isfinite(cond) & (cond < SINGULAR)
    out = np.empty((s.shape[0], 2 * n), dtype=complex)
    if fine.any():
        w = np.linalg.solve(d[fine], c[fine] @ np.linalg.solve(a[fine], b[fine]))
        out[fine] = _pairs(np.linalg.eigvals(w))
    if not fine.all():
        r = np.r_[np.ones(n), -np.ones(n)]
        half = s[~fine]
        full = (r[:, None] * np.linalg.inv(half) * r[None, :]) @ half
        out[~fine] = np.linalg.eigvals(full)
    return _sorted(out)


def hill_multipliers(p0: NDArray[np.float64], p1: NDArray[np.float64],
                     harmonics: int | None = None) -> NDArray[np.complex128]:
    """The ``2n`` multipliers of every system of the batch by Hill's method, shape ``(B, 2n)``."""
    n, _, size = p0.shape
    m = 2 * n
    out = np.empty((size, m), dtype=complex)
    fastest = np.sqrt(_norm(p0) + _norm(p1))
    for b in range(size):
        k = harmonics if harmonics is not None else int(10 + 2 * np.ceil(fastest[b]))
        count = 2 * k + 1
        a0 = np.zeros((m, m))
        a0[:n, n:] = np.eye(n)
        a0[n:, :n] = -p0[:, :, b]
        a1 = np.zeros((m, m))
        a1[n:, :n] = p1[:, :, b] / 2.0  # -P = -P0 + P1 cos tau, cos tau = (e^{i tau} + e^{-i tau}) / 2
        hill = np.kron(np.eye(count), a0).astype(complex)
        hill -= np.kron(np.diag(1j * np.arange(-k, k + 1)), np.eye(m))
        hill += np.kron(np.eye(count, k=1) + np.eye(count, k=-1), a1)
        nu, vectors = np.linalg.eig(hill)
        power = (np.abs(vectors) ** 2).reshape(count, m, -1).sum(axis=1)  # each eigenvector's weight by harmonic
        centre = np.arange(-k, k + 1) @ power / power.sum(axis=0)  # its mean harmonic
        chosen: list[complex] = []
        for j in np.argsort(np.abs(centre)):  # the best-centred copy of each exponent, nu and nu + i k alike
            shift = [nu[j] - c for c in chosen]
            if all(abs(d - 1j * np.round(d.imag)) > 1e-7 * (1.0 + abs(nu[j])) for d in shift):
                chosen.append(complex(nu[j]))
            if len(chosen) == m:
                break
        out[b] = np.exp(2.0 * np.pi * np.array(chosen))
    return _sorted(out)


def _sorted(lam: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Each row by decreasing modulus, then by angle (a fixed order for equal moduli)."""
    order = np.lexsort((np.round(np.angle(lam), 12), -np.round(np.abs(lam), 12)), axis=-1)
    return np.take_along_axis(lam, order, axis=-1)
