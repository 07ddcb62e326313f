r"""The chain's mechanics derived step by step: positions, energies, Lagrangian, equations of motion.

Every function takes ``pivot`` (``"fixed"``, ``"cart"``, ``"tilt"``) and ``n`` (links,
>= 1) and returns sympy expressions in the symbols of
:func:`~pendpaper.symbolic.chain_symbols`; results are cached.

* the pivot's position, the bobs' positions, eqs. (21), (60); their velocities, eqs. (22), (61);
* kinetic and potential energy, eqs. (23)-(24), (62), (65)-(67), the latter as its gravitational part and the
  hinge springs' part, with the hinges' bending angles (eq. 59);
* the Lagrangian, eqs. (25), (68), and the Euler-Lagrange equations, eq. (8);
* the equations linearized about the hanging rest state, eqs. (36), (74);
* :math:`M` and :math:`K` as Hessians of the energies at rest, eqs. (42)-(43), (75)-(76), and the forcing the
  prescribed tilt exerts in the linearized equations.

The tilt pivot (Sects. 4-5) uses the absolute angles :math:`\theta'_j` after the tilt;
the platform angle :math:`\alpha(t)` is prescribed.  The first hinge bends by
:math:`\theta_1 = \theta'_1 - \alpha` (eq. 59), hinge :math:`i` by :math:`\theta'_i - \theta'_{i-1}`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from functools import cache, wraps
from typing import TypeVar

import sympy as sp

from .._namespace import set_module
from .._validation import ArgumentTypeError, instance
from ..model import Pivot
from ._series import taylor_polynomial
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


@set_module("pendpaper.symbolic")
@_derivation
def kinetic_energy(pivot: Pivot, n: int) -> sp.Expr:
    r"""The kinetic energy :math:`T = \tfrac12 \sum_i m_i v_i^2` (eqs. 23, 62).

    Plus :math:`\tfrac12 m_0 \dot\theta_0^2` for the cart.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy expression
        :math:`T` in the coordinates' rates and the angles, unsimplified.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> sp.simplify(pendpaper.symbolic.kinetic_energy("fixed", 1))
    l_1**2*m_1*thetadot_1**2/2
    """
    s = chain_symbols(pivot, n)
    bobs = sum(m * (xd**2 + yd**2) for m, (xd, yd) in zip(s.masses, velocities(pivot, n), strict=True)) / 2
    return bobs + (s.cart_mass * s.qd[0] ** 2 / 2 if s.cart_mass is not None else 0)


@set_module("pendpaper.symbolic")
@_derivation
def gravitational_energy(pivot: Pivot, n: int) -> sp.Expr:
    r"""The bobs' potential energy in gravity, :math:`g \sum_i m_i y_i` (eqs. 24, 66); the pivot (and cart) at height 0.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy expression

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.gravitational_energy("fixed", 1)
    -g*l_1*m_1*cos(theta_1)
    """
    s = chain_symbols(pivot, n)
    return s.g * sum(m * y for m, (_, y) in zip(s.masses, positions(pivot, n), strict=True))


@set_module("pendpaper.symbolic")
def hinge_bending(n: int) -> tuple[sp.Expr, ...]:
    r"""Bending angles of the tilt pivot's hinges: :math:`\theta'_1 - \alpha` (eq. 59), then
    :math:`\theta'_i - \theta'_{i-1}`.

    Parameters
    ----------
    n : int
        Number of links, >= 1.

    Returns
    -------
    tuple of sympy expression
        One angle per hinge, top first, in the symbols of ``chain_symbols("tilt", n)``.

    Raises
    ------
    ValueError
        If ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.hinge_bending(2)
    (thetaprime_1 - alpha, -thetaprime_1 + thetaprime_2)
    """
    s = chain_symbols(*check_arguments("tilt", n))
    alpha = s.tilt[0]  # type: ignore[index]
    return tuple(b - a for a, b in zip((alpha, *s.q[:-1]), s.q, strict=True))


@set_module("pendpaper.symbolic")
@_derivation
def hinge_energy(pivot: Pivot, n: int) -> sp.Expr:
    r"""The hinge springs' potential energy, :math:`\tfrac12 \sum_i k_{ri} b_i^2` (tilt pivot, eq. 65); 0 otherwise.

    :math:`b_i` are the bending angles of :func:`~pendpaper.symbolic.hinge_bending`.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy expression

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.hinge_energy("tilt", 1)
    k_r1*(thetaprime_1 - alpha)**2/2
    """
    if pivot != "tilt":
        return sp.Integer(0)
    s = chain_symbols(pivot, n)
    return sum(k * b**2 for k, b in zip(s.stiffness, hinge_bending(n), strict=True)) / 2  # type: ignore[arg-type]


@set_module("pendpaper.symbolic")
def potential_energy(pivot: Pivot, n: int) -> sp.Expr:
    r"""The potential energy :math:`V`: gravity plus hinge springs (eqs. 6, 24, 55, 67).

    The sum of :func:`gravitational_energy` and :func:`hinge_energy`.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy expression
        :math:`V` in the coordinates (and, for the tilt pivot, :math:`\alpha`).

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.potential_energy("tilt", 1)
    -g*l_1*m_1*cos(thetaprime_1) + k_r1*(thetaprime_1 - alpha)**2/2
    """
    return gravitational_energy(pivot, n) + hinge_energy(pivot, n)


@set_module("pendpaper.symbolic")
def lagrangian(pivot: Pivot, n: int) -> sp.Expr:
    r"""The Lagrangian :math:`L = T - V` (eqs. 7, 13, 25, 56, 68).

    :func:`kinetic_energy` minus :func:`potential_energy`.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy expression
        :math:`L` in the coordinates and their rates (and the tilt for the tilt pivot).

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> sp.simplify(pendpaper.symbolic.lagrangian("fixed", 1))
    l_1*m_1*(2*g*cos(theta_1) + l_1*thetadot_1**2)/2
    """
    return kinetic_energy(pivot, n) - potential_energy(pivot, n)


@set_module("pendpaper.symbolic")
@_derivation
def equations_of_motion(pivot: Pivot, n: int) -> sp.ImmutableMatrix:
    """The nonlinear Euler-Lagrange equations, one expression per coordinate, each ``= 0`` (eqs. 9-10, 15-17, 35).

    :func:`euler_lagrange` of :func:`lagrangian` in the coordinates of
    :func:`~pendpaper.symbolic.chain_symbols` (the tilt prescribed).

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy.ImmutableMatrix, shape (ndof, 1)
        The equations of motion read ``expression = 0``.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.equations_of_motion("fixed", 1).applyfunc(sp.simplify)
    Matrix([[l_1*m_1*(g*sin(theta_1) + l_1*thetaddot_1)]])
    """
    s = chain_symbols(pivot, n)
    return euler_lagrange(lagrangian(pivot, n), s.coordinates, s.prescribed)


@set_module("pendpaper.symbolic")
@_derivation
def quadratic_lagrangian(pivot: Pivot, n: int) -> sp.Expr:
    r"""Second-order Taylor polynomial of :func:`lagrangian` about rest (eqs. 28, 70).

    Coordinates, rates and (tilt) :math:`\alpha` and its rate all count as small of first order
    (:func:`~pendpaper.symbolic.taylor_polynomial` with ``degree=2``).

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy expression
        A polynomial of total degree <= 2 in the coordinates, rates and tilt.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.quadratic_lagrangian("fixed", 1)
    -g*l_1*m_1*theta_1**2/2 + g*l_1*m_1 + l_1**2*m_1*thetadot_1**2/2
    """
    s = chain_symbols(pivot, n)
    return taylor_polynomial(lagrangian(pivot, n), [x for x, xd, _ in _chains(s) for x in (x, xd)], 2)


@set_module("pendpaper.symbolic")
@_derivation
def linearized_equations(pivot: Pivot, n: int) -> sp.ImmutableMatrix:
    r"""The equations of motion to first order about rest (eqs. 11-12, 18-20, 36, 74), each expression ``= 0``.

    The first-order Taylor polynomial of :func:`equations_of_motion` is the Euler-Lagrange
    expression of :func:`quadratic_lagrangian` (a term of degree :math:`d` in :math:`L` gives terms of
    degree :math:`d - 1`), which is how it is computed.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy.ImmutableMatrix, shape (ndof, 1)
        Expanded expressions, linear in the coordinates, their accelerations and the tilt.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.linearized_equations("fixed", 1)
    Matrix([[g*l_1*m_1*theta_1 + l_1**2*m_1*thetaddot_1]])
    """
    s = chain_symbols(pivot, n)
    return sp.ImmutableMatrix(euler_lagrange(quadratic_lagrangian(pivot, n), s.coordinates, s.prescribed)
                              .applyfunc(sp.expand))


@set_module("pendpaper.symbolic")
@_derivation
def linearized_matrices(pivot: Pivot, n: int) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix, dict[str, object]]:
    r"""The paper's :math:`M` and :math:`K` as Hessians of the energies at rest (eqs. 42-43, 75-76).

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    M, K : sympy.ImmutableMatrix, shape (ndof, ndof)
        :math:`M = \partial^2 T / \partial \dot q\, \partial \dot q` and
        :math:`K = \partial^2 V / \partial q\, \partial q` at :math:`q = 0`, in the
        paper's coordinates (:math:`\theta_0` first for the cart).  For the tilt pivot
        neither depends on :math:`\alpha`.
    symbols : dict
        ``"masses"``, ``"lengths"``, ``"g"``, ``"coordinates"``, and ``"cart_mass"`` or
        ``"stiffness"`` and ``"tilt"``: the sympy symbols, for substituting numbers.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> M, K, sym = pendpaper.symbolic.linearized_matrices("cart", 1)
    >>> M
    Matrix([
    [m_0 + m_1,    l_1*m_1],
    [  l_1*m_1, l_1**2*m_1]])
    """
    s = chain_symbols(pivot, n)
    rest = s.at_rest
    mass = sp.hessian(kinetic_energy(pivot, n), s.qd).subs(rest).applyfunc(sp.factor)
    stiffness = sp.hessian(potential_energy(pivot, n), s.q).subs(rest).applyfunc(sp.factor)
    return sp.ImmutableMatrix(mass), sp.ImmutableMatrix(stiffness), s.parameters()


@set_module("pendpaper.symbolic")
@_derivation
def linearized_forcing(pivot: Pivot, n: int) -> sp.ImmutableMatrix:
    r"""The forcing :math:`f` in the linearized equations :math:`M \ddot q + K q = f`: what the prescribed tilt drives.

    Zero for the fixed and cart pivots; :math:`k_{r1} \alpha` on :math:`\theta'_1` for the tilt pivot.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    sympy.ImmutableMatrix, shape (ndof, 1)
        With :math:`M`, :math:`K` of :func:`~pendpaper.symbolic.linearized_matrices`.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> pendpaper.symbolic.linearized_forcing("tilt", 2)
    Matrix([
    [alpha*k_r1],
    [         0]])
    """
    s = chain_symbols(pivot, n)
    mass, stiffness, _ = linearized_matrices(pivot, n)
    lhs = mass * sp.Matrix(s.qdd) + stiffness * sp.Matrix(s.q)
    return sp.ImmutableMatrix((lhs - linearized_equations(pivot, n)).applyfunc(sp.expand))
