"""The canonical stored form of the book's notebooks (``make notebooks`` writes it, a test requires it).

Re-executing an unchanged notebook must write the same bytes, so the stored form keeps only what the code
determines:

* no execution timestamps (``ExecutePreprocessor.record_timing = False``, and any old ``metadata.execution``
  removed here);
* stdout and stderr merged into one stream output per cell and stream (nbconvert's
  ``CoalesceStreamsPreprocessor``: a kernel may split a cell's output into a different number of messages from
  run to run);
* no outputs for cells tagged ``wall-clock`` (timings and the figures drawn from them): the book re-executes
  those notebooks at build time (notebook metadata ``mystnb.execution_mode: force``), so the numbers a reader
  sees are the build's own.

The same exporter, without execution, is the test's definition of canonical (``tests/test_notebooks.py``).
"""

from __future__ import annotations

from pathlib import Path

from ipc_kernel import IPCKernelManager
from nbconvert.exporters import NotebookExporter
from nbconvert.preprocessors import CoalesceStreamsPreprocessor, Preprocessor
from traitlets.config import Config

WALL_CLOCK = "wall-clock"
KERNEL = "pendpaper"
"""The kernelspec ``make setup`` installs into ``.venv``: the project's interpreter, as nbval's current-env kernel."""


class CanonicalPreprocessor(Preprocessor):
    """Drop what changes from run to run without a change in the code (see the module's docstring)."""

    def preprocess_cell(self, cell, resources, index):
        cell.metadata.pop("execution", None)
        if cell.cell_type == "code" and WALL_CLOCK in cell.metadata.get("tags", []):
            cell.outputs = []
            cell.execution_count = None
        return cell, resources


def configure(c: Config) -> Config:
    """Set ``c`` up for ``jupyter nbconvert --to notebook [--execute] --inplace``: the canonical form."""
    c.NotebookExporter.preprocessors = [CoalesceStreamsPreprocessor, CanonicalPreprocessor]
    c.ExecutePreprocessor.kernel_name = KERNEL
    c.ExecutePreprocessor.record_timing = False
    c.ExecutePreprocessor.timeout = 600
    c.ExecutePreprocessor.kernel_manager_class = IPCKernelManager  # no TCP port race with other processes
    return c


def canonical(path: Path) -> str:
    """The canonical text of the notebook at ``path`` (its outputs as stored, not re-executed)."""
    text, _ = NotebookExporter(config=configure(Config())).from_filename(str(path))
    return text
