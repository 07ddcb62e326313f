"""The paper's fifty figures, regenerated: ``fig01`` ... ``fig50``.

Each ``figNN()`` returns a :class:`matplotlib.figure.Figure` (a
:class:`~pendpaper.figures.style.PaperFigure`) that shows itself.  ``FIGURES``
maps ``"figNN"`` to a ``FigureSpec`` (number, title, the paper's caption,
the function).  Figures 1-7 (schematics) live in :mod:`.schematics`, 8-34
(translating and fixed pivots) in :mod:`.translation`, 35-50 (tilting pivot) in
:mod:`.tilt`.

The data figures, 8-50, take the chain and the swept values as arguments
(defaults: the paper's; see :mod:`.studies`), and :func:`figure_data` gives the
numbers each plots, :func:`write_figure_data` writes them as CSV::

    import pendpaper as pp
    pp.figures.fig28()                                # the paper's Fig. 28: l_3 of the cart 8-pendulum
    pp.figures.fig28(pp.Chain.uniform(6, "cart"), [0.5, 1.0, 2.0], link=5)  # l_5 of a 6-pendulum, three lengths
    pp.figures.figure_data(28).curves                 # the paper's curves, rad/s, one column per mode

How a figure shows itself
-------------------------
A figure is not created through pyplot: drawing fifty figures in a script or a
loop leaves nothing in pyplot's list of figures (nothing to ``plt.close``, no
"more than 20 figures" warning), and a figure is shown exactly when it is the
value of a cell.  IPython's rich display asks the object for a PNG
(``_repr_png_``): the figure renders itself with Agg at 150 dpi, cropped, in the
book's style, whatever backend the session uses, so a fresh Jupyter kernel shows
``figures.fig12()`` with no ``%matplotlib`` magic, pyplot call or set-up call.
When the session has its own formatter for figures (``%matplotlib inline``
once pyplot is imported), IPython uses it, and the figure still shows once.
For a window from a script, or an interactive canvas under ``%matplotlib
widget``, call ``fig.show()``: the figure then joins pyplot's figures and
:func:`matplotlib.pyplot.show` runs with the backend chosen.  To save one:
``fig.savefig("fig12.png")``.  The same holds for every figure the package
draws (``pendpaper.figures.modeshapes.mode_figure``, ...).  This is the choice
of a library's plot object, as seaborn's ``Plot`` makes it, rather than
pyplot's state machine.

matplotlib is an optional dependency (``pip install 'pendpaper[figures]'``); without it
importing this module raises one :class:`ModuleNotFoundError` saying so.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from importlib import import_module

from .._namespace import require

require("matplotlib", "pendpaper.figures", "figures")

from matplotlib.figure import Figure  # noqa: E402

from .._namespace import set_module  # noqa: E402  (after the guard)
from .._validation import integer  # noqa: E402
from .captions import CAPTIONS  # noqa: E402
from .data import FigureData, figure_data, write_figure_data  # noqa: E402

MODULES = ("schematics", "translation", "tilt")


@dataclass(frozen=True)
class FigureSpec:
    """One paper figure: its number, a short title, the paper's caption and the function drawing it.

    :attr:`plotted` and :attr:`alt` describe the figure as the book draws it (caption and alt text).
    """

    number: int
    title: str
    caption: str
    function: Callable[..., Figure]

    @property
    def id(self) -> str:
        """``"figNN"``, two digits."""
        return f"fig{self.number:02d}"

    @property
    def plotted(self) -> str:
        """The book's caption: what is plotted against what, with units, in the paper's symbols (MyST math)."""
        from .descriptions import describe

        return describe(self.number)[0]

    @property
    def alt(self) -> str:
        """The image's alt text: what the figure shows, in plain words, for a reader who cannot see it."""
        from .descriptions import describe

        return describe(self.number)[1]

    @property
    def label(self) -> str:
        """The MyST label of the regenerated figure in the book: ``paper-fig-NN``."""
        return f"paper-fig-{self.number:02d}"


def _title(caption: str) -> str:
    first = re.split(r"(?<=[a-z0-9)$])\. ", caption, maxsplit=1)[0]
    return first.rstrip(".")


def _collect() -> dict[str, FigureSpec]:
    specs: dict[str, FigureSpec] = {}
    for name in MODULES:
        module = import_module(f"{__name__}.{name}")
        for attr in dir(module):
            match = re.fullmatch(r"fig(\d\d)", attr)
            if match:
                number = int(match.group(1))
                specs[attr] = FigureSpec(number, _title(CAPTIONS[number]), CAPTIONS[number], getattr(module, attr))
    return dict(sorted(specs.items()))


FIGURES: dict[str, FigureSpec] = _collect()
"""The registry of the paper's figures: ``"figNN"`` -> :class:`FigureSpec`, in figure order."""
globals().update({key: spec.function for key, spec in FIGURES.items()})


@set_module(__name__)
def figure(ref: int | str, *args: object, **kwargs: object) -> Figure:
    """Draw a paper figure by number (``12``) or id (``"fig12"``); further arguments go to its ``figNN``.

    Parameters
    ----------
    ref : int or str
        The figure's number, 1-50, or its id, ``"fig01"`` ... ``"fig50"``.
    *args, **kwargs
        Passed to the figure's function (for the data figures 8-50: ``chain``, ``values``, ...).

    Returns
    -------
    matplotlib.figure.Figure
        The figure; it shows itself as the value of a notebook cell.

    Raises
    ------
    ValueError
        If ``ref`` names no paper figure.

    Examples
    --------
    >>> import pendpaper as pp
    >>> fig = pp.figures.figure(12, values=[1.0, 20.0])  # Fig. 12 at two cart masses
    >>> import matplotlib.figure
    >>> isinstance(fig, matplotlib.figure.Figure)
    True
    """
    key = ref if isinstance(ref, str) else f"fig{integer('ref', ref):02d}"
    if key not in FIGURES:
        raise ValueError(f"ref must be a paper figure number 1-50 or id 'fig01'..'fig50', got {ref!r}")
    return FIGURES[key].function(*args, **kwargs)


__all__ = ["FigureData", "figure", "figure_data", "write_figure_data", *FIGURES]
