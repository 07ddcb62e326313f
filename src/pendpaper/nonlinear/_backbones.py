"""Backbone curves: the frequency and the stability of a nonlinear normal mode against its amplitude.

See :mod:`pendpaper.nonlinear._floquet` for the multipliers, the symmetry that keeps the
continuation on its family, and the families that branch off.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.optimize
import scipy.special
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit, from_angular
from .._validation import angles, integer, positive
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


def simple_pendulum_ratio(amplitude: ArrayLike) -> NDArray[np.float64]:
    """Exact ``omega(A) / omega_0 = pi / (2 K(sin^2(A/2)))`` of a single pendulum on a fixed pivot.

    ``K`` is the complete elliptic integral of the first kind (parameter ``m``);
    for small ``A`` the ratio is ``1 - A^2/16 + ...``.  ``amplitude`` in rad, in [0, pi).
    """
    a = angles("amplitude", amplitude)
    return np.pi / (2.0 * scipy.special.ellipk(np.sin(a / 2.0) ** 2))


class Backbone(NamedTuple):
    """Frequency and stability of a nonlinear normal mode against amplitude, from :func:`backbone`."""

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
    """The multiplier crossings of +1 and -1 between 0 and the largest requested amplitude."""


def backbone(
    chain: Chain, mode: int, amplitudes: ArrayLike, *, link: int | None = None, rtol: float = 1e-11,
    atol: float = 1e-13, unit: str = "rad/s",
) -> Backbone:
    """Backbone curve of mode ``mode``: frequency, Floquet multipliers and stability against amplitude.

    Supersedes ``pendpaper.simulate.backbone`` (same signature and first three fields).  The family
    is followed from ``A = 0`` at zero tilt (module text) in steps of at most :data:`MAX_STEP` rad, at most
    a quarter of the way to where a multiplier would reach +1 or -1; each crossing is located to about
    1e-10 rad and its branching family classified.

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
        The unit of ``Backbone.frequency``: angular (the default) or ordinary, ``omega / (2 pi)``.

    Returns
    -------
    Backbone
        In the order of ``amplitudes``; a ``RuntimeError`` if the family ends or folds back in amplitude.
    """
    chain, unit = check_chain("chain", chain), check_unit(unit)
    column, link = _mode_index(chain, mode), None if link is None else integer("link", link, low=1, high=chain.n)
    amps = np.atleast_1d(np.asarray(amplitudes, dtype=float))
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
        """The orbit of amplitude ``a`` near ``(u, tau)``: ``(a, u, tau, multipliers, y(T/4))``."""
        found = orbits.symmetric(a, int(np.argmax(np.abs(u))) if link is None else link - 1, u, tau)
        if found is not None and link is None and np.abs(found[0]).max() > 1 + 1e-9:  # another link outgrew it
            found = orbits.symmetric(a, int(np.argmax(np.abs(found[0]))), found[0], found[1])
        return None if found is None else (a, found[0], found[1], orbits.multipliers(
            orbits.start("brake", np.r_[a * found[0], 0])[0], found[3] @ found[3]), found[2])

    points: list[tuple] = [(0.0, phi / np.abs(phi if link is None else phi[link - 1]).max(), 1.0,
                            np.sort_complex(np.exp(np.r_[ratios, -ratios]))[::-1], None)]
    crossings: list[BranchPoint] = []

    def locate(p0: tuple, p1: tuple, kind: int) -> None:
        def at(a: float) -> tuple:
            s = (a - p0[0]) / (p1[0] - p0[0])
            found = solve(a, (1 - s) * p0[1] + s * p1[1], (1 - s) * p0[2] + s * p1[2])
            if found is None:
                raise RuntimeError(f"backbone of mode {mode}: cannot locate the multiplier crossing near {a:.6g} rad")
            return found

        root = scipy.optimize.brentq(lambda a: _crossing(at(a)[3], kind), p0[0], p1[0], xtol=1e-10, rtol=1e-12)
        (a, u, tau, _, quarter), family = at(root), "period-doubling"
        if kind == 1:  # the reversible shooting problem that is singular there: that family branches off
            starts = {"brake": np.r_[a * u, tau], "odd": np.r_[quarter[orbits.nd + cart :] / omega, tau]}
            sv = {f: np.linalg.svd(orbits.half(f, x)[1], compute_uv=False) for f, x in starts.items()}
            family = min(sv, key=lambda f: sv[f][-1] / sv[f][0])
        crossings.append(BranchPoint(int(mode), a, omega / tau, _place_cart(chain, a * u), kind, family))

    step, result = MAX_STEP, {}
    for target in np.unique(amps[amps > 0]):
        while points[-1][0] < target:
            p1, p0 = points[-1], points[max(len(points) - 2, 0)]
            a = min(target, p1[0] + step)
            slope = 0.0 if p1[0] == p0[0] else (a - p1[0]) / (p1[0] - p0[0])
            u_pred, tau_pred = p1[1] + slope * (p1[1] - p0[1]), p1[2] + slope * (p1[2] - p0[2])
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
            points.append(new)
            d1, d2 = (np.abs(np.abs(p[3].real) + 1j * p[3].imag - 1).min(initial=9) for p in (p1, new))  # to +-1
            step = min(MAX_STEP, 2 * (a - p1[0]), max(MIN_STEP, 0.25 * d2 * (a - p1[0]) / max(d1 - d2, 1e-300)))
        result[float(target)] = points[-1]
    rows = [result[float(a)] if a > 0 else points[0] for a in amps]
    lam = np.array([r[3] for r in rows])
    return Backbone(amps, from_angular(np.array([omega / r[2] for r in rows]), unit),
                    np.array([_place_cart(chain, a * r[1]) for a, r in zip(amps, rows, strict=True)]), lam,
                    np.abs(lam).max(axis=1, initial=0.0) <= 1 + STABILITY_TOL, tuple(crossings))
