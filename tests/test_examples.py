"""Examples are tests: every docstring example of the package, every code block of README.md and every recipe of
book/howto.md runs, and passes.

* Docstring examples run as doctests (``ELLIPSIS``, ``NORMALIZE_WHITESPACE``), one test per docstring that has
  any, in every module of ``pendpaper`` (the figures with matplotlib's Agg backend).
* README's Python blocks and the recipes of book/howto.md (one Python block each) each run alone in an empty
  namespace, in a fresh folder, as a reader pastes one into a new session; a line whose comment shows its value
  (``# array([0.   , 3.527, 6.813])``) evaluates to it at the digits shown.
* README's shell blocks: each ``pendpaper`` command runs as written, in a fresh folder (``.venv/bin/`` is this
  environment's); each ``make`` target named must exist in the Makefile; every other line is one of
  :data:`ENVIRONMENT_LINES`, commands that set up or run the environment itself, each covered by the test named.
"""

from __future__ import annotations

import ast
import doctest
import importlib
import pkgutil
import re
import shlex
import subprocess
import sys
from pathlib import Path

import matplotlib
import numpy as np
import pytest
from test_reference import public_docstrings

import pendpaper

matplotlib.use("Agg")
ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
HOWTO = (ROOT / "book" / "howto.md").read_text(encoding="utf-8")
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def package_modules() -> list[str]:
    found = pkgutil.walk_packages(pendpaper.__path__, "pendpaper.")
    return sorted(m.name for m in found if m.name != "pendpaper.__main__")


def docstring_examples() -> list[doctest.DocTest]:
    """The examples of the docstrings no reader sees (private modules and functions, the internals pages).

    A public docstring's examples are run by ``tests/test_reference.py``, alone in an empty namespace, as a reader
    pastes them; here they would only run a second time.
    """
    public = {doc for doc, _ in public_docstrings().values()}
    finder = doctest.DocTestFinder(exclude_empty=True)
    found: dict[str, doctest.DocTest] = {}
    for name in ["pendpaper", *package_modules()]:
        module = importlib.import_module(name)
        for test in finder.find(module, name):
            if test.docstring in public:
                continue
            if any(not e.options.get(doctest.SKIP) for e in test.examples):
                found.setdefault(test.name, test)  # a public name reached from two modules is one example
    return sorted(found.values(), key=lambda t: t.name)


EXAMPLES = docstring_examples()


def test_the_package_has_docstring_examples():
    assert len(EXAMPLES) >= 10  # the private ones; the public ones (over 60) are test_reference's


@pytest.mark.parametrize("test", EXAMPLES, ids=lambda t: t.name)
def test_docstring_example(test: doctest.DocTest) -> None:
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    output: list[str] = []
    test.globs = dict(test.globs)
    result = runner.run(test, out=output.append, clear_globs=True)
    assert result.failed == 0, "".join(output)


def blocks(language: str, text: str = README) -> list[str]:
    return re.findall(rf"^```{language}\n(.*?)^```", text, re.S | re.M)


PYTHON_BLOCKS = {**{f"README.md python block {n}": b for n, b in enumerate(blocks("python"), start=1)},
                 **{f"book/howto.md recipe {n}": b for n, b in enumerate(blocks("python", HOWTO), start=1)}}
"""Every Python block a reader may paste alone: README's, and each how-to recipe."""


SHOWN = re.compile(r"#\s*(array\(\[[^\]]*\]\)|[-+]?\d[\d.eE+-]*(?=\s{2}|\s*$))")
"""A comment that shows what the line's expression evaluates to: ``# array([0.   , 3.527])`` or ``# 2.40``."""
NUMBER = re.compile(r"[-+]?\d+(?:\.(\d*))?(?:[eE][-+]?\d+)?")


def shown_numbers(comment: str) -> list[tuple[float, float]]:
    """Each number a comment shows and half a unit of its last digit (what rounding to those digits allows)."""
    out = []
    for m in NUMBER.finditer(comment):
        text = m.group(0)
        mantissa, _, exponent = text.lower().partition("e")
        decimals = len(mantissa.partition(".")[2])
        out.append((float(text), 0.5 * 10.0 ** (int(exponent or 0) - decimals)))
    return out


def shown_values(block: str) -> list[tuple[int, str, str]]:
    """(line, expression, comment) for every expression statement whose comment shows its value."""
    lines = block.splitlines()
    found = []
    for node in ast.parse(block).body:
        if isinstance(node, ast.Expr) and node.end_lineno == node.lineno:
            m = SHOWN.search(lines[node.lineno - 1][node.end_col_offset:])
            if m:
                found.append((node.lineno, ast.get_source_segment(block, node), m.group(1)))
    return found


@pytest.mark.parametrize("name", PYTHON_BLOCKS)
def test_a_python_block_runs_alone_and_shows_what_it_says(name, tmp_path, monkeypatch):
    """Each block in an empty namespace, as a reader pastes it alone; a line whose comment shows a value (an array
    or a number) evaluates to that value at the digits shown."""
    monkeypatch.chdir(tmp_path)  # the examples write files (fig12.csv) where the reader is
    block = PYTHON_BLOCKS[name]
    namespace: dict[str, object] = {"__name__": "__main__"}
    try:
        exec(compile(block, name, "exec"), namespace)
    except Exception as error:  # the block and the error, not just a traceback into exec
        raise AssertionError(f"{name} fails alone: {error!r}\n{block}") from error
    finally:
        import matplotlib.pyplot as plt

        plt.close("all")
    for line, expression, comment in shown_values(block):
        value = np.ravel(np.asarray(eval(expression, namespace), dtype=float))
        shown = shown_numbers(comment)
        assert value.size == len(shown), f"{name}, line {line}: {expression} is {value}"
        for got, (printed, half_unit) in zip(value, shown, strict=True):
            assert abs(got - printed) <= half_unit * (1 + 1e-9), (
                f"{name}, line {line}: {expression} = {value}, the page shows {comment}")


def test_readme_shows_values_to_compare():
    assert sum(len(shown_values(block)) for block in blocks("python")) >= 2


def test_each_howto_recipe_is_one_block_that_starts_with_its_imports():
    """A recipe pasted alone into a new session needs its imports first (the runs above check that it then works)."""
    recipes = HOWTO.split("\n## ")[1:]
    assert len(recipes) >= 6 and all(len(blocks("python", "\n" + r)) == 1 for r in recipes)
    for block in blocks("python", HOWTO):
        assert block.startswith(("import ", "from ")), block


ENVIRONMENT_LINES = {
    'pip install -e ".[notebooks]"': "tests/test_lab.py (the notebooks extra lists every module they import)",
    "jupyter lab book/": "tests/test_lab.py::test_make_lab_serves_the_book_on_localhost_with_the_project_kernels",
}
"""Shell lines of README that set up or serve the environment: not run here, each covered by the test named."""


def shell_lines() -> list[str]:
    lines = []
    for block in blocks("bash"):
        for line in block.replace("\\\n", " ").splitlines():  # a continued line is one command
            command = " ".join(line.split(" #", 1)[0].split())
            if command:
                lines.append(command)
    return lines


def test_readme_make_targets_exist():
    targets = set(re.findall(r"^([a-z][\w-]*):", (ROOT / "Makefile").read_text(), re.M))
    named = {line.split()[1] for line in shell_lines() if line.startswith("make ")}
    assert named and named <= targets, named - targets


def test_readme_shell_lines_are_known():
    unknown = [line for line in shell_lines() if not line.startswith(("make ", ".venv/bin/pendpaper "))
               and line not in ENVIRONMENT_LINES]
    assert not unknown, f"README shell lines no test runs: {unknown}"


PENDPAPER_LINES = [line for line in shell_lines() if line.startswith(".venv/bin/pendpaper ")]


SAMPLE = ["fig01", "fig06", "fig12", "fig35", "fig46"]
"""The figures README's all-fifty line draws here: a schematic, a drawing of chains, a translation and a tilt data
figure, a growth study (each of the figure modules).  Every figure is drawn in the notebooks' run and in
test_figures_phone.py; the command line's per-figure path is the same for all."""


@pytest.mark.slow
@pytest.mark.parametrize("line", PENDPAPER_LINES)
def test_readme_command_line_runs(line: str, tmp_path: Path) -> None:
    argv = shlex.split(line)
    argv[0] = str(Path(sys.executable).with_name("pendpaper"))
    every_figure = "figures" in argv and "--only" not in argv
    if every_figure:  # as written, on a sample (SAMPLE)
        argv += ["--only", ",".join(SAMPLE)]
    done = subprocess.run(argv, cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, f"{line}\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}"
    if every_figure and "--data" in argv:  # each figure, and each data figure's CSV beside it
        out = tmp_path / argv[argv.index("--out") + 1]
        assert sorted(p.stem for p in out.glob("*.png")) == SAMPLE
        assert sorted(p.stem for p in out.glob("*.csv")) == ["fig12", "fig35", "fig46"]
