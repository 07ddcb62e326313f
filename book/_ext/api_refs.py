"""Sphinx extension for the API chapter: the two things numpydoc does not do for it.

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
"""

from __future__ import annotations

import importlib
import re
from typing import Any

from sphinx.application import Sphinx
from sphinx.config import Config
from sphinx.util import logging

logger = logging.getLogger(__name__)

PACKAGE = "pendpaper"
NAMEDTUPLE_FIELD = re.compile(r"Alias for field number \d+")


def public_namespaces() -> list[Any]:
    """The package's public namespaces: the modules ``pendpaper.__all__`` names, and the package itself."""
    package = importlib.import_module(PACKAGE)
    modules = [package]
    for name in package.__all__:
        obj = getattr(package, name)  # imports the lazy ones (figures, symbolic, prose)
        if type(obj) is type(package):
            modules.append(obj)
    return modules


def package_aliases() -> dict[str, str]:
    """``{"Chain": "pendpaper.model.Chain", ...}``: each exported class of the package, by its bare name."""
    homes: dict[str, set[str]] = {}
    for module in public_namespaces():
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


def skip_namedtuple_fields(app: Sphinx, what: str, name: str, obj: Any, skip: bool, options: Any) -> bool | None:
    """Skip the generated field accessors of a NamedTuple."""
    if NAMEDTUPLE_FIELD.fullmatch((getattr(obj, "__doc__", None) or "").strip()):
        return True
    return None


def setup(app: Sphinx) -> dict[str, Any]:
    app.setup_extension("numpydoc")
    app.connect("config-inited", add_package_aliases, priority=400)  # numpydoc's update_config runs at 500
    app.connect("autodoc-skip-member", skip_namedtuple_fields)
    return {"version": "2.0", "parallel_read_safe": True, "parallel_write_safe": True}
