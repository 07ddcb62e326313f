r"""The chain's mechanics derived step by step: energies, Lagrangian, equations of motion (positions: ``_kinematics``).

Every function takes ``pivot`` (``"fixed"``, ``"cart"``, ``"tilt"``) and ``n`` (links,
>= 1) and returns sympy expressions in the symbols of
:func:`~pendpaper.symbolic.chain_symbols`; results are cached.

* kinetic and potential energy, eqs. (23)-(24), (62), (65)-(67), the latter as its gravitational part and the
  hinge springs' part, with the hinges' bending angles (eq. 59);
* the Lagrangian, eqs. (25), (68), and the equations of motion;
* the equations linearized about the hanging rest state, eqs. (36), (74);
* :math:`M` and :math:`K` as Hessians of the energies at rest, eqs. (42)-(43), (75)-(76), and the forcing the
  prescribed tilt exerts in the linearized equations.

The tilt pivot (Sects. 4-5) uses the absolute angles :math:`\theta'_j` after the tilt;
the platform angle :math:`\alpha(t)` is prescribed.  The first hinge bends by
:math:`\theta_1 = \theta'_1 - \alpha` (eq. 59), hinge :math:`i` by :math:`\theta'_i - \theta'_{i-1}`.
"""

from __future__ import annotations

import sympy as sp

from .._namespace import set_module
from ..model import Pivot
from ._kinematics import _chains, _derivation, euler_lagrange, positions, velocities
from ._series import taylor_polynomial
from ._symbols import chain_symbols, check_arguments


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
