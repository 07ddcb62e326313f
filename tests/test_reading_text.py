"""What a reader of the book sees is clean: teaching code only, and no raw MyST markup in the text.

Read from the notebooks' JSON and the MyST pages, without building the book:

* a code cell the book shows (not tagged ``remove-cell`` or ``remove-input``; ``hide-input`` code can be
  expanded, so it counts as shown) holds no test machinery: no nbval marker, no ``glue(...)``, no
  ``prose.check(...)``, no ``assert`` or ``raise AssertionError``, no ``enforce=True`` (the checks raise by
  default), no import of ``pendpaper.prose`` or of the book's ``_lib``.  Those live in cells tagged
  ``remove-cell`` or ``remove-input`` (nbval markers become the ``nbval-check-output`` tag);
* the text the book shows cites no test file (``tests/...``) and tells no review history ("A reviewer ...");
* no text the book renders shows MyST syntax as text: a role, a directive, a target or a glue reference left
  unparsed, in a Markdown cell, a MyST page, or an output the book shows (a stream, ``text/plain``, or a
  ``text/markdown`` output, which myst-nb renders as CommonMark unless the cell asks for MyST with
  ``mystnb: markdown_format: myst``).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from markdown_it import MarkdownIt
from markdown_it.renderer import RendererHTML
from myst_parser.config.main import MdParserConfig
from myst_parser.parsers.mdit import create_md_parser

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))
PAGES = sorted(BOOK.glob("*.md")) + sorted((BOOK / "api").glob("*.md"))
REMOVED = {"remove-cell", "remove-input"}

MACHINERY = {
    "an nbval marker": re.compile(r"^\s*#\s*NBVAL_", re.MULTILINE),
    "glue(...)": re.compile(r"\bglue\w*\("),
    "prose.*(...)": re.compile(r"\bprose\.\w+\("),
    "raise AssertionError": re.compile(r"\braise\s+AssertionError\b"),
    "an assert": re.compile(r"^\s*assert\b", re.MULTILINE),
    "enforce=True": re.compile(r"\benforce\s*=\s*True\b"),
    "an import of the book's _lib": re.compile(r"^\s*(from|import)\s+_lib\b", re.MULTILINE),
    "an import of pendpaper.prose": re.compile(r"^\s*(from\s+pendpaper\._?prose\s+import|from\s+pendpaper\s+import\s+"
                                               r"[^\n]*\bprose\b|import\s+pendpaper\._?prose)", re.MULTILINE),
}

ROLE = re.compile(r"\{[A-Za-z][\w.:+-]*\}`")
"""A role as MyST writes it, ``{ref}`...```: rendered as text only where it was not parsed."""
BACKSTAGE = {
    "a test file": re.compile(r"\btests/[\w/]+\.py\b"),
    "review history": re.compile(r"\b[Aa] reviewer\b"),
}
"""What the reading text must not tell: where the tests live, who asked for a change."""
RAW = {
    "a role": ROLE,
    "a directive": re.compile(r"^\s*(```|:::)\s*\{[A-Za-z][\w.:+-]*\}", re.MULTILINE),
    "a target": re.compile(r"^\s*\([\w.:-]+\)=\s*$", re.MULTILINE),
    "an erratum label": re.compile(r"<erratum-[\w.-]+>"),
}

MYST = create_md_parser(MdParserConfig(enable_extensions={"amsmath", "colon_fence", "dollarmath", "linkify",
                                                          "substitution"}), RendererHTML)
COMMONMARK = MarkdownIt("commonmark")
RICHER = ("text/html", "image/svg+xml", "image/png", "image/jpeg", "text/markdown", "text/latex")
"""myst-nb's HTML render priority above text/plain: an output with one of these is not shown as plain text."""


def cells(path: Path) -> list[dict]:
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def tags(cell: dict) -> set[str]:
    return set(cell.get("metadata", {}).get("tags", []))


def text(value) -> str:
    return "".join(value) if isinstance(value, list) else value


def machinery(source: str) -> list[str]:
    """The kinds of test machinery in a code cell's source."""
    return [what for what, pattern in MACHINERY.items() if pattern.search(source)]


def _tokens(tokens):
    for token in tokens:
        yield token
        yield from _tokens(token.children or [])


def unparsed(markdown: str, parser: MarkdownIt = MYST) -> list[str]:
    """MyST syntax that ``parser`` leaves as text in ``markdown``, as "kind: excerpt" strings.

    Roles are looked for across a text token and the inline code that follows it (``{ref}`` then `` `x` ``);
    directives in fenced code blocks' info strings; targets and erratum labels in text.
    """
    found = []
    tokens = list(_tokens(parser.parse(markdown)))
    for before, here, after in zip([None, *tokens], tokens, [*tokens[1:], None], strict=False):
        if here.type == "code_inline" and before is not None and before.type == "text" and re.search(
                r"\{[A-Za-z][\w.:+-]*\}$", before.content):  # the content of an unparsed role, shown as code
            found += [f"an erratum label: {m.group(0)!r}" for m in RAW["an erratum label"].finditer(here.content)]
        elif here.type == "text":
            shown = here.content + ("`" if after is not None and after.type == "code_inline" else "")
            found += [f"{what}: {m.group(0)!r}" for what, pattern in RAW.items() for m in pattern.finditer(shown)
                      if what != "a directive"]
        elif here.type == "fence" and re.match(r"\{[A-Za-z][\w.:+-]*\}", here.info) and parser is not MYST:
            found.append(f"a directive: {here.info!r}")
    return found


def raw_text(shown: str) -> list[str]:
    """MyST syntax in text the book shows verbatim (a stream, text/plain)."""
    return [f"{what}: {m.group(0)!r}" for what, pattern in RAW.items() for m in pattern.finditer(shown)]


def output_problems(cell: dict) -> list[str]:
    """Raw MyST syntax in the outputs of a code cell whose outputs the book shows."""
    problems = []
    myst = cell.get("metadata", {}).get("mystnb", {}).get("markdown_format") == "myst"
    for output in cell.get("outputs", []):
        if "scrapbook" in output.get("metadata", {}):
            continue  # a glued value: shown where the text refers to it, never here
        if output["output_type"] == "stream":
            problems += raw_text(text(output["text"]))
            continue
        data = output.get("data", {})
        if "text/markdown" in data and "text/html" not in data:
            problems += unparsed(text(data["text/markdown"]), MYST if myst else COMMONMARK)
        elif "text/plain" in data and not any(mime in data for mime in RICHER):
            problems += raw_text(text(data["text/plain"]))
    return problems


def notebook_problems(path: Path) -> list[str]:
    """Every shown cell of the notebook with test machinery or raw MyST syntax, one line each."""
    problems = []
    for number, cell in enumerate(cells(path)):
        where = f"{path.name} cell {number} ({cell.get('id')})"
        if "remove-cell" in tags(cell):
            continue
        if cell["cell_type"] == "markdown":
            problems += [f"{where}: {p}" for p in unparsed(text(cell["source"]))]
            problems += [f"{where}: text shows {what}: {m.group(0)!r}" for what, pattern in BACKSTAGE.items()
                         for m in pattern.finditer(text(cell["source"]))]
        elif cell["cell_type"] == "code":
            if "remove-input" not in tags(cell):
                problems += [f"{where}: shown code holds {what}" for what in machinery(text(cell["source"]))]
            problems += [f"{where}: output shows {p}" for p in output_problems(cell)]
    return problems


def test_there_is_something_to_read():
    assert len(NOTEBOOKS) >= 16 and len(PAGES) >= 4


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_a_notebook_shows_teaching_code_and_clean_text(path):
    problems = notebook_problems(path)
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("path", PAGES, ids=lambda p: p.relative_to(BOOK).as_posix())
def test_a_myst_page_leaves_no_markup_unparsed(path):
    problems = unparsed(path.read_text(encoding="utf-8"))
    assert not problems, f"{path.name}: " + "; ".join(problems)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_the_machinery_is_still_there_out_of_sight(path):
    """The guard and the glue cells stay (the tests need them), tagged remove-cell."""
    code = [c for c in cells(path) if c["cell_type"] == "code"]
    hidden = [text(c["source"]) for c in code if "remove-cell" in tags(c)]
    assert any("prose.check(" in source for source in hidden)
    shown_glue = [c for c in code if "glue(" in text(c["source"]) and "remove-cell" not in tags(c)]
    assert not shown_glue


# The checks themselves, on cells made up to show each problem (guards against a check that passes anything).

def _cell(kind: str, source: str, tag_list=(), outputs=(), metadata=None) -> dict:
    return {"cell_type": kind, "id": "x", "source": source, "outputs": list(outputs),
            "metadata": {"tags": list(tag_list), **(metadata or {})}}


def _problems(tmp_path: Path, *made: dict) -> list[str]:
    path = tmp_path / "made.ipynb"
    path.write_text(json.dumps({"cells": list(made), "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))
    return notebook_problems(path)


@pytest.mark.parametrize("source", [
    "# NBVAL_CHECK_OUTPUT\nprint(1)", 'glue("k", 1.0)', 'prose.check("x.ipynb")', "from pendpaper._prose import glue",
    "from pendpaper import _prose as prose", 'if x:\n    raise AssertionError("no")', "assert x == 1",
    "for x in y:\n    assert x", 'print(pp.published.check(section="6.1", enforce=True))',
    "from _lib.ledger import Ledger"])
@pytest.mark.parametrize("tag_list", [(), ("hide-input",)])
def test_shown_machinery_is_caught(tmp_path, source, tag_list):
    assert _problems(tmp_path, _cell("code", source, tag_list))
    assert not _problems(tmp_path, _cell("code", source, ("remove-cell",)))
    assert not _problems(tmp_path, _cell("code", source, ("remove-input",)))


@pytest.mark.parametrize("source", ["See `tests/test_peers_pydy.py` for the check.",
                                    "A reviewer suggested a log axis."])
def test_backstage_text_is_caught(tmp_path, source):
    assert _problems(tmp_path, _cell("markdown", source))
    assert not _problems(tmp_path, _cell("markdown", source, ("remove-cell",)))


def _markdown_output(body: str) -> dict:
    return {"output_type": "execute_result", "execution_count": 1, "metadata": {},
            "data": {"text/markdown": body, "text/plain": "<IPython.core.display.Markdown object>"}}


ERRATUM = "1. **Sect. 7** ({ref}`the evidence <erratum-claim-x>`, id `claim-x`)"


def test_a_myst_list_rendered_as_commonmark_is_caught(tmp_path):
    """The errata page's scope entries before this test: MyST output without markdown_format: myst."""
    shown = _cell("code", 'entries("scope")', outputs=[_markdown_output(ERRATUM)])
    assert any("a role" in p for p in _problems(tmp_path, shown))
    assert any("an erratum label" in p for p in _problems(tmp_path, shown))
    as_myst = _cell("code", 'entries("scope")', ("remove-input",), [_markdown_output(ERRATUM)],
                    {"mystnb": {"markdown_format": "myst"}})
    assert not _problems(tmp_path, as_myst)


@pytest.mark.parametrize("shown", ["see {ref}`x`", "```{note}\nhi\n```", "(fig-label)=", "<erratum-eq22>",
                                   "{glue:text}`k:.3f`"])
def test_markup_printed_as_text_is_caught(tmp_path, shown):
    stream = {"output_type": "stream", "name": "stdout", "text": shown + "\n"}
    assert _problems(tmp_path, _cell("code", "print(s)", outputs=[stream]))
    assert not _problems(tmp_path, _cell("code", "print(s)", ("remove-cell",), [stream]))


def test_markdown_the_parser_leaves_alone_is_caught(tmp_path):
    assert _problems(tmp_path, _cell("markdown", r"escaped: \{ref\}`x`"))
    assert not _problems(tmp_path, _cell("markdown", "parsed: {ref}`x`, and {glue:text}`k:.3f`\n\n(target)=\n## A"))
