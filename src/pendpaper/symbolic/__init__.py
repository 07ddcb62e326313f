"""Symbolic derivations (sympy) of the paper's Sects. 2-5: from positions to :math:`M` and :math:`K`.

``import pendpaper.symbolic`` loads sympy; ``import pendpaper`` does not.

The derivation's steps, each a function: the pivot's and the bobs' positions and velocities
(:func:`pivot_position`, :func:`positions`, :func:`velocities`, by :func:`time_derivative`), the energies
(:func:`kinetic_energy`, :func:`gravitational_energy`, :func:`hinge_bending`, :func:`hinge_energy`,
:func:`potential_energy`), the Lagrangian and its equations of motion (:func:`lagrangian`,
:func:`euler_lagrange`, :func:`equations_of_motion`), the small-angle step (:func:`taylor_polynomial`,
:func:`quadratic_lagrangian`, :func:`linearized_equations`) and the matrices (:func:`linearized_matrices`,
:func:`linearized_forcing`); the same matrices by :mod:`sympy.physics.mechanics` (:func:`mechanics_matrices`);
:func:`show` displays a result as rendered math.

>>> import pendpaper.symbolic
>>> M, K, symbols = pendpaper.symbolic.linearized_matrices("tilt", 1)
>>> K
Matrix([[g*l_1*m_1 + k_r1]])
"""

from .._namespace import require

require("sympy", "pendpaper.symbolic", "symbolic")

from ._display import show  # noqa: E402  (after the guard)
from ._kinematics import euler_lagrange, pivot_position, positions, time_derivative, velocities  # noqa: E402
from ._lagrange import (  # noqa: E402
    equations_of_motion,
    gravitational_energy,
    hinge_bending,
    hinge_energy,
    kinetic_energy,
    lagrangian,
    linearized_equations,
    linearized_forcing,
    linearized_matrices,
    potential_energy,
    quadratic_lagrangian,
)
from ._mechanics import mechanics_matrices  # noqa: E402
from ._series import taylor_polynomial  # noqa: E402
from ._symbols import ChainSymbols, chain_symbols  # noqa: E402

__all__ = [
    "ChainSymbols",
    "chain_symbols",
    "equations_of_motion",
    "euler_lagrange",
    "gravitational_energy",
    "hinge_bending",
    "hinge_energy",
    "kinetic_energy",
    "lagrangian",
    "linearized_equations",
    "linearized_forcing",
    "linearized_matrices",
    "mechanics_matrices",
    "pivot_position",
    "positions",
    "potential_energy",
    "quadratic_lagrangian",
    "show",
    "taylor_polynomial",
    "time_derivative",
    "velocities",
]
