"""What the package's checks return: a :class:`Report` (a table of results with a plain and an HTML face), and
the :class:`CheckFailed` it raises when a result is not the expected one.

:func:`pendpaper.published.check`, :func:`pendpaper.claims.check` and the book's equation ledger compute,
compare each result with the one the book expects, and return a :class:`Report`; they print nothing.  The
command line prints it (``pendpaper check``); a notebook shows it as an HTML table.  They raise
:class:`CheckFailed` (:meth:`Report.enforce`) when any row differs from what was expected, unless called with
``enforce=False``, which returns the report with its ``failures``.
"""

from __future__ import annotations

import html
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any


class CheckFailed(Exception):
    """A check asked to enforce found results other than the expected ones.

    Attributes
    ----------
    report : Report
        The whole report; ``report.failures`` says which rows differ and how.

    Examples
    --------
    >>> import pendpaper as pp
    >>> report = pp.Report("a check", (), (), (), failures=("row 1: 2.40, expected 2.50",))
    >>> try:
    ...     report.enforce()
    ... except pp.CheckFailed as error:
    ...     print(error)
    a check: 1 result(s) differ from the expected: row 1: 2.40, expected 2.50
    """

    def __init__(self, report: Report) -> None:
        self.report = report
        super().__init__(f"{report.title}: {len(report.failures)} result(s) differ from the expected: "
                         + "; ".join(report.failures))


@dataclass(frozen=True)
class Column:
    """A column of a :class:`Report`: its heading, alignment (``"<"`` or ``">"``) and least width."""

    name: str
    align: str = "<"
    width: int = 0


@dataclass(frozen=True)
class Report(Sequence[Any]):
    """The result of a check: one row per result, as a table, and the results themselves.

    A sequence of the result objects (``report[0]``, ``len(report)``, iteration), whose ``str`` and
    ``repr`` are a fixed-width text table (platform-stable: every number at the digits it is compared at)
    and whose ``_repr_html_`` is an HTML table, for Jupyter.

    Attributes
    ----------
    title : str
        What was checked.
    columns : tuple of Column
        The headings.
    rows : tuple of tuple of str
        The table's cells, one row per result.
    results : tuple
        The result objects, one per row.
    notes : tuple of str
        Lines printed under the table.
    failures : tuple of str
        One line for each result that differs from the one expected (empty: all as expected).
    separator : str
        Between the text table's columns.

    Examples
    --------
    >>> import pendpaper as pp
    >>> report = pp.published.check(section="3.1")
    >>> report.ok, len(report)
    (True, 3)
    >>> print(report)
    id                    printed          computed  status
    3.1-eq41-omega0             0                 0  reproduced
    3.1-eq41-omega1         3.527             3.527  reproduced
    3.1-eq41-omega2         6.813             6.813  reproduced
    3 numbers: 3 reproduced, 0 discrepancies
    """

    title: str
    columns: tuple[Column, ...]
    rows: tuple[tuple[str, ...], ...]
    results: tuple[Any, ...]
    notes: tuple[str, ...] = ()
    failures: tuple[str, ...] = ()
    separator: str = "  "

    @property
    def ok(self) -> bool:
        """Whether every result is the one expected."""
        return not self.failures

    def enforce(self) -> Report:
        """This report, if every result is the one expected.

        Raises
        ------
        CheckFailed
            Naming the results that differ.
        """
        if self.failures:
            raise CheckFailed(self)
        return self

    def __len__(self) -> int:
        return len(self.results)

    def __getitem__(self, index: Any) -> Any:
        return self.results[index]

    def __iter__(self) -> Iterator[Any]:
        return iter(self.results)

    def _widths(self) -> list[int]:
        return [max([c.width, len(c.name), *(len(row[i]) for row in self.rows)]) for i, c in enumerate(self.columns)]

    def __str__(self) -> str:
        widths = self._widths()

        def line(cells: Sequence[str]) -> str:
            padded = zip(cells, self.columns, widths, strict=True)
            return self.separator.join(f"{cell:{c.align}{w}}" for cell, c, w in padded)

        lines = [line([c.name for c in self.columns]), *(line(row) for row in self.rows), *self.notes]
        return "\n".join(text.rstrip() for text in lines)

    __repr__ = __str__

    def _repr_html_(self) -> str:
        def cells(tag: str, values: Sequence[str]) -> str:
            return "".join(f'<{tag} style="text-align:{"left" if c.align == "<" else "right"}">{html.escape(v)}</{tag}>'
                           for v, c in zip(values, self.columns, strict=True))

        body = "".join(f"<tr>{cells('td', row)}</tr>" for row in self.rows)
        notes = "".join(f"<p>{html.escape(n)}</p>" for n in self.notes)
        return (f"<table><caption>{html.escape(self.title)}</caption><thead><tr>"
                f"{cells('th', [c.name for c in self.columns])}</tr></thead><tbody>{body}</tbody></table>{notes}")
