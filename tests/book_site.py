"""The built book served on localhost and opened in headless Chromium: what the browser tests share.

The book is built once per test run -- by whichever worker needs it first, the others waiting on a lock and
reusing the build (``tmp_path_factory``'s shared folder, the pattern pytest-xdist documents) -- so that the
desktop pages (``test_book_browser.py``) and the phone pages (``test_book_phone.py``) can run on different
workers.
The built book, opened page by page in a real browser, offline.

The book is built strictly (``-W -n --keep-going``: no warnings, no broken references),
with ``make book``'s own command, into ``_build/html``: the book that ships.  It shows
the outputs of this test run's one execution of each notebook (nbval's, which
``fresh_notebooks.py`` checks against the committed notebooks and puts into the
execution cache), not the committed outputs.  The HTML is served on a
localhost port and every page is opened in headless Chromium (Debian's, driven by
Playwright); every request that leaves localhost is blocked and counted.  For each
page: no console errors, no page errors, no blocked, failed or 4xx/5xx requests,
every image loaded, every math element typeset by MathJax without a TeX error.
And the page reads at its width (project issue 14, item 6), on a desktop and on a
390 px phone: the page never scrolls sideways (what cannot wrap -- display math,
wide tables, code cells -- scrolls inside its own box), no text output of a cell is
cut at its right edge, no inline formula is cut off, every image is a link that opens
its own full-resolution file, and captions meet WCAG AA contrast (4.5:1) in the
light and the dark theme.  Screenshots of a few pages go to ``test-artifacts/``.
"""

from __future__ import annotations

import contextlib
import fcntl
import functools
import json
import os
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
from playwright.sync_api import Browser, BrowserContext, Page, Playwright, Route, sync_playwright

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "test-artifacts"
CHROMIUM = "/usr/bin/chromium"
"""Debian's Chromium, the browser a reader runs: the desktop screenshots are taken in it."""
HEADLESS_SHELL = "/usr/bin/chromium-headless-shell"
"""Debian's build of the same Chromium as a headless shell (the engine without the browser's window and services,
what Playwright itself runs headless tests in): every other browser test, at about two thirds of the CPU."""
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
    "book/03-translation-frequencies": "div.math",
    "book/06-1-translating-pivot": "figure",
}
"""The pages the full Chromium opens on a desktop: the landing page, display math, a figure.  (Not the derivation
chapter, whose 186 formulas make it the heaviest page: the page checks open it, in the headless shell.)"""
PHONE_SCREENSHOTS = {  # page -> what to bring into view first, at phone size
    "book/api": "dt.sig",
    "book/continuum": "figure",
    "book/06-1-translating-pivot": "div.cell_output pre",
}
PHONE = {"viewport": {"width": 390, "height": 844}, "device_scale_factor": 3, "is_mobile": True, "has_touch": True}
DESKTOP = {"viewport": {"width": 1280, "height": 900}}
AA_CONTRAST = 4.5  # WCAG 2 level AA, normal text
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


BUILD = ["build", "--all", "-W", "-n", "--keep-going", "."]
"""``make book``'s strict build (Makefile), run by the browser tests at the project root into ``_build/html``."""
EXECUTED = re.compile(r"Executing notebook|Executed notebook in")
FROM_CACHE = re.compile(r"Using cached notebook")


def _build() -> dict[str, object]:
    """Build the book as ``make book`` does, from the execution cache; ``{"ok", "log", "executed", "cached"}``.

    The test run's nbval execution has just put every notebook into that cache (``fresh_notebooks.py``), so the
    build shows this run's outputs and executes nothing (``test_the_book_shows_this_runs_executions`` holds it).
    """
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    done = subprocess.run([str(jupyter_book), *BUILD], capture_output=True, text=True, cwd=ROOT, timeout=1800)
    log = done.stdout + done.stderr
    problems = [line for line in log.splitlines()
                if ("WARNING" in line or "ERROR" in line) and not KERNEL_OVER_TCP.search(line)]
    return {"ok": done.returncode == 0 and not problems,
            "log": "\n".join(problems or log.splitlines()[-40:]),
            "executed": len(EXECUTED.findall(log)), "cached": len(FROM_CACHE.findall(log))}


def build_status(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    """The book, built once per test run (the workers share it: a lock in xdist's shared folder)."""
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base
    with (shared / "book.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes, also if the build raises
        result = shared / "book.json"
        if not result.exists():
            result.write_text(json.dumps(_build()), encoding="utf-8")
    return json.loads(result.read_text(encoding="utf-8"))


@pytest.fixture(scope="session")
def book(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The book, built strictly once per test run from this run's executions; return the HTML folder."""
    status = build_status(tmp_path_factory)
    assert status["ok"], "strict build failed:\n" + status["log"]
    return ROOT / "_build" / "html"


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


@pytest.fixture(scope="session")
def playwright_driver() -> Iterator[Playwright]:
    """Playwright, once per process: the browsers below are launched from it (a process can start only one)."""
    with sync_playwright() as playwright:
        yield playwright


@pytest.fixture(scope="module")
def chromium(playwright_driver: Playwright) -> Iterator[Browser]:
    """Chromium's headless shell (:data:`HEADLESS_SHELL`)."""
    browser = playwright_driver.chromium.launch(executable_path=HEADLESS_SHELL, args=CHROMIUM_ARGS)
    yield browser
    browser.close()


def _context(chromium: Browser, **options: object) -> BrowserContext:
    """A browser context (its HTTP cache shared by the pages) whose pages all start with empty storage."""
    context = chromium.new_context(**options)
    context.set_default_timeout(60_000)
    context.add_init_script("localStorage.clear(); sessionStorage.clear();")  # every visit is a first visit
    return context


@pytest.fixture(scope="module")
def desktop_chromium(playwright_driver: Playwright) -> Iterator[BrowserContext]:
    """The full Chromium (:data:`CHROMIUM`), headless, in a 1280 x 900 window."""
    browser = playwright_driver.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
    context = _context(browser, **DESKTOP)
    yield context
    context.close()
    browser.close()


@pytest.fixture(scope="module")
def browser(chromium: Browser) -> Iterator[BrowserContext]:
    """A desktop browser, 1280 x 900."""
    context = _context(chromium, **DESKTOP)
    yield context
    context.close()


@pytest.fixture(scope="module")
def phone(chromium: Browser) -> Iterator[BrowserContext]:
    """A phone: 390 x 844 CSS pixels at 3 device pixels each, mobile layout, touch."""
    context = _context(chromium, **PHONE)
    yield context
    context.close()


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
    layout: dict = field(default_factory=dict)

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
        out += layout_problems(self.layout)
        return out


def layout_problems(layout: dict) -> list[str]:
    """What LAYOUT_STATE found wrong with the page at its width."""
    out = []
    page = layout.get("page", {})
    if page.get("scrollWidth", 0) > page.get("clientWidth", 0):
        out.append(f"the page scrolls sideways: {page['scrollWidth']} px wide in a {page['clientWidth']} px window,"
                   " because of " + "; ".join(page["wide"]))
    out += [f"text output cut at its right edge: {o}" for o in layout.get("clippedOutputs", [])]
    out += [f"inline formula cut off: {o}" for o in layout.get("cutMath", [])]
    for image in layout.get("images", []):
        if not image["href"]:
            out.append(f"image not inside a link: {image['src']}")
        elif image["problem"]:
            out.append(f"image {image['src']} links to {image['href']}: {image['problem']}")
    out += [f"caption contrast {c['ratio']:.2f} < {AA_CONTRAST} ({c['theme']} theme):"
            f" {c['color']} on {c['background']}, {c['text']!r}"
            for c in layout.get("captions", []) if not c["ratio"] >= AA_CONTRAST]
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

# Every image loaded: the lazy ones (the gallery's thumbnails) are asked for now, wherever they are on the page, and
# an image that has neither loaded nor failed within 30 s counts as not loaded (a bound on a hang, not a timing).
IMAGES_STATE = """async () => {
    const images = [...document.images];
    images.forEach(i => { if (i.loading === "lazy") i.loading = "eager"; });
    const settled = i => new Promise(r => { i.addEventListener("load", r); i.addEventListener("error", r); });
    const bound = new Promise(r => setTimeout(r, 30000));
    await Promise.all(images.map(i => i.complete ? null : Promise.race([settled(i), bound])));
    return images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.currentSrc || i.src);
}"""

# Run after MATH_STATE and IMAGES_STATE (typeset, images loaded).  Returns
#   page: the document's scrollWidth against its clientWidth (and the outermost elements that stick out, to say
#         why), and the layout viewport's width (innerWidth), which a mobile browser widens when it zooms out
#         to fit a too-wide page (the phone test asserts it is the screen's);
#   clippedOutputs: text outputs of cells (div.cell_output pre) wider than their box;
#   cutMath: inline formulas wider than their span.math that the span does not let scroll;
#   images: every image of the article that shows a file (not an animation's data: frames, not the module
#           index's collapse buttons), the link it is in,
#           and whether that link's file is the image's own (with full: fetched, 200, an image, the same bytes
#           as the <img>'s source) and at least as large as it is shown;
#   captions: (with full) the contrast of every piece of caption text (WCAG 2 relative luminance) against the
#             first opaque background behind it, in the light and in the dark theme.
LAYOUT_STATE = r"""async (full) => {
    const doc = document.documentElement;
    const W = doc.clientWidth;
    const text = (e, n) => (e.textContent || "").trim().replace(/\s+/g, " ").slice(0, n);
    const describe = e => [e.tagName.toLowerCase(), ...e.classList].join(".")
        + ` (right edge ${Math.round(e.getBoundingClientRect().right)} px: ${text(e, 60)})`;
    const scrolls = e => ["auto", "scroll"].includes(getComputedStyle(e).overflowX);
    const clips = e => getComputedStyle(e).overflowX !== "visible";
    const wide = [];
    if (doc.scrollWidth > W) {
        const sticking = [...document.body.querySelectorAll("*")].filter(e => {
            if (e.getBoundingClientRect().right <= W + 1) return false;
            if (e.closest(".skip-link, .bd-sidebar-primary, .bd-sidebar-secondary")) return false;  // follow the page
            for (let p = e.parentElement; p && p !== document.body; p = p.parentElement) if (clips(p)) return false;
            return true;
        });
        const set = new Set(sticking);
        wide.push(...sticking.filter(e => !set.has(e.parentElement)).slice(0, 8).map(describe));
    }
    const clippedOutputs = [...document.querySelectorAll("div.cell_output pre")]
        .filter(p => p.scrollWidth > p.clientWidth + 1)
        .map(p => `${p.scrollWidth} px in ${p.clientWidth} px: ${text(p, 60)}`);
    const cutMath = [...document.querySelectorAll("span.math")].filter(s => {
        const c = s.querySelector("mjx-container");
        return c && c.getBoundingClientRect().width > s.getBoundingClientRect().width + 1 && !scrolls(s);
    }).map(s => text(s, 60));

    const bytes = async url => {
        const response = await fetch(url, {signal: AbortSignal.timeout(30000)});
        return {status: response.status, type: response.headers.get("content-type") || "",
                data: new Uint8Array(await response.arrayBuffer())};
    };
    const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
    const files = [...document.querySelectorAll(".bd-article img:not(.toggler)")]  // not the module index's [-]
        .filter(img => img.getAttribute("src") && !img.currentSrc.startsWith("data:"));
    const images = [];
    for (const img of files) {
        const link = img.closest("a[href]");
        const entry = {src: img.getAttribute("src"), href: link ? link.getAttribute("href") : null, problem: null};
        if (!full) {  // what a link and its file are does not depend on the window: the desktop visit checks it
            if (link && img.naturalWidth < img.clientWidth) {
                entry.problem = `file ${img.naturalWidth} px wide, shown ${img.clientWidth} px wide`;
            }
        } else if (link && (img.classList.contains("paper-gallery-thumb")
                            || img.classList.contains("chapter-gallery-thumb"))) {  // a thumbnail: to its figure
            const target = await bytes(link.href);
            const place = img.classList.contains("paper-gallery-thumb") ? /#paper-fig-\d\d$/ : /#[a-z]+-fig-[\w-]+$/;
            if (!place.test(entry.href)) entry.problem = "a gallery thumbnail not linked to its figure";
            else if (target.status !== 200) entry.problem = `HTTP ${target.status}`;
        } else if (link) {
            const [target, source] = [await bytes(link.href), await bytes(img.currentSrc)];
            if (target.status !== 200) entry.problem = `HTTP ${target.status}`;
            else if (!target.type.startsWith("image/")) entry.problem = `not an image (${target.type})`;
            else if (!same(target.data, source.data)) entry.problem = "not the image's own file";
            else if (img.naturalWidth < img.clientWidth) {
                entry.problem = `file ${img.naturalWidth} px wide, shown ${img.clientWidth} px wide`;
            }
        }
        images.push(entry);
    }

    const rgba = text => {
        const m = text.match(/^rgba?\(([^)]+)\)$/);
        if (!m) return null;
        const v = m[1].split(/[\s,\/]+/).filter(Boolean).map(Number);
        return [v[0], v[1], v[2], v.length > 3 ? v[3] : 1];
    };
    const over = (top, bottom) => top.slice(0, 3).map((c, i) => c * top[3] + bottom[i] * (1 - top[3])).concat([1]);
    const luminance = c => {
        const linear = v => v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
        const [r, g, b] = c.slice(0, 3).map(v => linear(v / 255));
        return 0.2126 * r + 0.7152 * g + 0.0722 * b;
    };
    const background = e => {  // the backgrounds behind e, composed down to the first opaque one (white below all)
        const layers = [];
        for (let p = e; p; p = p.parentElement) {
            const c = rgba(getComputedStyle(p).backgroundColor);
            if (c === null) return null;
            if (c[3] > 0) layers.push(c);
            if (c[3] >= 1) break;
        }
        return layers.reverse().reduce((below, c) => over(c, below), [255, 255, 255, 1]);
    };
    const captionTexts = [...document.querySelectorAll("figcaption, caption, div.code-block-caption")]
        .flatMap(c => [c, ...c.querySelectorAll("*")])
        .filter(e => [...e.childNodes].some(n => n.nodeType === Node.TEXT_NODE && n.textContent.trim()));
    const captions = [];
    const theme = doc.dataset.theme;
    for (const mode of full ? ["light", "dark"] : []) {  // colours do not depend on the window
        doc.dataset.theme = mode;
        for (const e of captionTexts) {
            const style = getComputedStyle(e);
            if (style.display === "none") continue;
            const bg = background(e), fg = rgba(style.color);
            const own = [...e.childNodes].filter(n => n.nodeType === Node.TEXT_NODE).map(n => n.textContent);
            const label = own.join("").trim().slice(0, 40);
            if (bg === null || fg === null) {
                captions.push({theme: mode, text: label, color: style.color, background: "unparsed", ratio: NaN});
                continue;
            }
            const [a, b] = [luminance(over(fg, bg)), luminance(bg)];
            captions.push({theme: mode, text: label, color: style.color,
                           background: `rgb(${bg.slice(0, 3).map(Math.round).join(", ")})`,
                           ratio: (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05)});
        }
    }
    doc.dataset.theme = theme;
    return {
        page: {scrollWidth: doc.scrollWidth, clientWidth: W, wide,
               layoutWidth: window.innerWidth},
        clippedOutputs, cutMath, images, captions,
    };
}"""

PROSE_TEXT = """() => {
    const article = document.querySelector("article") || document.body;
    const copy = article.cloneNode(true);
    copy.querySelectorAll("pre, code, mjx-container, script, style, .math").forEach(e => e.remove());
    return copy.innerText;
}"""


@contextlib.contextmanager
def visit(
    browser: BrowserContext, base: str, path: str, lands_on: str | None = None, *, full: bool = True
) -> Iterator[tuple[PageReport, Page]]:
    """Open ``base + path`` in a new page (empty storage: a first visit), check it, yield it.

    ``lands_on``: the page ``path`` redirects to, waited for before the checks.  ``full=False`` leaves out what
    does not depend on the window's size, which the desktop visit of the same page checks: TeX left in the
    prose, the files behind the images' links, the captions' colours.  Console and page errors, failed
    requests, MathJax's typesetting and the layout are checked in every visit.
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
        if full:
            report.untypeset = sorted({m.group(0) for m in UNTYPESET_TEX.finditer(page.evaluate(PROSE_TEXT))})
        report.layout = page.evaluate(LAYOUT_STATE, full)
        yield report, page
    finally:
        page.close()


def screenshot(page: Page, doc: str, targets: dict[str, str | None] = SCREENSHOTS, prefix: str = "") -> None:
    """Save the view of ``doc`` (scrolled to its first ``targets[doc]`` element) to test-artifacts/."""
    ARTIFACTS.mkdir(exist_ok=True)
    target = targets[doc]
    if target and page.locator(target).count():
        page.locator(target).first.scroll_into_view_if_needed()
    page.screenshot(path=str(ARTIFACTS / f"{prefix}{doc.replace('/', '-')}.png"))




def page_problems(phone: BrowserContext, server: str, doc: str) -> list[str]:
    """Open ``doc`` once, on the phone, and return what is wrong with it there and in a desktop window.

    Every check of :func:`visit` runs on the phone (what does not depend on the window once, the layout at the
    phone's width, and the phone does not zoom out to fit the page); then the same page is widened to a
    1280 x 900 window and its layout is checked again (as the theme's CSS lays it out at that width: the page
    is not loaded twice).  Screenshots of :data:`PHONE_SCREENSHOTS` go to test-artifacts/.
    """
    with visit(phone, server, f"{doc}.html") as (report, page):
        if doc in PHONE_SCREENSHOTS:
            screenshot(page, doc, PHONE_SCREENSHOTS, "phone-")
        problems = report.problems()
        layout_width, width = report.layout["page"]["layoutWidth"], PHONE["viewport"]["width"]
        if layout_width != width:  # the page is too wide: the phone zooms out to show all of it
            problems.append(f"laid out {layout_width} px wide on a {width} px screen (zoomed out)")
        page.set_viewport_size(DESKTOP["viewport"])
        page.evaluate(IMAGES_STATE)
        problems += [f"in a desktop window: {p}" for p in layout_problems(page.evaluate(LAYOUT_STATE, False))]
    return problems
