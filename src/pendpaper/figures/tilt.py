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

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..model import Chain
from .common import ADDED, LENGTHS, MASSES, growth_figure, sweep_figure

STIFFNESSES = np.linspace(1.0, 10.0, 181)
"""Hinge stiffnesses swept, 1-10 N m/rad (the paper states no range; see the module docstring)."""


def _tilt(n: int) -> Chain:
    return Chain.uniform(n, "tilt")


def _study(number: int, n: int, parameter: str, link: int, highlight: Sequence[int] = ()) -> Figure:
    """Paper figure ``number``: ``parameter`` of link ``link`` of the baseline ``n``-pendulum swept."""
    values = {"mass": MASSES, "length": LENGTHS, "stiffness": STIFFNESSES}[parameter]
    return sweep_figure(_tilt(n), parameter, values, link=link, highlight=highlight, published=number)


# ---------------------------------------------------------------------------- 6.2.1 number of links
def fig35() -> Figure:
    """Fig. 35: the bottom pendulum (mode 2) of the double pendulum as 0-20 pendulums are added below it."""
    fig, _ = growth_figure(_tilt(2), ADDED, "below", mode=2, published=35,
                           title="bottom pendulum of the double pendulum, tilting pivot")
    return fig


def fig36() -> Figure:
    """Fig. 36: the bottom pendulum of the double pendulum as 0-20 pendulums are added above it.

    With ``a`` links added above, the bottom pendulum is pendulum ``2 + a`` of
    ``2 + a``: the tracked mode is the highest.  (The text cites "Fig. 36" for
    both this and the links added below, which are Fig. 35.)
    """
    fig, _ = growth_figure(_tilt(2), ADDED, "above", mode=2, published=36,
                           title="bottom pendulum of the double pendulum, tilting pivot")
    return fig


# ---------------------------------------------------------------------------- 6.2.2 mass
def fig37() -> Figure:
    """Fig. 37: triple pendulum, top mass ``m_1`` 1-10 kg; mode 1, the only one that rises, thicker."""
    return _study(37, 3, "mass", 1, highlight=(1,))


def fig38() -> Figure:
    """Fig. 38: 5-pendulum, mass ``m_2`` 1-10 kg; modes 1 and 5, the ones the text says rise, thicker."""
    return _study(38, 5, "mass", 2, highlight=(1, 5))


def fig39() -> Figure:
    """Fig. 39: 5-pendulum, mass ``m_4`` 1-10 kg; modes 3-5, the ones the text says rise, thicker."""
    return _study(39, 5, "mass", 4, highlight=(3, 4, 5))


def fig40() -> Figure:
    """Fig. 40: triple pendulum, bottom mass ``m_3`` 1-10 kg; mode 1, the only one that falls, thicker."""
    return _study(40, 3, "mass", 3, highlight=(1,))


def fig41() -> Figure:
    """Fig. 41: 7-pendulum, bottom mass ``m_7`` 1-10 kg; mode 1, the only one that falls, thicker."""
    return _study(41, 7, "mass", 7, highlight=(1,))


# ---------------------------------------------------------------------------- 6.2.3 length
def fig42() -> Figure:
    """Fig. 42: triple pendulum, top length ``l_1`` 0.1-3 m; mode 3, the largest decrease, thicker."""
    return _study(42, 3, "length", 1, highlight=(3,))


def fig43() -> Figure:
    """Fig. 43: triple pendulum, middle length ``l_2`` 0.1-3 m; mode 2 (the text's "middle pendulum") thicker."""
    return _study(43, 3, "length", 2, highlight=(2,))


def fig44() -> Figure:
    """Fig. 44: triple pendulum, bottom length ``l_3`` 0.1-3 m; mode 2 (compare Fig. 43) thicker."""
    return _study(44, 3, "length", 3, highlight=(2,))


def fig45() -> Figure:
    """Fig. 45: 9-pendulum, length ``l_7`` 0.1-3 m; modes 8 and 9, between which the decrease is "passed on"."""
    return _study(45, 9, "length", 7, highlight=(8, 9))


# ---------------------------------------------------------------------------- 6.2.4 stiffness
def fig46() -> Figure:
    """Fig. 46: triple pendulum, top hinge stiffness ``k_r1`` 1-10 N m/rad."""
    return _study(46, 3, "stiffness", 1)


def fig47() -> Figure:
    """Fig. 47: 5-pendulum, top hinge stiffness ``k_r1`` 1-10 N m/rad (compare Fig. 46)."""
    return _study(47, 5, "stiffness", 1)


def fig48() -> Figure:
    """Fig. 48: 5-pendulum, hinge stiffness ``k_r2`` 1-10 N m/rad."""
    return _study(48, 5, "stiffness", 2)


def fig49() -> Figure:
    """Fig. 49: 5-pendulum, hinge stiffness ``k_r4`` 1-10 N m/rad (compare Fig. 48)."""
    return _study(49, 5, "stiffness", 4)


def fig50() -> Figure:
    """Fig. 50: 5-pendulum, bottom hinge stiffness ``k_r5`` 1-10 N m/rad."""
    return _study(50, 5, "stiffness", 5)
