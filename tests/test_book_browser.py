"""The built book: every page clean and offline on a phone and a desktop, the landing page's numbers, the figures'.

See ``book_site.py`` for what is checked on every page.
"""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path
from typing import ClassVar

import pytest
from book_site import PAGES, ROOT, SCREENSHOTS, build_status, page_problems, screenshot, toc_pages, visit
from playwright.sync_api import BrowserContext

from pendpaper.errata._errata import errors

pytestmark = pytest.mark.browser


@pytest.mark.parametrize("doc", PAGES)
def test_page_is_clean_offline_on_a_phone_and_a_desktop(phone: BrowserContext, server: str, doc: str) -> None:
    """Every page, opened once (book_site.page_problems): clean, offline, and reading at both widths."""
    problems = page_problems(phone, server, doc)
    assert not problems, f"{doc}:\n  " + "\n  ".join(problems)


@pytest.mark.xdist_group("desktop")  # on one worker: the full Chromium launched once
@pytest.mark.parametrize("doc", list(SCREENSHOTS))
def test_a_desktop_shows_the_pages_of_the_screenshots(desktop_chromium: BrowserContext, server: str, doc: str) -> None:
    """The full browser (Chromium, not its headless shell; no touch, one device pixel a CSS pixel) on the pages of
    test-artifacts/'s shots."""
    with visit(desktop_chromium, server, f"{doc}.html", full=False) as (report, page):
        screenshot(page, doc)
    assert not report.problems(), f"{doc}:\n  " + "\n  ".join(report.problems())


def test_the_book_shows_this_runs_executions(book: Path, tmp_path_factory: pytest.TempPathFactory) -> None:
    """The build executed nothing: every notebook came from the cache, holding this run's one execution of it."""
    import nbformat
    from fresh_notebooks import CACHE, FRESH
    from jupyter_cache import get_cache

    status = build_status(tmp_path_factory)
    notebooks = sorted((ROOT / "book").glob("*.ipynb"))
    rerun = "run the whole test command (`make test`): its first pytest run executes each notebook and caches it"
    assert status["executed"] == 0, f"the book build executed {status['executed']} notebook(s): {rerun}"
    assert status["cached"] == len(notebooks), rerun
    cache = get_cache(str(CACHE))
    for path in notebooks:
        assert (FRESH / path.name).is_file(), f"{path.name} was not executed whole in this run: {rerun}"
        fresh = nbformat.read(FRESH / path.name, as_version=4)
        record = cache.match_cache_notebook(nbformat.read(path, as_version=4))
        cached = cache.get_cache_bundle(record.pk).nb
        outputs = [[c.outputs for c in nb.cells if c.cell_type == "code"] for nb in (cached, fresh)]
        assert outputs[0] == outputs[1], path.name  # the cache keeps the code cells


def test_every_built_page_is_tested(book: Path) -> None:
    pages = [p.relative_to(book) for p in book.rglob("*.html")]
    built = {p.with_suffix("").as_posix() for p in pages if p.parts[0] not in ("_static", "_sources")}
    built -= {"index"}  # the redirect to book/index, tested below
    assert built == set(PAGES)


def test_root_redirects_to_landing_page(browser: BrowserContext, server: str) -> None:
    with visit(browser, server, "index.html", lands_on="book/index.html") as (report, _page):
        pass
    assert not report.problems(), "\n".join(report.problems())


def test_landing_page_shows_the_numbers_of_this_build(browser: BrowserContext, server: str) -> None:
    """The glued counts are those the package computes now, and eq. (41) carries the paper's number."""
    from pendpaper import figures, published

    results = published.reproduce()
    reproduced = sum(r.status == "reproduced" for r in results)
    with visit(browser, server, "book/index.html") as (_report, page):
        text = " ".join(page.inner_text("article").split())
        eqno = page.inner_text("#equation-index-eq-41 .eqno").strip()
        eqref = page.inner_text('a.reference.internal[href="#equation-index-eq-41"]').strip()
    stale = "book/index.ipynb's stored outputs are stale: re-execute it (make notebooks NOTEBOOKS=book/index.ipynb)"
    assert f"Of the {len(results)} numbers the paper prints, the model reproduces {reproduced};" in text, stale
    assert f"{len(results) - reproduced} are discrepancies" in text, stale
    assert f"All {len(figures.FIGURES)} of the paper" in text, stale
    assert f"The book lists {len(errors())} errata" in text, stale
    assert eqno.startswith("(41)") and eqref == "(41)"


def test_paper_figures_keep_the_paper_numbers(book: Path) -> None:
    """Every regenerated paper figure ``paper-fig-NN`` is captioned "Fig. NN"."""
    figure = re.compile(
        r'<figure[^>]*id="paper-fig-(\d+)"(?:(?!</figure>).)*?<span class="caption-number">Fig\. (\S+?) </span>', re.S
    )
    pairs = [m.groups() for page in book.rglob("*.html") for m in figure.finditer(page.read_text(encoding="utf-8"))]
    assert pairs and all(int(label) == int(number) for label, number in pairs), pairs


def test_notebooks_are_downloadable(book: Path) -> None:
    """Each notebook page links its .ipynb (the download button), and the file is a notebook."""
    notebooks = [doc for doc in toc_pages() if (ROOT / f"{doc}.ipynb").exists()]
    assert notebooks
    for doc in notebooks:
        html = (book / f"{doc}.html").read_text(encoding="utf-8")
        assert f'href="../_sources/{doc}.ipynb"' in html, doc
        notebook = json.loads((book / "_sources" / f"{doc}.ipynb").read_text(encoding="utf-8"))
        assert notebook["nbformat"] == 4, doc


class _ShownText(HTMLParser):
    """The text of a built page a reader sees as prose: without code, scripts, styles and math (MathJax source)."""

    SKIP: ClassVar[frozenset[str]] = frozenset({"pre", "code", "script", "style", "kbd", "samp"})
    VOID: ClassVar[frozenset[str]] = frozenset({"area", "base", "br", "col", "embed", "hr", "img", "input", "link",
                                                "meta", "source", "track", "wbr"})

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[bool] = []
        self.parts: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag in self.VOID:
            return
        classes = (dict(attrs).get("class") or "").split()
        self.stack.append(tag in self.SKIP or "math" in classes or (bool(self.stack) and self.stack[-1]))

    def handle_endtag(self, tag):
        if tag not in self.VOID and self.stack:
            self.stack.pop()

    def handle_data(self, data):
        if not (self.stack and self.stack[-1]):
            self.parts.append(data)


RAW_MARKUP = re.compile(r"\{(?:ref|doc|numref|eq|glue(?::\w+)?|cite(?::\w+)?|func|mod|class|meth|attr|obj|data|math"
                        r"|term|download|any)\}|<erratum-[\w.-]+>|```\{|^\s*\([\w.:-]+\)=\s*$", re.MULTILINE)
"""MyST syntax that rendered as text: a role's name, an erratum label, a directive fence, a target."""


@pytest.mark.parametrize("doc", PAGES)
def test_page_text_shows_no_raw_markup(book: Path, doc: str) -> None:
    """No role, directive, target or glue reference left unrendered in the prose of any built page."""
    parser = _ShownText()
    parser.feed((book / f"{doc}.html").read_text(encoding="utf-8"))
    found = sorted({m.group(0) for m in RAW_MARKUP.finditer("".join(parser.parts))})
    assert not found, f"{doc}: raw MyST markup in the text: {found}"
