"""LAPACK's dqds bidiagonal singular values (``dlasq1``), reached through SciPy.

``scipy.linalg.lapack`` wraps no routine for the singular values of a bidiagonal
matrix, but every LAPACK routine SciPy links is exported by
:mod:`scipy.linalg.cython_lapack` as a C function pointer in a ``PyCapsule``
(its ``__pyx_capi__``); ``ctypes`` calls it directly, without compiling anything.
``dlasq1`` runs the dqds algorithm (Fernando & Parlett 1994), which computes every
singular value of a bidiagonal matrix to high relative accuracy in ``O(N^2)``.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import cython_lapack

Array = NDArray[np.float64]


def _lapack_function(name: str, nargs: int) -> Callable[..., None]:
    capsule = cython_lapack.__pyx_capi__[name]  # type: ignore[attr-defined]
    get_name = ctypes.pythonapi.PyCapsule_GetName
    get_name.restype, get_name.argtypes = ctypes.c_char_p, [ctypes.py_object]
    get_pointer = ctypes.pythonapi.PyCapsule_GetPointer
    get_pointer.restype, get_pointer.argtypes = ctypes.c_void_p, [ctypes.py_object, ctypes.c_char_p]
    address = get_pointer(capsule, get_name(capsule))
    return ctypes.CFUNCTYPE(None, *[ctypes.c_void_p] * nargs)(address)


_DLASQ1 = _lapack_function("dlasq1", 5)  # (n, d, e, work, info), Fortran calling convention


def bidiagonal_singular_values(diagonal: Array, superdiagonal: Array) -> Array:
    """Singular values, ascending, of ``p`` bidiagonal matrices (``dlasq1`` on each row).

    Parameters
    ----------
    diagonal : ndarray, shape (p, N)
    superdiagonal : ndarray, shape (p, N - 1)

    Returns
    -------
    ndarray, shape (p, N)
    """
    p, size = diagonal.shape
    d = np.array(diagonal, dtype=np.float64, order="C")
    e = np.zeros((p, max(size - 1, 1)))  # dlasq1 reads e only for N > 1, but wants a valid address
    e[:, : size - 1] = superdiagonal
    work = np.empty(4 * size)
    n = np.array([size], dtype=np.intc)
    info = np.zeros(p, dtype=np.intc)
    row_d, row_e, row_info = d.strides[0], e.strides[0], info.strides[0]
    addr_d, addr_e, addr_info = d.ctypes.data, e.ctypes.data, info.ctypes.data
    addr_n, addr_work = n.ctypes.data, work.ctypes.data
    for i in range(p):
        _DLASQ1(addr_n, addr_d + i * row_d, addr_e + i * row_e, addr_work, addr_info + i * row_info)
    if info.any():
        i = int(np.flatnonzero(info)[0])
        raise ArithmeticError(f"LAPACK dlasq1 failed (info={info[i]}) on row {i} of the bidiagonal matrices")
    return d[:, ::-1]
