"""Sphinx extension for the API chapter: what numpydoc and autodoc do not do for it.

numpydoc (``_config.yml``) turns docstring types into cross-references
(``numpydoc_xref_param_type``), with ``numpydoc_xref_aliases`` for short names and
``numpydoc_xref_ignore`` for the words of the numpy docstring vocabulary.  This adds,
through public Sphinx API only:

* **The package's classes as aliases.**  A docstring names a class bare
  (``chain : Chain``, ``list of Reproduction``), wherever it is written; Sphinx would
  look the bare name up in the docstring's own module only.  At ``config-inited``,
  before numpydoc completes its alias table there (so at a lower priority than its
  handler's default 500), every class that a public namespace exports in its
  ``__all__`` is added to ``numpydoc_xref_aliases`` under its bare name, pointing at
  its public home (its ``__module__``, which ``pendpaper._namespace.publish`` sets:
  ``Chain`` -> ``pendpaper.model.Chain``).  Generated, not listed in ``_config.yml``,
  so a new class links without a config change.  A bare name two namespaces export is
  left out (it would be a guess), and an alias ``_config.yml`` sets wins.
* **No "Alias for field number N" entries.**  ``typing.NamedTuple`` gives each field
  an accessor with that docstring; autodoc would document each as a property of that
  text.  The class docstring's *Attributes* section documents the fields (numpydoc
  renders it as a parameter list), so the accessors are skipped
  (``autodoc-skip-member``).
* **The docstrings of re-exported constants.**  A constant's docstring is the string
  literal after its assignment (PEP 257's attribute docstring), which autodoc reads
  from the source of the module it documents.  A namespace package re-exports its
  constants (``pendpaper.nonlinear.MAX_STEP`` is assigned in ``nonlinear/_backbones.py``),
  so ``automodule`` finds no docstring for them in ``nonlinear/__init__.py`` and leaves
  them out (autodoc documents a module's data only where that module's source
  documents it; no event changes that).  The API page therefore names them in
  ``autodata`` directives; their docstrings are read here from the private modules
  that assign them (with :mod:`ast`) and put in place of the value's type's
  docstring (``autodoc-process-docstring``, before numpydoc's handler).  At
  ``env-check-consistency`` a warning names any such constant the page leaves out,
  so a new one cannot go undocumented.
"""

from __future__ import annotations

import ast
import functools
import importlib
import inspect
import itertools
import pkgutil
import re
from pathlib import Path
from types import ModuleType
from typing import Any

from sphinx.application import Sphinx
from sphinx.config import Config
from sphinx.environment import BuildEnvironment
from sphinx.util import logging

logger = logging.getLogger(__name__)

PACKAGE = "pendpaper"
NAMEDTUPLE_FIELD = re.compile(r"Alias for field number \d+")
PRIVATE = re.compile(r"_[a-z]\w*")  # the implementation modules of a namespace package (not __main__)


def public_namespaces() -> dict[str, Any]:
    """The package's public namespaces by name: the package, and the modules ``pendpaper.__all__`` names."""
    package = importlib.import_module(PACKAGE)
    namespaces = {PACKAGE: package}
    for name in package.__all__:
        obj = getattr(package, name)  # imports the lazy ones (figures, symbolic, prose)
        if isinstance(obj, ModuleType):
            namespaces[f"{PACKAGE}.{name}"] = obj
    return namespaces


def package_aliases() -> dict[str, str]:
    """``{"Chain": "pendpaper.model.Chain", ...}``: each exported class of the package, by its bare name."""
    homes: dict[str, set[str]] = {}
    for module in public_namespaces().values():
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            home = getattr(obj, "__module__", "") or ""
            if isinstance(obj, type) and (home == PACKAGE or home.startswith(PACKAGE + ".")):
                homes.setdefault(name, set()).add(f"{home}.{obj.__qualname__}")
    aliases = {}
    for name, targets in sorted(homes.items()):
        if len(targets) == 1:
            aliases[name] = targets.pop()
        else:
            logger.info("api_refs: %s is exported as %s; not aliased", name, ", ".join(sorted(targets)))
    return aliases


def add_package_aliases(app: Sphinx, config: Config) -> None:
    config.numpydoc_xref_aliases = {**package_aliases(), **config.numpydoc_xref_aliases}


def attribute_docstrings(path: Path) -> dict[str, str]:
    """``{name: docstring}`` of a module's constants: each string literal right after a module-level assignment."""
    body = ast.parse(path.read_text(encoding="utf-8")).body
    docs = {}
    for statement, following in itertools.pairwise(body):
        targets = statement.targets if isinstance(statement, ast.Assign) else [getattr(statement, "target", None)]
        if (
            isinstance(statement, ast.Assign | ast.AnnAssign)
            and len(targets) == 1
            and isinstance(targets[0], ast.Name)
            and isinstance(following, ast.Expr)
            and isinstance(following.value, ast.Constant)
            and isinstance(following.value.value, str)
        ):
            docs[targets[0].id] = inspect.cleandoc(following.value.value)
    return docs


@functools.cache
def reexported_constants() -> dict[str, tuple[Any, str]]:
    """``{"pendpaper.nonlinear.MAX_STEP": (value, docstring)}``: what namespace packages take from private modules."""
    found = {}
    for public, namespace in public_namespaces().items():
        if public == PACKAGE or not hasattr(namespace, "__path__"):  # a plain module: autodoc reads its source
            continue
        exported = {name: getattr(namespace, name) for name in getattr(namespace, "__all__", ())}
        for info in pkgutil.walk_packages(namespace.__path__, namespace.__name__ + "."):
            if not PRIVATE.fullmatch(info.name.rsplit(".", 1)[-1]):
                continue
            module = importlib.import_module(info.name)
            for name, doc in attribute_docstrings(Path(module.__file__)).items():
                if name in exported and exported[name] is getattr(module, name, None):
                    found[f"{public}.{name}"] = (exported[name], doc)
    return found


def skip_namedtuple_fields(app: Sphinx, what: str, name: str, obj: Any, skip: bool, options: Any) -> bool | None:
    """Skip the generated field accessors of a NamedTuple."""
    if NAMEDTUPLE_FIELD.fullmatch((getattr(obj, "__doc__", None) or "").strip()):
        return True
    return None


def constant_docstring(app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]) -> None:
    """The docstring of a re-exported constant, in place of its type's."""
    if what == "data" and name in reexported_constants():
        lines[:] = reexported_constants()[name][1].splitlines()


def check_constants(app: Sphinx, env: BuildEnvironment) -> None:
    """Warn about a documented re-exported constant that the API page does not document."""
    documented = {name for name, *_ in env.get_domain("py").get_objects()}
    if not any(name.startswith(PACKAGE + ".") for name in documented):  # a build without the API page
        return
    for name in sorted(set(reexported_constants()) - documented):
        logger.warning("api_refs: %s has a docstring but no entry in the API page (add `.. autodata:: %s`)", name, name)


def setup(app: Sphinx) -> dict[str, Any]:
    app.setup_extension("numpydoc")
    app.connect("config-inited", add_package_aliases, priority=400)  # numpydoc's update_config runs at 500
    app.connect("autodoc-skip-member", skip_namedtuple_fields)
    app.connect("autodoc-process-docstring", constant_docstring, priority=400)  # before numpydoc's (500)
    app.connect("env-check-consistency", check_constants)
    return {"version": "2.0", "parallel_read_safe": True, "parallel_write_safe": True}
