"""A Jupyter kernel manager whose channels are Unix sockets in a folder of the kernel's own.

jupyter_client picks TCP ports by binding port 0 and closing the socket before the kernel binds it; in the
window between, another process (the other test worker's kernel, Chromium, the browser test's HTTP server) can
take the port, and the kernel dies before it replies to ``kernel_info``.  With ``transport="ipc"`` every channel
is a Unix socket, and with the socket prefix (``ip``) in a fresh private folder, absolute so that the kernel
(started in the notebook's folder) and the client agree on it, no two kernels can collide.

Used by nbval (``tests/nbval_ipc.py``) and by ``make notebooks`` (``tools/canonical.py``).
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from jupyter_client.manager import KernelManager
from traitlets import default


class IPCKernelManager(KernelManager):
    """A kernel manager whose channels are Unix sockets in a fresh private folder."""

    @default("transport")
    def _transport_default(self) -> str:
        return "ipc"

    @default("ip")
    def _ip_default(self) -> str:
        self._socket_folder = Path(tempfile.mkdtemp(prefix="pendpaper-kernel-"))
        return str(self._socket_folder / "kernel")

    def cleanup_resources(self, restart: bool = False) -> None:
        """Remove the connection file and sockets, and (unless restarting) the socket folder."""
        super().cleanup_resources(restart=restart)
        folder = getattr(self, "_socket_folder", None)
        if folder is not None and not restart:
            shutil.rmtree(folder, ignore_errors=True)
