"""pytest plugin: nbval's notebook kernels talk over Unix sockets (tools/ipc_kernel.py says why).

nbval builds its ``KernelManager`` without configuration (``nbval.kernel.start_new_kernel``), so the plugin
replaces the class nbval uses.  Loaded for every run by ``-p nbval_ipc`` in pyproject's ``addopts``.
"""

import nbval.kernel
from ipc_kernel import IPCKernelManager

nbval.kernel.KernelManager = IPCKernelManager
