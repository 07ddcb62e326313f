"""Private numerical kernels: LAPACK through ctypes, dqds stopped early, unrestarted Lanczos.

Nothing here knows about pendulums; :mod:`pendpaper.modal` builds its solvers
from these.

* :mod:`.lapack` -- the LAPACK routines scipy does not wrap (or wraps without
  the arguments needed), called through ``ctypes`` from scipy's own LAPACK.
* :mod:`.dqds` -- the ``k`` lowest singular values of a bidiagonal, to high
  relative accuracy, by LAPACK's dqds steps (``dlasq3``) stopped as soon as they are known.
* :mod:`.lanczos` -- the largest eigenpairs of a symmetric operator by Lanczos with full reorthogonalization.
"""
