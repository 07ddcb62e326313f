"""The built book on a 390 px phone: every page reads at its width (project issue 14, item 6).

See ``book_site.py`` for what is checked on every page.
"""

from __future__ import annotations

import pytest
from book_site import PAGES, PHONE, PHONE_SCREENSHOTS, checked_page
from playwright.sync_api import BrowserContext

pytestmark = pytest.mark.browser


@pytest.mark.parametrize("doc", PAGES)
def test_page_reads_on_a_phone(phone: BrowserContext, server: str, doc: str) -> None:
    """The same checks on a 390 px phone: above all, the page does not scroll sideways."""
    report = checked_page(phone, server, doc, PHONE_SCREENSHOTS, prefix="phone-")
    problems = report.problems()
    layout_width, width = report.layout["page"]["layoutWidth"], PHONE["viewport"]["width"]
    if layout_width != width:  # the page is too wide: the phone zooms out to show all of it
        problems.append(f"laid out {layout_width} px wide on a {width} px screen (zoomed out)")
    assert not problems, f"{doc} on a phone:\n  " + "\n  ".join(problems)


