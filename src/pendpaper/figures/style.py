r"""One figure style for every figure of the book: fonts, sizes, colours, labels.

Frequencies are angular frequencies in rad/s and curves are the normal modes
:math:`\omega_1 < \omega_2 < \dots` -- what the paper calls "the frequency of the k-th
pendulum"; every frequency axis has a twin in Hz, :math:`f = \omega / 2\pi`
(:func:`hz_axis`).

Every figure is drawn for the book's text column: :data:`COLUMN_IN` wide, its
smallest text :data:`MIN_FONT_PT`.  A phone shows the column about
:data:`PHONE_COLUMN_PX` CSS pixels wide, where that text is
``MIN_FONT_PT / 72 * PHONE_COLUMN_PX / COLUMN_IN`` = 9.5 px high (at least 9 px,
the smallest a reader reads without zooming); the notebooks write PNGs at
150 dpi, about 690 px wide, sharp on a phone's 2x screen and at their natural
size in a desktop's column.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from io import BytesIO

import matplotlib as mpl
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.transforms import ScaledTranslation
from numpy.typing import ArrayLike

from .._validation import one_of

OMEGA_LABEL = r"angular frequency $\omega$ (rad/s)"
HZ_LABEL = r"frequency $f = \omega/2\pi$ (Hz)"
COLUMN_IN = 4.5
"""Width of every figure, inches: the text column (the saved PNG is cropped to what is drawn)."""
MIN_FONT_PT = 9.0
"""The smallest font size of any text in a figure, points."""
PHONE_COLUMN_PX = 342
"""CSS pixels a 390 px wide phone gives the text column (and so a figure)."""
LEGEND_COLUMNS = 5
"""Entries in a row of a legend below the axes."""
LEGEND_DROP_IN = 0.42
"""How far below the axes a legend starts, inches: below the tick labels and the x label."""
WIDTH_IN = {"single": COLUMN_IN, "wide": COLUMN_IN}
"""Figure widths by name: both the column width ("wide": panels side by side, each narrower)."""
STACK_ABOVE = 2
"""From this many panels on, :func:`new_figure` stacks them one above the other (each the column's width)."""
STACKED_ASPECT = 0.62
"""The largest height / width of a stacked panel."""
WIDE_HEIGHT_IN = 7.2
"""The length a "wide" figure's ``aspect`` multiplies, inches (the width such figures had before)."""
DISPLAY_DPI = 150
"""Resolution of the PNG a figure shows itself as in Jupyter (:class:`PaperFigure`), as the book's notebooks."""

RC = {
    "figure.dpi": 110,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "font.size": 10,
    "axes.titlesize": 10,
    "axes.labelsize": 10,
    "legend.fontsize": MIN_FONT_PT,
    "xtick.labelsize": MIN_FONT_PT,
    "ytick.labelsize": MIN_FONT_PT,
    "legend.handlelength": 1.5,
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


class PaperFigure(Figure):
    """A :class:`~matplotlib.figure.Figure` that shows itself: every figure the package draws is one.

    It is not registered with pyplot, so drawing many in a script or a loop keeps
    nothing alive, and it displays itself wherever IPython's rich display runs:
    as the value of a Jupyter cell it is a PNG at :data:`DISPLAY_DPI`, cropped to
    what is drawn and made :func:`readable`, whatever the matplotlib backend (no
    ``%matplotlib`` magic, pyplot call or set-up call needed).  If the session
    has a formatter for figures (``%matplotlib inline`` after importing pyplot),
    IPython uses that one instead, again once.  :meth:`show` hands the figure to
    pyplot's backend: a window in a script, an interactive widget under
    ``%matplotlib widget``.

    Examples
    --------
    >>> from pendpaper.figures.style import PaperFigure, new_figure
    >>> fig, (ax,) = new_figure()
    >>> isinstance(fig, PaperFigure), fig._repr_png_()[:4]
    (True, b'\x89PNG')
    """

    def __repr__(self) -> str:
        """As matplotlib writes a figure, ``<Figure size 495x336.6 with 1 Axes>``: it is one."""
        return super().__repr__().replace(f"<{type(self).__name__} ", "<Figure ", 1)

    def _repr_png_(self) -> bytes:
        """The PNG IPython shows for the figure (:data:`DISPLAY_DPI`, cropped, :func:`readable`)."""
        buffer = BytesIO()
        with paper_style():
            readable(self).savefig(buffer, format="png", dpi=DISPLAY_DPI, bbox_inches="tight")
        return buffer.getvalue()

    def show(self, warn: bool = True) -> None:
        """Show the figure with pyplot's backend, as :func:`matplotlib.pyplot.show` shows pyplot's figures.

        The figure joins pyplot's figures (as an unpickled figure does) and
        :func:`~matplotlib.pyplot.show` runs: a script with a GUI backend opens a
        window and waits until it is closed, ``%matplotlib widget`` shows an
        interactive canvas, the inline backend a PNG; a non-interactive backend
        (Agg) shows nothing, with matplotlib's warning unless ``warn`` is false.
        """
        import warnings

        import matplotlib.pyplot as plt
        from matplotlib import _pylab_helpers

        if not any(m.canvas.figure is self for m in _pylab_helpers.Gcf.get_all_fig_managers()):
            # as matplotlib itself restores an unpickled figure to pyplot (Figure.__setstate__)
            numbers = plt.get_fignums()
            manager = plt._get_backend_mod().new_figure_manager_given_figure(max(numbers, default=0) + 1, self)
            _pylab_helpers.Gcf._set_new_active_manager(manager)
        with warnings.catch_warnings():
            if not warn:
                warnings.filterwarnings("ignore", "FigureCanvas.* is non-interactive", UserWarning)
            plt.show()


# matplotlib writes every Artist subclass a set() of its own, documented from its properties; PaperFigure adds none,
# so Figure's is the same one (and the API page documents no copy of it).
del PaperFigure.set


def new_figure(width: str = "single", aspect: float = 0.68, ncols: int = 1,
               stack: bool | None = None) -> tuple[Figure, np.ndarray]:
    """A figure in the book's style with ``ncols`` panels (returned as a 1-d array of axes).

    Every figure is the column's width, :data:`COLUMN_IN`.  One panel is
    ``aspect`` times the width high, or for ``width="wide"`` ``aspect`` times
    :data:`WIDE_HEIGHT_IN`.  Several panels are stacked one above the other,
    each the column's width and ``1.6 * aspect`` times the width it had side by
    side (at most :data:`STACKED_ASPECT` times the column) high; with
    ``stack=False`` they stand side by side instead, each ``1 / ncols`` of the
    column (for drawings of a chain, narrow and tall).  The figure is a
    :class:`PaperFigure`, not registered with pyplot: a notebook shows it once
    (as the cell's value), and nothing leaks when many figures are written from
    the command line.
    """
    w = WIDTH_IN[one_of("width", width, sorted(WIDTH_IN))]
    basis = WIDE_HEIGHT_IN if width == "wide" else w
    stack = ncols >= STACK_ABOVE if stack is None else stack
    rows, cols = (ncols, 1) if stack and ncols > 1 else (1, ncols)
    if rows > 1:
        height = rows * w * min(1.6 * aspect, STACKED_ASPECT)
    else:
        height = basis * aspect * (1 if ncols == 1 else 1.6 / ncols)
    with paper_style():
        fig = PaperFigure(figsize=(w, height), layout="constrained")
        axes = fig.subplots(rows, cols, squeeze=False)
    return fig, axes.ravel()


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
    ylabel: str | None = None,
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
    ylabel : str, optional
        The y axis's label, by default the angular frequency in rad/s (``OMEGA_LABEL``); a Hz twin is added only
        to a label in rad/s: a branch of, say, percent changes has no frequency axis.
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
    ylabel = OMEGA_LABEL if ylabel is None else ylabel
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if "rad/s" in ylabel:
        hz_axis(ax)
    if title:
        ax.set_title(title)
    mode_legend(ax, omega.shape[1], first_mode=first_mode, legend=legend)
    return lines


def mode_legend(ax: Axes, count: int, *, first_mode: int = 1, legend: bool | None = None) -> None:
    """The legend of ``count`` mode curves (and of every other labelled artist on ``ax``).

    The legend goes below the axes, under the x label, in rows of up to
    :data:`LEGEND_COLUMNS` entries: there it hides no curve and leaves the
    column's width to the plot (the right side holds the Hz axis).  With
    ``legend`` false (default: more than 13 modes) a note naming the lowest and
    highest mode is written there instead.  Calling it again with ``legend=True``
    rebuilds the legend after more labelled artists were drawn.
    """
    if legend is None:
        legend = count <= 13
    below = ax.transAxes + ScaledTranslation(0.0, -LEGEND_DROP_IN, ax.get_figure().dpi_scale_trans)
    if legend:
        labels = ax.get_legend_handles_labels()[1]
        ax.legend(frameon=False, loc="upper center", bbox_to_anchor=(0.5, 0.0), bbox_transform=below,
                  borderaxespad=0.0, ncols=legend_columns(labels), columnspacing=1.0)
    else:
        last = first_mode + count - 1
        note = rf"modes $\omega_{{{first_mode}}}$ (lowest curve) to $\omega_{{{last}}}$ (highest)"
        ax.text(0.5, 0.0, note, transform=below, ha="center", va="top", fontsize=MIN_FONT_PT)


def legend_columns(labels: Sequence[str], width_em: float = 34.0) -> int:
    """How many legend entries fit in a row ``width_em`` legend-font ems wide (at most :data:`LEGEND_COLUMNS`).

    An entry's width is estimated from what its label shows: mathtext commands
    and markup (``$``, ``_``, braces) count as one character or none, a
    character as 0.6 em, plus 3.3 em of handle and spacing.

    Examples
    --------
    >>> from pendpaper.figures.style import legend_columns
    >>> legend_columns([rf"$\\omega_{{{k}}}$" for k in range(1, 9)])
    5
    >>> legend_columns(["a long label that takes a row of its own"] * 3)
    1
    """
    def shown(label: str) -> int:
        longest = max(label.split("\n"), key=len)
        plain = re.sub(r"\\[a-zA-Z]+", "x", longest)
        return len(re.sub(r"[${}_^]", "", plain))

    widths = [3.3 + 0.6 * shown(label) for label in labels] or [0.0]
    for ncols in range(min(len(widths), LEGEND_COLUMNS), 0, -1):
        rows = [widths[i:i + ncols] for i in range(0, len(widths), ncols)]
        columns = [max(row[j] for row in rows if j < len(row)) for j in range(ncols)]
        if sum(columns) <= width_em:
            return ncols
    return 1


def hz_axis(ax: Axes, which: str = "y") -> Axes:
    """Give the frequency axis ``which`` ("x" or "y") of ``ax``, in rad/s, a twin in Hz: ``f = omega / (2 pi)``.

    The twin (a :meth:`~matplotlib.axes.Axes.secondary_yaxis` on the right, or a
    :meth:`~matplotlib.axes.Axes.secondary_xaxis` on top) follows the axis's
    limits and scale (linear or log); calling it again for the same axis returns
    the twin already there.

    Parameters
    ----------
    ax : Axes
        Axes whose ``which`` axis shows an angular frequency in rad/s.
    which : {"y", "x"}
        The frequency axis.

    Returns
    -------
    Axes
        The twin axis.

    Raises
    ------
    ValueError
        If ``which`` is not "x" or "y".

    Examples
    --------
    >>> from pendpaper.figures.style import hz_axis, new_figure
    >>> fig, (ax,) = new_figure()
    >>> _ = ax.set_ylim(0.0, 2 * np.pi)
    >>> twin = hz_axis(ax)
    >>> fig.draw_without_rendering()
    >>> [round(float(f), 12) for f in twin.get_ylim()]
    [0.0, 1.0]
    >>> hz_axis(ax) is twin
    True
    """
    which = one_of("which", which, ("x", "y"))
    for child in ax.child_axes:
        if getattr(child, "_pendpaper_hz", None) == which:
            return child
    functions = (lambda w: w / (2 * np.pi), lambda f: f * 2 * np.pi)
    if which == "y":
        twin = ax.secondary_yaxis("right", functions=functions)
        twin.set_ylabel(HZ_LABEL)
    else:
        twin = ax.secondary_xaxis("top", functions=functions)
        twin.set_xlabel(HZ_LABEL)
    twin._pendpaper_hz = which
    return twin


def hz_axes(fig: Figure) -> None:
    """:func:`hz_axis` for every axis of ``fig`` labelled in rad/s that has no Hz twin yet."""
    for ax in fig.axes:
        for which in ("x", "y"):
            label = ax.get_xlabel() if which == "x" else ax.get_ylabel()
            if "rad/s" in label and "Hz" not in label:
                hz_axis(ax, which)


def readable(fig: Figure) -> Figure:
    """Make ``fig`` read on a phone: no text smaller than :data:`MIN_FONT_PT`, a Hz twin on each rad/s axis.

    Text drawn with an explicit smaller ``fontsize`` is enlarged to
    :data:`MIN_FONT_PT`; :func:`hz_axes` adds the Hz twins.  The notebooks'
    figures pass through it when shown (:func:`notebook_setup`).

    Parameters
    ----------
    fig : Figure
        The figure, changed in place.

    Returns
    -------
    Figure
        ``fig``.

    Examples
    --------
    >>> from pendpaper.figures.style import new_figure, readable
    >>> fig, (ax,) = new_figure()
    >>> note = ax.text(0.5, 0.5, "small", fontsize=6)
    >>> ax.set_ylabel("angular frequency (rad/s)")  # doctest: +ELLIPSIS
    Text(...)
    >>> _ = readable(fig)
    >>> note.get_fontsize(), ["(Hz)" in child.get_ylabel() for child in ax.child_axes]
    (9.0, [True])
    """
    hz_axes(fig)
    for text in fig.findobj(Text):
        if text.get_fontsize() < MIN_FONT_PT:
            text.set_fontsize(MIN_FONT_PT)
    return fig


def notebook_setup(dpi: int = DISPLAY_DPI) -> None:
    """The book's notebook set-up: the book's rc for every figure, PNG at ``dpi``, each made :func:`readable`.

    A reader does not need it: the package's figures show themselves
    (:class:`PaperFigure`).  The book calls it so that figures a notebook draws
    with pyplot or as a plain :class:`~matplotlib.figure.Figure` get the same
    style and resolution.
    """
    from IPython import get_ipython
    from matplotlib_inline.backend_inline import set_matplotlib_formats

    mpl.rcParams.update(RC)
    set_matplotlib_formats("png", dpi=dpi, bbox_inches="tight")
    shell = get_ipython()
    if shell is None:
        return
    png = shell.display_formatter.formatters["image/png"]
    draw_png = png.lookup_by_type(Figure)
    png.for_type(Figure, lambda fig: draw_png(readable(fig)))
