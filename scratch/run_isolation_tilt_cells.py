"""Assemble book/isolation.ipynb with the cells of scratch/isolation_tilt_cells.py pasted in, and run it here.

Every code cell is executed in one namespace, in page order (myst_nb's glue is a no-op outside Jupyter);
the new figure is written to scratch/isolation_tilt.png, and the chapter's last cell, prose.check, then
runs on the assembled page: every number the new prose shows must be glued, and every glued one shown.
With ``--write PATH`` the assembled notebook (no outputs) is saved to PATH as well.
"""

import copy
import json
import os
import re
import sys
import tempfile
from pathlib import Path

import myst_nb

ROOT = Path(__file__).resolve().parent.parent
CELLS = ROOT / "scratch" / "isolation_tilt_cells.py"
OLD_SENTENCE = ("Far below them $1 - H \\approx (\\omega/\\omega_1)^2$ up to a constant: the sensor measures\n"
                "acceleration.")


def pieces() -> dict[str, str]:
    """The cells of the scratch file by name (CELL 1 ADDITION, ..., TILT-5), comments of markdown stripped."""
    out = {}
    for part in re.split(r"^# %%.*$", CELLS.read_text(), flags=re.M)[1:]:
        lines = part.strip("\n").splitlines()
        name = re.match(r"# ((?:CELL \d \w+)|(?:TILT-\d))", lines[0]).group(1)
        body = lines[1:]
        if name in ("CELL 7", "TILT-1", "TILT-5") or name.startswith("CELL 7"):
            text = "\n".join(line[2:] if line.startswith("# ") else line.lstrip("#") for line in body)
            out[name] = text.strip("\n") + "\n"
        else:
            out[name] = "\n".join(line for line in body if not line.startswith("# Cell metadata")
                                  and not line.startswith("# {") and not line.startswith("#  ")) + "\n"
    return out


def cell(kind: str, source: str, metadata: dict | None = None) -> dict:
    c = {"cell_type": kind, "metadata": metadata or {}, "source": source.splitlines(keepends=True)}
    if kind == "code":
        c.update(outputs=[], execution_count=None)
    return c


def assemble() -> dict:
    nb = json.loads((ROOT / "book" / "isolation.ipynb").read_text())
    p = pieces()
    cells = copy.deepcopy(nb["cells"])
    src1 = "".join(cells[1]["source"])
    old = next(line for line in src1.splitlines() if line.startswith("from pendpaper.response import"))
    imports = "\n".join(line for line in p["CELL 1 ADDITION"].splitlines() if not line.startswith("#")).strip()
    cells[1]["source"] = src1.replace(old, imports).splitlines(keepends=True)
    md7 = "".join(cells[7]["source"])
    assert OLD_SENTENCE in md7, "cell 7 no longer holds the 'up to a constant' sentence"
    replacement = p["CELL 7 REPLACEMENT"].split("\n", 2)[2]  # drop the cell's title line and the blank after it
    cells[7]["source"] = md7.replace(OLD_SENTENCE, replacement.strip()).splitlines(keepends=True)
    src8 = "".join(cells[8]["source"])
    addition = "\n".join(line for line in p["CELL 8 ADDITION"].splitlines() if not line.startswith("#"))
    cells[8]["source"] = src8.replace("chain3 = chains[3]\n", "chain3 = chains[3]\n" + addition.strip() + "\n",
                                      1).splitlines(keepends=True)
    caption = ("The paper's baseline triple pendulum on a tilting platform (1 kg, 1 m, hinges k_r = 1 and 30 N m/rad), "
               "structural damping eta = 0.001. Left: ground transmissibility, platform held level. Middle: bottom "
               "bob per radian of tilt, in the laboratory (solid) and as a displacement sensor on the platform reads "
               "it (dashed); dotted: the lever arm L of a rigid tilt. Right: the ground acceleration that the "
               "platform sensor cannot tell from one radian of tilt; dotted: g, the low-frequency tilt-horizontal "
               "coupling, and L omega^2.")
    new = [cell("markdown", p["TILT-1"].replace("TILT-1 (markdown)\n\n", "")),
           cell("code", p["TILT-2"], {"mystnb": {"figure": {"caption": caption, "name": "isolation-fig-tilt"}}}),
           cell("code", p["TILT-3"]), cell("code", p["TILT-4"]),
           cell("markdown", p["TILT-5"].replace("TILT-5 (markdown)\n\n", ""))]
    nb["cells"] = cells[:9] + new + cells[9:]
    return nb


def main() -> None:
    myst_nb.glue = lambda *args, **kwargs: None  # no kernel to glue into
    nb = assemble()
    if "--write" in sys.argv:
        Path(sys.argv[sys.argv.index("--write") + 1]).write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "isolation.ipynb"
        path.write_text(json.dumps(nb))
        cwd = os.getcwd()
        os.chdir(tmp)
        try:
            namespace: dict = {}
            for c in nb["cells"]:
                if c["cell_type"] != "code":
                    continue
                source = "".join(c["source"])
                exec(source.replace("notebook_setup()", ""), namespace)
                if c["metadata"].get("mystnb", {}).get("figure", {}).get("name") == "isolation-fig-tilt":
                    namespace["fig"].savefig(ROOT / "scratch" / "isolation_tilt.png", dpi=150, bbox_inches="tight")
        finally:
            os.chdir(cwd)


if __name__ == "__main__":
    main()
