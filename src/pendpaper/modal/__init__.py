r"""Natural frequencies and mode shapes: a structured solver, and the paper's dense one for reference.

All frequencies are angular frequencies in rad/s, in ascending order.  The cart
chain has :math:`n + 1` of them; the first is the rigid-body translation, exactly 0.

``method="dense"`` solves the paper's :math:`\det(K - \omega^2 M) = 0` with its matrices in
the link angles (eqs. 40, 44-45, 77-78): :math:`O(n^3)` time, :math:`O(n^2)` memory, and
the lowest modes of a long chain lose digits to rounding.  ``method="auto"`` (or
``"structured"``) works in bob positions, in factored forms of the matrices:

* fixed and cart chains: the frequencies are the singular values of a bidiagonal
  matrix :math:`C`, computed to high relative accuracy by dqds: every one of them by
  LAPACK's ``dlasq1`` in :math:`O(n^2)`; the :math:`k` lowest by dqds stopped as soon as
  they are known, in :math:`O(n k)`.  A long chain's full
  spectrum takes one pass (:func:`batch_frequencies`): dqds until its shift passes a
  cut low in the spectrum, then LAPACK's tridiagonal ``dsterf`` on the rows dqds
  leaves, where its error relative to the highest mode is small relative to each
  mode too; in about the time of ``dsterf`` alone.  Mode shapes by inverse iteration
  on the Golub-Kahan form of :math:`C` (``dstein``; beyond 64 of them MRRR on :math:`C C^T`),
  read off the link rows, so the angles need no differencing of positions;
* tilt chains: the frequencies are the singular values of a tridiagonal :math:`T` with
  :math:`T^T T = M^{-1/2} K M^{-1/2}`, a product of two bidiagonals built without
  cancellation, reduced to a
  bidiagonal by LAPACK's ``dgbbrd`` and solved as above: relative error about
  :math:`\varepsilon\, \omega_{max} / \omega`.  The lowest modes come from the inverse problem, the
  flexibility :math:`K^{-1} M`, applied in
  :math:`O(n)`, whose largest eigenvalues they are, by Lanczos: relative error about
  :math:`\varepsilon\, (\omega_k / \omega_1)^2`,
  in :math:`O(n k)` time and memory; alone for a few lowest modes of a chain of
  thousands of links, and in a full spectrum wherever its
  bound is the smaller.  Mode shapes by LAPACK's banded eigensolver on the
  pentadiagonal :math:`M^{-1/2} K M^{-1/2}`.

The five lowest frequencies of a million links take under a second on every pivot
(one thread).  The numerical kernels are private; the book's performance chapter times them and the API's
internals page documents them.

Every method solves the chain in reduced units (:func:`reduced_chain`, :class:`Units`):
masses, lengths and :math:`g` scaled by powers of two (exactly) to the heaviest bob,
the longest link and a :math:`g` of about 10, the frequencies then scaled back by
:math:`\sqrt{g / l}`.  So bobs of :math:`10^{308}` kg, :math:`g = 10^{308}` or links of :math:`10^{-300}` m
give the right frequencies; a chain whose mass, length or stiffness ratios, or
whose frequencies in rad/s, lie beyond the double range is refused with a
:class:`ValueError` naming the parameters -- never a NaN, an inf or a zero.

The independent mpmath solver to compare against is :mod:`pendpaper.testing`.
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
