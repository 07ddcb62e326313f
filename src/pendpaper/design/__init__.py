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

**Realizability.**  Every 2 x 2 principal block ``[[c_j, -sqrt(kappa_j c_j c_{j+1})], ...]`` has
eigenvalues in ``[omega_1^2, omega_n^2]`` (Cauchy interlacing) and an eigenvalue ratio at least
``(1 + sqrt(kappa_j)) / (1 - sqrt(kappa_j))`` (equality when ``c_j = c_{j+1}``), so

    ``omega_n / omega_1 >= max_j sqrt((1 + sqrt(kappa_j)) / (1 - sqrt(kappa_j)))``

is necessary; for ``n = 2`` it is also sufficient, and reads ``omega_2 / omega_1 >= sqrt(q) + sqrt(1 + q)``
with ``q = m_2 / m_1`` (fixed; ``1 + sqrt 2`` for equal masses, met by equal lengths) or
``q = m_0 m_2 / (m_1 (m_0 + m_1 + m_2))`` (cart).  The frequencies must also be distinct (the
problem is a Jacobi matrix's).

**Multiplicity.**  The design equations ``e_k(D H) = e_k(omega^2)`` are multilinear in ``d`` and have
exactly ``n!`` complex solutions counted with multiplicity (Friedland 1977), one per assignment of
the targets to the stages when the couplings are switched off; the real positive ones are the
chains.  For ``n = 2`` the two exchange the stage frequencies, and for a fixed pivot they are the
same two lengths swapped (``c_1 = g (1 + q) / l_1``, ``c_2 = g (1 + q) / l_2``).  A chain of equal
links is a double root (its length Jacobian is singular: it lies on a fold, the edge of the
realizable set), so near it the lengths are determined only to about the square root of the
targets' error.

**The solution returned.**  For ``n <= PERMUTED_MAX_LINKS`` every solution is found, by a complex
homotopy from the decoupled stages (:mod:`pendpaper.design._homotopy`), each real one polished by
Newton's method in ``ln d`` (Jacobian ``d ln omega_i^2 / d ln d_j = y_ij^2``, from the eigenvectors
``y`` of ``D^{1/2} H D^{1/2}``); of the real positive ones, :func:`chain_for` returns the most nearly
uniform (least ``max l / min l``; of two equally uniform, the one with the longer top link) and
:func:`solutions` all, in that order.  Targets with no real positive solution among the ``n!`` are
proven unrealizable (to the accuracy of the paths; the message says if any path was lost).

Beyond ``PERMUTED_MAX_LINKS`` links the ``n!`` paths are too many.  Newton's method is then
continued along the straight line in ``ln omega^2`` from the spectrum of a start to the targets,
and where that meets a fold Levenberg-Marquardt is run from the same start, for each start in turn:
equal links, the decoupled stages in order (top stage softest), reversed, then ``SHUFFLED_STARTS``
shuffles (a fixed seed).  The first root found is returned.  That is a search, not a proof.  Measured
on ten chains per case, masses, lengths and cart masses drawn log-uniformly from 0.2-5 (so a solution
exists: the targets are those chains'), it finds one for 10 of 10 fixed and 10 of 10 cart chains at
6 links, 6 and 10 at 8, 0 and 5 at 12, 0 and 2 at 16.
"""


from ._inverse import chain_for, realizability_bound, solutions

__all__ = [
    "chain_for",
    "realizability_bound",
    "solutions",
]
