"""The errata as data, from the registry and the errata files: the implementation of :mod:`pendpaper.errata`."""

from __future__ import annotations

import tomllib
from collections import Counter
from dataclasses import dataclass
from importlib.resources import files

from .._namespace import set_module
from ..published import Reproduction, reproduce

KINDS = ("number", "equation", "unit", "caption", "claim", "scope", "text")
"""``"scope"``: a claim that holds for the paper's own chains but not in general (not an error in its results)."""
_FIELDS = ("id", "kind", "where", "paper", "correct", "evidence", "label")


@dataclass(frozen=True)
class Erratum:
    """One thing the paper gets wrong.

    Attributes
    ----------
    id : str
        Unique id.
    kind : str
        One of :data:`KINDS`.
    where : str
        Where in the paper (section, equation, figure).
    paper : str
        What the paper says.
    correct : str
        What is right.
    evidence : str
        The computation that decides it.
    label : str
        The MyST target of the book cell that shows the evidence.
    source : str
        ``"published"`` (the registry) or the errata file's stem.
    caveat : str
        How far the evidence goes, where it stops short of the typeset article (``""``: it does not).  The
        book reads the paper in a text extraction (LaTeX), so a slip it finds in an equation may be the
        extraction's.
    summary : str
        What differs, in one line (the gallery's verdict on a figure, ``pendpaper check --figure``); ``""``
        for the errata that concern no figure and give none.

    Examples
    --------
    >>> import pendpaper as pp
    >>> e = pp.errata.collect()[0]
    >>> e.id, e.kind
    ('number-6.1.2-fig11-bottom', 'number')
    """

    id: str
    kind: str
    where: str
    paper: str
    correct: str
    evidence: str
    label: str
    source: str
    caveat: str = ""
    summary: str = ""


def published_label(section: str) -> str:
    """The MyST target of the checked cell for a paper section: ``"6.1.2"`` -> ``"published-check-6-1"``.

    Book machinery (the index page links each section's row to it), not part of the public namespace.
    """
    return "published-check-" + "-".join(section.split(".")[:2])


def _correction(r: Reproduction) -> str:
    """What the model gives for a printed number that it does not reproduce, in the unit of what it gives."""
    if r.quantity == "parameter":  # a frequency at an unstated parameter: the parameter that gives it
        return f"the printed value needs {r.computed_at_printed_digits} {r.computed_unit}"
    return f"{r.computed_at_printed_digits} {r.computed_unit}"


def _from_registry() -> list[Erratum]:
    out = []
    for r in reproduce():
        if r.status != "discrepancy":
            continue
        out.append(
            Erratum(
                id=f"number-{r.id}",
                kind="number",
                where=r.where,
                paper=f"{r.printed} {r.unit}".strip() + f" ({r.quote})",
                correct=_correction(r),
                evidence=r.note,
                label=published_label(r.section),
                source="published",
                summary=f"printed {r.printed}, " + ("which needs " if r.quantity == "parameter" else "the model ")
                + f"{r.computed_at_printed_digits} {r.computed_unit}",
            )
        )
    return out


def _from_files() -> list[Erratum]:
    out = []
    folder = files("pendpaper").joinpath("data/errata")
    for entry in sorted(folder.iterdir(), key=lambda p: p.name):
        if not entry.name.endswith(".toml"):
            continue
        stem = entry.name.removesuffix(".toml")
        for raw in tomllib.loads(entry.read_text(encoding="utf-8")).get("erratum", []):
            missing = [f for f in _FIELDS if not str(raw.get(f, "")).strip()]
            if missing:
                raise ValueError(f"erratum {raw.get('id', '<no id>')!r} in {entry.name} lacks {missing}")
            if raw["kind"] not in KINDS:
                kind = raw["kind"]
                raise ValueError(f"erratum {raw['id']!r} in {entry.name}: kind must be one of {KINDS}, got {kind!r}")
            summary = " ".join(str(raw.get("summary", "")).split())
            out.append(Erratum(**{f: str(raw[f]).strip() for f in _FIELDS}, source=stem,
                               caveat=str(raw.get("caveat", "")).strip(), summary=summary))
    return out


@set_module("pendpaper.errata")
def collect() -> list[Erratum]:
    """Every erratum: the registry's discrepancies first, then the files', in file order.

    Raises
    ------
    ValueError
        If an entry lacks a field, has an unknown kind, or two entries share an id.

    Examples
    --------
    >>> import pendpaper as pp
    >>> errata = pp.errata.collect()
    >>> sorted({e.kind for e in errata}) == sorted(pp.errata.KINDS)
    True
    """
    items = _from_registry() + _from_files()
    dupes = [i for i, c in Counter(e.id for e in items).items() if c > 1]
    if dupes:
        raise ValueError(f"erratum ids must be unique, repeated: {dupes}")
    return items


@set_module("pendpaper.errata")
def errors() -> list[Erratum]:
    """The errata that are errors in the paper: every kind but ``"scope"`` (claims that only overreach).

    Examples
    --------
    >>> import pendpaper as pp
    >>> all(e.kind != "scope" for e in pp.errata.errors())
    True
    """
    return [e for e in collect() if e.kind != "scope"]
