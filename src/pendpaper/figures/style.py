"""One figure style for every figure of the book: fonts, sizes, colours, labels.

Frequencies are angular frequencies in rad/s and curves are the normal modes
``omega_1 < omega_2 < ...`` -- what the paper calls "the frequency of the k-th
pendulum".
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import matplotlib as mpl
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from .._validation import one_of

OMEGA_LABEL = r"angular frequency $\omega$ (rad/s)"
WIDTH_IN = {"single": 5.0, "wide": 7.2}

RC = {
    "figure.dpi": 110,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "font.size": 10,
    "axes.titlesize": 10.5,
    "axes.labelsize": 10,
    "legend.fontsize": 8.5,
    "xtick.labelsize": 9,
    "ytick.labelsize": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "lines.linewidth": 1.6,
    "mathtext.fontset": "dejavusans",
    "svg.fonttype": "none",
    "pdf.fonttype": 42,
}


@contextmanager
def paper_style() -> Iterator[None]:
    """Context in which every figure of the book is drawn."""
    with mpl.rc_context(RC):
        yield


def new_figure(width: str = "single", aspect: float = 0.68, ncols: int = 1) -> tuple[Figure, np.ndarray]:
    """A figure in the book's style with ``ncols`` axes side by side (returned as an array).

    The figure is a bare :class:`~matplotlib.figure.Figure`, not registered with
    pyplot: a notebook shows it once (as the cell's value), and nothing leaks when
    many figures are written from the command line.
    """
    w = WIDTH_IN[one_of("width", width, sorted(WIDTH_IN))]
    with paper_style():
        fig = Figure(figsize=(w, w * aspect * (1 if ncols == 1 else 1.6 / ncols)), layout="constrained")
        axes = fig.subplots(1, ncols, squeeze=False)
    return fig, axes[0]


def mode_label(k: int) -> str:
    """Legend label of the k-th non-zero mode (1-based): ``$\\omega_k$``."""
    return rf"$\omega_{{{k}}}$"


def mode_colors(count: int) -> list[tuple[float, float, float, float]]:
    """Distinct colours for ``count`` modes: a qualitative palette up to 10, a colormap beyond."""
    if count <= 10:
        cmap = mpl.colormaps["tab10"]
        return [cmap(i) for i in range(count)]
    cmap = mpl.colormaps["viridis"]
    return [cmap(x) for x in np.linspace(0.0, 0.92, count)]


def plot_modes(
    ax: Axes,
    x: ArrayLike,
    omega: ArrayLike,
    *,
    first_mode: int = 1,
    xlabel: str = "",
    title: str = "",
    legend: bool | None = None,
    highlight: Sequence[int] = (),
    **line_kw: object,
) -> list:
    """Plot frequency branches ``omega[:, j]`` against ``x``, labelled ``omega_{first_mode + j}``.

    Parameters
    ----------
    ax : Axes
        Where to draw.
    x : array_like, shape (p,)
        The swept parameter.
    omega : array_like, shape (p, m)
        Frequencies in rad/s, one column per mode, ascending along a row.  Drop a
        cart's rigid-body column before calling.
    first_mode : int
        Mode number of the first column.
    highlight : sequence of int
        Mode numbers drawn thicker (e.g. the mode a figure's text discusses).
    legend : bool, optional
        Default: a legend for up to 13 modes, a colour bar-like note beyond.
    """
    x = np.asarray(x, dtype=float)
    omega = np.asarray(omega, dtype=float)
    if omega.ndim == 1:
        omega = omega[:, None]
    colors = mode_colors(omega.shape[1])
    lines = []
    for j in range(omega.shape[1]):
        k = first_mode + j
        kw = {"color": colors[j], "label": mode_label(k), **line_kw}
        if k in highlight:
            kw["linewidth"] = 2.6
        lines += ax.plot(x, omega[:, j], **kw)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(OMEGA_LABEL)
    if title:
        ax.set_title(title)
    mode_legend(ax, omega.shape[1], first_mode=first_mode, legend=legend)
    return lines


def mode_legend(ax: Axes, count: int, *, first_mode: int = 1, legend: bool | None = None) -> None:
    """The legend of ``count`` mode curves (and of every other labelled artist on ``ax``).

    The legend goes to the right of the axes, where it hides no curve.  With
    ``legend`` false (default: more than 13 modes) a note naming the lowest and
    highest mode is written instead.  Calling it again with ``legend=True``
    rebuilds the legend after more labelled artists were drawn.
    """
    if legend is None:
        legend = count <= 13
    if legend:
        entries = len(ax.get_legend_handles_labels()[1])
        ax.legend(frameon=False, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
                  ncols=1 if entries <= 13 else 2, columnspacing=1.0)
    else:
        last = first_mode + count - 1
        note = rf"modes $\omega_{{{first_mode}}}$ (lowest curve) to $\omega_{{{last}}}$ (highest)"
        ax.text(0.99, 0.01, note, transform=ax.transAxes, ha="right", va="bottom", fontsize=8)


def notebook_setup(dpi: int = 150) -> None:
    """Make notebooks show the book's figures: PNG at ``dpi``, the book's rc applied.

    Figures are bare :class:`~matplotlib.figure.Figure` objects (see
    :func:`new_figure`), so IPython needs a formatter for them; call this once at
    the top of a notebook.
    """
    from matplotlib_inline.backend_inline import set_matplotlib_formats

    mpl.rcParams.update(RC)
    set_matplotlib_formats("png", dpi=dpi, bbox_inches="tight")
