"""Spectra of computed motions: a Kaiser-windowed FFT and its resolved peaks."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import instance, integer, vector
from ..modal import natural_frequencies
from ._integration import Trajectory

BOTTOM_X = "bottom-x"
"""The default signal: the bottom bob's horizontal position."""
KAISER_BETA = 14.0
"""Shape of the Kaiser window of :func:`spectrum`: side lobes below -105 dB."""
MAIN_LOBE = 4.6
r"""Half-width of that window's main lobe (its first zero), in resolution bins :math:`2\pi / \mathrm{duration}`."""


class Spectrum(NamedTuple):
    """One-sided amplitude spectrum: a sinusoid of amplitude ``a`` shows as a peak of height ``a``."""

    frequencies: NDArray[np.float64]
    """Angular frequencies, rad/s."""
    amplitude: NDArray[np.float64]
    """Amplitude, in the unit of the analysed signal."""


def _signal(trajectory: Trajectory, coordinate: int | str | ArrayLike) -> NDArray[np.float64]:
    nd = trajectory.chain.ndof
    if isinstance(coordinate, str):
        if coordinate != BOTTOM_X:
            raise ValueError(f"coordinate must be {BOTTOM_X!r}, an index 0..{nd - 1} or {nd} weights, "
                             f"got {coordinate!r}")
        return trajectory.bottom_x()
    if np.ndim(coordinate) == 0:
        return trajectory.q[:, integer("coordinate", coordinate, low=0, high=nd - 1)]
    return trajectory.q @ vector("coordinate", coordinate, nd)


@set_module("pendpaper.nonlinear")
def spectrum(trajectory: Trajectory, coordinate: int | str | ArrayLike = BOTTOM_X, *, pad: int = 8) -> Spectrum:
    """Amplitude spectrum of one coordinate of a trajectory (Kaiser window, ``beta = 14``).

    Parameters
    ----------
    trajectory : Trajectory
        From :func:`simulate`.  Its sampling must resolve the chain's highest
        natural frequency (Nyquist frequency above it).
    coordinate : int, "bottom-x" or array_like
        What to analyse: a coordinate index (0-based, paper order), the bottom
        bob's horizontal position, or a linear combination ``q @ weights`` (e.g.
        ``M @ phi_k`` for the modal coordinate of mode ``phi_k``).
    pad : int
        Zero-padding factor (>= 1): the spectrum is sampled ``pad`` times finer
        than the resolution ``trajectory.resolution``.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(1, "fixed")
    >>> s = pp.nonlinear.spectrum(pp.nonlinear.simulate(chain, [0.01], t_end=50.0))
    >>> f"{s.frequencies[s.amplitude.argmax()]:.2f}", f"{pp.natural_frequencies(chain)[0]:.2f}"
    ('3.13', '3.13')
    """
    instance("trajectory", trajectory, Trajectory, "a Trajectory from simulate()")
    pad = integer("pad", pad, low=1)
    dt = trajectory.t[1] - trajectory.t[0]
    highest = natural_frequencies(trajectory.chain)[-1]
    if highest >= np.pi / dt:
        raise ValueError(f"trajectory sampling is too coarse: Nyquist frequency {np.pi / dt:.4g} rad/s is below "
                         f"the highest natural frequency {highest:.4g} rad/s; simulate with more samples")
    x = _signal(trajectory, coordinate)
    window = np.kaiser(x.size, KAISER_BETA)
    size = pad * x.size
    centred = x - (window @ x) / window.sum()  # no DC in the windowed record
    amp = 2.0 * np.abs(np.fft.rfft(centred * window, n=size)) / window.sum()
    return Spectrum(2.0 * np.pi * np.fft.rfftfreq(size, dt), amp)


@set_module("pendpaper.nonlinear")
def peak_frequencies(
    trajectory: Trajectory, count: int | None = None, coordinate: int | str | ArrayLike = BOTTOM_X, *, pad: int = 8
) -> NDArray[np.float64]:
    """The ``count`` largest spectral peaks, refined by parabolic interpolation of the log spectrum.

    A local maximum closer than the window's main-lobe half-width to a larger
    peak is its side lobe and is skipped; peaks closer than that are not resolved.

    Parameters
    ----------
    trajectory, coordinate, pad
        As for :func:`spectrum`.
    count : int, optional
        How many peaks (>= 1); default ``chain.n``, the number of oscillating modes.

    Returns
    -------
    ndarray, shape (count,)
        Peak frequencies in rad/s, ascending.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(2, "fixed")
    >>> q0 = pp.nonlinear.excite_modes(chain, 0.01, modes=[1, 2])
    >>> trajectory = pp.nonlinear.simulate(chain, q0, t_end=50.0)
    >>> pp.nonlinear.peak_frequencies(trajectory, 2).round(3)
    array([2.397, 5.787])
    >>> pp.natural_frequencies(chain).round(3)
    array([2.397, 5.787])
    """
    spec = spectrum(trajectory, coordinate, pad=pad)
    count = trajectory.chain.n if count is None else integer("count", count, low=1)
    a = spec.amplitude
    inner = np.flatnonzero((a[1:-1] > a[:-2]) & (a[1:-1] >= a[2:])) + 1
    lobe = MAIN_LOBE * pad
    top: list[int] = []
    for i in inner[np.argsort(a[inner])[::-1]]:
        if all(abs(i - j) > lobe for j in top):
            top.append(int(i))
            if len(top) == count:
                break
    else:
        raise ValueError(f"count={count} but the spectrum has only {len(top)} resolved peaks")
    top = np.sort(top)
    y0, y1, y2 = (np.log(a[top + s]) for s in (-1, 0, 1))
    shift = 0.5 * (y0 - y2) / (y0 - 2.0 * y1 + y2)
    step = spec.frequencies[1]
    return spec.frequencies[top] + shift * step
