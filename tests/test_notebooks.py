"""The committed notebooks: canonical (byte-stable re-execution), and every number their prose shows guarded.

nbval re-executes every notebook and compares the cells marked ``# NBVAL_CHECK_OUTPUT``.  These tests check,
without executing anything, that what nbval compares covers the prose: each notebook ends with the guard cell
(``pendpaper._prose.check``), whose stored lines name every ``{glue:text}`` and ``{glue:md}`` use of the page at
the page's format, and agree with the glued values stored for the book build.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest
from canonical import WALL_CLOCK, canonical

from pendpaper._prose import CONTINUATION, Use, page_uses, shown

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
GUARD = re.compile(r'^prose\.check\("([^"]+)"\)\s*$', re.MULTILINE)
MACHINE = re.compile(r"(machine-dependent, checked|a timing, make book checks it) in \[[^\]]+\]")


def cells(path: Path) -> list[dict]:
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def source(cell: dict) -> str:
    return "".join(cell["source"])


def markdown_uses(path: Path) -> list[Use]:
    return page_uses("\n".join(source(c) for c in cells(path) if c["cell_type"] == "markdown"))


def stored_glue(path: Path) -> dict[str, object]:
    """The glued values stored in the notebook (what a build from the committed outputs shows)."""
    out = {}
    for cell in cells(path):
        for output in cell.get("outputs", []):
            name = output.get("metadata", {}).get("scrapbook", {}).get("name")
            if name is not None:
                data = {mime.removeprefix("application/papermill.record/"): v for mime, v in output["data"].items()}
                out[name] = data.get("text/markdown") or data["text/plain"]
    return out


def guard_lines(path: Path) -> dict[str, str]:
    last = [c for c in cells(path) if c["cell_type"] == "code"][-1]
    text = "".join("".join(o.get("text", "")) for o in last["outputs"] if o["output_type"] == "stream")
    entries: dict[str, str] = {}
    for line in text.splitlines():
        if line.startswith(CONTINUATION):
            key = list(entries)[-1]
            entries[key] += "\n" + line.removeprefix(CONTINUATION)
        else:
            key, value = line.split(" = ", 1)
            entries[key] = value
    return entries


def test_every_notebook_is_found():
    assert len(NOTEBOOKS) >= 16


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_committed_notebook_is_canonical(path):
    """`make notebooks` writes this form; re-executing unchanged code then changes no byte."""
    assert canonical(path) == path.read_text(encoding="utf-8"), (
        f"{path.name} is not in the canonical stored form: run `make notebooks NOTEBOOKS=book/{path.name}`")


def makefile_recipe(target: str) -> str:
    return (ROOT / "Makefile").read_text().split(f"\n{target}:", 1)[1].split("\n\n", 1)[0]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_wall_clock_cells_store_no_output_and_make_book_measures_them(path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    timed = [c for c in nb["cells"] if WALL_CLOCK in c.get("metadata", {}).get("tags", [])]
    assert all(c["outputs"] == [] for c in timed)
    assert "execution_mode" not in nb["metadata"].get("mystnb", {}), "one execution cache: no per-notebook mode"
    if timed:  # re-measured by `make book` alone, its timing bounds checked
        assert f"book/{path.name}" == re.search(r"^PERFORMANCE := (\S+)$", (ROOT / "Makefile").read_text(),
                                                  re.MULTILINE).group(1)
        assert re.search(r"PENDPAPER_CHECK_TIMINGS=1 \S+ notebook .* execute --force .*\$\(PERFORMANCE\)",
                         makefile_recipe("book"))


TIMING = re.compile(r"\btiming=\(")
BOUND = re.compile(r"\bbound=\(")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_clock_derived_values_are_glued_as_timings(path):
    """What a wall-clock cell glues comes from a clock: ``timing=``, whose bound only the book build checks."""
    for number, cell in enumerate(c for c in cells(path) if c["cell_type"] == "code"):
        code = source(cell)
        timed = WALL_CLOCK in cell.get("metadata", {}).get("tags", [])
        glues = code.count("glue(")
        if timed:
            assert not BOUND.search(code) and len(TIMING.findall(code)) == glues, (path.name, number)
        else:
            assert not TIMING.search(code), f"{path.name} code cell {number}: timing= outside a wall-clock cell"


def test_no_clock_can_fail_the_test_run():
    """The test run never checks a timing bound: neither its process nor its kernels see PENDPAPER_CHECK_TIMINGS."""
    from pendpaper._prose import TIMINGS

    assert TIMINGS not in os.environ
    for target in ("test", "check"):
        assert TIMINGS not in makefile_recipe(target)
    for target in ("book", "benchmark"):
        assert f"{TIMINGS}=1" in makefile_recipe(target)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_ends_with_the_prose_guard_for_itself(path):
    last = [c for c in cells(path) if c["cell_type"] == "code"][-1]
    assert source(last).startswith("# NBVAL_CHECK_OUTPUT")
    assert GUARD.findall(source(last)) == [path.name]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_glue_goes_through_the_guard(path):
    """myst_nb.glue called directly would put a number on the page that the guard cannot see."""
    code = "\n".join(source(c) for c in cells(path) if c["cell_type"] == "code")
    assert "myst_nb" not in code


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_every_number_the_page_shows_is_guarded_at_its_displayed_precision(path):
    uses = list(dict.fromkeys(markdown_uses(path)))
    lines = guard_lines(path)
    assert list(lines) == [u.label for u in uses], "the guard's stored lines must name every use on the page"
    glued = stored_glue(path)
    for use in uses:
        line = lines[use.label]
        if MACHINE.fullmatch(line):
            continue
        assert line == shown(use, glued[use.key]), (use.label, line, glued[use.key])



@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_each_notebook_opens_with_a_note_for_jupyterlab(path):
    """JupyterLab shows glue roles as markup: the first cell, left out of the book, says where the numbers are."""
    first = cells(path)[0]
    assert first["cell_type"] == "markdown" and "remove-cell" in first["metadata"].get("tags", [])
    note = source(first)
    assert "JupyterLab" in note and "last cell" in note and not page_uses(note)
    example = re.search(r"`([^`]+)`", note)
    assert example is not None and example.group(1) in {use.label for use in markdown_uses(path)}
    assert example.group(1) in guard_lines(path)  # the last cell prints it, as the note says


def test_the_writing_loop_reuses_unchanged_code():
    """`make book` executes through Jupyter Book's cache (a fresh clone executes all); `make draft` is incremental."""
    import yaml

    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert config["execute"]["execute_notebooks"] == "cache"
    makefile = (ROOT / "Makefile").read_text()
    draft = makefile.split("\ndraft:", 1)[1].split("\n\n", 1)[0]
    book = makefile.split("\nbook:", 1)[1].split("\n\n", 1)[0]
    assert "jupyter-book build" in draft and "--all" not in draft and "-W" in draft
    assert "jupyter-book build --all -W -n" in book
