"""The ``pendpaper`` command line: figures, check, freq, help and version."""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np
import pytest

import pendpaper
from pendpaper import cli


def run(capsys, *argv: str) -> tuple[int, str, str]:
    try:
        code = cli.main(list(argv))
    except SystemExit as exc:
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.slow
@pytest.mark.parametrize(("fmt", "magic"), [("png", b"\x89PNG"), ("pdf", b"%PDF"), ("svg", b"<?xml")])
def test_figures_only_writes_the_named_files_in_the_format(tmp_path, capsys, fmt, magic):
    code, out, _ = run(capsys, "figures", "--out", str(tmp_path), "--only", "fig03,1", "--format", fmt,
                       "--jobs", "1", "--dpi", "40")
    assert code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"fig01.{fmt}", f"fig03.{fmt}"]
    for path in tmp_path.iterdir():
        assert path.read_bytes().startswith(magic)
    lines = out.splitlines()
    assert re.fullmatch(rf"\[1/2\] fig01  \d+\.\d s  -> .*fig01\.{fmt}", lines[0])
    assert re.fullmatch(rf"\[2/2\] fig03  \d+\.\d s  -> .*fig03\.{fmt}", lines[1])
    assert lines[2].startswith("wrote 2 figure(s)")


def test_figures_data_writes_a_csv_beside_each_data_figure(tmp_path, capsys):
    import numpy as np

    from pendpaper.figures import figure_data

    code, out, _ = run(capsys, "figures", "--out", str(tmp_path), "--only", "fig03,fig12,fig35", "--data",
                       "--jobs", "1", "--dpi", "30")
    assert code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig03.png", "fig12.csv", "fig12.png", "fig35.csv",
                                                          "fig35.png"]  # a schematic has no data
    assert out.splitlines()[-1].startswith("wrote 3 figure(s) and 2 data file(s)")
    text = (tmp_path / "fig12.csv").read_text()
    assert text.startswith("# pendpaper: the data of Fig. 12")
    body = [line for line in text.splitlines() if not line.startswith("#")]
    assert body[0] == "m_0,omega_1,omega_2"
    table = np.loadtxt(body, delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table[:, 1:], figure_data(12).curves)
    assert table[0].round(3).tolist() == [1.0, 3.527, 6.813]


def test_figures_without_data_writes_no_csv(tmp_path, capsys):
    run(capsys, "figures", "--out", str(tmp_path), "--only", "fig12", "--jobs", "1", "--dpi", "30")
    assert [p.name for p in tmp_path.iterdir()] == ["fig12.png"]


def test_figures_in_a_pool_of_two_report_in_paper_order(tmp_path, capsys):
    code, out, _ = run(capsys, "figures", "--out", str(tmp_path / "new"), "--only", "fig06,fig2,fig05",
                       "--dpi", "30", "--jobs", "2")
    assert code == 0
    assert [line.split()[1] for line in out.splitlines()[:3]] == ["fig02", "fig05", "fig06"]
    assert sorted(p.name for p in (tmp_path / "new").iterdir()) == ["fig02.png", "fig05.png", "fig06.png"]


def test_dpi_sets_the_raster_size(tmp_path, capsys):
    import matplotlib.image

    for dpi in (30, 60):
        run(capsys, "figures", "--out", str(tmp_path / str(dpi)), "--only", "fig03", "--dpi", str(dpi), "--jobs", "1")
    small, large = (matplotlib.image.imread(tmp_path / d / "fig03.png").shape for d in ("30", "60"))
    assert large[1] == pytest.approx(2 * small[1], abs=3)


@pytest.mark.parametrize("only", ["fig99", "fig01,nope", "51", ","])
def test_unknown_figure_id_exits_2_naming_it(tmp_path, capsys, only):
    code, out, err = run(capsys, "figures", "--out", str(tmp_path), "--only", only)
    assert code == 2
    assert "--only" in err and (only.split(",")[-1] in err or only == ",")
    assert "Traceback" not in err and out == ""
    assert not list(tmp_path.iterdir())


def test_figure_ids_default_to_every_registered_figure():
    from pendpaper.figures import FIGURES

    assert cli.figure_ids(None) == list(FIGURES)
    assert cli.figure_ids("7, fig1,fig07") == ["fig01", "fig07"]


def test_freq_baseline_cart_double_pendulum(capsys):
    code, out, _ = run(capsys, "freq", "--pivot", "cart", "--masses", "1,1", "--lengths", "1,1")
    assert code == 0
    values = [float(line.split()[2]) for line in out.splitlines()[1:]]
    assert values == [0.0, 3.527, 6.813]
    assert "rad/s" in out and "rigid-body" in out


def test_freq_modes_prints_one_row_per_coordinate(capsys):
    code, out, _ = run(capsys, "freq", "--pivot", "fixed", "--masses", "1,1", "--lengths", "1,1", "--modes",
                       "--digits", "2")
    assert code == 0
    assert "mode   1  2.40" in out and "mode   2  5.79" in out
    rows = [line.split() for line in out.splitlines() if line.strip().startswith("theta_")]
    assert [r[0] for r in rows] == ["theta_1", "theta_2"]
    # fixed double pendulum: theta_2 / theta_1 = +sqrt(2) in mode 1, -sqrt(2) in mode 2
    assert float(rows[1][1]) / float(rows[0][1]) == pytest.approx(2**0.5, rel=0.02)
    assert float(rows[1][2]) / float(rows[0][2]) == pytest.approx(-(2**0.5), rel=0.02)


def test_freq_tilt_uses_the_stiffness(capsys):
    soft = run(capsys, "freq", "--pivot", "tilt", "--masses", "1,1,1", "--lengths", "1,1,1", "--stiffness", "0")[1]
    fixed = run(capsys, "freq", "--pivot", "fixed", "--masses", "1,1,1", "--lengths", "1,1,1")[1]
    stiff = run(capsys, "freq", "--pivot", "tilt", "--masses", "1,1,1", "--lengths", "1,1,1", "--digits", "4")[1]
    assert soft.splitlines()[1:] == fixed.splitlines()[1:]
    assert "mode   3  8.4509" in stiff  # k_r = 1 by default (paper Fig. 40: 8.4508)


@pytest.mark.parametrize(
    ("argv", "word"),
    [
        (["--masses", "1,-1", "--lengths", "1,1"], "masses"),
        (["--masses", "1,x", "--lengths", "1,1"], "masses"),
        (["--masses", "1,1", "--lengths", "1"], "lengths"),
        (["--masses", "1", "--lengths", "1", "--cart-mass", "0"], "cart_mass"),
        (["--pivot", "fixed", "--masses", "1", "--lengths", "1", "--cart-mass", "2"], "cart_mass"),
        (["--pivot", "tilt", "--masses", "1,1", "--lengths", "1,1", "--stiffness", "1,2,3"], "stiffness"),
        (["--masses", "1", "--lengths", "1", "--g", "-9.81"], "g must"),
    ],
)
def test_freq_bad_input_exits_2_naming_the_parameter(capsys, argv, word):
    code, out, err = run(capsys, "freq", *argv)
    assert code == 2
    assert word in err and "Traceback" not in err and out == ""


def test_check_prints_the_table_and_passes(capsys):
    code, out, _ = run(capsys, "check", "--section", "3.1")
    assert code == 0
    assert "3.1-eq41-omega1" in out and "reproduced" in out


def test_check_exits_1_when_a_record_drifts(capsys, monkeypatch):
    import dataclasses

    from pendpaper.published import _registry

    records = _registry._records()
    drifted = tuple(dataclasses.replace(r, expected="discrepancy") if r.id == "3.1-eq41-omega2" else r for r in records)
    monkeypatch.setattr(_registry, "_records", lambda: drifted)
    code, out, err = run(capsys, "check", "--section", "3.1")
    assert code == 1 and "3.1-eq41-omega2: reproduced, expected discrepancy" in err and "3.527" in out


def test_check_unknown_section_exits_2(capsys):
    code, _, err = run(capsys, "check", "--section", "9.9")
    assert code == 2 and "9.9" in err


@pytest.mark.parametrize("argv", [[], ["figures"], ["check"], ["freq"]])
def test_help_everywhere(capsys, argv):
    code, out, _ = run(capsys, *argv, "--help")
    assert code == 0 and out.startswith("usage: pendpaper")


def test_version(capsys):
    code, out, _ = run(capsys, "--version")
    assert code == 0 and out.strip() == f"pendpaper {pendpaper.__version__}"


def test_no_command_is_a_usage_error(capsys):
    code, _, err = run(capsys)
    assert code == 2 and "usage" in err


@pytest.mark.slow
def test_module_entry_point_and_light_import():
    probe = "import sys, pendpaper.cli; print('matplotlib' in sys.modules, 'sympy' in sys.modules)"
    light = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert light.stdout.split() == ["False", "False"]
    bad = subprocess.run([sys.executable, "-m", "pendpaper", "freq", "--masses", "0", "--lengths", "1"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "masses must be > 0" in bad.stderr and "Traceback" not in bad.stderr


# ---------------------------------------------------------------------------------------------- faults
def one_error_line(err: str, command: str) -> str:
    """The last line of stderr, checked to be argparse's ``pendpaper COMMAND: error: ...`` with no traceback."""
    assert "Traceback" not in err
    line = err.strip().splitlines()[-1]
    assert line.startswith(f"pendpaper {command}: error: ")
    return line


@pytest.mark.parametrize("where", ["file/out", "file"])
def test_figures_to_an_unwritable_out_exits_2_in_one_line(tmp_path, capsys, where):
    (tmp_path / "file").write_text("a regular file")  # tests run as root: a file in the path is what cannot be written
    code, out, err = run(capsys, "figures", "--out", str(tmp_path / where), "--only", "fig03", "--jobs", "1")
    assert code == 2 and out == ""
    line = one_error_line(err, "figures")
    assert "--out" in line and where in line and err.count("\n") == 1


def test_a_figure_that_cannot_be_written_exits_1_in_one_line(tmp_path, capsys, monkeypatch):
    def refuse(key, out, fmt, dpi, data=False, unit="rad/s"):
        raise PermissionError(13, "Permission denied", str(out / f"{key}.{fmt}"))

    monkeypatch.setattr(cli, "write_figure", refuse)
    code, _, err = run(capsys, "figures", "--out", str(tmp_path), "--only", "fig03", "--jobs", "1")
    assert code == 1 and "Permission denied" in one_error_line(err, "figures") and "fig03.png" in err


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["--masses", "1e400", "--lengths", "1"], ["masses", "'1e400'"]),
        (["--masses", "1", "--lengths", "1,nan"], ["lengths", "'1,nan'"]),
        (["--masses", "1,,1", "--lengths", "1,1,1"], ["masses", "'1,,1'"]),
        (["--masses", "1;1", "--lengths", "1,1"], ["masses", "'1;1'"]),
        (["--masses", "", "--lengths", "1"], ["masses"]),
        (["--masses", "[1, 1]", "--lengths", "1,1"], ["masses"]),
        (["--pivot", "tilt", "--masses", "1", "--lengths", "1", "--stiffness=-inf"], ["stiffness", "'-inf'"]),
        (["--masses", "1", "--lengths", "1", "--g", "1e400"], ["--g", "'1e400'"]),
        (["--masses", "1", "--lengths", "1", "--cart-mass", "nan"], ["--cart-mass", "'nan'"]),
        (["--masses", "1,1e-320", "--lengths", "1,1"], ["masses", "1e-320"]),
        (["--masses", "1", "--lengths", "1e300,1e-300"], ["lengths"]),
        (["--masses", "1", "--lengths", "1", "--cart-mass", "1e-310"], ["cart_mass", "1e-310"]),
        (["--masses", "1", "--lengths", "1", "--digits", "1.5"], ["--digits"]),
    ],
)
def test_freq_numbers_that_overflow_or_do_not_parse_exit_2_naming_them(capsys, argv, words):
    code, out, err = run(capsys, "freq", *argv)
    assert code == 2 and out == ""
    line = one_error_line(err, "freq")
    assert all(word in line for word in words), line


@pytest.mark.parametrize("argv", [["figures", "--out", "x", "--dpi", "abc"], ["figures", "--out", "x", "--dpi", "inf"],
                                  ["figures", "--out", "x", "--jobs", "1.5"], ["figures", "--out", "x", "--jobs", "0"],
                                  ["check", "--figure", "twelve"], ["check", "--figure", "-1"]])
def test_bad_option_values_are_usage_errors(capsys, argv):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert f"argument {argv[-2]}: must be" in one_error_line(err, argv[0])


def test_freq_prints_frequencies_beyond_the_fixed_point_range_in_scientific_notation(capsys):
    code, out, _ = run(capsys, "freq", "--pivot", "fixed", "--masses", "1e308,1e308", "--lengths", "1e-300,1e-300",
                       "--g", "1e300", "--modes")
    assert code == 0
    values = [float(line.split()[2]) for line in out.splitlines()[1:3]]
    # sqrt(g / l) = 1e300 times the unit chain's, 2.397 and 5.787 rad/s at g = 9.81
    assert values == pytest.approx([2.397e300 / 9.81**0.5, 5.787e300 / 9.81**0.5], rel=1e-3)
    rows = [line.split() for line in out.splitlines() if line.strip().startswith("theta_")]
    assert all("e" in cell for row in rows for cell in row[1:])  # 1 / sqrt(m l^2) = 1e146 rad: not 0.000


@pytest.mark.slow
def test_the_module_reports_faults_in_one_line_from_a_subprocess(tmp_path):
    (tmp_path / "file").write_text("")
    for argv, command in [(["freq", "--masses", "1e400", "--lengths", "1"], "freq"),
                          (["freq", "--pivot", "fixed", "--masses", "1,1e-200,1", "--lengths", "1,1e-200,1"], "freq"),
                          (["figures", "--out", str(tmp_path / "file" / "out"), "--only", "3"], "figures")]:
        done = subprocess.run([sys.executable, "-m", "pendpaper", *argv], capture_output=True, text=True)
        assert done.returncode == 2 and done.stdout == ""
        assert done.stderr.count("\n") == 1
        one_error_line(done.stderr, command)


def test_freq_hz_prints_ordinary_frequencies(capsys):
    code, out, _ = run(capsys, "freq", "--pivot", "fixed", "--masses", "1,1", "--lengths", "1,1", "--hz",
                       "--digits", "6")
    assert code == 0
    assert out.splitlines()[0].endswith("natural frequencies (Hz)")
    values = [float(line.split()[2]) for line in out.splitlines()[1:]]
    # fixed double pendulum, unit masses and lengths: omega^2 = g (2 -+ sqrt 2), f = omega / (2 pi)
    expected = [(9.81 * (2 - 2**0.5)) ** 0.5 / (2 * np.pi), (9.81 * (2 + 2**0.5)) ** 0.5 / (2 * np.pi)]
    assert values == pytest.approx(expected, abs=1e-6)
    assert "rad/s" not in out


# ------------------------------------------------------------------------------- figures for your own values
def test_figures_redraws_a_data_figure_for_your_own_chain_sweep_and_link(tmp_path, capsys):
    import numpy as np

    import pendpaper as pp
    from pendpaper.figures import figure_data

    code, _, _ = run(capsys, "figures", "--out", str(tmp_path), "--only", "28", "--pivot", "cart", "--masses",
                       "1,1,1,1,1,2", "--lengths", "1,1,1,1,1,1", "--values", "0.5:2:61", "--link", "5", "--data",
                       "--jobs", "1", "--dpi", "30")
    assert code == 0 and sorted(p.name for p in tmp_path.iterdir()) == ["fig28.csv", "fig28.png"]
    text = (tmp_path / "fig28.csv").read_text()
    assert "redrawn for other values" in text.splitlines()[0]
    body = [line for line in text.splitlines() if not line.startswith("#")]
    assert body[0] == "l_5,omega_1,omega_2,omega_3,omega_4,omega_5,omega_6"
    table = np.loadtxt(body, delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table[:, 0], np.linspace(0.5, 2, 61))
    chain = pp.Chain("cart", [1, 1, 1, 1, 1, 2], [1] * 6, cart_mass=1.0)
    at = chain.with_link(5, length=1.25)  # an independent solve at one point of the sweep (0.5 + 30 * 0.025)
    np.testing.assert_allclose(table[30, 1:], pp.natural_frequencies(at)[1:], rtol=1e-12)
    assert (tmp_path / "fig28.csv").read_text() == figure_data(28, chain, np.linspace(0.5, 2, 61), link=5).to_csv()


def test_figures_options_default_to_the_papers(tmp_path, capsys):
    """Only --values given: the paper's chain; a figure that adds links takes the numbers of links added."""
    from pendpaper.figures import figure_data

    code, *_ = run(capsys, "figures", "--out", str(tmp_path), "--only", "35,12", "--values", "1:10:10", "--data",
                   "--jobs", "2", "--dpi", "30")  # in a pool of two: the options travel with the tasks
    assert code == 0
    assert (tmp_path / "fig35.csv").read_text() == figure_data(35, values=range(1, 11)).to_csv()
    assert (tmp_path / "fig12.csv").read_text() == figure_data(12, values=[float(v) for v in range(1, 11)]).to_csv()
    code, *_ = run(capsys, "figures", "--out", str(tmp_path), "--only", "46", "--stiffness", "2", "--data",
                   "--jobs", "1", "--dpi", "30")
    text = (tmp_path / "fig46.csv").read_text()
    assert code == 0 and "fixed: hinge stiffnesses k_r_1..k_r_3 (N m/rad): swept, 2, 2" in text


@pytest.mark.parametrize(("argv", "words"), [
    (["--only", "3,28", "--values", "0:1:3"], "--values applies to the data figures fig08-fig50 only, and fig03"),
    (["--values", "1:2"], "--values must be START:STOP:NUM (numpy.linspace) or comma-separated numbers, got '1:2'"),
    (["--values", "1:2:x"], "--values must be START:STOP:NUM"),
    (["--only", "28", "--pivot", "tilt"], "pivot"),
    (["--only", "28", "--masses", "1,1"], "--masses and --lengths go together"),
    (["--only", "28", "--link", "9"], "link must be a link number in 1..8"),
    (["--only", "35", "--link", "1"], "link applies only to the per-link sweeps"),
])
def test_figures_bad_redraw_options_exit_2_before_drawing(tmp_path, capsys, argv, words):
    code, _, err = run(capsys, "figures", "--out", str(tmp_path / "out"), *(["--only", "28"] if "--only" not in argv
                                                                          else []), *argv)
    assert code == 2 and words in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").iterdir())


# ---------------------------------------------------------------------------------------------- check --figure
def test_check_figure_shows_its_verdict_and_errata_without_numbers(capsys):
    from pendpaper.figures.status import statuses

    state = statuses()[28]
    code, out, err = run(capsys, "check", "--figure", "28")
    assert code == 0 and not err
    lines = out.splitlines()
    assert lines[0] == f"Fig. 28: {state.verdict()}" and lines[0].startswith("Fig. 28: differs: ")
    for e in state.errata:
        assert f"  erratum {e.id} ({e.kind}; {e.where})" in lines
    assert "fig28-k" in out and "unit-hz" in out
    assert lines[-1] == "The paper prints no number for Fig. 28."


def test_check_figure_with_numbers_shows_the_verdict_then_the_table(capsys):
    code, out, _ = run(capsys, "check", "--figure", "13")
    assert code == 0
    assert out.startswith("Fig. 13: reproduced\n")
    assert "6.1.2-fig13-top-1kg" in out and out.rstrip().endswith("4 numbers: 4 reproduced, 0 discrepancies")


def test_check_figure_outside_the_paper_exits_2(capsys):
    code, _, err = run(capsys, "check", "--figure", "51")
    assert code == 2 and "--figure must be a paper figure number in 1..50, got 51" in err


def test_figures_writes_its_data_in_the_unit_asked(tmp_path, capsys):
    code, _, _ = run(capsys, "figures", "--out", str(tmp_path), "--only", "12", "--data", "--unit", "hz",
                     "--jobs", "1")
    assert code == 0
    from pendpaper.figures import figure_data

    assert (tmp_path / "fig12.csv").read_text() == figure_data(12).to_csv(unit="Hz")


def test_a_redraw_refuses_to_replace_the_papers_figure_unless_forced(tmp_path, capsys):
    assert run(capsys, "figures", "--out", str(tmp_path), "--only", "12", "--jobs", "1")[0] == 0
    before = (tmp_path / "fig12.png").read_bytes()
    redraw = ("figures", "--out", str(tmp_path), "--only", "12", "--jobs", "1", "--masses", "1,2", "--lengths", "1,1")
    code, _, err = run(capsys, *redraw)
    assert code == 2 and "fig12.png exists" in one_error_line(err, "figures") and "--force" in err
    assert (tmp_path / "fig12.png").read_bytes() == before
    assert run(capsys, *redraw, "--force")[0] == 0
    assert (tmp_path / "fig12.png").read_bytes() != before


def test_freq_reads_the_unit_in_any_case(capsys):
    argv = ("freq", "--masses", "1,1", "--lengths", "1,1")
    shown = {run(capsys, *argv, *unit)[1] for unit in (["--unit", "hz"], ["--unit", "HZ"], ["--hz"])}
    assert len(shown) == 1 and "natural frequencies (Hz)" in shown.pop()
    code, _, err = run(capsys, *argv, "--unit", "rpm")
    assert code == 2 and "must be rad/s or Hz (any case), got 'rpm'" in err
