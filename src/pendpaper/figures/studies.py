"""The paper's data figures (Figs. 8-50) declared as data, and the numbers behind each.

Every data figure sweeps one parameter of a chain -- a bob mass, a link length,
a hinge stiffness, the cart mass, all masses together -- or adds links to it,
and plots natural frequencies (rad/s) against it.  The file ``studies.toml``
beside this module declares each figure once (a :class:`~pendpaper.figures.studies.Study`): its default
chain (the paper's), the parameter swept and its default values, the link, the
modes drawn thicker, and the notes on the paper's caption and errata.  From
each entry this module builds

* the figure's function ``figNN(chain=None, values=None, ...)``, published in
  :mod:`pendpaper.figures.translation` (Figs. 8-34) or
  :mod:`pendpaper.figures.tilt` (Figs. 35-50), with a docstring that states its
  defaults (:func:`~pendpaper.figures.study_figures.define`);
* the numbers it plots: :func:`~pendpaper.figures.figure_data` returns a :class:`~pendpaper.figures.FigureData` (the
  swept values and one curve per mode), :meth:`~pendpaper.figures.FigureData.to_csv` and
  :func:`~pendpaper.figures.write_figure_data` write them as CSV.

Called without arguments a figure is the paper's, exactly as the book shows it;
any other chain (of the figure's pivot) or sweep redraws it for other values::

    from pendpaper import Chain
    from pendpaper.figures import fig12
    fig12(Chain.uniform(3, "cart"), values=np.linspace(1, 100, 199))  # a triple pendulum, cart up to 100 kg
"""


from __future__ import annotations

import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from importlib.resources import files

import numpy as np
from numpy.typing import NDArray

from .._validation import integer
from ..model import Chain

GROWTH = ("links_above", "links_below")
SWEPT = {
    # parameter -> (its symbol and CSV column, {k} the link; unit; what one value is)
    "mass": ("m_{k}", "kg", "the bob mass"),
    "length": ("l_{k}", "m", "the link length"),
    "stiffness": ("k_r{k}", "N m/rad", "the hinge stiffness"),
    "cart_mass": ("m_0", "kg", "the cart mass"),
    "mass_scale": ("mass_scale", "1", "the factor multiplying every mass (bobs and cart)"),
}
BASELINE = {
    "fixed": "bobs 1 kg, links 1 m, g = 9.81 m/s^2",
    "cart": "bobs 1 kg, links 1 m, cart 1 kg, g = 9.81 m/s^2",
    "tilt": "bobs 1 kg, links 1 m, every hinge 1 N m/rad, g = 9.81 m/s^2",
}
_KEYS = {"number", "pivot", "n", "parameter", "values", "added", "link", "highlight", "summary", "notes", "title",
         "xlabel", "wide", "fixed_limit"}


def system_name(n: int) -> str:
    """``"double pendulum"`` for 2 links, ``"triple pendulum"`` for 3, else ``"n-pendulum"``."""
    return {1: "single pendulum", 2: "double pendulum", 3: "triple pendulum"}.get(n, f"{n}-pendulum")


def ordinal(k: int) -> str:
    """``1`` -> ``"1st"``, ``2`` -> ``"2nd"``, ``11`` -> ``"11th"``, ``23`` -> ``"23rd"``."""
    suffix = "th" if k % 100 in (11, 12, 13) else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"{k}{suffix}"


@dataclass(frozen=True)
class Study:
    r"""One data figure of the paper, as declared in ``studies.toml``.

    Attributes
    ----------
    number : int
        The paper's figure number, 8-50.
    pivot : str
        The pivot of the figure's chain: ``"fixed"``, ``"cart"`` or ``"tilt"``.
    n : int
        The number of links of the paper's chain, ``Chain.uniform(n, pivot)``.
    parameter : str
        What is swept: a :func:`pendpaper.sweep.vary` parameter, or ``"links_above"`` /
        ``"links_below"`` (unit links added, the selected pendulum tracked).
    grid : tuple of float
        The default sweep, ``(start, stop, count)`` of :func:`numpy.linspace`; for a
        growth figure ``(0, added, added + 1)``: 0, 1, ..., ``added`` links.
    link : int or None
        The link (1-based, top = 1) whose mass, length or stiffness is swept.
    highlight : tuple of int
        The modes (1-based) the text discusses, drawn thicker.
    summary, notes : str
        The first line and the rest of the figure function's description.
    title : str
        A growth figure's title, with ``{system}`` and ``{nth}`` (the tracked pendulum).
    xlabel : str
        The x-axis label for the paper's own chain ("" for the parameter's label).
    wide : bool
        Drawn at ``style.WIDTH_IN["wide"]`` (today the column's width, as every figure).
    fixed_limit : bool
        Dashed lines at the fixed-pivot frequencies (the cart chain's limit as :math:`m_0 \to \infty`).
    """

    number: int
    pivot: str
    n: int
    parameter: str
    grid: tuple[float, float, int]
    link: int | None
    highlight: tuple[int, ...]
    summary: str
    notes: str
    title: str
    xlabel: str
    wide: bool
    fixed_limit: bool

    @property
    def key(self) -> str:
        """``"figNN"``."""
        return f"fig{self.number:02d}"

    @property
    def growth(self) -> bool:
        """True for the figures that add links (Figs. 8, 9, 35, 36)."""
        return self.parameter in GROWTH

    @property
    def where(self) -> str:
        """A growth figure's ``"above"`` or ``"below"``."""
        return self.parameter.removeprefix("links_")

    def chain(self) -> Chain:
        """The paper's chain of this figure."""
        return Chain.uniform(self.n, self.pivot)

    def values(self) -> NDArray:
        """The paper's sweep (kg, m, N m/rad, or a number of links added)."""
        start, stop, count = self.grid
        if self.growth:
            return np.arange(int(count))
        return np.linspace(start, stop, int(count))


def _study(raw: dict) -> Study:
    unknown = set(raw) - _KEYS
    if unknown:
        raise ValueError(f"studies.toml: figure {raw.get('number')} has unknown key(s) {sorted(unknown)}")
    entry = {"link": None, "highlight": (), "notes": "", "title": "", "xlabel": "", "wide": False,
             "fixed_limit": False, **raw}
    added = entry.pop("added", None)
    grid = (0, added, added + 1) if added is not None else tuple(entry.pop("values"))
    entry["highlight"] = tuple(entry["highlight"])
    entry["notes"] = entry["notes"].strip()
    return Study(grid=grid, **entry)  # type: ignore[arg-type]


def _load() -> dict[str, Study]:
    text = files("pendpaper").joinpath("figures/studies.toml").read_text(encoding="utf-8")
    studies = [_study(raw) for raw in tomllib.loads(text)["figure"]]
    return {s.key: s for s in sorted(studies, key=lambda s: s.number)}


STUDIES: dict[str, Study] = _load()
"""The paper's data figures: ``"figNN"`` -> :class:`~pendpaper.figures.studies.Study`, Figs. 8-50 in order."""


def study(ref: int | str) -> Study:
    """The :class:`~pendpaper.figures.studies.Study` of a data figure, by number (``12``) or id (``"fig12"``)."""
    key = ref if isinstance(ref, str) else f"fig{integer('ref', ref):02d}"
    if key not in STUDIES:
        raise ValueError(f"ref must be a data figure 8-50 or id 'fig08'..'fig50' (Figs. 1-7 are schematics), "
                         f"got {ref!r}")
    return STUDIES[key]


def shown_modes(modes: Sequence[int], n: int) -> tuple[int, ...]:
    """The paper's highlighted ``modes`` that a chain of ``n`` links has."""
    return tuple(k for k in modes if k <= n)
