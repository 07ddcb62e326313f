"""The built book's buttons, clicked as a reader clicks them, on a page of every kind (project issue 20, item 1).

On a 1366 x 900 desktop and a 390 x 844 phone, every visible button of the article header (and the search field
of the primary sidebar) is clicked, and what it should do is checked in the page:

* the menu (☰, ``.primary-toggle``): on the phone it opens the site navigation as a drawer (the theme's
  ``<dialog>``), on the screen, of non-zero size, its links visible; a tap beside it closes it.  On the desktop
  it collapses the primary sidebar and a second click brings it back;
* the page contents (``.secondary-toggle``, shown where the contents are not beside the text): the same drawer
  test for the in-page table of contents;
* the download menu opens its list; the full-screen button enters and leaves full screen; the colour-mode
  button changes the mode; the search button opens the search box, the cursor in it (Escape closes it).

A visible header button that is none of these fails the test, so a new one is not left unclicked.  These
buttons did nothing when a hidden second set, drawn by pydata-sphinx-theme's navbar, took the handlers
(``book/_ext/navigation.py``).  The screenshot of each chapter's open menu on the phone goes to test-artifacts/.

The header is the theme's, the same on every page of a kind, so one page of each kind is clicked through
(:data:`KINDS`): a notebook chapter, the landing notebook, a Markdown chapter with sections, the gallery, the longest
API page, the How-do-I page, a generated index (the module index has the same header) and the search page.
Every page is opened on both sizes by the page checks (``book_site.page_problems``).
"""

from __future__ import annotations

from collections.abc import Iterator
from urllib.parse import urlsplit

import pytest
from book_site import ARTIFACTS, PAGES, PHONE
from playwright.sync_api import Browser, BrowserContext, Page
from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

pytestmark = pytest.mark.browser

DESKTOP = {"viewport": {"width": 1366, "height": 900}}
SIZES = {"desktop": DESKTOP, "phone": PHONE}
MENU_SCREENSHOT = "book/06-1-translating-pivot"

BUTTONS = """() => {
    const visible = e => {
        const r = e.getBoundingClientRect(), s = getComputedStyle(e);
        return r.width > 0 && r.height > 0 && s.visibility !== "hidden" && s.display !== "none"
            && r.right > 0 && r.left < innerWidth && r.bottom > 0 && r.top < innerHeight;
    };
    const kinds = [["primary", ".primary-toggle"], ["secondary", ".secondary-toggle"],
                   ["download", ".dropdown-download-buttons .dropdown-toggle"],
                   ["fullscreen", ".btn-fullscreen-button"], ["mode", ".theme-switch-button"],
                   ["search", ".search-button__button"]];
    const buttons = [...document.querySelectorAll(".bd-header-article button, .bd-sidebar-primary button")];
    return buttons.filter(visible).map((b, i) => {
        b.dataset.navigationTest = String(i);
        const kind = kinds.find(([, selector]) => b.matches(selector));
        return {index: i, kind: kind ? kind[0] : null, html: b.outerHTML.slice(0, 160)};
    });
}"""

# The state of a drawer ("primary" or "secondary"): its dialog open or not, and the box in which its content is
# shown (the dialog when open, else the sidebar), with how many of its links are visible and on the screen.
DRAWER = """which => {
    const sidebar = document.getElementById(`pst-${which}-sidebar`);
    const dialog = document.getElementById(`pst-${which}-sidebar-modal`);
    const shown = dialog && dialog.open ? dialog : sidebar;
    const r = shown.getBoundingClientRect(), s = getComputedStyle(shown);
    const onScreen = e => {
        const b = e.getBoundingClientRect(), st = getComputedStyle(e);
        return b.width > 0 && b.height > 0 && st.visibility !== "hidden" && b.left >= -1 && b.right <= innerWidth + 1
            && b.top < innerHeight && b.bottom > 0;
    };
    return {open: Boolean(dialog && dialog.open), hidden: sidebar.classList.contains("pst-sidebar-hidden"),
            box: {left: r.left, right: r.right, top: r.top, width: r.width, height: r.height},
            visible: s.visibility !== "hidden" && s.display !== "none" && r.width > 0 && r.height > 0
                && r.left >= -1 && r.right <= innerWidth + 1,
            links: [...shown.querySelectorAll("a[href]")].filter(onScreen).length,
            width: innerWidth, height: innerHeight};
}"""


@pytest.fixture(scope="module")
def sized(chromium: Browser) -> Iterator[dict[str, BrowserContext]]:
    contexts = {name: chromium.new_context(**options) for name, options in SIZES.items()}
    for context in contexts.values():
        context.set_default_timeout(60_000)
        context.add_init_script("localStorage.clear(); sessionStorage.clear();")  # every visit a first visit
    yield contexts
    for context in contexts.values():
        context.close()


def _open(context: BrowserContext, url: str, errors: list[str]) -> Page:
    page = context.new_page()
    host = urlsplit(url).netloc
    page.route("**/*", lambda route: route.continue_() if urlsplit(route.request.url).netloc == host
               else route.abort())
    page.on("pageerror", lambda error: errors.append(f"page error: {error}"))
    page.on("console", lambda m: errors.append(f"console error: {m.text}") if m.type == "error" else None)
    page.goto(url, wait_until="load", timeout=60_000)
    return page


def _drawer_opened(page: Page, which: str, size: str) -> list[str]:
    """What is wrong with the drawer ``which`` just opened on the phone.

    The drawer slides in; on a long page, under load, that takes a while: its state is awaited (up to a bound that
    only stops a hang), not read at a fixed time.
    """
    _until(page, f"which => ({DRAWER})(which).links > 0", which)
    state = page.evaluate(DRAWER, which)
    problems = []
    if not state["open"]:
        problems.append(f"the {which} drawer did not open: {state}")
    elif not state["visible"] or state["box"]["width"] < 0.5 * state["width"] * (size == "phone"):
        problems.append(f"the {which} drawer is open but not on the screen: {state['box']}")
    elif state["links"] == 0:
        problems.append(f"the {which} drawer shows no link on the screen")
    return problems


def _click(page: Page, index: int) -> None:
    page.locator(f'[data-navigation-test="{index}"]').click()


def _until(page: Page, condition: str, arg: object = None) -> None:
    """Wait until the JavaScript predicate ``condition`` holds (the theme's transitions take a while under load).

    The bound only stops a hang: when it passes, the caller reads the state it has and reports what is wrong.
    """
    try:
        page.wait_for_function(condition, arg=arg, timeout=30_000)
    except PlaywrightTimeoutError:
        pass


def _check_button(page: Page, kind: str, index: int, size: str) -> list[str]:
    """Click one visible button of ``kind`` and return what did not happen."""
    problems: list[str] = []
    if kind == "secondary" or (kind == "primary" and size == "phone"):
        _click(page, index)
        problems += _drawer_opened(page, kind, size)
        state = page.evaluate(DRAWER, kind)
        if state["open"]:  # tap the backdrop, on the side away from the drawer
            x = state["width"] - 8 if kind == "primary" else 8
            page.mouse.click(x, state["height"] // 2)
            _until(page, f"which => !({DRAWER})(which).open", kind)
            if page.evaluate(DRAWER, kind)["open"]:
                problems.append(f"the {kind} drawer did not close when the page beside it was tapped")
    elif kind == "primary":  # desktop: collapse the sidebar, then bring it back
        before = page.evaluate(DRAWER, "primary")
        if not (before["visible"] and before["links"]):
            problems.append(f"the primary sidebar is not shown before the click: {before}")
        _click(page, index)
        _until(page, f"() => {{ const s = ({DRAWER})('primary'); return s.hidden && !s.visible; }}")
        after = page.evaluate(DRAWER, "primary")
        if after["open"] or not after["hidden"] or after["visible"]:
            problems.append(f"the menu button did not collapse the primary sidebar: {after}")
        _click(page, index)
        _until(page, f"() => {{ const s = ({DRAWER})('primary'); return !s.hidden && s.visible && s.links > 0; }}")
        again = page.evaluate(DRAWER, "primary")
        if again["hidden"] or not again["visible"] or not again["links"]:
            problems.append(f"a second click did not bring the primary sidebar back: {again}")
    elif kind == "download":
        _click(page, index)
        _until(page, "() => Boolean(document.querySelector('.dropdown-download-buttons .dropdown-menu.show'))")
        if not page.locator(".dropdown-download-buttons .dropdown-menu.show").is_visible():
            problems.append("the download button did not open its menu")
        page.keyboard.press("Escape")
    elif kind == "fullscreen":
        _click(page, index)
        _until(page, "() => Boolean(document.fullscreenElement)")
        if not page.evaluate("() => Boolean(document.fullscreenElement)"):
            problems.append("the full-screen button did not enter full screen")
        _click(page, index)
        _until(page, "() => !document.fullscreenElement")
        if page.evaluate("() => Boolean(document.fullscreenElement)"):
            problems.append("a second click on the full-screen button did not leave full screen")
    elif kind == "mode":
        before = page.evaluate("() => document.documentElement.dataset.mode")
        _click(page, index)
        _until(page, "before => document.documentElement.dataset.mode !== before", before)
        if page.evaluate("() => document.documentElement.dataset.mode") == before:
            problems.append(f"the colour-mode button left the mode at {before!r}")
    elif kind == "search":
        _click(page, index)
        # the search box pops up, the cursor in it; on the search page the cursor goes to the page's own box
        _until(page, "() => document.activeElement && document.activeElement.matches('input[name=q]')")
        focused = page.locator("input[name=q]:focus")
        if not (focused.count() == 1 and focused.is_visible()):
            problems.append("the search button did not open a search box with the cursor in it")
        page.keyboard.press("Escape")
        _until(page, "() => !document.querySelector('#pst-search-dialog[open]')")
        if page.locator("#pst-search-dialog[open]").count():
            problems.append("Escape did not close the search box")
    return problems


KINDS = ["book/index", "book/06-1-translating-pivot", "book/06-results", "book/gallery", "book/api/figures",
         "book/howto", "genindex", "search"]
"""One page of each kind (see the module's docstring)."""


def test_the_pages_clicked_through_are_pages_of_the_book():
    assert set(KINDS) <= set(PAGES)


@pytest.mark.parametrize("size", list(SIZES))
@pytest.mark.parametrize("doc", KINDS)
def test_every_visible_toggle_opens_what_it_should(sized: dict[str, BrowserContext], server: str, doc: str,
                                                    size: str) -> None:
    errors: list[str] = []
    problems: list[str] = []
    page = _open(sized[size], f"{server}{doc}.html", errors)
    try:
        buttons = page.evaluate(BUTTONS)
        kinds = [b["kind"] for b in buttons]
        problems += [f"a visible header button that no test clicks: {b['html']}" for b in buttons if not b["kind"]]
        expected = {"primary"} | ({"secondary"} if size == "phone" and page.locator("#pst-page-toc-nav").count()
                                  else set())
        problems += [f"no visible {kind} button" for kind in sorted(expected - set(kinds))]
        for button in buttons:
            if button["kind"]:
                problems += _check_button(page, button["kind"], button["index"], size)
        if size == "phone" and doc == MENU_SCREENSHOT:
            primary = next(b for b in buttons if b["kind"] == "primary")
            _click(page, primary["index"])
            _until(page, f"() => ({DRAWER})('primary').links > 0")
            ARTIFACTS.mkdir(exist_ok=True)
            page.screenshot(path=str(ARTIFACTS / f"phone-menu-{doc.replace('/', '-')}.png"))
    finally:
        page.close()
    problems += errors
    assert not problems, f"{doc} ({size}):\n  " + "\n  ".join(problems)
