r"""The residual :math:`f - Z u` of the chain's dynamic stiffness in double-double arithmetic, element by element.

A hinge far stiffer than gravity bends by a tiny fraction of the link angles it
joins: the bend :math:`\theta_j - \theta_{j-1}` of a nearly rigidly turning chain is
formed by cancellation, and in double precision its rounding, :math:`\epsilon \theta`, times
the stiffness :math:`k_r` leaks into the soft, gravity-held motion as :math:`\epsilon k_r / (g T l)`
(relative).  The banded LU of :mod:`pendpaper.response._dynamics` is one such
double-precision evaluation, so :func:`residual` re-evaluates the forces of a
computed response with every operation error-free or compensated (Dekker's
TwoSum and TwoProduct: unevaluated sums ``hi + lo`` of two doubles, about 32
digits, on every platform) -- the link stretches :math:`u_j - u_{j-1}`, the angles
:math:`\theta_j = \text{stretch} / l_j`, the bends, the hinge torques and their sums on every
bob -- and iterative refinement (:math:`x \leftarrow x + Z^{-1} r`, the correction solved in
double) then carries the response to double precision, however stiff the hinges.
The sums are the plain ("sloppy") double-double addition, whose error is about
:math:`\epsilon^2` times the terms' size: the residual's, relative to the forces it balances.
Dekker's splitting overflows above :math:`\sim 10^{300} / 2^{27}`; a residual that overflows is
not used (:func:`pendpaper.response._dynamics.refined`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

_SPLIT = 134217729.0  # 2**27 + 1: Dekker's splitting of a double into two 26-bit halves


class DD(NamedTuple):
    """A real double-double ``hi + lo`` (``|lo| <= ulp(hi) / 2``), elementwise over arrays."""

    hi: NDArray[np.float64]
    lo: NDArray[np.float64]


def _two_sum(a: NDArray[np.float64], b: NDArray[np.float64]) -> DD:
    s = a + b
    v = s - a
    return DD(s, (a - (s - v)) + (b - v))


def _split(a: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    c = _SPLIT * a
    hi = c - (c - a)
    return hi, a - hi


def _two_product(a: NDArray[np.float64], b: NDArray[np.float64]) -> DD:
    p = a * b
    ah, al = _split(a)
    bh, bl = _split(b)
    return DD(p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)


def _renormalized(hi: NDArray[np.float64], lo: NDArray[np.float64]) -> DD:
    s = hi + lo
    return DD(s, lo - (s - hi))


def add(x: DD, y: DD) -> DD:
    """``x + y``."""
    s = _two_sum(x.hi, y.hi)
    return _renormalized(s.hi, s.lo + (x.lo + y.lo))


def negative(x: DD) -> DD:
    """``-x`` (exact)."""
    return DD(-x.hi, -x.lo)


def times(x: DD, b: NDArray[np.float64]) -> DD:
    """``x b`` for a double ``b``."""
    p = _two_product(x.hi, b)
    return _renormalized(p.hi, p.lo + x.lo * b)


def over(x: DD, b: NDArray[np.float64]) -> DD:
    """``x / b`` for a double ``b``."""
    q = x.hi / b
    r = add(x, negative(_two_product(q, b)))
    return _renormalized(q, (r.hi + r.lo) / b)


class Complex(NamedTuple):
    """A complex double-double, its real and imaginary parts apart."""

    re: DD
    im: DD


def exact(z: NDArray[np.complex128]) -> Complex:
    """``z`` as a complex double-double (exact)."""
    zero = np.zeros(np.shape(z))
    return Complex(DD(np.real(z), zero), DD(np.imag(z), zero))


def difference(x: NDArray[np.complex128]) -> Complex:
    """``x[..., 1:] - x[..., :-1]``, exactly (TwoSum)."""
    a, b = x[..., 1:], x[..., :-1]
    return Complex(_two_sum(a.real, -b.real), _two_sum(a.imag, -b.imag))


def c_add(x: Complex, y: Complex) -> Complex:
    """``x + y``."""
    return Complex(add(x.re, y.re), add(x.im, y.im))


def c_times(x: Complex, b: NDArray[np.complex128]) -> Complex:
    """``x b`` for a complex double ``b``."""
    br, bi = np.real(b), np.imag(b)
    return Complex(add(times(x.re, br), negative(times(x.im, bi))), add(times(x.re, bi), times(x.im, br)))


def c_scaled(x: Complex, b: NDArray[np.float64]) -> Complex:
    """``x b`` for a real double ``b``."""
    return Complex(times(x.re, b), times(x.im, b))


def c_over(x: Complex, b: NDArray[np.float64]) -> Complex:
    """``x / b`` for a real double ``b``."""
    return Complex(over(x.re, b), over(x.im, b))


def each(f: Callable[[NDArray[np.float64]], NDArray[np.float64]], x: Complex) -> Complex:
    """``f`` (an array operation: slicing, padding) applied to every component of ``x``."""
    return Complex(DD(f(x.re.hi), f(x.re.lo)), DD(f(x.im.hi), f(x.im.lo)))


def rounded(x: Complex) -> NDArray[np.complex128]:
    """``x`` rounded to a complex double."""
    return (x.re.hi + x.re.lo) + 1j * (x.im.hi + x.im.lo)


def residual(spring: NDArray[np.complex128], hinge: NDArray[np.complex128] | None, lengths: NDArray[np.float64],
             inertia: NDArray[np.float64], u: NDArray[np.complex128], rhs: NDArray[np.complex128]
             ) -> NDArray[np.complex128]:
    """``rhs - (Z u)[1:]``, rounded once: the force left unbalanced on every bob by the positions ``u``.

    ``spring`` is ``a_j k_j`` and ``hinge`` ``b_j k_rj`` (shape ``(len(omega), n)``), ``inertia`` is ``omega^2
    m_i`` (shape ``(len(omega), n)``), ``u`` the positions pivot first (``(len(omega), n + 1)``) and ``rhs`` the
    forces on the bobs.  Link ``j`` carries the force ``F_j = a_j k_j (u_j - u_{j-1}) + (tau_j - tau_(j+1)) / l_j``,
    with the hinge torques ``tau_j = b_j k_rj (theta_j - theta_{j-1})``, ``theta_j = (u_j - u_{j-1}) / l_j``, and
    ``(Z u)_j = F_j - F_(j+1) - omega^2 m_j u_j``.
    """
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        stretch = difference(u)
        force = c_times(stretch, spring)
        if hinge is not None:
            angle = c_over(stretch, lengths[None, :])
            torque = c_times(_bend(angle), hinge)
            force = c_add(force, c_over(c_add(torque, each(np.negative, _next(torque))), lengths[None, :]))
        unbalanced = c_add(c_add(_next(force), each(np.negative, force)), c_scaled(exact(u[:, 1:]), inertia))
        return rounded(c_add(exact(rhs), unbalanced))


def _next(x: Complex) -> Complex:
    """Column ``j + 1`` of ``x`` in column ``j`` (0 past the last)."""
    return each(lambda a: np.pad(a[:, 1:], ((0, 0), (0, 1))), x)


def _bend(angle: Complex) -> Complex:
    """``theta_j - theta_{j-1}`` (``theta_0 = 0``)."""
    return c_add(angle, each(lambda a: -np.pad(a[:, :-1], ((0, 0), (1, 0))), angle))


def bends(lengths: NDArray[np.float64], u: NDArray[np.complex128], tail: NDArray[np.complex128]
          ) -> NDArray[np.complex128]:
    """The hinges' bends ``theta_j - theta_{j-1}`` of the positions ``u + tail`` (pivot first), rounded once."""
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        stretch = c_add(difference(u), exact(np.diff(tail, axis=1)))
        return rounded(_bend(c_over(stretch, lengths[None, :])))
