"""Sphinx extension for the API chapter: numpy-style docstrings, strictly cross-referenced.

* A bare name in a docstring type (``chain : Chain``, ``list of Reproduction``) is
  written relative to the docstring's own module; when the class lives in another
  module of the package, it resolves to the one ``pendpaper`` object of that name.
* A name the package re-exports (``pendpaper.Chain``, ``pendpaper.symbolic.chain_symbols``)
  resolves to where it is defined (``pendpaper.chain.Chain``), found by importing it.
  Ambiguous or unknown names stay unresolved, so ``-n`` still reports them.
* The ``Alias for field number N`` members that ``typing.NamedTuple`` generates are
  skipped: the class docstring's *Attributes* section documents the fields.
* The docstring of a constant, attribute or property is prose: napoleon would read a
  first line ``Bob masses swept, kg: 1-10 kg`` as Google style's ``type: description``
  (numpydoc has no such form), so napoleon is not applied to them.
"""

from __future__ import annotations

import importlib
import re
from typing import Any

from docutils import nodes
from sphinx.addnodes import pending_xref
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment
from sphinx.ext import napoleon
from sphinx.util.nodes import make_refnode

PACKAGE = "pendpaper."
NAMEDTUPLE_FIELD = re.compile(r"Alias for field number \d+")
IDENTIFIER = re.compile(r"[A-Za-z_]\w*")


def defined_name(target: str) -> str | None:
    """``pendpaper.Chain`` -> ``pendpaper.chain.Chain``: where a re-exported object is defined."""
    parts = target.split(".")
    for cut in range(len(parts) - 1, 0, -1):
        try:
            module = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        obj = getattr(module, parts[cut], None)
        home, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
        if home is None or qualname is None:
            return None
        return ".".join([home, qualname, *parts[cut + 1 :]])
    return None


def resolve_package_name(
    app: Sphinx, env: BuildEnvironment, node: pending_xref, contnode: nodes.TextElement
) -> nodes.reference | None:
    """Resolve a bare ``Name`` or a re-exported ``pendpaper...name`` to its one documented object."""
    target = node.get("reftarget", "")
    if node.get("refdomain") != "py":
        return None
    objects = env.get_domain("py").objects
    if IDENTIFIER.fullmatch(target):
        found = [name for name in objects if name.startswith(PACKAGE) and name.rsplit(".", 1)[-1] == target]
    elif target.startswith(PACKAGE):
        found = [name for name in [defined_name(target)] if name in objects]
    else:
        return None
    if len(found) != 1:
        return None
    entry = objects[found[0]]
    return make_refnode(app.builder, node["refdoc"], entry.docname, entry.node_id, contnode, found[0])


def numpy_docstring(app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]) -> None:
    """Napoleon, except on the prose docstrings of constants, attributes and properties."""
    if what not in ("data", "attribute", "property"):
        napoleon._process_docstring(app, what, name, obj, options, lines)


def replace_napoleon(app: Sphinx) -> None:
    listeners = app.events.listeners["autodoc-process-docstring"]
    for listener in [item for item in listeners if item.handler is napoleon._process_docstring]:
        app.disconnect(listener.id)
        app.connect("autodoc-process-docstring", numpy_docstring, priority=listener.priority)


def skip_namedtuple_fields(app: Sphinx, what: str, name: str, obj: Any, skip: bool, options: Any) -> bool | None:
    """Skip the generated field accessors of a NamedTuple."""
    if NAMEDTUPLE_FIELD.fullmatch((getattr(obj, "__doc__", None) or "").strip()):
        return True
    return None


def setup(app: Sphinx) -> dict[str, Any]:
    app.setup_extension("sphinx.ext.napoleon")
    app.connect("builder-inited", replace_napoleon)
    app.connect("missing-reference", resolve_package_name)
    app.connect("autodoc-skip-member", skip_namedtuple_fields)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
