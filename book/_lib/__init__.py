"""The book's own tooling for its derivation chapters, beside the book and not in the installed package.

* :mod:`_lib.printed`: the paper's general formulas, transcribed as printed (Sects. 2.3, 3.2, 4.2, 5);
* :mod:`_lib.ledger`: the exact comparison of a derived result with a printed one, and each chapter's
  table of the paper's equations.

The notebooks run with the working directory ``book/`` (jupyter-book, nbval, ``make notebooks``, JupyterLab),
where ``import _lib`` finds this package; only their hidden cells use it.  Tests reach it through ``sys.path``.
"""
