"""The stages of a mass-spring line: the coupling matrix, its spectrum to high relative accuracy, the least spread.

A fixed or cart chain in bob positions is a line of masses and springs (:mod:`pendpaper.design`): its squared
frequencies are the eigenvalues of ``D^{1/2} H D^{1/2}``, ``D = diag(d)``, ``d_j = s_j / m_j``, and ``H`` depends on
the mass ratios ``r_j = m_j / m_{j-1}`` alone (``r_1 = 0`` on a fixed pivot).  ``D^{1/2} H D^{1/2} = B^T B`` (fixed)
or ``B B^T`` less its zero (cart) for the upper bidiagonal ``B`` whose Golub-Kahan path is
``sqrt(d_1 r_1), sqrt(d_1), sqrt(d_2 r_2), sqrt(d_2), ...`` (the fixed pivot's leading zero dropped), so dqds
gives every squared frequency to high relative accuracy, however widely the stages are spread.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._linalg.lapack import bidiagonal_singular_values
from .._namespace import set_module
from .._validation import positive, positive_array

Array = NDArray[np.float64]


def mass_ratios(masses: ArrayLike, *, cart_mass: float | None = None) -> Array:
    """``r_j = m_j / m_{j-1}``, top first, with ``m_0`` the cart's mass, or ``r_1 = 0`` for a fixed pivot."""
    masses = positive_array("masses", masses)
    cart_mass = None if cart_mass is None else positive("cart_mass", cart_mass)
    above = np.concatenate(([np.inf if cart_mass is None else cart_mass], masses[:-1]))
    return masses / above


def coupling_matrix(masses: ArrayLike, *, cart_mass: float | None = None) -> Array:
    """``H``: the tridiagonal matrix of the masses alone whose ``D^{1/2} H D^{1/2}`` has the spectrum ``omega^2``.

    Parameters
    ----------
    masses : array_like, shape (n,)
        Bob masses, top first, kg.
    cart_mass : float, optional
        The cart's mass (a cart pivot); None for a fixed pivot (``m_0 = inf``).

    Returns
    -------
    ndarray, shape (n, n)
        ``H_jj = 1 + m_j / m_{j-1}``, ``H_{j,j-1} = H_{j-1,j} = -sqrt(m_j / m_{j-1})``.

    Examples
    --------
    >>> from pendpaper.design._stages import coupling_matrix
    >>> coupling_matrix([1.0, 1.0]).round(4)
    array([[ 1., -1.],
           [-1.,  2.]])
    """
    ratio = mass_ratios(masses, cart_mass=cart_mass)
    off = -np.sqrt(ratio[1:])
    return np.diag(1.0 + ratio) + np.diag(off, 1) + np.diag(off, -1)


def squared_frequencies(ratios: Array, y: Array) -> Array:
    """The eigenvalues, ascending, of ``D^{1/2} H D^{1/2}`` for ``ln d = y`` (rows of ``y``: several at once).

    The singular values of the bidiagonal of the module's docstring, squared, by LAPACK's dqds (``dlasq1``):
    each to a relative error of at most ``8 N eps`` (twice :func:`pendpaper._linalg.dqds.relative_error_bound`,
    ``N`` the bidiagonal's order: ``n``, or ``n + 1`` on a cart), whatever the spread.
    """
    y = np.atleast_2d(y)
    root = np.exp(y / 2)
    path = np.stack((root * np.sqrt(ratios), root), axis=-1).reshape(y.shape[0], -1)
    cart = ratios[0] > 0
    path = np.concatenate((path, np.zeros((y.shape[0], 1))), axis=1) if cart else path[:, 1:]
    values = bidiagonal_singular_values(path[:, 0::2], path[:, 1::2])[:, int(cart):] ** 2
    return values[0] if values.shape[0] == 1 else values


@set_module("pendpaper.design")
def realizability_bound(masses: ArrayLike, *, cart_mass: float | None = None) -> float:
    r"""The least :math:`\omega_n / \omega_1` of any chain with these bob masses: the exact minimum over all lengths.

    The lengths set the stage constants :math:`d_j = g T_j / (m_j l_j)` (any positive :math:`d`), and the squared
    frequencies are the eigenvalues of :math:`D^{1/2} H D^{1/2}` (:mod:`pendpaper.design`).  :math:`H` is
    tridiagonal, so it has Young's property A, and by Forsythe and Straus (1955) the diagonal scaling that gives it
    a unit diagonal minimizes its condition number: the least :math:`\omega_n^2 / \omega_1^2` is
    :math:`(1 + \rho) / (1 - \rho)`, :math:`\rho` the largest eigenvalue of the zero-diagonal Jacobi matrix with
    off-diagonal :math:`\sqrt{\kappa_j}`, :math:`\kappa_j = H_{j,j+1}^2 / (H_{jj} H_{j+1,j+1})`.  It is attained
    at :math:`d_j = 1 / H_{jj}`: the chain whose stages :math:`c_j = d_j H_{jj}` all have one frequency (for
    :math:`n = 2` and equal masses, equal links).  The design chapter derives it (:ref:`sens-design`).

    For equal masses on a fixed pivot :math:`\kappa = (1/2, 1/4, \dots, 1/4)`, the Jacobi matrix of the Chebyshev
    polynomials :math:`T_n`, so :math:`\rho = \cos(\pi / 2n)` and the bound is :math:`\cot(\pi / 4n)`
    (:math:`1 + \sqrt 2`, :math:`2 + \sqrt 3`, 5.0273, 6.3138 for :math:`n = 2, \dots, 5`), returned in that closed
    form.  Otherwise it is computed as the frequency ratio of that chain of equal stage frequencies, by LAPACK's
    dqds: each frequency to :math:`4 N \varepsilon` relative, so the bound to :math:`8 N \varepsilon`
    (:math:`N = n`, or :math:`n + 1` on a cart), whatever the masses' spread.

    Parameters
    ----------
    masses : array_like, shape (n,)
        Bob masses, top first, kg.
    cart_mass : float, optional
        The cart's mass (a cart pivot); None for a fixed pivot.

    Returns
    -------
    float
        The least :math:`\omega_n / \omega_1` over all positive lengths (1 for one link).

    Examples
    --------
    >>> import math
    >>> import pendpaper as pp
    >>> round(pp.design.realizability_bound([1.0, 1.0, 1.0]), 9) == round(2 + math.sqrt(3), 9)
    True
    >>> round(pp.design.realizability_bound([2.0, 0.5]), 12) == round(0.5 + math.sqrt(1.25), 12)
    True
    """
    ratios = mass_ratios(masses, cart_mass=cart_mass)
    n = ratios.size
    if n == 1:
        return 1.0
    if cart_mass is None and np.all(ratios[1:] == 1.0):
        return 1.0 / math.tan(math.pi / (4 * n))
    lam = squared_frequencies(ratios, -np.log1p(ratios))
    return float(np.sqrt(lam[-1] / lam[0]))
