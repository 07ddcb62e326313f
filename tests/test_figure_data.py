"""The data figures (8-50) as data: their arguments, their numbers (figure_data, CSV) and their status."""

from __future__ import annotations

import csv
import inspect
from functools import cache

import numpy as np
import pytest
from matplotlib.figure import Figure

import pendpaper as pp
from pendpaper import figures
from pendpaper.figures import common, status, studies, tilt, translation
from pendpaper.figures.style import mode_label

KEYS = [f"fig{n:02d}" for n in range(8, 51)]


@cache
def drawn(key: str) -> Figure:
    return figures.FIGURES[key].function()


def curves(fig: Figure) -> list[tuple[np.ndarray, np.ndarray]]:
    """(x, y) of the plotted curves: the modes omega_k in order, or the growth figure's one curve."""
    lines = fig.axes[0].get_lines()
    modes = [ln for ln in lines if ln.get_label().startswith(r"$\omega_")]
    return [(np.asarray(ln.get_xdata(), float), np.asarray(ln.get_ydata(), float)) for ln in modes or lines[:1]]


def rows(text: str) -> list[list[str]]:
    return list(csv.reader(line for line in text.splitlines() if not line.startswith("#")))


def test_every_data_figure_is_declared_once():
    assert list(studies.STUDIES) == KEYS
    for key in KEYS:
        assert set(figures.FIGURES[key].function.__module__.split(".")[-1:]) <= {"translation", "tilt"}


@pytest.mark.parametrize("key", KEYS)
def test_the_figure_plots_its_data(key):
    data = figures.figure_data(key)
    plotted = curves(drawn(key))
    assert len(plotted) == data.curves.shape[1]
    for j, (x, y) in enumerate(plotted):
        np.testing.assert_array_equal(x, data.x)
        np.testing.assert_array_equal(y, data.curves[:, j])


@pytest.mark.parametrize("key", KEYS)
def test_csv_parses_and_holds_the_computed_frequencies(key):
    data = figures.figure_data(key)
    text = data.to_csv()
    lines = text.splitlines()
    comments = [line for line in lines if line.startswith("#")]
    assert lines[: len(comments)] == comments and len(comments) >= 8  # the comments come first
    assert any("rad/s" in line for line in comments) and any(line.startswith("# fixed: g (m/s^2)") for line in comments)
    table = rows(text)
    assert tuple(table[0]) == data.columns
    values = np.array(table[1:], dtype=float)
    assert values.shape == (data.x.size, len(data.columns))
    np.testing.assert_array_equal(values[:, 0], data.x)
    np.testing.assert_array_equal(values[:, 1:], data.curves)  # repr: exact
    loaded = np.loadtxt([line for line in lines if not line.startswith("#")], delimiter=",", skiprows=1, ndmin=2)
    np.testing.assert_array_equal(loaded, values)


def test_csv_columns_are_the_sweep_and_the_modes():
    s = studies.STUDIES
    data = figures.figure_data(12)
    assert data.columns == ("m_0", "omega_1", "omega_2")
    omega = pp.sweep.vary(pp.Chain.uniform(2, "cart"), "cart_mass", translation.CART_MASSES)
    np.testing.assert_array_equal(data.curves, omega[:, 1:])  # the cart's rigid-body zero left out
    assert figures.figure_data(28).columns[0] == "l_3" and s["fig28"].link == 3
    assert figures.figure_data(50).columns == ("k_r5", *(f"omega_{k}" for k in range(1, 6)))
    grow = figures.figure_data(9)
    assert grow.columns == ("n", "omega") and grow.x.tolist() == list(range(5, 26))
    assert grow.curves[0, 0] == pytest.approx(pp.natural_frequencies(pp.Chain.uniform(5, "cart"))[5])
    text = figures.figure_data(12).to_csv()
    assert "# fixed: cart mass m_0 (kg): swept" in text and "fixed-pivot limit" in text
    assert "# fixed: masses m_1..m_5 (kg): 1, swept, 1, 1, 1" in figures.figure_data(17).to_csv()


def test_default_sweeps_are_the_documented_grids():
    s = studies.STUDIES
    for key, st in s.items():
        grid = {"length": common.LENGTHS, "stiffness": tilt.STIFFNESSES, "cart_mass": translation.CART_MASSES,
                "mass_scale": translation.MASS_SCALES, "links_above": common.ADDED,
                "links_below": common.ADDED}.get(st.parameter, common.MASSES)
        if key not in ("fig15", "fig16"):
            np.testing.assert_array_equal(st.values(), grid, err_msg=key)
    assert s["fig16"].values()[[0, -1]].tolist() == [1.0, 40.0]


def test_write_figure_data_to_a_file_or_a_directory(tmp_path):
    path = figures.write_figure_data(12, tmp_path)
    assert path == tmp_path / "fig12.csv" and path.read_text() == figures.figure_data(12).to_csv()
    other = figures.write_figure_data("fig46", tmp_path / "k.csv", values=[1.0, 10.0])
    assert len(rows(other.read_text())) == 3


# ---------------------------------------------------------------------------------------------- other values
def test_a_figure_redrawn_for_another_chain_and_sweep():
    chain = pp.Chain.uniform(3, "cart", cart_mass=2.0)
    fig = figures.fig12(chain, values=[1.0, 5.0, 50.0])
    plotted = curves(fig)
    omega = pp.sweep.vary(chain, "cart_mass", [1.0, 5.0, 50.0])[:, 1:]
    assert len(plotted) == 3
    for j, (x, y) in enumerate(plotted):
        assert x.tolist() == [1.0, 5.0, 50.0]
        np.testing.assert_array_equal(y, omega[:, j])
    assert "3-pendulum" in fig.axes[0].get_title()


def test_link_and_highlight_can_be_chosen():
    fig = figures.fig28(pp.Chain.uniform(6, "cart"), [0.5, 1.0, 2.0], link=5, highlight=[1])
    assert "l_{5}" in fig.axes[0].get_xlabel()
    widths = {ln.get_label(): ln.get_linewidth() for ln in fig.axes[0].get_lines()}
    assert widths[mode_label(1)] > widths[mode_label(2)]
    assert figures.figure(28, link=2).axes[0].get_xlabel() == figures.fig28(link=2).axes[0].get_xlabel()


def test_paper_highlight_is_kept_where_the_chain_has_the_modes():
    fig = figures.fig16(pp.Chain.uniform(15, "cart"))
    lines = {ln.get_label(): ln.get_linewidth() for ln in fig.axes[0].get_lines()}
    assert lines[mode_label(14)] > 2.0 and lines[mode_label(15)] > 2.0 and lines[mode_label(13)] < 2.0


def test_growth_figure_tracks_the_bottom_pendulum_of_another_chain():
    chain = pp.Chain.uniform(3, "tilt")
    (x, y), = curves(figures.fig36(chain, values=[0, 2]))
    assert x.tolist() == [3, 5]
    assert y[1] == pytest.approx(pp.natural_frequencies(pp.Chain.uniform(5, "tilt"))[-1], rel=1e-12)
    assert "triple pendulum" in figures.fig36(chain, [0, 1]).axes[0].get_title()
    title = figures.fig09(pp.Chain.uniform(3, "cart"), [0]).axes[0].get_title()
    assert title == "3rd pendulum of the triple pendulum, cart"


def test_xlabel_of_figs_10_and_11_only_for_the_papers_chain():
    assert figures.fig10().axes[0].get_xlabel() == translation.EQUAL_MASSES_LABEL
    assert figures.fig10(pp.Chain.uniform(2, "cart", mass=2.0)).axes[0].get_xlabel().startswith("mass scale")


@pytest.mark.parametrize(
    ("call", "words"),
    [
        (lambda: figures.fig12(pp.Chain.uniform(2, "fixed")), ["chain", "pivot", "'fixed'", "fig12"]),
        (lambda: figures.fig46(pp.Chain.uniform(3, "cart")), ["chain", "'tilt'"]),
        (lambda: figures.fig28(pp.Chain.uniform(2, "cart")), ["link must be a link number in 1..2", "got 3", "fig28"]),
        (lambda: figures.fig28(link=0), ["link", "got 0"]),
        (lambda: figures.fig14(values=[1.0, -2.0]), ["values", "-2.0"]),
        (lambda: figures.fig14(values=[1.0, np.nan]), ["values", "nan"]),
        (lambda: figures.fig14(values=[]), ["values", "at least one"]),
        (lambda: figures.fig08(values=[-1]), ["values[0]", "-1"]),
        (lambda: figures.fig14(highlight=[4]), ["highlight[0]", "1..3", "4"]),
        (lambda: figures.figure_data(12, link=1), ["link", "cart_mass", "fig12"]),
        (lambda: figures.figure_data(5), ["data figure", "5"]),
    ],
)
def test_bad_arguments_raise_value_errors_naming_them(call, words):
    with pytest.raises(ValueError) as info:
        call()
    for word in words:
        assert word in str(info.value), (word, str(info.value))


@pytest.mark.parametrize("key", KEYS)
def test_every_figure_function_documents_its_defaults(key):
    st = studies.STUDIES[key]
    function = figures.FIGURES[key].function
    params = list(inspect.signature(function).parameters)
    assert params[:2] == ["chain", "values"]
    assert ("link" in params) == (st.link is not None)
    doc = inspect.getdoc(function)
    assert doc.startswith(f"Fig. {st.number}: ")
    assert "Parameters\n----------\nchain : Chain, optional" in doc and "values : array_like, optional" in doc
    assert f'``Chain.uniform({st.n}, "{st.pivot}")``' in doc
    if st.link is not None:
        assert f"Default: {st.link}." in doc and "1-based" in doc
    if not st.growth:
        assert f"{int(st.grid[2])} values from" in doc
    assert function.__name__ == key and function.__qualname__ == key


# ---------------------------------------------------------------------------------------------- status
def test_errata_name_figures_by_where_and_label():
    by_id = {e.id: e for e in pp.errata.collect()}
    assert status.figures_named(by_id["fig17-caption-mass"]) == {17}
    assert status.figures_named(by_id["claim-lengths-lower-frequencies"]) == set(range(26, 35)) | set(range(42, 46))
    assert status.figures_named(by_id["text-fig21-24"]) == {21, 24}  # a label lists figures, it is no range
    assert status.figures_named(by_id["text-fig36-below"]) == {36}
    assert [e.id for e in status.general_errata()] == ["unit-hz"]


def test_statuses_of_the_fifty_figures():
    states = status.statuses()
    assert sorted(states) == list(range(1, 51))
    assert states[13].reproduced and states[13].text() == "reproduced"
    assert [e.id for e in states[28].errata] == ["claim-lengths-lower-frequencies", "fig28-k", "passed-on-energy"]
    assert {e.id for e in states[12].errata} >= {"number-6.1.2-fig12-20kg-top", "claim-cart-20kg-fixed"}
    assert all(s.reproduced for n, s in states.items() if n <= 7)


def test_a_figures_verdict_in_words():
    states = status.statuses()
    caption = next(e for e in states[17].errata if e.id == "fig17-caption-mass")
    assert caption.summary in states[17].verdict() and states[17].verdict().startswith("differs: ")
    assert not states[17].reproduced
    # a claim that holds for the paper's chains only is no error: Fig. 19 is reproduced, with the limit noted
    assert [e.kind for e in states[19].errata] == ["scope"] and states[19].reproduced
    assert states[19].verdict() == "reproduced; not in general: " + states[19].errata[0].summary
    # a printed number the model does not give: the two values, each in its unit
    assert states[11].verdict() == "differs: printed 20.426, the model 20.425 rad/s"
    assert states[46].verdict().startswith("differs: printed 2.1134, which needs k_r1 = 9.93 N m/rad; printed 5.1196, "
                                            "which needs k_r1 = 6.52 N m/rad; printed 8.8198, which needs k_r1 = 10.01")


# ---------------------------------------------------------------------------------------------- the paper's marks
def marks(fig: Figure) -> list[tuple[float, float]]:
    return [(float(ln.get_xdata()[0]), float(ln.get_ydata()[0])) for ln in fig.axes[0].get_lines()
            if ln.get_linestyle() == "None"]


def test_the_papers_values_are_marked_only_on_the_papers_chain_and_range():
    """Fig. 35's 1.82474 is mode 2 of the 22-link chain: not a point of a triple pendulum grown by 0-10 links."""
    paper = marks(figures.fig35())
    assert (22.0, 1.82474) in paper  # n = 2 + 20 added: the paper's figure marks it
    fig = figures.fig35(pp.Chain.uniform(3, "tilt"), values=range(11))
    assert marks(fig) == []
    assert fig.axes[0].get_xlim()[1] < 14  # the axis ends with the 13 pendulums drawn, not at 22
    assert marks(figures.fig46(values=np.linspace(1.0, 50.0, 197))) == []  # another range of the paper's chain
    assert marks(figures.fig28(pp.Chain.uniform(8, "cart"), link=4)) == []  # another link
    assert len(marks(figures.fig46(values=np.linspace(1.0, 10.0, 10)))) == len(marks(figures.fig46())) > 0


def test_a_redrawn_figures_csv_describes_the_figure_drawn():
    d = figures.figure_data(28, pp.Chain.uniform(6, "cart"), np.linspace(0.5, 2, 61), link=5)
    head = d.comments()
    assert not d.is_papers and "not the data of the paper's Fig. 28" in head[0]
    assert head[1] == ("drawn: every non-zero natural frequency (rad/s) of the 6-pendulum (translating pivot (cart)) "
                       "against the link length l_5, 0.5 to 2 m")
    assert not any(line.startswith("paper's caption") for line in head)
    assert head[2].startswith("for comparison, the paper's Fig. 28")
    grown = figures.figure_data(35, pp.Chain.uniform(3, "tilt"), range(11)).comments()[1]
    assert grown == ("drawn: the frequency (rad/s) of the 3rd pendulum (mode 3) as 0-10 unit links are added below "
                     "the triple pendulum (tilting pivot)")
    paper = figures.figure_data(28)
    assert paper.is_papers and paper.comments()[1].startswith("paper's caption: ")


def test_figure_data_reads_in_one_line():
    data = figures.figure_data(28, pp.Chain.uniform(6, "cart"), [0.5, 1.0, 2.0], link=5)
    assert repr(data) == ("FigureData(fig28: 3 points of l_5, 0.5 to 2 m; curves omega_1, omega_2, omega_3, omega_4, "
                          "omega_5, omega_6 in rad/s; 6-pendulum, cart pivot)")
    assert repr(figures.figure_data(8)).endswith("n = 2 to 22 pendulums; curves omega in rad/s; the paper's chain)")


def test_to_csv_writes_a_file_in_rad_s_or_hz(tmp_path):
    data = figures.figure_data(12, values=[1.0, 20.0])
    assert data.to_csv(tmp_path / "m.csv") == tmp_path / "m.csv"
    assert (tmp_path / "m.csv").read_text() == data.to_csv()
    assert data.to_csv(tmp_path) == tmp_path / "fig12.csv"
    rows = [line.split(",") for line in data.to_csv(unit="hz").splitlines() if not line.startswith("#")]
    assert rows[0] == ["m_0", "f_1", "f_2"]
    hz = np.array(rows[1:], dtype=float)[:, 1:]
    assert np.array_equal(hz, data.curves / (2 * np.pi))  # the same division, bit for bit
    assert f"f_1 = {data.limit[1] / (2 * np.pi)!r}" in data.to_csv(unit="Hz")


def test_a_redraw_never_replaces_a_file_unless_asked(tmp_path):
    paper = figures.write_figure_data(28, tmp_path)
    before = paper.read_text()
    with pytest.raises(FileExistsError, match=r"fig28\.csv exists .* overwrite=True"):
        figures.write_figure_data(28, tmp_path, values=[0.5, 1.0])
    assert paper.read_text() == before
    assert figures.write_figure_data(28, tmp_path) == paper  # the paper's own data may be rewritten
    figures.write_figure_data(28, tmp_path, values=[0.5, 1.0], overwrite=True)
    assert paper.read_text() == figures.figure_data(28, values=[0.5, 1.0]).to_csv()
