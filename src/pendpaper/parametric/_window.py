"""The Floquet multipliers of a vertically driven chain, and the window of drive frequencies that holds it upright."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit, from_angular, to_angular
from .._namespace import set_module
from .._validation import ArgumentTypeError, one_of, positive
from .._validation import chain as check_chain
from ..model import Chain
from ._floquet import hill_multipliers, monodromy_multipliers
from ._system import Linear, linear

METHODS = ("monodromy", "hill")
"""How :func:`multipliers` computes: the half-period map of a symplectic integrator, or Hill's method."""
STABILITY_TOL = 1e-7
"""The chain is stable where every multiplier has ``|lambda| <= 1 + STABILITY_TOL``."""
FREQUENCY_LIMIT = 100.0
""":func:`upright_window` scans drive frequencies up to this many times the larger of the averaged (Kapitza)
threshold and the highest natural frequency of the hanging chain; stable there, its window has no upper end."""
SCAN_POINTS = 96
"""Drive frequencies of :func:`upright_window`'s first scan (geometric)."""
WINDOW_RTOL = 1e-9
"""Relative width to which :func:`upright_window` brackets each end of the window."""
_SPLIT = 15  # interior points per bracket and refinement


def _grid(values: ArrayLike, name: str, unit: str | None = None) -> NDArray[np.float64]:
    """``values`` as a float array (any shape) of positive finite numbers, in rad/s if ``unit`` is given.

    A string, a boolean or anything not made of real numbers is an :class:`ArgumentTypeError`; a number that is
    not finite or not positive a :class:`ValueError`.
    """
    try:
        raw = np.asarray(values)
    except (TypeError, ValueError):  # ragged
        raw = np.array(object())
    if isinstance(values, (str, bytes)) or raw.dtype == bool or not np.issubdtype(raw.dtype, np.number) \
            or np.iscomplexobj(raw):
        raise ArgumentTypeError(f"{name} must be real numbers, got {values!r}")
    arr = raw.astype(float) if unit is None else np.asarray(to_angular(raw.astype(float), unit), dtype=float)
    if not np.all(np.isfinite(arr)) or not np.all(arr > 0):
        raise ValueError(f"{name} must be positive finite numbers, got {values!r}")
    return arr


def _multipliers(parts: Linear, amplitude: NDArray[np.float64], frequency: NDArray[np.float64], upright: bool,
                 method: str = "monodromy") -> NDArray[np.complex128]:
    """Multipliers of every (amplitude, frequency) pair (flat arrays of one length), shape ``(B, 2n)``."""
    p0, p1 = parts.hill(amplitude, frequency, upright)
    return (monodromy_multipliers if method == "monodromy" else hill_multipliers)(p0, p1)


def spectral_radius(parts: Linear, amplitude: NDArray[np.float64], frequency: NDArray[np.float64],
                    upright: bool) -> NDArray[np.float64]:
    """The largest ``|lambda|`` of every (amplitude, frequency) pair, flat arrays of one length."""
    return np.abs(_multipliers(parts, amplitude, frequency, upright)).max(axis=-1)


@set_module("pendpaper.parametric")
def multipliers(chain: Chain, amplitude: ArrayLike, frequency: ArrayLike, *, upright: bool = False,
                unit: str = "rad/s", method: str = "monodromy") -> NDArray[np.complex128]:
    r"""The Floquet multipliers of a chain whose pivot moves vertically as ``y0(t) = a cos(Omega t)``.

    The linearized chain about the hanging (or the upright) state is a linear system with the drive's
    period :math:`2\pi / \Omega`; its monodromy matrix maps the state over one period, and its eigenvalues, the
    multipliers, say how a small motion grows per period: stable where every :math:`|\lambda| \le 1`.  They come
    in pairs :math:`\lambda`, ``1/lambda`` (the system is Hamiltonian), so a stable chain has every multiplier on
    the unit circle.  For a cart, the cart's rigid-body pair (+1, +1) is left out: the cart's momentum is
    conserved, and the ``2n`` multipliers are those of the link angles.

    Parameters
    ----------
    chain : Chain
        Any pivot; the tilt pivot's hinge springs are kept (their rest angle at the equilibrium studied).
    amplitude : float or array_like
        The pivot's amplitude ``a``, m (> 0).
    frequency : float or array_like
        The drive frequency :math:`\Omega` (> 0), in ``unit``; broadcast against ``amplitude``.
    upright : bool
        About the upright state (every link above the pivot) instead of the hanging one.
    unit : {"rad/s", "Hz"}
        The unit of ``frequency``.
    method : {"monodromy", "hill"}
        The half-period map of a sixth-order symplectic integrator (accurate to about 1e-10 relative in
        the multipliers), or Hill's method (harmonic balance), which shares nothing with it but the
        matrices; they agree to 1e-8 in the spectral radius.

    Returns
    -------
    ndarray of complex, shape ``broadcast(amplitude, frequency).shape + (2n,)``
        By decreasing modulus.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> pendulum = pp.Chain.fixed([1.0], [1.0])
    >>> up = pp.parametric.multipliers(pendulum, 0.05, [60.0, 120.0], upright=True)
    >>> np.abs(up).max(axis=-1).round(6)        # held up at 120 rad/s, not at 60 (Kapitza: 88.6 rad/s)
    array([1.273822, 1.      ])
    """
    chain = check_chain("chain", chain)
    one_of("method", method, METHODS)
    a = _grid(amplitude, "amplitude")
    w = _grid(frequency, "frequency", check_unit(unit))
    a, w = np.broadcast_arrays(a, w)
    lam = _multipliers(linear(chain), a.ravel(), w.ravel(), bool(upright), method)
    return lam.reshape(*a.shape, lam.shape[-1])


def _stable(parts: Linear, amplitude: float, frequency: NDArray[np.float64]) -> NDArray[np.bool_]:
    a = np.full(frequency.size, amplitude)
    return spectral_radius(parts, a, frequency, True) <= 1.0 + STABILITY_TOL


def _refine(parts: Linear, amplitude: float, brackets: list[tuple[float, float]],
            stable_low: list[bool]) -> list[float]:
    """Each bracket ``(lo, hi)`` across which stability changes narrowed to :data:`WINDOW_RTOL`, all at once."""
    brackets = list(brackets)
    while brackets and max(hi / lo - 1.0 for lo, hi in brackets) > WINDOW_RTOL:
        points = [np.geomspace(lo, hi, _SPLIT + 2)[1:-1] for lo, hi in brackets]
        verdict = _stable(parts, amplitude, np.concatenate(points)).reshape(len(brackets), _SPLIT)
        narrowed = []
        for (lo, hi), inner, side, ok in zip(brackets, points, stable_low, verdict, strict=True):
            change = np.flatnonzero(ok != side)  # the first inner point on the other side
            j = int(change[0]) if change.size else _SPLIT
            narrowed.append((float(inner[j - 1]) if j > 0 else lo, float(inner[j]) if j < _SPLIT else hi))
        brackets = narrowed
    return [float(np.sqrt(lo * hi)) for lo, hi in brackets]


@set_module("pendpaper.parametric")
def upright_window(chain: Chain, amplitude: float, *, unit: str = "rad/s") -> tuple[float, float]:
    r"""The drive frequencies ``(low, high)`` between which a vertically driven pivot holds the chain upright.

    Kapitza's pendulum, for any chain: the pivot moves as :math:`y_0 = a \cos(\Omega t)` and the upright state is
    stable (every Floquet multiplier of :func:`multipliers` on the unit circle) for ``low < Omega < high``.
    For one link of length ``l``, ``low`` tends to Kapitza's :math:`\sqrt{2 g l} / a` as :math:`a / l \to 0`, with a
    relative excess :math:`\tfrac{7}{32} (a/l)^2`; for ``N`` links without hinge springs, to Acheson's
    ``sqrt(2) g / (a omega_1)`` (:math:`\omega_1` the lowest frequency of the hanging chain), and the window
    reaches to infinity while :math:`a < 0.454\, g / \omega_N^2`.  Each end is found to 1e-9 relative (within the
    multipliers' own accuracy, far better than 1e-6).

    The drive frequencies are scanned up to 100 times the larger of the averaged
    (Kapitza) threshold and the hanging chain's highest natural frequency; the window reported is the stable
    band of the highest drive frequencies (the one the averaged theory describes).

    Parameters
    ----------
    chain : Chain
        Any pivot (a cart: the cart free to move, its momentum zero).
    amplitude : float
        The pivot's amplitude ``a``, m (> 0).
    unit : {"rad/s", "Hz"}
        The unit of the result.

    Returns
    -------
    (float, float)
        ``low`` and ``high``; ``high`` is ``inf`` when the chain is still stable at the scan's limit;
        ``low`` is 0 when hinge springs alone hold the chain up and no resonance tongue cuts the band below;
        both are ``nan`` when no drive frequency scanned holds it up.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> low, high = pp.parametric.upright_window(pp.Chain.fixed([1.0], [1.0]), 0.01)
    >>> kapitza = np.sqrt(2 * 9.81 * 1.0) / 0.01  # sqrt(2 g l) / a
    >>> float(low / kapitza - 1)                # its excess, (7/32)(a/l)^2 = 2.19e-05 # doctest: +ELLIPSIS
    2.18...e-05
    >>> high
    inf
    """
    chain = check_chain("chain", chain)
    a = positive("amplitude", amplitude)
    unit = check_unit(unit)
    parts = linear(chain)
    kapitza = parts.kapitza(a)
    top = float(parts.hanging_frequencies()[-1])
    if kapitza > 0:
        start = 0.25 * kapitza
    else:  # held up by its hinges: from half its slowest upright frequency (below it the drive is quasi-static)
        start = 0.5 * float(np.sqrt(np.linalg.eigvalsh(parts.stiffness(True))[0]))
    stop = FREQUENCY_LIMIT * max(kapitza, top)
    grid = np.geomspace(start, stop, SCAN_POINTS)
    ok = _stable(parts, a, grid)
    for _ in range(3):  # stable down to the scan's start: look lower
        if not ok[0] or kapitza == 0:
            break
        lower = np.geomspace(grid[0] / 16, grid[0], 25)[:-1]
        grid, ok = np.concatenate((lower, grid)), np.concatenate((_stable(parts, a, lower), ok))
    if not ok.any():
        return (float("nan"), float("nan"))
    last = int(np.flatnonzero(ok)[-1])
    first = last
    while first > 0 and ok[first - 1]:
        first -= 1
    brackets, sides = [], []
    if first > 0:
        brackets.append((float(grid[first - 1]), float(grid[first])))
        sides.append(False)
    if last < grid.size - 1:
        brackets.append((float(grid[last]), float(grid[last + 1])))
        sides.append(True)
    ends = _refine(parts, a, brackets, sides)
    low = ends.pop(0) if first > 0 else (0.0 if kapitza == 0 else float(grid[0]))
    high = ends.pop(0) if last < grid.size - 1 else float("inf")
    return (float(from_angular(np.float64(low), unit)), float(from_angular(np.float64(high), unit)))

