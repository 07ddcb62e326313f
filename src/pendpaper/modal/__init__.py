"""Natural frequencies and mode shapes: a structured solver, and the paper's dense one for reference.

All frequencies are angular frequencies in rad/s, in ascending order.  The cart
chain has ``n + 1`` of them; the first is the rigid-body translation, exactly 0.

``method="dense"`` solves the paper's ``det(K - w^2 M) = 0`` with its matrices in
the link angles (eqs. 40, 44-45, 77-78): ``O(n^3)`` time, ``O(n^2)`` memory, and
the lowest modes of a long chain lose digits to rounding.  ``method="auto"`` (or
``"structured"``) works in bob positions (:mod:`pendpaper.modal._forms`):

* fixed and cart chains: the frequencies are the singular values of a bidiagonal
  matrix ``C``, computed to high relative accuracy by dqds: every one of them by
  LAPACK's ``dlasq1`` in ``O(n^2)``; the ``k`` lowest by dqds stopped as soon as
  they are known (:mod:`pendpaper._linalg.dqds`), in ``O(n k)``.  A long chain's full
  spectrum takes one pass (:func:`batch_frequencies`): dqds until its shift passes a
  cut low in the spectrum, then LAPACK's tridiagonal ``dsterf`` on the rows dqds
  leaves, where its error relative to the highest mode is small relative to each
  mode too; in about the time of ``dsterf`` alone.  Mode shapes by inverse iteration
  on the Golub-Kahan form of ``C`` (``dstein``; beyond 64 of them MRRR on ``C C^T``),
  read off the link rows, so the angles need no differencing of positions;
* tilt chains: the frequencies are the singular values of a tridiagonal ``T`` with
  ``T^T T = M^{-1/2} K M^{-1/2}``, a product of two bidiagonals built without
  cancellation (:func:`pendpaper.modal._forms.hinged_tridiagonal`), reduced to a
  bidiagonal by LAPACK's ``dgbbrd`` and solved as above: relative error about
  ``eps omega_max / omega``.  The lowest modes come from the inverse problem, the
  flexibility ``K^{-1} M`` (:func:`pendpaper.modal._forms.flexibility`), applied in
  ``O(n)``, whose largest eigenvalues they are, by Lanczos
  (:mod:`pendpaper._linalg.lanczos`): relative error about ``eps (omega_k / omega_1)^2``,
  in ``O(n k)`` time and memory; alone for the ``k <= LANCZOS_MAX_MODES`` lowest of a
  chain of at least ``LANCZOS_MIN_LINKS`` links, and in a full spectrum wherever its
  bound is the smaller.  Mode shapes by LAPACK's banded eigensolver on the
  pentadiagonal ``M^{-1/2} K M^{-1/2}``.

The five lowest frequencies of a million links take under a second on every pivot
(one thread).

Every method solves the chain in reduced units (:func:`reduced_chain`, :class:`Units`):
masses, lengths and ``g`` scaled by powers of two (exactly) to the heaviest bob,
the longest link and a ``g`` of about 10, the frequencies then scaled back by
``sqrt(g / l)``.  So bobs of ``1e308`` kg, ``g = 1e308`` or links of ``1e-300`` m
give the right frequencies; a chain whose mass, length or stiffness ratios, or
whose frequencies in rad/s, lie beyond the double range is refused with a
:class:`ValueError` naming the parameters -- never a NaN, an inf or a zero.

The modules behind it: ``_solve`` (this API and its dispatch), ``_dense`` (the
paper's method), ``_bidiagonal`` (fixed and cart chains), ``_hinged`` (tilt
chains), ``_forms`` (the factored forms they solve), ``_shapes`` (mode shapes in
the paper's coordinates), ``_units`` (reduced units: the chain rescaled by
powers of two).  The independent mpmath solver the tests compare against is
:mod:`pendpaper.testing`.
"""

from ._shapes import Modes
from ._solve import METHODS, batch_frequencies, frequency_error, modes, natural_frequencies
from ._units import Units, reduced_chain

__all__ = [
    "METHODS",
    "Modes",
    "Units",
    "batch_frequencies",
    "frequency_error",
    "modes",
    "natural_frequencies",
    "reduced_chain",
]
