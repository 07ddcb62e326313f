"""A derived expression shown as rendered math in Jupyter."""

from __future__ import annotations

import sympy as sp

from .._namespace import set_module
from .._validation import instance


@set_module("pendpaper.symbolic")
def show(lhs: str, expr: sp.Basic) -> None:
    r"""Display ``lhs = expr`` as rendered math (in Jupyter; elsewhere IPython prints it as text).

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
    >>> pendpaper.symbolic.show(r"\omega^2", g / l)  # doctest: +SKIP
    """
    from IPython.display import Math, display

    instance("lhs", lhs, str, "a string of LaTeX")
    instance("expr", expr, (sp.Basic, sp.MatrixBase), "a sympy expression or matrix")
    display(Math(f"{lhs} = {sp.latex(expr)}"))
