"""The smallest singular values of a bidiagonal matrix, by dqds stopped as soon as they are known.

dqds (Fernando & Parlett 1994; Parlett & Marques 2000) computes the singular
values of a bidiagonal matrix ``B`` as the eigenvalues of ``B^T B`` held in qd
form, ``q_k = d_k^2`` and ``e_k = f_k^2`` (``d`` the diagonal, ``f`` the
super-diagonal), to high relative accuracy.  Every step applies a shift that
keeps the qd array positive definite and deflates at its bottom, so the shifts
accumulated in ``sigma`` stay below every eigenvalue not yet deflated: the
eigenvalues come out smallest first, and once ``sigma`` has passed a bound (or
``count`` deflated ones lie below it) the rest cannot change them.  LAPACK's
``dlasq2`` always runs to the end; this module is its driver loop written in
NumPy around LAPACK's own dqds step ``dlasq3`` (deflation tests, the shift
strategy ``dlasq4`` and the transform ``dlasq5``), stopped early.  The ``k``
smallest of ``N`` cost ``O(N k)``, all of them ``O(N^2)``.  The relative error of
each is of order ``N eps`` at worst: about ``1e-14`` for 3000 rows and ``1e-12``
for a million on the all-ones bidiagonal, whose singular values are known.

Two things of ``dlasq2`` are left out: its two opening zero-shift sweeps (the
first ``dlasq3`` step starts from the Gershgorin-type shift of each block
instead), and its flipping of a block whose smallest ``d`` lies near the top, a
convergence heuristic (``dlasq3`` still reverses the array when that pays).
"""

from __future__ import annotations

import ctypes
import numbers

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._lapack import DLASQ3

Array = NDArray[np.float64]

_TOL2 = (100 * np.finfo(np.float64).eps) ** 2  # dlasq2's tolerance for a negligible e, squared
_SCALED_EXPONENT = int(np.log2(np.finfo(np.float64).eps / np.finfo(np.float64).tiny)) // 2  # 485
_CBIAS = 1.5  # dlasq2 reverses the array if its last q exceeds the first by this factor


class _Dqds:
    """The ping-pong qd array of ``dlasq2`` and the scalars ``dlasq3`` keeps between steps.

    ``z[4k-4], z[4k-3], z[4k-2], z[4k-1]`` hold ``q_k, qq_k, e_k, ee_k`` (Fortran's
    ``Z(4k-3) .. Z(4k)``, ``k`` from 1): ``dlasq5`` maps one pair to the other.
    """

    def __init__(self, q: Array, e: Array) -> None:
        size = q.size
        if _CBIAS * q[0] < q[-1]:
            q, e = q[::-1], e[::-1]
        self.z = z = np.zeros(4 * size + 4)
        z[0 : 4 * size : 4] = z[1 : 4 * size : 4] = q
        z[2 : 4 * size - 4 : 4] = z[3 : 4 * size - 4 : 4] = e  # e_N = 0
        self.ints = np.zeros(8, dtype=np.intc)  # i0 n0 pp nfail iter ndiv ieee ttype
        self.reals = np.zeros(11)  # dmin sigma desig qmax dmin1 dmin2 dn dn1 dn2 g tau
        self.ints[6] = 1  # IEEE arithmetic: dlasq5 may divide by zero and test for NaN
        i, r = (a.ctypes.data for a in (self.ints, self.reals))
        ci, cr = self.ints.itemsize, self.reals.itemsize
        addresses = [i, i + ci, z.ctypes.data, i + 2 * ci] + [r + j * cr for j in range(4)]
        addresses += [i + j * ci for j in range(3, 8)] + [r + j * cr for j in range(4, 11)]
        self.args = [ctypes.c_void_p(a) for a in addresses]

    def start_block(self, n0: int, sigma: float) -> int:
        """Set up the last unreduced block ending at ``n0`` (1-based); return its top ``i0``.

        ``dlasq2``'s scan upward to the first split (an ``e <= 0``), with its ``qmax``
        and the Gershgorin-type initial shift ``qmin - 2 sqrt(qmin emax)``, where
        ``qmin`` and ``emax`` accumulate while ``qmin >= 4 emax``.
        """
        z = self.z
        q = z[0 : 4 * n0 : 4]
        e = z[2 : 4 * n0 - 4 : 4]
        splits = np.flatnonzero(e <= 0)
        i0 = int(splits[-1]) + 2 if splits.size else 1
        steps_q = q[i0:n0][::-1]  # q_k for k = n0 .. i0 + 1
        steps_e = e[i0 - 1 : n0 - 1][::-1]  # e_{k-1}
        above = q[i0 - 1 : n0 - 1][::-1]  # q_{k-1}
        qmax = max(q[n0 - 1], float(np.max(above + steps_e, initial=0.0)))
        qmin, emax = q[n0 - 1], 0.0
        if steps_e.size:
            run_q = np.minimum(np.minimum.accumulate(steps_q), q[n0 - 1])
            run_e = np.maximum.accumulate(steps_e)
            before_q = np.concatenate(([q[n0 - 1]], run_q[:-1]))
            before_e = np.concatenate(([0.0], run_e[:-1]))
            frozen = np.flatnonzero(before_q < 4 * before_e)
            qmin, emax = (before_q[frozen[0]], before_e[frozen[0]]) if frozen.size else (run_q[-1], run_e[-1])
        self.ints[:3] = i0, n0, 0
        self.reals[:4] = -max(0.0, qmin - 2 * np.sqrt(qmin) * np.sqrt(emax)), sigma, 0.0, qmax
        return i0

    def split(self, i0: int, n0: int) -> int:
        """``dlasq2``'s search for negligible ``e`` in ``i0 .. n0 - 3``; mark each with ``-sigma``.

        Returns the new top of the block: the blocks above wait, their ``sigma`` in the mark.
        """
        z, sigma = self.z, self.reals[1]
        k = np.arange(i0, n0 - 2)
        q, e, ee = z[4 * k - 4], z[4 * k - 2], z[4 * k - 1]
        hit = np.flatnonzero((ee <= _TOL2 * q) | (e <= _TOL2 * sigma))
        if hit.size:
            z[4 * k[hit] - 2] = -sigma
            top = int(k[hit[-1]])
            tail = k[hit[-1] + 1 :]
            qmax = float(np.max(z[4 * tail], initial=0.0))
            emin = min(z[4 * top + 2], float(np.min(z[4 * tail - 2], initial=np.inf)))
            oldemin = min(z[4 * top + 3], float(np.min(z[4 * tail - 1], initial=np.inf)))
        else:
            top = i0 - 1
            qmax = max(z[4 * i0 - 4], float(np.max(z[4 * k], initial=0.0)))
            emin = min(z[4 * i0 - 2], float(np.min(e, initial=np.inf)))
            oldemin = min(z[4 * i0 - 1], float(np.min(ee, initial=np.inf)))
        z[4 * n0 - 2], z[4 * n0 - 1] = emin, oldemin
        self.reals[3] = qmax
        self.ints[0] = top + 1
        return top + 1


def lowest_eigenvalues(q: ArrayLike, e: ArrayLike, count: int | None = None, below: float = np.inf) -> Array:
    """The smallest eigenvalues of the positive semi-definite qd array ``(q, e)``, ascending.

    Parameters
    ----------
    q : array_like, shape (N,)
        ``q_k >= 0``; with ``e``, the tridiagonal ``L U`` (``L`` unit lower
        bidiagonal with ``e``, ``U`` upper bidiagonal with ``q`` and ones above).
    e : array_like, shape (N - 1,)
        ``e_k >= 0``.
    count : int, optional
        Return the ``count`` smallest (``1 <= count <= N``).
    below : float, optional
        Return only those below ``below`` (``> 0``).

    Returns
    -------
    ndarray
        Each to high relative accuracy.
    """
    q, e = np.array(q, dtype=np.float64), np.array(e, dtype=np.float64)
    size = q.size
    if q.ndim != 1 or size == 0 or e.shape != (size - 1,):
        raise ValueError(f"q and e must have shapes (N,) and (N - 1,), N >= 1; got {q.shape} and {e.shape}")
    for name, values in (("q", q), ("e", e)):
        bad = ~(np.isfinite(values) & (values >= 0))
        if bad.any():
            raise ValueError(f"{name} must hold finite non-negative numbers, got {values[bad][:3]!r}")
    if count is not None and (isinstance(count, bool) or not isinstance(count, numbers.Integral)
                              or not 1 <= count <= size):
        raise ValueError(f"count must be in 1..{size}, got {count!r}")
    if not below > 0:
        raise ValueError(f"below must be positive, got {below!r}")
    wanted = size if count is None else count
    run = _Dqds(q, e)
    found = np.empty(size)
    deflated = 0
    # Each block runs until it is finished or its sigma, below all its eigenvalues left, reaches `stop`: then
    # every eigenvalue of it below `stop` is found.  Once `wanted` found ones lie below the current sigma, `stop`
    # falls to the largest of those, and this block and the ones split off above it need only run up to it.
    stop = below
    n0 = size
    while n0 >= 1:
        i0 = run.start_block(n0, sigma=0.0 if n0 == size else -run.z[4 * n0 - 2])
        for _ in range(100 * (n0 - i0 + 1)):
            if i0 > n0 or run.reals[1] >= stop:
                break
            DLASQ3(*run.args)
            top = int(run.ints[1])
            if top < n0:
                found[deflated : deflated + n0 - top] = run.z[4 * top : 4 * n0 : 4]
                deflated += n0 - top
                n0 = top
                known = found[:deflated][found[:deflated] < run.reals[1]] if count is not None else found[:0]
                if known.size >= wanted:
                    stop = min(stop, np.partition(known, wanted - 1)[wanted - 1])
            run.ints[2] = pp = 1 - run.ints[2]
            if pp == 0 and n0 - i0 >= 3 and (
                run.z[4 * n0 - 1] <= _TOL2 * run.reals[3] or run.z[4 * n0 - 2] <= _TOL2 * run.reals[1]
            ):
                i0 = run.split(i0, n0)
        else:
            raise ArithmeticError(f"dqds did not converge in {100 * (n0 - i0 + 1)} steps on rows {i0}..{n0}")
        n0 = min(n0, i0 - 1)
    values = np.sort(found[:deflated])
    return values[values < below][:wanted]


def lowest_singular_values(diagonal: ArrayLike, superdiagonal: ArrayLike, count: int | None = None,
                           below: float = np.inf) -> Array:
    """The smallest singular values of an upper bidiagonal matrix, ascending, to high relative accuracy.

    The eigenvalues of ``B^T B`` by :func:`lowest_eigenvalues`, whose ``count`` and
    ``below`` (here a singular value) these are, in ``O(N k)`` for the ``k``
    returned.  The matrix is first scaled by a power of two so that squaring its
    entries neither overflows nor loses them (singular values down to about
    ``1e-300`` of the largest).

    Parameters
    ----------
    diagonal : array_like, shape (N,)
    superdiagonal : array_like, shape (N - 1,)
    count : int, optional
    below : float, optional

    Returns
    -------
    ndarray
    """
    d, f = np.abs(np.asarray(diagonal, dtype=np.float64)), np.abs(np.asarray(superdiagonal, dtype=np.float64))
    # like dlasq1: the largest entry to about sqrt(eps / tiny), so the squares span the whole exponent range
    exponent = np.frexp(max(float(np.max(d, initial=0.0)), float(np.max(f, initial=0.0))))[1] - _SCALED_EXPONENT
    d, f = np.ldexp(d, -exponent), np.ldexp(f, -exponent)
    # stop the squares a little past the bound, then cut the singular values at it exactly
    squared_below = np.ldexp(below, -exponent) ** 2 * (1 + 4 * np.finfo(np.float64).eps) if below > 0 else below
    values = np.ldexp(np.sqrt(lowest_eigenvalues(d**2, f**2, count, squared_below)), exponent)
    return values[values < below]
