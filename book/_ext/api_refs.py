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
  its public home (the namespace that exports it, :func:`public_homes`:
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
* **A summary table per namespace** (``.. api-summary:: pendpaper.model``, in an
  ``eval-rst`` block of each API page): every name of the namespace's ``__all__``, in
  that order, a link to its entry beside the first paragraph of its docstring (numpy's
  one-line summary; for a constant, its attribute docstring, read as above).  Built
  from ``__all__`` at build time, so a new name appears without an edit; a name with no
  summary is a warning.  (Sphinx's autosummary would need generated stub pages or a
  second entry per name; the entries here are the page's own autodoc ones.)
* **The package's re-exports as targets.**  ``:class:`pendpaper.Chain``` resolves to the entry
  of ``pendpaper.model.Chain`` (``missing-reference``): every name is documented once, in
  its namespace, and the top-level name a reader types still links; so does a type hint's private path
  (``pendpaper.model._chain.Chain``: a class keeps the module that defines it).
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

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.application import Sphinx
from sphinx.config import Config
from sphinx.environment import BuildEnvironment
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

logger = logging.getLogger(__name__)

PACKAGE = "pendpaper"
NAMEDTUPLE_FIELD = re.compile(r"Alias for field number \d+")
FIGURE = re.compile(r"fig\d\d")  # the paper's figures, documented in the modules that draw them
PRIVATE = re.compile(r"_[a-z]\w*")  # the implementation modules of a namespace package (not __main__)


def public_namespaces() -> dict[str, Any]:
    """The package's public namespaces by name: the package, and the modules ``pendpaper.__all__`` names."""
    package = importlib.import_module(PACKAGE)
    namespaces = {PACKAGE: package}
    for name in package.__all__:
        obj = getattr(package, name)  # imports the lazy ones (figures, symbolic)
        if isinstance(obj, ModuleType):
            namespaces[f"{PACKAGE}.{name}"] = obj
    return namespaces


@functools.cache
def public_homes() -> dict[int, str]:
    """``{id(obj): "pendpaper.model.Chain", ...}``: where each exported class and function is documented.

    That is the namespace that exports it (a class keeps the private module that defines it, so that
    ``inspect.getsource`` finds it; its entry is under the namespace's name): the first namespace page that lists
    it, the package itself only for what no namespace exports (``pendpaper.Report``).
    """
    homes: dict[int, str] = {}
    namespaces = public_namespaces()
    for public, module in [*((k, v) for k, v in namespaces.items() if k != PACKAGE), (PACKAGE, namespaces[PACKAGE])]:
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if isinstance(obj, type) or inspect.isroutine(inspect.unwrap(obj)):
                defined = getattr(obj, "__module__", "") or ""
                if FIGURE.fullmatch(name) and defined.startswith(public + "."):  # figNN: in the module drawing it
                    homes.setdefault(id(obj), f"{defined}.{obj.__qualname__}")
                else:
                    homes.setdefault(id(obj), f"{public}.{name}")
    return homes


def package_aliases() -> dict[str, str]:
    """``{"Chain": "pendpaper.model.Chain", ...}``: each exported class of the package, by its bare name."""
    homes: dict[str, set[str]] = {}
    for module in public_namespaces().values():
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if isinstance(obj, type) and id(obj) in public_homes():
                homes.setdefault(name, set()).add(public_homes()[id(obj)])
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
    """``{name: docstring}`` of a module's constants: each string literal right after a module-level assignment
    (or assigned to the name's ``__doc__``)."""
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
        if (  # ``Pivot.__doc__ = """..."""``: a type alias's docstring, set on it
            isinstance(statement, ast.Assign)
            and len(statement.targets) == 1
            and isinstance(target := statement.targets[0], ast.Attribute)
            and target.attr == "__doc__"
            and isinstance(target.value, ast.Name)
            and isinstance(statement.value, ast.Constant)
            and isinstance(statement.value.value, str)
        ):
            docs[target.value.id] = inspect.cleandoc(statement.value.value)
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


SENTENCE_END = re.compile(r"(?<=[a-z0-9)`][.])\s+(?=[A-Z])")
RELATIVE_REF = re.compile(r"(:py)?:(func|class|meth|data|attr|mod|obj|exc|const):`(?![~!])([A-Za-z_][\w.]*)`")
ABSOLUTE = {PACKAGE, "numpy", "np", "scipy", "matplotlib", "sympy", "mpmath", "typing", "collections", "pathlib"}


def first_sentence(doc: str | None, context: str = "") -> str:
    """A docstring's summary on one line: the first sentence of its first paragraph.

    A cross-reference relative to the docstring's module (``:func:`modes```) is made absolute
    (``:func:`~pendpaper.modal.modes```): the table is not in that module's context.
    """
    paragraph = " ".join(inspect.cleandoc(doc or "").split("\n\n", 1)[0].split())
    sentence = SENTENCE_END.split(paragraph, maxsplit=1)[0]

    def absolute(match: re.Match) -> str:
        role, target = match.group(2), match.group(3)
        if not context or target.split(".", 1)[0] in ABSOLUTE:
            return match.group(0)
        return f":py:{role}:`~{context}.{target}`"

    return RELATIVE_REF.sub(absolute, sentence)


def summary_rows(namespace: str) -> list[tuple[str, str, str]]:
    """``(role, target, summary)`` for each name of a public namespace's ``__all__``, in its order.

    A class or function links to where it is documented: the module that defines it when that is the namespace or
    one of its modules (``pendpaper.figures.fig28`` is documented in ``pendpaper.figures.translation``, the
    package's ``Chain`` in ``pendpaper.model``), else the namespace (``pendpaper.claims.evaluate``, whose
    ``functools.cache`` wrapper keeps its defining module's name); a module links to itself, anything else (a
    constant, a type alias) to the namespace's own name.
    """
    module = importlib.import_module(namespace)
    rows = []
    for name in module.__all__:
        obj = getattr(module, name)
        home = getattr(obj, "__module__", None) or ""
        if isinstance(obj, ModuleType):
            rows.append(("mod", f"{namespace}.{name}", first_sentence(obj.__doc__)))
        elif (isinstance(obj, type) or inspect.isroutine(inspect.unwrap(obj))) and home.startswith(namespace + ".") \
                and "._" not in home and id(obj) not in public_homes():  # a figNN: in the public module drawing it
            rows.append(("obj", f"{home}.{obj.__qualname__}", first_sentence(obj.__doc__, home)))
        elif isinstance(obj, type) or inspect.isroutine(inspect.unwrap(obj)):
            target = public_homes().get(id(obj), f"{namespace}.{name}")
            rows.append(("obj", target, first_sentence(obj.__doc__, target.rsplit(".", 1)[0])))
        else:  # a constant or type alias, documented where a namespace exports it (the package's Pivot: model's)
            home = next((ns for ns, m in public_namespaces().items() if ns != PACKAGE
                         and getattr(m, name, None) is obj and name in m.__all__), namespace)
            doc = constant_docstrings(home).get(name)
            rows.append(("obj", f"{home}.{name}", first_sentence(doc, home)))
    return rows


@functools.cache
def constant_docstrings(namespace: str) -> dict[str, str]:
    """The attribute docstrings of a namespace's exported constants, from whichever of its modules assigns them."""
    module = importlib.import_module(namespace)
    sources = [module]
    if hasattr(module, "__path__"):
        sources += [importlib.import_module(info.name)
                    for info in pkgutil.walk_packages(module.__path__, module.__name__ + ".")
                    if PRIVATE.fullmatch(info.name.rsplit(".", 1)[-1])]
    docs = {}
    for source in sources:
        for name, doc in attribute_docstrings(Path(source.__file__)).items():
            if name in module.__all__ and getattr(source, name, None) is getattr(module, name):
                docs.setdefault(name, doc)
    return docs


class ApiSummary(SphinxDirective):
    """``.. api-summary:: pendpaper.model``: a table of the namespace's ``__all__``, each name with its summary."""

    required_arguments = 1
    has_content = False

    def run(self) -> list[nodes.Node]:
        namespace = self.arguments[0]
        lines = [".. list-table::", "   :header-rows: 1", "   :widths: 30 70", "   :class: api-summary", "",
                 "   * - Name", "     - Summary"]
        for role, target, summary in summary_rows(namespace):
            if not summary:
                logger.warning("api_refs: %s has no docstring summary", target, location=self.get_location())
            lines += [f"   * - :py:{role}:`~{target}`", f"     - {summary or ' '}"]
        container = nodes.container(classes=["api-summary"])
        self.state.nested_parse(StringList(lines, source=self.get_source_info()[0]), self.content_offset, container)
        self.env.note_dependency(importlib.import_module(namespace).__file__)
        return container.children


def located(target: str) -> Any:
    """The object a dotted name under the package names (``pendpaper.model._chain.Chain``), or None."""
    parts = target.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj: Any = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        for attr in parts[cut:]:
            obj = getattr(obj, attr, None)
        return obj
    return None


def private_object(target: str) -> Any:
    """The object ``pendpaper.<namespace>.<name>`` names in one of the namespace's private modules (a name that
    is not public: ``pendpaper.modal.reduced`` is ``pendpaper.modal._units.reduced``), or None."""
    namespace, _, name = target.rpartition(".")
    try:
        module = importlib.import_module(namespace)
    except ImportError:
        return None
    for info in pkgutil.iter_modules(getattr(module, "__path__", [])):
        if PRIVATE.fullmatch(info.name):
            found = getattr(importlib.import_module(f"{namespace}.{info.name}"), name, None)
            if found is not None:
                return found
    return None


def package_alias(app: Sphinx, env: BuildEnvironment, node: Any, contnode: nodes.Element) -> nodes.Element | None:
    """Resolve a reference to an object of the package that has no entry under the name written.

    A name the package re-exports (``pendpaper.Chain``), a type hint's private path (``pendpaper.model._chain.Chain``)
    or a name relative to the docstring's module resolve to the object's entry (``pendpaper.model.Chain``).  An
    object that exists but is private (``pendpaper.modal.reduced``, a solver's tunable) is shown as code, unlinked:
    the API pages document what is public.  Anything else is left to Sphinx, which warns: a reference to nothing.
    """
    target = node.get("reftarget", "")
    if node.get("refdomain") != "py":
        return None
    module, cls = node.get("py:module"), node.get("py:class")
    candidates = [target]
    if module and not target.startswith(PACKAGE + "."):
        candidates += [f"{module}.{cls}.{target}"] * bool(cls) + [f"{module}.{target}"]
    for candidate in candidates:
        if not candidate.startswith(PACKAGE + "."):
            continue
        obj = located(candidate)
        if obj is None or (isinstance(obj, ModuleType) and obj.__name__ != candidate):
            obj = private_object(candidate)
        if obj is None:
            continue
        home = public_homes().get(id(obj))
        if home is not None and home != candidate:
            resolved = env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, node["reftype"], home,
                                                         node, contnode)
            if resolved is not None:
                return resolved
        return contnode
    return None


def setup(app: Sphinx) -> dict[str, Any]:
    app.setup_extension("numpydoc")
    app.connect("config-inited", add_package_aliases, priority=400)  # numpydoc's update_config runs at 500
    app.connect("autodoc-skip-member", skip_namedtuple_fields)
    app.connect("autodoc-process-docstring", constant_docstring, priority=400)  # before numpydoc's (500)
    app.connect("env-check-consistency", check_constants)
    app.add_directive("api-summary", ApiSummary)
    app.connect("missing-reference", package_alias)
    return {"version": "2.0", "parallel_read_safe": True, "parallel_write_safe": True}
