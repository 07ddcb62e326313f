"""The paper's general N-pendulum formulas, typed in as printed (Sects. 2.3, 3.2, 4.2, 5).

Each ``EQnn`` is the right-hand side (or the expression set to zero) of the
paper's eq. (nn), transcribed from its LaTeX with symbolic sums over
:class:`~sympy.tensor.indexed.IndexedBase` symbols: ``m[i]``, ``l[j]``,
``theta[j]`` (and the rates ``thetadot``, ``thetaddot``), the tilted angles
``thetaprime[j]`` (rates ``thetaprimedot``, ``thetaprimeddot``), the hinge
stiffnesses ``k_r[i]``, the untilted top angle ``theta_1`` and the number of
links ``n``.  Where the paper has a misprint the literal transcription is kept
(``EQ24_FIRST``, ``EQ25``, ``EQ27``, ``EQ33``, ``EQ66_FIRST``) and, where the intent
is clear, a repaired one is given beside it (``EQ33_REPAIRED``); the errata are
listed in ``pendpaper/data/errata/equations.toml``.

:func:`instantiate` turns a formula into an expression in the symbols of
:func:`~pendpaper.symbolic.chain_symbols` for a given ``n`` and given indices;
:func:`matrix` fills a matrix from an element formula such as ``EQ44``.
"""

from __future__ import annotations

import sympy as sp
from sympy import KroneckerDelta as delta
from sympy import Max, Rational, Sum, cos, sin

from pendpaper.symbolic import chain_symbols
from pendpaper.symbolic._symbols import check_arguments

i, j, k, p, mu, nu = sp.symbols("i j k p mu nu", integer=True)
n = sp.Symbol("n", integer=True, positive=True)
g = sp.Symbol("g", positive=True)
alpha = sp.Symbol("alpha", real=True)
omega = sp.Symbol("omega_n", positive=True)
theta_1 = sp.Symbol("theta_1", real=True)  # the top link's angle before the tilt, theta'_1 - alpha (eq. 59)

m, l, k_r = sp.IndexedBase("m"), sp.IndexedBase("l"), sp.IndexedBase("k_r")  # noqa: E741 (the paper's l_j)
theta, thetadot, thetaddot = sp.IndexedBase("theta"), sp.IndexedBase("thetadot"), sp.IndexedBase("thetaddot")
thetaprime = sp.IndexedBase("thetaprime")
thetaprimedot, thetaprimeddot = sp.IndexedBase("thetaprimedot"), sp.IndexedBase("thetaprimeddot")
half = Rational(1, 2)


def _cos_small(x: sp.Expr) -> sp.Expr:
    """The paper's ``cos(theta) ~ 1 - theta^2/2`` (eqs. 26, 69)."""
    return 1 - x**2 / 2


# ---------------------------------------------------------------- Sect. 2.3, cart
EQ21_X = theta[0] + Sum(l[j] * sin(theta[j]), (j, 1, i))
EQ21_Y = -Sum(l[j] * cos(theta[j]), (j, 1, i))
EQ22_XDOT = thetadot[0] + Sum(l[j] * thetadot[j] * cos(theta[j]), (j, 1, i))
EQ22_YDOT = Sum(l[j] * thetadot[j] * sin(theta[j]), (j, 1, i))
EQ23 = half * Sum(m[i] * ((thetadot[0] + Sum(l[j] * thetadot[j] * cos(theta[j]), (j, 1, i))) ** 2
                          + Sum(l[j] * thetadot[j] * sin(theta[j]), (j, 1, i)) ** 2), (i, 0, n))
EQ24_FIRST = -g * Sum(m[i] * EQ21_Y, (i, 0, n))
EQ24 = -g * Sum(Sum(m[i] * l[j] * cos(theta[j]), (j, 1, i)), (i, 0, n))
EQ25 = EQ23 + g * Sum(Sum(m[j] * l[j] * cos(theta[j]), (j, 1, i)), (i, 1, n))
EQ27 = (half * Sum(m[i] * ((thetadot[0] + Sum(l[j] * thetadot[j] * _cos_small(theta[j]), (j, 1, i))) ** 2
                           + Sum(l[j] * thetadot[j] * theta[j], (j, 1, i)) ** 2), (i, 0, n))
        + g * Sum(Sum(m[j] * l[j] * _cos_small(theta[j]), (j, 1, i)), (i, 1, n)))
EQ28 = Sum(half * m[i] * (thetadot[0] ** 2 + 2 * thetadot[0] * Sum(l[j] * thetadot[j] * _cos_small(theta[j]), (j, 1, i))
                          + Sum(l[j] * thetadot[j], (j, 1, i)) ** 2
                          + 2 * g * Sum(l[j] * _cos_small(theta[j]), (j, 1, i))), (i, 0, n))
EQ29 = (-half * Sum(m[i] * thetadot[0] * Sum(l[j] * thetadot[j] * sp.Derivative(theta[j] ** 2, theta[k]), (j, 1, i)),
                    (i, 0, n))
        - half * Sum(m[i] * g * Sum(l[j] * sp.Derivative(theta[j] ** 2, theta[k]), (j, 1, i)), (i, 0, n)))
EQ30 = (-Sum(m[i] * thetadot[0] * Sum(l[k] * thetadot[k] * theta[k] * delta(j, k), (j, 1, i)), (i, 0, n))
        - Sum(m[i] * g * Sum(l[k] * theta[k] * delta(j, k), (j, 1, i)), (i, 0, n)))
EQ31 = -l[k] * theta[k] * (thetadot[0] * thetadot[k] + g) * Sum(m[i], (i, k, n))
EQ32 = (thetadot[0] * delta(0, k) * Sum(m[i], (i, 0, n))
        + Sum(m[i] * delta(0, k) * Sum(l[j] * thetadot[j] * _cos_small(theta[j]), (j, 1, i)), (i, 0, n))
        + Sum(m[i] * thetadot[0] * Sum(l[j] * delta(j, k) * _cos_small(theta[j]), (j, 1, i)), (i, 0, n))
        + Sum(m[i] * Sum(l[j] * thetadot[j], (j, 1, i)) * Sum(l[p] * delta(p, k), (p, 1, i)), (i, 0, n)))
_EQ33_TERM2 = delta(0, k) * Sum(m[i] * Sum(l[j] * thetadot[j] * _cos_small(theta[j]), (j, 1, i)), (i, 0, n))
_EQ33_TERM3 = Sum(m[i] * thetadot[0] * l[k] * _cos_small(theta[k]), (i, k, n))
_EQ33_REST = thetadot[0] * delta(0, k) * Sum(m[i], (i, 0, n)) + Sum(m[i] * l[k] * Sum(l[j] * thetadot[j], (j, 1, i)),
                                                                    (i, k, n))
EQ33 = _EQ33_REST + _EQ33_TERM2 * _EQ33_TERM3  # as printed, no sign between terms 2 and 3, which then multiply
EQ33_REPAIRED = _EQ33_REST + _EQ33_TERM2 + _EQ33_TERM3  # the missing + restored
EQ34 = (thetaddot[0] * delta(0, k) * Sum(m[i], (i, 0, n))
        + delta(0, k) * Sum(m[i] * Sum(l[j] * thetaddot[j] * _cos_small(theta[j]), (j, 1, i)), (i, 0, n))
        - delta(0, k) * Sum(m[i] * Sum(l[j] * thetadot[j] ** 2 * theta[j], (j, 1, i)), (i, 0, n))
        + Sum(m[i] * thetaddot[0] * l[k] * _cos_small(theta[k]), (i, k, n))
        - Sum(m[i] * thetadot[0] * l[k] * theta[k] * thetadot[k], (i, k, n))
        + Sum(m[i] * l[k] * Sum(l[j] * thetaddot[j], (j, 1, i)), (i, k, n)))
EQ35 = (thetaddot[0] * delta(0, k) * Sum(m[i], (i, 0, n))
        + delta(0, k) * Sum(m[i] * Sum(l[j] * thetaddot[j] * _cos_small(theta[j]), (j, 1, i)), (i, 0, n))
        - delta(0, k) * Sum(m[i] * Sum(l[j] * thetadot[j] ** 2 * theta[j], (j, 1, i)), (i, 0, n))
        + Sum(m[i] * thetaddot[0] * l[k] * _cos_small(theta[k]), (i, k, n))
        + Sum(m[i] * l[k] * Sum(l[j] * thetaddot[j], (j, 1, i)), (i, k, n))
        + l[k] * theta[k] * g * Sum(m[i], (i, k, n)))
EQ36 = (thetaddot[0] * delta(0, k) * Sum(m[i], (i, 0, n))
        + delta(0, k) * Sum(m[i] * Sum(l[j] * thetaddot[j], (j, 1, i)), (i, 0, n))
        + Sum(m[i] * thetaddot[0] * l[k], (i, k, n))
        + Sum(m[i] * l[k] * Sum(l[j] * thetaddot[j], (j, 1, i)), (i, k, n))
        + l[k] * theta[k] * g * Sum(m[i], (i, k, n)))

# ---------------------------------------------------------------- Sect. 3.2, cart
EQ44 = g * l[mu] * delta(mu, nu) * Sum(m[i], (i, mu, n))
EQ45 = (Sum(m[i] * delta(0, nu) * delta(0, mu), (i, 0, n)) + Sum(m[i] * l[mu] * delta(0, nu), (i, mu, n))
        + Sum(m[i] * l[nu] * delta(0, mu), (i, nu, n)) + l[mu] * l[nu] * Sum(m[i], (i, Max(mu, nu), n)))
EQ46 = EQ44 - omega**2 * EQ45  # element mu, nu of the matrix whose determinant eq. (46) sets to zero

# ---------------------------------------------------------------- Sect. 4.2, tilt
_HINGES = Sum(half * k_r[i] * (thetaprime[i] - thetaprime[i - 1]) ** 2, (i, 2, n))
_GRAVITY_COS = Sum(Sum(m[i] * l[j] * cos(thetaprime[j]), (j, 1, i)), (i, 1, n))
EQ60_X = Sum(l[j] * sin(thetaprime[j]), (j, 1, i))
EQ60_Y = -Sum(l[j] * cos(thetaprime[j]), (j, 1, i))
EQ61 = (Sum(l[j] * cos(thetaprime[j]) * thetaprimedot[j], (j, 1, i)) ** 2
        + Sum(l[j] * sin(thetaprime[j]) * thetaprimedot[j], (j, 1, i)) ** 2)
EQ62 = half * Sum(m[i] * EQ61, (i, 1, n))
EQ64 = half * k_r[1] * theta_1**2
EQ65 = half * k_r[1] * theta_1**2 + _HINGES
EQ66_FIRST = -g * Sum(m[i] * EQ60_Y, (i, 1, n))
EQ66 = -g * _GRAVITY_COS
EQ67 = -g * _GRAVITY_COS + half * k_r[1] * theta_1**2 + _HINGES
EQ68 = EQ62 + g * _GRAVITY_COS - half * k_r[1] * theta_1**2 - _HINGES
EQ70 = (Sum(half * m[i] * Sum(l[j] * thetaprimedot[j], (j, 1, i)) ** 2, (i, 1, n))
        + g * Sum(Sum(m[i] * l[j] * _cos_small(thetaprime[j]), (j, 1, i)), (i, 1, n))
        - half * k_r[1] * theta_1**2
        - Sum(half * k_r[j] * (thetaprime[j] - thetaprime[j - 1]) ** 2, (j, 2, n)))
_HINGE_FORCE = Sum(k_r[j] * (thetaprime[j] - thetaprime[j - 1]) * (delta(j, k) - delta(j - 1, k)), (j, 2, n))
EQ71 = (-g * Sum(Sum(m[i] * l[j] * thetaprime[j] * delta(j, k), (j, 1, i)), (i, 1, n))
        - k_r[1] * theta_1 * delta(1, k) - _HINGE_FORCE)
EQ72 = Sum(m[i] * Sum(l[j] * thetaprimedot[j], (j, 1, i)) * Sum(l[p] * delta(p, k), (p, 1, i)), (i, 1, n))
EQ73 = EQ72  # printed identical to eq. (72)
EQ74 = (Sum(m[i] * Sum(l[j] * thetaprimeddot[j], (j, 1, i)) * Sum(l[p] * delta(p, k), (p, 1, i)), (i, 1, n))
        + g * Sum(Sum(m[i] * l[j] * thetaprime[j] * delta(j, k), (j, 1, i)), (i, 1, n))
        + k_r[1] * theta_1 * delta(1, k) + _HINGE_FORCE)

# ---------------------------------------------------------------- Sect. 5, tilt
EQ77 = (g * l[mu] * delta(mu, nu) * Sum(m[i], (i, mu, n)) + k_r[1] * delta(1, mu) * delta(1, nu)
        + Sum(k_r[i] * (delta(i, mu) - delta(i - 1, mu)) * (delta(i, nu) - delta(i - 1, nu)), (i, 2, n)))
EQ78 = l[mu] * l[nu] * Sum(m[i], (i, Max(mu, nu), n))
EQ79 = EQ77 - omega**2 * EQ78  # element mu, nu of the matrix whose determinant eq. (79) sets to zero

_INDICES = {"i": i, "j": j, "k": k, "mu": mu, "nu": nu}


def _values(pivot: str, count: int, l0: sp.Expr) -> dict[sp.Basic, sp.Expr]:
    """Indexed paper symbols -> the symbols of :func:`~pendpaper.symbolic.chain_symbols`."""
    s = chain_symbols(pivot, count)
    out: dict[sp.Basic, sp.Expr] = {g: s.g}
    for index in range(1, count + 1):
        out[m[index]], out[l[index]] = s.masses[index - 1], s.lengths[index - 1]
    angle, rate, acceleration = (theta, thetadot, thetaddot) if pivot != "tilt" else (
        thetaprime, thetaprimedot, thetaprimeddot)
    for index, (q, qd, qdd) in enumerate(s.coordinates, start=0 if pivot == "cart" else 1):
        out[angle[index]], out[rate[index]], out[acceleration[index]] = q, qd, qdd
    if pivot == "cart":
        out[m[0]], out[l[0]] = s.cart_mass, l0
    if pivot == "tilt":
        out[alpha] = s.tilt[0]  # type: ignore[index]
        out[theta_1] = s.q[0] - s.tilt[0]  # type: ignore[index]
        out.update({k_r[index]: s.stiffness[index - 1] for index in range(1, count + 1)})  # type: ignore[index]
    return out


def expand_sums(expr: sp.Basic) -> sp.Basic:
    """Write out every :class:`~sympy.concrete.summation.Sum` with integer limits as an explicit sum.

    Outer sums go first, so an inner limit may depend on an outer index (``sum_{j=1}^{i}``);
    a sum whose upper limit is below its lower one is empty.
    """
    if isinstance(expr, Sum):
        index, lower, upper = expr.limits[-1]
        inner = Sum(expr.function, *expr.limits[:-1]) if len(expr.limits) > 1 else expr.function
        return sp.Add(*(expand_sums(inner.xreplace({index: value})) for value in range(int(lower), int(upper) + 1)))
    if not expr.args:
        return expr
    return expr.func(*(expand_sums(arg) for arg in expr.args))


def instantiate(formula: sp.Expr, pivot: str, count: int, *, l0: sp.Expr = 0, **indices: int) -> sp.Expr:
    """A printed formula for ``count`` links, the sums done, in the symbols of ``chain_symbols``.

    Parameters
    ----------
    formula : sympy expression
        One of the ``EQnn`` of this module.
    pivot : {"fixed", "cart", "tilt"}
        Which symbols to use: ``theta[0]`` and ``m[0]`` are the cart's, ``thetaprime`` the tilt's.
    count : int
        The number of links ``n``.
    l0 : sympy expression, default 0
        The value given to ``l[0]``, which the paper never defines: its sums reach index 0 only
        in terms that vanish when ``l_0 = 0`` (the cart has no link; eq. 4 writes ``m_0 g l_0 = 0``).
    **indices : int
        Values for the free indices ``i``, ``j``, ``k``, ``mu``, ``nu``.

    Raises
    ------
    ValueError
        If ``pivot`` or ``count`` is invalid or an index name is unknown.
    """
    pivot, count = check_arguments(pivot, count)
    unknown = set(indices) - set(_INDICES)
    if unknown:
        raise ValueError(f"indices must be among {sorted(_INDICES)}, got {sorted(unknown)}")
    fixed = {n: count, **{_INDICES[name]: value for name, value in indices.items()}}
    written_out = expand_sums(formula.xreplace(fixed))
    if written_out.has(sp.Derivative):  # eq. (29): d(theta_j^2)/d theta_k
        written_out = written_out.doit()
    return written_out.xreplace(_values(pivot, count, sp.sympify(l0)))


def matrix(element: sp.Expr, pivot: str, count: int, *, l0: sp.Expr = 0) -> sp.Matrix:
    """The matrix ``[element(mu, nu)]`` over the chain's coordinates (from 0 for the cart, else 1)."""
    pivot, count = check_arguments(pivot, count)
    first = 0 if pivot == "cart" else 1
    size = count + 1 - first
    return sp.Matrix(size, size, lambda a, b: instantiate(element, pivot, count, l0=l0, mu=a + first, nu=b + first))
