"""The model: a chain of pendulums on a fixed, translating or tilting pivot, and its linearized matrices.

* :class:`Chain` -- the system (masses, lengths, the pivot and its cart mass or
  hinge stiffnesses, ``g``); :class:`ChainArrays` -- a batch of chains of one
  pivot and length, one row each, as a parameter sweep builds them.
* The paper's matrices in the link angles (eqs. 40, 44-45, 77-78):
  :func:`mass_matrix`, :func:`stiffness_matrix`, :func:`angle_mass_matrix`,
  :func:`hinge_difference`.
* The same chain in horizontal positions (the coordinates in which its structure
  shows, and in which ground motion enters): :func:`mass_spring_line`,
  :func:`link_angles`, :func:`dof_masses`, :func:`horizontal_displacements`,
  :func:`relative_positions`.
"""

from .._namespace import publish
from ._chain import PIVOTS, STANDARD_GRAVITY, Chain, ChainArrays
from ._coordinates import (
    MassSpringLine,
    dof_masses,
    horizontal_displacements,
    link_angles,
    mass_spring_line,
    relative_positions,
)
from ._matrices import angle_mass_matrix, hinge_difference, mass_matrix, stiffness_matrix

__all__ = [
    "PIVOTS",
    "STANDARD_GRAVITY",
    "Chain",
    "ChainArrays",
    "MassSpringLine",
    "angle_mass_matrix",
    "dof_masses",
    "hinge_difference",
    "horizontal_displacements",
    "link_angles",
    "mass_matrix",
    "mass_spring_line",
    "relative_positions",
    "stiffness_matrix",
]

publish(__name__, __all__, globals())
