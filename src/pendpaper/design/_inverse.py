"""The multiplicative inverse eigenvalue problem of a mass-spring line (:mod:`pendpaper.design`): every real
positive solution, accepted by the residual of the relatively accurate forward solver."""

from __future__ import annotations

import warnings
from math import factorial

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import one_of, positive, positive_array
from ..modal import natural_frequencies
from ..model import STANDARD_GRAVITY, Chain, Pivot
from ._homotopy import all_solutions
from ._stages import coupling_matrix, mass_ratios, realizability_bound, squared_frequencies

Array = NDArray[np.float64]
PERMUTED_MAX_LINKS = 5
"""Up to this many links every solution is found (``n!`` homotopy paths); beyond, a search from several starts."""
BOUNDARY_RTOL = 1e-12
"""Targets this close (relative) below :func:`realizability_bound` count as on it: its chain gives it to rounding."""
SHUFFLED_STARTS = 20
"""Beyond ``PERMUTED_MAX_LINKS`` links: how many decoupled starts with the targets shuffled are tried."""
ACCEPT_RTOL = 1e-12
"""A chain is returned only if the forward solver gives back every target to this (relative): the round trip's
contract, a hundred times the solver's own error bound (``4 N eps``, below ``1e-14`` up to 10 links)."""
REAL_RTOL = 1e-6
"""A homotopy end is a candidate real root if its imaginary parts are below this, relative; Newton decides."""
MERGE = 4.0
"""Two polished ends within ``MERGE (delta_1 + delta_2)`` are one root (:func:`_homotopy_stages`)."""
POLISH_STEPS = 60
"""Newton's steps at most in the polish of a homotopy end (a double root gains one bit a step)."""
_TOL = 1e-13  # Newton's stopping test on ln(omega^2), relative


class _Line:
    """The design problem of one line of masses: ``H``, its mass ratios, and the spectrum of ``ln d = y``."""

    def __init__(self, masses: Array, cart_mass: float | None) -> None:
        self.h = coupling_matrix(masses, cart_mass=cart_mass)
        self.ratios = mass_ratios(masses, cart_mass=cart_mass)

    def logs(self, y: Array) -> Array:
        """``ln omega^2`` of ``ln d = y``, by dqds (:func:`~pendpaper.design._stages.squared_frequencies`)."""
        with np.errstate(divide="ignore"):
            return np.log(squared_frequencies(self.ratios, y))

    def jacobian(self, y: Array) -> Array:
        """``d ln omega_i^2 / d ln d_j = v_ij^2``, ``v`` the eigenvectors of ``D^{1/2} H D^{1/2}`` (LAPACK's
        ``dsyevd``: a direction for Newton's step; its residual, and so the root, is judged by dqds)."""
        half = np.exp(y / 2)
        return (np.linalg.eigh(half[:, None] * self.h * half[None, :])[1] ** 2).T

    def step(self, y: Array, residual: Array) -> Array:
        """Newton's step ``J^+ residual`` (least squares: at a double root ``J`` is singular)."""
        return np.linalg.lstsq(self.jacobian(y), residual, rcond=None)[0]


def _misfit(line: _Line, y: Array, target: Array) -> float:
    residual = line.logs(y) - target
    return float(np.max(np.abs(residual))) if np.all(np.isfinite(residual)) else np.inf


def _far(y: Array, start: Array) -> bool:
    """Newton has left the basin: a stage more than a factor e^8 from where the step began (or not finite)."""
    return not (np.all(np.isfinite(y)) and np.max(np.abs(y - start)) < 8.0)


def _newton(line: _Line, y: Array, target: Array) -> Array | None:
    """``ln d`` with ``ln eig(D^{1/2} H D^{1/2}) = target`` from ``y``, or None when Newton does not converge."""
    start = y
    for _ in range(12):
        if _far(y, start):
            return None
        residual = line.logs(y) - target
        if not np.all(np.isfinite(residual)):
            return None
        if np.max(np.abs(residual)) < _TOL:
            return y
        jacobian = line.jacobian(y)
        if np.linalg.cond(jacobian) > 1e12:
            return None
        y = y - np.linalg.solve(jacobian, residual)
    return None


def _polish(line: _Line, y: Array, target: Array) -> tuple[Array, float, float]:
    """Damped Newton from ``y`` on ``ln omega^2 = target`` (residual by dqds): the best point, its misfit, and
    the length ``delta`` (max norm) of the next Newton step there, which bounds the distance to the root it
    converges to by ``2 delta`` (Kantorovich, for a simple root; at a double root Newton halves the error,
    so the distance is ``2 delta`` too).

    A step is halved until it lowers the misfit (at most ten times); the polish stops at ``_TOL``, after
    ``POLISH_STEPS`` steps (a double root converges linearly), or when no halving helps.
    """
    misfit = _misfit(line, y, target)
    for _ in range(POLISH_STEPS):
        if misfit < _TOL:
            break
        step = line.step(y, line.logs(y) - target)
        for _ in range(10):
            trial = y - step
            trial_misfit = _misfit(line, trial, target)
            if trial_misfit < misfit:
                break
            step = step / 2
        else:
            break
        y, misfit = trial, trial_misfit
    delta = float(np.max(np.abs(line.step(y, line.logs(y) - target)))) if np.isfinite(misfit) else np.inf
    return y, misfit, delta


def _track(line: _Line, y: Array, logs: Array) -> Array | None:
    """Newton's method along ``ln omega^2`` moving linearly from the spectrum of ``ln d = y`` to ``logs``."""
    start = line.logs(y)
    t, step = 0.0, 0.25
    while t < 1.0:
        step = min(step, 1.0 - t)
        found = _newton(line, y, start + (t + step) * (logs - start))
        if found is None:
            step /= 2
            if step < 1e-6:
                return None
            continue
        y, t, step = found, t + step, min(2 * step, 0.5)
    return y


def _least_squares(line: _Line, y: Array, logs: Array) -> Array | None:
    """Levenberg-Marquardt on ``ln eig - logs`` from ``y``: a root, or None when it stalls at a misfit."""
    from scipy.optimize import least_squares  # only here: keeps `import pendpaper` light

    def residual(z: Array) -> Array:
        return np.maximum(line.logs(z), -700.0) - logs

    with np.errstate(all="ignore"):
        try:
            fit = least_squares(residual, y, jac=line.jacobian, method="lm",
                                xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=500)
        except (ValueError, np.linalg.LinAlgError, ArithmeticError):
            return None
    if not (np.all(np.isfinite(fit.x)) and np.max(np.abs(fit.fun)) < 1e-10):
        return None
    polished = _newton(line, fit.x, logs)
    return fit.x if polished is None else polished


def _starts(line: _Line, logs: Array, hanging: Array, m: Array) -> list[Array]:
    """Starting ``ln d`` beyond ``PERMUTED_MAX_LINKS``: equal links, decoupled stages in order, reversed, shuffled."""
    equal = np.log(hanging / m)  # equal lengths, scaled below to the targets' mean
    equal += (logs - line.logs(equal)).mean()
    base = np.log(np.diag(line.h))
    shuffles = np.random.default_rng(0)
    n = m.size
    return [equal, logs - base, logs[::-1] - base,
            *(logs[shuffles.permutation(n)] - base for _ in range(SHUFFLED_STARTS))]


def _checked(frequencies: ArrayLike, masses: ArrayLike, pivot: str, cart_mass: float | None,
             g: float) -> tuple[Array, Array, float | None, float]:
    """The validated targets, masses, cart mass and g, with the necessary condition checked."""
    one_of("pivot", pivot, ("fixed", "cart", "tilt"))
    if pivot == "tilt":
        raise ValueError("pivot='tilt' is not supported: hinge springs couple next-but-one bobs, so the lengths "
                         "no longer set the springs of a line of masses (use 'fixed' or 'cart')")
    m = positive_array("masses", masses)
    target = positive_array("frequencies", frequencies)
    if m.size == 0:
        raise ValueError(f"masses must hold at least one link, got {masses!r}")
    if target.size != m.size:
        raise ValueError(f"frequencies must hold one value per mass ({m.size}), got {target.size}: {frequencies!r}")
    if pivot == "cart":
        if cart_mass is None:
            raise ValueError("cart_mass is required for pivot='cart', got None")
        cart_mass = positive("cart_mass", cart_mass)
    elif cart_mass is not None:
        raise ValueError(f"cart_mass applies only to pivot='cart', got {cart_mass!r} for pivot={pivot!r}")
    g = positive("g", g)
    if np.any(np.diff(target) <= 0):
        raise ValueError(f"frequencies must be strictly increasing (a chain's natural frequencies are distinct), "
                         f"got {frequencies!r}")
    bound = realizability_bound(m, cart_mass=cart_mass)
    if target[-1] / target[0] < bound * (1 - BOUNDARY_RTOL):
        raise ValueError(f"frequencies are not realizable with masses {m}: omega_{m.size} / omega_1 = "
                         f"{target[-1] / target[0]:.6g} must be >= {bound:.6g}, the least ratio any lengths give "
                         f"these masses (realizability_bound: met when every stage has the same frequency)")
    return target, m, cart_mass, g


def _homotopy_stages(line: _Line, logs: Array) -> tuple[list[Array], int]:
    """``ln d`` of every real positive root the homotopy reaches (polished, each once), and the paths lost.

    An end is a candidate if it is real (imaginary part below ``REAL_RTOL`` of each stage) and positive; it is
    a root if Newton's polish (:func:`_polish`) brings the dqds misfit in ``ln omega^2`` below
    ``2 ACCEPT_RTOL``.  Each polished end lies within ``2 delta`` of its root (:func:`_polish`), so two ends
    within ``2 (delta_1 + delta_2)`` may be one root (a double root is reached by two paths); they are
    counted once if within ``MERGE (delta_1 + delta_2)``, twice that (a margin for the terms beyond first
    order), or within the rounding of ``ln d``.  Distinct roots closer than that are not distinguishable at the accuracy
    reached (about ``sqrt(eps)`` apart: a double root to rounding).
    """
    scale, n = logs.mean(), logs.size
    ends, lost = all_solutions(line.h, np.exp(logs - scale))
    found: list[tuple[Array, float]] = []
    for d in ends:
        if np.any(np.abs(d.imag) > REAL_RTOL * np.abs(d)) or np.any(d.real <= 0):
            continue
        y, misfit, delta = _polish(line, np.log(d.real) + scale, logs)
        if misfit > 2 * ACCEPT_RTOL:
            continue
        rounding = 4 * n * np.finfo(float).eps * max(1.0, float(np.max(np.abs(y))))
        if not any(np.max(np.abs(y - z)) <= MERGE * (delta + dz) + rounding for z, dz in found):
            found.append((y, delta))
    return [y for y, _ in found], lost


def _chains(target: Array, m: Array, pivot: str, cart_mass: float | None, g: float) -> tuple[list[Chain], int]:
    """The chains found, most nearly uniform first (see :mod:`pendpaper.design`), and the homotopy paths lost.

    Each is accepted only if the forward solver (:func:`pendpaper.modal.natural_frequencies`, dqds) gives
    back the targets to ``ACCEPT_RTOL``.
    """
    line, logs, n = _Line(m, cart_mass), 2 * np.log(target), m.size
    lost = 0
    if n <= PERMUTED_MAX_LINKS:
        stages, lost = _homotopy_stages(line, logs)
    else:
        stages = []
        for start in _starts(line, logs, np.cumsum(m[::-1])[::-1], m):
            y = _track(line, start, logs)
            y = _least_squares(line, start, logs) if y is None else y
            if y is not None:
                stages.append(y)
                break
    lengths = [g * np.cumsum(m[::-1])[::-1] / (np.exp(y) * m) for y in stages]
    lengths.sort(key=lambda ell: (round(float(np.log(ell.max() / ell.min())), 9), tuple(-ell)))
    chains = [Chain(pivot, m, ell, cart_mass=cart_mass, g=g) for ell in lengths]
    first = int(pivot == "cart")
    return [c for c in chains if np.max(np.abs(natural_frequencies(c)[first:] / target - 1)) <= ACCEPT_RTOL], lost


@set_module("pendpaper.design")
def chain_for(
    frequencies: ArrayLike,
    masses: ArrayLike,
    *,
    pivot: Pivot = "fixed",
    cart_mass: float | None = None,
    g: float = STANDARD_GRAVITY,
) -> Chain:
    r"""A chain with the given bob masses whose natural frequencies are ``frequencies``.

    Parameters
    ----------
    frequencies : array_like, shape (n,)
        The targets, rad/s, strictly increasing; for a cart pivot the ``n`` non-zero ones
        (the rigid mode, 0, aside).
    masses : array_like, shape (n,)
        Bob masses :math:`m_1, \dots, m_n`, kg, top first.
    pivot : {"fixed", "cart"}
        A tilting pivot is not supported: its hinge springs couple next-but-one bobs, so the
        chain is no longer a line of masses and springs whose stiffnesses the lengths set.
    cart_mass : float, optional
        Required for, and only for, ``pivot="cart"``.
    g : float, default 9.81
        Gravitational acceleration, m/s² (the default of :class:`~pendpaper.model.Chain`).

    Returns
    -------
    Chain
        Of the solutions, the most nearly uniform (least :math:`\max l / \min l`; then the longer top
        link); see :mod:`pendpaper.design` and :func:`solutions`.

    Raises
    ------
    ValueError
        For bad input, or targets no positive lengths realize; the message states the condition that
        fails: frequencies not distinct, :math:`\omega_n / \omega_1` below :func:`realizability_bound`
        (the least ratio over all lengths; for :math:`n = 2` also sufficient), or no real positive solution among
        all :math:`n!` (``n <= PERMUTED_MAX_LINKS``) or on the continuation paths (beyond).

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.design.chain_for([2.0, 6.0], [1.0, 1.0])
    >>> c.lengths.round(6)
    array([2.083467, 0.641533])
    >>> pp.natural_frequencies(c).round(12)
    array([2., 6.])
    >>> pp.design.chain_for([2.0, 4.0], [1.0, 1.0])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: frequencies are not realizable with masses [1. 1.]: omega_2 / omega_1 = 2 must be >= 2.41421, ...
    """
    target, m, cart_mass, g = _checked(frequencies, masses, pivot, cart_mass, g)
    found, lost = _chains(target, m, pivot, cart_mass, g)
    if found:
        return found[0]
    n = m.size
    if n <= PERMUTED_MAX_LINKS:
        caveat = (f" ({lost} of the {factorial(n)} homotopy paths could not be followed or jumped: not a proof)"
                  if lost else "")
        raise ValueError(f"frequencies are not realizable with masses {m}: omega_{n} / omega_1 = "
                         f"{target[-1] / target[0]:.6g} passes the least ratio any lengths give these masses, "
                         f"{realizability_bound(m, cart_mass=cart_mass):.6g}, but none of the {factorial(n)} "
                         f"solutions of the design equations is real and positive (the targets lie past a "
                         f"fold){caveat}")
    raise ValueError(f"no positive lengths found for frequencies {target} with masses {m}: every one of the "
                     f"{SHUFFLED_STARTS + 3} continuation paths met a fold (n > {PERMUTED_MAX_LINKS}: not every "
                     f"solution is searched, so this does not prove the targets unrealizable)")


@set_module("pendpaper.design")
def solutions(
    frequencies: ArrayLike,
    masses: ArrayLike,
    *,
    pivot: Pivot = "fixed",
    cart_mass: float | None = None,
    g: float = STANDARD_GRAVITY,
) -> list[Chain]:
    """Every chain with these masses and frequencies, most nearly uniform first (``n <= PERMUTED_MAX_LINKS``).

    Arguments as for :func:`chain_for`.  Returns an empty list for targets that pass the necessary
    condition but no positive lengths realize.  Warns (``RuntimeWarning``) if a homotopy path was lost, as
    a chain may then be missing.

    Examples
    --------
    >>> import pendpaper as pp
    >>> [c.lengths.round(6).tolist() for c in pp.design.solutions([2.0, 6.0], [1.0, 1.0])]
    [[2.083467, 0.641533], [0.641533, 2.083467]]
    """
    target, m, cart_mass, g = _checked(frequencies, masses, pivot, cart_mass, g)
    if m.size > PERMUTED_MAX_LINKS:
        raise ValueError(f"masses must hold at most PERMUTED_MAX_LINKS = {PERMUTED_MAX_LINKS} links, got {m.size}")
    found, lost = _chains(target, m, pivot, cart_mass, g)
    if lost:
        warnings.warn(f"{lost} of the {factorial(m.size)} homotopy paths could not be followed or jumped to another "
                      f"path's root: chains may be missing", RuntimeWarning, stacklevel=2)
    return found
