"""Sphinx extension: a number glued into the prose in e-notation reads as a number, ``1.3 × 10⁻⁵``.

A ``{glue:text}`key:.1e``` role pastes Python's ``format(value, ".1e")``, ``1.3e-05``: code, not prose.  After the
roles have run (``doctree-read``), every pasted text (myst-nb's ``inline`` nodes of class ``pasted-text``) that is
one number in e-notation is rewritten by the book's number format (``book/_lib/numbers.py``), with the digits the
role asked for.  Nothing else changes: the glued record, its guard and its format spec stay as they are.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # book/, whose _lib the notebooks import too

from _lib.numbers import scientific

E_NOTATION = re.compile(r"[+-]?\d(?:\.(\d+))?e[+-]\d+")


def as_prose(text: str) -> str | None:
    """``"1.3e-05"`` -> ``"1.3 × 10⁻⁵"``; None for anything that is not one number in e-notation."""
    match = E_NOTATION.fullmatch(text.strip())
    if match is None or float(text) == 0:
        return None
    return scientific(float(text), len(match.group(1) or ""))


def rewrite(app: Sphinx, doctree: nodes.document) -> None:
    for node in doctree.findall(nodes.inline):
        if "pasted-text" in node["classes"] and (prose := as_prose(node.astext())) is not None:
            node.children = [nodes.Text(prose)]


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("doctree-read", rewrite)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
