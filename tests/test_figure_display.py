"""A figure shows itself: in a fresh Jupyter kernel with no set-up, and without filling pyplot in a script."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

pytestmark = pytest.mark.slow


def run_cell(code: str) -> list[dict]:
    """The outputs of ``code`` run as one cell in a fresh IPython kernel (the default backend, no magic)."""
    from ipc_kernel import IPCKernelManager

    manager = IPCKernelManager(kernel_name="python3")
    env = {key: value for key, value in os.environ.items() if key != "MPLBACKEND"}  # the kernel's own default
    manager.start_kernel(env=env)
    client = manager.client()
    client.start_channels()
    try:
        client.wait_for_ready(timeout=120)
        outputs = []

        def keep(message: dict) -> None:
            if message["msg_type"] in ("execute_result", "display_data", "error", "stream"):
                outputs.append({"type": message["msg_type"], **message["content"]})

        reply = client.execute_interactive(code, output_hook=keep, timeout=240)
        assert reply["content"]["status"] == "ok", outputs
        return outputs
    finally:
        client.stop_channels()
        manager.shutdown_kernel(now=True)


def test_a_figure_is_a_png_in_a_fresh_kernel():
    outputs = run_cell("from pendpaper import figures\nfigures.fig12()")
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    assert len(images) == 1, outputs  # shown once, as the cell's value
    assert images[0]["type"] == "execute_result"


def test_a_figure_shows_once_after_pyplot_and_inline():
    outputs = run_cell("%matplotlib inline\nimport matplotlib.pyplot as plt\nfrom pendpaper import figures\n"
                       "figures.fig12()")
    assert sum("image/png" in o.get("data", {}) for o in outputs) == 1, outputs


def test_figures_drawn_in_a_script_stay_out_of_pyplot():
    script = textwrap.dedent("""
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from pendpaper import figures
        for _ in range(3):
            fig = figures.fig12()
            fig.savefig(__import__("io").BytesIO(), format="png")
        fig.show(warn=False)  # joins pyplot only when shown
        print(len(plt.get_fignums()), plt.gcf() is fig)
        """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True, timeout=300)
    assert done.stdout.split() == ["1", "True"], done.stderr


def test_a_heat_map_drawn_on_its_own_axes_shows_in_a_fresh_kernel():
    """``Sensitivity.plot()`` without ``ax`` draws through pyplot, as ``pandas``' ``.plot()`` does: the kernel's
    backend shows the figure at the end of the cell."""
    outputs = run_cell("import pendpaper as pp\npp.sweep.sensitivity(pp.Chain.uniform(2, 'fixed')).plot()")
    assert sum("image/png" in o.get("data", {}) for o in outputs) == 1, outputs


def test_show_hands_the_figure_to_the_kernels_backend_once():
    outputs = run_cell("from pendpaper import figures\nfig = figures.fig12()\nfig.show()\n"
                       "import matplotlib.pyplot as plt\nprint(len(plt.get_fignums()))")
    assert [o["type"] for o in outputs if "image/png" in o.get("data", {})] == ["display_data"], outputs
    assert [o["text"] for o in outputs if o["type"] == "stream"] == ["0\n"]  # the inline backend closes it
