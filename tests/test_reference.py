"""The reference check, as scipy's refguide-check (project issue 27, item 2): what a reader sees and copies works.

Each rule is one test whose message lists every offender:

* a visible book cell (no ``remove-cell`` or ``remove-input`` tag; ``hide-input`` is visible, the reader unfolds
  it) uses a private name: imports ``pendpaper.x._y`` or ``from pendpaper.x import _y``, or reaches ``_y`` on a
  pendpaper object (``pp.sweep._vary``, ``chain._arrays``);
* prose names an object that does not exist: a ``pp.a.b``/``pendpaper.a.b`` in the book's pages (``book/*.md``,
  ``book/api/*.md``, the notebooks' markdown cells), README.md, CONTRIBUTING.md (it names the package's internals,
  which must exist too) and the public docstrings, or a cross-reference role there (``:func:`~pendpaper.x.y```,
  ``{func}`modes```; a role without the package's prefix is resolved as Sphinx does, in the docstring's class,
  its module, then the builtins);
* the reading text (the same pages and docstrings, the internals pages and the performance chapter aside)
  names a private module or object (``pendpaper.symbolic._printed``);
* a public function or class (every name of each public namespace's ``__all__``) has no *Examples* section.
  Excepted: the fifty ``figNN``, each drawing one figure of the paper (``figures.figure``'s example shows how they
  are called; every one is drawn in tests/test_figures_phone.py and the notebooks), and type aliases.  Public
  methods need none: the class's example shows them;
* a public docstring's example does not run alone, in an empty namespace (``globs={}``: it imports what it uses),
  or uses a private name;
* a howto recipe does not run alone, after the two imports the page promises (README's blocks: tests/test_examples.py).

"Public docstring": the module docstring of every public namespace (``pendpaper.__all__``'s modules) and of its
public modules (``pendpaper.figures.schematics``), and the docstrings of every name of their ``__all__``, with its
methods'.
"""

from __future__ import annotations

import ast
import builtins
import dataclasses
import doctest
import functools
import importlib
import importlib.util
import inspect
import json
import pkgutil
import re
import warnings
from pathlib import Path
from types import FunctionType, ModuleType

import matplotlib

import pendpaper as pp

matplotlib.use("Agg")
ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
HIDDEN = {"remove-cell", "remove-input"}
FIGURE = re.compile(r"fig\d\d")
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


# --- the public surface ------------------------------------------------------------------------------------------

@functools.cache
def namespaces() -> dict[str, ModuleType]:
    """The package and its public namespaces, by name (the lazy ones imported)."""
    found = {"pendpaper": pp}
    found.update({f"pendpaper.{n}": getattr(pp, n) for n in pp.__all__ if isinstance(getattr(pp, n), ModuleType)})
    return found


@functools.cache
def public_modules() -> dict[str, ModuleType]:
    """The public namespaces and their public submodules (no part of the name private), by name."""
    found = dict(namespaces())
    for name, module in namespaces().items():
        if name == "pendpaper":
            continue
        for info in pkgutil.walk_packages(getattr(module, "__path__", []), name + "."):
            if not any(part.startswith("_") for part in info.name.split(".")):
                found[info.name] = importlib.import_module(info.name)
    return found


def is_routine(obj: object) -> bool:
    return inspect.isroutine(inspect.unwrap(obj)) or isinstance(obj, functools._lru_cache_wrapper)


@functools.cache
def public_objects() -> dict[str, object]:
    """``{"pendpaper.modal.modes": modes, ...}``: every class and function of each public namespace's ``__all__``,
    under the first namespace that exports it (the package's re-exports are its namespaces' names)."""
    found: dict[str, object] = {}
    seen: set[int] = set()
    ordered = sorted(namespaces().items(), key=lambda item: item[0] == "pendpaper")  # the package last
    for namespace, module in ordered:
        for name in module.__all__:
            obj = getattr(module, name)
            if (isinstance(obj, type) or is_routine(obj)) and id(obj) not in seen:
                seen.add(id(obj))
                found[f"{namespace}.{name}"] = obj
    return found


def has_examples(obj: object) -> bool:
    return bool(re.search(r"^\s*Examples\s*\n\s*-{3,}\s*$", inspect.getdoc(obj) or "", re.M))


# --- private names in code ---------------------------------------------------------------------------------------

NAMEDTUPLE_API = {"_replace", "_fields", "_asdict", "_make", "_field_defaults"}
"""The public methods of a ``typing.NamedTuple`` (``pp.sweep.Extremum``), underscored to keep out of the fields'
way; and a protocol name like IPython's ``_repr_html_`` ends in an underscore too."""


def is_private_part(part: str) -> bool:
    return part.startswith("_") and not part.endswith("_") and part not in NAMEDTUPLE_API


class PrivateUse(ast.NodeVisitor):
    """The private names a piece of code uses, with the names of pendpaper objects it binds (kept between the
    cells of one notebook: a later cell uses what an earlier one imported)."""

    def __init__(self) -> None:
        self.bound: dict[str, str] = {}  # local name -> what it is: "pendpaper.sweep", "pendpaper.sweep._vary"
        self.found: list[str] = []

    def check(self, code: str) -> list[str]:
        self.found = []
        self.visit(ast.parse(code))
        return self.found

    def visit_Import(self, node: ast.Import) -> None:
        for alias in node.names:
            if alias.name.split(".")[0] == "pendpaper":
                if any(is_private_part(p) for p in alias.name.split(".")):
                    self.found.append(f"import {alias.name}")
                self.bound[alias.asname or "pendpaper"] = alias.name if alias.asname else "pendpaper"

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        source = node.module or ""
        if source.split(".")[0] != "pendpaper" or node.level:
            return
        for alias in node.names:
            name = f"{source}.{alias.name}"
            if any(is_private_part(p) for p in name.split(".")):
                self.found.append(f"from {source} import {alias.name}")
            self.bound[alias.asname or alias.name] = name

    def visit_Attribute(self, node: ast.Attribute) -> None:
        chain, base = [node.attr], node.value
        while isinstance(base, ast.Attribute):
            chain.append(base.attr)
            base = base.value
        if isinstance(base, ast.Name) and base.id in self.bound:
            dotted = [base.id, *reversed(chain)]
            private = next((i for i, p in enumerate(dotted) if i and is_private_part(p)), None)
            if private is not None:
                self.found.append(".".join(dotted[: private + 1]))
                return
        self.generic_visit(node)

    def visit_Name(self, node: ast.Name) -> None:
        if isinstance(node.ctx, ast.Load) and any(is_private_part(p) for p in self.bound.get(node.id, "").split(".")):
            self.found.append(f"{node.id} (= {self.bound[node.id]})")


def without_magics(source: str) -> str:
    """A cell's Python: IPython's ``%magic`` and ``!shell`` lines blanked."""
    return "\n".join("" if line.lstrip().startswith(("%", "!")) else line for line in source.splitlines())


def test_the_private_name_reader():
    """The checker itself, on code whose private names are known."""
    reader = PrivateUse()
    assert reader.check("import pendpaper as pp\npp.Chain.uniform(2)\nfrom pendpaper import figures") == []
    assert reader.check("pp.sweep._vary.chain_at(c)\nfigures._style\nx._y") == ["pp.sweep._vary", "figures._style"]
    assert reader.check("from pendpaper.symbolic import _ledger\nimport pendpaper._prose as prose") == [
        "from pendpaper.symbolic import _ledger", "import pendpaper._prose"]
    assert reader.check("prose.glue('x', 1)\n_ledger.rows") == ["prose (= pendpaper._prose)", "_ledger (= "
                                                                 "pendpaper.symbolic._ledger)"]
    assert reader.check("c = pp.Chain.uniform(2)\nc.__class__\nnp._x\npp.sweep.Extremum._fields") == []


def notebooks() -> list[Path]:
    return sorted(BOOK.glob("*.ipynb"))


def cells(path: Path) -> list[dict]:
    return json.loads(path.read_text(encoding="utf-8"))["cells"]


def is_visible(cell: dict) -> bool:
    return not HIDDEN & set(cell.get("metadata", {}).get("tags", []))


def test_no_visible_book_cell_uses_a_private_name():
    """What a reader copies from the book works through the public API: a private name only in a hidden cell."""
    offenders = []
    for path in notebooks():
        reader, used = PrivateUse(), {}
        for number, cell in enumerate(cells(path)):
            if cell["cell_type"] == "code":
                found = reader.check(without_magics("".join(cell["source"])))
                for name in found if is_visible(cell) else ():
                    used.setdefault(name, []).append(number)
        offenders += [f"{path.name}: {name} (cells {', '.join(map(str, dict.fromkeys(at)))})"
                      for name, at in used.items()]
    assert not offenders, f"{len(offenders)} private names in visible cells:\n" + "\n".join(offenders)


# --- names that do not resolve -----------------------------------------------------------------------------------

QUALIFIED = re.compile(r"(?<![\w/.\-])(pp|pendpaper)((?:\.[A-Za-z_]\w*)+)(?![\w\-/])")
"""``pp.sweep.vary``, ``pendpaper.model.Chain.uniform``: a qualified name (not a path, ``src/pendpaper/data``, nor a
file, ``pendpaper.egg-info``)."""
ROLE = re.compile(r"(?::py)?:(?:func|class|mod|data|meth|attr|obj|exc|const):`([^`]+)`"  # reST
                  r"|\{(?:py:)?(?:func|class|mod|data|meth|attr|obj|exc|const)\}`([^`]+)`")  # MyST


def role_target(text: str) -> str:
    """The object a role names: ``~pendpaper.modal.modes`` or ``the solver <pendpaper.modal.modes>`` ->
    ``pendpaper.modal.modes`` (a trailing ``()`` dropped, as Sphinx does)."""
    m = re.fullmatch(r"(?s).*<([^<>]+)>", text)
    return (m.group(1) if m else text).strip().lstrip("~!.").removesuffix("()")


def attribute(obj: object, name: str) -> object:
    """``getattr``, and for a class also the fields an instance has (a dataclass's or NamedTuple's, an annotation)."""
    try:
        return getattr(obj, name)
    except AttributeError:
        if isinstance(obj, type):
            fields = {f.name for f in dataclasses.fields(obj)} if dataclasses.is_dataclass(obj) else set()
            fields |= set(getattr(obj, "_fields", ()))
            for klass in obj.__mro__:
                fields |= set(getattr(klass, "__annotations__", {})) | set(getattr(klass, "__slots__", ()))
            if name in fields:
                return dataclasses.MISSING
        raise


def resolves(dotted: str) -> bool:
    """Whether ``pendpaper.a.b`` names an object: the longest importable module, then attributes."""
    parts = dotted.split(".")
    if not all(parts):
        return False
    for cut in range(len(parts), 0, -1):
        try:
            obj: object = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        try:
            for name in parts[cut:]:
                obj = attribute(obj, name)
        except AttributeError:
            return False
        return True
    return False


def resolves_in(target: str, contexts: list[str]) -> bool:
    """A role's target as Sphinx finds it: absolute, or in one of the contexts (a class, its module), or builtin."""
    root = target.split(".")[0]
    if root in {"pendpaper", "pp"}:
        return resolves("pendpaper" + target[len(root):])
    if any(resolves(f"{context}.{target}") for context in contexts) or hasattr(builtins, target):
        return True
    return importlib.util.find_spec(root) is not None  # another package's (numpy.ndarray): Sphinx's intersphinx


def named(text: str, contexts: list[str] = ()) -> list[str]:
    """The names in a text that do not resolve: qualified ``pp.``/``pendpaper.`` names and roles' targets."""
    text = re.sub(r"(?m)^\s*(>>>|\.\.\.) .*$", "", text)  # examples run (and fail) on their own
    missing = []
    for m in ROLE.finditer(text):
        target = role_target(m.group(1) or m.group(2))
        if not resolves_in(target, list(contexts)):
            missing.append(target)
    missing += [m.group(1) + m.group(2) for m in QUALIFIED.finditer(ROLE.sub("", text))
                if not resolves("pendpaper" + m.group(2))]
    return missing


def test_the_name_reader():
    """The checker itself, on names known to exist or not."""
    assert named("`pp.Chain.uniform(2)`, pendpaper.modal.modes, src/pendpaper/data, pendpaper.egg-info") == []
    assert named("pp.sweep.PARAMETERZ and :func:`~pendpaper.nope` and {func}`vary`") == [
        "pendpaper.nope", "vary", "pp.sweep.PARAMETERZ"]
    assert named(":func:`vary`, :class:`ValueError`, :class:`numpy.ndarray`", ["pendpaper.sweep"]) == []
    assert named(":attr:`frequencies`, pp.modal.Modes.frequencies", ["pendpaper.modal.Modes"]) == []


def prose_files() -> list[Path]:
    files = [*sorted(BOOK.glob("*.md")), *sorted((BOOK / "api").glob("*.md")), ROOT / "README.md"]
    return files + [p for p in [ROOT / "CONTRIBUTING.md"] if p.exists()]


def without_code_blocks(text: str) -> str:
    """Markdown's fenced Python and shell blocks left out: their code runs (README's, howto's), names in it included."""
    return re.sub(r"(?ms)^```(python|py|sh|bash)\n.*?^```", "", text)


def public_docstrings() -> dict[str, tuple[str, list[str]]]:
    """``{qualified name: (docstring, contexts)}`` of every public docstring; contexts are where its roles'
    relative targets are looked up (a method's class, the module, the namespace that exports it)."""
    found: dict[str, tuple[str, list[str]]] = {}
    for name, module in public_modules().items():
        found[name] = (module.__doc__ or "", [name])
    for name, obj in public_objects().items():
        namespace = name.rpartition(".")[0]
        home = getattr(obj, "__module__", "") or namespace
        contexts = [name, namespace, home] if isinstance(obj, type) else [namespace, home]
        found[name] = (obj.__doc__ or "", contexts)
        if isinstance(obj, type):
            for attr, member in vars(obj).items():
                if not attr.startswith("_") and (doc := getattr(member, "__doc__", None)):
                    if isinstance(member, property | FunctionType | classmethod | staticmethod):
                        found[f"{name}.{attr}"] = (doc, contexts)
    return found


def test_prose_and_docstrings_name_only_what_exists():
    offenders = []
    for path in prose_files():
        for missing in named(without_code_blocks(path.read_text(encoding="utf-8"))):
            offenders.append(f"{path.relative_to(ROOT)}: {missing}")
    for path in notebooks():
        for number, cell in enumerate(cells(path)):
            if cell["cell_type"] == "markdown":
                for missing in named(without_code_blocks("".join(cell["source"]))):
                    offenders.append(f"{path.relative_to(ROOT)} cell {number}: {missing}")
    for name, (doc, contexts) in public_docstrings().items():
        for missing in named(doc, contexts):
            offenders.append(f"docstring of {name}: {missing}")
    assert not offenders, f"{len(offenders)} names that do not resolve:\n" + "\n".join(dict.fromkeys(offenders))


PRIVATE = re.compile(r"(?<![\w/.\-])(?:pp|pendpaper)(?:\.[A-Za-z]\w*)*\._[a-z]\w*(?:\.\w+)*")
"""A private name under the package: ``pendpaper.sweep._vary``, ``pendpaper._linalg.dqds``, ``pp.modal._forms.x``."""
ABOUT_INTERNALS = {"book/api/internals.md", "book/api/kernels.md",
                   "book/api/figure-internals.md", "book/api/figure-drawing.md", "CONTRIBUTING.md",
                   "book/performance.ipynb"}
"""Pages about the internals, which name them: the internals pages of the API, the contributors' guide, and
the performance chapter, which times the numerical kernels and links each to its internals entry (its code
cells still use only public names)."""


def test_reading_text_names_no_private_module():
    """A page or public docstring a user reads points at the public API only: a private module is the
    internals pages' business (:data:`ABOUT_INTERNALS`)."""
    texts = [(str(p.relative_to(ROOT)), without_code_blocks(p.read_text(encoding="utf-8"))) for p in prose_files()]
    texts += [(f"{p.relative_to(ROOT)} cell {n}", "".join(c["source"])) for p in notebooks()
              for n, c in enumerate(cells(p)) if c["cell_type"] == "markdown"]
    texts += [(f"docstring of {name}", doc) for name, (doc, _) in public_docstrings().items()]
    offenders = [f"{where}: {name}" for where, text in texts if where.split(" cell ")[0] not in ABOUT_INTERNALS
                 for name in dict.fromkeys(PRIVATE.findall(text))]
    assert not offenders, f"{len(offenders)} private names in the reading text:\n" + "\n".join(offenders)


# --- examples ----------------------------------------------------------------------------------------------------

def needs_an_example(name: str) -> bool:
    """Every public function and class but the fifty ``figNN`` (the module's docstring says why)."""
    return not FIGURE.fullmatch(name.rpartition(".")[2])


def test_every_public_function_and_class_has_an_example():
    lacking = [name for name, obj in public_objects().items() if needs_an_example(name) and not has_examples(obj)]
    assert not lacking, f"{len(lacking)} public functions and classes without an Examples section:\n" + "\n".join(
        lacking)


@functools.cache
def examples() -> dict[str, doctest.DocTest]:
    """Every public docstring's examples, as doctests in an empty namespace."""
    found: dict[str, doctest.DocTest] = {}
    parser = doctest.DocTestParser()
    for name, (doc, _) in public_docstrings().items():
        test = parser.get_doctest(doc, {}, name, None, 0)
        if test.examples:
            found[name] = test
    return found


def run_alone(test: doctest.DocTest) -> str:
    """The failures of a doctest run in a namespace of its own (empty at the start), as doctest reports them."""
    test.globs = {}
    output: list[str] = []
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an example must not warn
        doctest.DocTestRunner(optionflags=FLAGS).run(test, out=output.append, clear_globs=True)
    import matplotlib.pyplot as plt

    plt.close("all")
    return "".join(output)


def test_public_docstring_examples_run_alone_through_the_public_api():
    """Each example imports what it uses and runs in an empty namespace, with no private name; a reader pastes it."""
    assert len(examples()) >= 60
    offenders = []
    for name, test in examples().items():
        reader = PrivateUse()
        private = [p for e in test.examples for p in reader.check(e.source)]
        if private:
            offenders.append(f"{name}: uses {', '.join(dict.fromkeys(private))}")
        failure = run_alone(test)
        if failure:
            first = next((line.strip() for line in failure.splitlines()[::-1] if line.strip()), "")
            offenders.append(f"{name}: fails alone ({first})")
    assert not offenders, f"{len(offenders)} docstring examples that do not run alone:\n" + "\n".join(offenders)


def howto_recipes() -> list[str]:
    return re.findall(r"(?ms)^```python\n(.*?)^```", (BOOK / "howto.md").read_text(encoding="utf-8"))


PRELUDE = "import numpy as np\nimport pendpaper as pp\n"
"""What the howto page says each recipe runs after."""


def test_each_howto_recipe_runs_alone(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # a recipe may write files where the reader is
    offenders = []
    for number, recipe in enumerate(howto_recipes(), 1):
        namespace: dict[str, object] = {"__name__": "__main__"}
        exec(PRELUDE, namespace)
        private = PrivateUse().check(PRELUDE + recipe)
        if private:
            offenders.append(f"recipe {number}: uses {', '.join(private)}")
        try:
            exec(compile(recipe, f"howto recipe {number}", "exec"), namespace)
        except Exception as error:  # each recipe's failure, all of them listed
            offenders.append(f"recipe {number} fails alone: {error!r}")
        finally:
            import matplotlib.pyplot as plt

            plt.close("all")
    assert len(howto_recipes()) >= 5
    assert not offenders, "\n".join(offenders)
