"""Krein signatures of Floquet multipliers: which pairs on the unit circle can collide and leave it.

The monodromy matrix ``Phi`` of a periodic motion of a Hamiltonian system preserves the symplectic form
``omega(a, b) = a^T Omega b`` (``Phi^T Omega Phi = Omega``).  An eigenvector ``xi`` of a multiplier on the
unit circle (not +-1) has the *Krein signature* ``sign Im(xi^H Omega xi)``, +1 or -1; the conjugate
multiplier has the opposite one.  Two multipliers on the circle (same half-plane) of the same signature
pass through each other when they meet; two of opposite signatures can meet and leave the circle as a
complex quadruple ``lambda, conj(lambda), 1/lambda, 1/conj(lambda)`` (a *Krein collision*, or
Hamiltonian-Hopf bifurcation): the motion becomes unstable without a multiplier passing +1 or -1.
The convention: the oscillator ``H = (p^2 + w^2 q^2) / 2`` (``Omega = [[0, 1], [-1, 0]]`` in ``(q, p)``) has
signature +1 at its multiplier ``exp(+i w T)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import positive, real_array

KREIN_TOL = 1e-6
"""A multiplier is on the unit circle when ``| |lambda| - 1 | <= KREIN_TOL`` (as for stability)."""


def _square(name: str, value: ArrayLike) -> NDArray[np.float64]:
    arr = real_array(name, value, what="a real square matrix of even size")
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1] or arr.shape[0] % 2:
        raise ValueError(f"{name} must be a real square matrix of even size, got shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


@set_module("pendpaper.nonlinear")
def krein_signatures(
    monodromy: ArrayLike, form: ArrayLike, *, tol: float = KREIN_TOL
) -> tuple[NDArray[np.complex128], NDArray[np.int8]]:
    r"""Eigenvalues of a symplectic matrix and the Krein signature of each.

    Parameters
    ----------
    monodromy : array_like, shape (2m, 2m)
        A real matrix with ``monodromy.T @ form @ monodromy == form`` (to 1e-6 relative).
    form : array_like, shape (2m, 2m)
        The symplectic form: real, antisymmetric, invertible.
    tol : float
        A multiplier is on the unit circle when its modulus is within ``tol`` of 1 (> 0).

    Returns
    -------
    multipliers : ndarray of complex, shape (2m,)
        Largest modulus first, then by decreasing imaginary part.
    signatures : ndarray of int, shape (2m,)
        +1 or -1 on the unit circle, 0 off it or at +-1 (where a real eigenvector carries none).

    Raises
    ------
    ValueError
        When the matrices have the wrong shape, ``form`` is not antisymmetric and invertible, or
        ``monodromy`` does not preserve it.

    Examples
    --------
    Two oscillators over 1 s, of frequencies 1 and 2 rad/s, the second of negative energy
    (:math:`H = \tfrac12 (p_1^2 + q_1^2) - \tfrac12 (p_2^2 + 4 q_2^2)`):

    >>> import numpy as np
    >>> from scipy.linalg import expm
    >>> from pendpaper.nonlinear import krein_signatures
    >>> J = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.eye(2), np.zeros((2, 2))]])
    >>> H = np.diag([1.0, -4.0, 1.0, -1.0])
    >>> lam, sig = krein_signatures(expm(J @ H), J)
    >>> np.round(np.angle(lam), 3), sig
    (array([ 2.,  1., -1., -2.]), array([-1,  1, -1,  1], dtype=int8))
    """
    mono, omega, tol = _square("monodromy", monodromy), _square("form", form), positive("tol", tol)
    if omega.shape != mono.shape:
        raise ValueError(f"form must have the shape of monodromy {mono.shape}, got {omega.shape}")
    scale = np.abs(omega).max(initial=0.0)
    if np.abs(omega + omega.T).max() > 1e-12 * scale or np.linalg.cond(omega) > 1e12:
        raise ValueError("form must be antisymmetric and invertible (a symplectic form)")
    if np.abs(mono.T @ omega @ mono - omega).max() > 1e-6 * scale * max(1.0, np.abs(mono).max() ** 2):
        raise ValueError("monodromy must preserve form (monodromy.T @ form @ monodromy == form)")
    lam, vec = np.linalg.eig(mono)
    return _signed(lam, vec, omega, tol)


def _signed(
    lam: NDArray[np.complex128], vec: NDArray[np.complex128], omega: NDArray[np.float64], tol: float
) -> tuple[NDArray[np.complex128], NDArray[np.int8]]:
    """Sort the eigenpairs and sign each eigenvector on the unit circle (:func:`krein_signatures`)."""
    order = np.lexsort((-lam.imag, -np.round(np.abs(lam), 12)))
    lam, vec = lam[order], vec[:, order]
    krein = np.einsum("ik,ij,jk->k", vec.conj(), omega, vec).imag / np.einsum("ik,ik->k", vec.conj(), vec).real
    on = (np.abs(np.abs(lam) - 1.0) <= tol) & (np.abs(lam.imag) > tol)
    return lam, np.where(on, np.sign(krein), 0).astype(np.int8)


def krein_gap(multipliers: ArrayLike, signatures: ArrayLike) -> float:
    """Half the smallest distance between two multipliers that can collide off +-1 and leave the circle.

    Those are two multipliers on the unit circle in the same half-plane with opposite Krein signatures
    (from :func:`krein_signatures`); ``inf`` when there is no such pair.  (A multiplier and its conjugate
    meet only at +-1, which the distance to +-1 watches.)
    """
    lam, sig = np.asarray(multipliers, dtype=complex), np.asarray(signatures)
    i, j = np.triu_indices(lam.size, 1)
    pair = (sig[i] * sig[j] < 0) & (lam[i].imag * lam[j].imag > 0)
    return float(0.5 * np.abs(lam[i] - lam[j])[pair].min(initial=np.inf))


def _krein_order(multipliers: NDArray[np.complex128], signatures: NDArray[np.int8]) -> tuple[int, ...]:
    """The signatures of the multipliers on the unit circle in the upper half-plane, in the order of their angles.

    Two multipliers of opposite signatures change places in it only by meeting: where they meet they leave
    the circle (a Krein collision), unless their coupling vanishes there too, which a one-parameter family
    meets only by exception.  So an order changed between two orbits, with the same signatures on the circle,
    brackets a Krein band, however narrow.
    """
    up = (signatures != 0) & (multipliers.imag > 0)
    return tuple(int(s) for s in signatures[up][np.argsort(np.angle(multipliers[up]))])


def _half_period_spectrum(
    basis: NDArray[np.float64], half_map: NDArray[np.float64], monodromy: NDArray[np.float64],
    form: NDArray[np.float64],
) -> tuple[NDArray[np.complex128], NDArray[np.int8], float, tuple[int, ...]]:
    """Multipliers and signatures of a symmetric orbit on the quotient ``basis``, and the :func:`krein_gap` and the
    :func:`_krein_order` of its half-period map ``-half_map``: multipliers ``mu`` and ``-mu`` of that map square to
    the same multiplier but cannot collide, so the gap and the order are the half-period map's."""
    omega = basis.T @ form @ basis
    lam, sig = _signed(*np.linalg.eig(basis.T @ monodromy @ basis), omega, KREIN_TOL)
    mu, sig_mu = _signed(*np.linalg.eig(-basis.T @ half_map @ basis), omega, KREIN_TOL)
    return lam, sig, krein_gap(mu, sig_mu), _krein_order(mu, sig_mu)
