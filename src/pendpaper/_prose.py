r"""Numbers for the prose: glue each one for the page, and guard every one the page shows.

A chapter glues the numbers its text shows with :func:`glue` (a thin layer over
``myst_nb.glue``) and ends with one cell, marked ``# NBVAL_CHECK_OUTPUT``, that calls
:func:`check`.  :func:`check` reads the notebook's Markdown, finds every
``{glue:text}`key:format``` (and ``{glue:md}``), and prints each value exactly as the
page shows it, one line per use.  nbval compares those lines on every test run, so a
changed number anywhere in the prose fails the tests.

Values that depend on the machine cannot be compared that way, and :func:`check`
prints their bound instead of the value:

* a round-off-level residual is glued with ``bound=(low, high)``, and :func:`glue`
  raises if it leaves the bound;
* a value derived from a clock (a time, a ratio of times, a fitted exponent) is glued
  with ``timing=(low, high)``, and its bound is checked only where the environment
  variable ``PENDPAPER_CHECK_TIMINGS`` is ``1`` -- ``make book`` and ``make benchmark``
  set it; the test run never does, so no clock can fail a test.

>>> from pendpaper import prose                          # doctest: +SKIP
>>> prose.glue("ch61-fig08-n5", w[4])                     # doctest: +SKIP
>>> prose.glue("perf-t-million", seconds, timing=(0, 60))  # doctest: +SKIP
>>> prose.check("06-1-translating-pivot.ipynb")           # doctest: +SKIP
ch61-fig08-n5:.3f = 1.234
perf-t-million:.1f = a timing, make book checks it in [0, 60]
"""

from __future__ import annotations

import json
import math
import numbers
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["CONTINUATION", "Use", "check", "glue", "page_uses", "plain_text", "shown"]

_ROLE = re.compile(r"\{glue(?::(text|md))?\}`([^`]+)`")
_DIRECTIVE = re.compile(r"^\s*```\{glue(?::(text|md))?\}\s+(\S+)\s*$", re.MULTILINE)


@dataclass(frozen=True)
class Use:
    """One place a page shows a glued value.

    Attributes
    ----------
    key : str
        The glue key.
    format : str
        The format spec after the key (``".3f"``), or ``""`` for the value as glued.
    kind : str
        ``"text"`` or ``"md"``.
    """

    key: str
    format: str
    kind: str

    @property
    def label(self) -> str:
        """``key:format`` as written on the page."""
        return f"{self.key}:{self.format}" if self.format else self.key


@dataclass(frozen=True)
class _Glued:
    value: Any
    bound: tuple[float, float] | None
    timing: bool = False


_GLUED: dict[str, _Glued] = {}
TIMINGS = "PENDPAPER_CHECK_TIMINGS"
"""The environment variable that turns the check of ``timing=`` bounds on (``make book``, ``make benchmark``)."""
CONTINUATION = "    "
"""Indent of a multi-line value's further lines in :func:`check`'s output (a ``{glue:md}`` table)."""


def _plain(value: Any) -> Any:
    """Numpy scalars as Python numbers (their repr is what glue stores and MyST parses)."""
    return value.item() if isinstance(value, np.generic) else value


def glue(
    key: str, value: Any, *, bound: tuple[float, float] | None = None, timing: tuple[float, float] | None = None
) -> None:
    """Glue ``value`` under ``key`` for the page, and remember it.

    In a kernel the cell also shows ``key:format = value`` for each use of the key in the
    Markdown of the notebooks beside it (as :func:`check` prints them): JupyterLab shows
    ``{glue:text}`` roles as markup, so a reader there reads the numbers under the cell
    that computes them.  The book removes the cells that glue (tag ``remove-cell``).

    Parameters
    ----------
    key : str
        The glue key the Markdown refers to.
    value : number, str or IPython.display.Markdown
        The value.  Numpy scalars are stored as Python numbers.
    bound : (float, float), optional
        Declares the value machine-dependent (a round-off-level residual): it must
        lie in ``[low, high]``, and :func:`check` prints the bound, not the value.
    timing : (float, float), optional
        Declares the value derived from a clock: :func:`check` prints the bound, not
        the value, and the value must lie in ``[low, high]`` only where the
        environment variable ``PENDPAPER_CHECK_TIMINGS`` is ``1`` (the book build).

    Raises
    ------
    ValueError
        If a number is not finite, if a bound is not an increasing pair, if both
        ``bound`` and ``timing`` are given, or if the value lies outside a bound
        that is checked.
    """
    from myst_nb import glue as myst_glue

    value = _plain(value)
    if isinstance(value, numbers.Real) and not isinstance(value, bool) and not math.isfinite(value):
        raise ValueError(f"glued value {key!r} must be finite, got {value!r}")
    if bound is not None and timing is not None:
        raise ValueError(f"glued value {key!r} takes bound or timing, not both, got bound={bound!r}, timing={timing!r}")
    limits = bound if timing is None else timing
    if limits is not None:
        low, high = (float(b) for b in limits)
        if not low < high:
            raise ValueError(f"bound of {key!r} must be an increasing pair, got {limits!r}")
        checked = timing is None or os.environ.get(TIMINGS) == "1"
        if checked and not low <= value <= high:
            what = "timing" if timing is not None else "machine-dependent value"
            raise ValueError(f"{what} {key!r} = {value!r} is outside its bound [{low:g}, {high:g}]")
        limits = (low, high)
    _GLUED[key] = _Glued(value, limits, timing is not None)
    myst_glue(key, value, display=False)
    _show_beside(key)


def _line(use: Use, glued: _Glued) -> str:
    """The line :func:`check` prints for ``use``: the value as the page shows it, or its bound."""
    if glued.bound is None:
        return f"{use.label} = " + shown(use, plain_text(glued.value)).replace("\n", "\n" + CONTINUATION)
    low, high = glued.bound
    if glued.timing:
        return f"{use.label} = a timing, make book checks it in [{low:g}, {high:g}]"
    return f"{use.label} = machine-dependent, checked in [{low:g}, {high:g}]"


_PAGES: dict[Path, tuple[float, list[Use]]] = {}


def _uses_beside(key: str) -> list[Use]:
    """Every use of ``key`` in the notebooks of the working directory (a running notebook's own folder)."""
    uses = []
    for path in sorted(Path.cwd().glob("*.ipynb")):
        mtime = path.stat().st_mtime
        if path not in _PAGES or _PAGES[path][0] != mtime:
            try:
                _PAGES[path] = (mtime, _notebook_uses(path))
            except (OSError, ValueError, KeyError):
                _PAGES[path] = (mtime, [])
        uses += [u for u in _PAGES[path][1] if u.key == key]
    return list(dict.fromkeys(uses))


def _show_beside(key: str) -> None:
    """In a kernel, show the glued value under the cell that glues it, as the page shows it.

    JupyterLab renders ``{glue:text}`` roles as their source; this line lets a reader there read the number
    next to the code that computes it.  The book removes these cells (``remove-cell``), so it shows the value in
    the text only.
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with myst_nb
        return
    shell = get_ipython()
    if shell is None or not hasattr(shell, "kernel"):
        return
    from IPython.display import display

    glued = _GLUED[key]
    uses = _uses_beside(key) or [Use(key, "", "text")]
    display({"text/plain": "\n".join(_line(use, glued) for use in uses)}, raw=True)


def page_uses(markdown: str) -> list[Use]:
    """Every glued value a piece of MyST Markdown shows, in order of appearance."""
    found = [(m.start(), m.group(1) or "text", m.group(2)) for m in _ROLE.finditer(markdown)]
    found += [(m.start(), m.group(1) or "text", m.group(2)) for m in _DIRECTIVE.finditer(markdown)]
    uses = []
    for _, kind, content in sorted(found):
        key, _, fmt = content.partition(":")
        uses.append(Use(key.strip(), fmt.strip(), kind))
    return uses


def _notebook_uses(path: Path) -> list[Use]:
    cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    return page_uses("\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown"))


def plain_text(value: Any) -> str:
    """What glue stores as a value's ``text/plain`` (or, for Markdown, its ``text/markdown``)."""
    return getattr(value, "data", None) or repr(value)


def shown(use: Use, plain: str) -> str:
    """What the page shows for ``use`` of a value stored as ``plain`` (MyST-NB's own formatting rule)."""
    if use.kind == "md":
        return plain
    from myst_nb.core.variables import format_plain_text

    return format_plain_text(plain, use.format)


def check(notebook: str | Path) -> None:
    """Print every glued value the notebook's Markdown shows, as the page shows it; raise if one is unguarded.

    One line ``key:format = text`` per use, in page order; a multi-line value (a
    ``{glue:md}`` table) continues on lines indented by four spaces.

    Parameters
    ----------
    notebook : str or path
        The notebook's file (relative to the working directory, which for a
        running notebook is its own folder).

    Raises
    ------
    ValueError
        If the page shows a key that was not glued through :func:`glue` in this
        kernel, or if a key was glued but no page use shows it.
    """
    uses = _notebook_uses(Path(notebook))
    missing = sorted({u.key for u in uses} - set(_GLUED))
    if missing:
        raise ValueError(f"{notebook}: the page shows keys never glued through pendpaper._prose.glue: {missing}")
    unused = sorted(set(_GLUED) - {u.key for u in uses})
    if unused:
        raise ValueError(f"{notebook}: glued but never shown (remove them or show them): {unused}")
    print("\n".join(_line(use, _GLUED[use.key]) for use in dict.fromkeys(uses)))
