"""The published-number registry: records, their recomputation and the comparison table."""

from __future__ import annotations

import tomllib
from collections import Counter
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from functools import cache
from importlib.resources import files
from typing import Any

import numpy as np
import scipy.optimize

from .._checking import Column, Report
from .._namespace import set_module
from .._validation import ArgumentTypeError, instance, integer, strings
from ..modal import natural_frequencies
from ..model import STANDARD_GRAVITY, Chain
from ..sweep import chain_at, extremum

_SYMBOL = {"mass": "m_{}", "length": "l_{}", "stiffness": "k_r{}", "cart_mass": "m_0", "g": "g"}
_UNIT = {"mass": "kg", "length": "m", "stiffness": "N m/rad", "cart_mass": "kg", "g": "m/s^2"}

STATUSES = ("reproduced", "discrepancy")
"""What the model gives for a printed number: the number again (to its printed digits), or not."""
QUANTITIES = ("frequency", "argmin", "parameter")
"""What a record prints: a frequency, where along a sweep a frequency is least, or a frequency at an unstated
parameter."""
_BASELINE = {"masses": 1.0, "lengths": 1.0, "cart_mass": 1.0, "stiffness": 1.0, "g": STANDARD_GRAVITY}


def chain_for(system: dict[str, Any]) -> Chain:
    """The :class:`~pendpaper.model.Chain` a registry ``system`` describes.

    ``system`` has ``pivot`` and ``n``; ``masses``, ``lengths`` and ``stiffness``
    may be scalars (every link) or lists (top first); anything unlisted is the
    paper's baseline (1 kg, 1 m, cart 1 kg, k_r = 1 N m/rad, g = 9.81 m/s²).
    """
    if not isinstance(system, dict):
        raise ArgumentTypeError(f"system must be a dict with at least 'pivot' and 'n', got {system!r}")
    if "pivot" not in system or "n" not in system:
        raise ValueError(f"system must be a dict with at least 'pivot' and 'n', got {system!r}")
    unknown = set(system) - {"pivot", "n", *_BASELINE}
    if unknown:
        raise ValueError(f"system has unknown key(s) {sorted(unknown)}: {system!r}")
    n = integer("system n", system["n"], low=1)
    full = {**_BASELINE, **system}

    def per_link(name: str) -> Any:
        value = full[name]
        return [float(value)] * n if np.ndim(value) == 0 else value

    pivot = full["pivot"]
    kwargs: dict[str, Any] = {"masses": per_link("masses"), "lengths": per_link("lengths"), "g": full["g"]}
    if pivot == "cart":
        kwargs["cart_mass"] = full["cart_mass"]
    elif pivot == "tilt":
        kwargs["stiffness"] = per_link("stiffness")
    return Chain(pivot, **kwargs)


def _expand(system: dict[str, Any]) -> dict[str, Any]:
    """The system with every parameter explicit (lists per link), for machine readers."""
    c = chain_for(system)
    out: dict[str, Any] = {"pivot": c.pivot, "n": c.n, "masses": c.masses.tolist(), "lengths": c.lengths.tolist()}
    if c.cart_mass is not None:
        out["cart_mass"] = c.cart_mass
    if c.stiffness is not None:
        out["stiffness"] = c.stiffness.tolist()
    out["g"] = c.g
    return out


@dataclass(frozen=True)
class Record:
    """One number the paper prints.

    Attributes
    ----------
    id : str
        Unique id, ``"<section>-<what>"``.
    section, figure, equation : str, int or None, str or None
        Where the number is printed.
    quote : str
        The paper's words around it.
    printed : str
        The value exactly as printed; its digits set the tolerance.
    unit : str
        The unit as printed (the paper's "Hz" are rad/s); ``""`` if none.
    system : dict
        The system, every parameter explicit: pivot, n, masses, lengths, cart_mass / stiffness, g.
    mode : int
        ``k >= 1``: the k-th lowest non-zero natural frequency; ``0``: the cart's rigid-body mode.
    quantity : str
        ``"frequency"``; ``"argmin"`` (where along ``sweep`` the mode's frequency is least); or
        ``"parameter"`` (the value of the unstated ``sweep`` parameter at which the mode has the printed frequency).
    sweep : dict or None
        For ``"argmin"`` and ``"parameter"``: ``parameter``, ``link``, ``start``, ``stop`` (the search range).
    group : str
        For ``"parameter"``: the records read at one unstated parameter value (see :func:`reproduce`).
    expected : str
        ``"reproduced"`` or ``"discrepancy"``: what the model gives (held by the tests).
    note : str
        For a discrepancy: what the paper claims, what the model gives, the likely cause.

    Examples
    --------
    >>> import pendpaper as pp
    >>> record = pp.published.records(ids=["3.1-eq41-omega0"])[0]
    >>> record.section, record.equation, record.printed
    ('3.1', '41', '0')
    """

    id: str
    section: str
    figure: int | None
    equation: str | None
    quote: str
    printed: str
    unit: str
    system: dict[str, Any]
    mode: int
    quantity: str = "frequency"
    sweep: dict[str, Any] | None = None
    group: str = ""
    expected: str = "reproduced"
    note: str = ""

    @property
    def value(self) -> float:
        """The printed value as a number."""
        return float(self.printed)

    @property
    def decimals(self) -> int:
        """Digits printed after the decimal point."""
        return len(self.printed.partition(".")[2])

    @property
    def tolerance(self) -> float:
        """One unit of the last printed digit."""
        return 10.0 ** -self.decimals

    @property
    def where(self) -> str:
        """``"Sect. 6.1.2, Fig. 12"``, ``"Sect. 3.1, eq. (41)"``, ..."""
        parts = [f"Sect. {self.section}"]
        if self.figure:
            parts.append(f"Fig. {self.figure}")
        if self.equation:
            parts.append(f"eq. ({self.equation})")
        return ", ".join(parts)

    def chain(self) -> Chain:
        """The system as a :class:`~pendpaper.model.Chain`."""
        return chain_for(self.system)

    def compute(self) -> float:
        """The model's value of this quantity, now."""
        c = self.chain()
        index = self.mode if c.pivot == "cart" else self.mode - 1
        if self.quantity == "frequency":
            return float(natural_frequencies(c)[index])
        assert self.sweep is not None
        sw = self.sweep
        if self.quantity == "parameter":
            return self._parameter_at(self.value)
        grid = np.linspace(sw["start"], sw["stop"], 91)
        return extremum(c, sw["parameter"], grid, index, link=sw.get("link")).at

    def _parameter_at(self, frequency: float) -> float:
        """The value of the record's swept parameter at which its mode has ``frequency`` (NaN: none in the range)."""
        c, sw = self.chain(), self.sweep or {}
        index = self.mode if c.pivot == "cart" else self.mode - 1

        def miss(x: float) -> float:
            return float(natural_frequencies(chain_at(c, sw["parameter"], x, sw.get("link")))[index]) - frequency

        if miss(sw["start"]) * miss(sw["stop"]) > 0:  # no value in the range gives the frequency
            return float("nan")
        return float(scipy.optimize.brentq(miss, sw["start"], sw["stop"], xtol=1e-12, rtol=1e-12))

    def interval(self) -> tuple[float, float]:
        """For a ``"parameter"`` record: the range of the parameter over which the mode stays within one unit of the
        last printed digit of the printed value (within the sweep's range; NaNs when no value gives it).

        Raises
        ------
        ValueError
            For a record of another quantity.

        Examples
        --------
        >>> import pendpaper as pp
        >>> top = pp.published.records(ids=["6.2.4-fig46-top-k10"])[0]
        >>> [round(k, 3) for k in top.interval()]
        [9.913, 9.941]
        """
        if self.quantity != "parameter":
            raise ValueError(f"interval applies to quantity='parameter' records, got {self.quantity!r} for {self.id!r}")
        assert self.sweep is not None
        centre, ends = self._parameter_at(self.value), [self._parameter_at(self.value + d) for d in (-self.tolerance,
                                                                                                    self.tolerance)]
        far = self.sweep["stop" if all(e <= centre for e in ends if not np.isnan(e)) else "start"]  # bound off range
        lo, hi = sorted(far if np.isnan(e) else e for e in ends)
        return (float("nan"),) * 2 if np.isnan(centre) else (float(lo), float(hi))


@dataclass(frozen=True)
class Reproduction(Record):
    """A :class:`Record` with the model's value: ``computed``, ``difference``, ``status``.

    Examples
    --------
    >>> import pendpaper as pp
    >>> r = pp.published.reproduce(figure=12)[0]
    >>> r.id, r.printed, f"{r.computed:.4f}", r.status
    ('6.1.2-fig12-start-top', '3.527', '3.5268', 'reproduced')
    """

    computed: float = field(default=float("nan"))
    status: str = ""

    @property
    def difference(self) -> float:
        """``computed - printed``."""
        return self.computed - self.value

    @property
    def computed_at_printed_digits(self) -> str:
        """The computed value formatted with as many decimals as the paper printed.

        For a ``"parameter"`` record: the parameter that reproduces the printed
        value, as ``k_r1 = 9.93`` (two decimals; :meth:`Record.interval` gives the range its printed digits allow).
        """
        if self.quantity == "parameter":
            return f"{self.parameter_symbol} = {self.computed:.2f}"
        return f"{self.computed:.{self.decimals}f}"

    @property
    def computed_unit(self) -> str:
        """The unit of ``computed``: ``"rad/s"`` for a frequency, else the swept parameter's (``"N m/rad"``)."""
        if self.quantity == "frequency":
            return "rad/s"
        assert self.sweep is not None
        return _UNIT[self.sweep["parameter"]]

    @property
    def parameter_symbol(self) -> str:
        """For a ``"parameter"`` record, the unstated parameter's symbol (``"k_r1"``); else ``""``."""
        if self.quantity != "parameter":
            return ""
        assert self.sweep is not None
        return _SYMBOL[self.sweep["parameter"]].format(self.sweep.get("link"))

    def as_dict(self) -> dict[str, Any]:
        """Every field, plus ``where``, ``tolerance`` and ``difference``."""
        return {**asdict(self), "where": self.where, "tolerance": self.tolerance, "difference": self.difference}


def _record(raw: dict[str, Any]) -> Record:
    rid = raw.get("id", "<no id>")
    required = {"id", "section", "quote", "printed", "system", "mode"}
    missing = required - set(raw)
    if missing:
        raise ValueError(f"published record {rid!r} lacks {sorted(missing)}")
    quantity = raw.get("quantity", "frequency")
    if quantity not in QUANTITIES:
        raise ValueError(f"published record {rid!r}: quantity must be one of {QUANTITIES}, got {quantity!r}")
    expected = raw.get("expected", "reproduced")
    if expected not in STATUSES:
        raise ValueError(f"published record {rid!r}: expected must be one of {STATUSES}, got {expected!r}")
    if expected == "discrepancy" and not raw.get("note"):
        raise ValueError(f"published record {rid!r}: a discrepancy needs a note explaining it")
    if (quantity != "frequency") != ("sweep" in raw):
        raise ValueError(f"published record {rid!r}: 'sweep' goes with quantity='argmin' or 'parameter' only")
    if (quantity == "parameter") != bool(raw.get("group")):
        raise ValueError(f"published record {rid!r}: 'group' goes with quantity='parameter' and only with it")
    float(raw["printed"])  # a printed value must be a number
    return Record(
        id=rid,
        section=raw["section"],
        figure=raw.get("figure") or None,
        equation=raw.get("equation") or None,
        quote=raw["quote"],
        printed=raw["printed"],
        unit=raw.get("unit", ""),
        system=_expand(raw["system"]),
        mode=raw["mode"],
        quantity=quantity,
        sweep=raw.get("sweep"),
        group=raw.get("group", ""),
        expected=expected,
        note=raw.get("note", "").strip(),
    )


@cache
def _records() -> tuple[Record, ...]:
    data = tomllib.loads(files("pendpaper").joinpath("data/published.toml").read_text(encoding="utf-8"))
    recs = tuple(_record(raw) for raw in data["record"])
    dupes = [rid for rid, count in Counter(r.id for r in recs).items() if count > 1]
    if dupes:
        raise ValueError(f"published record ids must be unique, repeated: {dupes}")
    return recs


def _select(section: str | None, figure: int | None, ids: Iterable[str] | None) -> list[Record]:
    recs = list(_records())
    if section is not None:
        instance("section", section, str, "a section number such as '3.1'")
    if figure is not None:
        integer("figure", figure, low=1, high=50, what="a figure number")
    if ids is not None:
        wanted = strings("ids", ids, what="a record id")
        known = {r.id for r in recs}
        unknown = [i for i in wanted if i not in known]
        if unknown:
            raise ValueError(f"ids not in the registry: {unknown}")
        recs = [r for r in recs if r.id in wanted]
    if section is not None:
        recs = [r for r in recs if r.section == section or r.section.startswith(section + ".")]
        if not recs:
            raise ValueError(f"section {section!r} has no published numbers")
    if figure is not None:
        recs = [r for r in recs if r.figure == figure]
        if not recs:
            raise ValueError(f"figure {figure!r} has no published numbers")
    return recs


@set_module("pendpaper.published")
def records(section: str | None = None, figure: int | None = None, ids: Iterable[str] | None = None) -> list[Record]:
    """The registry's records, optionally those of a section (prefix match), a figure or given ids.

    Examples
    --------
    >>> import pendpaper as pp
    >>> [r.id for r in pp.published.records(figure=12)][:2]
    ['6.1.2-fig12-start-top', '6.1.2-fig12-start-bottom']
    """
    return _select(section, figure, ids)


@set_module("pendpaper.published")
def reproduce(
    section: str | None = None, figure: int | None = None, ids: Iterable[str] | None = None
) -> list[Reproduction]:
    """Recompute every (selected) published number with the model.

    Returns
    -------
    list of Reproduction
        Each with ``printed``, ``computed``, ``status`` and ``note``.  A frequency
        or an argmin is ``"reproduced"`` within one unit of the last printed digit;
        a ``"parameter"`` record when one value of its parameter reproduces it and
        another record of its group to their printed digits (their
        :meth:`Record.interval` overlap; every record of the group is computed,
        selected or not); otherwise ``"discrepancy"``.

    Examples
    --------
    >>> import pendpaper as pp
    >>> sorted({r.status for r in pp.published.reproduce(section="3")})
    ['reproduced']
    """
    selected = _select(section, figure, ids)
    groups = {r.group for r in selected if r.group}
    members = {r.id: (r.group, r.compute(), r.interval()) for r in _records() if r.group in groups}
    out = []
    for rec in selected:
        if rec.group:
            _, computed, (lo, hi) = members[rec.id]
            ok = any(max(lo, other[0]) <= min(hi, other[1]) for rid, (group, _, other) in members.items()
                     if rid != rec.id and group == rec.group)
        else:
            computed = rec.compute()
            ok = abs(computed - rec.value) <= rec.tolerance * (1 + 1e-9)
        out.append(Reproduction(**asdict(rec), computed=computed, status=STATUSES[0] if ok else STATUSES[1]))
    return out


def summary(results: Iterable[Reproduction] | None = None) -> dict[str, int]:
    """Counts: ``{"total", "reproduced", "discrepancy"}``."""
    results = reproduce() if results is None else list(results)
    counts = Counter(r.status for r in results)
    return {"total": sum(counts.values()), **{s: counts.get(s, 0) for s in STATUSES}}


@set_module("pendpaper.published")
def check(
    section: str | None = None, figure: int | None = None, ids: Iterable[str] | None = None, *, enforce: bool = True
) -> Report:
    """Compare the selected published numbers with the model: printed | computed | status, as a table.

    The computed value is shown with the paper's printed digits, so the table is the same on every platform
    (this is what the book's nbval-checked cells show).  For a ``"parameter"`` record the computed column is
    the parameter that gives the printed frequency, ``k_r1 = 9.93 *``, and a note under the table says so.

    Parameters
    ----------
    section, figure, ids
        Which records, as for :func:`records` (default: all).
    enforce : bool, default True
        Raise :class:`~pendpaper.CheckFailed` if a status is not the expected one; ``enforce=False`` returns
        the report with its ``failures`` instead.

    Returns
    -------
    Report
        One row per record (the :class:`Reproduction` objects are its items); ``failures`` lists the numbers
        whose status drifted from the expected one: a number that should be reproduced and is not, or a known
        discrepancy that silently disappeared.

    Raises
    ------
    CheckFailed
        Unless ``enforce=False``, when ``failures`` is not empty.

    Examples
    --------
    >>> import pendpaper as pp
    >>> print(pp.published.check(ids=["3.1-eq41-omega1"]))
    id                    printed          computed  status
    3.1-eq41-omega1         3.527             3.527  reproduced
    1 numbers: 1 reproduced, 0 discrepancies
    """
    results = reproduce(section, figure, ids)
    rows = []
    for r in results:
        flag = "" if r.status == r.expected else "   <-- expected " + r.expected
        computed = r.computed_at_printed_digits + " *" * (r.quantity == "parameter")
        rows.append((r.id, f"{r.printed} {r.unit}".strip(), computed, r.status + flag))
    notes = [f"* computed: the {symbol} ({unit}) at which the model has the printed frequency (the paper does not\n"
             f"  state it); reproduced when one {symbol} gives it and another value of its figure to the printed\n"
             "  digits"
             for symbol, unit in dict.fromkeys((r.parameter_symbol, r.computed_unit) for r in results
                                               if r.parameter_symbol)]
    counts = summary(results)
    notes.append(f"{counts['total']} numbers: {counts['reproduced']} reproduced, {counts['discrepancy']} discrepancies")
    report = Report(
        "the paper's printed numbers against the model",
        (Column("id"), Column("printed", ">", 12), Column("computed", ">", 16), Column("status")),
        tuple(rows), tuple(results), tuple(notes),
        tuple(f"{r.id}: {r.status}, expected {r.expected}" for r in results if r.status != r.expected))
    return report.enforce() if enforce else report
