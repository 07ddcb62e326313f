"""What each of the paper's fifty figures shows, in words: the book's caption and the image's alt text.

The paper's own captions (``pendpaper.figures.captions.CAPTIONS``) name what is swept;
the book's captions say what is plotted against what, with units, in the paper's
symbols (MyST math: ``$l_3$``, ``$k_{r1}$``); the alt text says the same in plain
words (Unicode subscripts) for a reader who cannot see the image, with the
range of the plotted frequencies.
"""

from __future__ import annotations

import numpy as np

from .common import published_points
from .data import figure_data
from .studies import STUDIES, Study, system_name

SCHEMATICS: dict[int, tuple[str, str]] = {
    # number -> (caption, alt text)
    1: ("The double pendulum on a translating pivot: the cart (mass $m_0$) displaced by $\\theta_0$ (m) from the "
        "origin $O$, links $l_1$, $l_2$ (m) at angles $\\theta_1$, $\\theta_2$ (rad) from the downward vertical, "
        "bobs $m_1$, $m_2$ (kg).",
        "Schematic: a cart on two wheels on a rail, displaced by θ₀ from the origin O; from its pivot hang two "
        "links, l₁ and l₂, at angles θ₁ and θ₂ from the dashed verticals, with bobs m₁ and m₂ at their ends."),
    2: ("The double pendulum under the platform before (left) and after (right) a tilt by $\\alpha$ (rad): the "
        "link angles $\\theta_1$, $\\theta_2$ before and $\\theta'_1$, $\\theta'_2$ after, from the vertical.",
        "Two schematics side by side joined by an arrow 'tilt by α': left, a double pendulum hanging from a "
        "level platform with angles θ₁ and θ₂; right, the platform tilted by the angle α and the angles θ′₁ "
        "and θ′₂ measured from the vertical."),
    3: ("The single pendulum on a translating pivot: cart $m_0$ displaced by $\\theta_0$ (m), link $l_1$ (m) at "
        "$\\theta_1$ (rad), bob $m_1$ (kg).",
        "Schematic: a cart on a rail displaced by θ₀ from the origin O, with one link l₁ at angle θ₁ from the "
        "vertical and a bob m₁."),
    4: ("The $n$-pendulum on a translating pivot: links $l_1, l_2, \\dots, l_n$ (m) at angles "
        "$\\theta_1, \\dots, \\theta_n$ (rad), bobs $m_1, \\dots, m_n$ (kg); the dotted link stands for the "
        "links in between.",
        "Schematic: a cart with a chain of links hanging from it, l₁, l₂, a dotted link for the ones in between, "
        "then lₙ₋₁ and lₙ, each with its angle θ from the vertical and its bob m."),
    5: ("The double pendulum on a platform tilted by $\\alpha$ (rad), with torsion springs $k_{r1}$, $k_{r2}$ "
        "(N m/rad) at the hinges, link angles $\\theta'_1$, $\\theta'_2$ (rad) after the tilt.",
        "Schematic: a platform tilted by the angle α; a double pendulum hangs from its hinge, spiral springs "
        "k_r1 and k_r2 drawn around the two hinges, angles θ′₁ and θ′₂ from the vertical, bobs m₁ and m₂."),
    6: ("Adding pendulums above: the double pendulum on a cart (left, the selected bottom pendulum $k = 2$ in "
        "red) and after two links are added between the cart and it (right, added links in blue; it is now "
        "$k = 4$).",
        "Two schematics joined by an arrow 'add 2 links above': left, a cart with two links and the bottom bob "
        "red; right, the same cart with four links, the top two blue (added) and the red bob now fourth."),
    7: ("Adding pendulums below: the double pendulum on a cart (left, the selected bottom pendulum $k = 2$ in "
        "red) and after two links are added under it (right, added links in blue; it stays $k = 2$).",
        "Two schematics joined by an arrow 'add 2 links below': left, a cart with two links and the bottom bob "
        "red; right, four links, the red bob still second and two blue links added beneath it."),
}

_UNICODE = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _symbol(parameter: str, link: int | None) -> tuple[str, str]:
    """The swept parameter's symbol: (MyST math, plain text)."""
    k = "" if link is None else str(link)
    return {
        "mass": (f"$m_{{{k}}}$", f"m{k.translate(_UNICODE)}"),
        "length": (f"$l_{{{k}}}$", f"l{k.translate(_UNICODE)}"),
        "stiffness": (f"$k_{{r{k}}}$", f"k_r{k}"),
        "cart_mass": ("$m_0$", "m₀"),
        "mass_scale": ("$M = m$", "M = m"),
    }[parameter]


_WHAT = {
    "mass": ("the mass", "of bob", "kg"),
    "length": ("the length", "of link", "m"),
    "stiffness": ("the hinge stiffness", "of hinge", "N m/rad"),
    "cart_mass": ("the cart mass", "", "kg"),
    "mass_scale": ("the common mass", "", "kg"),
}
_ON = {"fixed": "on a fixed pivot", "cart": "on a translating pivot (cart)", "tilt": "on a tilting pivot"}


def _markers(s: Study) -> tuple[str, str]:
    points = published_points(s.number, s.chain(), s.parameter, s.link)
    kinds = {rec.expected for _, _, rec in points}
    parts = []
    if "reproduced" in kinds:
        parts.append("open circles, the paper's values the model reproduces")
    if "discrepancy" in kinds:
        parts.append("red crosses, the paper's values it does not")
    text = "; ".join(parts)
    return (f" Marked: {text}." if text else "", f" Marked: {text}." if text else "")


def describe(number: int) -> tuple[str, str]:
    """The book's caption (MyST) and the alt text (plain) of the paper's figure ``number``."""
    if number in SCHEMATICS:
        return SCHEMATICS[number]
    s = STUDIES[f"fig{number:02d}"]
    data = figure_data(number)
    lo, hi = float(np.min(data.curves)), float(np.max(data.curves))
    system = f"the {system_name(s.n)} {_ON[s.pivot]}"
    hz = "(rad/s; Hz on the right axis)"
    span = f"from {lo:.3g} to {hi:.3g} rad/s ({lo / (2 * np.pi):.3g} to {hi / (2 * np.pi):.3g} Hz)"
    marks, alt_marks = _markers(s)
    if s.growth:
        tracked = "the bottom pendulum (the highest mode)" if s.where == "above" else f"pendulum {s.n} (mode {s.n})"
        last = s.n + int(s.grid[1])
        caption = (f"Angular frequency $\\omega$ {hz} of {tracked} of {system} against the number of pendulums "
                   f"$n$, {s.n} to {last}, as unit links are added {s.where} it.{marks}")
        alt = (f"Line plot with dots: the frequency ω of {tracked} of {system} (y axis, rad/s, Hz on the right) "
               f"against the number of pendulums n from {s.n} to {last} (x axis), links added {s.where}; "
               f"it runs {span}.{alt_marks}")
        return caption, alt
    what, of, unit = _WHAT[s.parameter]
    math, plain = _symbol(s.parameter, s.link)
    owner = f" {of} {s.link}" if of else ""
    start, stop, _ = s.grid
    dashed = (" Dashed: the fixed-pivot frequencies, the limit as $m_0 \\to \\infty$." if s.fixed_limit else "")
    alt_dashed = " Dashed horizontal lines: the fixed-pivot limit." if s.fixed_limit else ""
    modes = f"$\\omega_1$ to $\\omega_{{{s.n}}}$" if s.n > 2 else "$\\omega_1$ and $\\omega_2$"
    caption = (f"The {s.n} natural frequencies {modes} {hz} of {system} against {what} {math} ({unit}){owner}, "
               f"{start:g} to {stop:g} {unit}.{dashed}{marks}")
    curves = f"{s.n} curves, one per mode ω₁ to ω{str(s.n).translate(_UNICODE)}"
    alt = (f"Line plot, {curves}: the natural frequencies of {system} (y axis, rad/s; Hz on the right) against "
           f"{what} {plain}{owner} from {start:g} to {stop:g} {unit} (x axis); the frequencies range {span}."
           f"{alt_dashed}{alt_marks}")
    return caption, alt

