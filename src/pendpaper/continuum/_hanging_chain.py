"""The hanging chain and the uniform chain's approach to it: the implementation of :mod:`pendpaper.continuum`."""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq
from scipy.special import j0, j1, jn_zeros

from .._namespace import set_module
from .._validation import integer, integers, one_of, positive, real_array
from ..modal import natural_frequencies
from ..model import STANDARD_GRAVITY, Chain


@set_module("pendpaper.continuum")
def hanging_chain_roots(k: int, cart_ratio: float | None = None) -> NDArray[np.float64]:
    """The first ``k`` positive roots ``z`` of the hanging chain's top condition.

    ``cart_ratio=None`` is the fixed top, ``J0(z) = 0``; otherwise ``mu = cart_ratio``
    (cart mass over chain mass, > 0) and ``(mu z / 2) J0(z) + J1(z) = 0``, whose k-th
    root lies between :math:`j_{0,k}` and :math:`j_{1,k}`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.continuum.hanging_chain_roots(3).round(6)
    array([2.404826, 5.520078, 8.653728])
    >>> pp.continuum.hanging_chain_roots(2, cart_ratio=1.0).round(6)
    array([2.949601, 5.841132])
    """
    k = integer("k", k, low=1)
    zeros0 = jn_zeros(0, k)
    if cart_ratio is None:
        return zeros0
    mu = positive("cart_ratio", cart_ratio)
    zeros1 = jn_zeros(1, k)

    def condition(z: float) -> float:
        return mu * z / 2 * j0(z) + j1(z)

    def balanced(z: float) -> float:  # the condition over max(1, mu z / 2): bounded, however large mu is
        h = mu * (z / 2)
        return j0(z) + j1(z) / h if h > 1 else h * j0(z) + j1(z)

    def root(a: float, b: float) -> float:
        fa, fb = balanced(a), balanced(b)
        if fa * fb >= 0:  # mu so near 0 or infinity that the root is an end of its bracket to rounding
            return a if abs(fa) < abs(fb) else b
        return brentq(condition if np.isfinite(mu * (b / 2)) else balanced, a, b, xtol=1e-14)

    with np.errstate(over="ignore"):  # mu z / 2 beyond the range: balanced() takes over
        return np.array([root(a, b) for a, b in zip(zeros0, zeros1, strict=True)])


@set_module("pendpaper.continuum")
def hanging_chain_frequencies(
    k: int, length: float, g: float = STANDARD_GRAVITY, *, cart_ratio: float | None = None
) -> NDArray[np.float64]:
    r"""The first ``k`` non-zero natural frequencies of a uniform hanging chain, rad/s.

    Parameters
    ----------
    k : int
        How many (>= 1).
    length : float
        Chain length ``L`` in m.
    g : float
        Gravitational acceleration, m/s².
    cart_ratio : float, optional
        Hang the chain from a free cart of ``cart_ratio`` times the chain's mass;
        default a fixed top: :math:`\omega_k = \frac{j_{0,k}}{2} \sqrt{g / L}`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.continuum.hanging_chain_frequencies(3, 1.0).round(4)
    array([ 3.7661,  8.6447, 13.5521])
    """
    length, g = positive("length", length), positive("g", g)
    ratio = g / length
    scale = np.sqrt(ratio) if 0 < ratio < np.inf else np.sqrt(g) / np.sqrt(length)  # g / length beyond the range
    with np.errstate(over="ignore"):
        omega = hanging_chain_roots(k, cart_ratio) / 2 * scale
    if not np.all((omega > 0) & np.isfinite(omega)):
        raise ValueError(f"length and g must give frequencies within the double range, got length={length!r} m and "
                         f"g={g!r} m/s^2")
    return omega


@set_module("pendpaper.continuum")
def hanging_chain_shape(height: ArrayLike, omega: float, g: float = STANDARD_GRAVITY) -> NDArray[np.float64]:
    r"""The hanging chain's mode shape ``J0(2 omega sqrt(x / g))`` at heights :math:`x \ge 0` above the lower end.

    Examples
    --------
    >>> import pendpaper as pp
    >>> w = pp.continuum.hanging_chain_frequencies(1, 1.0)[0]
    >>> pp.continuum.hanging_chain_shape([0.0, 0.25, 0.5], w).round(6)
    array([1.      , 0.66993 , 0.397714])
    """
    x = real_array("height", height)
    if np.any(x < 0) or not np.all(np.isfinite(x)):
        raise ValueError(f"height must be finite and >= 0 (measured up from the lower end), got {height!r}")
    omega, g = positive("omega", omega), positive("g", g)
    with np.errstate(over="ignore"):
        ratio = x / g
        root = np.where(np.isfinite(ratio), np.sqrt(ratio), np.sqrt(x) / np.sqrt(g))  # x / g beyond the range
        z = 2 * (omega * root)
    return np.where(np.isinf(z), 0.0, j0(z))  # |J0(z)| < sqrt(2 / (pi z)): 0 to any precision beyond the range


@set_module("pendpaper.continuum")
def uniform_chain(
    n: int,
    total_length: float,
    total_mass: float,
    pivot: str = "fixed",
    *,
    cart_mass: float | None = None,
    g: float = STANDARD_GRAVITY,
) -> Chain:
    """``n`` equal links of length ``total_length / n``, each carrying a mass ``total_mass / n``: the chain of
    :meth:`~pendpaper.model.Chain.uniform` for a given whole length and mass (the continuum limit's parameters).

    ``pivot`` is ``"fixed"`` or ``"cart"`` (then ``cart_mass`` in kg is required).

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.continuum.uniform_chain(4, total_length=2.0, total_mass=1.0)
    >>> chain.lengths, chain.masses
    (array([0.5, 0.5, 0.5, 0.5]), array([0.25, 0.25, 0.25, 0.25]))
    """
    n = integer("n", n, low=1)
    length, mass = positive("total_length", total_length), positive("total_mass", total_mass)
    if one_of("pivot", pivot, ("fixed", "cart")) == "fixed" and cart_mass is not None:
        raise ValueError(f"cart_mass applies only to pivot='cart', got {cart_mass!r}")
    if pivot == "cart" and cart_mass is None:
        raise ValueError("cart_mass is required for pivot='cart', got None")
    return Chain.uniform(n, pivot, mass=mass / n, length=length / n, cart_mass=cart_mass or 1.0, g=g)


class Convergence(NamedTuple):
    """Discrete uniform chains against the hanging chain (see :func:`convergence`).

    Attributes
    ----------
    counts : ndarray of int, shape (p,)
        Numbers of links ``N``.
    frequencies : ndarray, shape (p, k)
        The chains' first ``k`` non-zero frequencies, rad/s.
    limit : ndarray, shape (k,)
        The hanging chain's.
    order : ndarray, shape (k,)
        Fitted convergence order per mode: minus the least-squares slope of
        ``log |error|`` against ``log N`` over the counts ``N >= fit_from``.
    coefficient : ndarray, shape (k,)
        The fit's prefactor ``C`` in ``error ~ C / N^order`` (signed).
    """

    @property
    def errors(self) -> NDArray[np.float64]:
        """Relative errors ``omega_N / omega - 1``, shape (p, k)."""
        return self.frequencies / self.limit - 1

    counts: NDArray[np.int_]
    frequencies: NDArray[np.float64]
    limit: NDArray[np.float64]
    order: NDArray[np.float64]
    coefficient: NDArray[np.float64]


@set_module("pendpaper.continuum")
def convergence(
    counts: Sequence[int],
    k: int = 5,
    *,
    total_length: float = 1.0,
    total_mass: float = 1.0,
    cart_mass: float | None = None,
    g: float = STANDARD_GRAVITY,
    fit_from: int = 100,
) -> Convergence:
    """Relative error of the first ``k`` modes of uniform ``N``-link chains against the hanging chain.

    Parameters
    ----------
    counts : sequence of int
        The ``N`` to try, each >= ``k``; at least two distinct.
    k : int
        Modes compared.
    total_length, total_mass : float
        The chain's ``L`` (m) and mass (kg), fixed as ``N`` grows.
    cart_mass : float, optional
        Hang the chains from a cart of this mass (kg); default a fixed pivot.
    g : float
        m/s².
    fit_from : int
        The order is fitted over ``N >= fit_from`` only: below, the higher modes
        are not yet in the asymptotic regime (a mode needs many links per
        half-wave).  At least two distinct counts must reach it.

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.continuum.convergence([10, 20, 40], 2, fit_from=10)
    >>> c.limit.round(6), c.order.round(2)
    (array([3.766067, 8.644696]), array([0.97, 0.92]))
    """
    k = integer("k", k, low=1)
    ns = np.array(integers("counts", counts, low=1), dtype=int)
    if ns.min() < k:
        raise ValueError(f"counts must each be >= k = {k}, got {list(counts)!r}")
    fit = ns >= integer("fit_from", fit_from, low=1)
    if np.unique(ns[fit]).size < 2:
        raise ValueError(f"counts must hold at least two different N >= fit_from = {fit_from}, got {list(counts)!r}")
    pivot = "fixed" if cart_mass is None else "cart"
    skip = int(pivot == "cart")  # the cart's rigid-body zero
    freqs = np.array([
        natural_frequencies(uniform_chain(int(n), total_length, total_mass, pivot, cart_mass=cart_mass, g=g),
                            k=k + skip)[skip:]
        for n in ns
    ])
    ratio = None if cart_mass is None else positive("cart_mass", cart_mass) / total_mass
    limit = hanging_chain_frequencies(k, total_length, g, cart_ratio=ratio)
    errors = freqs / limit - 1
    slopes, intercepts = np.polyfit(np.log(ns[fit]), np.log(np.abs(errors[fit])), 1)
    return Convergence(ns, freqs, limit, -slopes, np.sign(errors[fit][-1]) * np.exp(intercepts))
