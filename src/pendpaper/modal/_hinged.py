"""Tilt chains: the singular values of a tridiagonal, the lowest modes by the flexibility.

The frequencies are the singular values of the tridiagonal ``T`` of
:func:`pendpaper.modal._forms.hinged_tridiagonal`, reduced to a bidiagonal by
LAPACK's ``dgbbrd`` and solved as the fixed chain's
(:func:`pendpaper.modal._bidiagonal.singular_values`): each within a small
multiple of ``eps omega_max`` (relative error ``eps omega_max / omega``, where an
eigensolver on ``T^T T`` would give ``eps (omega_max / omega)^2``).  The lowest
``FLEXIBLE_MODES`` come from the inverse problem, the flexibility ``K^{-1} M``
(:func:`pendpaper.modal._forms.flexibility`), whose largest eigenvalues they are,
with relative error about ``eps (omega_k / omega_1)^2``: by Lanczos, or for a chain
of at most ``_DENSE_HINGED_LINKS`` links from its dense matrix.  Each mode is
taken from the solver with the smaller error bound.  For the ``k <=
LANCZOS_MAX_MODES`` lowest of a chain of at least ``LANCZOS_MIN_LINKS`` links,
Lanczos alone.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
import scipy.sparse.linalg
from numpy.typing import NDArray

from .._linalg.dqds import relative_error_bound
from .._linalg.lanczos import NoConvergence, largest_eigenpairs
from .._linalg.lapack import error_bound, tridiagonal_to_bidiagonal
from ..model import Chain, ChainArrays
from ._bidiagonal import singular_values
from ._forms import flexibility, hinged_band, hinged_tridiagonal
from ._shapes import INVERSE_ITERATION_MAX, Modes, _paper_shapes
from ._workers import side_by_side

Array = NDArray[np.float64]
LANCZOS_MIN_LINKS = 1500
"""Tilt chains at least this long get their ``k <= LANCZOS_MAX_MODES`` lowest modes by Lanczos alone."""
LANCZOS_MAX_MODES = 32
"""At most this many lowest modes of a long tilt chain come from Lanczos alone (more: the full spectrum)."""
FLEXIBLE_MODES = 16
"""A full spectrum's lowest modes computed from the flexibility too, the better of the two taken."""
_DENSE_HINGED_LINKS = 32  # up to this a tilt chain's T and flexibility are solved as (tiny) dense matrices


def _tridiagonal_frequencies(arrays: ChainArrays) -> Array:
    """The singular values of each chain's ``T``, ascending, shape (p, n)."""
    diagonal, superdiagonal, subdiagonal = hinged_tridiagonal(arrays)
    p, n = diagonal.shape
    if n <= _DENSE_HINGED_LINKS:
        dense = np.zeros((p, n, n))
        i = np.arange(n)
        dense[:, i, i] = diagonal
        dense[:, i[:-1], i[1:]] = superdiagonal
        dense[:, i[1:], i[:-1]] = subdiagonal
        return np.linalg.svd(dense, compute_uv=False)[:, ::-1]
    return np.array([singular_values(*tridiagonal_to_bidiagonal(*rows))
                     for rows in zip(diagonal, superdiagonal, subdiagonal, strict=True)]).reshape(p, n)


def _flexible_frequencies(chain: Chain) -> Array:
    """The ``min(FLEXIBLE_MODES, n)`` lowest frequencies from the flexibility, ascending."""
    if chain.n <= _DENSE_HINGED_LINKS:  # (the smallest, the highest modes', may round to zero or below)
        flexibilities = np.linalg.eigvalsh(flexibility(chain).apply(np.eye(chain.n)))[::-1][:FLEXIBLE_MODES]
        return 1.0 / np.sqrt(flexibilities[flexibilities > 0])
    return _lanczos(chain, FLEXIBLE_MODES, False).frequencies


def tridiagonal_error(omega: Array) -> Array:
    """The bound on the relative error of each frequency ``omega`` (ascending) from the singular values of ``T``.

    ``dgbbrd`` is backward stable, so each singular value moves by at most LAPACK's
    ``p(N) eps omega_max`` (:func:`pendpaper._linalg.lapack.error_bound`); the
    bidiagonal's own solve adds dqds' ``4 N eps``
    (:func:`pendpaper._linalg.dqds.relative_error_bound`).  Where the one pass hands
    the top of the spectrum to ``dsterf``, its ``eps omega_max^2 / omega`` is the
    smaller.
    """
    return error_bound(omega.size, omega[-1]) / omega + relative_error_bound(omega.size)


def flexibility_error(lowest: Array, size: int) -> Array:
    r"""The bound on the relative error of each of the lowest frequencies ``lowest`` (ascending) from the flexibility.

    Its eigenvalues ``1 / omega^2`` come within LAPACK's ``p(N) eps`` times the
    largest (dense; Lanczos converges to less), ``N = size``: relative to
    :math:`\omega_k`, ``N eps (omega_k / omega_1)^2``.
    """
    with np.errstate(over="ignore"):
        return error_bound(size, (lowest / lowest[0]) ** 2)


def _each_from_the_better(omega: Array, lowest: Array) -> Array:
    """``omega`` (singular values of ``T``) with its lowest replaced by ``lowest`` where their bound is the smaller.

    Raises ``ArithmeticError`` if the two differ by more than their bounds allow.
    """
    tridiagonal, flexible = tridiagonal_error(omega)[: lowest.size], flexibility_error(lowest, omega.size)
    taken = int(np.count_nonzero(flexible < tridiagonal))
    if np.any(np.abs(lowest[:taken] - omega[:taken]) > (tridiagonal + flexible)[:taken] * omega[:taken]):
        raise ArithmeticError("the flexibility and the singular values of T disagree on the lowest modes")
    return np.concatenate((lowest[:taken], omega[taken:]))


def hinged_frequencies(arrays: ChainArrays, workers: int = 1) -> Array:
    """Every frequency of each tilt chain of a batch (rad/s, ascending); see :func:`.batch_frequencies`.

    For one chain, the flexibility's lowest modes are computed beside the
    singular values of ``T`` with ``workers >= 2``: LAPACK's calls release the GIL.
    """
    p, n = arrays.masses.shape
    chains = [arrays.chain(row) for row in range(p)]
    if p == 1:
        lowest, omega = side_by_side(workers, lambda: _flexible_frequencies(chains[0]),
                                     lambda: _tridiagonal_frequencies(arrays)[0])
        return _each_from_the_better(omega, lowest)[None]
    omegas = _tridiagonal_frequencies(arrays)
    return np.array([_each_from_the_better(w, _flexible_frequencies(c))
                     for w, c in zip(omegas, chains, strict=True)]).reshape(p, n)


def _hinged_modes(chain: Chain, count: int) -> Modes:
    r"""Tilt chain: banded eigensolver on ``M^{-1/2} K M^{-1/2}`` in bob positions.

    A few modes by bisection and inverse iteration (``dsbevx``), many by divide and
    conquer on them all (``dsbevd``); both form the ``n x n`` reduction to tridiagonal.
    The eigenvectors ``z = M^{1/2} u`` are orthonormal, so the angles
    :math:`\theta_j = (u_j - u_{j-1}) / l_j` are M-orthonormal and accurate relative to the
    highest mode (``eps omega_max^2 / gap``).  The frequencies are :func:`hinged_frequencies`'.
    """
    arrays = ChainArrays.from_chain(chain)
    band = hinged_band(arrays)[0]
    band = np.ldexp(band, -np.frexp(np.abs(band).max())[1])  # exactly: LAPACK's own rescaling of dsbevx fails far out
    if count <= INVERSE_ITERATION_MAX:
        z = scipy.linalg.eig_banded(band, lower=True, select="i", select_range=(0, count - 1))[1]
    else:
        z = scipy.linalg.eig_banded(band, lower=True)[1][:, :count]
    u = z / np.sqrt(chain.masses)[:, None]
    theta = np.diff(u, axis=0, prepend=0.0) / chain.lengths[:, None]
    return Modes(hinged_frequencies(arrays)[0, :count], _paper_shapes(chain, theta, rigid=False))


def _lanczos_pays(chain: Chain, count: int) -> bool:
    return chain.pivot == "tilt" and chain.n >= LANCZOS_MIN_LINKS and count <= LANCZOS_MAX_MODES


def _lanczos(chain: Chain, count: int, vectors: bool) -> Modes:
    """The ``count`` lowest modes of a tilt chain as the largest eigenvalues ``1 / omega^2`` of its flexibility.

    See :func:`pendpaper.modal._forms.flexibility`.  ARPACK (restarted Lanczos) takes
    over in the rare case the unrestarted Lanczos of :mod:`pendpaper._linalg.lanczos` has
    not converged in its step budget.
    """
    operator = flexibility(chain)
    try:
        mu, z = largest_eigenpairs(operator.apply, chain.n, count, vectors=vectors)
    except NoConvergence:
        def apply(x: Array) -> Array:
            return operator.apply(x.reshape(chain.n, -1))

        found = scipy.sparse.linalg.eigsh(
            scipy.sparse.linalg.LinearOperator((chain.n, chain.n), matvec=apply, matmat=apply, dtype=np.float64),
            k=count, which="LA", tol=0, v0=np.ones(chain.n), return_eigenvectors=vectors)
        mu, z = found if vectors else (found, None)
        order = np.argsort(mu)[::-1]
        mu, z = mu[order], None if z is None else z[:, order]
    omega = 1.0 / np.sqrt(mu)
    if z is None:
        return Modes(omega, np.empty((chain.ndof, 0)))
    return Modes(omega, _paper_shapes(chain, operator.angles(z) / mu, rigid=False))
