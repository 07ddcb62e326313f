# Configuration for `make notebooks`: jupyter nbconvert --to notebook --execute --inplace, canonical form
# (tools/canonical.py says what that is and why), with the notebook metadata JupyterLab writes.
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from canonical import configure
from nbconvert.preprocessors import Preprocessor


class LabKernelspec(Preprocessor):
    """The kernelspec as JupyterLab writes it on opening the notebook: the notebook's kernel name with that
    kernel's display name and language.  Without it, opening and saving a notebook in Lab changes its bytes."""

    def preprocess(self, nb, resources):
        from jupyter_client.kernelspec import KernelSpecManager

        name = nb.metadata.get("kernelspec", {}).get("name", "python3")
        spec = KernelSpecManager().get_kernel_spec(name)
        nb.metadata["kernelspec"] = {"display_name": spec.display_name, "language": spec.language, "name": name}
        return nb, resources


configure(c)  # noqa: F821  (c: the config object traitlets passes to a config file)
c.NotebookExporter.preprocessors = [*c.NotebookExporter.preprocessors, LabKernelspec]  # noqa: F821
