"""The package as users install it: the sdist and the wheel that ``make dist`` builds (project issue 20, item 9).

The wheel is built the way ``make dist`` builds it (``python -m build --no-isolation``: the pinned setuptools of
the environment, offline), from a copy of the files an sdist takes, so the work tree is left as it was.  It is
checked by twine and installed into a fresh virtual environment of each tested Python (this one, and
Debian's ``/usr/bin/python3`` where it is another version) -- no system site packages, so ``pendpaper``
there can only be the wheel's -- with its dependencies from uv's cache (``--offline``, the versions
``requirements.txt`` pins).  README's "Use" block then runs in that environment.
"""

from __future__ import annotations

import os
import platform
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
DEBIAN_PYTHON = Path("/usr/bin/python3")  # Debian 12's python3 (3.11.2), where the machine has it
PACKAGE_DATA = ["pendpaper/py.typed", "pendpaper/figures/studies.toml", "pendpaper/data/published.toml",
                "pendpaper/data/claims.toml"]


def readme_block(section: str) -> str:
    """The first ``python`` code block under README's heading ``section``."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    body = text.split(f"\n## {section}\n", 1)[1].split("\n## ", 1)[0]
    return re.search(r"```python\n(.*?)```", body, flags=re.DOTALL).group(1)


def run(*command: str | Path, **kwargs: object) -> subprocess.CompletedProcess:
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True, timeout=600, **kwargs)
    assert done.returncode == 0, f"{command} failed:\n{done.stdout}\n{done.stderr}"
    return done


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The sdist and the wheel, built as ``make dist`` builds them, in a folder of their own."""
    tree = tmp_path_factory.mktemp("tree")
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy(ROOT / name, tree / name)
    shutil.copytree(ROOT / "src", tree / "src", ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    out = tmp_path_factory.mktemp("dist")
    run(sys.executable, "-m", "build", "--no-isolation", "--outdir", out, tree)
    return out


def version(python: str | Path) -> str:
    """``"3.11.7"``: the version of the interpreter ``python``."""
    return run(python, "-c", "import platform; print(platform.python_version())").stdout.strip()


def interpreters() -> list[str]:
    """The Pythons the wheel is tested with: this one, and Debian's ``/usr/bin/python3`` if it is another version."""
    out = [sys.executable]
    if DEBIAN_PYTHON.is_file() and version(DEBIAN_PYTHON) != platform.python_version():
        out.append(str(DEBIAN_PYTHON))
    return out


INTERPRETERS = interpreters()


@pytest.fixture(scope="module", params=INTERPRETERS, ids=[version(p) for p in INTERPRETERS])
def venv(request: pytest.FixtureRequest, dist: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A fresh virtual environment of each tested interpreter with the wheel installed; return its python."""
    home = tmp_path_factory.mktemp("venv")
    run(request.param, "-m", "venv", "--without-pip", home)
    python = home / "bin" / "python"
    (wheel,) = dist.glob("*.whl")
    run(BIN / "uv", "pip", "install", "--quiet", "--offline", "--python", python, "-c", ROOT / "requirements.txt",
        wheel)
    return python


@pytest.mark.slow
def test_make_dist_builds_an_sdist_and_a_wheel_that_twine_passes(dist: Path) -> None:
    assert sorted(p.name for p in dist.iterdir()) == ["pendpaper-0.1.0-py3-none-any.whl", "pendpaper-0.1.0.tar.gz"]
    done = run(BIN / "twine", "check", "--strict", *sorted(dist.iterdir()))
    assert done.stdout.count("PASSED") == 2


@pytest.mark.slow
def test_the_wheel_holds_the_package_data_and_the_command(dist: Path) -> None:
    (wheel,) = dist.glob("*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    tomls = sorted(str(p.relative_to(ROOT / "src")) for p in (ROOT / "src").rglob("*.toml"))
    assert tomls and set(tomls) <= set(names)  # every data file of the tree, the errata files included
    assert set(PACKAGE_DATA) <= set(names)
    assert not [n for n in names if n.startswith(("tests/", "book/", "tools/"))]
    book_tooling = ("ledger", "printed")  # the equation ledger and the paper's printed equations (book/_lib)
    assert not [n for n in names if n.startswith("pendpaper/symbolic/") and any(t in n for t in book_tooling)]
    # what the derivations teach is installed
    assert {"pendpaper/symbolic/_lagrange.py", "pendpaper/symbolic/_kinematics.py"} <= set(names)
    entry = zipfile.ZipFile(wheel).read("pendpaper-0.1.0.dist-info/entry_points.txt").decode()
    assert "pendpaper = pendpaper.cli:main" in entry


@pytest.mark.slow
def test_readme_use_the_package_runs_in_a_fresh_environment(venv: Path, tmp_path: Path) -> None:
    """README's block, run by the fresh environment's python in an empty folder: the wheel's pendpaper."""
    script = tmp_path / "use.py"
    script.write_text("import pendpaper\nprint(pendpaper.__file__)\n" + readme_block("Use"),
                      encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    done = run(venv, script, cwd=tmp_path, env={**env, "MPLBACKEND": "Agg"})
    location = Path(done.stdout.splitlines()[0])
    assert location.is_relative_to(venv.parent.parent) and "site-packages" in location.parts
    assert re.search(r"^\d+ numbers: \d+ reproduced, \d+ discrepancies$", done.stdout, flags=re.MULTILINE)


@pytest.mark.slow
def test_the_command_line_of_the_wheel(venv: Path, tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    done = run(venv.parent / "pendpaper", "freq", "--pivot", "cart", "--masses", "1,1", "--lengths", "1,1",
               cwd=tmp_path, env=env)
    assert done.stdout.split()[-4:] == ["3.527", "mode", "2", "6.813"]


def test_readme_names_the_pythons_that_are_tested() -> None:
    """README says which Pythons the tests run on: this one (the suite) and those the wheel is tested with."""
    text = " ".join((ROOT / "README.md").read_text(encoding="utf-8").split())
    for python in INTERPRETERS:
        assert f"{version(python)}" in text, f"README does not name the tested Python {version(python)} ({python})"
    assert "Debian 13's" not in text  # 3.11.2 is Debian 12's python3


@pytest.mark.slow
def test_the_wheel_without_its_extras_says_which_to_install(venv: Path, tmp_path: Path) -> None:
    """The wheel brings numpy and scipy only: what needs matplotlib says so in one line, the command line too."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    line = "pendpaper.figures needs matplotlib: pip install 'pendpaper[figures]'"
    done = subprocess.run([str(venv), "-c", "from pendpaper import figures"], capture_output=True, text=True,
                          cwd=tmp_path, env=env, timeout=300)
    assert done.returncode == 1 and done.stderr.splitlines()[-1] == f"ModuleNotFoundError: {line}", done.stderr
    done = subprocess.run([str(venv.parent / "pendpaper"), "figures", "--only", "12", "--out", "figs"],
                          capture_output=True, text=True, cwd=tmp_path, env=env, timeout=300)
    assert (done.returncode, done.stderr) == (2, f"pendpaper figures: error: {line}\n")
    assert not (tmp_path / "figs").exists()
