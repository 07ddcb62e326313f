"""Figures 35-50 (Sect. 6.2, tilting pivot): they draw, and their curves carry the right numbers."""

from __future__ import annotations

import json
import re
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

import pendpaper as pp
import pendpaper.published
import pendpaper.sweep
from pendpaper.figures import FIGURES, tilt
from pendpaper.figures.captions import CAPTIONS

NUMBERS = range(35, 51)
BOOK = Path(__file__).resolve().parent.parent / "book"
# figure -> (n, parameter, link, highlighted modes) of the sweep figures
SWEEPS = {
    37: (3, "mass", 1, {1}), 38: (5, "mass", 2, {1, 5}), 39: (5, "mass", 4, {3, 4, 5}), 40: (3, "mass", 3, {1}),
    41: (7, "mass", 7, {1}), 42: (3, "length", 1, {3}), 43: (3, "length", 2, {2}), 44: (3, "length", 3, {2}),
    45: (9, "length", 7, {8, 9}), 46: (3, "stiffness", 1, set()), 47: (5, "stiffness", 1, set()),
    48: (5, "stiffness", 2, set()), 49: (5, "stiffness", 4, set()), 50: (5, "stiffness", 5, set()),
}


@cache
def drawn(number: int) -> Figure:
    return FIGURES[f"fig{number:02d}"].function()


def mode_lines(fig: Figure) -> dict[int, tuple[np.ndarray, np.ndarray, float]]:
    """Mode number -> (x, y, linewidth) of the curves labelled omega_k."""
    out = {}
    for line in fig.axes[0].get_lines():
        label = line.get_label()
        if label.startswith(r"$\omega_{"):
            k = int(label.removeprefix(r"$\omega_{").removesuffix("}$"))
            out[k] = (np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float), line.get_linewidth())
    return out


def marker_points(fig: Figure) -> list[tuple[float, float]]:
    return [(float(line.get_xdata()[0]), float(line.get_ydata()[0])) for line in fig.axes[0].get_lines()
            if line.get_linestyle() == "None"]


@pytest.mark.parametrize("number", NUMBERS)
def test_every_figure_is_registered_and_draws(number):
    spec = FIGURES[f"fig{number:02d}"]
    assert spec.function.__module__ == tilt.__name__
    assert spec.caption == CAPTIONS[number]
    fig = drawn(number)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    assert ax.get_ylabel() == r"angular frequency $\omega$ (rad/s)"
    assert ax.get_title()


@pytest.mark.parametrize("number", sorted(SWEEPS))
def test_sweep_curves_are_the_modes_of_the_stated_system(number):
    n, parameter, link, highlight = SWEEPS[number]
    lines = mode_lines(drawn(number))
    assert sorted(lines) == list(range(1, n + 1))
    x = lines[1][0]
    expected_range = {"mass": (1.0, 10.0), "length": (0.1, 3.0), "stiffness": (1.0, 10.0)}[parameter]
    assert (x[0], x[-1]) == pytest.approx(expected_range)
    assert 100 <= x.size <= 200
    picks = [0, x.size // 2, x.size - 1]
    omega = pp.sweep.vary(pp.Chain.uniform(n, "tilt"), parameter, x[picks], link=link)
    for k, (_, y, _) in lines.items():
        np.testing.assert_allclose(y[picks], omega[:, k - 1], rtol=1e-12)
    thick = {k for k, (_, _, width) in lines.items() if width > 2.0}  # highlighted: 2.6, others 1.6
    assert thick == highlight


@pytest.mark.parametrize("number", [35, 37, 40, 42, 46])
def test_printed_values_sit_on_the_curves(number):
    """Every printed value the registry holds for the figure is marked, at the curve it belongs to."""
    fig = drawn(number)
    marks = marker_points(fig)
    results = pp.published.reproduce(figure=number)
    assert len(marks) == len(results)
    for r in results:
        x = float(r.system["n"]) if number == 35 else r.computed if r.quantity == "parameter" else None
        if x is None:
            _, parameter, link, _ = SWEEPS[number]
            x = r.system[{"mass": "masses", "length": "lengths", "stiffness": "stiffness"}[parameter]][link - 1]
        assert (x, r.value) in [(pytest.approx(a), pytest.approx(b)) for a, b in marks]
        if r.quantity == "parameter":  # at the k_r1 that gives the printed value, which may lie beyond the sweep
            assert r.status == r.expected
            continue
        if number != 35:
            cx, cy, _ = mode_lines(fig)[r.mode]
            assert np.interp(x, cx, cy) == pytest.approx(r.computed, rel=1e-12)
        agrees = abs(r.computed - r.value) <= r.tolerance * (1 + 1e-9)
        assert agrees == (r.expected == "reproduced")


def test_fig35_and_fig36_track_the_bottom_pendulum():
    below = drawn(35).axes[0].get_lines()[0]
    above = drawn(36).axes[0].get_lines()[0]
    nb, wb = below.get_xdata(), below.get_ydata()
    na, wa = above.get_xdata(), above.get_ydata()
    assert list(nb) == list(range(2, 23)) and list(na) == list(range(2, 23))
    assert np.all(np.diff(wb) < 0) and np.all(np.diff(wa) > 0)
    assert f"{wb[0]:.5f}" == "6.27071" == f"{wa[0]:.5f}"
    assert f"{wb[-1]:.5f}" == "1.82474"
    # above: the old bottom pendulum is the last of 22, i.e. the highest mode
    assert wa[-1] == pytest.approx(pp.natural_frequencies(pp.Chain.uniform(22, "tilt"))[-1], rel=1e-12)
    assert wb[-1] == pytest.approx(pp.natural_frequencies(pp.Chain.uniform(22, "tilt"))[1], rel=1e-12)


def test_fig40_end_values_are_those_of_m3_10kg():
    lines = mode_lines(drawn(40))
    ends = [f"{lines[k][1][-1]:.4f}" for k in (1, 2, 3)]
    assert ends == ["1.8473", "10.6767", "18.3069"]


def test_fig46_ends_near_the_printed_top_and_bottom_values_but_not_the_middle_one():
    lines = mode_lines(drawn(46))
    ends = [round(lines[k][1][-1], 4) for k in (1, 2, 3)]
    assert ends == [2.1139, 5.1996, 8.8196]  # paper: 2.1134, 5.1196, 8.8198 at an unstated end of the sweep
    assert lines[2][1][-1] - 5.1196 > 0.07  # the middle value is off by far more than a digit of rounding


def test_fig43_middle_mode_first_rises():
    """The finding that contradicts "lengths up, every frequency down": omega_2 rises just above l_2 = 0.1 m."""
    _, y, _ = mode_lines(drawn(43))[2]
    assert y[1] > y[0] + 1e-5
    assert np.argmax(y) in (1, 2)
    assert y[-1] < y[0]


def test_fig45_decrease_is_passed_on_from_mode_9_to_mode_8():
    lines = mode_lines(drawn(45))
    x, w8, _ = lines[8]
    _, w9, _ = lines[9]
    gap = w9 - w8
    i = int(np.argmin(gap))
    assert 0.2 < x[i] < 0.6  # the modes come closest there (avoided crossing)
    assert w9[0] - w9[i] > 10 and w9[i] - w9[-1] < 0.1  # bottom mode: steep fall, then flat
    assert w8[i] - w8[-1] > 2  # the fall continues on mode 8


def test_notebook_quotes_every_caption_and_labels_every_figure():
    nb = json.loads((BOOK / "06-2-tilting-pivot.ipynb").read_text(encoding="utf-8"))
    markdown = "".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    # the quotes write the paper's symbols in math: m_1 -> $m_1$, k_{r_2} -> $k_{r2}$ (as in Figs. 46-47)
    def plain(text: str) -> str:
        return re.sub(r"k_\{r_(\d)\}", r"k_{r\1}", text.replace("$", "").replace(r"\theta", "θ"))

    markdown = plain(markdown)
    names = [c["metadata"].get("mystnb", {}).get("figure", {}).get("name") for c in nb["cells"]
             if c["cell_type"] == "code"]
    for number in NUMBERS:
        assert plain(CAPTIONS[number]) in markdown, number
        assert names.count(f"paper-fig-{number}") == 1, number
