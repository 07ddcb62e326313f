r"""Parameter studies: vary one parameter of a chain, or add links above / below; and the exact slopes.

:func:`vary` sweeps a parameter (:func:`chain_at` gives the chain at one of its points), :func:`grow` adds links
below or above; :func:`derivative` gives the exact slope :math:`\partial \omega_k / \partial p` of every
mode at a point, from the modes (Rayleigh / Fox-Kapoor; within a cluster of frequencies closer than
:data:`CLUSTER_RTOL` the one-sided slopes of the projected problem), and :func:`sensitivity` the matrix
:math:`\partial \ln \omega_k / \partial \ln p_j` over every parameter of a chain.

``parameter`` names what is varied (:data:`PARAMETERS`):

================  ==========================================================
``"mass"``        bob mass :math:`m_k` of link ``link`` (1-based), kg
``"length"``      link length :math:`l_k`, m
``"stiffness"``   hinge stiffness :math:`k_{rk}` (tilt pivot), N m/rad
``"cart_mass"``   cart mass :math:`m_0` (cart pivot), kg
``"mass_scale"``  every mass (bobs and cart) multiplied by the value
``"g"``           gravitational acceleration, m/s²
================  ==========================================================
"""


from ._parameters import PARAMETERS
from ._sensitivity import CLUSTER_RTOL, Sensitivity, derivative, sensitivity
from ._vary import Extremum, chain_at, extremum, grow, vary

__all__ = [
    "CLUSTER_RTOL",
    "PARAMETERS",
    "Extremum",
    "Sensitivity",
    "chain_at",
    "derivative",
    "extremum",
    "grow",
    "sensitivity",
    "vary",
]
