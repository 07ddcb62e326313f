"""The API reference (book/api.md and book/api/*.md): one page per public namespace (a long one continued on the
pages of :data:`MORE_PAGES`), each opening with a table of every name of the namespace's ``__all__``, then an entry
per name; no built page over 400 KB (issue 20, item 3) nor over about 25,000 px on a phone (issue 27, item 6)."""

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
MORE_PAGES = {  # a namespace page -> the pages that continue it (each under ~25,000 px on a phone)
    "api/response": ["api/response-suspension", "api/response-tilt"],
    "api/symbolic": ["api/symbolic-steps"],
    "api/figures": ["api/figures-translation", "api/figures-masses", "api/figures-lengths", "api/figures-tilt",
                    "api/figures-stiffness"],
    "api/internals": ["api/kernels", "api/figure-internals", "api/figure-drawing"],
}
MAX_BYTES = 400_000
MAX_PHONE_LINES = 680
"""What a page may hold, in lines of text on a phone (:func:`phone_lines`): at the 33-37 px a line measured on the
API pages at 390 px (Chromium, this build), some 25,000 px, the longest a reader scrolls through (issue 27, item 6)."""
PHONE_CHARACTERS = 42
"""Characters of the reading font in a line of a 390 px phone screen."""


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
    namespace_pages = [f"book/{more}" for page in pages if page != "api" for more in [page, *MORE_PAGES.get(page, [])]]
    # the recipes, the API's index, then its namespace pages in PAGES's order, each followed by the pages that
    # continue it, internals (prose among them) and the other internals pages last
    assert files[start:start + 2 + len(namespace_pages)] == ["book/howto", "book/api", *namespace_pages]
    internals = [f"book/{p}" for p in ["api/internals", *MORE_PAGES["api/internals"]]]
    assert namespace_pages[-len(internals):] == internals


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
        for part in [page, *MORE_PAGES.get(page, [])]:  # a namespace's entries on its page and those continuing it
            pages[namespace].feed((html / "book" / f"{part}.html").read_text(encoding="utf-8"))
    everywhere = set().union(*(page.ids for page in pages.values()))
    for namespace, page in pages.items():
        ids = everywhere if namespace == "pendpaper" else page.ids
        for _, target, _ in api_refs.summary_rows(namespace):
            assert any(href.rsplit("#", 1)[-1] in anchors(target) for href in page.table_links), (namespace, target)
            assert ids & anchors(target), (namespace, target, "has no entry")
    return sizes


BLOCKS = frozenset({"p", "li", "dt", "dd", "td", "th", "h1", "h2", "h3", "h4", "div", "pre", "tr"})
"""The elements that start a block of text on a page (a new line)."""


class Text(HTMLParser):
    """The blocks of text a built page's article shows (paragraphs, list items, signatures, table cells, code
    lines), in order; the page's frame (navigation, scripts) left out."""

    def __init__(self) -> None:
        super().__init__()
        self.blocks: list[str] = [""]
        self._article = 0
        self._skip = 0

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        if tag == "article" or self._article:
            self._article += tag == "article"
        if tag in ("script", "style"):
            self._skip += 1
        if tag in BLOCKS:
            self.blocks.append("")

    def handle_endtag(self, tag: str) -> None:
        self._article -= tag == "article" and self._article > 0
        self._skip -= tag in ("script", "style") and self._skip > 0
        if tag in BLOCKS:
            self.blocks.append("")

    def handle_data(self, data: str) -> None:
        if self._article and not self._skip:
            self.blocks[-1] += data


def phone_lines(html: str) -> int:
    """A built page's height on a phone, in lines of text: each block of its article wrapped at
    :data:`PHONE_CHARACTERS` (a code block line by line)."""
    text = Text()
    text.feed(html)
    lines = 0
    for block in text.blocks:
        for line in block.strip().splitlines() if "\n" in block.strip() else [" ".join(block.split())]:
            lines += -(-len(line.strip()) // PHONE_CHARACTERS) if line.strip() else 0
    return lines


def test_the_height_proxy_counts_wrapped_lines():
    page = "<nav><p>menu</p></nav><article><p>" + "word " * 42 + "</p><pre>a\nb</pre><script>x()</script></article>"
    assert phone_lines(page) == 5 + 2


@pytest.mark.browser  # the built book: the test command's second run, after the notebooks' one execution
def test_built_api_pages(book: Path):
    sizes = check_built(book)
    sources = [ROOT / "book" / "api.md", *sorted((ROOT / "book" / "api").glob("*.md"))]
    assert len(sizes) == len(sources), (sizes, sources)  # a page for each source, no stray one
    assert all(size <= MAX_BYTES for size in sizes.values()), sizes
    lines = {page: phone_lines((book / page).read_text(encoding="utf-8")) for page in sizes}
    long = {page: n for page, n in lines.items() if n > MAX_PHONE_LINES}
    assert not long, f"API pages longer than {MAX_PHONE_LINES} lines on a phone (split them): {long}"
