"""The paper's own method, for reference: ``det(K - w^2 M) = 0`` with its matrices in the link angles."""

from __future__ import annotations

import numpy as np
import scipy.linalg

from ..model import Chain
from ._shapes import Modes, _paper_shapes, _with_rigid


def _dense(chain: Chain, count: int, vectors: bool) -> Modes:
    r"""Generalized symmetric eigenproblem ``K v = w^2 M v`` in the paper's coordinates.

    For the cart the rigid-body mode is split off exactly: conservation of
    horizontal momentum eliminates :math:`\theta_0` (a Schur complement of ``M``).
    """
    m, kmat = chain.mass_matrix(), chain.stiffness_matrix()
    rigid = chain.pivot == "cart"
    if rigid:
        m00, m0 = m[0, 0], m[0, 1:]
        m_red, k_red = m[1:, 1:] - np.outer(m0, m0) / m00, kmat[1:, 1:]
    else:
        m_red, k_red = m, kmat
    elastic = count - rigid
    lam, y = np.empty(0), np.empty((chain.n, 0))
    if elastic > 0:
        sel = (0, elastic - 1)
        try:
            if vectors:
                lam, y = scipy.linalg.eigh(k_red, m_red, subset_by_index=sel)
            else:
                lam = scipy.linalg.eigh(k_red, m_red, subset_by_index=sel, eigvals_only=True)
        except np.linalg.LinAlgError:  # M lost its positive definiteness to rounding
            raise ValueError(f"method='dense' cannot solve this chain: in the link angles its mass matrix is not "
                             f"positive definite in floating point (masses and lengths span too wide a range); "
                             f"use method='auto': {chain!r}") from None
    omega = _with_rigid(chain, np.sqrt(np.clip(lam, 0.0, None)))  # K_red is positive definite; clip rounding only
    return Modes(omega, _paper_shapes(chain, y, rigid) if vectors else np.empty((chain.ndof, 0)))
