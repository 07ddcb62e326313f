"""The ``pendpaper`` command line: figures, check, freq, help and version."""

from __future__ import annotations

import re
import subprocess
import sys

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
    from pendpaper import published

    def drifted(**kwargs):
        raise AssertionError("published numbers drifted from their expected status: ['x']")

    monkeypatch.setattr(published, "check", drifted)
    code, _, err = run(capsys, "check")
    assert code == 1 and "drifted" in err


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


def test_module_entry_point_and_light_import():
    probe = "import sys, pendpaper.cli; print('matplotlib' in sys.modules, 'sympy' in sys.modules)"
    light = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert light.stdout.split() == ["False", "False"]
    bad = subprocess.run([sys.executable, "-m", "pendpaper", "freq", "--masses", "0", "--lengths", "1"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "masses must be > 0" in bad.stderr and "Traceback" not in bad.stderr


def test_figures_writes_all_fifty(tmp_path, capsys):
    code, out, _ = run(capsys, "figures", "--out", str(tmp_path), "--dpi", "25", "--jobs", "2")
    assert code == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"fig{k:02d}.png" for k in range(1, 51)]
    assert all(p.stat().st_size > 1000 for p in tmp_path.iterdir())
    assert "wrote 50 figure(s)" in out
