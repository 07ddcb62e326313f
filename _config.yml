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
  execute_notebooks: force       # `make book` executes every notebook; the browser test overrides this to off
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
    image_links: book/_ext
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
      - sphinx.ext.autosummary
      - sphinx.ext.napoleon
      - sphinx-mathjax-offline   # MathJax 3 copied into _static/mathjax; sets mathjax_path
      - paper_numbers            # book/_ext/paper_numbers.py: paper figures/equations keep the paper's numbers
      - api_refs                 # book/_ext/api_refs.py: bare package names in docstring types resolve
      - image_links              # book/_ext/image_links.py: each image a link to its full-resolution file
    bibtex_reference_style: author_year   # {cite:t} -> "Bondada and Nair (2023)"
    html_static_path: [book/_static]
    html_css_files: [reading.css]  # phone layout, wrapping text outputs, captions (book/_static/reading.css)
    html_context:
      default_mode: light        # pydata-sphinx-theme: without it a first visit logs "Got invalid theme mode"
    paper_numbers_last:
      figure: 50
      displaymath: 79
    nb_execution_raise_on_error: true
    nb_merge_streams: true
    nb_execution_show_tb: true
    # API chapter (book/api.md): autodoc + napoleon (numpy docstrings) + autosummary
    autosummary_generate: false
    autodoc_typehints: description
    autodoc_typehints_description_target: documented_params
    autodoc_member_order: bysource
    autodoc_default_options:
      members: true
    autodoc_type_aliases:
      ArrayLike: numpy.typing.ArrayLike
      NDArray: numpy.typing.NDArray
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_ivar: false         # Attributes -> attribute entries (linkable); api_refs skips NamedTuple duplicates
    napoleon_use_rtype: false
    napoleon_type_aliases:           # other libraries' classes named briefly in docstrings
      Axes: matplotlib.axes.Axes
      Figure: matplotlib.figure.Figure
    napoleon_preprocess_types: true  # types become cross-references: the package's resolve, -n checks them
    nitpicky: true
    nitpick_ignore_regex:
      # other libraries' objects (no intersphinx: the build is offline)
      - ["py:.*", "(numpy|np|scipy|matplotlib|mpl|sympy|sp|mpmath|collections\\.abc|typing|pathlib|argparse)\\..+"]
      # the numpydoc vocabulary of docstring types
      - ["py:(class|obj)", "array_like|ndarray|NDArray|ArrayLike|callable|sequence|collection|iterable|scalar|optional|True|False"]
      # shape descriptions ("shape (p, m)"), which napoleon splits like types: not Python names
      - ["py:(class|obj)", ".*[\\s(),].*"]
    suppress_warnings: []
