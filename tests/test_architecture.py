"""The package's architecture (README, "Architecture"): layers, boundaries, no import cycle, module size, public
namespaces.

Each rule is one test over every module of ``src/pendpaper``, whose message lists every offender.

The import rules read the source with :mod:`ast`, every ``import`` statement wherever it is (a function's deferred
import included), except those under ``if TYPE_CHECKING:``, which never run.  Their rule of boundaries: a module
may import another namespace (``pendpaper.sweep``: its ``__init__``, its public API) and the package's shared
internals (the private top-level modules, :data:`SHARED`), never a private module of another namespace
(``pendpaper.sweep._vary``).
"""

import ast
import functools
import graphlib
import importlib
import inspect
import json
import re
import subprocess
import sys
from pathlib import Path
from types import FunctionType, ModuleType

import pytest

import pendpaper as pp

SRC = Path(pp.__file__).parent
MAX_LINES = 600  # a module holds one idea, and may grow to about this (project issue 19, item 7)

LAYERS = {  # top-level part of pendpaper -> rank; a module may import from its own rank or lower ones only
    "_namespace": 0, "_memory": 0, "_checking": 0, "_validation": 0, "_frequency": 0,  # the shared internals
    "_linalg": 1, "model": 1,
    "modal": 2,
    "sweep": 3, "veering": 3, "continuum": 3, "design": 3, "response": 3, "nonlinear": 3,  # the studies
    "parametric": 3, "feedback": 3,  # the paper's future work (Sect. 8): a vertically driven pivot, control
    "testing": 3,  # independent mpmath references for the solvers
    "published": 4, "errata": 4, "claims": 4,  # the paper's bookkeeping
    "figures": 5, "symbolic": 5, "_prose": 5, "cli": 5, "__main__": 5, "__init__": 5,
}
SHARED = {"_namespace", "_memory", "_checking", "_validation", "_frequency", "_linalg", "_prose"}
"""The package's shared internals: private top-level modules that any namespace may import (README)."""
PUBLIC = ["model", "modal", "sweep", "design", "veering", "continuum", "response", "nonlinear", "parametric",
          "feedback", "testing", "published", "errata", "claims", "figures", "symbolic"]


def modules() -> list[Path]:
    return sorted(SRC.rglob("*.py"))


def name_of(path: Path) -> str:
    """``pendpaper.sweep._vary`` for ``sweep/_vary.py``, ``pendpaper.sweep`` for ``sweep/__init__.py``."""
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {name_of(path): path for path in modules()}


def part(module: str) -> str:
    """The top-level part of pendpaper a module belongs to: ``sweep`` for ``pendpaper.sweep._vary``."""
    return module.split(".")[1] if module != "pendpaper" else "__init__"


def import_statements(tree: ast.Module) -> list[ast.Import | ast.ImportFrom]:
    """Every import of a module, deferred ones in functions included, those under ``if TYPE_CHECKING:`` left out."""
    found, todo = [], list(tree.body)
    while todo:
        node = todo.pop()
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            todo.extend(node.orelse)
        elif isinstance(node, ast.Import | ast.ImportFrom):
            found.append(node)
        else:
            todo.extend(ast.iter_child_nodes(node))
    return found


@functools.cache
def imports(module: str) -> frozenset[str]:
    """The modules of pendpaper that ``module`` imports: ``from ..sweep import vary`` is ``pendpaper.sweep``,
    ``from . import _series`` the submodule ``pendpaper.symbolic._series`` (relative imports resolved)."""
    path = MODULES[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in import_statements(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "pendpaper")
            continue
        if node.level:
            base = package.split(".")[: len(package.split(".")) - node.level + 1]
            source = ".".join(base + ([node.module] if node.module else []))
        else:
            source = node.module or ""
        if source.split(".")[0] != "pendpaper":
            continue
        found.add(source)
        found.update(f"{source}.{a.name}" for a in node.names if f"{source}.{a.name}" in MODULES)
    found.discard(module)
    return frozenset(found)


def is_private(module: str) -> bool:
    """A private module of a namespace: ``pendpaper.sweep._vary`` (not the shared ``pendpaper._validation``)."""
    return any(p.startswith("_") for p in module.split(".")[2:])


def test_the_import_reader_resolves_relative_imports():
    """The checker itself, on modules whose imports are known."""
    assert {"pendpaper.model", "pendpaper.modal", "pendpaper._validation"} <= imports("pendpaper.sweep._vary")
    assert "pendpaper._linalg" in {m.rpartition(".")[0] for m in imports("pendpaper.modal._bidiagonal")}
    assert "pendpaper.model._chain" in imports("pendpaper.model")  # a package's own private modules
    assert "pendpaper.model" not in imports("pendpaper._validation")  # only under TYPE_CHECKING there
    assert is_private("pendpaper.sweep._vary") and not is_private("pendpaper._validation")
    assert not is_private("pendpaper.figures.style")


def test_no_module_is_longer_than_the_limit():
    long = {m: n for m, p in MODULES.items() if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert not long, f"modules over {MAX_LINES} lines: {long}"


def test_the_layer_table_names_every_part():
    assert {part(m) for m in MODULES} <= set(LAYERS)


def test_no_import_runs_up_the_layers():
    up = {m: sorted(t for t in imports(m) if LAYERS[part(t)] > LAYERS[part(m)]) for m in MODULES}
    up = {m: t for m, t in up.items() if t}
    assert not up, f"imports from a higher layer (README's table): {up}"


def test_kernels_and_model_know_nothing_of_each_other():
    other = {"_linalg": "model", "model": "_linalg"}
    crossed = {m: sorted(t for t in imports(m) if part(t) == other[part(m)]) for m in MODULES if part(m) in other}
    assert not any(crossed.values()), crossed


def test_no_namespace_imports_another_namespaces_private_module():
    """Another namespace is used through its ``__init__`` (its public API), the shared internals directly; and the
    shared internals use no namespace at all."""
    leaks = {m: sorted(t for t in imports(m) if part(t) != part(m) and part(t) not in SHARED and is_private(t))
             for m in MODULES}
    leaks = {m: t for m, t in leaks.items() if t}
    assert not leaks, f"imports of another namespace's private modules: {leaks}"
    shared = {m: sorted(t for t in imports(m) if part(t) not in SHARED) for m in MODULES if part(m) in SHARED}
    assert not any(shared.values()), f"shared internals that import a namespace: {shared}"


def test_the_import_graph_has_no_cycle():
    """No module imports, even deferred in a function, one that imports it back (directly or round a loop)."""
    graph = {m: set(imports(m)) & set(MODULES) for m in MODULES}
    try:
        graphlib.TopologicalSorter(graph).prepare()
    except graphlib.CycleError as error:
        raise AssertionError(f"an import cycle: {' -> '.join(error.args[1])}") from None


def public_objects() -> list[tuple[str, str, object]]:
    """``(namespace, name, object)`` for every public class and function (the package's and each namespace's)."""
    out = []
    for ns in ["pendpaper", *(f"pendpaper.{n}" for n in PUBLIC)]:
        module = importlib.import_module(ns)
        out += [(ns, name, getattr(module, name)) for name in module.__all__
                if isinstance(getattr(module, name), type | FunctionType | functools._lru_cache_wrapper)]
    return out


def public_names() -> dict[str, list[str]]:
    names = {"pendpaper": pp.__all__}
    for n in PUBLIC:
        names[f"pendpaper.{n}"] = [x for x in importlib.import_module(f"pendpaper.{n}").__all__
                                   if not re.fullmatch(r"fig\d\d", x)]
    return names


def test_public_namespaces_are_attributes_and_importable():
    wrong = []
    for name in PUBLIC:
        namespace = getattr(pp, name)
        if not (importlib.import_module(f"pendpaper.{name}") is namespace
                and namespace.__name__ == f"pendpaper.{name}"  # one module, one name: no sys.modules alias
                and Path(namespace.__file__) == SRC / name / "__init__.py"):  # a package on disk, its __init__ the API
            wrong.append(name)
        names = public_names()[f"pendpaper.{name}"]
        if names != sorted(names, key=lambda s: (not s.isupper(), s[0].islower(), s)):
            wrong.append(f"{name}.__all__ is not sorted: constants, classes, functions")
        wrong += [(item, obj.__module__) for item in namespace.__all__
                  if isinstance(obj := getattr(namespace, item), FunctionType) and not re.fullmatch(r"fig\d\d", item)
                  and obj.__module__ not in {"pendpaper", *(f"pendpaper.{n}" for n in PUBLIC)}]
    assert not wrong, wrong


def test_public_namespaces_are_found_by_tools_in_a_fresh_interpreter():
    """What type checkers and IDEs do: find each namespace's file without importing pendpaper first."""
    code = ("import importlib.util, json; print(json.dumps({n: importlib.util.find_spec('pendpaper.' + n).origin "
            f"for n in {PUBLIC!r}}}))")
    found = json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
    assert found == {n: str(SRC / n / "__init__.py") for n in PUBLIC}


def test_nothing_aliases_modules():
    aliased = [m for m, path in MODULES.items() if "sys.modules[" in path.read_text(encoding="utf-8")]
    assert not aliased, aliased


def test_every_public_class_and_function_shows_its_source():
    """``inspect.getsource`` (``pp.Chain??`` in Jupyter, Sphinx's viewcode) on Python 3.11: a class keeps the
    module that defines it, a function gets its public home where it is defined (``set_module``)."""
    hidden = []
    for namespace, name, obj in public_objects():
        source = inspect.getsource(obj)
        generated = re.fullmatch(r"fig\d\d", name) and "figure_data(s.key" in source  # drawn from studies.toml
        if not (generated or re.search(rf"^\s*(class|def) {name}\b", source, re.M)) or not (obj.__doc__ or "").strip():
            hidden.append(f"{namespace}.{name}")
    assert not hidden, f"no source or no docstring: {hidden}"


def test_every_public_name_is_documented():
    """A class, function or namespace by its docstring; a constant by its attribute docstring, shown on its API page
    (``tests/test_api_pages.py`` holds that)."""
    undocumented = [f"{ns}.{name}" for ns, names in public_names().items() for name in names
                    if isinstance(obj := getattr(importlib.import_module(ns), name), ModuleType | type)
                    or callable(obj) if not (obj.__doc__ or "").strip()]
    assert not undocumented, undocumented


def test_top_level_exports():
    assert pp.Chain is pp.model.Chain and pp.natural_frequencies is pp.modal.natural_frequencies
    assert set(pp.__all__) >= {"ArgumentTypeError", "Chain", "Pivot", "modes", "natural_frequencies", *PUBLIC}
    assert pp.Chain.__module__ == "pendpaper.model._chain" and pp.natural_frequencies.__module__ == "pendpaper.modal"
    with pytest.raises(AttributeError, match="no attribute 'simulate'"):
        pp.simulate  # noqa: B018 -- the nonlinear chain is pp.nonlinear


def test_the_second_run_collects_every_file_with_browser_tests():
    """``make test``'s browser run collects only tools/browser_tests.txt's files: no browser test is elsewhere."""
    root = SRC.parent.parent
    listed = set((root / "tools" / "browser_tests.txt").read_text(encoding="utf-8").split())
    marked = {f"tests/{path.name}" for path in sorted((root / "tests").glob("test_*.py"))
              if re.search(r"pytest\.mark\.browser\b", path.read_text(encoding="utf-8"))}
    assert listed == marked
