# Jupyter Book 1.x configuration.  The book works offline: MathJax 3 is bundled
# (sphinx-mathjax-offline), no page loads anything from outside the book, and there
# are no launch buttons (they need a server); each page has a download button.
title: "pendpaper — multiple pendulums on a translating and tilting pivot"
author: The pendpaper authors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "README.md", "benchmarks/*", "tests/*", "src/*", "tools/*", "test-artifacts/*",
                   "figures-out/*", ".pytest_cache/*", ".hypothesis/*", ".ruff_cache/*", ".benchmarks/*", ".git/*",
                   "**/.ipynb_checkpoints"]

execute:
  # `make book` executes every notebook whose code has no stored result in the execution cache (_build/.jupyter_cache):
  # all of them on a fresh clone, none whose code cells are unchanged since the last build (a prose edit).  The
  # performance chapter's timings are re-executed whenever it is read (its mystnb.execution_mode is force).  The
  # browser test overrides this to off.
  execute_notebooks: cache
  timeout: 300
  allow_errors: false
  stderr_output: warn            # a cell writing to stderr is a build warning, hence an error under -W

parse:
  myst_enable_extensions: [amsmath, colon_fence, dollarmath, linkify, substitution]

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false  # chapter titles carry the paper's section numbers

launch_buttons:                  # none: Binder, JupyterHub, Colab and thebe all need the network
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

bibtex_bibfiles:
  - references.bib

sphinx:
  local_extensions:
    paper_numbers: book/_ext
    api_refs: book/_ext
    figure_data: book/_ext
    image_links: book/_ext
    navigation: book/_ext
    prose_numbers: book/_ext
  config:
    # The full list: Jupyter Book's defaults without sphinx_thebe (its inline
    # `const THEBE_JS_URL` is registered after the builder starts and Sphinx 7.4
    # then emits it twice -> "Identifier 'THEBE_JS_URL' has already been declared";
    # thebe needs a Binder server anyway) and without intersphinx (needs the network).
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments          # configured off (no hypothes.is / utterances); Jupyter Book passes its config
      - sphinx_external_toc
      - sphinx_design
      - sphinx_book_theme
      - sphinxcontrib.bibtex
      - sphinx.ext.autodoc
      - numpydoc                 # numpy-style docstrings; their types become cross-references
      - sphinx-mathjax-offline   # MathJax 3 copied into _static/mathjax; sets mathjax_path
      - paper_numbers            # book/_ext/paper_numbers.py: paper figures/equations keep the paper's numbers
      - api_refs                 # book/_ext/api_refs.py: aliases of the package's classes; what autodoc misses
      - figure_data              # book/_ext/figure_data.py: each figure's CSV beside it; the gallery (book/gallery.md)
      - image_links              # book/_ext/image_links.py: each image a link to its full-resolution file
      - navigation               # book/_ext/navigation.py: the menu and contents buttons open their drawers
    bibtex_reference_style: author_year   # {cite:t} -> "Bondada and Nair (2023)"
    html_static_path: [book/_static]
    html_css_files: [reading.css, zoom.css]  # phone layout, wrapping text outputs, captions (book/_static/reading.css)
    html_js_files: [zoom.js]       # a tap on a figure opens it full screen, zoomable (book/_static/zoom.js, zoom.css)
    html_context:
      default_mode: light        # pydata-sphinx-theme: without it a first visit logs "Got invalid theme mode"
    paper_numbers_last:
      figure: 50
      displaymath: 79
    nb_execution_raise_on_error: true
    nb_merge_streams: true
    nb_execution_show_tb: true
    # API chapter (book/api.md, then a page per namespace in book/api/): autodoc + numpydoc.  Members are found
    # through each namespace's __all__ (or, without one, through __module__, which pendpaper._namespace sets to the
    # public namespace).
    autodoc_typehints: description
    autodoc_typehints_description_target: documented_params
    autodoc_member_order: bysource
    autodoc_default_options:
      members: true
    autodoc_type_aliases:
      Axes: matplotlib.axes.Axes
      ArrayLike: numpy.typing.ArrayLike
      NDArray: numpy.typing.NDArray
      Pivot: pendpaper.model.Pivot
    numpydoc_show_class_members: false   # autodoc documents members (`members: true`); numpydoc's tables repeat them
    numpydoc_attributes_as_param_list: true  # Attributes: a list of the fields (NamedTuple accessors skipped)
    numpydoc_xref_param_type: true       # docstring types become cross-references, and -n checks them
    numpydoc_xref_aliases:               # api_refs adds the package's classes ("Chain" -> pendpaper.model.Chain)
      # other libraries' classes named briefly in docstrings
      Axes: matplotlib.axes.Axes
      Figure: matplotlib.figure.Figure
      path: pathlib.Path
      int8: numpy.int8
      int64: numpy.int64
      # numpydoc's defaults send these to the python: and numpy: intersphinx inventories, which an offline build
      # lacks: builtins resolve by their own names (Sphinx knows them), the rest are words (numpydoc_xref_ignore)
      "None": "None"
      "True": "True"
      "False": "False"
      bool: bool
      boolean: bool
      list: list
      tuple: tuple
      str: str
      string: str
      dict: dict
      float: float
      int: int
      callable: callable
      iterable: iterable
      sequence: sequence
      generator: generator
      contextmanager: contextlib.contextmanager
      namedtuple: collections.namedtuple
      array: numpy.ndarray
      array_like: array_like
      array-like: array-like
      scalar: scalar
    numpydoc_xref_ignore: !!set {     # the numpydoc vocabulary of docstring types: words, not Python names
      "True", "False", optional, default, of, or, shape, like, object, expression, matrix, number, ints,
      callable, iterable, sequence, collection, mapping, generator, array_like, scalar, broadcastable, to, sympy,
      # the names in shape descriptions, "ndarray, shape (p, n + 1)", "list of (x, y, Record)"
      p, m, n, k, N, ndof, count, samples, bands, k_a, k_b, len, values, omega, chain.ndof, coordinates, x, y}
    nitpicky: true
    nitpick_ignore_regex:
      # other libraries' objects (no intersphinx: the build is offline)
      - ["py:.*", "(numpy|np|scipy|matplotlib|mpl|sympy|sp|mpmath|gwinc|collections\\.abc|collections|contextlib|typing|pathlib|argparse|IPython)\\..+"]
      # numpy.typing names in the "Return type" lines autodoc writes from the (string) annotations, as written, and
      # Matplotlib's Axes, imported for annotations only (typing.TYPE_CHECKING)
      - ["py:class", "NDArray|ArrayLike|Axes"]
    suppress_warnings: []
