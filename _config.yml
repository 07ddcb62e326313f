title: "pendpaper — multiple pendulums on a translating and tilting pivot"
author: The pendpaper authors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "README.md", "benchmarks/*", "tests/*", "src/*", "**/.ipynb_checkpoints"]

execute:
  execute_notebooks: force
  timeout: 300
  allow_errors: false

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

bibtex_bibfiles:
  - references.bib

sphinx:
  config:
    nb_execution_raise_on_error: true
    nb_merge_streams: true
    suppress_warnings: []
