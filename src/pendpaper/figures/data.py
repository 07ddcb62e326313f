"""The numbers behind each data figure: :func:`~pendpaper.figures.figure_data` and its CSV.

See :mod:`pendpaper.figures.studies` for how the figures are declared.
"""


from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import overload

import numpy as np
import numpy.typing as npt
from numpy.typing import NDArray

from .._frequency import check_unit, from_angular
from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import finite_array, integer
from ..modal import natural_frequencies
from ..model import Chain
from .captions import CAPTIONS
from .common import PIVOT_NAME, nonzero_modes, tracked_mode
from .studies import SWEPT, Study, ordinal, shown_modes, study, system_name


@dataclass(frozen=True)
class FigureData:
    """The numbers behind one data figure, as :func:`~pendpaper.figures.figure_data` returns them.

    Attributes
    ----------
    study : pendpaper.figures.studies.Study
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

    Examples
    --------
    >>> import pendpaper as pp
    >>> data = pp.figures.figure_data(12, values=[1.0, 20.0])
    >>> data
    FigureData(fig12: 2 points of m_0, 1 to 20 kg; curves omega_1, omega_2 in rad/s; the paper's chain)
    >>> data.to_csv(unit="Hz").splitlines()[-3]  # the header: m_0, then f_k = omega_k / (2 pi) in Hz
    'm_0,f_1,f_2'
    """

    study: Study
    chain: Chain
    link: int | None
    values: NDArray
    x: NDArray
    curves: NDArray[np.float64]
    columns: tuple[str, ...]
    limit: dict[int, float] = field(default_factory=dict)

    def __repr__(self) -> str:
        s = self.study
        if s.growth:
            swept = f"n = {int(self.x.min())} to {int(self.x.max())} pendulums"
        else:
            unit = SWEPT[s.parameter][1]
            swept = f"{self.columns[0]}, {self.x.min():.6g} to {self.x.max():.6g}{'' if unit == '1' else ' ' + unit}"
        chain = "the paper's chain" if self.chain == s.chain() else f"{self.chain.n}-pendulum, {self.chain.pivot} pivot"
        return (f"FigureData({self.key}: {self.x.size} points of {swept}; curves {', '.join(self.columns[1:])} in "
                f"rad/s; {chain})")

    @property
    def key(self) -> str:
        """``"figNN"``."""
        return self.study.key

    @property
    def is_papers(self) -> bool:
        """True for the paper's figure: the paper's chain and link, and a sweep over the paper's range.

        Only then does the figure mark the values the paper prints for it (a value printed for another
        system, even one on this sweep, belongs to the paper's figure, not to this one).
        """
        s, paper = self.study, self.study.values()
        return (self.chain == s.chain() and self.link == s.link
                and bool(np.isclose(self.values.min(), paper.min()) and np.isclose(self.values.max(), paper.max())))

    def description(self) -> str:
        """What the figure plots, in words: ``"every non-zero natural frequency of the 6-pendulum ..."``."""
        s, chain, x = self.study, self.chain, self.values
        system = f"the {system_name(chain.n)} ({PIVOT_NAME[chain.pivot]})"
        if s.growth:
            tracked = ("the bottom pendulum (the highest mode)" if s.where == "above"
                       else f"the {ordinal(chain.n)} pendulum (mode {chain.n})")
            return (f"the frequency (rad/s) of {tracked} as {int(x.min())}-{int(x.max())} unit links are added "
                    f"{s.where} {system}")
        symbol, unit, what = SWEPT[s.parameter]
        unit = "" if unit == "1" else f" {unit}"
        return (f"every non-zero natural frequency (rad/s) of {system} against {what} {symbol.format(k=self.link)}, "
                f"{x.min():.12g} to {x.max():.12g}{unit}")

    def comments(self, unit: str = "rad/s") -> list[str]:
        r"""The CSV's comment lines (without ``#``): the figure, its chain, its fixed parameters and units.

        ``unit`` is the curves' (:meth:`to_csv`): :math:`\omega` in rad/s, or :math:`f = \omega / 2\pi` in Hz.

        For the paper's figure (:attr:`is_papers`) they open with the paper's caption; for a figure redrawn
        for other values, with what is drawn, the paper's figure named only for comparison.
        """
        s, chain = self.study, self.chain
        curves_unit = check_unit(unit)
        f, named = ("omega", "rad/s") if curves_unit == "rad/s" else ("f", "Hz, f = omega / (2 pi)")
        summary = s.summary.replace("``", "")
        if self.is_papers:
            lines = [f"pendpaper: the data of Fig. {s.number} of Bondada & Nair (2023), {s.key}",
                     f"paper's caption: {CAPTIONS[s.number]}",
                     f"the paper's figure, as the book draws it: {summary}"]
        else:
            lines = [f"pendpaper: {s.key} redrawn for other values; not the data of the paper's Fig. {s.number}",
                     f"drawn: {self.description()}",
                     f"for comparison, the paper's Fig. {s.number} (Bondada & Nair 2023): {summary}"]
        lines += [f"chain: {system_name(chain.n)}, {PIVOT_NAME[chain.pivot]}"
                  + ("" if chain == s.chain() else f" (the paper's: Chain.uniform({s.n}, {s.pivot!r}))"),
                  *self._fixed()]
        x, first = self.x, self.columns[0]
        if s.growth:
            mode = "n (the highest mode)" if s.where == "above" else f"{chain.n}"
            added = ", ".join(str(int(v)) for v in self.values)
            lines += [f"swept (first column, {first}): the number of pendulums, {chain.n} + the unit links added "
                      f"{s.where} ({added})",
                      f"curve: {f}, {named}: the frequency of the selected pendulum, mode {mode} of the grown chain"]
        else:
            _, unit, what = SWEPT[s.parameter]
            lines += [f"swept (first column, {first}): {what}, {unit}: {x.size} values from {x.min():.12g} to "
                      f"{x.max():.12g}",
                      f"curves: {', '.join(self._curve_columns(curves_unit))}, {named}: every non-zero natural "
                      "frequency, ascending"
                      + (" (the cart's rigid-body zero left out)" if chain.pivot == "cart" else "")]
        if self.limit:
            pairs = ", ".join(f"{f}_{k} = {float(from_angular(np.float64(w), curves_unit))!r}"
                              for k, w in self.limit.items())
            lines.append(f"dashed in the figure, the fixed-pivot limit (m_0 -> infinity), {named}: {pairs}")
        return lines

    def _curve_columns(self, unit: str) -> list[str]:
        """The curves' column names: ``omega_k`` in rad/s, ``f_k`` in Hz."""
        return [c if unit == "rad/s" else "f" + c.removeprefix("omega") for c in self.columns[1:]]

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

    @overload
    def to_csv(self, path: None = None, *, unit: str = "rad/s", overwrite: bool = False) -> str: ...
    @overload
    def to_csv(self, path: str | Path, *, unit: str = "rad/s", overwrite: bool = False) -> Path: ...

    def to_csv(self, path: str | Path | None = None, *, unit: str = "rad/s", overwrite: bool = False) -> str | Path:
        r"""The CSV: ``#`` comment lines, a header row, then one row per point; the text, or written to ``path``.

        The first column is the swept parameter (the number of pendulums for a growth
        figure), then one column per curve in ``unit``; numbers are written with
        ``repr``, so they read back exactly: with pandas,
        ``pandas.read_csv(path, comment="#")``; with NumPy, without the comment lines,
        ``numpy.loadtxt([s for s in open(path) if s[0] != "#"], delimiter=",", skiprows=1)``.

        Parameters
        ----------
        path : str or pathlib.Path, optional
            The file to write, or a directory: then the file is ``path/figNN.csv``.  None: return the text.
        unit : {"rad/s", "Hz"}
            The curves' unit (any case): angular frequency :math:`\omega_k` (columns ``omega_k``) or ordinary
            frequency :math:`f_k = \omega_k / 2\pi` (columns ``f_k``).
        overwrite : bool
            Data redrawn for other values than the paper's never replaces an existing file unless this is true
            (so the paper's ``figNN.csv`` is not overwritten by accident); the paper's own data may always be
            rewritten.

        Returns
        -------
        str or pathlib.Path
            The text, or the file written.

        Raises
        ------
        FileExistsError
            For data redrawn for other values and an existing file, unless ``overwrite``.
        """
        unit = check_unit(unit)
        out = [f"# {line}" for line in self.comments(unit)]
        out.append(",".join([self.columns[0], *self._curve_columns(unit)]))
        first = [str(int(v)) for v in self.x] if self.study.growth else [repr(float(v)) for v in self.x]
        for head, row in zip(first, from_angular(self.curves, unit), strict=True):
            out.append(",".join([head, *(repr(float(w)) for w in row)]))
        text = "\n".join(out) + "\n"
        if path is None:
            return text
        target = Path(path)
        if target.is_dir():
            target = target / f"{self.key}.csv"
        if target.exists() and not (overwrite or self.is_papers):
            raise FileExistsError(f"{target} exists and this is {self.key} redrawn for other values than the "
                                  "paper's: pass overwrite=True to replace it, or another path")
        target.write_text(text, encoding="utf-8")
        return target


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


@set_module("pendpaper.figures")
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
    >>> import pendpaper as pp
    >>> d = pp.figures.figure_data(12, values=[1.0, 20.0])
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
        limit = {k: float(fixed[k - 1]) for k in (shown_modes(s.highlight, chain.n) or range(1, chain.n + 1))}
    return FigureData(s, chain, link, x, x, curves, columns, limit)


@set_module("pendpaper.figures")
def write_figure_data(ref: int | str, path: str | Path, chain: Chain | None = None,
                      values: npt.ArrayLike | None = None, *, link: int | None = None, unit: str = "rad/s",
                      overwrite: bool = False) -> Path:
    """Write :func:`~pendpaper.figures.figure_data` as CSV (:meth:`~pendpaper.figures.FigureData.to_csv`).

    Parameters
    ----------
    ref : int or str
        The figure, as for :func:`~pendpaper.figures.figure_data`.
    path : str or pathlib.Path
        The file to write, or a directory: then the file is ``path/figNN.csv``.
    chain, values, link
        As for :func:`~pendpaper.figures.figure_data` (default: the paper's).
    unit, overwrite
        As for :meth:`~pendpaper.figures.FigureData.to_csv`: the curves' unit, and whether data redrawn for
        other values may replace an existing file.

    Returns
    -------
    pathlib.Path
        The file written.

    Examples
    --------
    >>> import tempfile
    >>> import pendpaper as pp
    >>> folder = tempfile.mkdtemp()
    >>> pp.figures.write_figure_data(12, folder).name
    'fig12.csv'
    """
    return figure_data(ref, chain, values, link=link).to_csv(path, unit=unit, overwrite=overwrite)
