"""The built book, opened page by page in a real browser, offline.

The book is built strictly (``-W -n --keep-going``: no warnings, no broken references)
into a temporary directory from the notebooks' committed outputs -- execution is
switched off here because nbval re-executes every notebook in the same test run, and
``make book`` executes them for the user-facing build.  The HTML is served on a
localhost port and every page is opened in headless Chromium (Debian's, driven by
Playwright); every request that leaves localhost is blocked and counted.  For each
page: no console errors, no page errors, no blocked, failed or 4xx/5xx requests,
every image loaded, every math element typeset by MathJax without a TeX error.
Screenshots of a few pages go to ``test-artifacts/``.
"""

from __future__ import annotations

import contextlib
import functools
import json
import re
import subprocess
import sys
import threading
from collections.abc import Iterator
from dataclasses import dataclass, field
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import yaml
from playwright.sync_api import BrowserContext, Page, Route, sync_playwright

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "test-artifacts"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]
SCREENSHOTS = {  # page -> what to bring into view first
    "book/index": None,
    "book/02-translation-dynamics": "div.math",
    "book/06-1-translating-pivot": "figure",
}
GENERATED_PAGES = ["genindex", "search", "py-modindex"]
# The performance chapter runs at build time (its timings are the build's own), in a kernel that myst-nb starts
# over TCP on localhost; ipykernel says so on its stderr.  That is the kernel's notice, not a problem of the book.
KERNEL_OVER_TCP = re.compile(r"^\[IPKernelApp\] WARNING \| Kernel is running over TCP without encryption\.")
UNTYPESET_TEX = re.compile(r"\\(frac|begin|omega|theta|ddot|dot|sqrt|mathbf)\b|\$\$")


def toc_pages() -> list[str]:
    """Every document of ``_toc.yml`` (root first), as ``book/name``."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))

    def walk(entries: list[dict]) -> Iterator[str]:
        for entry in entries:
            if "file" in entry:
                yield entry["file"]
            for key in ("parts", "chapters", "sections"):
                yield from walk(entry.get(key, []))

    return [toc["root"], *walk(toc.get("parts", []) + toc.get("chapters", []))]


PAGES = toc_pages() + GENERATED_PAGES


@pytest.fixture(scope="module")
def book(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Build the book strictly, without executing notebooks; return the HTML folder."""
    out = tmp_path_factory.mktemp("book")
    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    config["execute"]["execute_notebooks"] = "off"
    local = config["sphinx"].get("local_extensions", {})
    config["sphinx"]["local_extensions"] = {name: str(ROOT / path) for name, path in local.items()}
    (out / "_config.yml").write_text(yaml.safe_dump(config, sort_keys=False, allow_unicode=True), encoding="utf-8")
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    command = [str(jupyter_book), "build", "--all", "-W", "-n", "--keep-going",
               "--path-output", str(out), "--config", str(out / "_config.yml"), str(ROOT)]
    done = subprocess.run(command, capture_output=True, text=True, cwd=ROOT, timeout=600)
    log = done.stdout + done.stderr
    problems = [line for line in log.splitlines()
                if ("WARNING" in line or "ERROR" in line) and not KERNEL_OVER_TCP.search(line)]
    shown = problems or log.splitlines()[-40:]
    assert done.returncode == 0 and not problems, "strict build failed:\n" + "\n".join(shown)
    return out / "_build" / "html"


class _QuietHandler(SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:
        pass


@pytest.fixture(scope="module")
def server(book: Path) -> Iterator[str]:
    """Serve the built book on a free localhost port; yield its base URL."""
    httpd = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_QuietHandler, directory=str(book)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def browser() -> Iterator[BrowserContext]:
    """One browser context (its HTTP cache shared by the pages) whose pages all start with empty storage."""
    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        context = chromium.new_context(viewport={"width": 1280, "height": 900})
        context.add_init_script("localStorage.clear(); sessionStorage.clear();")  # every visit is a first visit
        yield context
        context.close()
        chromium.close()


@dataclass
class PageReport:
    """What one page did in the browser."""

    console_errors: list[str] = field(default_factory=list)
    page_errors: list[str] = field(default_factory=list)
    blocked: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)
    math: dict = field(default_factory=dict)
    broken_images: list[str] = field(default_factory=list)
    untypeset: list[str] = field(default_factory=list)

    def problems(self) -> list[str]:
        out = [f"console error: {m}" for m in self.console_errors]
        out += [f"page error: {m}" for m in self.page_errors]
        out += [f"blocked external request: {u}" for u in self.blocked]
        out += [f"failed request: {u}" for u in self.failed]
        out += [f"image not loaded: {u}" for u in self.broken_images]
        out += [f"TeX left untypeset: {t!r}" for t in self.untypeset]
        m = self.math
        if m.get("elements", 0) != m.get("typeset", 0):
            out.append(f"math: {m['typeset']} of {m['elements']} math elements typeset by MathJax")
        out += [f"TeX error: {e}" for e in m.get("errors", [])]
        return out


MATH_STATE = """async () => {
    const errors = [];
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
        await MathJax.startup.promise;
        for (const item of MathJax.startup.document.math) {
            const error = item.typesetRoot && item.typesetRoot.querySelector("mjx-merror");
            if (error) { errors.push(`${error.getAttribute("data-mjx-error")} in ${item.math.trim().slice(0, 160)}`); }
        }
    }
    const math = [...document.querySelectorAll("div.math, span.math")];
    return {
        elements: math.length,
        typeset: math.filter(e => e.querySelector("mjx-container")).length,
        errors: errors,
    };
}"""

IMAGES_STATE = """async () => {
    const images = [...document.images];
    await Promise.all(images.map(i => i.complete ? null : new Promise(r => { i.onload = i.onerror = r; })));
    return images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.currentSrc || i.src);
}"""

PROSE_TEXT = """() => {
    const article = document.querySelector("article") || document.body;
    const copy = article.cloneNode(true);
    copy.querySelectorAll("pre, code, mjx-container, script, style, .math").forEach(e => e.remove());
    return copy.innerText;
}"""


@contextlib.contextmanager
def visit(
    browser: BrowserContext, base: str, path: str, lands_on: str | None = None
) -> Iterator[tuple[PageReport, Page]]:
    """Open ``base + path`` in a new page (empty storage: a first visit), check it, yield it.

    ``lands_on``: the page ``path`` redirects to, waited for before the checks.
    """
    host = urlsplit(base).netloc
    report = PageReport()
    page = browser.new_page()

    def route(request_route: Route) -> None:
        url = request_route.request.url
        if urlsplit(url).netloc == host:
            request_route.continue_()
        else:
            report.blocked.append(url)
            request_route.abort()

    page.route("**/*", route)
    page.on("console", lambda message: report.console_errors.append(message.text) if message.type == "error" else None)
    page.on("pageerror", lambda error: report.page_errors.append(str(error)))
    page.on("requestfailed", lambda r: None if r.url in report.blocked else report.failed.append(r.url))
    page.on("response", lambda r: report.failed.append(f"{r.status} {r.url}") if r.status >= 400 else None)
    try:
        page.goto(base + path, wait_until="load", timeout=60_000)
        if lands_on is not None:
            page.wait_for_url(base + lands_on, wait_until="load", timeout=30_000)
        report.math = page.evaluate(MATH_STATE)
        report.broken_images = page.evaluate(IMAGES_STATE)
        report.untypeset = sorted({m.group(0) for m in UNTYPESET_TEX.finditer(page.evaluate(PROSE_TEXT))})
        yield report, page
    finally:
        page.close()


def screenshot(page: Page, doc: str) -> None:
    """Save the view of ``doc`` (scrolled to its first SCREENSHOTS element) to test-artifacts/."""
    ARTIFACTS.mkdir(exist_ok=True)
    target = SCREENSHOTS[doc]
    if target and page.locator(target).count():
        page.locator(target).first.scroll_into_view_if_needed()
    page.screenshot(path=str(ARTIFACTS / f"{doc.replace('/', '-')}.png"))


@pytest.mark.parametrize("doc", PAGES)
def test_page_is_clean_offline(browser: BrowserContext, server: str, doc: str) -> None:
    with visit(browser, server, f"{doc}.html") as (report, page):
        if doc in SCREENSHOTS:
            screenshot(page, doc)
    assert not report.problems(), f"{doc}:\n  " + "\n  ".join(report.problems())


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
    from pendpaper import errata, figures, published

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
    assert f"The book lists {len(errata.errors())} errata" in text, stale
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
