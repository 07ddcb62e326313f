r"""The damped dynamic stiffness in bob positions, assembled element by element, and its banded solve.

:math:`Z(\omega) = \sum_j a_j k_j\, e_j e_j^{\mathsf T} + \sum_j b_j k_{rj}\, h_j h_j^{\mathsf T} - \omega^2 M`
(the damping models' factors :math:`a_j, b_j`) over the positions :math:`u_0` (the pivot's frame)
:math:`\ldots u_n`.  Each element is added on its own -- a link's spring on the band
between its two ends, a hinge's on the three positions its relative angle spans --
so no entry is formed as a difference of larger ones, and the matrix is assembled
in the reduced units of :func:`pendpaper.modal.reduced_chain` (powers of two:
exact), where :math:`Z` is ``2**-(mass + 2 time)`` times the given one.

The bobs' rows are solved by LAPACK's banded LU (``gbsv``).  With the pivot
prescribed, ``Z`` restricted to the bobs is a (penta)diagonal matrix whose
off-diagonal entries are the elements' couplings; far above the resonances it is
diagonally dominant (:math:`-\omega^2 M`), no row is exchanged, and the elimination is
the continued fraction of the chain, whose every step keeps its relative accuracy.

A hinge far stiffer than gravity is the exception: it bends by a fraction :math:`\sim g T l / k_r`
of the link angles it joins, and the LU's rounding of that bend, :math:`\epsilon \theta`,
times :math:`k_r` leaks :math:`\epsilon k_r / (g T l)` into the soft motion.  A chain with hinges is
therefore refined (:func:`refined`): the residual of the computed positions is formed
element by element in double-double arithmetic (:mod:`._compensated`) and the
correction solved by the same LU, each step multiplying the error by that leak.  The
tests compare every transfer function with a 40-digit mpmath solve, with hinges up to
:math:`10^{12}` times their links' gravity stiffness.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import get_lapack_funcs, solve_banded

from .._frequency import check_unit, to_angular
from .._validation import ArgumentTypeError, integer, real_array
from .._validation import chain as check_chain
from ..modal import Units, natural_frequencies, reduced_chain
from ..model import Chain
from ._compensated import bends, residual
from ._damping import Damping
from ._suspension import MODELS


def frequencies(omega: object, *, positive: bool, unit: str = "rad/s") -> NDArray[np.float64]:
    """``omega`` (given in ``unit``) as a 1-D array of angular frequencies in rad/s, ``> 0`` or ``>= 0``.

    An :class:`ArgumentTypeError` for anything but real numbers, a ValueError for another shape or value, or for
    a ``unit`` other than ``"rad/s"`` and ``"Hz"``.
    """
    bound = "> 0" if positive else ">= 0"
    what = f"finite frequencies {bound} {check_unit(unit)} (scalar or 1-D)"
    w = real_array("omega", omega, what=what)
    if w.ndim > 1 or not np.all(np.isfinite(w)) or np.any(w < 0) or (positive and np.any(w == 0)):
        raise ValueError(f"omega must be {what}, got {omega!r}")
    return np.atleast_1d(to_angular(w, unit))


def check(chain: Chain, damping: object) -> None:
    """A TypeError (an :class:`ArgumentTypeError`) unless ``chain`` is a Chain and ``damping`` a damping model."""
    check_chain("chain", chain)
    if not isinstance(damping, MODELS):
        raise ArgumentTypeError(f"damping must be a ViscousLinks, Structural, Dashpots, Anelastic or Suspension "
                                f"model, got {damping!r}")


def driven(chain: Chain, damping: object, bob: int | None, pivots: tuple[str, ...], what: str,
           name: str = "bob") -> int:
    """Check a chain driven as ``what`` (its pivot in ``pivots``) and its damping; return the 1-based bob."""
    check(chain, damping)
    if chain.pivot not in pivots:
        raise ValueError(f"chain must have pivot in {pivots} for {what}, got pivot={chain.pivot!r}")
    return chain.n if bob is None else integer(name, bob, low=1, high=chain.n, what="a bob number")


def finite(response: NDArray[np.complex128], omega: NDArray[np.float64]) -> NDArray[np.complex128]:
    """``response`` itself; a ValueError naming the first ``omega`` at which it overflowed."""
    bad = ~np.isfinite(response).reshape(omega.size, -1).all(axis=1)
    if bad.any():
        raise ValueError(f"omega must keep the response within the double range, got {omega[bad][0]!r} rad/s, where "
                         f"it overflows (omega, or omega times the damping, far beyond the chain's frequencies)")
    return response


def scaled(x: NDArray[np.complex128], exponent: int) -> NDArray[np.complex128]:
    """``x 2**exponent``, exactly (real and imaginary parts apart)."""
    with np.errstate(over="ignore", under="ignore"):
        return np.ldexp(x.real, exponent) + 1j * np.ldexp(x.imag, exponent)


class Dynamics(NamedTuple):
    """The dynamic stiffness of a chain at a set of frequencies, in reduced units.

    ``band[i]`` is ``Z(omega_i)`` over ``u_0 ... u_n`` in LAPACK's band storage with
    ``bands`` sub- and super-diagonals (``band[i, bands + r - c, c] = Z[r, c]``);
    ``factor[i, j]`` is ``a_j``, ``spring[i, j]`` is ``a_j k_j`` and ``hinge[i, j]`` is ``b_j k_rj`` (reduced units),
    ``lengths`` the reduced link lengths, ``inertia[i, j]`` is ``omega_i^2 m_j`` (reduced, the pivot's frame first:
    the cart, or 0) and ``units`` the powers of two back to the given chain.
    """

    band: NDArray[np.complex128]
    bands: int
    units: Units
    factor: NDArray[np.complex128]
    spring: NDArray[np.complex128]
    hinge: NDArray[np.complex128] | None
    lengths: NDArray[np.float64]
    inertia: NDArray[np.float64]


def _hinge_coefficients(lengths: NDArray[np.float64], j: int) -> list[tuple[int, float]]:
    """Hinge ``j`` (1-based): ``theta_j - theta_{j-1}`` as ``[(position, coefficient)]`` (``theta_0 = 0``)."""
    lj = lengths[j - 1]
    if j == 1:
        return [(0, -1 / lj), (1, 1 / lj)]
    lk = lengths[j - 2]
    return [(j - 2, 1 / lk), (j - 1, -(1 / lj + 1 / lk)), (j, 1 / lj)]


def springs(chain: Chain) -> NDArray[np.float64]:
    """The link springs ``k_j = g T_j / l_j`` in N/m (``T_j`` the mass hanging from link ``j``)."""
    hanging = np.cumsum(chain.masses[::-1])[::-1]
    with np.errstate(over="ignore"):
        return chain.g * hanging / chain.lengths


_GBTRF, _GBTRS = get_lapack_funcs(("gbtrf", "gbtrs"), dtype=np.complex128)

RESONANCE_ULPS = 16
"""An undamped drive within ``RESONANCE_ULPS n eps`` of a squared natural frequency (relative to it; to the highest
for a tilt chain, whose banded solver is accurate relative to that) is taken to be at the resonance."""


def off_resonance(chain: Chain, omega: NDArray[np.float64], a: NDArray[np.complex128], b: object) -> None:
    """A ValueError if a lossless drive (real ``a``, ``b`` at that ``omega``) sits on a natural frequency.

    There the response of the undamped chain is unbounded, and what the arithmetic would return is rounding
    (of the order of ``1e15`` times the static response), not a response.
    """
    lossless = ~(np.any(np.imag(a) != 0, axis=-1) | (np.any(np.imag(b) != 0, axis=-1) if b is not None else False))
    if not np.any(lossless & (omega > 0)):
        return
    w = natural_frequencies(chain)
    w = w[w > 0]
    scale = w**2 if chain.pivot != "tilt" else np.full_like(w, w[-1] ** 2)
    near = np.abs(omega[:, None] ** 2 - w[None, :] ** 2) <= RESONANCE_ULPS * chain.ndof * np.finfo(float).eps * scale
    hits = np.flatnonzero(lossless & near.any(axis=1))
    if hits.size:
        i = hits[0]
        mode = int(np.argmax(near[i])) + 1
        raise ValueError(f"omega must not be a natural frequency of the undamped chain, got {omega[i]!r} rad/s, the "
                         f"frequency of mode {mode}: without damping the response there is unbounded (give the "
                         "damping a loss, e.g. Structural(1e-6))")


def dynamics(chain: Chain, omega: NDArray[np.float64], damping: Damping) -> Dynamics:
    """Assemble ``Z(omega)`` (``omega`` in rad/s, checked) for ``chain`` with ``damping``.

    A ValueError for an undamped drive at a natural frequency (:func:`off_resonance`).
    """
    unit, units = reduced_chain(chain)
    n, size = chain.n, chain.n + 1
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        w = np.ldexp(omega, -int(units.time[0]))
        k = springs(unit)
        a, b = damping.factors(omega, springs(chain), chain.lengths)
    off_resonance(chain, omega, a, b)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        bands = 2 if unit.stiffness is not None and n > 1 and np.any(unit.stiffness[1:]) else 1
        band = np.zeros((omega.size, 2 * bands + 1, size), dtype=complex)
        spring = a * k  # (omega, n): link j between u_{j-1} and u_j
        band[:, bands, :-1] += spring
        band[:, bands, 1:] += spring
        band[:, bands - 1, 1:] -= spring   # Z[j-1, j]
        band[:, bands + 1, :-1] -= spring  # Z[j, j-1]
        hinge = None if unit.stiffness is None else b * unit.stiffness[None, :]
        for j in range(1, n + 1) if hinge is not None else ():
            if unit.stiffness[j - 1] == 0:  # type: ignore[index]
                continue  # a slack hinge adds nothing (and needs no second band)
            terms = _hinge_coefficients(unit.lengths, j)
            for r, cr in terms:
                for c, cc in terms:
                    band[:, bands + r - c, c] += hinge[:, j - 1] * (cr * cc)
        masses = np.concatenate(([unit.cart_mass or 0.0], unit.masses))
        inertia = (w**2)[:, None] * masses[None, :]
        band[:, bands, :] -= inertia
    return Dynamics(band, bands, units, a, spring, hinge, unit.lengths, inertia)


def dissipation(d: Dynamics, u: NDArray[np.complex128], tail: NDArray[np.complex128]) -> NDArray[np.float64]:
    """``u^H Im(Z) u`` at every frequency, for positions ``u + tail`` (shape ``(len(omega), n + 1)``, pivot first;
    ``tail`` the last correction of :func:`refined`).

    The sum of every element's loss, ``Im(a_j k_j) |u_j - u_{j-1}|^2`` over the links and
    ``Im(b_j k_rj) |h_j . u|^2`` over the hinges: each term ``>= 0``, formed from the
    elements' own deformations rather than as a small imaginary part of a large response
    (the hinges' bends in double-double arithmetic: :func:`~pendpaper.response._compensated.bends`).
    """
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        out = np.sum(d.spring.imag * np.abs(np.diff(u, axis=1) + np.diff(tail, axis=1)) ** 2, axis=1)
        if d.hinge is not None:
            out = out + np.sum(d.hinge.imag * np.abs(bends(d.lengths, u, tail)) ** 2, axis=1)
    return out


REFINEMENTS = 12
"""The most steps of iterative refinement of a chain with hinges (:func:`solve`).  Each multiplies the error by
about ``eps k_r / (g T l)`` (the leak of the double-precision correction), so one or two suffice for hinges up to
``1e8`` times stiffer than gravity and a dozen reach ``1e12``; the refinement stops when no correction exceeds
the double-precision rounding of the response."""


def _banded(d: Dynamics, rhs: NDArray[np.complex128]) -> NDArray[np.complex128]:
    out = np.empty(rhs.shape, dtype=complex)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        for i in range(rhs.shape[0]):
            out[i] = solve_banded((d.bands, d.bands), d.band[i][:, 1:], rhs[i], check_finite=False)
    return out


def _factored(d: Dynamics) -> list[tuple[NDArray[np.complex128], NDArray[np.int32], int]]:
    """LAPACK's banded LU (``gbtrf``) of ``Z[1:, 1:]`` at every frequency, to be reused by :func:`_substituted`."""
    b, size = d.bands, d.band.shape[2] - 1
    work = np.zeros((3 * b + 1, size), dtype=complex)
    out = []
    for i in range(d.band.shape[0]):
        work[b:] = d.band[i][:, 1:]
        out.append(_GBTRF(work, b, b))
    return out


def _substituted(d: Dynamics, factors: list, rhs: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """``Z[1:, 1:]^-1 rhs`` at every frequency from :func:`_factored` (inf where ``Z`` is singular)."""
    out = np.empty(rhs.shape, dtype=complex)
    for i, (lu, pivots, info) in enumerate(factors):
        out[i] = np.inf if info > 0 else _GBTRS(lu, d.bands, d.bands, rhs[i][:, None], pivots)[0][:, 0]
    return out


def refined(d: Dynamics, rhs: NDArray[np.complex128], *, pivot: float = 0.0
            ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """``(x, tail)``: the bobs' positions of :func:`solve` as an unevaluated sum ``x + tail`` (``tail`` the last
    correction, ``|tail| <~ eps |x|``; zero without hinges), which resolves the hinges' bends below ``eps x``."""
    load = rhs - column(d, 0) * pivot if pivot else rhs
    if d.hinge is None or not np.any(d.hinge):
        x = _banded(d, load)
        return x, np.zeros_like(x)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        factors = _factored(d)
        x = _substituted(d, factors, load)
        step = np.zeros_like(x)
        for _ in range(REFINEMENTS):
            x = x + step
            u = np.concatenate((np.full((x.shape[0], 1), pivot, dtype=complex), x), axis=1)
            step = _substituted(d, factors, residual(d.spring, d.hinge, d.lengths, d.inertia[:, 1:], u, rhs))
            # where the double-double residual itself overflows (far beyond the chain's frequencies), no correction
            step[~np.isfinite(step).all(axis=1)] = 0
            if not np.any(np.abs(step) > np.finfo(float).eps * np.abs(x)):
                break
    return x, step


def solve(d: Dynamics, rhs: NDArray[np.complex128], *, pivot: float = 0.0) -> NDArray[np.complex128]:
    """The bobs' positions ``x`` from ``Z[1:, 1:] x = rhs - Z[1:, 0] pivot`` at every frequency.

    ``rhs`` has shape ``(len(omega), n)``, as the result; ``pivot`` is the pivot's (or the cart's) prescribed
    position.  Banded LU; with hinges, refined (at most ``REFINEMENTS`` steps) against the residual of
    :func:`pendpaper.response._compensated.residual`, formed element by element in double-double arithmetic,
    which keeps the soft motion's relative accuracy however much stiffer than gravity the hinges are.
    """
    x, tail = refined(d, rhs, pivot=pivot)
    return x + tail


def column(d: Dynamics, c: int, rows: slice = slice(1, None)) -> NDArray[np.complex128]:
    """Column ``c`` of ``Z`` restricted to ``rows``, at every frequency: shape ``(len(omega), rows)``."""
    size = d.band.shape[2]
    out = np.zeros((d.band.shape[0], size), dtype=complex)
    for r in range(max(0, c - d.bands), min(size, c + d.bands + 1)):
        out[:, r] = d.band[:, d.bands + r - c, c]
    return out[:, rows]
