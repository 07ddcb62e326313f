r"""Veering: following modes through a sweep by their shape, and where sorted branches nearly cross.

The natural frequencies of a sweep are usually plotted sorted, :math:`\omega_1 < \omega_2 < \ldots`
at every parameter value.  A *mode* is better followed by its shape: the modal
assurance criterion (:func:`mac`) measures how alike two shapes are, and
:func:`track_modes` links each step's modes to the previous step's by it.  Where
two sorted branches come close and turn away again -- a veering, or avoided
crossing -- the two modes exchange their shapes; :func:`veering_points` finds the
closest approach and gives the MAC evidence of the exchange.

On a fixed or translating pivot the sorted branches can never actually cross: in
horizontal positions (:mod:`pendpaper.model`) the problem is a symmetric tridiagonal
(Jacobi) matrix with non-zero off-diagonal, whose eigenvalues are always simple, so
every near-crossing is a veering.  The hinges of a tilting pivot couple each bob to
the one two links up as well: the matrix is pentadiagonal, and that argument no
longer applies.  Two eigenvalues of a real symmetric family coincide only where two
conditions hold at once (von Neumann and Wigner), so along one parameter a tilt
chain's near-crossings are still veerings unless a symmetry decouples the two modes;
the MAC evidence of :func:`veering_points` tells which.
"""


from ._veering import ModeSweep, TrackedModes, Veering, link_mode, mac, track_modes, veering_points

__all__ = [
    "ModeSweep",
    "TrackedModes",
    "Veering",
    "link_mode",
    "mac",
    "track_modes",
    "veering_points",
]
