"""Mode tracking by shape and veering points: the implementation of :mod:`pendpaper.veering`."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import eigh
from scipy.optimize import linear_sum_assignment, minimize_scalar

from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import complex_array, finite, finite_array, instance, integer, integers, positive_array, real_array
from ..modal import modes
from ..model import Chain, dof_masses, horizontal_displacements, mass_spring_line
from ..sweep import chain_at

Solution = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64] | None]
"""What a sweep's solver returns at one parameter value: frequencies ``(m,)``, shapes ``(ndof, m)``, mass."""


def _columns(name: str, phi: ArrayLike) -> NDArray[np.complex128]:
    arr = complex_array(name, phi, what="shapes: a vector (ndof,) or matrix (ndof, k)")
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be a finite vector (ndof,) or matrix (ndof, k), got shape {np.shape(phi)}")
    return _unit_scaled(arr, axis=0)


def _unit_scaled(arr: NDArray, axis: int | None = None) -> NDArray:
    """``arr`` times a power of two per column (``axis=0``) or in all (exact): its largest entries of order 1, so that
    products of shapes of 1e-300 or 1e300 neither underflow nor overflow (the MAC does not change)."""
    largest = np.abs(arr).max(axis=axis, keepdims=True)
    return arr * np.ldexp(1.0, -np.frexp(np.where(largest > 0, largest, 1.0))[1])


@set_module("pendpaper.veering")
def mac(phi_a: ArrayLike, phi_b: ArrayLike, mass: ArrayLike | None = None) -> NDArray[np.float64]:
    r"""Modal assurance criterion between the columns of ``phi_a`` and ``phi_b``.

    :math:`\mathrm{MAC}_{ij} = \frac{|a_i^H M b_j|^2}{(a_i^H M a_i)(b_j^H M b_j)}`: 1 for shapes that are
    multiples of each other, 0 for M-orthogonal ones.

    Parameters
    ----------
    phi_a, phi_b : array_like, shape (ndof,) or (ndof, k)
        Shapes, one per column.
    mass : array_like, shape (ndof,) or (ndof, ndof), optional
        Weight: a diagonal (the masses, in horizontal positions) or a full mass
        matrix.  Default: the plain Euclidean product.

    Returns
    -------
    ndarray, shape (k_a, k_b)
        Values in [0, 1].

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.veering.mac([1.0, 0.0], [[1.0, 1.0], [0.0, 1.0]]).round(3)
    array([[1. , 0.5]])
    """
    a, b = _columns("phi_a", phi_a), _columns("phi_b", phi_b)
    if a.shape[0] != b.shape[0]:
        raise ValueError(f"phi_b must have as many rows as phi_a ({a.shape[0]}), got {b.shape[0]}")
    w = None if mass is None else real_array("mass", mass)
    if w is not None and w.shape not in ((a.shape[0],), (a.shape[0], a.shape[0])):
        raise ValueError(f"mass must have shape ({a.shape[0]},) or ({a.shape[0]}, {a.shape[0]}), got {w.shape}")
    if w is not None and w.ndim == 1:
        w = positive_array("mass", mass)
    if w is not None:
        w = _unit_scaled(w)

    def weigh(x: NDArray[np.complex128]) -> NDArray[np.complex128]:
        if w is None:
            return x
        return w[:, None] * x if w.ndim == 1 else w @ x

    ma, mb = weigh(a), weigh(b)
    norm_a = np.real(np.sum(a.conj() * ma, axis=0))
    norm_b = np.real(np.sum(b.conj() * mb, axis=0))
    for name, norm in (("phi_a", norm_a), ("phi_b", norm_b)):
        if np.any(norm <= 0):
            raise ValueError(f"{name} has a column of zero (weighted) norm: column {int(np.argmin(norm))}")
    return np.abs(a.conj().T @ mb) ** 2 / np.outer(norm_a, norm_b)


@dataclass(frozen=True, eq=False)
class ModeSweep:
    """Sorted frequencies and shapes at each value of a swept parameter.

    Build one with :meth:`of` (a chain and one of its parameters) or :meth:`compute`
    (any solver, e.g. a constructed model).

    Attributes
    ----------
    values : ndarray, shape (p,)
        The parameter, strictly monotonic.
    frequencies : ndarray, shape (p, m)
        Ascending along each row (rad/s).
    shapes : ndarray, shape (p, ndof, m)
        Column ``j`` of ``shapes[i]`` belongs to ``frequencies[i, j]``.
    mass : ndarray, shape (p, ndof) or (p, ndof, ndof), or None
        The MAC weight at each step (see :func:`mac`); between two steps the mean is used.
    first_mode : int
        Mode number of column 0 (1 = the lowest non-zero mode).
    solve : callable, optional
        ``solve(value) -> (frequencies, shapes, mass)``; lets :func:`veering_points`
        locate a closest approach between grid points.

    Examples
    --------
    >>> import pendpaper as pp
    >>> s = pp.veering.ModeSweep.of(pp.Chain.uniform(3, "cart"), "mass", [1.0, 2.0, 3.0], link=1)
    >>> s.frequencies.shape, s.shapes.shape
    ((3, 3), (3, 4, 3))
    >>> s.frequencies[0].round(6)
    array([3.02992 , 5.694387, 8.724307])
    """

    values: NDArray[np.float64]
    frequencies: NDArray[np.float64]
    shapes: NDArray[np.float64]
    mass: NDArray[np.float64] | None = None
    first_mode: int = 1
    solve: Callable[[float], Solution] | None = None

    def __post_init__(self) -> None:
        values = np.asarray(self.values, dtype=float)
        if values.ndim != 1 or values.size < 2:
            raise ValueError(f"values must be one-dimensional with at least 2 entries, got shape {values.shape}")
        steps = np.diff(values)
        if not (np.all(steps > 0) or np.all(steps < 0)):
            raise ValueError(f"values must be strictly monotonic, got {values!r}")
        freqs = np.asarray(self.frequencies, dtype=float)
        shapes = np.asarray(self.shapes, dtype=float)
        if freqs.ndim != 2 or freqs.shape[0] != values.size:
            raise ValueError(f"frequencies must have shape ({values.size}, m), got {freqs.shape}")
        if shapes.ndim != 3 or shapes.shape[0] != values.size or shapes.shape[2] != freqs.shape[1]:
            raise ValueError(f"shapes must have shape ({values.size}, ndof, {freqs.shape[1]}), got {shapes.shape}")
        if np.any(np.diff(freqs, axis=1) < 0):
            raise ValueError("frequencies must be ascending along each row")
        mass = None if self.mass is None else np.asarray(self.mass, dtype=float)
        p, ndof = values.size, shapes.shape[1]
        if mass is not None and mass.shape not in ((p, ndof), (p, ndof, ndof)):
            raise ValueError(f"mass must have shape ({p}, {ndof}) or ({p}, {ndof}, {ndof}), got {mass.shape}")
        first_mode = integer("first_mode", self.first_mode)
        for name, value in (("values", values), ("frequencies", freqs), ("shapes", shapes), ("mass", mass),
                            ("first_mode", first_mode)):
            object.__setattr__(self, name, value)

    @classmethod
    def compute(cls, solve: Callable[[float], Solution], values: ArrayLike, first_mode: int = 1) -> ModeSweep:
        """Evaluate ``solve(value) -> (frequencies, shapes, mass or None)`` at every value."""
        vals = finite_array("values", values, what="one per sweep point")
        results = [solve(float(v)) for v in vals]
        mass = None if results[0][2] is None else np.array([r[2] for r in results])
        return cls(vals, np.array([r[0] for r in results]), np.array([r[1] for r in results]), mass,
                   first_mode=first_mode, solve=solve)

    @classmethod
    def of(cls, chain: Chain, parameter: str, values: ArrayLike, *, link: int | None = None) -> ModeSweep:
        """The non-zero modes of ``chain`` as ``parameter`` (of link ``link``) takes ``values``.

        Shapes are horizontal displacements of the degrees of freedom (cart, then
        bobs; :func:`pendpaper.model.horizontal_displacements`), weighted by their masses.  The
        cart's rigid-body mode is left out, so column 0 is mode 1.
        """
        return cls.compute(lambda v: chain_modes(chain_at(chain, parameter, v, link)), values)

    def gap(self, lower: int) -> NDArray[np.float64]:
        r""":math:`\omega_{lower+1} - \omega_{lower}` at every value (``lower`` a mode number)."""
        last = self.first_mode + self.frequencies.shape[1] - 2
        j = integer("lower", lower, low=self.first_mode, high=last, what="a mode number") - self.first_mode
        return self.frequencies[:, j + 1] - self.frequencies[:, j]

    def weight(self, i: int, j: int) -> NDArray[np.float64] | None:
        """The MAC weight between steps ``i`` and ``j``: the mean of their mass."""
        return None if self.mass is None else (self.mass[i] + self.mass[j]) / 2


def chain_modes(chain: Chain) -> Solution:
    """The non-zero modes of a chain as a sweep step: frequencies, shapes in horizontal positions, masses."""
    md = modes(chain)
    rigid = int(chain.pivot == "cart")
    shapes = horizontal_displacements(chain, md.shapes[:, rigid:])
    return md.frequencies[rigid:], shapes, dof_masses(chain)


class TrackedModes(NamedTuple):
    """Modes followed through a sweep by shape (see :func:`track_modes`).

    Attributes
    ----------
    values : ndarray, shape (p,)
        The parameter.
    frequencies : ndarray, shape (p, m)
        Column ``j`` is branch ``j``: the mode that is sorted mode ``first_mode + j``
        at ``values[0]``, followed by its shape.
    order : ndarray of int, shape (p, m)
        ``order[i, j]``: the sorted column branch ``j`` occupies at step ``i``.
    mac : ndarray, shape (p - 1, m)
        MAC of branch ``j``'s shape between steps ``i`` and ``i + 1``.
    first_mode : int
        Mode number of sorted column 0.

    Examples
    --------
    >>> import pendpaper as pp
    >>> s = pp.veering.ModeSweep.of(pp.Chain.uniform(3, "cart"), "mass", [1.0, 2.0, 3.0], link=1)
    >>> tracked = pp.veering.track_modes(s)
    >>> tracked.order.tolist(), f"{tracked.mac.min():.3f}"
    ([[0, 1, 2], [0, 1, 2], [0, 1, 2]], '0.849')
    """

    values: NDArray[np.float64]
    frequencies: NDArray[np.float64]
    order: NDArray[np.intp]
    mac: NDArray[np.float64]
    first_mode: int


@set_module("pendpaper.veering")
def track_modes(sweep: ModeSweep) -> TrackedModes:
    """Follow every mode of a sweep by MAC continuity between consecutive steps.

    At each step the modes are matched one-to-one to the previous step's so that
    the sum of MAC values is largest (an assignment problem).  Through a genuine
    crossing a branch keeps its shape and so leaves the sorted order; through a
    veering that the steps resolve, the shapes turn continuously and a branch stays
    on its sorted curve.  A step longer than a veering's width sees the exchange as
    a crossing: the branch then follows the shape across it.

    Examples
    --------
    >>> import pendpaper as pp
    >>> s = pp.veering.ModeSweep.of(pp.Chain.uniform(3, "cart"), "mass", [1.0, 2.0, 3.0], link=1)
    >>> pp.veering.track_modes(s).order.tolist()
    [[0, 1, 2], [0, 1, 2], [0, 1, 2]]
    """
    p, m = instance("sweep", sweep, ModeSweep, "a ModeSweep").frequencies.shape
    order = np.empty((p, m), dtype=np.intp)
    order[0] = np.arange(m)
    step_mac = np.empty((p - 1, m))
    for i in range(1, p):
        previous = sweep.shapes[i - 1][:, order[i - 1]]
        c = mac(previous, sweep.shapes[i], sweep.weight(i - 1, i))
        rows, cols = linear_sum_assignment(c, maximize=True)
        order[i, rows] = cols
        step_mac[i - 1] = c[rows, cols]
    return TrackedModes(sweep.values, np.take_along_axis(sweep.frequencies, order, axis=1), order, step_mac,
                        sweep.first_mode)


class Veering(NamedTuple):
    r"""A closest approach of sorted modes ``lower`` and ``lower + 1`` (see :func:`veering_points`).

    Attributes
    ----------
    lower : int
        Mode number of the lower branch.
    at : float
        Parameter value of the smallest gap.
    gap : float
        The smallest :math:`\omega_{lower+1} - \omega_{lower}` (rad/s).
    before, after : float
        The parameter values whose shapes are compared.
    mac_keep : tuple of float
        MAC of mode ``lower`` before with ``lower`` after, and of ``lower + 1`` with ``lower + 1``.
    mac_exchange : tuple of float
        MAC of mode ``lower`` before with ``lower + 1`` after, and of ``lower + 1`` before with ``lower`` after.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> sweep = pp.veering.ModeSweep.of(pp.Chain.uniform(8, "cart"), "length", np.linspace(0.1, 1.0, 91), link=7)
    >>> v = pp.veering.veering_points(sweep)[0]
    >>> v.lower, f"{v.at:.4f}", f"{v.gap:.4f}", v.exchanged
    (4, '0.7518', '1.7023', False)
    """

    lower: int
    at: float
    gap: float
    before: float
    after: float
    mac_keep: tuple[float, float]
    mac_exchange: tuple[float, float]

    @property
    def exchanged(self) -> bool:
        """Whether the two modes swap shapes: each is more like the other's former shape than its own."""
        return min(self.mac_exchange) > max(self.mac_keep)


def _walk(gaps: NDArray[np.float64], j: int, i: int, direction: int, limit: float) -> int:
    """From the minimum of pair ``j`` at step ``i`` outwards while its gap grows, stays below ``limit``
    and stays the smallest gap of the two modes (no other mode comes closer to either)."""
    gap = gaps[:, j]
    neighbours = gaps[:, [k for k in (j - 1, j + 1) if 0 <= k < gaps.shape[1]]]
    k = i
    while (0 <= k + direction < gap.size and gap[k + direction] > gap[k] and gap[k] < limit
           and np.all(gap[k + direction] <= neighbours[k + direction])):
        k += direction
    return k


def _refine(sweep: ModeSweep, column: int, i: int) -> tuple[float, float]:
    """The smallest gap between the grid neighbours of step ``i``, if the sweep can be solved anywhere."""
    at, gap = float(sweep.values[i]), float(sweep.frequencies[i, column + 1] - sweep.frequencies[i, column])
    if sweep.solve is None:
        return at, gap
    solve = sweep.solve

    def gap_at(v: float) -> float:
        w = solve(v)[0]
        return float(w[column + 1] - w[column])

    lo, hi = sorted((float(sweep.values[i - 1]), float(sweep.values[i + 1])))
    res = minimize_scalar(gap_at, bounds=(lo, hi), method="bounded", options={"xatol": 1e-12 * max(1.0, hi - lo)})
    return (float(res.x), float(res.fun)) if res.fun < gap else (at, gap)


@set_module("pendpaper.veering")
def veering_points(sweep: ModeSweep, pairs: Sequence[int] | None = None, *, spread: float = 4.0) -> list[Veering]:
    """Every interior local minimum of the gap between neighbouring sorted modes, with its MAC evidence.

    Parameters
    ----------
    sweep : ModeSweep
        The sweep.
    pairs : sequence of int, optional
        The pairs to examine, by the mode number of their lower mode; default every
        neighbouring pair.
    spread : float
        The shapes compared are those where, walking away from the minimum, the gap
        has grown to ``spread`` times its smallest value -- or stops growing, or the
        sweep ends.  Must be > 1.

    Returns
    -------
    list of Veering
        Ordered by pair, then by parameter.  :attr:`Veering.exchanged` tells a
        veering (the modes swap shapes) from a mere shallow approach.  With a
        ``solve`` the location is refined between grid points.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> sweep = pp.veering.ModeSweep.of(pp.Chain.uniform(8, "cart"), "length", np.linspace(0.1, 1.0, 91), link=7)
    >>> [(v.lower, round(v.at, 3)) for v in pp.veering.veering_points(sweep)]
    [(4, 0.752), (5, 0.438), (6, 0.274), (7, 0.18)]
    """
    instance("sweep", sweep, ModeSweep, "a ModeSweep")
    if not finite("spread", spread) > 1:
        raise ValueError(f"spread must be a number > 1, got {spread!r}")
    first, last = sweep.first_mode, sweep.first_mode + sweep.frequencies.shape[1] - 2
    lowers = range(first, last + 1) if pairs is None else integers("pairs", pairs, low=first, high=last,
                                                                   what="a mode number")
    gaps = np.diff(sweep.frequencies, axis=1)
    found = []
    for lower in lowers:
        gap = sweep.gap(lower)
        j = lower - sweep.first_mode
        for i in np.flatnonzero((gap[1:-1] < gap[:-2]) & (gap[1:-1] <= gap[2:])) + 1:
            at, smallest = _refine(sweep, j, int(i))
            ib, ia = (_walk(gaps, j, int(i), d, spread * smallest) for d in (-1, 1))
            c = mac(sweep.shapes[ib][:, j : j + 2], sweep.shapes[ia][:, j : j + 2], sweep.weight(ib, ia))
            found.append(Veering(int(lower), at, smallest, float(sweep.values[ib]), float(sweep.values[ia]),
                                 (float(c[0, 0]), float(c[1, 1])), (float(c[0, 1]), float(c[1, 0]))))
    return found


@set_module("pendpaper.veering")
def link_mode(chain: Chain, link: int) -> tuple[float, NDArray[np.float64]]:
    """The mode local to link ``link``: its two end masses vibrating, the rest of the chain clamped.

    When link ``link`` is much stiffer than its neighbours (short, or carrying a
    heavy load), one mode of the chain is essentially this one.  Its frequency
    follows the parameter steeply while the others hardly move -- the unperturbed
    ("diabatic") branch that the sorted branches veer around.

    Parameters
    ----------
    chain : Chain
        The system.
    link : int
        Link number, 1-based (top = 1).  Its upper end is the cart for link 1 of a
        cart chain and the (immovable) pivot for link 1 of a fixed or tilting one.

    Returns
    -------
    frequency : float
        The higher natural frequency of the clamped two-mass system (rad/s).
    shape : ndarray, shape (ndof,)
        Its shape in horizontal positions (cart first), zero off the link's masses.

    Examples
    --------
    >>> import pendpaper as pp
    >>> w, shape = pp.veering.link_mode(pp.Chain.uniform(3, "fixed"), 2)
    >>> f"{w:.6f}", f"{shape[1] / shape[0]:.6f}", bool(shape[2] == 0)
    ('7.821498', '-0.618034', True)
    """
    chain = check_chain("chain", chain)
    link = integer("link", link, low=1, high=chain.n, what="a link number")
    pm = mass_spring_line(chain)
    first = chain.ndof - chain.n  # 1 for the cart: position u_0 is a degree of freedom
    ends = [k for k in (link - 1, link) if k >= 1 - first]
    w2, vectors = eigh(pm.stiffness[np.ix_(ends, ends)], np.diag(pm.masses[ends]))
    shape = np.zeros(chain.ndof)
    shape[[k - 1 + first for k in ends]] = vectors[:, -1]
    return float(np.sqrt(w2[-1])), shape
