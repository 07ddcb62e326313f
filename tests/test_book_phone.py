"""The built book on a 390 px phone: a tap on a figure opens it to zoom (project issue 20, item 4).

Every page is checked at the phone's width by ``test_book_browser.py`` (``book_site.page_problems``).
"""

from __future__ import annotations

import pytest
from book_site import visit
from playwright.sync_api import BrowserContext

pytestmark = pytest.mark.browser


ZOOM_PAGE = "book/06-1-translating-pivot.html"  # the chapter with the most figures


def test_a_tap_on_a_figure_opens_the_zoomable_view(phone: BrowserContext, server: str) -> None:
    """Tap a figure: the full-resolution image opens over the page at least 2x as large (book/_static/zoom.js);
    pinch zooms further; Esc closes."""
    with visit(phone, server, ZOOM_PAGE) as (report, page):
        link = page.locator("figure a.image-reference").first
        link.scroll_into_view_if_needed()
        href = link.get_attribute("href")
        alt = link.locator("img").get_attribute("alt")
        assert alt and "/" not in alt.replace("rad/s", "").replace("m/rad", ""), f"the figure's alt is {alt!r}"
        link.locator("img").tap()
        view = page.locator(".pp-zoom img")
        view.wait_for(state="visible")
        assert page.url.endswith(ZOOM_PAGE), "the tap navigated away instead of opening the view"
        assert view.get_attribute("src") == link.evaluate("a => a.href") and href
        assert view.get_attribute("alt") == alt
        in_page = link.locator("img").bounding_box()["width"]
        page.wait_for_function("() => { const i = document.querySelector('.pp-zoom img');"
                               " return i.complete && getComputedStyle(i).transform !== 'none'; }")
        opened = view.bounding_box()["width"] / in_page
        assert round(opened, 3) >= 2, f"the view opened the figure {opened:.2f}x as wide as in the page"
        before = view.evaluate("i => new DOMMatrix(getComputedStyle(i).transform).a")
        cdp = phone.new_cdp_session(page)  # a two-finger pinch, spreading from 30 to 190 px

        def touch(kind: str, points: list[tuple[float, float]]) -> None:
            cdp.send("Input.dispatchTouchEvent",
                     {"type": kind, "touchPoints": [{"x": x, "y": y, "id": i} for i, (x, y) in enumerate(points)]})

        touch("touchStart", [(180, 420), (210, 420)])
        for d in range(40, 200, 10):
            touch("touchMove", [(195 - d / 2, 420), (195 + d / 2, 420)])
        touch("touchEnd", [])
        scale = view.evaluate("i => new DOMMatrix(getComputedStyle(i).transform).a")
        assert scale >= min(8, 2 * before), f"the pinch zoomed the figure from {before}x to {scale}x"
        page.keyboard.press("Escape")
        page.locator(".pp-zoom").wait_for(state="detached")
        assert not report.page_errors, report.page_errors
