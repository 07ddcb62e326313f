"""Refuse work that cannot fit in this machine's memory, before anything is allocated.

A chain of ``n`` links costs a fixed number of bytes per link, measured with
``tracemalloc`` on the structured solvers (NumPy reports its allocations to it):
about 50 for the chain itself, 320 for the frequencies of a fixed or cart chain,
1,800 for those of a tilt chain (the banded solver), and 40 more per mode shape.
Solvers that keep an ``n x n`` matrix (``method="dense"``, many shapes of a tilt
chain) cost ``8 n^2`` bytes a copy.  :func:`affordable` compares the estimate with
the memory the operating system says is available (``MemAvailable`` of
``/proc/meminfo``, else the free physical pages) and raises a :class:`MemoryError`
naming both; where neither can be read, nothing is refused.  Work under
:data:`UNCHECKED_BYTES` is not checked (the interpreter alone holds more; reading
``/proc/meminfo`` would cost a small chain's solve about a sixth of its time).
"""

from __future__ import annotations

import os
from pathlib import Path

CHAIN_BYTES_PER_LINK = 50
FREQUENCY_BYTES_PER_LINK = {"fixed": 320, "cart": 320, "tilt": 1800}
SHAPE_BYTES_PER_LINK = 40
UNCHECKED_BYTES = 2**24  # 16 MiB


def available() -> int | None:
    """Bytes of memory available to a new allocation, or None where the system does not say."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_AVPHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return None


def _size(count: float) -> str:
    for unit, scale in (("TB", 1e12), ("GB", 1e9), ("MB", 1e6)):
        if count >= scale:
            return f"{count / scale:.3g} {unit}"
    return f"{count:.0f} bytes"


def affordable(what: str, needed: float) -> None:
    """Raise a MemoryError if ``what`` would need more than the available memory (``needed`` bytes).

    Below :data:`UNCHECKED_BYTES` nothing is read and nothing refused.
    """
    if needed < UNCHECKED_BYTES:
        return
    free = available()
    if free is not None and needed > free:
        raise MemoryError(f"{what} would need about {_size(needed)} of memory; this machine has {_size(free)} "
                          "available")
