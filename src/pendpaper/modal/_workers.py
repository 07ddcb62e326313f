"""Two computations at once, only when asked: the ``workers`` argument of the solvers, as SciPy's.

The long-chain solvers split a spectrum in two parts whose LAPACK routines release the GIL (``dsterf`` beside
dqds, ``dsbevd`` beside Lanczos).  With ``workers=1`` (the default) they run one after the other on the caller's
thread; with ``workers >= 2`` (or ``-1``: every core) the first runs on a second thread.  The results are the same.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

from .._validation import integer

T = TypeVar("T")
U = TypeVar("U")


def check_workers(workers: object) -> int:
    """``workers`` as a count of threads: an integer >= 1, or -1 for every core (SciPy's convention)."""
    count = integer("workers", workers, low=-1)
    if count == 0:
        raise ValueError("workers must be an integer >= 1 or -1 (every core), got 0")
    return os.cpu_count() or 1 if count == -1 else count


def side_by_side(workers: int, first: Callable[[], T], second: Callable[[], U]) -> tuple[T, U]:
    """``(first(), second())``: ``first`` on a second thread while ``second`` runs here when ``workers >= 2``."""
    if workers < 2:
        return first(), second()
    with ThreadPoolExecutor(max_workers=1) as pool:
        future = pool.submit(first)
        done = second()
        return future.result(), done
