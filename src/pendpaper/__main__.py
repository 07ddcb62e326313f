"""``python -m pendpaper``: the command line (see :mod:`pendpaper.cli`)."""

import sys

from .cli import main

sys.exit(main())
