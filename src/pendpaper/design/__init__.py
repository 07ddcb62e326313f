"""The designer's inverse problem: the link lengths that give a chain of given masses prescribed frequencies.

In bob positions a fixed or cart chain is a line of masses and springs
(:func:`pendpaper.model.mass_spring_line`): link ``j`` is a spring ``s_j = g T_j / l_j``
between bobs ``j - 1`` and ``j`` (bob 0 the cart, or the fixed pivot), ``T_j = m_j + ... + m_n``.
Its squared frequencies are the singular values squared of the bidiagonal
``S^{1/2} D M^{-1/2}``, whose row ``j`` is ``sqrt(d_j) [-sqrt(m_j / m_{j-1}), 1]`` with
``d_j = s_j / m_j``.  So they are the eigenvalues of ``D^{1/2} H D^{1/2}``, ``D = diag(d)``,
where the tridiagonal ``H`` depends on the masses alone:

    ``H_jj = 1 + m_j / m_{j-1}``,  ``H_{j,j-1} = -sqrt(m_j / m_{j-1})``  (``m_0 = inf`` for a fixed pivot).

Designing the lengths is the multiplicative inverse eigenvalue problem: a positive diagonal ``D``
such that ``D^{1/2} H D^{1/2}`` has the spectrum ``omega^2``.  The diagonal entries
``c_j = d_j H_jj = s_j (1/m_{j-1} + 1/m_j)`` are the *stage frequencies* (squared) of the springs
alone, and the normalized couplings ``kappa_j = H_{j,j+1}^2 / (H_jj H_{j+1,j+1})`` are fixed by the
masses.

**Realizability.**  The lengths set ``d`` freely, so the least ``omega_n / omega_1`` of any chain with these
masses is the least condition number of ``D^{1/2} H D^{1/2}`` over positive diagonal ``D``, square-rooted.  ``H`` is
tridiagonal (property A), and by Forsythe and Straus (1955) the scaling to a unit diagonal is optimal:

    ``omega_n / omega_1 >= sqrt((1 + rho) / (1 - rho))``,  ``rho`` the largest eigenvalue of the zero-diagonal
    Jacobi matrix with off-diagonal ``sqrt(kappa_j)``,

met by the chain whose stages all have one frequency (``c_j`` equal).  :func:`realizability_bound` returns it:
``cot(pi / (4 n))`` for equal masses on a fixed pivot (``kappa = (1/2, 1/4, ...)`` is the Jacobi matrix of the
Chebyshev polynomials ``T_n``, ``rho = cos(pi / (2 n))``), else computed by dqds to ``8 N eps``.  For ``n = 2`` it
reads ``omega_2 / omega_1 >= sqrt(q) + sqrt(1 + q)`` with ``q = m_2 / m_1`` (fixed; met by equal lengths) or
``q = m_0 m_2 / (m_1 (m_0 + m_1 + m_2))`` (cart), and is also sufficient; beyond, it is necessary only (targets
past a fold pass it and have no chain).  The frequencies must also be distinct (the problem is a Jacobi matrix's).

**Multiplicity.**  The design equations ``e_k(D H) = e_k(omega^2)`` are multilinear in ``d`` and have
exactly ``n!`` complex solutions counted with multiplicity (Friedland 1977), one per assignment of
the targets to the stages when the couplings are switched off; the real positive ones are the
chains.  For ``n = 2`` the two exchange the stage frequencies, and for a fixed pivot they are the
same two lengths swapped (``c_1 = g (1 + q) / l_1``, ``c_2 = g (1 + q) / l_2``).  A chain of equal
links is a double root (its length Jacobian is singular: it lies on a fold, the edge of the
realizable set), so near it the lengths are determined only to about the square root of the
targets' error.

**The solution returned.**  For ``n <= PERMUTED_MAX_LINKS`` every solution is found, by a complex
homotopy from the decoupled stages (:mod:`pendpaper.design._homotopy`).  Each real positive end is polished by
damped Newton's method in ``ln d`` (Jacobian ``d ln omega_i^2 / d ln d_j = y_ij^2``, from the eigenvectors ``y``
of ``D^{1/2} H D^{1/2}``), its residual measured by dqds on the bidiagonal factor, which gives every
``omega^2`` to ``8 N eps`` relative however widely the stages are spread (a dense eigensolver's error in the
lowest is ``eps omega_n^2 / omega_1^2`` relative, 1e-6 at a spread of 1e5); two ends within twice their Newton
steps' reach are one root (a double root is reached by two paths).  A chain is returned only if the forward
solver gives back the targets to ``ACCEPT_RTOL`` (1e-12).  Of the real positive ones, :func:`chain_for`
returns the most nearly uniform (least ``max l / min l``; of two equally uniform, the one with the longer top
link) and :func:`solutions` all, in that order; a path that could not be followed, or that ended on a simple
root another path had reached (it jumped), is counted lost: :func:`solutions` warns, and the refusal of
:func:`chain_for` says how many.  Targets with no real positive solution among the ``n!`` are proven
unrealizable to the accuracy of the paths.  Tested on widely spread chains (lengths over 1e5, masses over five
decades), whose every solution is confirmed by 50-digit Newton (mpmath).

Beyond ``PERMUTED_MAX_LINKS`` links the ``n!`` paths are too many.  Newton's method is then
continued along the straight line in ``ln omega^2`` from the spectrum of a start to the targets,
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
