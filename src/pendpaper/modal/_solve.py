"""The modal API: the dispatch of :func:`natural_frequencies`, :func:`modes` and :func:`batch_frequencies`."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit, from_angular
from .._linalg.dqds import relative_error_bound
from .._memory import FREQUENCY_BYTES_PER_LINK, SHAPE_BYTES_PER_LINK, affordable
from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import integer, one_of, real_array
from ..model import Chain, ChainArrays
from ._bidiagonal import SLICED_MIN_LINKS, _bidiagonal_lowest, _bidiagonal_modes, bidiagonal_frequencies
from ._dense import _dense
from ._hinged import (
    FLEXIBLE_MODES,
    _hinged_modes,
    _lanczos,
    _lanczos_pays,
    flexibility_error,
    hinged_frequencies,
    tridiagonal_error,
)
from ._shapes import INVERSE_ITERATION_MAX, Modes, _signed
from ._units import reduced, restored_frequencies
from ._workers import check_workers

Array = NDArray[np.float64]
METHODS = ("auto", "structured", "dense")
"""The ``method`` of :func:`natural_frequencies` and :func:`modes`: the structured solvers, or the paper's dense one."""


def _check(chain: Chain, k: int | None, method: str, vectors: bool, unit: str = "rad/s") -> int:
    check_chain("chain", chain)
    one_of("method", method, METHODS)
    check_unit(unit)
    count = chain.ndof if k is None else integer("k", k, low=1, high=chain.ndof)
    n = chain.ndof
    needed = FREQUENCY_BYTES_PER_LINK[chain.pivot] * n + (SHAPE_BYTES_PER_LINK * n * count if vectors else 0)
    if method == "dense" or (vectors and chain.pivot == "tilt" and count > INVERSE_ITERATION_MAX):
        needed += 6 * 8 * n * n  # the n x n matrices and LAPACK's copies
    elif vectors and chain.pivot == "tilt" and not _lanczos_pays(chain, count):
        needed += 8 * n * n  # dsbevx's n x n reduction to tridiagonal (_hinged_modes)
    what = "modes" if vectors else "natural frequencies"
    affordable(f"the {what} of a chain of {chain.n:,} links ({k or 'all'} of them, method={method!r})", needed)
    return count


@set_module("pendpaper.modal")
def batch_frequencies(arrays: ChainArrays, *, workers: int = 1) -> Array:
    r"""Every natural frequency (rad/s, ascending) of each chain of a batch, by the structured solver.

    Fixed and cart chains: the singular values of the bidiagonal :math:`C`, by dqds
    (LAPACK ``dlasq1``), to high relative accuracy.  For one long chain (thousands of links, with few of its
    modes below the cut) in one pass cut at a small fraction :math:`s` of the Gershgorin bound :math:`G` of
    :math:`C^T C`: dqds until its shift passes the cut, then LAPACK's
    ``dsterf`` on the rows it leaves, whose error of order :math:`\varepsilon G` is at most
    :math:`\varepsilon / s` (:math:`9 \times 10^{-13}`) relative to each :math:`\omega^2` above the cut.  That
    takes about as long as ``dsterf`` alone on every mode, against 1.2 times that
    for dqds on every mode.
    Tilt chains: the singular values of the tridiagonal :math:`T` whose :math:`T^T T` is
    :math:`M^{-1/2} K M^{-1/2}` (reduced to a bidiagonal by LAPACK's ``dgbbrd``, then as
    above), each within a small multiple of :math:`\varepsilon\, \omega_{max}`; the
    lowest from the flexibility :math:`K^{-1} M` (Lanczos; for
    one chain on a second thread with ``workers=2``), with error bound
    :math:`\varepsilon\, \omega^2 / \omega_1^2` relative, wherever that is the smaller of the two (below
    :math:`\omega^3 = \omega_1^2 \omega_{max}`).

    Each chain is solved in reduced units (masses, lengths and :math:`g` scaled by powers of two: exactly), so
    that masses, lengths or :math:`g` near the ends of the double range neither overflow nor underflow on the way.

    Parameters
    ----------
    arrays : ChainArrays
        ``p`` chains of one pivot and one length.
    workers : int, default 1
        Threads for one tilt chain's two solvers (``-1``: every core); the results are the same.

    Returns
    -------
    ndarray, shape (p, ndof)
        For the cart, column 0 is the rigid-body mode, exactly 0.

    Raises
    ------
    ValueError
        Naming the parameters, for a chain whose frequencies cannot be computed
        within the double range even in reduced units.

    Examples
    --------
    >>> import pendpaper as pp
    >>> batch = pp.model.ChainArrays.from_chain(pp.Chain.uniform(2, "cart"), 2)
    >>> batch.cart_mass[1] = 20.0
    >>> pp.modal.batch_frequencies(batch).round(3)
    array([[0.   , 3.527, 6.813],
           [0.   , 2.496, 5.83 ]])
    """
    unit, units = reduced(arrays)
    return restored_frequencies(arrays, units, _spectrum(unit, check_workers(workers)))


@set_module("pendpaper.modal")
def frequency_error(pivot: str, omega: ArrayLike) -> Array:
    """The documented bound on the relative error of each of a chain's natural frequencies by the structured solver.

    Fixed and cart chains: dqds' ``4 N eps``; for a full spectrum of at least ``SLICED_MIN_LINKS``
    frequencies, solved in one pass, plus ``dsterf``'s ``eps G`` relative to ``2 omega^2`` above the cut
    (``G <= 3 omega_max^2`` the Gershgorin bound).  Tilt chains: the smaller of the bounds of ``T``'s singular
    values, a small multiple of ``eps omega_max / omega``, and of the flexibility, ``eps (omega / omega_1)^2``,
    for the lowest modes, as each mode is taken from the solver with the smaller one.  A bound, with the
    constants the analysis must allow, not an estimate: the errors are usually far smaller.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The chain's pivot.
    omega : array_like, shape (ndof,)
        Every natural frequency of the chain, ascending, as :func:`natural_frequencies` gives them (the cart's
        rigid-body 0 first, whose bound is 0: it is exact); in any one unit.

    Returns
    -------
    ndarray, shape (ndof,)
        The bound on ``|computed - exact| / exact`` of each frequency.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(3, "cart")
    >>> bound = pp.modal.frequency_error("cart", pp.natural_frequencies(chain))
    >>> bound[0], bool(bound[1] < 1e-14)
    (np.float64(0.0), True)
    """
    one_of("pivot", pivot, ("fixed", "cart", "tilt"))
    given = omega
    omega = real_array("omega", omega)
    if omega.ndim != 1 or not np.all(np.isfinite(omega) & (omega >= 0)) or np.any(np.diff(omega) < 0):
        raise ValueError(f"omega must be a chain's frequencies, finite, >= 0 and ascending, got {given!r}")
    size = omega.size
    bound = np.zeros(size)
    elastic = omega > 0
    w = omega[elastic]
    if pivot == "tilt":
        flexible = np.full(size, np.inf)
        flexible[:FLEXIBLE_MODES] = flexibility_error(w[:FLEXIBLE_MODES], size)
        bound[elastic] = np.minimum(tridiagonal_error(w), flexible)
    else:
        bound[elastic] = relative_error_bound(size)
        if size >= SLICED_MIN_LINKS:
            bound[elastic] += np.finfo(np.float64).eps * 3 * w[-1] ** 2 / (2 * w**2)
    return bound


def _spectrum(arrays: ChainArrays, workers: int = 1) -> Array:
    """:func:`batch_frequencies` of chains already in reduced units (or in units that keep the arithmetic in range)."""
    return hinged_frequencies(arrays, workers) if arrays.pivot == "tilt" else bidiagonal_frequencies(arrays)


def _structured(chain: Chain, count: int, vectors: bool, workers: int = 1) -> Modes:
    if _lanczos_pays(chain, count):
        return _lanczos(chain, count, vectors)
    if chain.pivot != "tilt":
        if vectors:
            return _bidiagonal_modes(chain, count)
        return Modes(_bidiagonal_lowest(ChainArrays.from_chain(chain), count), np.empty((chain.ndof, 0)))
    if not vectors:
        return Modes(_spectrum(ChainArrays.from_chain(chain), workers)[0, :count], np.empty((chain.ndof, 0)))
    return _hinged_modes(chain, count)


def _solve(chain: Chain, count: int, method: str, vectors: bool, workers: int = 1) -> Modes:
    """The ``count`` lowest modes, solved in reduced units (``_units.reduced``) and scaled back.

    Angles scale with ``1 / sqrt(m l^2)`` and the cart's travel with ``1 / sqrt(m)`` (M-normalization).
    """
    arrays = ChainArrays.from_chain(chain)
    unit, units = reduced(arrays)
    with np.errstate(**({"all": "ignore"} if vectors else {})):  # shapes beyond the double range are refused below
        found = _dense(unit.chain(), count, vectors) if method == "dense" else _structured(unit.chain(), count, vectors,
                                                                                           workers)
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


@set_module("pendpaper.modal")
def natural_frequencies(chain: Chain, k: int | None = None, method: str = "auto", *, unit: str = "rad/s",
                        workers: int = 1) -> Array:
    r"""Natural frequencies of a chain, ascending: angular frequencies in rad/s, or in Hz with ``unit="Hz"``.

    Parameters
    ----------
    chain : Chain
        The system.
    k : int, optional
        Return only the ``k`` lowest (``1 <= k <= chain.ndof``).
    method : {"auto", "structured", "dense"}
        ``"dense"`` solves :math:`\det(K - \omega^2 M) = 0` with the paper's matrices;
        ``"auto"`` and ``"structured"`` use the structured solvers described in
        :mod:`pendpaper.modal` (high relative accuracy; :math:`O(n^2)` for every
        frequency, :math:`O(n k)` for the ``k`` lowest of a long chain).
    unit : {"rad/s", "Hz"}
        The unit of the result: angular frequency :math:`\omega` (the default) or
        ordinary frequency :math:`f = \omega / 2\pi`.
    workers : int, default 1
        Threads, as in SciPy: a tilt chain's lowest modes (from its flexibility) and
        the rest are computed side by side with ``workers >= 2`` (``-1``: every core),
        one after the other with 1.  The frequencies are the same; no thread is
        started otherwise.  A fixed or cart chain's spectrum takes one pass with
        nothing to overlap: ``workers`` changes nothing there.

    Returns
    -------
    ndarray, shape (k,) or (ndof,)
        In ``unit``.  For the cart pivot the first entry is the rigid-body mode, exactly 0.

    Raises
    ------
    ValueError
        For a bad ``k`` or ``method``, or a chain beyond the double range even in
        reduced units: a bob lighter than about :math:`10^{-307}`
        of the heaviest (a subnormal ratio: a :math:`10^{-320}` kg bob beside a 1 kg one),
        a link shorter than about :math:`10^{-307}` of the longest, a cart mass or a hinge
        stiffness (relative to :math:`m g l`) beyond :math:`10^{\pm 307}`, squared frequencies
        overflowing in the reduced units, or a frequency in rad/s beyond the double
        range.  ``method="dense"`` may also refuse a chain whose paper matrices are
        not numerically positive definite; a ``unit`` other than ``"rad/s"`` or ``"Hz"``;
        ``workers`` not an integer >= 1 or -1.
    MemoryError
        Before anything is allocated, if the solve would need more memory than is
        available (about 320 bytes a link for a fixed or
        cart chain, 1,800 for a tilt chain), naming what it would need.

    Notes
    -----
    The ``k`` lowest of a fixed or cart chain (``k`` up to a fifth of the modes)
    come from dqds stopped early, the full spectrum from dqds run to the end (or,
    for one chain of thousands of links, from dqds stopped at a
    cut and LAPACK's ``dsterf`` on the rest): the two agree to rounding, not to the bit.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.natural_frequencies(pp.Chain.uniform(2, "cart")).round(3)
    array([0.   , 3.527, 6.813])
    >>> pp.natural_frequencies(pp.Chain.uniform(2, "cart"), unit="Hz").round(4)
    array([0.    , 0.5613, 1.0844])
    """
    count = _check(chain, k, method, False, unit)
    return from_angular(_solve(chain, count, method, vectors=False, workers=check_workers(workers)).frequencies, unit)


@set_module("pendpaper.modal")
def modes(chain: Chain, k: int | None = None, method: str = "auto", *, unit: str = "rad/s") -> Modes:
    """Natural frequencies and M-orthonormal mode shapes; see :class:`Modes`.

    Parameters are those of :func:`natural_frequencies`; ``unit`` (``"rad/s"``, the
    default, or ``"Hz"``) is the unit of ``Modes.frequencies``, the shapes do not depend on it.

    Notes
    -----
    Memory is ``O(n k)`` except for more than ``LANCZOS_MAX_MODES`` shapes of a
    tilt chain, where the banded eigensolver's reduction to tridiagonal form keeps
    an ``n x n`` matrix (``method="dense"`` needs ``O(n^2)`` always).

    Examples
    --------
    >>> import pendpaper as pp
    >>> frequencies, shapes = pp.modes(pp.Chain.uniform(2, "cart"), unit="Hz")
    >>> frequencies.round(6)
    array([0.      , 0.561314, 1.084375])
    >>> shapes.shape
    (3, 3)
    """
    found = _solve(chain, _check(chain, k, method, True, unit), method, vectors=True)
    return Modes(from_angular(found.frequencies, unit), found.shapes)
