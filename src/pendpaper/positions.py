"""The linearized chain in bob-position coordinates, where its structure shows.

The paper writes the linearized equations in the link angles ``theta``: there the
stiffness is diagonal (tridiagonal with hinge springs) and the mass matrix dense.
In the horizontal bob positions ``u_i = x_i`` (``u_0`` the cart) it is the other
way round, and both matrices become sparse:

* kinetic energy ``sum_i m_i u_i'^2 / 2``: the mass matrix is diagonal;
* link ``j`` (length ``l_j``, carrying the weight ``g T_j`` of the bobs below it)
  acts as a horizontal spring of stiffness ``d_j = g T_j / l_j`` between
  ``u_{j-1}`` and ``u_j``, since ``theta_j = (u_j - u_{j-1}) / l_j``;
* a hinge spring ``k_rj (theta_j - theta_{j-1})^2 / 2`` (tilt pivot) couples
  ``u_{j-2}, u_{j-1}, u_j``.

So ``K = B^T diag(d) B`` with ``B`` the (bidiagonal) difference matrix, and the
natural frequencies of a fixed or cart chain are the singular values of the
bidiagonal ``C = diag(d)^{1/2} B M^{-1/2}``; with hinges ``M^{-1/2} K M^{-1/2}``
is pentadiagonal.

Every function here works on :class:`ChainArrays`, whose parameter arrays carry
a leading batch axis (one row per parameter point), so a parameter sweep builds
all its factors at once.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np
import scipy.linalg.lapack as lapack
from numpy.typing import NDArray

from .chain import Chain

Array = NDArray[np.float64]


class ChainArrays(NamedTuple):
    """The parameters of ``p`` chains of one pivot and one length ``n``, one row per chain.

    Attributes
    ----------
    pivot : str
        ``"fixed"``, ``"cart"`` or ``"tilt"``.
    masses, lengths : ndarray, shape (p, n)
    cart_mass : ndarray, shape (p,), or None
    stiffness : ndarray, shape (p, n), or None
        Hinge stiffnesses (tilt pivot).
    g : ndarray, shape (p,)
    """

    pivot: str
    masses: Array
    lengths: Array
    cart_mass: Array | None
    stiffness: Array | None
    g: Array

    @classmethod
    def from_chain(cls, chain: Chain, points: int = 1) -> ChainArrays:
        """``points`` copies of ``chain`` (rows are writable, to be varied)."""
        def rows(a: Array) -> Array:
            return np.tile(a, (points, 1))

        cart = None if chain.cart_mass is None else np.full(points, chain.cart_mass)
        stiffness = None if chain.stiffness is None else rows(chain.stiffness)
        return cls(chain.pivot, rows(chain.masses), rows(chain.lengths), cart, stiffness, np.full(points, chain.g))

    def chain(self, row: int = 0) -> Chain:
        """Chain ``row`` as a :class:`Chain`."""
        cart = None if self.cart_mass is None else float(self.cart_mass[row])
        stiffness = None if self.stiffness is None else self.stiffness[row]
        return Chain(self.pivot, self.masses[row], self.lengths[row], cart, stiffness, float(self.g[row]))

    @property
    def hanging_mass(self) -> Array:
        """``T_j = m_j + ... + m_n``, shape (p, n)."""
        return np.cumsum(self.masses[:, ::-1], axis=1)[:, ::-1]


# ---------------------------------------------------------------------------------------------- reduced units
_TINY, _HUGE = float(np.finfo(np.float64).tiny), float(np.finfo(np.float64).max)


class Units(NamedTuple):
    """Powers of two from :func:`reduced` chains back to the given ones, one per chain (row).

    Given = reduced times ``2**e``: masses (and the cart) with ``e = mass`` (even),
    lengths with ``length``, ``g`` with ``length + 2 time``, hinge stiffnesses with
    ``mass + 2 length + 2 time`` (like ``m g l``) and so frequencies with ``time``
    (like ``sqrt(g / l)``).
    """

    mass: NDArray[np.int64]
    length: NDArray[np.int64]
    time: NDArray[np.int64]


def _exponent(x: Array) -> NDArray[np.int64]:
    """``e`` with ``x = f 2**e``, ``0.5 <= f < 1``."""
    return np.frexp(x)[1].astype(np.int64)


def _where(p: int, row: int) -> str:
    return f" (chain {row} of {p})" if p > 1 else ""


def _check_ratios(name: str, reduced: Array, given: Array, reference: Callable[[int], str]) -> None:
    """Refuse ``given`` (p, k) where its ratio ``reduced`` to the reference is not a normal double (0 is exact)."""
    bad = ~(((reduced >= _TINY) | (given == 0)) & (reduced <= _HUGE))
    if bad.any():
        row, i = (int(x) for x in np.argwhere(bad)[0])
        at = f" at index {i}" if given.shape[1] > 1 else ""
        raise ValueError(f"{name} must be within a factor of about 1e307 of {reference(row)} (the ratio is not a "
                         f"normal double), got {float(given[row, i])!r}{at}{_where(given.shape[0], row)}")


def reduced(arrays: ChainArrays) -> tuple[ChainArrays, Units]:
    """The chains rescaled by powers of two (exactly) so that the heaviest bob, the longest link and ``g`` are O(1).

    The natural frequencies depend only on the mass ratios, the length ratios,
    the hinge stiffnesses relative to ``m g l`` and on ``sqrt(g / l)``: so masses
    of ``1e308`` kg (whose sum overflows), a ``g`` of ``1e308`` or links of
    ``1e-300`` m are solved in these units and the frequencies scaled back by
    ``2**time`` (:func:`restored_frequencies`).  Power-of-two scaling rounds
    nothing, so a chain that needs no rescaling gives the same result either way.

    Raises
    ------
    ValueError
        Naming the parameter, if a ratio that the frequencies depend on is not a
        normal double (a mass below about ``1e-307`` times the heaviest bob's, a
        length below about ``1e-307`` times the longest, a cart mass or a non-zero
        hinge stiffness beyond ``1e+-307`` times its reference): it would hold
        fewer digits than a double, or none.  Or if, even so, a squared frequency
        in these units overflows (a very light bob under a very heavy load, a link
        far shorter than the longest, a very stiff hinge): the chain's frequencies
        then span more than the double range.
    """
    mass = 2 * ((_exponent(arrays.masses.max(axis=1)) - 1) // 2)  # heaviest bob in [1, 4)
    length = _exponent(arrays.lengths.max(axis=1)) - 1  # longest link in [1, 2)
    time = (_exponent(arrays.g) - 3 - length) // 2  # g in [4, 16), like 9.81
    units = Units(mass, length, time)
    p = arrays.masses.shape[0]

    def bob(row: int) -> str:
        return f"the heaviest bob ({float(arrays.masses[row].max())!r} kg)"

    with np.errstate(over="ignore", under="ignore"):
        masses = np.ldexp(arrays.masses, -mass[:, None])
        lengths = np.ldexp(arrays.lengths, -length[:, None])
        g = np.ldexp(arrays.g, -(length + 2 * time))
        cart = None if arrays.cart_mass is None else np.ldexp(arrays.cart_mass, -mass)
        hinge = -(mass + 2 * length + 2 * time)[:, None]
        hinges = None if arrays.stiffness is None else np.ldexp(arrays.stiffness, hinge)
    _check_ratios("masses", masses, arrays.masses, bob)
    _check_ratios("lengths", lengths, arrays.lengths,
                  lambda row: f"the longest link ({float(arrays.lengths[row].max())!r} m)")
    if cart is not None:
        _check_ratios("cart_mass", cart[:, None], arrays.cart_mass[:, None], bob)  # type: ignore[index]
    if hinges is not None:
        _check_ratios("stiffness", hinges, arrays.stiffness, lambda row: (  # type: ignore[arg-type]
            f"m g l (heaviest bob {float(arrays.masses[row].max())!r} kg, g = {float(arrays.g[row])!r} m/s^2, "
            f"longest link {float(arrays.lengths[row].max())!r} m)"))
    unit = ChainArrays(arrays.pivot, masses, lengths, cart, hinges, g)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        operator = hinged_band(unit) if hinges is not None else np.concatenate(link_gram(unit), axis=1)
    finite = np.isfinite(operator).all(axis=tuple(range(1, operator.ndim)))
    if not finite.all():
        row = int(np.flatnonzero(~finite)[0])
        raise ValueError(f"{_parameters(arrays)} span too wide a range: the chain's squared natural frequencies "
                         f"in units of g / max(lengths) overflow (a very light bob under a heavy load, a very short "
                         f"link or a very stiff hinge){_where(p, row)}")
    return unit, units


def _parameters(arrays: ChainArrays) -> str:
    names = ["masses", "lengths"] + ["cart_mass"] * (arrays.cart_mass is not None)
    names += ["stiffness"] * (arrays.stiffness is not None)
    return f"{', '.join(names[:-1])} and {names[-1]}"


def reduced_chain(chain: Chain) -> tuple[Chain, Units]:
    """:func:`reduced` for one chain."""
    unit, units = reduced(ChainArrays.from_chain(chain))
    return unit.chain(), units


def restored_frequencies(arrays: ChainArrays, units: Units, omega: Array) -> Array:
    """Frequencies (p, k) of the :func:`reduced` chains in rad/s for the given ``arrays``: ``omega 2**time``.

    For the cart, column 0 is the rigid-body mode (0).

    Raises
    ------
    ValueError
        If a non-zero frequency is not a normal double in rad/s (``g`` too large
        or too small for the lengths), or was not resolved in the reduced units.
    """
    rigid = int(arrays.cart_mass is not None)
    with np.errstate(over="ignore", under="ignore"):
        out = np.ldexp(omega, units.time[:, None])
    bad = ~((out[:, rigid:] >= _TINY) & (out[:, rigid:] <= _HUGE))
    if bad.any():
        row, k = (int(x) for x in np.argwhere(bad)[0])
        w, where = float(omega[row, rigid + k]), _where(omega.shape[0], row)
        if not (np.isfinite(w) and w > 0):
            raise ValueError(f"{_parameters(arrays)} span too wide a range: frequency {rigid + k} of the chain "
                             f"came out as {w!r} in reduced units{where}")
        decimal = np.log10(w) + float(units.time[row]) * np.log10(2.0)
        raise ValueError(f"g must give natural frequencies within the double range for these lengths: g = "
                         f"{float(arrays.g[row])!r} m/s^2 with links up to {float(arrays.lengths[row].max())!r} m "
                         f"gives one of about 1e{decimal:.0f} rad/s{where}")
    return out


def link_springs(arrays: ChainArrays) -> Array:
    """``d_j = g T_j / l_j``: the horizontal stiffness of link ``j``, shape (p, n)."""
    return arrays.g[:, None] * arrays.hanging_mass / arrays.lengths


def _link_edges(arrays: ChainArrays) -> Array:
    """``-sqrt(d_j / m_{j-1}), sqrt(d_j / m_j)`` interleaved, link by link, shape (p, 2n); ``m_0`` the cart.

    For a fixed pivot (an immovable ``u_0``) the first entry is 0.
    """
    d, m = link_springs(arrays), arrays.masses
    cart = np.full((m.shape[0], 1), np.inf) if arrays.cart_mass is None else arrays.cart_mass[:, None]
    edges = np.empty((m.shape[0], 2 * m.shape[1]))
    edges[:, 0::2] = -np.sqrt(d / np.concatenate((cart, m[:, :-1]), axis=1))
    edges[:, 1::2] = np.sqrt(d / m)
    return edges


def golub_kahan_path(arrays: ChainArrays) -> Array:
    """Off-diagonal of the Golub-Kahan form of ``C = diag(d)^{1/2} B M^{-1/2}``.

    The symmetric tridiagonal ``[[0, C], [C^T, 0]]``, with its rows and columns
    interleaved along the chain, has zero diagonal and eigenvalues ``+-omega``.
    Its vertex order is ``bob 0 (cart), link 1, bob 1, link 2, ..., link n, bob n``
    for the cart (length ``2n`` off-diagonal) and ``link 1, bob 1, ..., link n, bob n``
    otherwise (length ``2n - 1``): link ``j`` couples to bob ``j-1`` with
    ``-sqrt(d_j / m_{j-1})`` and to bob ``j`` with ``sqrt(d_j / m_j)``.

    Returns
    -------
    ndarray, shape (p, 2n) for the cart, (p, 2n - 1) otherwise
    """
    edges = _link_edges(arrays)
    return edges if arrays.cart_mass is not None else edges[:, 1:]


def link_gram(arrays: ChainArrays) -> tuple[Array, Array]:
    """The tridiagonal ``C C^T`` over the links: its eigenvectors are the left singular vectors of ``C``.

    Returns
    -------
    diagonal : ndarray, shape (p, n)
    offdiagonal : ndarray, shape (p, n - 1)
    """
    edges = _link_edges(arrays)
    above, below = edges[:, 0::2], edges[:, 1::2]
    return above**2 + below**2, below[:, :-1] * above[:, 1:]


def bidiagonal(arrays: ChainArrays) -> tuple[Array, Array]:
    """A square upper bidiagonal whose singular values are the natural frequencies.

    Read along the Golub-Kahan path, the weights alternate between the diagonal
    and the super-diagonal.  The cart's path has an even number of weights: a zero
    is appended as the last diagonal entry, which carries the rigid-body mode
    (singular value exactly 0).

    Returns
    -------
    diagonal : ndarray, shape (p, N)
        ``N = n + 1`` for the cart, ``n`` otherwise.
    superdiagonal : ndarray, shape (p, N - 1)
    """
    weights = np.abs(golub_kahan_path(arrays))
    if weights.shape[1] % 2 == 0:
        weights = np.concatenate((weights, np.zeros((weights.shape[0], 1))), axis=1)
    return weights[:, 0::2], weights[:, 1::2]


def _add_gram(band: Array, weights: Array, coefficients: list[Array]) -> None:
    """Add ``sum_j w_j r_j r_j^T`` to ``band`` (lower band storage, (p, bands, n)).

    Row ``r_j`` has ``coefficients[s][:, j]`` at column ``j - s``; columns before the
    first belong to the fixed pivot and are dropped.
    """
    n = weights.shape[1]
    for s, cs in enumerate(coefficients):
        for t in range(s, len(coefficients)):
            band[:, t - s, : n - t] += (weights * cs * coefficients[t])[:, t:]


def hinged_band(arrays: ChainArrays) -> Array:
    """``M^{-1/2} K M^{-1/2}`` of the tilt chain in bob positions: pentadiagonal, lower band storage.

    Gravity contributes ``d_j (u_j - u_{j-1})^2`` and hinge ``j`` contributes
    ``k_rj (theta_j - theta_{j-1})^2`` with ``theta_j = (u_j - u_{j-1}) / l_j`` and
    ``theta_0 = 0`` (the platform at zero tilt).

    Returns
    -------
    ndarray, shape (p, 3, n)
        ``band[:, q, i]`` is the entry ``(i + q, i)``.
    """
    if arrays.stiffness is None:
        raise ValueError(f"hinged_band needs the tilt pivot, got pivot={arrays.pivot!r}")
    inv_l = 1.0 / arrays.lengths
    inv_l_above = np.concatenate((np.zeros((inv_l.shape[0], 1)), inv_l[:, :-1]), axis=1)
    ones = np.ones_like(inv_l)
    band = np.zeros((inv_l.shape[0], 3, inv_l.shape[1]))
    _add_gram(band, link_springs(arrays), [ones, -ones])
    _add_gram(band, arrays.stiffness, [inv_l, -(inv_l + inv_l_above), inv_l_above])
    root_m = np.sqrt(arrays.masses)
    for q in range(3):
        band[:, q, : band.shape[2] - q] /= root_m[:, q:] * root_m[:, : root_m.shape[1] - q]
    return band


def angle_stiffness(arrays: ChainArrays) -> tuple[Array, Array]:
    """The paper's stiffness over the link angles as a tridiagonal (eqs. 44, 77).

    Returns
    -------
    diagonal : ndarray, shape (p, n)
        ``g l_j T_j + k_rj + k_r(j+1)``.
    offdiagonal : ndarray, shape (p, n - 1)
        ``-k_r(j+1)`` (zero without hinges).
    """
    diagonal = arrays.g[:, None] * arrays.lengths * arrays.hanging_mass
    if arrays.stiffness is None:
        return diagonal, np.zeros((diagonal.shape[0], diagonal.shape[1] - 1))
    k = arrays.stiffness
    diagonal = diagonal + k
    diagonal[:, :-1] += k[:, 1:]
    return diagonal, -k[:, 1:]


def relative_positions(lengths: Array, theta: Array) -> Array:
    """Bob positions relative to the pivot, ``u_i - u_0 = sum_{j<=i} l_j theta_j``; ``theta`` shape (n, k)."""
    return np.cumsum(lengths[:, None] * theta, axis=0)


class Flexibility(NamedTuple):
    """The inverse of a chain's eigenproblem, for Lanczos (see :func:`flexibility`)."""

    apply: Callable[[Array], Array]
    """``H z`` for ``z`` of shape (n, k)."""
    angles: Callable[[Array], Array]
    """``K^{-1} F^T P z``: the link angles of the mode ``z`` (times its eigenvalue ``1 / omega^2``)."""


def flexibility(chain: Chain) -> Flexibility:
    """The symmetric operator ``H = P F K^{-1} F^T P``, whose eigenvalues are ``1 / omega^2``.

    In the link angles the paper's pencil is ``K theta = omega^2 M theta`` with
    ``K`` tridiagonal (:func:`angle_stiffness`) and ``M = F^T F``,
    ``F = diag(m)^{1/2} S diag(l)``, ``S`` the running sum from the top (angles to
    bob positions).  For the cart the momentum is eliminated (the Schur complement
    of the paper's ``M``): ``M = F^T P^2 F`` with the rank-one correction
    ``P = I - c q q^T``, ``q = sqrt(m) / sqrt(m_0 + sum m)``, ``P^2 = I - q q^T``,
    which leaves the rigid-body mode out.  ``H`` costs ``O(n)``: two running sums
    and a tridiagonal solve (LAPACK ``dpttrf``/``dpttrs``; a division without hinges).
    """
    arrays = ChainArrays.from_chain(chain)
    diagonal, offdiagonal = (a[0] for a in angle_stiffness(arrays))
    if offdiagonal.any():
        pivots, multipliers, info = lapack.dpttrf(diagonal, offdiagonal)
        if info != 0:
            raise ArithmeticError(f"LAPACK dpttrf failed (info={info}) on the stiffness of {chain!r}")

        def solve(x: Array) -> Array:
            return lapack.dpttrs(pivots, multipliers, x)[0]
    else:
        def solve(x: Array) -> Array:
            return x / diagonal[:, None]

    root_m, lengths = np.sqrt(chain.masses)[:, None], chain.lengths[:, None]
    if chain.cart_mass is None:
        def project(z: Array) -> Array:
            return z
    else:
        moving = chain.cart_mass + chain.total_mass
        q = root_m / np.sqrt(moving)
        c = (1.0 - np.sqrt(chain.cart_mass / moving)) / (chain.total_mass / moving)  # P^2 = I - q q^T

        def project(z: Array) -> Array:
            return z - c * q * (q.T @ z)

    def angles(z: Array) -> Array:
        return solve(lengths * np.cumsum((root_m * project(z))[::-1], axis=0)[::-1])

    def apply(z: Array) -> Array:
        return project(root_m * relative_positions(chain.lengths, angles(z)))

    return Flexibility(apply, angles)
