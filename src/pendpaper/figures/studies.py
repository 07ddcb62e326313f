"""The paper's data figures (Figs. 8-50) declared as data, and the numbers behind each.

Every data figure sweeps one parameter of a chain -- a bob mass, a link length,
a hinge stiffness, the cart mass, all masses together -- or adds links to it,
and plots natural frequencies (rad/s) against it.  The file ``studies.toml``
beside this module declares each figure once (a :class:`Study`): its default
chain (the paper's), the parameter swept and its default values, the link, the
modes drawn thicker, and the notes on the paper's caption and errata.  From
each entry this module builds

* the figure's function ``figNN(chain=None, values=None, ...)``, published in
  :mod:`pendpaper.figures.translation` (Figs. 8-34) or
  :mod:`pendpaper.figures.tilt` (Figs. 35-50), with a docstring that states its
  defaults (:func:`define`);
* the numbers it plots: :func:`figure_data` returns a :class:`FigureData` (the
  swept values and one curve per mode), :meth:`~pendpaper.figures.FigureData.to_csv` and
  :func:`write_figure_data` write them as CSV.

Called without arguments a figure is the paper's, exactly as the book shows it;
any other chain (of the figure's pivot) or sweep redraws it for other values::

    from pendpaper import Chain
    from pendpaper.figures import fig12
    fig12(Chain.uniform(3, "cart"), values=np.linspace(1, 100, 199))  # a triple pendulum, cart up to 100 kg
"""

from __future__ import annotations

import tomllib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from importlib.resources import files
from pathlib import Path

import numpy as np
import numpy.typing as npt
from matplotlib.figure import Figure
from numpy.typing import NDArray

from .._validation import chain as check_chain
from .._validation import finite_array, integer
from ..modal import natural_frequencies
from ..model import Chain
from .captions import CAPTIONS
from .common import PIVOT_NAME, nonzero_modes, plot_growth, plot_sweep, tracked_mode
from .style import WIDTH_IN, mode_legend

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
    """One data figure of the paper, as declared in ``studies.toml``.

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
        Drawn wide (for a two-column legend).
    fixed_limit : bool
        Dashed lines at the fixed-pivot frequencies (the cart chain's limit as ``m_0 -> infinity``).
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
"""The paper's data figures: ``"figNN"`` -> :class:`Study`, Figs. 8-50 in order."""


def study(ref: int | str) -> Study:
    """The :class:`Study` of a data figure, by number (``12``) or id (``"fig12"``)."""
    key = ref if isinstance(ref, str) else f"fig{integer('figure', ref):02d}"
    if key not in STUDIES:
        raise ValueError(f"figure must be a data figure 8-50 or id 'fig08'..'fig50' (Figs. 1-7 are schematics), "
                         f"got {ref!r}")
    return STUDIES[key]


# ---------------------------------------------------------------------------------------------- the numbers
@dataclass(frozen=True)
class FigureData:
    """The numbers behind one data figure, as :func:`figure_data` returns them.

    Attributes
    ----------
    study : Study
        The figure (its number, parameter and defaults).
    chain : Chain
        The chain swept, or grown by the links added.
    link : int or None
        The link swept (1-based, top = 1) for the per-link parameters, else None.
    values : ndarray
        The values swept (kg, m, N m/rad, a factor), or the numbers of links added.
    x : ndarray
        The x coordinate of each point as plotted: ``values``, or for a growth figure
        the number of pendulums ``chain.n + values``.
    curves : ndarray, shape (len(x), m)
        The plotted frequencies, rad/s, one column per curve: modes 1..n of a sweep
        (ascending; a cart's rigid-body zero left out), or the one tracked mode of a
        growth figure.
    columns : tuple of str
        The CSV header: the name of ``x``, then one name per curve.
    limit : dict of int to float
        Mode -> fixed-pivot frequency (rad/s) drawn dashed (Figs. 12 and 13), else empty.
    """

    study: Study
    chain: Chain
    link: int | None
    values: NDArray
    x: NDArray
    curves: NDArray[np.float64]
    columns: tuple[str, ...]
    limit: dict[int, float] = field(default_factory=dict)

    @property
    def key(self) -> str:
        """``"figNN"``."""
        return self.study.key

    def comments(self) -> list[str]:
        """The CSV's comment lines (without ``#``): the figure, its chain, its fixed parameters and units."""
        s, chain = self.study, self.chain
        lines = [f"pendpaper: the data of Fig. {s.number} of Bondada & Nair (2023), {s.key}",
                 f"paper's caption: {CAPTIONS[s.number]}",
                 f"the paper's figure, as the book draws it: {s.summary.replace('``', '')}",
                 f"chain: {system_name(chain.n)}, {PIVOT_NAME[chain.pivot]}"
                 + ("" if chain == s.chain() else f" (the paper's: Chain.uniform({s.n}, {s.pivot!r}))"),
                 *self._fixed()]
        x, first = self.x, self.columns[0]
        if s.growth:
            mode = "n (the highest mode)" if s.where == "above" else f"{chain.n}"
            added = ", ".join(str(int(v)) for v in self.values)
            lines += [f"swept (first column, {first}): the number of pendulums, {chain.n} + the unit links added "
                      f"{s.where} ({added})",
                      f"curve: omega, rad/s: the frequency of the selected pendulum, mode {mode} of the grown chain"]
        else:
            _, unit, what = SWEPT[s.parameter]
            lines += [f"swept (first column, {first}): {what}, {unit}: {x.size} values from {x.min():.12g} to "
                      f"{x.max():.12g}",
                      f"curves: {', '.join(self.columns[1:])}, rad/s: every non-zero natural frequency, ascending"
                      + (" (the cart's rigid-body zero left out)" if chain.pivot == "cart" else "")]
        if self.limit:
            pairs = ", ".join(f"omega_{k} = {w!r}" for k, w in self.limit.items())
            lines.append(f"dashed in the figure, the fixed-pivot limit (m_0 -> infinity), rad/s: {pairs}")
        return lines

    def _fixed(self) -> list[str]:
        s, chain = self.study, self.chain
        swept = None if s.growth else s.parameter

        def row(name: str, symbol: str, unit: str, values: NDArray, parameter: str) -> str:
            items = ["swept" if swept == parameter and k == self.link else f"{v:.12g}"
                     for k, v in enumerate(values, start=1)]
            return f"{name} {symbol}_1..{symbol}_{chain.n} ({unit}): {', '.join(items)}"

        lines = [row("masses", "m", "kg", chain.masses, "mass"), row("lengths", "l", "m", chain.lengths, "length")]
        if chain.stiffness is not None:
            lines.append(row("hinge stiffnesses", "k_r", "N m/rad", chain.stiffness, "stiffness"))
        if chain.cart_mass is not None:
            cart = "swept" if swept == "cart_mass" else f"{chain.cart_mass:.12g}"
            lines.append(f"cart mass m_0 (kg): {cart}")
        lines.append(f"g (m/s^2): {chain.g:.12g}")
        if swept == "mass_scale":
            lines.append("every mass above (bobs and cart) is multiplied by the swept mass_scale")
        if s.growth:
            hinge = ", k_r = 1 N m/rad" if chain.pivot == "tilt" else ""
            lines.append(f"links added: 1 kg, 1 m{hinge} each")
        return ["fixed: " + line for line in lines]

    def to_csv(self) -> str:
        """The CSV text: ``#`` comment lines, a header row, then one row per point.

        The first column is the swept parameter (the number of pendulums for a growth
        figure), then one column per curve, rad/s; numbers are written with
        ``repr``, so they read back exactly: with pandas,
        ``pandas.read_csv(path, comment="#")``; with NumPy, without the comment lines,
        ``numpy.loadtxt([s for s in open(path) if s[0] != "#"], delimiter=",", skiprows=1)``.
        """
        out = [f"# {line}" for line in self.comments()]
        out.append(",".join(self.columns))
        first = [str(int(v)) for v in self.x] if self.study.growth else [repr(float(v)) for v in self.x]
        for head, row in zip(first, self.curves, strict=True):
            out.append(",".join([head, *(repr(float(w)) for w in row)]))
        return "\n".join(out) + "\n"


def _chain_for(s: Study, chain: object) -> Chain:
    if chain is None:
        return s.chain()
    try:
        return check_chain("chain", chain, pivots=(s.pivot,))
    except ValueError as exc:
        raise ValueError(f"{exc} ({s.key} is the {PIVOT_NAME[s.pivot]} study)") from None


def _link_for(s: Study, chain: Chain, link: object) -> int | None:
    if s.link is None:
        if link is not None:
            raise ValueError(f"link applies only to the per-link sweeps; {s.key} sweeps {s.parameter}, got "
                             f"link={link!r}")
        return None
    link = s.link if link is None else link
    try:
        return integer("link", link, low=1, high=chain.n, what="a link number")
    except ValueError:
        raise ValueError(f"link must be a link number in 1..{chain.n} of the {chain.n}-link chain, got {link!r} "
                         f"({s.key} sweeps link {s.link} of the paper's {s.n}-pendulum unless link is given)") from None


def _counts(values: object) -> NDArray[np.int64]:
    if isinstance(values, (str, bytes)) or np.ndim(values) != 1 or np.size(values) == 0:  # type: ignore[arg-type]
        raise ValueError(f"values must be a sequence of numbers of links added (integers >= 0), got {values!r}")
    return np.array([integer(f"values[{i}]", v, low=0, what="a number of links")
                     for i, v in enumerate(values)])  # type: ignore[arg-type]


def _sweep_values(values: object) -> NDArray[np.float64]:
    x = finite_array("values", values)
    if x.size == 0:
        raise ValueError(f"values must hold at least one value, got {values!r}")
    return x


def figure_data(ref: int | str, chain: Chain | None = None, values: npt.ArrayLike | None = None, *,
                link: int | None = None) -> FigureData:
    """The numbers a data figure plots: the swept values and one curve per mode, rad/s.

    Parameters
    ----------
    ref : int or str
        The figure: its number, 8-50, or its id, ``"fig08"`` to ``"fig50"``.
    chain, values, link
        As for the figure's function (``figNN``): ``None`` gives the paper's chain,
        sweep and link.

    Returns
    -------
    FigureData
        What ``figNN(chain, values, link=link)`` draws.

    Raises
    ------
    ValueError
        For a figure that is not a data figure, a chain of another pivot, a link
        outside the chain, or bad values.

    Examples
    --------
    >>> from pendpaper.figures import figure_data
    >>> d = figure_data(12, values=[1.0, 20.0])
    >>> d.columns, d.curves.round(3).tolist()
    (('m_0', 'omega_1', 'omega_2'), [[3.527, 6.813], [2.496, 5.83]])
    """
    s = study(ref)
    chain = _chain_for(s, chain)
    link = _link_for(s, chain, link)
    if s.growth:
        counts = s.values() if values is None else _counts(values)
        tracked = tracked_mode(chain, counts, s.where, chain.n)
        return FigureData(s, chain, None, counts, chain.n + counts, tracked[:, None], ("n", "omega"))
    x = s.values() if values is None else _sweep_values(values)
    curves = nonzero_modes(chain, s.parameter, x, link)
    columns = (SWEPT[s.parameter][0].format(k=link), *(f"omega_{k}" for k in range(1, curves.shape[1] + 1)))
    limit = {}
    if s.fixed_limit:
        fixed = natural_frequencies(chain.replace(pivot="fixed"))
        limit = {k: float(fixed[k - 1]) for k in (_shown(s.highlight, chain.n) or range(1, chain.n + 1))}
    return FigureData(s, chain, link, x, x, curves, columns, limit)


def write_figure_data(ref: int | str, path: str | Path, chain: Chain | None = None,
                      values: npt.ArrayLike | None = None, *, link: int | None = None) -> Path:
    """Write :func:`figure_data` as CSV (:meth:`~pendpaper.figures.FigureData.to_csv`).

    Parameters
    ----------
    ref : int or str
        The figure, as for :func:`figure_data`.
    path : str or pathlib.Path
        The file to write, or a directory: then the file is ``path/figNN.csv``.
    chain, values, link
        As for :func:`figure_data` (default: the paper's).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    data = figure_data(ref, chain, values, link=link)
    target = Path(path)
    if target.is_dir():
        target = target / f"{data.key}.csv"
    target.write_text(data.to_csv(), encoding="utf-8")
    return target


# ---------------------------------------------------------------------------------------------- the figures
def _shown(modes: Sequence[int], n: int) -> tuple[int, ...]:
    """The paper's highlighted ``modes`` that a chain of ``n`` links has."""
    return tuple(k for k in modes if k <= n)


def _highlight(s: Study, chain: Chain, highlight: Sequence[int] | None) -> tuple[int, ...]:
    if highlight is None:
        return _shown(s.highlight, chain.n)
    if isinstance(highlight, (str, bytes)) or np.ndim(highlight) != 1:  # type: ignore[arg-type]
        raise ValueError(f"highlight must be a sequence of mode numbers, got {highlight!r}")
    return tuple(integer(f"highlight[{i}]", k, low=1, high=chain.n, what="a mode number")
                 for i, k in enumerate(highlight))  # type: ignore[arg-type]


def draw(data: FigureData, highlight: Sequence[int] | None = None) -> Figure:
    """The figure of ``data`` (:func:`figure_data`), in the book's style; ``highlight`` as for ``figNN``."""
    s, chain = data.study, data.chain
    if s.growth:
        title = s.title.format(system=system_name(chain.n), nth=ordinal(chain.n))
        return plot_growth(chain, data.values, s.where, data.curves[:, 0], title=title, published=s.number)
    fig = plot_sweep(chain, s.parameter, data.x, data.curves, link=data.link, published=s.number,
                     highlight=_highlight(s, chain, highlight))
    ax = fig.axes[0]
    if s.xlabel and chain == s.chain():
        ax.set_xlabel(s.xlabel)
    if s.wide:
        fig.set_size_inches(WIDTH_IN["wide"], fig.get_figheight())
    if data.limit:
        for i, w in enumerate(data.limit.values()):
            ax.axhline(w, color="0.45", linestyle="--", linewidth=1.0, zorder=1,
                       label=r"fixed pivot ($m_0 \to \infty$)" if i == 0 else "_nolegend_")
        mode_legend(ax, chain.n, legend=True)
    return fig


def _grid_text(s: Study) -> str:
    start, stop, count = s.grid
    if s.growth:
        return f"0, 1, ..., {int(stop)}"
    unit = SWEPT[s.parameter][1]
    unit = "" if unit == "1" else f" {unit}"
    step = (stop - start) / (count - 1)
    return f"``numpy.linspace({start!r}, {stop!r}, {int(count)})``: {int(count)} values from {start:g} to " \
           f"{stop:g}{unit} in steps of {step:g}{unit}"


def docstring(s: Study) -> str:
    """The docstring of figure ``s``'s function: what it shows, the notes, and its parameters with their defaults."""
    pivot = f'``pivot="{s.pivot}"``'
    parts = [f"Fig. {s.number}: {s.summary}", ""]
    if s.notes:
        parts += [s.notes, ""]
    parts += ["Parameters", "----------", "chain : Chain, optional",
              f"    The chain, on the {PIVOT_NAME[s.pivot]}: {pivot}.  Default: the paper's",
              f'    ``Chain.uniform({s.n}, "{s.pivot}")``, {BASELINE[s.pivot]}.',
              "values : array_like, optional"]
    if s.growth:
        hinge = ", 1 N m/rad" if s.pivot == "tilt" else ""
        track = ("the chain's bottom pendulum, mode ``n + a`` of the chain grown by ``a`` links" if s.where == "above"
                 else "mode ``n`` of the grown chain: pendulum ``n``, the chain's bottom one, keeps its number")
        parts += [f"    How many unit links (1 kg, 1 m{hinge}) to add {s.where} the chain, integers >= 0.",
                  f"    Default: {_grid_text(s)}.  The curve tracks {track}."]
        returns = "The tracked frequency (rad/s) against the number of pendulums; the values the paper"
    else:
        symbol, unit, what = SWEPT[s.parameter]
        bound = ">= 0" if s.parameter == "stiffness" else "> 0"
        scale = "; for the paper's chain, every mass 1 kg, the common mass in kg" if s.parameter == "mass_scale" else ""
        unit = "no unit" if unit == "1" else unit
        parts += [f"    The values of {what} ``{symbol.format(k='k')}`` swept ({unit}, each {bound}{scale}).",
                  f"    Default: {_grid_text(s)}."]
        if s.link is not None:
            parts += ["link : int, optional",
                      f"    The link ``k`` swept, 1-based from the top (1 <= link <= chain.n).  Default: {s.link}."]
        default = ", ".join(map(str, s.highlight)) or "none"
        parts += ["highlight : sequence of int, optional",
                  f"    Modes (1-based) drawn thicker.  Default: the paper's ({default}), those the chain has."]
        returns = "Every non-zero natural frequency (rad/s) against the swept values; the values the paper"
    parts += ["", "Returns", "-------", "Figure", f"    {returns}",
              f"    prints for Fig. {s.number} are marked where the chain and sweep are the paper's.",
              "    :func:`~pendpaper.figures.figure_data` gives the numbers plotted.",
              "", "Raises", "------", "ValueError",
              f"    For a chain that is not a :class:`~pendpaper.model.Chain` with {pivot}"
              + (", a link outside it," if s.link is not None else ",") + " or bad values."]
    return "\n".join(parts) + "\n"


def _function(s: Study) -> Callable[..., Figure]:
    """The function ``figNN`` of study ``s``: its signature has ``link`` and ``highlight`` where they apply."""
    if s.growth:
        def figure(chain: Chain | None = None, values: npt.ArrayLike | None = None) -> Figure:
            return draw(figure_data(s.key, chain, values))
    elif s.link is None:
        def figure(chain: Chain | None = None, values: npt.ArrayLike | None = None, *,  # type: ignore[misc]
                   highlight: Sequence[int] | None = None) -> Figure:
            return draw(figure_data(s.key, chain, values), highlight)
    else:
        def figure(chain: Chain | None = None, values: npt.ArrayLike | None = None, *,  # type: ignore[misc]
                   link: int = s.link, highlight: Sequence[int] | None = None) -> Figure:
            return draw(figure_data(s.key, chain, values, link=link), highlight)
    figure.__name__ = figure.__qualname__ = s.key
    figure.__doc__ = docstring(s)
    return figure


def define(module: str, numbers: range) -> tuple[Callable[..., Figure], ...]:
    """The functions ``figNN`` of the figures ``numbers``, in order, as members of ``module`` (its ``__name__``)."""
    out = []
    for number in numbers:
        function = _function(study(number))
        function.__module__ = module
        out.append(function)
    return tuple(out)


