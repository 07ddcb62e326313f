r"""The chain's kinematics derived step by step: the pivot's and the bobs' positions, their velocities.

* the pivot's position, the bobs' positions, eqs. (21), (60); their velocities, eqs. (22), (61);
* the time derivative along the chain's coordinates, and the Euler-Lagrange equations, eq. (8).

Every function takes ``pivot`` (``"fixed"``, ``"cart"``, ``"tilt"``) and ``n`` (links, >= 1); results are cached.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from functools import cache, wraps
from typing import TypeVar

import sympy as sp

from .._namespace import set_module
from .._validation import ArgumentTypeError, instance
from ..model import Pivot
from ._symbols import ChainSymbols, Triple, chain_symbols, check_arguments

Point = tuple[sp.Expr, sp.Expr]
R = TypeVar("R")


def _derivation(func: Callable[[str, int], R]) -> Callable[[str, int], R]:
    """Validate ``(pivot, n)``, then call the cached ``func``."""
    cached = cache(func)

    @wraps(func)
    def wrapper(pivot: str, n: int) -> R:
        return cached(*check_arguments(pivot, n))

    return wrapper


@set_module("pendpaper.symbolic")
def time_derivative(expr: sp.Expr, chains: Iterable[Triple]) -> sp.Expr:
    r"""The time derivative of ``expr`` by the chain rule along ``(x, xdot, xddot)`` triples.

    A rate is a symbol of its own (``thetadot_1``), so the total time derivative of an expression :math:`f` in the
    coordinates and their rates is

    .. math::

        \dot f = \sum_x \left(\frac{\partial f}{\partial x}\, \dot x
                 + \frac{\partial f}{\partial \dot x}\, \ddot x\right).

    Parameters
    ----------
    expr : sympy expression
        A function of the ``x`` and ``xdot`` of ``chains`` (and of constants).
    chains : iterable of tuple
        Triples ``(x, xdot, xddot)``: every time-dependent quantity in ``expr``, e.g.
        ``ChainSymbols.coordinates``.

    Returns
    -------
    sympy expression
        The total time derivative of ``expr``.

    Raises
    ------
    ValueError
        If ``expr`` contains an ``xddot`` (its derivative would need the third derivative).

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> s = pendpaper.symbolic.chain_symbols("fixed", 1)
    >>> pendpaper.symbolic.time_derivative(sp.sin(s.q[0]), s.coordinates)
    thetadot_1*cos(theta_1)
    """
    instance("expr", expr, sp.Basic, "a sympy expression")
    chains = tuple(chains)
    accelerations = {c[2] for c in chains} & expr.free_symbols
    if accelerations:
        raise ValueError(f"expr must not contain accelerations, got {sorted(map(str, accelerations))}")
    return sum((sp.diff(expr, x) * xd + sp.diff(expr, xd) * xdd for x, xd, xdd in chains), sp.Integer(0))


@set_module("pendpaper.symbolic")
def euler_lagrange(
    lagrangian: sp.Expr, coordinates: Sequence[Triple], prescribed: Sequence[Triple] = ()
) -> sp.ImmutableMatrix:
    r"""The Euler-Lagrange expressions (eq. 8), one per coordinate.

    .. math::

        \frac{d}{dt} \frac{\partial L}{\partial \dot q_k} - \frac{\partial L}{\partial q_k}

    Parameters
    ----------
    lagrangian : sympy expression
        :math:`L(q, \dot q)`, with the prescribed quantities as parameters.
    coordinates : sequence of tuple
        The generalized coordinates, as triples ``(q, qdot, qddot)``.
    prescribed : sequence of tuple, optional
        Triples ``(x, xdot, xddot)`` of given functions of time in ``L`` (the tilt ``alpha``);
        they get no equation.

    Returns
    -------
    sympy.ImmutableMatrix, shape (len(coordinates), 1)
        The equations of motion read ``expression = 0``.

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> s = pendpaper.symbolic.chain_symbols("fixed", 1)
    >>> (theta, thetadot, _), = s.coordinates
    >>> L = s.masses[0] * s.lengths[0] ** 2 * thetadot**2 / 2 + s.g * s.masses[0] * s.lengths[0] * sp.cos(theta)
    >>> pendpaper.symbolic.euler_lagrange(L, s.coordinates)
    Matrix([[g*l_1*m_1*sin(theta_1) + l_1**2*m_1*thetaddot_1]])
    """
    instance("lagrangian", lagrangian, sp.Basic, "a sympy expression")
    for name, triples in (("coordinates", coordinates), ("prescribed", prescribed)):
        for i, triple in enumerate(instance(name, triples, (list, tuple), "a sequence of (q, qdot, qddot) triples")):
            if not all(isinstance(x, sp.Basic) for x in instance(f"{name}[{i}]", triple, (list, tuple), "a triple")):
                raise ArgumentTypeError(f"{name}[{i}] must be a triple of sympy expressions, got {triple!r}")
            if len(triple) != 3:
                raise ValueError(f"{name}[{i}] must be a triple (q, qdot, qddot), got {triple!r}")
    chains = tuple(coordinates) + tuple(prescribed)
    return sp.ImmutableMatrix([time_derivative(sp.diff(lagrangian, qd), chains) - sp.diff(lagrangian, q)
                               for q, qd, _ in coordinates])


@set_module("pendpaper.symbolic")
@_derivation
def pivot_position(pivot: Pivot, n: int) -> Point:
    r"""Where the top link hangs, :math:`(x_0, y_0)`: :math:`(\theta_0, 0)` on the cart, the origin otherwise.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1 (it fixes the symbols, see :func:`~pendpaper.symbolic.chain_symbols`).

    Returns
    -------
    tuple of sympy expression
        The pivot's horizontal and vertical position; the cart runs along :math:`y = 0`.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.pivot_position("cart", 1)
    (theta_0, 0)
    """
    s = chain_symbols(pivot, n)
    return (s.q[0] if pivot == "cart" else sp.Integer(0), sp.Integer(0))


@set_module("pendpaper.symbolic")
@_derivation
def positions(pivot: Pivot, n: int) -> tuple[Point, ...]:
    r"""Bob positions :math:`(x_i, y_i)`, :math:`i = 1, \dots, n`, :math:`y` upward (eqs. 21, 60).

    Each bob hangs a link length below the previous one (the first below the pivot,
    :func:`~pendpaper.symbolic.pivot_position`): :math:`x_i = x_{i-1} + l_i \sin\theta_i`,
    :math:`y_i = y_{i-1} - l_i \cos\theta_i`.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    tuple of tuple of sympy expression
        ``(x_i, y_i)`` for each bob, top first.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.positions("fixed", 1)
    ((l_1*sin(theta_1), -l_1*cos(theta_1)),)
    """
    s = chain_symbols(pivot, n)
    x, y = pivot_position(pivot, n)
    out = []
    for length, angle in zip(s.lengths, s.angles, strict=True):
        x, y = x + length * sp.sin(angle), y - length * sp.cos(angle)
        out.append((x, y))
    return tuple(out)


def _chains(s: ChainSymbols) -> tuple[Triple, ...]:
    return s.coordinates + s.prescribed


@set_module("pendpaper.symbolic")
@_derivation
def velocities(pivot: Pivot, n: int) -> tuple[Point, ...]:
    r"""Bob velocities :math:`(\dot x_i, \dot y_i)` (eqs. 22, 61), the time derivatives of :func:`positions`.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    tuple of tuple of sympy expression
        ``(xdot_i, ydot_i)`` for each bob, top first, in the coordinates and their rates.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.velocities("cart", 1)
    ((l_1*thetadot_1*cos(theta_1) + thetadot_0, l_1*thetadot_1*sin(theta_1)),)
    """
    s = chain_symbols(pivot, n)
    return tuple((time_derivative(x, _chains(s)), time_derivative(y, _chains(s))) for x, y in positions(pivot, n))
