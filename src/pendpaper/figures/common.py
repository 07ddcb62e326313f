"""Figure builders shared by the parametric-study figures (8-50).

Most of the paper's figures vary one parameter of a chain and plot every
natural frequency against it; :func:`sweep_figure` draws those.  The figures on
adding links plot the tracked mode against the number of links:
:func:`growth_figure`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from ..chain import Chain
from ..sweep import grow, vary
from .style import new_figure, plot_modes

PARAMETER_AXIS = {
    "mass": "mass $m_{{{k}}}$ (kg)",
    "length": "length $l_{{{k}}}$ (m)",
    "stiffness": "hinge stiffness $k_{{r{k}}}$ (N m/rad)",
    "cart_mass": "cart mass $m_0$ (kg)",
    "mass_scale": "mass scale factor (all masses and the cart)",
    "g": "gravitational acceleration $g$ (m/s$^2$)",
}
PIVOT_NAME = {"fixed": "fixed pivot", "cart": "translating pivot (cart)", "tilt": "tilting pivot"}


def axis_label(parameter: str, link: int | None = None) -> str:
    """The x-axis label of a sweep of ``parameter`` (of link ``link``)."""
    if parameter not in PARAMETER_AXIS:
        raise ValueError(f"parameter must be one of {tuple(PARAMETER_AXIS)}, got {parameter!r}")
    return PARAMETER_AXIS[parameter].format(k=link)


def sweep_figure(
    chain: Chain,
    parameter: str,
    values: ArrayLike,
    *,
    link: int | None = None,
    title: str = "",
    highlight: Sequence[int] = (),
    legend: bool | None = None,
) -> Figure:
    """Every non-zero natural frequency of ``chain`` against one swept parameter.

    The cart's rigid-body zero is left out; curves are modes ``omega_1 < omega_2 < ...``.
    """
    x = np.asarray(values, dtype=float)
    omega = vary(chain, parameter, x, link=link)
    if chain.pivot == "cart":
        omega = omega[:, 1:]
    fig, (ax,) = new_figure()
    plot_modes(ax, x, omega, xlabel=axis_label(parameter, link), highlight=highlight, legend=legend,
               title=title or f"{chain.n}-pendulum, {PIVOT_NAME[chain.pivot]}")
    return fig


def growth_figure(
    chain: Chain,
    added: Sequence[int],
    where: str,
    mode: int,
    *,
    title: str = "",
) -> tuple[Figure, np.ndarray]:
    """The tracked mode's frequency as links are added ``where`` ("below" or "above").

    Adding ``a`` links above shifts the selected pendulum's number, so the mode
    tracked is ``mode + a`` above and ``mode`` below (the paper's reading of "the
    selected pendulum", see Sect. 6.1.1).  Returns the figure and the tracked values.
    """
    counts = np.asarray(added, dtype=int)
    spectra = grow(chain, counts, where)
    offset = int(chain.pivot == "cart")
    shift = counts if where == "above" else np.zeros_like(counts)
    tracked = np.array([w[offset + mode - 1 + a] for w, a in zip(spectra, shift, strict=True)])
    fig, (ax,) = new_figure()
    ax.plot(chain.n + counts, tracked, marker="o", markersize=3.5)
    ax.set_xlabel(f"number of pendulums $n$ (links added {where})")
    ax.set_ylabel(r"angular frequency $\omega$ (rad/s)")
    ax.set_title(title or f"selected pendulum, {PIVOT_NAME[chain.pivot]}")
    return fig, tracked
