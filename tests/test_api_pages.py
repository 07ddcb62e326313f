"""The API reference (book/api.md and book/api/*.md): one page per public namespace, each opening with a table of
every name of the namespace's ``__all__``, then an entry per name; no built page over 400 KB (issue 20, item 3)."""

from __future__ import annotations

import importlib
import sys
from html.parser import HTMLParser
from pathlib import Path
from types import ModuleType

import pytest
import yaml

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
sys.path.insert(0, str(BOOK / "_ext"))
import api_refs  # noqa: E402  (the book's extension: where the tables' links point)

PAGES = {  # namespace -> its page, relative to book/
    "pendpaper": "api", "pendpaper.model": "api/model", "pendpaper.modal": "api/modal",
    "pendpaper.sweep": "api/sweep", "pendpaper.design": "api/design", "pendpaper.veering": "api/veering",
    "pendpaper.continuum": "api/continuum", "pendpaper.response": "api/response",
    "pendpaper.nonlinear": "api/nonlinear", "pendpaper.parametric": "api/parametric",
    "pendpaper.feedback": "api/feedback", "pendpaper.published": "api/published", "pendpaper.errata": "api/errata",
    "pendpaper.claims": "api/claims", "pendpaper.testing": "api/testing", "pendpaper.figures": "api/figures",
    "pendpaper.symbolic": "api/symbolic",
}
INTERNALS = {"pendpaper._prose": "api/internals"}  # not public: the book's tooling, last
MAX_BYTES = 400_000


def toc_files() -> list[str]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))
    found = []

    def walk(entries: list[dict]) -> None:
        for entry in entries:
            found.append(entry.get("file", ""))
            for key in ("parts", "chapters", "sections"):
                walk(entry.get(key, []))

    walk(toc["parts"])
    return found


def test_every_public_namespace_has_a_page():
    import pendpaper as pp

    public = {"pendpaper", *(f"pendpaper.{n}" for n in pp.__all__ if isinstance(getattr(pp, n), type(pp)))}
    assert public == set(PAGES)
    files = toc_files()
    start = files.index("book/howto")
    pages = dict.fromkeys([*PAGES.values(), *INTERNALS.values()])
    namespace_pages = [f"book/{page}" for page in pages if page != "api"]
    # the recipes, the API's index, then its namespace pages in PAGES's order, internals (prose among them) and
    # the figures' internals last
    assert files[start:start + 3 + len(namespace_pages)] == ["book/howto", "book/api", *namespace_pages,
                                                             "book/api/figure-internals"]
    assert namespace_pages[-1] == "book/api/internals"


@pytest.mark.parametrize("namespace", sorted({**PAGES, **INTERNALS}))
def test_each_page_opens_with_its_summary_table(namespace):
    text = (BOOK / f"{({**PAGES, **INTERNALS})[namespace]}.md").read_text(encoding="utf-8")
    assert f".. api-summary:: {namespace}\n" in text
    automodule = text.find(f".. automodule:: {namespace}\n")
    assert automodule >= 0, "no autodoc entry for the namespace"
    if namespace not in ("pendpaper", *INTERNALS):  # the package's page holds no entry; prose is internals
        assert text.index(".. api-summary::") < text.index(".. auto"), "the table comes first"


def test_summary_rows_are_every_name_with_its_first_docstring_line():
    for namespace in PAGES:
        module = importlib.import_module(namespace)
        rows = api_refs.summary_rows(namespace)
        assert [target.rsplit(".", 1)[1] for _, target, _ in rows] == list(module.__all__)
        assert all(summary and "\n" not in summary for *_, summary in rows), namespace
    modes = dict((target, summary) for _, target, summary in api_refs.summary_rows("pendpaper.modal"))
    assert modes["pendpaper.modal.natural_frequencies"].startswith("Natural frequencies of a chain")


def test_every_public_constant_has_its_docstring_and_an_entry():
    """A constant's docstring is read from the private module that assigns it (``api_refs``); its page names it in
    an ``autodata`` directive, or autodoc would leave it out."""
    constants = {f"{ns}.{name}" for ns in PAGES for name in importlib.import_module(ns).__all__
                 if not callable(obj := getattr(importlib.import_module(ns), name))
                 and not isinstance(obj, type | ModuleType)}
    assert constants <= set(api_refs.reexported_constants()), constants - set(api_refs.reexported_constants())
    missing = [name for name in sorted(constants)
               if f".. autodata:: {name}\n" not in (BOOK / f"{PAGES[name.rpartition('.')[0]]}.md").read_text("utf-8")]
    assert not missing, f"no autodata entry on the API page: {missing}"


class Page(HTMLParser):
    """The ids of a built page's entries, and the link targets in its summary tables."""

    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.table_links: list[str] = []
        self._depth = 0

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "table" and "api-summary" in (a.get("class") or ""):
            self._depth += 1
        elif tag == "a" and self._depth and a.get("href"):
            self.table_links.append(a["href"])

    def handle_endtag(self, tag: str) -> None:
        if tag == "table" and self._depth:
            self._depth -= 1


def anchors(target: str) -> set[str]:
    """The ids Sphinx gives an entry: an object's full name, or ``module-`` and a module's."""
    return {target, f"module-{target}"}


def check_built(html: Path) -> dict[str, int]:
    """Each namespace's built page: every ``__all__`` name in its table, linked to its entry; the sizes, by page.

    The package's own table links to the namespace pages (``Chain`` is documented in ``pendpaper.model``'s);
    every other namespace documents its names on its own page.
    """
    built = sorted((html / "book").glob("api*.html")) + sorted((html / "book" / "api").glob("*.html"))
    sizes = {str(path.relative_to(html)): path.stat().st_size for path in built}
    pages = {}
    for namespace, page in PAGES.items():
        pages[namespace] = Page()
        pages[namespace].feed((html / "book" / f"{page}.html").read_text(encoding="utf-8"))
    everywhere = set().union(*(page.ids for page in pages.values()))
    for namespace, page in pages.items():
        ids = everywhere if namespace == "pendpaper" else page.ids
        for _, target, _ in api_refs.summary_rows(namespace):
            assert any(href.rsplit("#", 1)[-1] in anchors(target) for href in page.table_links), (namespace, target)
            assert ids & anchors(target), (namespace, target, "has no entry")
    return sizes


@pytest.mark.browser  # the built book: the test command's second run, after the notebooks' one execution
def test_built_api_pages(book: Path):
    sizes = check_built(book)
    sources = [ROOT / "book" / "api.md", *sorted((ROOT / "book" / "api").glob("*.md"))]
    assert len(sizes) == len(sources), (sizes, sources)  # a page for each source, no stray one
    assert all(size <= MAX_BYTES for size in sizes.values()), sizes
