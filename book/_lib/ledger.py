"""Derived versus printed: the exact comparison and each chapter's table of the paper's equations.

A chapter creates one :class:`Ledger` for the equation numbers it covers, calls
:meth:`Ledger.compare` next to each derivation (it shows both sides as rendered
math and records whether they agree), :meth:`Ledger.define` for definitions and
assumptions, and finally :meth:`Ledger.check`, which prints the table and raises
if a result disagrees with what is expected of it: a confirmed equation must
agree, an erratum (an id in ``pendpaper/data/errata/*.toml``) must not,
unless the erratum is about a label or a duplicate (``agrees=True``).
"""

from __future__ import annotations

import random
import re
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cache
from importlib.resources import files

import sympy as sp

from pendpaper._checking import Column, Report

ERRATA_FOLDER = "data/errata"


def agree(derived: sp.Basic, printed: sp.Basic) -> bool:
    """Exactly equal: ``simplify(derived - printed) == 0`` (elementwise for matrices).

    The difference is expanded first; a nonzero polynomial is not zero.  If functions such as
    ``sin`` remain, the difference is evaluated at a fixed pseudo-random point: a clearly nonzero
    value proves inequality; otherwise the difference is brought to a trigonometric normal form
    (:func:`trig_normal_form`), and failing that ``simplify`` must reduce it to zero.
    """
    if isinstance(derived, sp.MatrixBase) or isinstance(printed, sp.MatrixBase):
        a, b = sp.Matrix(derived), sp.Matrix(printed)
        return a.shape == b.shape and all(agree(x, y) for x, y in zip(a, b, strict=True))
    difference = sp.expand(sp.sympify(derived) - sp.sympify(printed))
    if difference == 0:
        return True
    if not difference.atoms(sp.Function):
        return False
    rng = random.Random(0)
    point = {x: sp.Rational(rng.randint(1, 999), 1000) for x in sorted(difference.free_symbols, key=str)}
    if abs(difference.evalf(30, subs=point)) > 1e-20:
        return False
    return trig_normal_form(difference) == 0 or sp.simplify(difference) == 0


def trig_normal_form(expr: sp.Expr) -> sp.Expr:
    """``expr`` with sines and cosines of sums expanded and ``sin(x)**2`` replaced by ``1 - cos(x)**2``.

    For a polynomial in sines and cosines of symbols this is a normal form: it is zero exactly
    when ``expr`` is zero.
    """
    expanded = sp.expand(sp.expand_trig(expr))

    def reduce(power: sp.Pow) -> sp.Expr:
        times, rest = divmod(int(power.exp), 2)
        return sp.sin(power.base.args[0]) ** rest * (1 - sp.cos(power.base.args[0]) ** 2) ** times

    return sp.expand(expanded.replace(
        lambda e: e.is_Pow and isinstance(e.base, sp.sin) and e.exp.is_Integer and e.exp >= 2, reduce))


@cache
def errata_ids() -> frozenset[str]:
    """The ids of every erratum in the package's ``pendpaper/data/errata/*.toml`` files."""
    folder = files("pendpaper").joinpath(ERRATA_FOLDER)
    return frozenset(entry["id"] for path in folder.iterdir() if path.name.endswith(".toml")
                     for entry in tomllib.loads(path.read_text(encoding="utf-8")).get("erratum", []))


@dataclass
class Row:
    """One line of the table: a label such as ``"9"`` or ``"33 repaired"``, and its checks."""

    label: str
    status: str
    expected: bool | None = None
    results: list[bool] = field(default_factory=list)

    @property
    def equation(self) -> int | None:
        """The equation number the label starts with (``None`` for rows like ``"Sect. 6.1.2"``)."""
        match = re.match(r"(\d+)(\s|$)", self.label)
        return int(match.group(1)) if match else None

    @property
    def ok(self) -> bool:
        return self.expected is None or all(r == self.expected for r in self.results)

    def check_text(self) -> str:
        if self.expected is None:
            return "-"
        cases = f" ({len(self.results)} cases)" if len(self.results) > 1 else ""
        if not self.ok:
            return f"UNEXPECTED: {sum(self.results)} of {len(self.results)} agree"
        return ("derived = printed" if self.expected else "derived != printed") + cases


class Ledger:
    """The equations of one chapter and the outcome of checking each.

    Parameters
    ----------
    equations : iterable of int
        The paper's equation numbers this chapter must account for.
    """

    def __init__(self, equations: Iterable[int]) -> None:
        self.equations = tuple(equations)
        self.rows: dict[str, Row] = {}

    def _row(self, label: str, status: str, expected: bool | None) -> Row:
        row = self.rows.setdefault(label, Row(label, status, expected))
        if (row.status, row.expected) != (status, expected):
            raise ValueError(f"label {label!r} was recorded as {row.status!r}, now {status!r}")
        return row

    def compare(self, label: str, derived: sp.Basic, printed: sp.Basic, *, erratum: str | None = None,
                agrees: bool | None = None, lhs: str = "", show: bool = True) -> bool:
        """Compare a derived result with the paper's printed one; record and (optionally) show both.

        Parameters
        ----------
        label : str
            The equation number, optionally followed by a space and a qualifier (``"24 first line"``).
        derived, printed : sympy expression or matrix
            What sympy derives and the paper's equation as transcribed.
        erratum : str, optional
            The id of the erratum in ``equations.toml`` that this comparison is evidence for.
        agrees : bool, optional
            Whether the two are expected to agree; by default yes for a confirmed equation and
            no for an erratum (pass ``True`` for an erratum about a label or a duplicate).
        lhs : str, optional
            LaTeX for the left-hand side, shown before ``=``.
        show : bool, optional
            Display both sides as rendered math and the verdict (the default).

        Returns
        -------
        bool
            Whether the two agree exactly.
        """
        if erratum is not None and erratum not in errata_ids():
            raise ValueError(f"erratum must be an id in {ERRATA_FOLDER}/*.toml, got {erratum!r}")
        expected = (erratum is None) if agrees is None else agrees
        result = agree(derived, printed)
        self._row(label, "confirmed" if erratum is None else f"erratum {erratum}", expected).results.append(result)
        if show:
            from IPython.display import Math, display

            prefix = f"{lhs} = " if lhs else ""
            rows = [rf"\text{{{name} ({label}):}} &\quad {prefix}{sp.latex(expr, order='none')}"
                    for name, expr in (("derived", derived), ("printed", printed))]
            verdict = r"\text{derived} = \text{printed}" if result else r"\text{derived} \neq \text{printed}"
            body = r" \\ ".join([*rows, rf"&\quad \Rightarrow\ {verdict}"])
            display(Math(rf"\begin{{aligned}}{body}\end{{aligned}}"))
        return result

    def compare_all(self, label: str, cases: Iterable[tuple[object, sp.Basic, sp.Basic]], *,
                    erratum: str | None = None, agrees: bool | None = None, lhs: str = "",
                    show: object = None) -> None:
        """:meth:`compare` for many cases ``(key, derived, printed)``, e.g. one per ``(n, k)``.

        Only the case whose key equals ``show`` is displayed; a one-line count of the cases
        that agree is printed.
        """
        results = [self.compare(label, derived, printed, erratum=erratum, agrees=agrees, lhs=lhs, show=key == show)
                   for key, derived, printed in cases]
        print(f"({label}): {sum(results)} of {len(results)} cases agree")

    def define(self, label: str, kind: str = "definition") -> None:
        """Record an equation that states a definition or an assumption, not a result."""
        self._row(label, kind, None)

    def check(self, *, enforce: bool = True) -> Report:
        """The table ``eq. | status | check``, one line per label in the order recorded, as a :class:`Report`.

        Its ``failures`` are the wrong outcomes and the equations not accounted for; it raises
        :class:`~pendpaper.CheckFailed` if there are any, unless ``enforce=False``.
        """
        rows = list(self.rows.values())
        problems = [f"({r.label}): {r.check_text()}" for r in rows if not r.ok]
        covered = {r.equation for r in rows}
        missing = [e for e in self.equations if e not in covered]
        if missing:
            problems.append(f"equations not accounted for: {missing}")
        confirmed = sum(1 for r in rows if r.status == "confirmed")
        errata = sum(1 for r in rows if r.status.startswith("erratum"))
        report = Report(
            "the chapter's equations, derived and printed",
            (Column("eq."), Column("status"), Column("check")),
            tuple((f"({r.label})", r.status, r.check_text()) for r in rows), tuple(rows),
            (f"{len(rows)} rows: {confirmed} confirmed, {errata} errata, "
             f"{len(rows) - confirmed - errata} other (definitions, assumptions, numbers)",),
            tuple(problems), separator=" | ")
        return report.enforce() if enforce else report
