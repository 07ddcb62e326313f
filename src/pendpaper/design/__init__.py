r"""The designer's inverse problem: the link lengths that give a chain of given masses prescribed frequencies.

In bob positions a fixed or cart chain is a line of masses and springs
(:func:`pendpaper.model.mass_spring_line`): link :math:`j` is a spring :math:`s_j = g T_j / l_j`
between bobs :math:`j - 1` and :math:`j` (bob 0 the cart, or the fixed pivot), :math:`T_j = m_j + \dots + m_n`.
Its squared frequencies are the singular values squared of the bidiagonal
:math:`S^{1/2} D M^{-1/2}`, whose row :math:`j` is :math:`\sqrt{d_j}\,\bigl[-\sqrt{m_j / m_{j-1}},\ 1\bigr]` with
:math:`d_j = s_j / m_j`.  So they are the eigenvalues of :math:`D^{1/2} H D^{1/2}`, :math:`D = \operatorname{diag}(d)`,
where the tridiagonal :math:`H` depends on the masses alone:

.. math::

    H_{jj} = 1 + \frac{m_j}{m_{j-1}}, \qquad H_{j,j-1} = -\sqrt{\frac{m_j}{m_{j-1}}}
    \qquad (m_0 = \infty \text{ for a fixed pivot}).

Designing the lengths is the multiplicative inverse eigenvalue problem: a positive diagonal :math:`D`
such that :math:`D^{1/2} H D^{1/2}` has the spectrum :math:`\omega^2`.  The diagonal entries
:math:`c_j = d_j H_{jj} = s_j (1/m_{j-1} + 1/m_j)` are the *stage frequencies* (squared) of the springs
alone, and the normalized couplings :math:`\kappa_j = H_{j,j+1}^2 / (H_{jj} H_{j+1,j+1})` are fixed by the
masses.

**Realizability.**  The lengths set :math:`d` freely, so the least :math:`\omega_n / \omega_1` of any chain with
these masses is the least condition number of :math:`D^{1/2} H D^{1/2}` over positive diagonal :math:`D`,
square-rooted.  :math:`H` is tridiagonal (property A), and by Forsythe and Straus (1955) the scaling to a unit
diagonal is optimal:

.. math::

    \frac{\omega_n}{\omega_1} \ge \sqrt{\frac{1 + \rho}{1 - \rho}},

:math:`\rho` the largest eigenvalue of the zero-diagonal Jacobi matrix with off-diagonal :math:`\sqrt{\kappa_j}`,
met by the chain whose stages all have one frequency (:math:`c_j` equal).  :func:`realizability_bound` returns it:
:math:`\cot(\pi / 4n)` for equal masses on a fixed pivot (:math:`\kappa = (1/2, 1/4, \dots)` is the Jacobi matrix
of the Chebyshev polynomials :math:`T_n`, :math:`\rho = \cos(\pi / 2n)`), else computed by dqds to
:math:`8 N \varepsilon`.  For :math:`n = 2` it reads :math:`\omega_2 / \omega_1 \ge \sqrt{q} + \sqrt{1 + q}` with
:math:`q = m_2 / m_1` (fixed; met by equal lengths) or :math:`q = m_0 m_2 / (m_1 (m_0 + m_1 + m_2))` (cart), and is
also sufficient; beyond, it is necessary only (targets past a fold pass it and have no chain).  The frequencies
must also be distinct (the problem is a Jacobi matrix's).

**Multiplicity.**  The design equations :math:`e_k(D H) = e_k(\omega^2)` are multilinear in :math:`d` and have
exactly :math:`n!` complex solutions counted with multiplicity (Friedland 1977), one per assignment of
the targets to the stages when the couplings are switched off; the real positive ones are the
chains.  For :math:`n = 2` the two exchange the stage frequencies, and for a fixed pivot they are the
same two lengths swapped (:math:`c_1 = g (1 + q) / l_1`, :math:`c_2 = g (1 + q) / l_2`).  A chain of equal
links is a double root (its length Jacobian is singular: it lies on a fold, the edge of the
realizable set), so near it the lengths are determined only to about the square root of the
targets' error.

**The solution returned.**  For ``n <= PERMUTED_MAX_LINKS`` every solution is found, by a complex
homotopy from the decoupled stages.  Each real positive end is polished by damped Newton's method in
:math:`\ln d` (Jacobian :math:`\partial \ln \omega_i^2 / \partial \ln d_j = y_{ij}^2`, from the eigenvectors
:math:`y` of :math:`D^{1/2} H D^{1/2}`), its residual measured by dqds on the bidiagonal factor, which gives every
:math:`\omega^2` to :math:`8 N \varepsilon` relative however widely the stages are spread (a dense eigensolver's
error in the lowest is :math:`\varepsilon\, \omega_n^2 / \omega_1^2` relative, :math:`10^{-6}` at a spread of
:math:`10^5`); two ends within twice their Newton steps' reach are one root (a double root is reached by two
paths).  A chain is returned only if the forward solver gives back the targets to ``ACCEPT_RTOL``
(:math:`10^{-12}`).  Of the real positive ones, :func:`chain_for` returns the most nearly uniform (least
:math:`\max l / \min l`; of two equally uniform, the one with the longer top link) and :func:`solutions` all, in
that order; a path that could not be followed, or that ended on a simple root another path had reached (it
jumped), is counted lost: :func:`solutions` warns, and the refusal of :func:`chain_for` says how many.  Targets
with no real positive solution among the :math:`n!` are proven unrealizable to the accuracy of the paths.  Tested
on widely spread chains (lengths over :math:`10^5`, masses over five decades), whose every solution is confirmed
by 50-digit Newton (mpmath).

Beyond ``PERMUTED_MAX_LINKS`` links the :math:`n!` paths are too many.  Newton's method is then
continued along the straight line in :math:`\ln \omega^2` from the spectrum of a start to the targets,
and where that meets a fold Levenberg-Marquardt is run from the same start, for each start in turn:
equal links, the decoupled stages in order (top stage softest), reversed, then ``SHUFFLED_STARTS``
shuffles (a fixed seed).  The first root found is returned.  That is a search, not a proof.  Measured
on ten chains per case, masses, lengths and cart masses drawn log-uniformly from 0.2-5 (seed ``n``, fixed
chains first; so a solution exists: the targets are those chains'), it finds one for 10 of 10 fixed and 9 of
10 cart chains at 6 links, 8 and 9 at 8, 1 and 4 at 12, 0 and 1 at 16 (with the dense eigensolver's residual
that it used before, 6 fixed chains at 8 links and none at 12, the rest the same).
"""


from ._inverse import chain_for, solutions
from ._stages import realizability_bound

__all__ = [
    "chain_for",
    "realizability_bound",
    "solutions",
]
