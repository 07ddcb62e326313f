"""Figures 8-34 (Sect. 6.1): each draws, and its curves pass through the values the paper prints."""

import json
import tomllib
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

import pendpaper as pp
from pendpaper import figures
from pendpaper.figures import common, translation
from pendpaper.figures.style import mode_label

ROOT = Path(__file__).resolve().parent.parent
NUMBERS = range(8, 35)


@cache
def fig(n: int) -> Figure:
    return figures.figure(n)


def branch(f: Figure, k: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The plotted (x, omega) of mode ``k`` (or of the single curve of a growth figure)."""
    lines = f.axes[0].get_lines()
    if k is None:
        line = lines[0]
    else:
        (line,) = [ln for ln in lines if ln.get_label() == mode_label(k)]
    return np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)


def at(f: Figure, k: int | None, x: float) -> float:
    xs, ys = branch(f, k)
    i = int(np.argmin(abs(xs - x)))
    assert abs(xs[i] - x) < 1e-9, f"x = {x} is not a plotted point"
    return float(ys[i])


def mode_count(f: Figure) -> int:
    return sum(ln.get_label().startswith(r"$\omega_") for ln in f.axes[0].get_lines())


@pytest.mark.parametrize("n", NUMBERS)
def test_every_figure_draws(n):
    f = fig(n)
    assert isinstance(f, Figure) and len(f.axes) == 1
    assert figures.FIGURES[f"fig{n:02d}"].function is getattr(translation, f"fig{n:02d}")


@pytest.mark.parametrize(("n", "modes"), [(10, 2), (11, 13), (12, 2), (13, 10), (14, 3), (16, 20), (27, 12), (33, 5)])
def test_one_curve_per_nonzero_mode(n, modes):
    assert mode_count(fig(n)) == modes


# (figure, mode or None for a growth curve, x, printed): the paper's values on the figure's curve
PRINTED = [
    (8, None, 2, "6.813"), (8, None, 5, "11.83"),
    (9, None, 5, "11.827"), (9, None, 25, "5.080"),
    (10, 1, 10.0, "3.527"), (10, 2, 10.0, "6.813"),
    (11, 1, 1.0, "1.605"), (11, 5, 1.0, "6.999"), (11, 10, 1.0, "14.447"),
    (12, 1, 1.0, "3.527"), (12, 2, 1.0, "6.813"),
    (13, 1, 1.0, "1.8115"), (13, 1, 20.0, "1.331"), (13, 10, 1.0, "17.629"), (13, 10, 20.0, "17.1471"),
    (26, 1, 0.1, "3.8113"), (26, 1, 3.0, "2.7746"), (26, 2, 0.1, "19.937"), (26, 2, 3.0, "5.00"),
    (31, 5, 0.1, "23.088"), (31, 5, 3.0, "10.55"),
    (32, 5, 0.1, "31.652"), (32, 5, 3.0, "10.5898"),
    (33, 5, 0.1, "20.34"), (33, 5, 0.65, "11.2075"), (33, 5, 3.0, "11.09"),
]


@pytest.mark.parametrize(("n", "k", "x", "printed"), PRINTED)
def test_curves_pass_through_the_printed_values(n, k, x, printed):
    digits = len(printed.partition(".")[2])
    assert abs(at(fig(n), k, x) - float(printed)) <= 10.0**-digits * (1 + 1e-9)


# where the paper is wrong the curve follows the model, not the paper
WRONG = [
    (11, 13, 1.0, "20.426", 20.4246),  # a slip in the last digit
    (12, 1, 20.0, "2.40", 2.4957),  # the fixed-pivot value, not the 20 kg cart's
    (12, 2, 20.0, "5.78", 5.8303),
]


@pytest.mark.parametrize(("n", "k", "x", "printed", "model"), WRONG)
def test_curves_follow_the_model_where_the_paper_is_wrong(n, k, x, printed, model):
    y = at(fig(n), k, x)
    assert abs(y - model) < 1e-4
    assert abs(y - float(printed)) > 10.0 ** -len(printed.partition(".")[2])


def markers(f: Figure) -> dict[str, list[tuple[float, float]]]:
    out: dict[str, list[tuple[float, float]]] = {"reproduced": [], "discrepancy": []}
    for ln in f.axes[0].get_lines():
        for status, (style, _) in common.PUBLISHED_STYLE.items():
            if ln.get_linestyle() == "None" and ln.get_marker() == style["marker"]:
                out[status].append((float(ln.get_xdata()[0]), float(ln.get_ydata()[0])))
    return out


def test_printed_values_are_marked_and_discrepancies_crossed():
    m = markers(fig(12))
    assert sorted(m["reproduced"]) == [(1.0, 3.527), (1.0, 6.813)]
    assert sorted(m["discrepancy"]) == [(20.0, 2.40), (20.0, 5.78)]
    assert len(markers(fig(33))["reproduced"]) == 3 and not markers(fig(33))["discrepancy"]
    assert markers(fig(11))["discrepancy"] == [(1.0, 20.426)]


def test_records_of_another_system_are_not_marked():
    # Sect. 6.1.2 quotes the double pendulum's fixed/cart values "(Fig. 20)"; Fig. 20 is a triple pendulum
    assert common.published_points(20, pp.Chain.uniform(3, "cart"), "mass", link=1) == []
    assert markers(fig(20)) == {"reproduced": [], "discrepancy": []}


def test_printed_minimiser_is_marked_on_the_curve():
    ((x, y, rec),) = common.published_points(14, pp.Chain.uniform(3, "cart"), "mass", link=1)
    assert rec.quantity == "argmin" and x == 2.0
    assert y == pytest.approx(at(fig(14), 3, 2.0), abs=1e-12)


def test_fig12_shows_the_fixed_pivot_limit():
    dashed = sorted(ln.get_ydata()[0] for ln in fig(12).axes[0].get_lines() if ln.get_linestyle() == "--")
    assert np.allclose(dashed, np.sqrt(9.81 * (2 - np.sqrt(2) * np.array([1.0, -1.0]))))
    # every cart frequency lies above its limit and falls towards it
    for k in (1, 2):
        _, y = branch(fig(12), k)
        assert np.all(np.diff(y) < 0) and y[-1] - dashed[k - 1] > 0.04


def test_fig14_initial_dip_near_2_kg():
    x, y = branch(fig(14), 3)
    assert 1.95 <= x[np.argmin(y)] <= 2.15 and y[-1] > y[0]


def interior_minima(f: Figure) -> list[int]:
    out = []
    for k in range(1, mode_count(f) + 1):
        _, y = branch(f, k)
        if 0 < np.argmin(y) < y.size - 1:
            out.append(k)
    return out


def test_fig15_dip_returns_to_the_bottom_mode():
    assert interior_minima(fig(15))[-2:] == [8, 9]


def test_fig16_dip_affects_modes_14_and_up():
    assert interior_minima(fig(16)) == list(range(14, 21))


def test_fig17_varies_m2_as_the_text_says():
    f = fig(17)
    assert "m_{2}" in f.axes[0].get_xlabel()
    _, w4 = branch(f, 4)
    assert w4[-1] < w4[0]  # "the last 2 pendulums increase" fails for mode 4 (erratum claim-middle-mass-rule)


def test_fig20_fig21_bottom_mode_rises_on_the_cart_and_falls_on_the_fixed_pivot():
    assert "cart" in fig(20).axes[0].get_title() and "fixed" in fig(21).axes[0].get_title()
    _, cart = branch(fig(20), 3)
    _, fixed = branch(fig(21), 3)
    assert cart[-1] > cart[0] and fixed[-1] < fixed[0]
    _, top = branch(fig(21), 1)
    assert top[-1] > top[0]  # erratum text-fixed-top-mass


def test_fig27_fig28_follow_the_text():
    assert "cart" in fig(27).axes[0].get_title() and "l_{1}" in fig(27).axes[0].get_xlabel()
    assert "l_{3}" in fig(28).axes[0].get_xlabel()


@pytest.mark.parametrize("n", [26, 27, 28, 29, 30, 31, 32, 33, 34])
def test_lengthening_a_link_lowers_every_mode(n):
    f = fig(n)
    for k in range(1, mode_count(f) + 1):
        _, y = branch(f, k)
        assert np.all(np.diff(y) <= 1e-12)


def test_sweeps_cover_the_stated_ranges():
    assert common.LENGTHS[0] == 0.1 and common.LENGTHS[-1] == 3.0
    assert np.any(np.isclose(common.LENGTHS, 0.65, rtol=0, atol=1e-12))
    assert translation.CART_MASSES[[0, -1]].tolist() == [1.0, 20.0]
    x, _ = branch(fig(9))
    assert x.tolist() == list(range(5, 26))


def test_every_erratum_has_its_target_in_the_notebook():
    data = tomllib.loads((ROOT / "src/pendpaper/data/errata/results_translation.toml").read_text())
    nb = json.loads((ROOT / "book/06-1-translating-pivot.ipynb").read_text())
    starts = {"".join(c["source"]).split("\n", 1)[0] for c in nb["cells"] if c["cell_type"] == "markdown"}
    for e in data["erratum"]:
        assert f"({e['label']})=" in starts, e["id"]
    assert "(published-check-6-1)=" in starts


def test_notebook_shows_every_figure_once():
    nb = json.loads((ROOT / "book/06-1-translating-pivot.ipynb").read_text())
    names = [c["metadata"]["mystnb"]["figure"]["name"] for c in nb["cells"]
             if "figure" in c.get("metadata", {}).get("mystnb", {})]
    assert [n for n in names if n.startswith("paper-fig-")] == [f"paper-fig-{n:02d}" for n in range(6, 35)]
