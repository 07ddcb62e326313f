r"""The nonlinear chain: equations of motion, time integration, spectra and backbone curves.

The paper linearizes its Lagrangians (eqs. 26-28, 69-70) and studies only the
small-oscillation frequencies.  Here the Lagrangians are kept whole.

Coordinates are the paper's: the link angles :math:`\theta_1 \ldots \theta_n` from the
downward vertical (absolute angles, top link first), preceded for the cart pivot
by the cart position :math:`\theta_0` in metres.  For the tilt pivot the angle of link
1 is its absolute angle :math:`\theta'_1 = \theta_1 + \alpha` (eq. 59), which is the
paper's :math:`\theta_1` at zero tilt.  With :math:`T_j = m_j + \ldots + m_n`:

* kinetic energy :math:`T = \tfrac12 \dot q^T M(q)\, \dot q` with
  :math:`M_{ij} = l_i l_j T_{\max(i,j)} \cos(\theta_i - \theta_j)` and, for the cart,
  :math:`M_{00} = m_0 + \sum m` and :math:`M_{0j} = l_j T_j \cos\theta_j` (eqs. 23, 62);
* potential energy, zero in the hanging rest state,
  :math:`V = g \sum_j l_j T_j (1 - \cos\theta_j)` (eqs. 24, 66), plus for the tilt
  pivot the hinge springs
  :math:`\tfrac12 k_{r1} (\theta_1 - \alpha)^2 + \tfrac12 \sum_{i \ge 2} k_{ri} (\theta_i - \theta_{i-1})^2`
  (eq. 67), with the platform tilt :math:`\alpha(t)` a prescribed input (default 0:
  free vibration).

The Euler-Lagrange equations are :math:`M(q)\, \ddot q = f(q, \dot q, t)` with

* :math:`f_j = -\sum_k l_j l_k T_{\max(j,k)} \sin(\theta_j - \theta_k)\, \dot\theta_k^2
  - g l_j T_j \sin\theta_j - \partial V_{hinge} / \partial \theta_j` for the angles,
* :math:`f_0 = \sum_j l_j T_j \sin\theta_j\, \dot\theta_j^2` for the cart.

At ``q = 0`` the matrix ``M(q)`` and the Hessian of ``V`` are the paper's linear
``M`` and ``K`` (:mod:`pendpaper.model`).

The modules behind it: ``_model`` (the equations of motion and energies),
``_integration`` (:func:`simulate`, :func:`excite_modes`), ``_spectra``
(:func:`spectrum`, :func:`peak_frequencies`), ``_backbones`` (:func:`backbone`: frequency and stability
against amplitude), ``_floquet`` (:func:`floquet_multipliers`, the branch points where a multiplier pair
passes +1, classified by the half-period map, :func:`branching_family`) and ``_krein``
(:func:`krein_signatures`: which multipliers on the unit circle can collide and leave it).
"""

from ._backbones import Backbone, backbone, simple_pendulum_ratio
from ._floquet import branching_family, floquet_multipliers
from ._integration import Trajectory, excite_modes, simulate
from ._krein import krein_signatures
from ._model import energy, mass_matrix_at, stiffness_matrix_at
from ._spectra import peak_frequencies, spectrum

__all__ = [
    "Backbone",
    "Trajectory",
    "backbone",
    "branching_family",
    "energy",
    "excite_modes",
    "floquet_multipliers",
    "krein_signatures",
    "mass_matrix_at",
    "peak_frequencies",
    "simple_pendulum_ratio",
    "simulate",
    "spectrum",
    "stiffness_matrix_at",
]
