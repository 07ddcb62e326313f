"""`import pendpaper` stays light: numpy and scipy only (its time is in the benchmark, not here)."""

import json
import subprocess
import sys

PROBE = """
import json, sys
import pendpaper
heavy = sorted(m for m in ("sympy", "matplotlib", "IPython", "myst_nb", "mpmath") if m in sys.modules)
print(json.dumps({"heavy": heavy, "all": pendpaper.__all__}))
"""


def test_import_loads_numpy_and_scipy_only():
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    info = json.loads(out.stdout)
    assert info["heavy"] == []
    assert {"Chain", "natural_frequencies", "modes"} <= set(info["all"])
