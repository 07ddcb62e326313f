"""A derived expression shown as rendered math in Jupyter."""

from __future__ import annotations

import sympy as sp

from .._namespace import set_module
from .._validation import instance


@set_module("pendpaper.symbolic")
def show(lhs: str, expr: sp.Basic) -> None:
    r"""Display ``lhs = expr`` as rendered math.

    In Jupyter the equation is typeset; outside a notebook IPython prints only the object's name, and
    without IPython installed the LaTeX is printed.

    Parameters
    ----------
    lhs : str
        LaTeX for the left-hand side, such as ``r"\omega^2"``.
    expr : sympy expression or matrix
        The right-hand side, rendered by :func:`sympy.latex`.

    Raises
    ------
    TypeError
        If ``lhs`` is not a string or ``expr`` not a sympy object.

    Examples
    --------
    >>> import sympy as sp
    >>> import pendpaper.symbolic
    >>> g, l = sp.symbols("g l", positive=True)
    >>> pendpaper.symbolic.show(r"\omega^2", g / l)  # in a notebook: the typeset equation
    <IPython.core.display.Math object>
    """
    instance("lhs", lhs, str, "a string of LaTeX")
    instance("expr", expr, (sp.Basic, sp.MatrixBase), "a sympy expression or matrix")
    equation = f"{lhs} = {sp.latex(expr)}"
    try:
        from IPython.display import Math, display
    except ImportError:  # pendpaper[symbolic] without IPython: the LaTeX as text
        print(equation)
        return
    display(Math(equation))
