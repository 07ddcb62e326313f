r"""High-precision reference frequencies (mpmath), to check the double-precision solvers against.

The chain is rebuilt in ``mpmath`` arithmetic from its parameters, as energies in
the bob positions ``u`` (the cart's ``u_0`` included): kinetic
``sum m_i u_i'^2 / 2``; gravity ``sum g T_j l_j theta_j^2 / 2`` and hinges
``sum k_rj (theta_j - theta_{j-1})^2 / 2`` (paper eqs. 44, 77), with
:math:`\theta_j = (u_j - u_{j-1}) / l_j`.  The number of eigenvalues of the banded pencil
``(K, M)`` below :math:`\lambda` is the number of negative pivots of ``K - lambda M``
(Sylvester's law of inertia), and bisection on that count pins each
``lambda = omega^2`` down to the working precision.  Nothing here shares code
with the double-precision solvers; a double-precision estimate only seeds the
bracket, which the counts verify (and widen when it is wrong).

``mpmath`` is imported on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .._namespace import require, set_module
from .._validation import chain as check_chain
from .._validation import integer, integers, one_of, positive
from ..modal import natural_frequencies
from ..model import Chain

if TYPE_CHECKING:
    from collections.abc import Sequence


def _pencil(chain: Chain, mp: Any) -> tuple[list[dict[int, Any]], list[Any]]:
    """``K`` (lower band, ``K[i][j]`` for ``j <= i``) and the diagonal ``M`` over the free positions."""
    masses = [mp.mpf(float(m)) for m in chain.masses]
    lengths = [mp.mpf(float(x)) for x in chain.lengths]
    g = mp.mpf(chain.g)
    free = chain.pivot == "cart"  # u_0 a degree of freedom; else u_0 = 0 and dropped
    mass = ([mp.mpf(chain.cart_mass)] if free else []) + masses
    offset = 0 if free else -1  # index of u_i in the free coordinates is i + offset
    stiffness: list[dict[int, Any]] = [{} for _ in mass]

    def angle(j: int) -> dict[int, Any]:  # theta_j (1-based) as a combination of free positions
        combo = {j + offset: 1 / lengths[j - 1]}
        if j - 1 + offset >= 0:
            combo[j - 1 + offset] = -1 / lengths[j - 1]
        return combo

    def add_square(weight: Any, combo: dict[int, Any]) -> None:
        for a, ca in combo.items():
            for b, cb in combo.items():
                if b <= a:
                    stiffness[a][b] = stiffness[a].get(b, 0) + weight * ca * cb

    hanging = mp.mpf(0)
    for j in range(chain.n, 0, -1):
        hanging += masses[j - 1]
        add_square(g * hanging * lengths[j - 1], angle(j))
        if chain.stiffness is not None:
            bend = angle(j)
            if j > 1:
                for key, c in angle(j - 1).items():
                    bend[key] = bend.get(key, 0) - c
            add_square(mp.mpf(float(chain.stiffness[j - 1])), bend)
    return stiffness, mass


def _inertia(stiffness: list[dict[int, Any]], mass: list[Any], lam: Any) -> tuple[int, Any]:
    """Eigenvalues of ``(K, M)`` below ``lam`` and ``det(K - lam M)``, from the banded ``LDL^T`` of ``K - lam M``."""
    n = len(mass)
    lower: list[dict[int, Any]] = [{} for _ in range(n)]  # L[i][k], k < i, within the band
    pivots: list[Any] = []
    negative, det = 0, 1
    for i in range(n):
        for k in sorted(key for key in stiffness[i] if key < i):
            s = stiffness[i][k] - sum(lower[i][t] * lower[k][t] * pivots[t] for t in lower[k] if t in lower[i])
            lower[i][k] = s / pivots[k]
        d = stiffness[i].get(i, 0) - lam * mass[i] - sum(lower[i][k] ** 2 * pivots[k] for k in lower[i])
        pivots.append(d)
        negative += d < 0
        det *= d
    return negative, det


def _eigenvalue(stiffness: list[dict[int, Any]], mass: list[Any], i: int, guess: Any, mp: Any) -> Any:
    """Eigenvalue ``i`` (0-based, ascending) of ``(K, M)`` to the working precision.

    Sturm counts first isolate it in ``[lo, hi]`` (``i`` eigenvalues below ``lo``,
    ``i + 1`` below ``hi``), starting from ``guess``; then ``det(K - lambda M)``,
    which changes sign once in the bracket, is solved by the Illinois variant of
    regula falsi, which converges superlinearly.
    """
    width = mp.mpf("1e-9")
    while True:  # widen until eigenvalue i is in [lo, hi)
        lo, hi = guess * (1 - width), guess * (1 + width)
        (below_lo, f_lo), (below_hi, f_hi) = _inertia(stiffness, mass, lo), _inertia(stiffness, mass, hi)
        if below_lo <= i < below_hi:
            break
        width *= 10
    while below_lo < i or below_hi > i + 1:  # bisect until it is alone there
        mid = (lo + hi) / 2
        below, f = _inertia(stiffness, mass, mid)
        if below <= i:
            lo, below_lo, f_lo = mid, below, f
        else:
            hi, below_hi, f_hi = mid, below, f
    side = 0
    while hi - lo > mp.eps * 16 * hi:
        x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        if not lo < x < hi:  # no progress from the secant: bisect
            x, side = (lo + hi) / 2, 0
        fx = _inertia(stiffness, mass, x)[1]
        if fx == 0:
            return x
        if (fx < 0) == (f_lo < 0):
            lo, f_lo = x, fx
            if side == -1:  # the same end moved twice: halve the other's weight (Illinois)
                f_hi /= 2
            side = -1
        else:
            hi, f_hi = x, fx
            if side == 1:
                f_lo /= 2
            side = 1
    return (lo + hi) / 2


@set_module("pendpaper.testing")
def reference_frequencies(chain: Chain, indices: Sequence[int], digits: int = 30) -> list[Any]:
    """Natural frequencies ``omega`` (rad/s) number ``indices`` (0-based, ascending) as ``mpmath.mpf``.

    Parameters
    ----------
    chain : Chain
        The system (its parameters are taken as exact binary numbers).
    indices : sequence of int
        Which frequencies, as positions in :func:`~pendpaper.modal.natural_frequencies`
        (for the cart, 0 is the rigid-body mode, whose frequency is exactly 0).
    digits : int
        Working precision in decimal digits; the result is good to about that many.

    Examples
    --------
    >>> import mpmath
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "cart")
    >>> [mpmath.nstr(w, 20) for w in pp.testing.reference_frequencies(chain, [1, 2])]
    ['3.526837333610569908', '6.8133265313098482527']
    >>> [f"{w:.10f}" for w in pp.natural_frequencies(chain)[1:]]
    ['3.5268373336', '6.8133265313']
    """
    mpmath = require("mpmath", "pendpaper.testing", "testing")

    chain = check_chain("chain", chain)
    indices = integers("indices", indices, low=0, high=chain.ndof - 1, what="a frequency number")
    digits = integer("digits", digits, low=1)
    if not indices:
        return []
    with mpmath.workdps(digits + 5):
        mp = mpmath.mp
        stiffness, mass = _pencil(chain, mp)
        guesses = natural_frequencies(chain, k=max(indices) + 1)
        out = []
        for i in indices:
            if chain.pivot == "cart" and i == 0:
                out.append(mp.mpf(0))
            else:
                out.append(mp.sqrt(_eigenvalue(stiffness, mass, i, mp.mpf(float(guesses[i])) ** 2, mp)))
    return out


@set_module("pendpaper.testing")
def hanging_chain_limit(k: int, cart_ratio: float | None = None, g: float = 9.81, digits: int = 30) -> list[Any]:
    r"""The continuum limit of a uniform chain of unit length: the first ``k`` frequencies, as ``mpmath.mpf``.

    :math:`\omega = \frac{z}{2} \sqrt{g / L}` with ``z`` the roots of ``J0(z) = 0`` (fixed top)
    or of ``(mu z / 2) J0(z) + J1(z) = 0`` for a cart of ``mu = cart_ratio`` times the
    chain's mass (see :mod:`pendpaper.continuum`).

    Examples
    --------
    >>> import mpmath
    >>> import pendpaper as pp
    >>> [mpmath.nstr(w, 20) for w in pp.testing.hanging_chain_limit(2)]
    ['3.7660673884208431351', '8.6446961136775230592']
    >>> [f"{w:.10f}" for w in pp.continuum.hanging_chain_frequencies(2, 1.0)]
    ['3.7660673884', '8.6446961137']
    """
    mpmath = require("mpmath", "pendpaper.testing", "testing")

    k, g, digits = integer("k", k, low=1), positive("g", g), integer("digits", digits, low=1)
    cart_ratio = None if cart_ratio is None else positive("cart_ratio", cart_ratio)
    with mpmath.workdps(digits + 5):
        roots = [mpmath.besseljzero(0, j) for j in range(1, k + 1)]
        if cart_ratio is not None:
            mu = mpmath.mpf(cart_ratio)

            def condition(z: Any) -> Any:
                return mu * z / 2 * mpmath.besselj(0, z) + mpmath.besselj(1, z)

            roots = [mpmath.findroot(condition, (r, mpmath.besseljzero(1, j)), solver="anderson")
                     for j, r in enumerate(roots, start=1)]
        return [r / 2 * mpmath.sqrt(mpmath.mpf(g)) for r in roots]


@set_module("pendpaper.testing")
def long_chain_reference(
    n: int, k: int, pivot: str = "fixed", *, nodes: Sequence[int] = (100, 200, 400, 800), digits: int = 30
) -> list[Any]:
    r"""Reference frequencies of a uniform chain too long for :func:`reference_frequencies`.

    The chain has ``n`` links of length ``1 / n`` and bobs of mass ``1 / n`` (for the
    cart a cart of mass 1).  Its relative deviation from the continuum limit,
    :math:`\delta(h) = \omega(h) / \omega_\infty - 1` with ``h = 1 / n``, is smooth in ``h``
    (``delta ~ -h / 4`` for the fixed top): the polynomial through ``delta(0) = 0``
    and the ``mpmath`` values at ``nodes`` is evaluated at ``h = 1 / n``.  As
    ``1 / n`` lies between the nodes and 0 this interpolates; comparing the result
    with fewer nodes estimates its error.

    Returns
    -------
    list of mpmath.mpf
        The ``k`` lowest non-zero frequencies (rad/s).

    Examples
    --------
    >>> import mpmath
    >>> import pendpaper as pp
    >>> [mpmath.nstr(w, 9) for w in pp.testing.long_chain_reference(2000, 2, nodes=(50, 100, 200), digits=20)]
    ['3.76559676', '8.64361637']
    >>> [f"{w:.9g}" for w in pp.natural_frequencies(pp.continuum.uniform_chain(2000, 1.0, 1.0), 2)]
    ['3.76559676', '8.64361637']
    """
    mpmath = require("mpmath", "pendpaper.testing", "testing")

    n, k = integer("n", n, low=1), integer("k", k, low=1)
    one_of("pivot", pivot, ("fixed", "cart"))  # a hinged chain has no regular limit
    nodes = integers("nodes", nodes, low=1)
    if not nodes or len(set(nodes)) < len(nodes):
        raise ValueError(f"nodes must be one or more distinct chain lengths, got {nodes!r}")
    first = int(pivot == "cart")
    limit = hanging_chain_limit(k, 1.0 if pivot == "cart" else None, digits=digits)
    with mpmath.workdps(digits + 5):
        h = [mpmath.mpf(1) / size for size in nodes]
        rows = []
        for size in nodes:
            chain = Chain.uniform(size, pivot, mass=1.0 / size, length=1.0 / size, cart_mass=1.0)
            omega = reference_frequencies(chain, range(first, first + k), digits)
            rows.append([w / w0 - 1 for w, w0 in zip(omega, limit, strict=True)])
        powers = mpmath.matrix([[x**p for p in range(1, len(nodes) + 1)] for x in h])
        target = mpmath.mpf(1) / n
        out = []
        for j, w0 in enumerate(limit):
            c = mpmath.lu_solve(powers, mpmath.matrix([row[j] for row in rows]))
            out.append(w0 * (1 + sum(c[p - 1] * target**p for p in range(1, len(nodes) + 1))))
        return out
