"""Paper figures 35-50 (Sect. 6.2): the chain hanging from a tilting platform.

At zero tilt the model is the fixed chain plus rotational hinge springs
(eqs. 77-78): ``k_r1`` joins the top link to the platform, ``k_ri`` links
``i - 1`` and ``i``.  Every figure sweeps one parameter of the paper's baseline --
bobs 1 kg, links 1 m, every hinge 1 N m/rad, g = 9.81 m/s^2 -- and plots every
natural frequency (rad/s; the paper's "Hz") as the modes ``omega_1 < omega_2 <
...``, the paper's "frequency of the k-th pendulum".  The modes the text
singles out are drawn thicker; the values it prints are marked (open circle:
reproduced, red cross: not reproduced; see
``pendpaper.figures.common.mark_published``).

Sweep ranges.  The paper states the lengths (0.1-3 m, Sect. 6.2.3 quotes both
ends for Fig. 42) and ``m_1 = 10 kg`` as the end of Fig. 37.  The end values it
quotes for Fig. 40 are those of ``m_3 = 10 kg``, so every mass sweep is 1-10 kg.
For the hinge stiffness it states no range; the end values quoted for Fig. 46
are closest to ``k_r1 = 10 N m/rad`` (no single value reproduces all three; see
the registry's notes on ``6.2.4-fig46-*``), so every stiffness sweep is
1-10 N m/rad.  The grids are those of the translating-pivot figures.
"""

from __future__ import annotations

import numpy as np

from .common import ADDED as ADDED
from .common import LENGTHS as LENGTHS
from .common import MASSES as MASSES
from .study_figures import define

STIFFNESSES = np.linspace(1.0, 10.0, 181)
"""Hinge stiffnesses swept, 1-10 N m/rad (the paper states no range; see the module docstring)."""

# Each figNN(chain=None, values=None, ...) is declared once, as data, in studies.toml (see .studies); called
# without arguments it draws the paper's figure.
(fig35, fig36, fig37, fig38, fig39, fig40, fig41, fig42, fig43, fig44, fig45, fig46, fig47, fig48, fig49,
 fig50) = define(__name__, range(35, 51))
