"""Without an optional dependency, what needs it raises one line naming the extra that installs it."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

BLOCK = "import sys\nsys.modules[{module!r}] = None  # as if not installed\n"

CASES = {  # missing module -> (what the reader runs, the one line)
    "matplotlib": ("from pendpaper import figures",
                   "pendpaper.figures needs matplotlib: pip install 'pendpaper[figures]'"),
    "matplotlib.pyplot": ("import pendpaper as pp\npp.sweep.sensitivity(pp.Chain.uniform(2, 'fixed')).plot()",
                          "Sensitivity.plot() needs matplotlib: pip install 'pendpaper[figures]'"),
    "sympy": ("import pendpaper.symbolic", "pendpaper.symbolic needs sympy: pip install 'pendpaper[symbolic]'"),
    "control": ("import pendpaper as pp\npp.feedback.lqr(pp.Chain.uniform(2, 'cart'))",
                "pendpaper.feedback needs python-control: pip install 'pendpaper[control]'"),
    "mpmath": ("import pendpaper as pp\npp.testing.reference_frequencies(pp.Chain.uniform(2, 'fixed'), [0])",
               "pendpaper.testing needs mpmath: pip install 'pendpaper[testing]'"),
}


def run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


def test_each_missing_dependency_is_one_line_naming_its_extra():
    checks = "\n".join(textwrap.dedent(f"""
        try:
            exec({code!r}, {{}})
        except ModuleNotFoundError as error:
            print(type(error.__cause__).__name__, '|', error.name, '|', error)
        else:
            print('no error')
        """) for code, _ in CASES.values())
    blocks = "".join(BLOCK.format(module=module) for module in CASES)
    lines = run(blocks + checks).stdout.splitlines()
    expected = [f"ModuleNotFoundError | {module.partition('.')[0]} | {line}" for module, (_, line) in CASES.items()]
    assert lines == expected


def test_the_command_line_prints_the_line_and_exits_2():
    done = run(BLOCK.format(module="matplotlib") + "from pendpaper.cli import main\n"
               "raise SystemExit(main(['figures', '--only', '12', '--out', 'unused']))")
    assert done.returncode == 2
    assert done.stderr == "pendpaper figures: error: " + CASES["matplotlib"][1] + "\n"


@pytest.mark.parametrize("module", ["matplotlib", "sympy"])
def test_import_pendpaper_needs_neither(module):
    code = "import pendpaper as pp\nprint(pp.natural_frequencies(pp.Chain.uniform(1, 'fixed')))"
    done = run(BLOCK.format(module=module) + code)
    assert done.returncode == 0, done.stderr
