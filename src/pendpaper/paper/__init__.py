"""The paper's bookkeeping: its printed numbers, its errata, and its conclusions as executable claims.

* :mod:`.published` -- the registry of every number the paper prints
  (``data/published.toml``), each recomputed and compared at the printed digits;
* :mod:`.errata` -- every place the paper is wrong, with the computation that decides it
  (``data/errata/*.toml`` and the registry's discrepancies);
* :mod:`.claims` -- the qualitative conclusions, tested over families of chains
  (``data/claims.toml``: the claims as data; the tests they run are in ``claims/_checks.py``).
"""
