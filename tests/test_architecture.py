"""The package's architecture (README, "Architecture"): layers, module size, public namespaces."""

import ast
import importlib
from pathlib import Path
from types import FunctionType

import pytest

import pendpaper as pp

SRC = Path(pp.__file__).parent
MAX_LINES = 600  # a module holds one idea, and may grow to about this (project issue 19, item 7)

LAYERS = {  # top-level part of pendpaper -> rank; a module may import from its own rank or lower ones only
    "_namespace": 0, "_memory": 0,
    "_linalg": 1, "model": 1, "_validation": 1,  # the argument checks know the Chain (``chain(name, value)``)
    "_frequency": 1,  # the frequency unit, rad/s or Hz
    "modal": 2,
    "studies": 3, "nonlinear": 3,
    "paper": 4,
    "figures": 5, "symbolic": 5, "prose": 5, "cli": 5, "__main__": 5, "__init__": 5,
}
PUBLIC = ["model", "modal", "sweep", "design", "veering", "continuum", "response", "nonlinear", "published", "errata",
          "claims"]


def modules() -> list[Path]:
    return sorted(SRC.rglob("*.py"))


def part(path: Path) -> str:
    return path.relative_to(SRC).parts[0].removesuffix(".py")


def imported_parts(path: Path) -> set[str]:
    """The top-level parts of pendpaper that ``path`` imports (relative imports resolved)."""
    package = path.relative_to(SRC).parent.parts if path.name != "__init__.py" else path.relative_to(SRC).parts[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = list(package[: len(package) - node.level + 1])
                target = base + (node.module.split(".") if node.module else [])
                names = [target[0]] if target else [  # ``from . import x``: a part, or a name of the package's own
                    a.name if (SRC / a.name).is_dir() or (SRC / f"{a.name}.py").is_file() else "__init__"
                    for a in node.names]
            elif (node.module or "").startswith("pendpaper."):
                names = [node.module.split(".")[1]]
            else:
                continue
            found.update(names)
        elif isinstance(node, ast.Import):
            found.update(a.name.split(".")[1] for a in node.names if a.name.startswith("pendpaper."))
    return found


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(SRC)))
def test_no_module_is_longer_than_the_limit(path):
    assert len(path.read_text().splitlines()) <= MAX_LINES


@pytest.mark.parametrize("path", modules(), ids=lambda p: str(p.relative_to(SRC)))
def test_no_import_runs_up_the_layers(path):
    here = part(path)
    rank = LAYERS[here]
    above = {p for p in imported_parts(path) if p != here and LAYERS[p] > rank}
    assert not above, f"{path.relative_to(SRC)} (layer {rank}) imports from a higher layer: {sorted(above)}"


@pytest.mark.parametrize("path", [p for p in modules() if part(p) in ("_linalg", "model")],
                         ids=lambda p: str(p.relative_to(SRC)))
def test_kernels_and_model_know_nothing_of_each_other(path):
    other = {"_linalg": "model", "model": "_linalg"}[part(path)]
    assert other not in imported_parts(path)


def test_the_layer_table_names_every_part():
    assert {part(p) for p in modules()} <= set(LAYERS)


def test_imported_parts_resolves_relative_imports():
    """The checker itself: it sees ``from ..model import Chain`` in a study as an import of model."""
    assert "model" in imported_parts(SRC / "studies" / "sweep.py")
    assert "modal" in imported_parts(SRC / "studies" / "sweep.py")
    assert "_linalg" in imported_parts(SRC / "modal" / "_bidiagonal.py")


@pytest.mark.parametrize("name", PUBLIC)
def test_public_namespaces_are_attributes_and_importable(name):
    namespace = getattr(pp, name)
    assert importlib.import_module(f"pendpaper.{name}") is namespace
    assert namespace.__all__ == sorted(namespace.__all__, key=lambda s: (not s.isupper(), s[0].islower(), s))
    for item in namespace.__all__:
        obj = getattr(namespace, item)
        if isinstance(obj, type | FunctionType):  # its public home is a public namespace, never a private module
            assert obj.__module__ in {f"pendpaper.{n}" for n in PUBLIC}, (item, obj.__module__)
            assert "._" not in obj.__module__


def test_top_level_exports():
    assert pp.Chain is pp.model.Chain and pp.natural_frequencies is pp.modal.natural_frequencies
    assert set(pp.__all__) >= {"Chain", "Modes", "modes", "natural_frequencies", *PUBLIC, "figures", "symbolic"}
    assert pp.Chain.__module__ == "pendpaper.model"
    with pytest.raises(AttributeError, match="no attribute 'simulate'"):
        pp.simulate  # noqa: B018 -- the nonlinear chain is pp.nonlinear
