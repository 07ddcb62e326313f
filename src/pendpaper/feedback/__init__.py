r"""Control from the cart: controllability, the LQR that balances a chain on its cart, and active damping.

The paper's Section 8 asks for "control strategies for stabilization".  Here the pivot is the paper's cart,
and the horizontal force on it is the input.  :func:`controllable` says whether that force reaches every mode
of the chain, hanging or upright (it always does); :func:`lqr` designs the
linear-quadratic regulator with python-control (``control.ss``, ``control.lqr``) and closes the loop on the
full nonlinear chain (:meth:`Controller.simulate`, :func:`pendpaper.nonlinear.simulate` with ``force=``);
:func:`active_damping` is what detectors do to their hanging suspensions: velocity feedback on the top stage,
every mode's Q against the gain, and the price in sensor noise at the bottom bob.

The state is the paper's coordinates then their rates: the cart's position :math:`\theta_0` (m), each link's angle
from the vertical (rad; upright, from the upward vertical, positive on the side of ``+x``).  python-control
(the ``control`` extra: ``pip install "pendpaper[control]"``) is imported when first needed.
"""

from ._damping import ActiveDamping, active_damping
from ._lqr import ClosedLoop, Controllability, Controller, controllable, lqr

__all__ = [
    "ActiveDamping",
    "ClosedLoop",
    "Controllability",
    "Controller",
    "active_damping",
    "controllable",
    "lqr",
]
