"""An independent derivation of ``M`` and ``K`` with :mod:`sympy.physics.mechanics`.

The chain is built from reference frames and points (one frame per link, rotated
about the z axis by its angle; each bob located a link length down that frame's
y axis; velocities by the two-point theorem), gravity and the hinge springs enter
as potential energies, and :class:`~sympy.physics.mechanics.LagrangesMethod`
forms and linearizes the equations of motion.  Nothing is shared with
the step-by-step derivation (:func:`~pendpaper.symbolic.linearized_matrices`) except the parameter symbols
and the Taylor step, so agreement
of the two is a check of both.  The Lagrangian is truncated at second order
before the equations are formed, which leaves the linearization unchanged and
keeps the work small.
"""

from __future__ import annotations

from functools import cache
from itertools import pairwise

import sympy as sp
from sympy.physics.mechanics import LagrangesMethod, Lagrangian, Particle, Point, ReferenceFrame, dynamicsymbols

from .._namespace import set_module
from ._series import taylor_polynomial
from ._symbols import chain_symbols, check_arguments


@set_module("pendpaper.symbolic")
def mechanics_matrices(pivot: str, n: int) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix, sp.ImmutableMatrix]:
    r""":math:`M`, :math:`K` and the tilt forcing column :math:`B` by :mod:`sympy.physics.mechanics`.

    The chain is built from reference frames, points and particles, and
    ``LagrangesMethod.linearize`` forms the linearized equations, which read
    :math:`M \ddot q + K q = B \alpha` in the coordinates of :func:`~pendpaper.symbolic.chain_symbols`
    and in the same parameter symbols.  It is an independent route to the matrices of
    :func:`~pendpaper.symbolic.linearized_matrices`.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    M, K : sympy.ImmutableMatrix, shape (ndof, ndof)
        The mass and stiffness matrices.
    B : sympy.ImmutableMatrix
        The input column of the tilt :math:`\alpha`, shape ``(ndof, 1)`` for the tilt pivot and ``(ndof, 0)``
        otherwise.

    Raises
    ------
    ValueError
        If ``pivot`` is unknown or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> M, K, B = pendpaper.symbolic.mechanics_matrices("tilt", 1)
    >>> K, B
    (Matrix([[g*l_1*m_1 + k_r1]]), Matrix([[k_r1]]))
    """
    return _linearized_matrices(*check_arguments(pivot, n))


@cache
def _linearized_matrices(pivot: str, n: int) -> tuple[sp.ImmutableMatrix, sp.ImmutableMatrix, sp.ImmutableMatrix]:
    s = chain_symbols(pivot, n)
    q = dynamicsymbols(f"q0:{len(s.q)}")
    qd = [x.diff() for x in q]
    frame = ReferenceFrame("N")
    origin = Point("O")
    origin.set_vel(frame, 0)
    bodies = []
    top = origin
    if pivot == "cart":
        top = origin.locatenew("C", q[0] * frame.x)
        top.set_vel(frame, qd[0] * frame.x)
        cart = Particle("cart", top, s.cart_mass)
        cart.potential_energy = 0
        bodies.append(cart)
    angles = q[1:] if pivot == "cart" else q
    for i, (angle, mass, length) in enumerate(zip(angles, s.masses, s.lengths, strict=True), start=1):
        link = frame.orientnew(f"A{i}", "Axis", (angle, frame.z))
        bob = top.locatenew(f"P{i}", -length * link.y)
        bob.v2pt_theory(top, frame, link)
        particle = Particle(f"bob{i}", bob, mass)
        particle.potential_energy = mass * s.g * bob.pos_from(origin).dot(frame.y)
        bodies.append(particle)
        top = bob
    lagrangian = Lagrangian(frame, *bodies)
    small = [*q, *qd]
    operating_point = dict.fromkeys(small, 0)
    if pivot == "tilt":
        alpha = dynamicsymbols("alpha")
        bending = [angles[0] - alpha] + [b - a for a, b in pairwise(angles)]
        lagrangian -= sum(k * b**2 for k, b in zip(s.stiffness, bending, strict=True)) / 2  # type: ignore[arg-type]
        small.append(alpha)
        operating_point[alpha] = 0
    method = LagrangesMethod(taylor_polynomial(lagrangian, small, 2), q)
    method.form_lagranges_equations()
    mass, state, forcing, _ = method.linearize(q_ind=q, qd_ind=qd, op_point=operating_point, A_and_B=False)
    dof = len(q)
    return tuple(sp.ImmutableMatrix(m) for m in (mass[dof:, dof:], -state[dof:, :dof], forcing[dof:, :]))
