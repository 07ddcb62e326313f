"""Figures that read on a phone (project issue 20, item 4).

A 390 px phone gives the book's text column, and so each figure, 342 CSS px.  A
figure whose saved PNG is ``W`` inches wide shows a ``p``-point font at
``p / 72 * 342 / W`` px there; every text of every figure must come to at least
9 px.  Every frequency axis in rad/s has a twin in Hz, ``f = omega / (2 pi)``.  In
the notebooks, every image has alt text that describes it and every figure
caption names its units; the paper's symbols are written in math.
"""

from __future__ import annotations

import io
import re
from pathlib import Path

import matplotlib
import nbformat
import numpy as np
import pytest
from matplotlib.text import Text
from PIL import Image

from pendpaper import figures
from pendpaper.figures.style import new_figure, notebook_setup, paper_style, readable

matplotlib.use("agg")

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
PHONE_PX = 342  # CSS px of the text column on a 390 px phone
LEAST_PX = 9.0
DPI = 150  # the notebooks' PNGs (style.notebook_setup)
DRAWINGS = {"paper-fig-06", "paper-fig-07"}  # Figs. 6-7: links added to a chain, no quantity drawn
UNIT = r"(?:rad/s|Hz|kg|m|s|N\s?m/rad|N/m|degrees?|%|m/N|m/rad|dimensionless|rad)"
UNITS = re.compile(r"\((?:[^()]*?[,;]\s*|)" + UNIT + r"\s*(?:,|;|\band\b|\bor\b|\))")
"""A unit as a caption gives it: in parentheses after the quantity, alone or first after a comma, ``(rad/s)``,
``(dimensionless, log scale)``, ``(m and rad)``; not a lone letter of the text."""


def saved_width_in(fig) -> float:
    """The width of ``fig`` saved as the notebooks save it (PNG, tight box), inches, from the PNG's pixels.

    Saving draws the figure: its tick labels and the Hz twins' limits exist from here on.
    """
    buffer = io.BytesIO()
    with paper_style():  # as the notebooks (notebook_setup) and the command line save it
        fig.savefig(buffer, format="png", dpi=DPI, bbox_inches="tight")
    buffer.seek(0)
    return Image.open(buffer).size[0] / DPI


def text_px(fig, width: float) -> list[tuple[str, float]]:
    """Every shown text of ``fig`` (drawn, saved ``width`` inches wide) and its height on the phone, CSS px (font
    size in pt / 72 * px per inch)."""
    hidden = {id(t) for ax in fig.axes if not ax.axison for t in ax.xaxis.findobj(Text) + ax.yaxis.findobj(Text)}
    return [(t.get_text(), t.get_fontsize() / 72 * PHONE_PX / width) for t in fig.findobj(Text)
            if t.get_visible() and t.get_text().strip() and id(t) not in hidden]


def hz_twins(ax) -> list:
    return [child for child in ax.child_axes if "Hz" in (child.get_ylabel() + child.get_xlabel())]


@pytest.mark.slow
@pytest.mark.parametrize("number", range(1, 51), ids=lambda n: f"fig{n:02d}")
def test_every_text_reads_on_a_phone_and_every_frequency_axis_has_a_hz_twin(number):
    """Each paper figure, drawn and saved once as the notebooks save it: every text at least 9 px at the phone's
    width, and every axis in rad/s with its twin in Hz over the same range divided by 2 pi."""
    with paper_style():
        fig = figures.figure(number)
    width = saved_width_in(fig)
    small = [(text, round(px, 2)) for text, px in text_px(fig, width) if px < LEAST_PX]
    assert not small, f"Fig. {number}: text under {LEAST_PX} px at {PHONE_PX} px width: {small}"
    assert width <= 9.0 / 72 * PHONE_PX / LEAST_PX  # 4.75 in: a 9 pt font reads at 9 px
    frequency_axes = [ax for ax in fig.axes if "rad/s" in ax.get_ylabel()]
    if number >= 8:  # the data figures plot frequencies; the schematics draw chains
        assert frequency_axes, f"Fig. {number} has no frequency axis"
    for ax in frequency_axes:
        (twin,) = hz_twins(ax)
        # the twin's range is the axis's divided by 2 pi, wherever the axis ends
        np.testing.assert_allclose(twin.get_ylim(), np.array(ax.get_ylim()) / (2 * np.pi), rtol=1e-12)


def test_readable_enlarges_small_text_and_twins_rad_s_axes():
    fig, (ax,) = new_figure()
    ax.plot([0.0, 1.0], [2.0, 8.0])
    ax.set_xlabel("time (s)")
    ax.set_ylabel(r"$\omega$ (rad/s)")
    note = ax.text(0.5, 0.5, "a note", fontsize=6)
    readable(fig)
    assert note.get_fontsize() == 9.0
    assert len(hz_twins(ax)) == 1 and not [c for c in ax.child_axes if "Hz" in c.get_xlabel()]
    readable(fig)  # a second pass adds no second twin
    assert len(hz_twins(ax)) == 1
    fig.draw_without_rendering()
    np.testing.assert_allclose(hz_twins(ax)[0].get_ylim(), np.array(ax.get_ylim()) / (2 * np.pi), rtol=1e-12)


def test_notebook_setup_shows_figures_readable():
    """In IPython the figure a cell shows passes through :func:`readable` (the chapters' own figures)."""
    from IPython.testing.globalipapp import get_ipython

    shell = get_ipython()
    with matplotlib.rc_context():  # notebook_setup sets the book's rc: restored after
        notebook_setup()
        fig, (ax,) = new_figure()
        ax.set_ylabel("angular frequency (rad/s)")
        ax.text(0.1, 0.1, "tiny", fontsize=5)
        show = shell.display_formatter.formatters["image/png"].lookup_by_type(type(fig))
        assert show(fig)  # the PNG, base64
    assert hz_twins(ax) and min(t.get_fontsize() for t in fig.findobj(Text) if t.get_text()) >= 9.0


# -- the notebooks ------------------------------------------------------------------------------------------------

def image_cells():
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for index, cell in enumerate(nb.cells):
            outputs = [o for o in cell.get("outputs", []) if any(k.startswith("image/") for k in o.get("data", {}))]
            if cell.cell_type == "code" and outputs:
                yield pytest.param(cell, outputs, id=f"{path.stem}-{index}")


@pytest.mark.parametrize(("cell", "outputs"), list(image_cells()))
def test_every_image_has_a_descriptive_alt_and_reads_on_a_phone(cell, outputs):
    alt = cell.metadata.get("mystnb", {}).get("image", {}).get("alt", "")
    assert len(alt.split()) >= 12, f"alt text too short to describe the figure: {alt!r}"
    assert not re.search(r"\.(png|svg|jpe?g)\b|[0-9a-f]{32}|^(\.\./|/|_images)", alt), f"alt text is a path: {alt!r}"
    for output in outputs:
        png = output["data"].get("image/png")
        if png:  # every text is >= 9 pt (readable()), so the PNG's width decides the px on the phone
            import base64

            width_in = Image.open(io.BytesIO(base64.b64decode(png))).size[0] / DPI
            assert 9.0 / 72 * PHONE_PX / width_in >= LEAST_PX, f"a {width_in:.2f} in wide figure: 9 pt under 9 px"


def captioned_quantities() -> list[tuple[object, object]]:
    """The image cells with a caption, but for the drawings of chains (which show no quantity, so no unit)."""
    out = []
    for param in image_cells():
        figure = param.values[0].metadata.get("mystnb", {}).get("figure", {})
        if figure.get("caption") is not None and figure.get("name") not in DRAWINGS:
            out.append(param)
    return out


def test_only_the_drawings_are_left_out_of_the_unit_check():
    names = {p.values[0].metadata.get("mystnb", {}).get("figure", {}).get("name") for p in image_cells()}
    assert DRAWINGS <= names  # the exemption names real figures


@pytest.mark.parametrize(("caption", "names_a_unit"), [
    ("Frequency (rad/s) against the mass (kg).", True), ("The error (dimensionless, log scale).", True),
    ("Angles (degrees), first 6 periods.", True), ("Share of the energy (%).", True),
    ("The mode m of a chain.", False), ("Every mode, 5 % of them (the mode s).", False), ("A chain (m_1).", False),
    ("Lengths in m and times in s.", False),
])
def test_the_unit_rule_reads_units_not_letters(caption, names_a_unit):
    assert bool(UNITS.search(caption)) is names_a_unit


@pytest.mark.parametrize(("cell", "outputs"), captioned_quantities())
def test_every_caption_names_its_units(cell, outputs):
    caption = cell.metadata["mystnb"]["figure"]["caption"]
    assert UNITS.search(caption), f"caption names no unit: {caption!r}"


def test_the_paper_figures_carry_the_packages_captions():
    """Each notebook cell ``paper-fig-NN`` is captioned and alt-texted by :class:`~pendpaper.figures.FigureSpec`."""
    specs = {spec.label: spec for spec in figures.FIGURES.values()}
    seen = set()
    for path in NOTEBOOKS:
        for cell in nbformat.read(path, as_version=4).cells:
            meta = cell.metadata.get("mystnb", {})
            label = meta.get("figure", {}).get("name", "")
            if label in specs:
                seen.add(label)
                assert meta["figure"]["caption"].startswith(specs[label].plotted), label
                assert meta["image"]["alt"] == specs[label].alt, label
    assert seen == set(specs)


@pytest.mark.parametrize("number", range(8, 51))
def test_a_data_figure_caption_says_what_is_plotted_against_what(number):
    spec = figures.FIGURES[f"fig{number:02d}"]
    assert "rad/s" in spec.plotted and "Hz" in spec.plotted and " against " in spec.plotted
    study = figures.figure_data(number).study
    unit = {"mass": "(kg)", "cart_mass": "(kg)", "mass_scale": "(kg)", "length": "(m)",
            "stiffness": "(N m/rad)"}.get(study.parameter, "$n$")
    assert unit in spec.plotted
    assert "rad/s" in spec.alt and "Hz" in spec.alt


PLAIN_SYMBOL = re.compile(r"(?<![\w$\\{])(?:m|l|kr|k_r|k_\{r)_?\{?\d+\}?(?![\w}])")


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_the_papers_symbols_are_math_in_the_prose(path):
    """No ``m_1``, ``m1``, ``kr1``, ``l_3`` outside math and code in the prose or the captions."""
    texts = []
    for cell in nbformat.read(path, as_version=4).cells:
        if cell.cell_type == "markdown":
            texts.append(cell.source)
        texts.append(cell.metadata.get("mystnb", {}).get("figure", {}).get("caption", ""))
    for text in texts:
        text = re.sub(r"\$\$.*?\$\$|\$[^$]*\$|`[^`]*`|^\(.*\)=$", "", text, flags=re.S | re.M)
        assert not PLAIN_SYMBOL.findall(text), f"{path.name}: {PLAIN_SYMBOL.findall(text)} outside math in {text!r}"
