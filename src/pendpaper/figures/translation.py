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

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..modal import natural_frequencies
from ..model import Chain
from .common import ADDED, LENGTHS, MASSES, growth_figure, sweep_figure
from .style import WIDTH_IN, mode_legend

CART_MASSES = np.linspace(1.0, 20.0, 191)
"""Cart masses swept, kg: 1-20 kg as the paper states, step 0.1 kg."""
MASS_SCALES = np.linspace(1.0, 10.0, 91)
"""Common mass of cart and bobs at M/m = 1, kg: 1-10 kg (the text quotes 10 kg)."""
EQUAL_MASSES_LABEL = "cart and bob masses $M = m$ (kg), $M/m = 1$"


def _cart(n: int) -> Chain:
    return Chain.uniform(n, "cart")


def _fixed(n: int) -> Chain:
    return Chain.uniform(n, "fixed")


def _study(number: int, chain: Chain, parameter: str, values: np.ndarray, link: int | None = None,
           highlight: Sequence[int] = ()) -> Figure:
    """Paper figure ``number``: a sweep of ``chain``, the paper's printed values for it marked."""
    return sweep_figure(chain, parameter, values, link=link, highlight=highlight, published=number)


def _fixed_limit(fig: Figure, chain: Chain, modes: Sequence[int]) -> Figure:
    """Dashed lines at the fixed-pivot frequencies ``modes``: the limit of the cart chain as ``m_0 -> inf``."""
    ax = fig.axes[0]
    omega = natural_frequencies(chain.replace(pivot="fixed"))
    for i, k in enumerate(modes):
        ax.axhline(omega[k - 1], color="0.45", linestyle="--", linewidth=1.0, zorder=1,
                   label=r"fixed pivot ($m_0 \to \infty$)" if i == 0 else "_nolegend_")
    mode_legend(ax, chain.n, legend=True)
    return fig


# ---------------------------------------------------------------------------- 6.1.1 number of links
def fig08() -> Figure:
    """Fig. 8: the bottom pendulum of the double pendulum (cart) as pendulums are added above it.

    The tracked mode is the highest one: adding ``a`` links above the bottom
    pendulum makes it pendulum ``2 + a`` of ``2 + a`` (the text: 3 added, the
    quintuple, 11.83).  The paper does not say how many were added; we add 0-20,
    as in Fig. 9 and the tilt counterpart Fig. 36 (20 added).
    """
    fig, _ = growth_figure(_cart(2), ADDED, "above", mode=2, published=8,
                           title="bottom pendulum of the double pendulum, cart")
    return fig


def fig09() -> Figure:
    """Fig. 9: the 5th pendulum (mode 5) of the 5-pendulum (cart) as 0-20 pendulums are added below."""
    fig, _ = growth_figure(_cart(5), ADDED, "below", mode=5, published=9,
                           title="5th pendulum of the 5-pendulum, cart")
    return fig


# ---------------------------------------------------------------------------- 6.1.2 mass
def fig10() -> Figure:
    """Fig. 10: double pendulum (cart), cart and bob masses scaled together, ``M/m = 1``, 1-10 kg.

    "Constant mass ratio" is read as every mass (cart and bobs) equal to a
    common value ``M = m`` (parameter ``"mass_scale"``); the lines are flat.
    """
    fig = _study(10, _cart(2), "mass_scale", MASS_SCALES)
    fig.axes[0].set_xlabel(EQUAL_MASSES_LABEL)
    return fig


def fig11() -> Figure:
    """Fig. 11: 13-pendulum (cart), cart and bob masses scaled together, ``M/m = 1``, 1-10 kg.

    The paper's values (modes 1, 5, 10, 13) are quoted without a mass; they are
    marked at the baseline, 1 kg.  Drawn wide, for the two-column legend.
    """
    fig = _study(11, _cart(13), "mass_scale", MASS_SCALES, highlight=(1, 5, 10, 13))
    fig.axes[0].set_xlabel(EQUAL_MASSES_LABEL)
    fig.set_size_inches(WIDTH_IN["wide"], fig.get_figheight())
    return fig


def fig12() -> Figure:
    """Fig. 12: double pendulum, cart mass 1-20 kg; dashed, the fixed-pivot limit ``m_0 -> infinity``.

    The paper's 2.40 and 5.78 "at 20 kg" are the fixed-pivot values; the model
    at 20 kg gives 2.496 and 5.830 (red crosses vs. curves).
    """
    return _fixed_limit(_study(12, _cart(2), "cart_mass", CART_MASSES), _cart(2), (1, 2))


def fig13() -> Figure:
    """Fig. 13: 10-pendulum, cart mass 1-20 kg; dashed, the fixed-pivot limit of the quoted modes 1 and 10."""
    return _fixed_limit(_study(13, _cart(10), "cart_mass", CART_MASSES, highlight=(1, 10)), _cart(10), (1, 10))


def fig14() -> Figure:
    """Fig. 14: triple pendulum (cart), top mass ``m_1`` 1-10 kg; the "initial dip" of mode 3 near 2 kg."""
    return _study(14, _cart(3), "mass", MASSES, link=1, highlight=(3,))


def fig15() -> Figure:
    """Fig. 15: 9-pendulum (cart), top mass ``m_1`` 1-20 kg.

    The range is ours: the dip the text describes comes back to the bottom mode
    (mode 9) after its minimum near 10.2 kg, so 1-10 kg would not show it.
    """
    return _study(15, _cart(9), "mass", np.linspace(1.0, 20.0, 191), link=1, highlight=(8, 9))


def fig16() -> Figure:
    """Fig. 16: 20-pendulum (cart), top mass ``m_1`` 1-40 kg.

    The range is ours: modes 14-20, the ones the text says the dip affects, have
    their minima between about 2.5 and 36 kg.
    """
    return _study(16, _cart(20), "mass", np.linspace(1.0, 40.0, 157), link=1, highlight=tuple(range(14, 21)))


def fig17() -> Figure:
    """Fig. 17: 5-pendulum (cart), mass ``m_2`` 1-10 kg.

    The caption says ``m_5``, the text ``m_2``; we follow the text (erratum
    ``fig17-caption-mass``: varying ``m_5`` raises all five modes, the behaviour
    the text gives for the bottom mass, Fig. 19).  The modes the text calls "the
    last 2 pendulums" (4 and 5) are drawn thicker.
    """
    return _study(17, _cart(5), "mass", MASSES, link=2, highlight=(4, 5))


def fig18() -> Figure:
    """Fig. 18: 5-pendulum (cart), mass ``m_4`` 1-10 kg; modes 2-5 ("the last 4 pendulums") thicker."""
    return _study(18, _cart(5), "mass", MASSES, link=4, highlight=(2, 3, 4, 5))


def fig19() -> Figure:
    """Fig. 19: 6-pendulum (cart), bottom mass ``m_6`` 1-10 kg; modes 1 and 6 thicker."""
    return _study(19, _cart(6), "mass", MASSES, link=6, highlight=(1, 6))


def fig20() -> Figure:
    """Fig. 20: triple pendulum (cart), top mass ``m_1`` 1-10 kg (the study of Fig. 14 again).

    The text cites Fig. 20 for the double pendulum's fixed vs. cart frequencies
    (2.40, 5.78 vs. 3.527, 6.81), which this figure does not show (erratum
    ``text-fig20-double-pendulum``); we draw what the caption says.
    """
    return _study(20, _cart(3), "mass", MASSES, link=1, highlight=(1, 3))


def fig21() -> Figure:
    """Fig. 21: triple pendulum, fixed pivot, top mass ``m_1`` 1-10 kg (compare Fig. 20)."""
    return _study(21, _fixed(3), "mass", MASSES, link=1, highlight=(1, 3))


def fig22() -> Figure:
    """Fig. 22: triple pendulum (cart), middle mass ``m_2`` 1-10 kg."""
    return _study(22, _cart(3), "mass", MASSES, link=2, highlight=(2, 3))


def fig23() -> Figure:
    """Fig. 23: triple pendulum, fixed pivot, middle mass ``m_2`` 1-10 kg (compare Fig. 22)."""
    return _study(23, _fixed(3), "mass", MASSES, link=2, highlight=(2, 3))


def fig24() -> Figure:
    """Fig. 24: triple pendulum (cart), bottom mass ``m_3`` 1-10 kg."""
    return _study(24, _cart(3), "mass", MASSES, link=3, highlight=(1,))


def fig25() -> Figure:
    """Fig. 25: triple pendulum, fixed pivot, bottom mass ``m_3`` 1-10 kg; mode 1, the one that falls, thicker."""
    return _study(25, _fixed(3), "mass", MASSES, link=3, highlight=(1,))


# ---------------------------------------------------------------------------- 6.1.3 length
def fig26() -> Figure:
    """Fig. 26: double pendulum (cart), top length ``l_1`` 0.1-3 m; the "L"-shaped mode 2."""
    return _study(26, _cart(2), "length", LENGTHS, link=1, highlight=(2,))


def fig27() -> Figure:
    """Fig. 27: 12-pendulum, top length ``l_1`` 0.1-3 m, translating pivot (cart).

    The caption says "without translation ... mass of top pendulum l_1"; the text
    (Sect. 6.1.3, the translating-pivot length study) describes a 12-pendulum
    with increasing *length* of the top pendulum, "similar" to the translating
    double pendulum of Fig. 26.  We draw the text's system (erratum
    ``fig27-caption``).
    """
    return _study(27, _cart(12), "length", LENGTHS, link=1, highlight=(11, 12))


def fig28() -> Figure:
    """Fig. 28: 8-pendulum (cart), length ``l_3`` 0.1-3 m.

    Caption and text say "l_3 (k = 4)"; we draw ``l_3`` (k = 3), the "L"-shaped
    case the text describes -- lengthening ``l_4`` already passes the decrease on
    to mode 7 (erratum ``fig28-k``).
    """
    return _study(28, _cart(8), "length", LENGTHS, link=3, highlight=(7, 8))


def fig29() -> Figure:
    """Fig. 29: 8-pendulum (cart), length ``l_7`` 0.1-3 m; the decrease "passed on" from mode 8 to mode 7."""
    return _study(29, _cart(8), "length", LENGTHS, link=7, highlight=(7, 8))


def fig30() -> Figure:
    """Fig. 30: 8-pendulum (cart), bottom length ``l_8`` 0.1-3 m."""
    return _study(30, _cart(8), "length", LENGTHS, link=8, highlight=(7, 8))


def fig31() -> Figure:
    """Fig. 31: 5-pendulum, fixed pivot, top length ``l_1`` 0.1-3 m."""
    return _study(31, _fixed(5), "length", LENGTHS, link=1, highlight=(5,))


def fig32() -> Figure:
    """Fig. 32: 5-pendulum (cart), top length ``l_1`` 0.1-3 m."""
    return _study(32, _cart(5), "length", LENGTHS, link=1, highlight=(5,))


def fig33() -> Figure:
    """Fig. 33: 5-pendulum, fixed pivot, length ``l_4`` 0.1-3 m (the paper's numbers are the fixed pivot's)."""
    return _study(33, _fixed(5), "length", LENGTHS, link=4, highlight=(5,))


def fig34() -> Figure:
    """Fig. 34: 5-pendulum (cart), length ``l_4`` 0.1-3 m."""
    return _study(34, _cart(5), "length", LENGTHS, link=4, highlight=(5,))
