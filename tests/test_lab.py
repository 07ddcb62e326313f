"""Running the notebooks: `make lab` (JupyterLab, pinned), the kernels it offers, and the `notebooks` extra.

The extra must install whatever the notebooks import, directly in their code cells or through the package, for
`pip install -e ".[notebooks]"` to run every notebook; `make lab` must serve on 127.0.0.1 only, with the
project's interpreter behind the kernel the notebooks name and behind "pendpaper".
"""

from __future__ import annotations

import ast
import json
import os
import re
import signal
import subprocess
import sys
import time
import tomllib
import urllib.request
from importlib import metadata
from pathlib import Path

import psutil
import pytest
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import KernelManager
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
VENV_PYTHON = Path(sys.prefix) / "bin" / "python"
STARTUP = 120  # seconds allowed for `make lab` to answer; a bound on a hang, not a timing assertion


def pinned(name: str) -> str:
    """The version requirements.txt pins for ``name``."""
    for line in (ROOT / "requirements.txt").read_text(encoding="utf-8").splitlines():
        if "==" in line and canonicalize_name(line.split("==")[0]) == canonicalize_name(name):
            return line.split("==")[1].strip()
    raise AssertionError(f"{name} is not pinned in requirements.txt")


def top_level_imports(source: str) -> set[str]:
    """Top-level names of the absolute imports in Python ``source`` (IPython magics and shell lines dropped)."""
    code = "\n".join(line for line in source.splitlines() if not line.lstrip().startswith(("%", "!")))
    names = set()
    for node in ast.walk(ast.parse(code)):
        if isinstance(node, ast.Import):
            names |= {alias.name.partition(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.partition(".")[0])
    return names


def third_party(modules: set[str]) -> set[str]:
    return {m for m in modules if m not in sys.stdlib_module_names and m != "pendpaper" and not m.startswith("_")}


def notebook_imports() -> set[str]:
    modules = set()
    for path in NOTEBOOKS:
        for cell in json.loads(path.read_text(encoding="utf-8"))["cells"]:
            if cell["cell_type"] == "code":
                modules |= top_level_imports("".join(cell["source"]))
    return third_party(modules)


def package_imports() -> set[str]:
    modules = set()
    for path in (ROOT / "src" / "pendpaper").rglob("*.py"):
        modules |= top_level_imports(path.read_text(encoding="utf-8"))
    return third_party(modules)


def declared(extra: str) -> set[str]:
    """Distributions that `pip install -e ".[extra]"` asks for by name: base dependencies and the extra, with the
    extras it names of pendpaper itself."""
    extras = PYPROJECT["project"]["optional-dependencies"]
    names, todo, seen = set(), [*PYPROJECT["project"]["dependencies"], *extras[extra]], set()
    while todo:
        req = Requirement(todo.pop())
        if canonicalize_name(req.name) == "pendpaper":
            for name in req.extras - seen:
                seen.add(name)
                todo.extend(extras[name])
        else:
            names.add(canonicalize_name(req.name))
    return names


def with_requirements(names: set[str]) -> set[str]:
    """``names`` and everything their installed metadata requires, transitively (markers for no extra)."""
    closure, todo = set(), list(names)
    while todo:
        name = todo.pop()
        if name in closure:
            continue
        closure.add(name)
        for text in metadata.requires(name) or []:
            req = Requirement(text)
            if req.marker is None or req.marker.evaluate({"extra": ""}):
                todo.append(canonicalize_name(req.name))
    return closure


def distributions(module: str) -> set[str]:
    return {canonicalize_name(d) for d in metadata.packages_distributions().get(module, [])}


def test_the_notebooks_import_something_third_party():
    """A guard on the parser below: the notebooks' imports are found."""
    assert len(NOTEBOOKS) >= 16
    assert {"numpy", "scipy", "sympy", "IPython"} <= notebook_imports()


@pytest.mark.slow
def test_the_notebooks_extra_names_every_module_the_notebooks_import():
    names = declared("notebooks")
    missing = {m: sorted(distributions(m)) for m in notebook_imports() if not distributions(m) & names}
    assert not missing, f"the notebooks import these, which the notebooks extra does not name: {missing}"


@pytest.mark.slow
def test_the_notebooks_extra_installs_every_module_the_package_imports():
    """What the notebooks reach through pendpaper (myst_nb for glue, matplotlib, sympy, ...) comes with the extra."""
    closure = with_requirements(declared("notebooks"))
    missing = {m: sorted(distributions(m)) for m in package_imports() if not distributions(m) & closure}
    assert not missing, f"pendpaper imports these, which the notebooks extra does not install: {missing}"
    assert {"myst-nb", "ipykernel", "jupyterlab"} <= declared("notebooks")


def stop_server(proc: subprocess.Popen) -> None:
    """Stop a server started in its own process group: SIGTERM, then SIGKILL if it has not gone in 30 s."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)


def test_the_pendpaper_kernelspec_is_this_environment():
    spec = KernelSpecManager().get_kernel_spec("pendpaper")
    assert Path(spec.resource_dir).is_relative_to(Path(sys.prefix) / "share" / "jupyter" / "kernels")
    assert Path(spec.argv[0]) == VENV_PYTHON
    assert "ipykernel_launcher" in spec.argv


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_the_kernel_each_notebook_names_runs_this_interpreter(path):
    """The notebooks name "python3"; under the environment's Jupyter that launches the environment's python."""
    name = json.loads(path.read_text(encoding="utf-8"))["metadata"]["kernelspec"]["name"]
    command = KernelManager(kernel_name=name).format_kernel_cmd()
    assert Path(command[0]) in {Path(sys.executable), VENV_PYTHON}


def _get(url: str, token: str, method: str = "GET", body: dict | None = None) -> tuple[int, bytes]:
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(url, data=data, method=method, headers={"Authorization": f"token {token}"})
    with urllib.request.urlopen(request, timeout=30) as answer:
        return answer.status, answer.read()


def _wait(what: str, probe, deadline: float, proc: subprocess.Popen):
    while True:
        assert proc.poll() is None, f"`make lab` exited with {proc.returncode} before {what}"
        result = probe()
        if result:
            return result
        assert time.monotonic() < deadline, f"`make lab`: no {what} within {STARTUP} s"
        time.sleep(0.2)


@pytest.mark.slow
def test_make_lab_serves_the_book_on_localhost_with_the_project_kernels(tmp_path):
    """`make lab` on a port the system picks: bound to 127.0.0.1, at the repository root, the URL printed, the
    kernelspecs served, the pinned JupyterLab (its page's appVersion), and a "python3" kernel (the one the notebooks
    name) started with this interpreter."""
    runtime = tmp_path / "runtime"
    env = {k: v for k, v in os.environ.items() if k not in {"DISPLAY", "WAYLAND_DISPLAY", "JUPYTER_PORT"}}
    env |= {"JUPYTER_RUNTIME_DIR": str(runtime), "JUPYTER_CONFIG_DIR": str(tmp_path / "config")}
    log = (tmp_path / "lab.log").open("w+")
    # -o: take the environment as set up (the test runs inside it); LAB_PORT=0: a free port, no race for one.
    proc = subprocess.Popen(["make", "--no-print-directory", "-o", ".venv/.pendpaper-installed", "lab", "LAB_PORT=0"],
                            cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + STARTUP
        info_file = _wait("server info file", lambda: next(runtime.glob("jpserver-*.json"), None), deadline, proc)

        def server_info():
            try:
                return json.loads(info_file.read_text(encoding="utf-8"))
            except ValueError:  # not yet written in full
                return None

        info = _wait("server info", server_info, deadline, proc)
        assert info["hostname"] == "127.0.0.1"
        assert Path(info["root_dir"]) == ROOT
        base, token = f"http://127.0.0.1:{info['port']}", info["token"]

        def status():
            try:
                return _get(f"{base}/api/status", token)[0] == 200
            except OSError:
                return False

        _wait("answer from /api/status", status, deadline, proc)
        log.seek(0)
        assert f"{base}/lab/tree/book?token={token}" in log.read()

        specs = json.loads(_get(f"{base}/api/kernelspecs", token)[1])["kernelspecs"]
        assert Path(specs["pendpaper"]["spec"]["argv"][0]) == VENV_PYTHON
        status_code, page = _get(f"{base}/lab/tree/book", token)
        assert status_code == 200
        assert f'"appVersion": "{pinned("jupyterlab")}"' in page.decode()

        status_code, body = _get(f"{base}/api/kernels", token, "POST", {"name": "python3"})
        assert status_code == 201
        kernel = json.loads(body)["id"]
        server = psutil.Process(info["pid"])

        def kernel_process():
            for child in server.children(recursive=True):
                try:
                    command = child.cmdline()
                except psutil.Error:
                    continue
                if "ipykernel_launcher" in command:
                    return command
            return None

        command = _wait("kernel process", kernel_process, deadline, proc)
        assert Path(command[0]) in {Path(sys.executable), VENV_PYTHON}
        assert _get(f"{base}/api/kernels/{kernel}", token, "DELETE")[0] == 204
        try:
            _get(f"{base}/api/shutdown", token, "POST", {})
        except OSError:
            pass  # the server may close the connection as it stops
        assert proc.wait(timeout=60) == 0
    finally:
        stop_server(proc)
        log.close()


def test_make_lab_binds_to_localhost():
    """The recipe itself, as make would run it: 127.0.0.1, never all interfaces."""
    done = subprocess.run(["make", "-n", "-o", ".venv/.pendpaper-installed", "lab"], cwd=ROOT, capture_output=True,
                          text=True, timeout=60, check=True)
    assert re.search(r"jupyter lab .*--ServerApp\.ip=127\.0\.0\.1", done.stdout)
    assert "0.0.0.0" not in done.stdout
