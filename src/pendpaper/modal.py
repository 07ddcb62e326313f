"""Natural frequencies and mode shapes: a structured solver, and the paper's dense one for reference.

All frequencies are angular frequencies in rad/s, in ascending order.  The cart
chain has ``n + 1`` of them; the first is the rigid-body translation, exactly 0.

``method="dense"`` solves the paper's ``det(K - w^2 M) = 0`` with its matrices in
the link angles (eqs. 40, 44-45, 77-78): ``O(n^3)`` time, ``O(n^2)`` memory, and
the lowest modes of a long chain lose digits to rounding.  ``method="auto"`` (or
``"structured"``) works in bob positions (:mod:`pendpaper.positions`):

* fixed and cart chains: the frequencies are the singular values of a bidiagonal
  matrix ``C``, computed to high relative accuracy by dqds: every one of them by
  LAPACK's ``dlasq1`` in ``O(n^2)``; the ``k`` lowest by dqds stopped as soon as
  they are known (:mod:`pendpaper.dqds`), in ``O(n k)``.  A long chain's full
  spectrum is cut in two and computed on two cores at once (:func:`spectrum`):
  LAPACK's tridiagonal ``dsterf`` above the cut, where its error relative to the
  highest mode is small relative to each mode too, and dqds below.  Mode shapes
  by inverse iteration on the Golub-Kahan form of ``C`` (``dstein``; beyond 64 of
  them MRRR on ``C C^T``), read off the link rows, so the angles need no
  differencing of positions;
* tilt chains: the symmetric pentadiagonal ``M^{-1/2} K M^{-1/2}``, by LAPACK's
  banded eigensolver, accurate relative to the highest frequency; and the
  ``k <= LANCZOS_MAX_MODES`` lowest modes of a chain of at least
  ``LANCZOS_MIN_LINKS`` links (alone, or to correct the banded solver's lowest
  in a full spectrum) by Lanczos (``pendpaper.lanczos``) on the inverse
  problem, the flexibility ``K^{-1} M`` (:func:`pendpaper.positions.flexibility`),
  applied in ``O(n)``.  The lowest modes are its largest eigenvalues, so they come
  out with relative error about ``eps (omega_k / omega_1)^2``, in ``O(n k)`` time
  and memory.

The five lowest frequencies of a million links take under a second (fixed, cart)
or under two (tilt).

Every method solves the chain in reduced units (:func:`pendpaper.positions.reduced`):
masses, lengths and ``g`` scaled by powers of two (exactly) to the heaviest bob,
the longest link and a ``g`` of about 10, the frequencies then scaled back by
``sqrt(g / l)``.  So bobs of ``1e308`` kg, ``g = 1e308`` or links of ``1e-300`` m
give the right frequencies; a chain whose mass, length or stiffness ratios, or
whose frequencies in rad/s, lie beyond the double range is refused with a
:class:`ValueError` naming the parameters -- never a NaN, an inf or a zero.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import NamedTuple

import numpy as np
import scipy.linalg
import scipy.linalg.lapack as lapack
import scipy.sparse.linalg
from numpy.typing import NDArray

from ._lapack import (
    banded_eigenvalues,
    bidiagonal_singular_values,
    tridiagonal_count_below,
    tridiagonal_eigenvalues,
)
from ._validation import integer
from .chain import Chain
from .dqds import lowest_singular_values
from .lanczos import NoConvergence, largest_eigenpairs
from .positions import (
    ChainArrays,
    bidiagonal,
    flexibility,
    golub_kahan_path,
    hinged_band,
    link_gram,
    link_springs,
    reduced,
    relative_positions,
    restored_frequencies,
)

METHODS = ("auto", "structured", "dense")
LANCZOS_MIN_LINKS = 1500
"""Tilt chains at least this long get their ``k <= LANCZOS_MAX_MODES`` lowest modes by Lanczos."""
LANCZOS_MAX_MODES = 32
SLICE = 2.0**-10
"""The full spectrum of a long fixed or cart chain is cut at this fraction of the Gershgorin bound of ``C C^T``."""
SLICED_MIN_LINKS = 800
"""From this length on, one chain's full spectrum is sliced, if at most ``SLICED_MAX_SHARE`` of it lies below."""
SLICED_MAX_SHARE = 0.2
_DENSE_HINGED_LINKS = 32  # up to this a tilt chain's pentadiagonal is solved as a (tiny) dense matrix
_INVERSE_ITERATION_MAX = 64  # mode shapes by inverse iteration up to this many

Array = NDArray[np.float64]


class Modes(NamedTuple):
    """Natural frequencies and mode shapes, as returned by :func:`modes`.

    Attributes
    ----------
    frequencies : ndarray, shape (k,)
        Angular frequencies in rad/s, ascending.
    shapes : ndarray, shape (ndof, k)
        Mode shapes in the paper's coordinates (``theta_0`` first for the cart),
        one per column, M-orthonormal: ``shapes.T @ M @ shapes = I``.  Each column
        is signed so that its largest-magnitude entry is positive.
    """

    frequencies: Array
    shapes: Array


def _check(chain: Chain, k: int | None, method: str) -> int:
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a pendpaper.Chain, got {chain!r}")
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if k is None:
        return chain.ndof
    return integer("k", k, low=1, high=chain.ndof)


# ---------------------------------------------------------------------------------------------- mode shapes
def _mass_norms(chain: Chain, shapes: Array) -> Array:
    """``sqrt(diag(shapes^T M shapes))`` in ``O(n k)``: the kinetic energy of the bobs (and cart)."""
    u = relative_positions(chain.lengths, shapes[-chain.n :])
    if chain.pivot != "cart":
        return np.sqrt(chain.masses @ u**2)
    assert chain.cart_mass is not None
    return np.sqrt(chain.masses @ (u + shapes[0]) ** 2 + chain.cart_mass * shapes[0] ** 2)


def _paper_shapes(chain: Chain, theta: Array, rigid: bool) -> Array:
    """Shapes in the paper's coordinates from the link angles ``theta`` (n, k) of elastic modes.

    For the cart, ``theta_0`` follows from conservation of momentum (an elastic mode
    is M-orthogonal to the rigid translation) and the rigid mode is put first if
    ``rigid``.  Columns are M-normalized and signed (largest entry positive).
    """
    theta = np.ldexp(theta, -np.frexp(np.abs(theta).max(axis=0))[1])  # exactly to O(1) first: no overflow in M
    if chain.pivot == "cart":
        assert chain.cart_mass is not None
        moving = chain.cart_mass + chain.total_mass
        cart = -(chain.masses @ relative_positions(chain.lengths, theta)) / moving
        theta = np.vstack((cart, theta))
        if rigid:
            translation = np.zeros((chain.ndof, 1))
            translation[0] = 1.0
            theta = np.hstack((translation, theta))
    return _signed(theta / _mass_norms(chain, theta))


def _signed(shapes: Array) -> Array:
    """Each column signed so that its largest-magnitude entry is positive."""
    big = np.argmax(np.abs(shapes), axis=0)
    return shapes * np.sign(shapes[big, np.arange(shapes.shape[1])])


def _with_rigid(chain: Chain, omega: Array) -> Array:
    return np.concatenate(([0.0], omega)) if chain.pivot == "cart" else omega


# ---------------------------------------------------------------------------------------------- dense reference
def _dense(chain: Chain, count: int, vectors: bool) -> Modes:
    """Generalized symmetric eigenproblem ``K v = w^2 M v`` in the paper's coordinates.

    For the cart the rigid-body mode is split off exactly: conservation of
    horizontal momentum eliminates ``theta_0`` (a Schur complement of ``M``).
    """
    m, kmat = chain.mass_matrix(), chain.stiffness_matrix()
    rigid = chain.pivot == "cart"
    if rigid:
        m00, m0 = m[0, 0], m[0, 1:]
        m_red, k_red = m[1:, 1:] - np.outer(m0, m0) / m00, kmat[1:, 1:]
    else:
        m_red, k_red = m, kmat
    elastic = count - rigid
    lam, y = np.empty(0), np.empty((chain.n, 0))
    if elastic > 0:
        sel = (0, elastic - 1)
        try:
            if vectors:
                lam, y = scipy.linalg.eigh(k_red, m_red, subset_by_index=sel)
            else:
                lam = scipy.linalg.eigh(k_red, m_red, subset_by_index=sel, eigvals_only=True)
        except np.linalg.LinAlgError:  # M lost its positive definiteness to rounding
            raise ValueError(f"method='dense' cannot solve this chain: in the link angles its mass matrix is not "
                             f"positive definite in floating point (masses and lengths span too wide a range); "
                             f"use method='auto': {chain!r}") from None
    omega = _with_rigid(chain, np.sqrt(np.clip(lam, 0.0, None)))  # K_red is positive definite; clip rounding only
    return Modes(omega, _paper_shapes(chain, y, rigid) if vectors else np.empty((chain.ndof, 0)))


# ---------------------------------------------------------------------------------------------- structured
def _hinged_eigenvalues(band: Array) -> Array:
    """Eigenvalues, ascending, of ``p`` symmetric pentadiagonals in lower band storage (p, 3, n)."""
    p, _, n = band.shape
    if n <= _DENSE_HINGED_LINKS:
        dense = np.zeros((p, n, n))
        for q in range(3):
            i = np.arange(n - q)
            dense[:, i + q, i] = dense[:, i, i + q] = band[:, q, : n - q]
        return np.linalg.eigvalsh(dense)
    return np.array([banded_eigenvalues(b) for b in band]).reshape(p, n)


def spectrum_cut(diagonal: Array, offdiagonal: Array) -> float:
    """The ``omega^2`` at which :func:`spectrum` cuts a long fixed or cart chain's spectrum.

    ``SLICE`` times the Gershgorin bound of the tridiagonal ``C C^T``
    (:func:`pendpaper.positions.link_gram`), given by its diagonal and off-diagonal.
    """
    radius = np.abs(np.concatenate(([0.0], offdiagonal))) + np.abs(np.concatenate((offdiagonal, [0.0])))
    return SLICE * float(np.max(diagonal + radius))


def _sliced_hinged(arrays: ChainArrays) -> Array:
    """Every frequency of one long tilt chain: the banded solver beside Lanczos for the lowest; see :func:`spectrum`."""
    assert arrays.stiffness is not None
    n = arrays.masses.shape[1]
    chain = arrays.chain()
    with ThreadPoolExecutor(max_workers=1) as pool:  # dsbevd releases the GIL; Lanczos is NumPy on short vectors
        lowest = pool.submit(_lanczos, chain, min(LANCZOS_MAX_MODES, n), False)
        lam = banded_eigenvalues(hinged_band(arrays)[0])
        low = lowest.result().frequencies ** 2
    # each mode from the solver with the smaller error: Lanczos eps lam / lam_1, banded eps lam_max / lam
    taken = int(np.count_nonzero(low < np.sqrt(lam[-1] * low[0])))
    if np.any(np.abs(low[:taken] - lam[:taken]) > 64 * n * np.finfo(np.float64).eps * lam[-1]):
        raise ArithmeticError("Lanczos and the banded solver disagree on the lowest modes of the tilt chain")
    lam[:taken] = low[:taken]
    return np.sqrt(np.clip(lam, 0.0, None))[None]  # positive definite; clip rounding only


def _sliced_spectrum(arrays: ChainArrays) -> Array | None:
    """Every frequency of one long chain, in two slices computed side by side; see :func:`spectrum`.

    ``None`` when the chain is short, or too much of its spectrum lies below the cut.
    """
    p, n = arrays.masses.shape
    if p != 1 or n < SLICED_MIN_LINKS:
        return None
    if arrays.pivot == "tilt":
        return _sliced_hinged(arrays) if n >= LANCZOS_MIN_LINKS else None
    gram_d, gram_e = (a[0] for a in link_gram(arrays))
    cut = spectrum_cut(gram_d, gram_e)
    if tridiagonal_count_below(gram_d, gram_e, cut) > SLICED_MAX_SHARE * n:
        return None
    d, e = (a[0] for a in bidiagonal(arrays))
    with ThreadPoolExecutor(max_workers=1) as pool:  # dsterf releases the GIL; dqds takes it between its steps
        below = pool.submit(lowest_singular_values, d, e, below=np.sqrt(cut))
        lam = tridiagonal_eigenvalues(gram_d, gram_e)
        lower = below.result()
    rigid = int(arrays.cart_mass is not None)  # C C^T holds the elastic modes only
    return np.concatenate((lower, np.sqrt(lam[lower.size - rigid :])))[None]


def spectrum(arrays: ChainArrays) -> Array:
    """Every natural frequency (rad/s, ascending) of each chain of a batch, by the structured solver.

    Fixed and cart chains: the singular values of the bidiagonal ``C``, by dqds
    (LAPACK ``dlasq1``), to high relative accuracy.  For one long chain (at least
    ``SLICED_MIN_LINKS``) the spectrum is cut at ``SLICE`` times the Gershgorin
    bound ``G`` of the tridiagonal ``C C^T``, and the two sides are computed at
    once on two threads: above the cut by LAPACK's ``dsterf`` on ``C C^T``, whose
    error is of order ``eps G`` and so at most ``eps / SLICE`` (``2e-13``) relative
    to each ``omega^2`` there; below it, the ``omega`` by dqds stopped at the cut
    (:mod:`pendpaper.dqds`).  The cut is low, so that the dqds side ends well
    before ``dsterf`` even when the second core is shared (OpenBLAS keeps its
    threads spinning for a while after a multithreaded call); the whole then takes
    about as long as ``dsterf`` alone, against 1.2 times that for dqds on every
    mode.  When more than ``SLICED_MAX_SHARE`` of the modes lie below the cut,
    dqds takes them all.
    Tilt chains: the pentadiagonal ``M^{-1/2} K M^{-1/2}`` by LAPACK's banded
    eigensolver ``dsbevd``, accurate relative to the highest frequency; for one
    chain of at least ``LANCZOS_MIN_LINKS`` links, beside it on a second thread,
    the ``LANCZOS_MAX_MODES`` lowest by Lanczos, which replace the banded values
    wherever their error bound ``eps omega^2 / omega_1^2`` is the smaller of the
    two (below ``omega^2 = omega_1 omega_max``): at 3000 links the lowest mode's
    error falls from about ``2e-10`` to rounding.

    Each chain is solved in the reduced units of :func:`pendpaper.positions.reduced`
    (powers of two: exact), so that masses, lengths or ``g`` near the ends of the
    double range neither overflow nor underflow on the way.

    Parameters
    ----------
    arrays : ChainArrays
        ``p`` chains of one pivot and one length.

    Returns
    -------
    ndarray, shape (p, ndof)
        For the cart, column 0 is the rigid-body mode, exactly 0.

    Raises
    ------
    ValueError
        Naming the parameters, for a chain whose frequencies cannot be computed
        within the double range (see :func:`pendpaper.positions.reduced` and
        :func:`pendpaper.positions.restored_frequencies`).
    """
    unit, units = reduced(arrays)
    return restored_frequencies(arrays, units, _spectrum(unit))


def _spectrum(arrays: ChainArrays) -> Array:
    """:func:`spectrum` of chains already in reduced units (or in units that keep the arithmetic in range)."""
    omega = _sliced_spectrum(arrays)
    if omega is None and arrays.pivot == "tilt":
        omega = np.sqrt(np.clip(_hinged_eigenvalues(hinged_band(arrays)), 0.0, None))  # positive definite
    elif omega is None:
        omega = bidiagonal_singular_values(*bidiagonal(arrays))
    if arrays.pivot == "cart":
        omega[:, 0] = 0.0  # dqds returns the zero singular value exactly; state it
    return omega


def _bidiagonal_lowest(arrays: ChainArrays, count: int) -> Array:
    """The ``count`` lowest frequencies of one fixed or cart chain: dqds stopped early, ``O(n count)``."""
    size = arrays.masses.shape[1] + (arrays.cart_mass is not None)
    if count > SLICED_MAX_SHARE * size:
        return _spectrum(arrays)[0, :count]
    omega = lowest_singular_values(*(a[0] for a in bidiagonal(arrays)), count=count)
    if arrays.pivot == "cart":
        omega[0] = 0.0
    return omega


def _link_vectors(arrays: ChainArrays, omega: Array) -> Array:
    """Left singular vectors of ``C`` (one per link) for its singular values ``omega`` (> 0, ascending).

    A few by inverse iteration on the Golub-Kahan form (LAPACK ``dstein``), whose
    link rows hold them: their accuracy is set by ``eps omega_max / gap``.  Inverse
    iteration reorthogonalizes within clusters, ``O(n k^2)``; beyond
    ``_INVERSE_ITERATION_MAX`` vectors, MRRR (``dstemr``) on the tridiagonal ``C C^T``.
    """
    n, rigid = arrays.masses.shape[1], arrays.cart_mass is not None
    if omega.size > _INVERSE_ITERATION_MAX:
        diagonal, offdiagonal = (a[0] for a in link_gram(arrays))
        select = (0, omega.size - 1)
        return scipy.linalg.eigh_tridiagonal(diagonal, offdiagonal, select="i", select_range=select,
                                             lapack_driver="stemr")[1]
    if omega.size == 0:
        return np.empty((n, 0))
    path = golub_kahan_path(arrays)[0]
    size = path.size + 1
    split = np.zeros(size, dtype=np.intc)
    split[0] = size
    z, info = lapack.dstein(np.zeros(size), path, omega, np.ones(size, dtype=np.intc), split)
    if info != 0:
        raise ArithmeticError(f"LAPACK dstein failed (info={info}) on the Golub-Kahan form")
    return z[1::2] if rigid else z[0::2]


def _bidiagonal_modes(chain: Chain, count: int) -> Modes:
    """Fixed or cart chain: frequencies by dqds; link angles from the left singular vectors.

    ``C v = omega w`` with ``v = M^{1/2} u`` gives ``l_j theta_j = u_j - u_{j-1} =
    omega w_j / sqrt(d_j)``: the angles without differencing positions.
    """
    arrays = ChainArrays.from_chain(chain)
    rigid = chain.pivot == "cart"
    omega = _bidiagonal_lowest(arrays, count)
    elastic = omega[int(rigid) :]
    links = _link_vectors(arrays, elastic)
    theta = elastic * links / (chain.lengths * np.sqrt(link_springs(arrays)[0]))[:, None]
    return Modes(omega, _paper_shapes(chain, theta, rigid))


def _hinged_modes(chain: Chain, count: int) -> Modes:
    """Tilt chain: banded eigensolver on ``M^{-1/2} K M^{-1/2}`` in bob positions.

    A few modes by bisection and inverse iteration (``dsbevx``), many by divide and
    conquer on them all (``dsbevd``); both form the ``n x n`` reduction to tridiagonal.
    The eigenvectors ``z = M^{1/2} u`` are orthonormal, so the angles
    ``theta_j = (u_j - u_{j-1}) / l_j`` are M-orthonormal and accurate relative to the
    highest mode (``eps omega_max^2 / gap``).  The frequencies are :func:`spectrum`'s.
    """
    arrays = ChainArrays.from_chain(chain)
    band = hinged_band(arrays)[0]
    band = np.ldexp(band, -np.frexp(np.abs(band).max())[1])  # exactly: LAPACK's own rescaling of dsbevx fails far out
    if count <= _INVERSE_ITERATION_MAX:
        z = scipy.linalg.eig_banded(band, lower=True, select="i", select_range=(0, count - 1))[1]
    else:
        z = scipy.linalg.eig_banded(band, lower=True)[1][:, :count]
    u = z / np.sqrt(chain.masses)[:, None]
    theta = np.diff(u, axis=0, prepend=0.0) / chain.lengths[:, None]
    return Modes(_spectrum(arrays)[0, :count], _paper_shapes(chain, theta, rigid=False))


def _lanczos_pays(chain: Chain, count: int) -> bool:
    return chain.pivot == "tilt" and chain.n >= LANCZOS_MIN_LINKS and count <= LANCZOS_MAX_MODES


def _lanczos(chain: Chain, count: int, vectors: bool) -> Modes:
    """The ``count`` lowest modes of a tilt chain as the largest eigenvalues ``1 / omega^2`` of its flexibility.

    See :func:`pendpaper.positions.flexibility`.  ARPACK (restarted Lanczos) takes
    over in the rare case the unrestarted Lanczos of :mod:`pendpaper.lanczos` has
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


def _structured(chain: Chain, count: int, vectors: bool) -> Modes:
    if _lanczos_pays(chain, count):
        return _lanczos(chain, count, vectors)
    if chain.pivot != "tilt":
        if vectors:
            return _bidiagonal_modes(chain, count)
        return Modes(_bidiagonal_lowest(ChainArrays.from_chain(chain), count), np.empty((chain.ndof, 0)))
    if not vectors:
        return Modes(_spectrum(ChainArrays.from_chain(chain))[0, :count], np.empty((chain.ndof, 0)))
    return _hinged_modes(chain, count)


def _solve(chain: Chain, count: int, method: str, vectors: bool) -> Modes:
    """The ``count`` lowest modes, solved in reduced units (:func:`pendpaper.positions.reduced`) and scaled back.

    Angles scale with ``1 / sqrt(m l^2)`` and the cart's travel with ``1 / sqrt(m)`` (M-normalization).
    """
    arrays = ChainArrays.from_chain(chain)
    unit, units = reduced(arrays)
    with np.errstate(**({"all": "ignore"} if vectors else {})):  # shapes beyond the double range are refused below
        found = (_dense if method == "dense" else _structured)(unit.chain(), count, vectors)
    omega = restored_frequencies(arrays, units, found.frequencies[None])[0]
    if not vectors:
        return Modes(omega, found.shapes)
    half_mass, rigid = int(units.mass[0]) // 2, int(chain.pivot == "cart")
    exponents = np.full(chain.ndof, -(half_mass + int(units.length[0])))
    exponents[:rigid] = -half_mass
    with np.errstate(over="ignore", under="ignore"):
        shapes = np.ldexp(found.shapes, exponents[:, None])
    largest = np.abs(shapes).max(axis=0, initial=0.0)
    if not (np.all(largest >= np.finfo(np.float64).tiny) and np.isfinite(shapes).all()):
        raise ValueError(f"masses and lengths give M-normalized mode shapes beyond the double range (link angles "
                         f"scale as 1 / sqrt(m l^2)): heaviest bob {chain.masses.max()!r} kg, longest link "
                         f"{chain.lengths.max()!r} m")
    return Modes(omega, _signed(shapes))


def natural_frequencies(chain: Chain, k: int | None = None, method: str = "auto") -> Array:
    """Natural (angular) frequencies of a chain, in rad/s, ascending.

    Parameters
    ----------
    chain : Chain
        The system.
    k : int, optional
        Return only the ``k`` lowest (``1 <= k <= chain.ndof``).
    method : {"auto", "structured", "dense"}
        ``"dense"`` solves ``det(K - w^2 M) = 0`` with the paper's matrices;
        ``"auto"`` and ``"structured"`` use the structured solvers described in
        :mod:`pendpaper.modal` (high relative accuracy; ``O(n^2)`` for every
        frequency, ``O(n k)`` for the ``k`` lowest of a long chain).

    Returns
    -------
    ndarray, shape (k,) or (ndof,)
        For the cart pivot the first entry is the rigid-body mode, exactly 0.

    Raises
    ------
    ValueError
        For a bad ``k`` or ``method``, or a chain beyond the double range (see
        :func:`pendpaper.positions.reduced`): a bob lighter than about ``1e-307``
        of the heaviest (a subnormal ratio: a ``1e-320`` kg bob beside a 1 kg one),
        a link shorter than about ``1e-307`` of the longest, a cart mass or a hinge
        stiffness (relative to ``m g l``) beyond ``1e+-307``, squared frequencies
        overflowing in the reduced units, or a frequency in rad/s beyond the double
        range.  ``method="dense"`` may also refuse a chain whose paper matrices are
        not numerically positive definite.

    Notes
    -----
    The ``k`` lowest of a fixed or cart chain (``k`` up to a fifth of the modes)
    come from dqds stopped early, the full spectrum from dqds run to the end (or,
    for one chain of at least ``SLICED_MIN_LINKS`` links, cut in two and computed
    on two threads): the two agree to rounding, not to the bit.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.natural_frequencies(pp.Chain.uniform(2, "cart")).round(3)
    array([0.   , 3.527, 6.813])
    """
    return _solve(chain, _check(chain, k, method), method, vectors=False).frequencies


def modes(chain: Chain, k: int | None = None, method: str = "auto") -> Modes:
    """Natural frequencies and M-orthonormal mode shapes; see :class:`Modes`.

    Parameters are those of :func:`natural_frequencies`.

    Notes
    -----
    Memory is ``O(n k)`` except for more than ``LANCZOS_MAX_MODES`` shapes of a
    tilt chain, where the banded eigensolver's reduction to tridiagonal form keeps
    an ``n x n`` matrix (``method="dense"`` needs ``O(n^2)`` always).
    """
    return _solve(chain, _check(chain, k, method), method, vectors=True)
