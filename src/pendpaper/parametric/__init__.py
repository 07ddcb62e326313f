r"""The chain on a vertically driven pivot: Floquet stability, Kapitza's window, Ince-Strutt charts.

The paper's Section 8 asks for "the stability of the pendulum systems under different motion conditions".
Here the pivot moves vertically, ``y0(t) = a cos(Omega t)``: in the pivot's frame gravity becomes
``g + y0''(t)``, and the linearized chain about the hanging state (or the upright one, every link above
the pivot) is :math:`M \ddot\theta + (K_h + s (1 + \ddot y_0 / g) K_g)\, \theta = 0`, a linear system with the
drive's period
(``K_g`` gravity's stiffness, ``K_h`` the hinge springs, ``s = +1`` hanging, ``-1`` upright).  Its Floquet
multipliers (:func:`multipliers`) decide its stability; :func:`upright_window` finds the drive frequencies
that hold the chain upright (Stephenson 1908, Kapitza 1951, Acheson 1993), and :func:`chart` draws the
Ince-Strutt chart of stability over amplitude and frequency, with the resonance tongues that perturbation
theory predicts (:class:`Chart`).  The nonlinear chain under the same drive is
:func:`pendpaper.nonlinear.simulate` with ``lift=``.

The modules behind it: ``_system`` (the linearized parts, the cart eliminated, in the congruent form the
solvers use), ``_floquet`` (the half-period map of a symplectic integrator; Hill's method), ``_window``
(:func:`multipliers`, :func:`upright_window`) and ``_chart`` (:func:`chart`, :class:`Chart`).
"""

from ._chart import Chart, chart
from ._window import multipliers, upright_window

__all__ = [
    "Chart",
    "chart",
    "multipliers",
    "upright_window",
]
