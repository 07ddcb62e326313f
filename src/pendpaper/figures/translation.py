"""Paper figures 8-34 (Sect. 6.1): the chain on a translating pivot (cart), and on a fixed pivot.

Every figure sweeps one parameter of the paper's baseline -- bobs 1 kg, links
1 m, cart 1 kg, g = 9.81 m/s^2 -- and plots every non-zero natural frequency
(rad/s; the paper's "Hz") as the modes ``omega_1 < omega_2 < ...``, which is what
the paper calls "the frequency of the k-th pendulum".  The modes the text
discusses are drawn thicker, and the values the paper prints for the figure
are marked (open circle: reproduced; red cross: not reproduced; see
:func:`pendpaper.figures.common.mark_published`).

Sweep ranges.  The paper states only two: link lengths 0.1-3 m (Sect. 6.1.3)
and cart masses up to 20 kg (Sect. 6.1.2).  For bob masses it states none; we
use 1-10 kg (from the baseline to the 10 kg the text names for Fig. 10), and
wider where the behaviour the text describes lies beyond 10 kg (Figs. 15, 16;
see their docstrings).  "Without translation" is the fixed pivot.
"""

from __future__ import annotations

import numpy as np

from .study_figures import define

CART_MASSES = np.linspace(1.0, 20.0, 191)
"""Cart masses swept, kg: 1-20 kg as the paper states, step 0.1 kg."""
MASS_SCALES = np.linspace(1.0, 10.0, 91)
"""Common mass of cart and bobs at M/m = 1, kg: 1-10 kg (the text quotes 10 kg)."""
EQUAL_MASSES_LABEL = "cart and bob masses $M = m$ (kg), $M/m = 1$"
"""The x-axis label of Figs. 10 and 11 (the paper's chain, every mass 1 kg, scaled together)."""

# Each figNN(chain=None, values=None, ...) is declared once, as data, in studies.toml (see .studies); called
# without arguments it draws the paper's figure.
(fig08, fig09, fig10, fig11, fig12, fig13, fig14, fig15, fig16, fig17, fig18, fig19, fig20, fig21, fig22, fig23,
 fig24, fig25, fig26, fig27, fig28, fig29, fig30, fig31, fig32, fig33, fig34) = define(__name__, range(8, 35))

