"""Errata: every place the book finds the paper wrong, as data.

Two sources feed :func:`collect`:

* the published-number registry (:mod:`pendpaper.published`): every printed
  number the model does not reproduce, with its note;
* the files ``pendpaper/data/errata/*.toml``: equations, units, captions and claims,
  each entry written next to the chapter that shows the evidence.

Each :class:`Erratum` names a MyST ``label`` in the book where the deciding
computation is shown, so the errata chapter links to it.
"""


from ._errata import KINDS, Erratum, collect, errors

__all__ = [
    "KINDS",
    "Erratum",
    "collect",
    "errors",
]
