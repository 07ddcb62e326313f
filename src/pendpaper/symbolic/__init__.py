"""Symbolic derivations (sympy) of the paper's Sects. 2-5: from positions to ``M`` and ``K``.

``import pendpaper.symbolic`` loads sympy; ``import pendpaper`` does not.

>>> from pendpaper.symbolic import linearized_matrices
>>> M, K, sym = linearized_matrices("tilt", 1)
>>> K
Matrix([[g*l_1*m_1 + k_r1]])
"""

from .lagrange import (
    equations_of_motion,
    euler_lagrange,
    gravitational_energy,
    hinge_bending,
    hinge_energy,
    kinetic_energy,
    lagrangian,
    linearized_equations,
    linearized_forcing,
    linearized_matrices,
    pivot_position,
    positions,
    potential_energy,
    quadratic_lagrangian,
    time_derivative,
    velocities,
)
from .series import taylor_polynomial
from .symbols import ChainSymbols, chain_symbols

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
    "pivot_position",
    "positions",
    "potential_energy",
    "quadratic_lagrangian",
    "taylor_polynomial",
    "time_derivative",
    "velocities",
]
