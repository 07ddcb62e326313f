"""Symbolic derivations (sympy) of the paper's Sects. 2-5: from positions to ``M`` and ``K``.

``import pendpaper.symbolic`` loads sympy; ``import pendpaper`` does not.

The steps of a derivation the book shows one by one (the pivot's position, a total time derivative, the
gravitational and hinge parts of the potential, the linearized forcing, a Taylor polynomial) are in the
private ``_lagrange`` and ``_series``; the paper's printed equations, transcribed, in ``_printed``; the ledger
that compares them with the derived ones in ``_ledger``; the same derivation by
:mod:`sympy.physics.mechanics` in ``_mechanics``.

>>> from pendpaper.symbolic import linearized_matrices
>>> M, K, sym = linearized_matrices("tilt", 1)
>>> K
Matrix([[g*l_1*m_1 + k_r1]])
"""

from .._namespace import require

require("sympy", "pendpaper.symbolic", "symbolic")

from ._lagrange import (  # noqa: E402  (after the guard)
    equations_of_motion,
    euler_lagrange,
    kinetic_energy,
    lagrangian,
    linearized_equations,
    linearized_matrices,
    positions,
    potential_energy,
    quadratic_lagrangian,
    velocities,
)
from ._symbols import ChainSymbols, chain_symbols  # noqa: E402

__all__ = [
    "ChainSymbols",
    "chain_symbols",
    "equations_of_motion",
    "euler_lagrange",
    "kinetic_energy",
    "lagrangian",
    "linearized_equations",
    "linearized_matrices",
    "positions",
    "potential_energy",
    "quadratic_lagrangian",
    "velocities",
]
