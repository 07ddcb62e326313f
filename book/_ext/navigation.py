"""Sphinx extension: the menu (☰) and the page-contents buttons open what they should (project issue 20, item 1).

sphinx-book-theme 1.3.0 draws its own sidebar buttons in the article header and turns off
pydata-sphinx-theme's top navbar, by leaving every ``navbar_*`` option empty in its ``theme.conf``.
pydata-sphinx-theme 0.17.1 (``update_config``, at ``builder-inited``) puts ``navbar_persistent =
["search-button-field"]`` into the theme options whenever the project has not set that option itself, and the
theme options take precedence over ``theme.conf``: the navbar is drawn again, hidden by the book theme's CSS, with
a second pair of ``.primary-toggle`` / ``.secondary-toggle`` buttons ahead of the visible ones.  Both themes'
scripts bind their click handlers with ``document.querySelector``, i.e. to the first, hidden, button, so the
visible ones do nothing (upstream: pydata-sphinx-theme#2451, sphinx-book-theme#988).

The fix the upstream reports and their users chose is to set ``navbar_persistent`` explicitly: empty, it leaves
no navbar, so the only sidebar buttons are the book theme's own, and the themes' handlers bind to them (on a
phone the buttons open the drawers, pydata-sphinx-theme's ``<dialog>`` elements; on a wide screen the menu button
collapses the primary sidebar, sphinx-book-theme's ``pst-sidebar-hidden``).  Search stays in the primary
sidebar (the book theme's ``search-button-field``) and in the article header.  A project that sets the option
itself keeps its value.  ``tests/test_book_navigation.py`` clicks every visible toggle of every page.
"""

from __future__ import annotations

from typing import Any

from sphinx.application import Sphinx
from sphinx.config import Config


def leave_out_the_navbar(app: Sphinx, config: Config) -> None:
    """Set ``navbar_persistent`` to ``[]`` unless the project set it (see the module docstring)."""
    options = dict(config.html_theme_options or {})
    options.setdefault("navbar_persistent", [])
    config.html_theme_options = options


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("config-inited", leave_out_the_navbar)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
