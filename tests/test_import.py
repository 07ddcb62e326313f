"""`import pendpaper` stays light: numpy and scipy only, well under a second."""

import json
import subprocess
import sys

PROBE = """
import json, sys, time
t = time.perf_counter()
import pendpaper
elapsed = time.perf_counter() - t
heavy = sorted(m for m in ("sympy", "matplotlib", "IPython", "myst_nb") if m in sys.modules)
print(json.dumps({"elapsed": elapsed, "heavy": heavy, "all": pendpaper.__all__}))
"""


def test_import_loads_numpy_and_scipy_only_and_is_fast():
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    info = json.loads(out.stdout)
    assert info["heavy"] == []
    assert info["elapsed"] < 1.0
    assert {"Chain", "natural_frequencies", "modes"} <= set(info["all"])
