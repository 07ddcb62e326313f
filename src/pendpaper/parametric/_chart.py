r"""The Ince-Strutt chart: stability over the drive's amplitude and frequency, and the tongues theory predicts.

**The tongues.**  In the hanging chain's mass-normalized modes ``eta`` (:math:`\omega_i` its natural frequencies
without the drive), the vertical drive is the parametric forcing

    eta_i'' + omega_i^2 eta_i - (a Omega^2 / g) cos(Omega t) sum_j B_ij eta_j = 0,   B = U^T A_g U,

``U`` the modes of ``A_h + A_g`` (:mod:`._system`).  Near ``Omega = omega_i + omega_j`` the method of multiple
scales gives, for the slow amplitudes ``A_i`` of ``exp(i omega_i t)``, ``2 i omega_i A_i' = (e B_ij / 2)
conj(A_j) exp(i sigma t)`` with ``e = a Omega^2 / g`` and the detuning ``sigma = Omega - omega_i - omega_j``, and
the same with ``i`` and ``j`` exchanged; the two grow where ``sigma^2 < e^2 B_ij^2 / (4 omega_i omega_j)``.
So each tongue of the first order has the width in frequency

    Delta Omega = (a Omega_0^2 / g) |B_ij| / sqrt(omega_i omega_j),   Omega_0 = omega_i + omega_j,

the principal tongue ``i = j`` at ``2 omega_i`` included (``B_ii = omega_i^2`` without hinge springs:
``Delta Omega = 4 a omega_i^3 / g``, Mathieu's ``q``-wide tongue).  At ``Omega = omega_j - omega_i`` the same
calculation gives ``lambda^2 = -(e^2 B_ij^2 / (16 omega_i omega_j)) - sigma^2 / 4 < 0``: no growth, no tongue
(the two modes have the same Krein signature).  The tongues of order ``k``, at ``(omega_i + omega_j) / k``, are
``O(a^k)`` wide.  Without hinge springs ``A_g`` is the stiffness itself, ``B`` is diagonal, and there are no
combination tongues at all: the drive acts on each mode alone (the modes decouple into Mathieu equations).
The tilt pivot's hinge springs couple them and open the combination tongues.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit
from .._namespace import require, set_module
from .._validation import chain as check_chain
from .._validation import integer
from ..model import Chain
from ._system import linear
from ._window import STABILITY_TOL, _grid, spectral_radius

if TYPE_CHECKING:
    from matplotlib.axes import Axes

ACHESON_BETA = 0.450
"""Acheson's (1993) bound on ``beta = a omega_N^2 / g`` for the upright N-pendulum in the limit of a fast drive
(the Mathieu boundary ``b_1 = 0`` from its truncated series; the exact value is 0.454)."""


class Tongue(NamedTuple):
    """A resonance tongue of the hanging chain, as first-order perturbation theory predicts it.

    Attributes
    ----------
    label : str
        ``"2ω1"``, ``"ω1+ω2"``, ``"ω2/1"``...: its centre in the chain's natural frequencies.
    modes : (int, int)
        The modes ``(i, j)`` it couples, 1-based (``i == j``: a principal tongue).
    order : int
        ``k``: the tongue sits at ``(omega_i + omega_j) / k``.
    centre : float
        Its centre at zero amplitude, rad/s.
    slope : float
        ``d(Delta Omega)/da`` at zero amplitude, (rad/s)/m: the first-order width per metre of amplitude
        (``nan`` for ``order > 1``, whose width is ``O(a^order)``).
    """

    label: str
    modes: tuple[int, int]
    order: int
    centre: float
    slope: float

    def width(self, amplitude: float) -> float:
        """The first-order width in drive frequency at ``amplitude`` (m), rad/s."""
        return self.slope * amplitude


@dataclass(frozen=True, eq=False)
class Chart:
    r"""An Ince-Strutt chart: the spectral radius of the Floquet multipliers over amplitude and drive frequency.

    Attributes
    ----------
    chain : Chain
    upright : bool
        About the upright state (else the hanging one).
    amplitudes : ndarray, 1-D
        The pivot's amplitudes ``a``, m.
    frequencies : ndarray, 1-D
        The drive frequencies :math:`\Omega`, rad/s.
    radius : ndarray, shape ``(amplitudes.size, frequencies.size)``
        The largest ``|lambda|``: the growth of the fastest-growing motion per drive period.

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.parametric.chart(pp.Chain.tilt([1, 2], [1, 0.5], [1, 3]), [0.05], [4.0, 7.0, 10.0])
    >>> c.radius.shape, [t.label for t in c.tongues()]   # the hinges open a combination tongue
    ((1, 3), ['2ω1', 'ω1+ω2', '2ω2'])
    """

    chain: Chain
    upright: bool
    amplitudes: NDArray[np.float64]
    frequencies: NDArray[np.float64]
    radius: NDArray[np.float64]

    @property
    def stable(self) -> NDArray[np.bool_]:
        r"""Where every multiplier is on the unit circle: :math:`|\lambda| \le 1 + 10^{-7}`."""
        return self.radius <= 1.0 + STABILITY_TOL

    @property
    def natural_frequencies(self) -> NDArray[np.float64]:
        """The hanging chain's natural frequencies without the drive (the cart's 0 left out), rad/s."""
        return linear(self.chain).hanging_frequencies()

    def tongues(self, order: int = 1) -> tuple[Tongue, ...]:
        r"""The resonance tongues of orders ``1 ... order`` (hanging chain), by centre; none for the upright one.

        A combination tongue is listed where its coupling :math:`B_{ij}` is not zero (to :math:`10^{-12}` of the
        largest); the difference tongues, at :math:`\omega_j - \omega_i`, are absent: there the two modes have
        the same Krein signature, and the multiple-scales growth rate is imaginary (no growth, no tongue).
        """
        order = integer("order", order, low=1)
        if self.upright:
            return ()
        parts = linear(self.chain)
        omega2, modes = np.linalg.eigh(parts.stiffness(False))
        omega = np.sqrt(np.clip(omega2, 0.0, None))
        coupling = modes.T @ parts.a_gravity @ modes
        floor = 1e-12 * np.abs(coupling).max()
        found = []
        for i in range(omega.size):
            for j in range(i, omega.size):
                if i != j and abs(coupling[i, j]) <= floor:
                    continue
                centre = omega[i] + omega[j]
                name = f"2ω{i + 1}" if i == j else f"ω{i + 1}+ω{j + 1}"
                slope = centre**2 / parts.g * abs(coupling[i, j]) / np.sqrt(omega[i] * omega[j])
                for k in range(1, order + 1):
                    label = name if k == 1 else f"({name})/{k}"
                    found.append(Tongue(label, (i + 1, j + 1), k, float(centre / k), float(slope) if k == 1
                                        else float("nan")))
        return tuple(sorted(found, key=lambda t: t.centre))

    def to_csv(self) -> str:
        """The chart as CSV text: ``#`` comment lines, a header, one row per (amplitude, frequency) point.

        Columns: ``amplitude (m)``, ``frequency (rad/s)``, ``frequency (Hz)``, ``spectral radius``, ``stable``
        (1 or 0); numbers written with ``repr``, so they read back exactly
        (``numpy.loadtxt(path, delimiter=",", comments="#", skiprows=...)`` or pandas' ``comment="#"``).
        """
        out = io.StringIO()
        state = "upright" if self.upright else "hanging"
        out.write(f"# Ince-Strutt chart of the {state} chain {self.chain!r}\n")
        out.write("# pivot driven vertically, y0 = a cos(Omega t); spectral radius: largest |Floquet multiplier|\n")
        out.write("amplitude (m),frequency (rad/s),frequency (Hz),spectral radius,stable\n")
        for i, a in enumerate(self.amplitudes):
            for j, w in enumerate(self.frequencies):
                out.write(f"{float(a)!r},{float(w)!r},{float(w / (2 * np.pi))!r},{float(self.radius[i, j])!r},"
                          f"{int(self.stable[i, j])}\n")
        return out.getvalue()

    def plot(self, ax: Axes | None = None, *, tongues: bool = True) -> Axes:
        r"""The chart on ``ax`` (or a new figure): unstable points shaded by :math:`\ln|\lambda|` a period, stable
        ones white; labelled tongue centres (hanging) or the averaged threshold and Acheson's bound (upright).

        Returns
        -------
        Axes
        """
        plt = require("matplotlib.pyplot", "Chart.plot()", "figures")
        from matplotlib.colors import LogNorm

        if ax is None:
            ax = plt.figure().gca()
        growth = np.log(np.maximum(self.radius, 1.0))
        shade = np.where(self.stable, np.nan, np.maximum(growth, 1e-3))
        mesh = ax.pcolormesh(self.frequencies, self.amplitudes, shade, shading="nearest", cmap="Reds",
                             norm=LogNorm(1e-3, max(1.0, float(np.nanmax(shade, initial=1.0)))), rasterized=True)
        ax.figure.colorbar(mesh, ax=ax, label=r"growth per period $\ln|\lambda|$", pad=0.12)
        ax.set_xlim(self.frequencies[0], self.frequencies[-1])
        ax.set_ylim(self.amplitudes[0], self.amplitudes[-1])
        ax.set_xlabel(r"drive frequency $\Omega$ (rad/s)")
        ax.set_ylabel(r"pivot amplitude $a$ (m)")
        if tongues and not self.upright:
            for t in self.tongues(order=2):
                if self.frequencies[0] < t.centre < self.frequencies[-1]:
                    ax.axvline(t.centre, color="0.35", lw=0.6, ls=":")
                    ax.text(t.centre, self.amplitudes[-1], t.label, rotation=90, ha="right", va="top", fontsize=9)
        elif tongues:
            parts = linear(self.chain)
            a = np.geomspace(self.amplitudes[0], self.amplitudes[-1], 200)
            ax.plot([parts.kapitza(x) for x in a], a, color="0.2", lw=1.0, ls="--",
                    label="averaged (Kapitza) threshold")
            if not np.any(parts.hinge):
                limit = ACHESON_BETA * parts.g / parts.hanging_frequencies()[-1] ** 2
                ax.axhline(limit, color="0.2", lw=1.0, ls=":", label=r"Acheson: $a = 0.450\,g/\omega_N^2$")
            ax.legend(loc="lower left", fontsize=9, frameon=True)
        return ax


@set_module("pendpaper.parametric")
def chart(chain: Chain, amplitudes: ArrayLike, frequencies: ArrayLike, *, upright: bool = False,
          unit: str = "rad/s") -> Chart:
    r"""The Ince-Strutt chart of a chain on a vertically driven pivot: stability over amplitude and frequency.

    Every point is one Floquet computation (:func:`multipliers`), all of them vectorized; a 40 x 40 chart
    of a triple pendulum takes about a second.

    Parameters
    ----------
    chain : Chain
    amplitudes : array_like, 1-D
        The pivot's amplitudes ``a``, m (> 0).
    frequencies : array_like, 1-D
        The drive frequencies :math:`\Omega` (> 0), in ``unit``.
    upright : bool
        About the upright state instead of the hanging one.
    unit : {"rad/s", "Hz"}
        The unit of ``frequencies`` (the chart holds rad/s).

    Returns
    -------
    Chart
        With ``.radius``, ``.stable``, ``.tongues()``, ``.plot()`` and ``.to_csv()``.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> c = pp.parametric.chart(pp.Chain.fixed([1.0], [1.0]), [0.02, 0.1], [6.0, 6.26, 9.0])
    >>> c.stable                                 # the principal tongue at 2 omega = 6.26 rad/s
    array([[ True, False,  True],
           [False, False,  True]])
    >>> [(t.label, round(t.centre, 3), round(t.width(0.02), 4)) for t in c.tongues()]
    [('2ω1', 6.264, 0.2506)]
    """
    chain = check_chain("chain", chain)
    a = _grid(amplitudes, "amplitudes")
    w = _grid(frequencies, "frequencies", check_unit(unit))
    if a.ndim != 1 or w.ndim != 1:
        raise ValueError(f"amplitudes and frequencies must be one-dimensional, got shapes {a.shape} and {w.shape}")
    grid_a, grid_w = np.meshgrid(a, w, indexing="ij")
    radius = spectral_radius(linear(chain), grid_a.ravel(), grid_w.ravel(), bool(upright)).reshape(grid_a.shape)
    return Chart(chain, bool(upright), a, w, radius)
