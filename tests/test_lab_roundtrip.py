"""The notebooks in JupyterLab: opening and saving one changes no byte, running it gives the stored notebook, and
a reader there can read every number the text refers to.

JupyterLab renders ``{glue:text}`key:fmt``` as its source.  So each glued value is also shown under the cell that
glues it, as ``key:fmt = value`` exactly as the page shows it (``pendpaper._prose.glue`` displays it in a kernel;
the book removes those cells).  The browser tests start a real JupyterLab on 127.0.0.1 on a free port, on a
temporary copy of ``book/``, with Chromium driving it.
"""

from __future__ import annotations

import difflib
import json
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import nbformat
import pytest
from canonical import WALL_CLOCK, canonical
from jupyter_client.kernelspec import KernelSpecManager
from test_lab import stop_server

from pendpaper._prose import page_uses

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
JUPYTER = Path(sys.executable).with_name("jupyter")
STARTUP = 120  # seconds for Lab to answer; a bound on a hang, not a timing assertion
RUN = 1200  # seconds for Lab to run a notebook: a bound on a hang
RUN_IN_LAB = "01-introduction.ipynb"
"""The notebook the run-and-save test runs in Lab (whole, as a reader would): glued numbers and figures, and
short to run."""


def notebook(path: Path) -> dict:
    return json.loads(path.read_text(encoding="utf-8"))


def source(cell: dict) -> str:
    return "".join(cell["source"])


def serialized_kinds(path: Path) -> set[tuple[str, ...]]:
    """What in a notebook's file JupyterLab's serializer can treat differently: the kinds of cell, output, stream
    and MIME type, the metadata keys (notebook, cell, output; and one level into a cell's), the tags, the
    attachments, unexecuted code cells, text beyond ASCII, and a source that is empty or has no final newline."""
    nb, text = notebook(path), path.read_text(encoding="utf-8")
    kinds = {("notebook-metadata", key) for key in nb["metadata"]}
    if not text.isascii():
        kinds.add(("non-ascii",))
    for cell in nb["cells"]:
        meta = cell["metadata"]
        kinds.add(("cell", cell["cell_type"]))
        kinds |= {("cell-metadata", key) for key in meta}
        kinds |= {("cell-metadata", key, inner) for key, value in meta.items() if isinstance(value, dict)
                  for inner in value}
        kinds |= {("tag", tag) for tag in meta.get("tags", [])}
        if cell.get("attachments"):
            kinds.add(("attachments",))
        if not source(cell).endswith("\n"):
            kinds.add(("source", "no final newline" if cell["source"] else "empty"))
        if cell["cell_type"] != "code":
            continue
        if cell["execution_count"] is None:
            kinds.add(("unexecuted code",))
        for out in cell["outputs"]:
            kinds.add(("output", out["output_type"]))
            if out["output_type"] == "stream":
                kinds.add(("stream", out["name"]))
            kinds |= {("mime", mime) for mime in out.get("data", {})}
            kinds |= {("output-metadata", key) for key in out.get("metadata", {})}
    return kinds


def covering(paths: list[Path]) -> list[Path]:
    """The fewest notebooks (greedily: each time the one with most kinds not yet covered, the smaller file on a
    tie) whose :func:`serialized_kinds` together are every notebook's."""
    kinds = {path: serialized_kinds(path) for path in paths}
    left, chosen = set().union(*kinds.values()), []
    while left:
        best = max(paths, key=lambda p: (len(kinds[p] & left), -p.stat().st_size))
        chosen.append(best)
        left -= kinds[best]
    return sorted(chosen)


ROUND_TRIP = covering(NOTEBOOKS)
"""The notebooks opened and saved in Lab: between them, every kind of content any notebook holds (the serializer
is one; what differs between notebooks is what it is given)."""


def guard_lines(nb: dict) -> list[str]:
    """The guard cell's stored lines, multi-line values joined to their first line."""
    last = [c for c in nb["cells"] if c["cell_type"] == "code"][-1]
    text = "".join("".join(o.get("text", "")) for o in last["outputs"] if o["output_type"] == "stream")
    lines: list[str] = []
    for line in text.splitlines():
        if line.startswith(" ") and lines:
            lines[-1] += "\n" + line
        else:
            lines.append(line)
    return lines


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_the_kernelspec_is_the_one_lab_writes(path):
    """Lab rewrites the kernelspec from the kernel it starts: its name, display name and language."""
    kernelspec = notebook(path)["metadata"]["kernelspec"]
    spec = KernelSpecManager().get_kernel_spec(kernelspec["name"])
    assert kernelspec == {"display_name": spec.display_name, "language": spec.language, "name": kernelspec["name"]}


def test_the_language_info_is_the_one_the_kernel_reports():
    """Lab also rewrites language_info from the kernel's reply to kernel_info."""
    from ipc_kernel import IPCKernelManager

    names = {notebook(p)["metadata"]["kernelspec"]["name"] for p in NOTEBOOKS}
    assert len(names) == 1
    manager = IPCKernelManager(kernel_name=names.pop())
    manager.start_kernel()
    try:
        client = manager.client()
        client.start_channels()
        reply = client.kernel_info(reply=True, timeout=STARTUP)
        client.stop_channels()
    finally:
        manager.shutdown_kernel(now=True)
    for path in NOTEBOOKS:
        assert notebook(path)["metadata"]["language_info"] == reply["content"]["language_info"], path.name


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_every_number_the_text_shows_is_shown_beside_its_glue(path):
    """Under each glued value's cell: one line per use on the page, the guard's line (value as the page shows it)."""
    nb = notebook(path)
    uses = list(dict.fromkeys(page_uses("\n".join(source(c) for c in nb["cells"] if c["cell_type"] == "markdown"))))
    guard = {line.split(" = ", 1)[0]: line for line in guard_lines(nb)}
    beside = set()
    timed = {u.key for u in uses if " = a timing, make book checks it in " in guard[u.label]}  # wall-clock cells:
    for cell in nb["cells"]:  # their outputs are not stored
        if cell["cell_type"] != "code" or WALL_CLOCK in cell["metadata"].get("tags", []):
            continue
        outputs = cell["outputs"]
        for here, after in zip(outputs, [*outputs[1:], None], strict=False):
            key = here.get("metadata", {}).get("scrapbook", {}).get("name")
            if key is None:
                continue
            assert after is not None and after["output_type"] == "display_data", (path.name, key)
            assert "remove-cell" in cell["metadata"].get("tags", []), (path.name, key)
            shown = "".join(after["data"]["text/plain"])
            assert shown == "\n".join(guard[u.label] for u in uses if u.key == key), (path.name, key)
            beside.add(key)
    missing = {u.key for u in uses} - beside - timed
    assert not missing, f"{path.name}: shown in the text, never beside a glue call: {sorted(missing)}"


# --- In a real JupyterLab -----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def lab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[str, str, Path]]:
    """JupyterLab on 127.0.0.1, a free port, serving a temporary copy of book/: (base URL, token, the copy)."""
    tmp = tmp_path_factory.mktemp("lab")
    root = tmp / "repo"
    shutil.copytree(ROOT / "book", root / "book", ignore=shutil.ignore_patterns("_build", ".ipynb_checkpoints"))
    runtime = tmp / "runtime"
    env = {k: v for k, v in os.environ.items() if k not in {"DISPLAY", "WAYLAND_DISPLAY", "JUPYTER_PORT", "MPLBACKEND"}}
    env |= {"JUPYTER_RUNTIME_DIR": str(runtime), "JUPYTER_CONFIG_DIR": str(tmp / "config"),
            "PYTHONPATH": os.pathsep.join(filter(None, [str(ROOT / "src"), os.environ.get("PYTHONPATH")]))}
    token = "pendpaper-lab-roundtrip"
    command = [str(JUPYTER), "lab", "--ServerApp.ip=127.0.0.1", "--ServerApp.port=0", "--no-browser",
               f"--ServerApp.root_dir={root}", f"--IdentityProvider.token={token}",
               "--LabApp.expose_app_in_browser=True"]
    if os.geteuid() == 0:
        command.append("--allow-root")
    log = (tmp / "lab.log").open("w")
    proc = subprocess.Popen(command, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + STARTUP
        info = None
        while info is None:
            assert proc.poll() is None, f"jupyter lab exited with {proc.returncode}: see {log.name}"
            assert time.monotonic() < deadline, f"no JupyterLab server info within {STARTUP} s"
            found = next(runtime.glob("jpserver-*.json"), None) if runtime.is_dir() else None
            try:
                info = json.loads(found.read_text(encoding="utf-8")) if found else None
            except ValueError:
                info = None  # not yet written in full
            time.sleep(0.2)
        assert info["hostname"] == "127.0.0.1"
        yield f"http://127.0.0.1:{info['port']}", token, root
    finally:
        stop_server(proc)
        log.close()


PANEL = """(path) => [...window.jupyterapp.shell.widgets('main')].find(w => w.context && w.context.path === path)"""
"""The notebook's panel in Lab's main area, found by its path (not the current widget: Lab may restore others)."""

SETTLED = """async (path) => {
    // The notebook open, its kernel started and Lab done with what it writes from the kernel: the kernelspec
    // (from kernel.spec) and language_info (from kernel.info).  Lab's own handlers awaited these promises first,
    // so they have run when ours resume.
    const panel = (PANEL_FN)(path);
    await panel.context.ready;
    await panel.sessionContext.ready;
    const kernel = panel.sessionContext.session.kernel;
    await kernel.info;
    await kernel.spec;
    await new Promise(resolve => setTimeout(resolve, 0));
    return kernel.name;
}""".replace("PANEL_FN", PANEL)

RUN_ALL = """async (path) => {
    const app = window.jupyterapp;
    const panel = (PANEL_FN)(path);
    app.shell.activateById(panel.id);
    const ok = await app.commands.execute('notebook:run-all-cells');
    while (panel.sessionContext.session.kernel.status !== 'idle') {
        await new Promise(resolve => panel.sessionContext.statusChanged.connect(function done() {
            panel.sessionContext.statusChanged.disconnect(done); resolve(); }));
    }
    return ok !== false;
}""".replace("PANEL_FN", PANEL)

SAVE = """async (path) => {
    const panel = (PANEL_FN)(path);
    await panel.context.save();
    return panel.context.model.dirty;
}""".replace("PANEL_FN", PANEL)


@pytest.fixture(scope="module")
def lab_page(chromium, lab):
    """One JupyterLab page for the module's notebooks (Lab's application is loaded once, as a reader's tab is):
    each test opens its notebook in it and closes it again, its kernel shut down."""
    base, token, _root = lab
    context = chromium.new_context(viewport={"width": 1366, "height": 900})
    context.set_default_timeout(STARTUP * 1000)
    page = context.new_page()
    page.goto(f"{base}/lab/tree/book?reset&token={token}")  # reset: no tabs restored from a workspace
    page.wait_for_function("() => window.jupyterapp")
    page.evaluate("async () => { await window.jupyterapp.started; await window.jupyterapp.restored; }")
    yield page
    context.close()


def _open(page, name: str) -> None:
    """Open ``book/name`` in Lab (File > Open's command) and wait until its kernel runs and Lab wrote from it."""
    path = f"book/{name}"
    page.evaluate("async (path) => { await window.jupyterapp.commands.execute('docmanager:open', {path}); }", path)
    page.wait_for_function(f"(path) => ({PANEL})(path) && ({PANEL})(path).sessionContext", arg=path)
    assert page.evaluate(SETTLED, path)


def _close(page, name: str) -> None:
    """Shut the notebook's kernel down and close its tab, unsaved changes dropped."""
    page.evaluate(f"""async (path) => {{
        const panel = ({PANEL})(path);
        await panel.sessionContext.shutdown();
        panel.context.model.dirty = false;
        panel.close();
    }}""", f"book/{name}")


def test_the_round_trip_covers_what_every_notebook_holds():
    assert set().union(*map(serialized_kinds, ROUND_TRIP)) == set().union(*map(serialized_kinds, NOTEBOOKS))
    assert len(ROUND_TRIP) < len(NOTEBOOKS)


@pytest.mark.browser
@pytest.mark.xdist_group("lab")  # one JupyterLab for the module (stage 2 runs --dist loadgroup)
@pytest.mark.parametrize("path", ROUND_TRIP, ids=lambda p: p.name)
def test_opening_and_saving_in_lab_changes_no_byte(lab_page, lab, path):
    saved = lab[2] / "book" / path.name
    before = saved.stat().st_mtime_ns
    _open(lab_page, path.name)
    try:
        assert lab_page.evaluate(SAVE, f"book/{path.name}") is False
    finally:
        _close(lab_page, path.name)
    assert saved.stat().st_mtime_ns != before, "Lab did not write the file"
    committed, written = path.read_bytes(), saved.read_bytes()
    if written != committed:
        first = next(i for i, (a, b) in enumerate(zip(committed, written, strict=False)) if a != b)
        lines = (committed.decode().splitlines(), written.decode().splitlines())
        diff = list(difflib.unified_diff(*lines, lineterm="", n=0))
        pytest.fail(f"{path.name}: JupyterLab's save changed the bytes ({len(committed)} -> {len(written)} bytes, "
                    f"first difference at byte {first}):\n" + "\n".join(diff[:20]))


@pytest.mark.browser
@pytest.mark.xdist_group("lab")
def test_running_and_saving_in_lab_gives_the_stored_notebook(lab_page, lab):
    """Run all in Lab, save: the canonical form of what Lab wrote is the committed notebook (to the tolerance
    fresh_notebooks allows for the machine's bytes: PNG pixels, glued numbers' last digits), and Lab showed the
    numbers of the text beside the cells that compute them."""
    from fresh_notebooks import _same_showing, _stored

    path = ROOT / "book" / RUN_IN_LAB
    page = lab_page
    _open(page, RUN_IN_LAB)
    try:
        page.set_default_timeout(RUN * 1000)
        assert page.evaluate(RUN_ALL, f"book/{RUN_IN_LAB}") is True
        assert page.evaluate(SAVE, f"book/{RUN_IN_LAB}") is False
        shown = page.locator(".jp-OutputArea-output").all_inner_texts()
    finally:
        page.set_default_timeout(STARTUP * 1000)
        _close(page, RUN_IN_LAB)
    saved = lab[2] / "book" / RUN_IN_LAB
    ran = nbformat.reads(canonical(saved), as_version=4)
    committed = nbformat.read(path, as_version=4)
    assert ran.metadata == committed.metadata
    assert [c.source for c in ran.cells] == [c.source for c in committed.cells]
    for number, (fresh, stored) in enumerate(zip(ran.cells, committed.cells, strict=True)):
        if stored.cell_type == "code":
            assert _stored(fresh) == _stored(stored) or _same_showing(fresh, stored), f"cell {number}"
    text = "\n".join(shown)
    for line in guard_lines(notebook(path)):
        assert line in text, f"Lab does not show {line!r}"
