"""Sphinx extension: every image of the book is a link to its full-resolution file.

On a phone a figure is shrunk to the width of the text (about 340 px) and cannot be
zoomed inside the page; a tap on it should open the image file itself.  Sphinx links an
image to its file only when the image is scaled (``html_scaled_image_link``: a
``width``, ``height`` or ``scale`` option), and the notebooks' output images never are.

A post-transform (HTML builders only) wraps each image that is not already inside a
link in an ``image_link`` node, a :class:`docutils.nodes.reference` (so Sphinx's own
scaled-image link does not wrap it a second time).  The node's HTML visitor writes
``<a class="reference internal image-reference" href="...">`` with the URI the image is
written under -- the builder's ``images`` table, filled when the document is written,
after post-transforms, and which the HTML translator itself uses for the ``src`` of the
``<img>`` -- so the link opens exactly the file that ``src`` shows: for a notebook's
output, the PNG that MyST-NB stored and Sphinx copied to ``_build/html/_images/``.
Works without JavaScript.  Remote images (``http...``, ``data:``) are left alone.
"""

from __future__ import annotations

import posixpath
import urllib.parse
from typing import Any

from docutils import nodes
from sphinx.application import Sphinx
from sphinx.transforms.post_transforms import SphinxPostTransform
from sphinx.writers.html5 import HTML5Translator


class image_link(nodes.reference):  # docutils names node classes in lower case
    """A link around an image, to the image's own file (its href is known only when writing)."""


class LinkImagesToTheirFiles(SphinxPostTransform):
    """Wrap each local image that is not inside a link in an :class:`image_link`."""

    default_priority = 900  # after the references are resolved
    formats = ("html",)

    def run(self, **kwargs: Any) -> None:
        for image in list(self.document.findall(nodes.image)):
            uri = image.get("uri", "")
            if isinstance(image.parent, nodes.reference) or "://" in uri or uri.startswith("data:"):
                continue
            link = image_link("", "", internal=True, classes=["image-reference"])
            image.replace_self(link)
            link.append(image)


def visit_image_link(self: HTML5Translator, node: image_link) -> None:
    uri = node[0]["uri"]  # the image's source path; the HTML translator rewrites it in visit_image, later
    if uri in self.builder.images:
        href = posixpath.join(self.builder.imgpath, urllib.parse.quote(self.builder.images[uri]))
    else:
        href = uri
    self.body.append(self.starttag(node, "a", "", href=href, CLASS="reference internal"))


def depart_image_link(self: HTML5Translator, node: image_link) -> None:
    self.body.append("</a>")


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_node(image_link, html=(visit_image_link, depart_image_link))
    app.add_post_transform(LinkImagesToTheirFiles)
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
