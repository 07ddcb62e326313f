r"""Sphinx extension: the paper's figures and equations keep the paper's numbers.

A regenerated paper figure is labelled ``paper-fig-NN``; it is numbered NN ("Fig. 12"
in its caption and in every ``{numref}``).  A displayed equation that restates one of
the paper's carries a label and the paper's number as ``\tag``::

    ```{math}
    :label: eq-41
    \omega_n = \begin{bmatrix} 0 \\ 3.527 \\ 6.813 \end{bmatrix} \tag{41}
    ```

or, the same, ``$$ ... \tag{41} $$ (eq-41)``.  It is numbered (41), and ``{eq}`eq-41```
reads "(41)", on any page.  The ``\tag`` is taken out of the LaTeX, so the number is
printed once, by Sphinx, with its permalink.  (A ``\tag`` without a label is left to
MathJax: it shows, but nothing can link to it.)

The book's own labelled figures and equations continue the paper's numbering in
book order (figures from ``paper_numbers_last["figure"] + 1``, equations from
``paper_numbers_last["displaymath"] + 1``), so no number means two things.

Needs ``numfig`` and ``math_numfig`` (Jupyter Book sets both).

What of Sphinx it relies on, and why:

* The tags are kept on the environment (``env.paper_equation_tags``, by document),
  as Sphinx's own tutorial extension keeps its data: ``env-purge-doc`` drops a
  re-read document's tags and ``env-merge-info`` brings a parallel reader's tags
  into the main environment, so the extension is parallel-read safe.
* ``env.toc_fignumbers`` is not public API, and it is the one private detail used.
  Sphinx has no public way to choose a figure's or an equation's number: it numbers
  every enumerable node in ``env-get-updated`` (``TocTreeCollector``, at the default
  priority) into that mapping, and both the caption a builder writes and the text
  of every ``{numref}``/``{eq}`` are read from it.  So the numbers are rewritten
  there, in a later ``env-get-updated`` handler (priority 900), which changes all
  of them consistently; rewriting captions and references in the doctrees instead
  would have to redo what Sphinx does for each kind of reference.
* A displayed equation is a ``math_block`` node whose ``label`` and first id are
  set by Sphinx's ``math`` directive (and MyST's ``$$ ... $$ (label)``); the id is
  the key of the equation in ``env.toc_fignumbers``.
"""

from __future__ import annotations

import re
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.environment import BuildEnvironment
from sphinx.util import logging

logger = logging.getLogger(__name__)

TAG = re.compile(r"\\tag\{([^{}]+)\}")
PAPER_FIGURE = re.compile(r"paper-fig-(\d+)")
DEFAULT_LAST = {"figure": 50, "displaymath": 79}


def _tags(env: BuildEnvironment) -> dict[str, dict[str, str]]:
    if not hasattr(env, "paper_equation_tags"):
        env.paper_equation_tags = {}
    return env.paper_equation_tags


def collect_tags(app: Sphinx, doctree: nodes.document) -> None:
    """Move the ``\\tag`` of each labelled equation out of its LaTeX into the environment."""
    tags = _tags(app.env).setdefault(app.env.docname, {})
    for node in doctree.findall(nodes.math_block):
        latex = node.astext()
        found = TAG.findall(latex)
        if not found or not node.get("label"):
            continue
        if len(found) > 1:
            logger.warning("a labelled equation takes one \\tag, got %s", found, location=node)
            continue
        node.children = [nodes.Text(TAG.sub("", latex).rstrip())]
        tags[node["ids"][0]] = found[0].strip()


def purge_doc(app: Sphinx, env: BuildEnvironment, docname: str) -> None:
    _tags(env).pop(docname, None)


def merge_info(app: Sphinx, env: BuildEnvironment, docnames: list[str], other: BuildEnvironment) -> None:
    _tags(env).update({d: t for d, t in _tags(other).items() if d in docnames})


def paper_number(figtype: str, node_id: str, tags: dict[str, str]) -> str | None:
    """The paper's number of an enumerable node, or None if it is the book's own."""
    if figtype == "displaymath":
        return tags.get(node_id)
    match = PAPER_FIGURE.fullmatch(node_id)
    return str(int(match.group(1))) if match else None


def renumber(app: Sphinx, env: BuildEnvironment) -> list[str]:
    """Give paper objects their paper numbers and number the rest after the paper's last."""
    if not (env.config.numfig and env.config.math_numfig):
        logger.warning("paper_numbers needs numfig and math_numfig switched on")
        return []
    last: dict[str, Any] = {**DEFAULT_LAST, **env.config.paper_numbers_last}
    counters = dict(last)
    tags = _tags(env)
    for docname, by_type in env.toc_fignumbers.items():  # in book order
        for figtype, numbers in by_type.items():
            if figtype not in counters:
                continue
            for node_id in numbers:
                number = paper_number(figtype, node_id, tags.get(docname, {}))
                if number is None:
                    counters[figtype] += 1
                    number = str(counters[figtype])
                numbers[node_id] = (number,)
    return []


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_config_value("paper_numbers_last", {}, "env", dict)
    app.connect("doctree-read", collect_tags)
    app.connect("env-purge-doc", purge_doc)
    app.connect("env-merge-info", merge_info)
    app.connect("env-get-updated", renumber, priority=900)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True, "env_version": 1}
