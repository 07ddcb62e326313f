"""Backbone curves: the frequency and the stability of a nonlinear normal mode against its amplitude.

See :mod:`pendpaper.nonlinear._floquet` for the multipliers, the symmetry that keeps the
continuation on its family, and the families that branch off.
"""

from __future__ import annotations

import bisect
from typing import NamedTuple

import numpy as np
import scipy.optimize
import scipy.special
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit, from_angular
from .._namespace import set_module
from .._validation import angles, integer, positive, real_array
from .._validation import chain as check_chain
from ..modal import modes as linear_modes
from ..model import Chain
from ._floquet import (
    MAC_MIN,
    MAX_STEP,
    MIN_STEP,
    SHAPE_JUMP,
    STABILITY_TOL,
    TAU_JUMP,
    BranchPoint,
    _crossing,
    _Orbits,
    _place_cart,
)
from ._integration import _mode_index
from ._krein import KREIN_TOL, _half_period_spectrum, _krein_order, krein_gap


@set_module("pendpaper.nonlinear")
def simple_pendulum_ratio(amplitude: ArrayLike) -> NDArray[np.float64]:
    r"""Exact ``omega(A) / omega_0 = pi / (2 K(sin^2(A/2)))`` of a single pendulum on a fixed pivot.

    ``K`` is the complete elliptic integral of the first kind (parameter ``m``);
    for small ``A`` the ratio is :math:`1 - A^2/16 + \ldots`.  ``amplitude`` in rad, in [0, pi).

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.nonlinear.simple_pendulum_ratio([0.0, 0.5, 3.0]).round(6)
    array([1.      , 0.984395, 0.388918])
    """
    a = angles("amplitude", amplitude)
    return np.pi / (2.0 * scipy.special.ellipk(np.sin(a / 2.0) ** 2))


class Backbone(NamedTuple):
    """Frequency and stability of a nonlinear normal mode against amplitude, from :func:`backbone`.

    Examples
    --------
    >>> import pendpaper as pp
    >>> b = pp.nonlinear.backbone(pp.Chain.uniform(1, "fixed"), 1, [0.1, 1.0])
    >>> (b.frequency / pp.natural_frequencies(pp.Chain.uniform(1, "fixed"))[0]).round(6)
    array([0.999375, 0.937792])
    >>> pp.nonlinear.simple_pendulum_ratio([0.1, 1.0]).round(6)
    array([0.999375, 0.937792])
    >>> b.stable.tolist()
    [True, True]
    """

    amplitude: NDArray[np.float64]
    """Amplitude in rad: the largest link angle, or the chosen link's angle."""
    frequency: NDArray[np.float64]
    """The nonlinear mode's frequency, in the ``unit`` asked of :func:`backbone` (rad/s by default)."""
    q0: NDArray[np.float64]
    """Shape (points, ndof): turning points (centre of mass at ``x = 0``); at ``T/2`` exactly ``-q0``."""
    multipliers: NDArray[np.complex128]
    """Shape (points, 2 (n - 1)): the nontrivial Floquet multipliers, largest modulus first."""
    stable: NDArray[np.bool_]
    branch_points: tuple[BranchPoint, ...]
    """The multiplier crossings of +1 and -1, and the Krein collisions, between 0 and the largest requested
    amplitude."""
    signatures: NDArray[np.int8]
    """Shape (points, 2 (n - 1)): the Krein signature of each multiplier, +1 or -1 on the unit circle, 0 off it
    (:func:`krein_signatures`)."""


@set_module("pendpaper.nonlinear")
def backbone(
    chain: Chain, mode: int, amplitudes: ArrayLike, *, link: int | None = None, rtol: float = 1e-11,
    atol: float = 1e-13, unit: str = "rad/s",
) -> Backbone:
    r"""Backbone curve of mode ``mode``: frequency, Floquet multipliers and stability against amplitude.

    The family is followed from ``A = 0`` at zero tilt (module text) in steps of at most 0.1 rad, at most
    a quarter of the way to where a multiplier would reach +1 or -1, or two multipliers of opposite Krein
    signature would meet; each crossing and each Krein collision is located to about 1e-10 rad, and the
    family branching at each crossing of +1 classified by the half-period map
    (``"brake"``, ``"odd"``, ``"non-reversible"``, ``"period-doubling"`` or ``"Krein"``: ``BranchPoint.family``).

    Parameters
    ----------
    chain : Chain
    mode : int
        Mode number, 1 ... n (the non-zero modes, ascending).
    amplitudes : array_like
        Amplitudes in rad, each in [0, pi), any order; 0 gives the linear mode.
    link : int, optional
        Link whose angle at the turning point is the amplitude (1-based); default the largest.
    rtol, atol : float
        Integrator tolerances (> 0).
    unit : {"rad/s", "Hz"}
        The unit of ``Backbone.frequency``: angular (the default) or ordinary, :math:`\omega / 2\pi`.

    Returns
    -------
    Backbone
        In the order of ``amplitudes``; a ``RuntimeError`` if the family ends or folds back in amplitude.

    Examples
    --------
    >>> import pendpaper as pp
    >>> b = pp.nonlinear.backbone(pp.Chain.uniform(2, "cart"), 1, [0.05, 0.3])
    >>> b.frequency.round(6), b.stable.tolist()
    (array([3.525315, 3.473653]), [True, True])
    """
    chain, unit = check_chain("chain", chain), check_unit(unit)
    column, link = _mode_index(chain, mode), None if link is None else integer("link", link, low=1, high=chain.n)
    amps = np.atleast_1d(real_array("amplitudes", amplitudes, what="angles in [0, pi) rad"))
    if amps.ndim != 1 or not (np.isfinite(amps).all() and (amps >= 0).all() and (amps < np.pi).all()):
        raise ValueError(f"amplitudes must be angles in [0, pi) rad, got {amplitudes!r}")
    rtol, atol, lin = positive("rtol", rtol), positive("atol", atol), linear_modes(chain)
    cart = int(chain.pivot == "cart")
    omega, phi = lin.frequencies[column], lin.shapes[cart:, column]
    if link is not None and abs(phi[link - 1]) < 1e-9 * np.abs(phi).max():
        raise ValueError(f"link {link} does not move in mode {mode}; measure the amplitude on another link")
    orbits = _Orbits(chain, omega, rtol, atol)
    ratios = 2j * np.pi * np.delete(lin.frequencies[cart:], column - cart) / omega  # linear: exp(+-2 pi i w_j / w)

    def solve(a: float, u: NDArray[np.float64], tau: float) -> tuple | None:
        """The orbit of amplitude ``a`` near ``(u, tau)``: ``(a, u, tau, multipliers, y(T/4), Phi(T/2), signatures,
        y(0), Krein gap, Krein order)``."""
        found = orbits.symmetric(a, int(np.argmax(np.abs(u))) if link is None else link - 1, u, tau)
        if found is not None and link is None and np.abs(found[0]).max() > 1 + 1e-9:  # another link outgrew it
            found = orbits.symmetric(a, int(np.argmax(np.abs(found[0]))), found[0], found[1])
        if found is None:
            return None
        y0 = orbits.start("brake", np.r_[a * found[0], 0])[0]
        lam, sig, gap, order = _half_period_spectrum(orbits.quotient(y0), found[3], found[3] @ found[3],
                                                     orbits.form(y0))
        return a, found[0], found[1], lam, found[2], found[3], sig, y0, gap, order

    lam0 = np.exp(np.r_[ratios, -ratios])  # +1 at exp(+2 pi i w_j / w): the chain's modes have positive energy
    order = np.lexsort((-lam0.imag, -np.round(np.abs(lam0), 12)))
    sig0 = np.where(np.abs(lam0.imag) > KREIN_TOL, np.repeat([1, -1], ratios.size), 0)[order].astype(np.int8)
    mu0 = -np.exp(np.r_[ratios, -ratios] / 2)  # the half-period map's: -exp(+-pi i w_j / w), of the same signatures
    sig_mu0 = np.where(np.abs(mu0.imag) > KREIN_TOL, np.repeat([1, -1], ratios.size), 0).astype(np.int8)
    points: list[tuple] = [(0.0, phi / np.abs(phi if link is None else phi[link - 1]).max(), 1.0, lam0[order], None,
                            None, sig0, None, krein_gap(mu0, sig_mu0), _krein_order(mu0, sig_mu0))]
    crossings: list[BranchPoint] = []

    def at(known: list[tuple], a: float) -> tuple:
        """The orbit of amplitude ``a`` among the orbits ``known`` (ascending amplitudes), Newton started from the
        interpolation between the two around it.  It joins them: a search's iterates close in on its answer, so
        each starts nearer, and the answer, one of them, is not computed again."""
        i = bisect.bisect_left([p[0] for p in known], a)
        if i < len(known) and known[i][0] == a:
            return known[i]
        j = min(max(i, 1), len(known) - 1)
        p0, p1 = known[j - 1], known[j]
        s = (a - p0[0]) / (p1[0] - p0[0])
        found = solve(a, (1 - s) * p0[1] + s * p1[1], (1 - s) * p0[2] + s * p1[2])
        if found is None:
            raise RuntimeError(f"backbone of mode {mode}: cannot locate the multiplier crossing near {a:.6g} rad")
        known.insert(i, found)
        return found

    def watched(p: tuple, kind: int, ref: tuple) -> float:
        """Positive as at ``ref``, negative where a pair has passed +1 (kind 1), -1 (kind -1) or left the circle off
        +-1 (kind 0: minus its excess modulus; else the Krein gap of the half-period map)."""
        if kind:
            return _crossing(p[3], kind) * np.sign(_crossing(ref[3], kind))
        lam, k = p[3], _outside(ref[3])
        if _outside(lam) > k:
            return float(1 + KREIN_TOL - np.sort(np.abs(lam[np.abs(lam.imag) > KREIN_TOL]))[::-1][k])
        return p[8]

    def locate(p0: tuple, p1: tuple, kind: int) -> None:
        known = [p0, p1]  # and the search's iterates
        if kind == 0:  # a Krein collision: the k-th largest complex multiplier leaves (or rejoins) the circle
            k = min(_outside(p0[3]), _outside(p1[3]))

            def gap(a: float) -> float:
                lam = at(known, a)[3]
                return float(np.sort(np.abs(lam[np.abs(lam.imag) > KREIN_TOL]))[::-1][k] - 1 - KREIN_TOL)

            root = scipy.optimize.brentq(gap, p0[0], p1[0], xtol=1e-10, rtol=1e-12)
        else:
            root = scipy.optimize.brentq(lambda a: _crossing(at(known, a)[3], kind), p0[0], p1[0], xtol=1e-10,
                                         rtol=1e-12)
        a, u, tau, _, _, half_map, _, y0, *_ = at(known, root)
        family = {-1: "period-doubling", 0: "Krein"}.get(kind) or orbits.classify(y0, half_map)
        crossings.append(BranchPoint(int(mode), a, omega / tau, _place_cart(chain, a * u), kind, family))

    def narrow(p0: tuple, p1: tuple, p2: tuple, kind: int) -> None:
        """A band narrower than the steps: where a watched function has a sampled minimum, minimize it; if it
        goes negative with a pair off the circle (:func:`_off_circle`), a band lies there, and both its edges
        are located."""
        f = [watched(p, kind, p1) for p in (p0, p1, p2)]
        if not (np.isfinite(f).all() and 0 < f[1] < min(f[0], f[2], 0.5 * max(f[0], f[2]))) or any(
                c.kind == kind and p0[0] <= c.amplitude <= p2[0] for c in crossings):
            return
        known = [p0, p1, p2]  # and the search's iterates

        try:
            best = scipy.optimize.minimize_scalar(lambda a: watched(at(known, a), kind, p1), bounds=(p0[0], p2[0]),
                                                  method="bounded", options={"xatol": 1e-10})
        except RuntimeError:  # the search itself cannot follow the family there: the steps alone decide
            return
        inside = at(known, best.x)
        if best.fun < 0 and (kind == 0 or _off_circle(inside[3], kind)):
            left, right = (p0, p1) if best.x < p1[0] else (p1, p2)
            locate(left, inside, kind)
            locate(inside, right, kind)

    def reordered(p0: tuple, p1: tuple) -> None:
        """A Krein band between ``p0`` and ``p1``, which have the same multipliers off the circle and the same
        signatures on it, in another order (the half-period map's ``_krein_order``): bisect on the order to an
        orbit inside the band, and locate both its edges from there.  (Nothing is reported if the order changes
        within 1e-10 rad with no multiplier leaving the circle: the two passed through each other.)"""
        lo, hi, known = p0, p1, [p0, p1]
        while hi[0] - lo[0] > 1e-10:
            mid = at(known, 0.5 * (lo[0] + hi[0]))
            if _outside(mid[3]) > _outside(p0[3]):
                locate(lo, mid, 0)
                locate(mid, hi, 0)
                return
            lo, hi = (lo, mid) if mid[9] != lo[9] else (mid, hi)

    step, result = MAX_STEP, {}
    for target in np.unique(amps[amps > 0]):
        while points[-1][0] < target:
            p1, p0 = points[-1], points[max(len(points) - 2, 0)]
            a = min(target, p1[0] + step)
            u_pred, tau_pred = _predict(points[-3:], a)
            new = solve(a, u_pred, tau_pred)
            u = p1[1] if new is None else new[1]  # on the family: near the prediction, MAC with the last shape
            mac = (u @ p1[1]) ** 2 / ((u @ u) * (p1[1] @ p1[1]))
            if (new is None or np.abs(u - u_pred).max() > SHAPE_JUMP or abs(new[2] - tau_pred) > TAU_JUMP
                    or mac < MAC_MIN):
                step /= 2
                if step < 1e-6:
                    raise RuntimeError(f"backbone of mode {mode} cannot be continued beyond amplitude "
                                       f"{p1[0]:.6g} rad (asked for {target:.6g} rad)")
                continue
            for kind in (1, -1):
                if np.sign(_crossing(p1[3], kind)) != np.sign(_crossing(new[3], kind)):
                    locate(p1, new, kind)
            if _outside(p1[3]) != _outside(new[3]):
                locate(p1, new, 0)
            elif p1[9] != new[9] and sorted(p1[9]) == sorted(new[9]):
                reordered(p1, new)
            if len(points) > 1:
                for kind in (1, -1, 0):
                    narrow(p0, p1, new, kind)
            points.append(new)
            d1, d2 = (np.abs(np.abs(p[3].real) + 1j * p[3].imag - 1).min(initial=9) for p in (p1, new))  # to +-1
            step = min(MAX_STEP, 2 * (a - p1[0]), _allowed(d1, d2, a - p1[0]), _allowed(p1[8], new[8], a - p1[0]))
        result[float(target)] = points[-1]
    rows = [result[float(a)] if a > 0 else points[0] for a in amps]
    lam = np.array([r[3] for r in rows])
    return Backbone(amps, from_angular(np.array([omega / r[2] for r in rows]), unit),
                    np.array([_place_cart(chain, a * r[1]) for a, r in zip(amps, rows, strict=True)]), lam,
                    np.abs(lam).max(axis=1, initial=0.0) <= 1 + STABILITY_TOL,
                    tuple(sorted(crossings, key=lambda c: c.amplitude)),
                    np.array([r[6] for r in rows], dtype=np.int8))


def _predict(last: list[tuple], a: float) -> tuple[NDArray[np.float64], float]:
    """The shape and ``T / T_linear`` at amplitude ``a`` from the last (up to three) points of the family: the
    polynomial through them in ``a**2``, as both are even in the amplitude (``-q(t)`` is the same family's motion)."""
    x = np.array([p[0] for p in last]) ** 2
    weights = [np.prod((a * a - np.delete(x, i)) / (x[i] - np.delete(x, i))) for i in range(x.size)]  # Lagrange's
    return (sum(w * p[1] for w, p in zip(weights, last, strict=True)),
            sum(w * p[2] for w, p in zip(weights, last, strict=True)))


def _outside(lam: NDArray[np.complex128]) -> int:
    """How many multipliers lie off the real axis outside the unit circle (two per Krein quadruple)."""
    return int(np.count_nonzero((np.abs(lam) > 1 + KREIN_TOL) & (np.abs(lam.imag) > KREIN_TOL)))


def _off_circle(lam: NDArray[np.complex128], kind: int) -> bool:
    """Whether a real multiplier of the sign of ``kind`` (+-1) lies off the unit circle by more than
    :data:`STABILITY_TOL`: a pair has passed ``kind`` and left the circle.  A pair passing along the circle
    through ``kind`` (as the monodromy's through -1, the square of the half-period map's through +-i) gives the
    watched product a minimum of zero to rounding, whose sign is noise: the multipliers are accurate to about
    1e-8 at the default tolerances (the whole-period integration agrees to that), a hundredth of that width."""
    real = (np.abs(lam.imag) <= KREIN_TOL) & (lam.real * kind > 0)
    return bool((np.abs(lam[real]) > 1 + STABILITY_TOL).any())


def _allowed(d1: float, d2: float, last: float) -> float:
    """The step after one of ``last`` that took a distance from ``d1`` to ``d2``: a quarter of the way to zero."""
    if not (np.isfinite(d1) and np.isfinite(d2)) or d1 <= d2:
        return MAX_STEP
    return max(MIN_STEP, 0.25 * d2 * last / (d1 - d2))
