# Configuration for `make notebooks`: jupyter nbconvert --to notebook --execute --inplace, canonical form
# (tools/canonical.py says what that is and why).
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from canonical import configure

configure(c)  # noqa: F821  (c: the config object traitlets passes to a config file)
