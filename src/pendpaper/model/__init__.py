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

from ._chain import Chain, ChainArrays, Pivot
from ._coordinates import horizontal_displacements

__all__ = [
    "Chain",
    "ChainArrays",
    "Pivot",
    "horizontal_displacements",
]
