"""Sphinx extension: each paper figure's data beside it, and a gallery of all fifty.

* **Data (CSV).**  Every figure labelled ``paper-fig-NN`` whose NN is a data figure
  (8-50) gets ``data/figNN.csv`` in the HTML output -- the numbers it plots, from
  :func:`pendpaper.figures.write_figure_data` -- and a "Data (CSV)" link at the end
  of its caption.
* **Gallery.**  The directive ``paper-gallery`` (one page, ``book/gallery.md``)
  becomes a grid of every paper figure as a thumbnail, each linking to its place
  in the book, with its status: "reproduced", or the errata that concern it
  (:mod:`pendpaper.figures.status`), each linking to where the book shows the
  evidence.  The thumbnails are the images the book's pages already show (the
  image under each ``paper-fig-NN`` figure, as read), so nothing is drawn twice.

Both happen at ``doctree-resolved``, when every page has been read; the gallery
warns (an error under ``-W``) if a paper figure is missing from the book.  Only
public Sphinx and docutils APIs are used, and nothing is loaded from outside the
book.
"""

from __future__ import annotations

import copy
import posixpath
import re
from pathlib import Path
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

logger = logging.getLogger(__name__)

PAPER_FIGURE = re.compile(r"paper-fig-(\d\d)")
DATA_DIR = "data"
STYLE = """<style>
.paper-gallery { display: grid; grid-template-columns: repeat(auto-fill, minmax(11rem, 1fr)); gap: 1.2rem 1rem; }
.paper-gallery-item { display: flex; flex-direction: column; }
.paper-gallery-item img { width: 100%; height: 8.5rem; object-fit: contain; border: 1px solid #ddd;
  border-radius: 4px; background: #fff; }
.paper-gallery-item p { margin: 0.3rem 0 0; font-size: 0.8rem; line-height: 1.3; }
.paper-gallery-status { color: #555; }
</style>"""


class paper_gallery(nodes.General, nodes.Element):  # docutils node classes are lower case
    """Where the gallery goes; replaced at ``doctree-resolved``."""


class PaperGallery(SphinxDirective):
    """``{paper-gallery}``: the grid of the paper's fifty figures."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        return [paper_gallery()]


def _uri(app: Sphinx, docname: str, target: str) -> str:
    """``target`` (a path in the output) relative to the page of ``docname``."""
    page = app.builder.get_target_uri(docname)
    return posixpath.relpath(target, posixpath.dirname(page) or ".")


def _figure_number(figure: nodes.figure) -> int | None:
    for node_id in figure["ids"]:
        match = PAPER_FIGURE.fullmatch(node_id)
        if match:
            return int(match.group(1))
    return None


def add_data_links(app: Sphinx, doctree: nodes.document, docname: str) -> None:
    """Write ``data/figNN.csv`` for each data figure of the page and link it from the caption."""
    if app.builder.format != "html":
        return
    from pendpaper.figures import write_figure_data
    from pendpaper.figures.studies import STUDIES

    for figure in doctree.findall(nodes.figure):
        number = _figure_number(figure)
        key = None if number is None else f"fig{number:02d}"
        if key not in STUDIES:
            continue
        folder = Path(app.outdir, DATA_DIR)
        folder.mkdir(parents=True, exist_ok=True)
        write_figure_data(key, folder / f"{key}.csv")
        captions = [child for child in figure.children if isinstance(child, nodes.caption)]
        if not captions:
            captions = [nodes.caption()]
            figure += captions[0]
        link = nodes.reference("", "Data (CSV)", refuri=_uri(app, docname, f"{DATA_DIR}/{key}.csv"),
                               classes=["paper-figure-data"])
        captions[0] += [nodes.Text(" "), link]


def _thumbnail(app: Sphinx, docname: str, label: str, cache: dict[str, nodes.document]) -> nodes.image | None:
    """A copy of the first image under the figure ``label`` of page ``docname``, as read."""
    if docname not in cache:
        cache[docname] = app.env.get_doctree(docname)
    for figure in cache[docname].findall(nodes.figure):
        if label in figure["ids"]:
            for image in figure.findall(nodes.image):
                thumb = copy.deepcopy(image)
                for attribute in ("width", "height", "scale", "align"):
                    thumb.attributes.pop(attribute, None)
                thumb["classes"] = ["paper-gallery-thumb"]
                return thumb
    return None


def _link(app: Sphinx, fromdoc: str, label: str, text: str) -> nodes.Node:
    """A reference to the std label ``label`` reading ``text``, or the bare text if the book has no such label."""
    std = app.env.get_domain("std")
    found = std.labels.get(label) or std.anonlabels.get(label)  # a target before a paragraph is anonymous
    if found is None:
        return nodes.Text(text)
    docname, node_id = found[:2]
    return nodes.reference("", text, internal=True,
                           refuri=app.builder.get_relative_uri(fromdoc, docname) + "#" + node_id)


def build_gallery(app: Sphinx, doctree: nodes.document, docname: str) -> None:
    """Replace each ``paper-gallery`` placeholder of the page by the grid of figures."""
    placeholders = list(doctree.findall(paper_gallery))
    if not placeholders:
        return
    from pendpaper.figures import FIGURES
    from pendpaper.figures.status import general_errata, statuses

    states = statuses()
    cache: dict[str, nodes.document] = {}
    grid = nodes.container(classes=["paper-gallery"])
    for key in app.config.paper_gallery_figures or FIGURES:
        spec = FIGURES[key]
        found = app.env.get_domain("std").labels.get(spec.label)
        thumb = None if found is None else _thumbnail(app, found[0], found[1], cache)
        if thumb is None:
            logger.warning("paper_gallery: the book has no figure %s with an image", spec.label, location=docname)
            continue
        thumb["alt"] = f"Fig. {spec.number}: {spec.title}"
        target = app.builder.get_relative_uri(docname, found[0]) + "#" + found[1]
        item = nodes.container(classes=["paper-gallery-item"])
        item += nodes.reference("", "", thumb, refuri=target, internal=True)
        caption = nodes.paragraph()
        caption += nodes.reference("", "", nodes.strong(text=f"Fig. {spec.number}"),
                                   refuri=target, internal=True)
        status = nodes.inline(classes=["paper-gallery-status"])
        state = states[spec.number]
        if state.reproduced:
            status += nodes.Text("reproduced")
        else:
            status += nodes.Text("erratum: " if len(state.errata) == 1 else "errata: ")
            for i, erratum in enumerate(state.errata):
                status += [nodes.Text(", ")] * (i > 0) + [_link(app, docname, erratum.label, erratum.id)]
        caption += [nodes.Text(" — "), status]
        item += caption
        grid += item
    note = nodes.paragraph()
    general = general_errata()
    if general:
        note += nodes.Text("Not listed against each figure, as it concerns every data figure (8-50): ")
        for i, erratum in enumerate(general):
            note += [nodes.Text(", ")] * (i > 0) + [_link(app, docname, erratum.label, erratum.id)]
        note += nodes.Text(".")
    content: list[nodes.Node] = [nodes.raw("", STYLE, format="html"), grid]
    if general:
        content.append(note)
    for placeholder in placeholders:
        placeholder.replace_self(copy.deepcopy(content))


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_config_value("paper_gallery_figures", [], "env", list)  # the figure ids shown; default: all fifty
    app.add_node(paper_gallery)
    app.add_directive("paper-gallery", PaperGallery)
    app.connect("doctree-resolved", add_data_links)
    app.connect("doctree-resolved", build_gallery)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
