"""Truncated Taylor polynomials, for small-angle approximations (eqs. 26-28, 69-70)."""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp

from .._namespace import set_module
from .._validation import integer


@set_module("pendpaper.symbolic")
def taylor_polynomial(expr: sp.Expr, variables: Iterable[sp.Basic], degree: int) -> sp.Expr:
    """The Taylor polynomial of ``expr`` about ``variables = 0``, to total degree ``degree``.

    All ``variables`` count as small of the same order (angles and their rates alike):
    with every variable ``v`` scaled to ``eps * v``, each function in ``expr`` (``sin``,
    ``cos``, ...) is replaced by its Taylor polynomial in ``eps``, the whole is expanded, and
    the powers of ``eps`` up to ``degree`` are kept.  This is the paper's small-angle step
    (eqs. 26-28, 69-70) done consistently: ``degree=2`` on a Lagrangian gives the one whose
    Euler-Lagrange equations are the linearized equations of motion.

    Parameters
    ----------
    expr : sympy expression
        A polynomial in ``variables`` and in functions of them (``sin``, ``cos``, ...).
    variables : iterable of sympy.Symbol
        The small quantities.
    degree : int
        The highest total degree kept, >= 0.

    Returns
    -------
    sympy expression
        A polynomial in ``variables``.

    Raises
    ------
    ValueError
        If ``degree`` is not an integer >= 0, or ``expr`` is not a polynomial in the variables
        and in functions of them (e.g. ``1 / (1 + v)``).

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> x, v = sp.symbols("x v")
    >>> pendpaper.symbolic.taylor_polynomial(sp.cos(x) + v * sp.sin(x), [x, v], 2)
    v*x - x**2/2 + 1
    """
    degree = integer("degree", degree, low=0)
    eps = sp.Dummy("eps")
    scaled = sp.sympify(expr).xreplace({v: eps * v for v in variables})

    def polynomial(function: sp.Expr) -> sp.Expr:
        terms = []
        for order in range(degree + 1):
            terms.append(function.xreplace({eps: 0}) * eps**order / sp.factorial(order))
            function = sp.diff(function, eps)
        return sp.Add(*terms)

    functions = {f: polynomial(f) for f in scaled.atoms(sp.Function) if f.has(eps)}
    expanded = sp.expand(scaled.xreplace(functions))
    kept = []
    for term in sp.Add.make_args(expanded):
        coefficient, power = term.as_coeff_exponent(eps)
        if coefficient.has(eps) or not power.is_Integer:
            raise ValueError(f"expr must be a polynomial in the variables and functions of them, got {expr}")
        if power <= degree:
            kept.append(coefficient * eps**power)
    return sp.Add(*kept).xreplace({eps: 1})
