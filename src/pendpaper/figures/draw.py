r"""Drawing a :class:`~pendpaper.model.Chain` as a textbook schematic: pivot, links, bobs, angles and labels.

Geometry follows the paper (eq. 21): with the pivot at :math:`(x_0, 0)`, bob :math:`i` sits at
:math:`x_i = x_0 + \sum_{j \le i} l_j \sin\theta_j`, :math:`y_i = -\sum_{j \le i} l_j \cos\theta_j`; angles are
measured from the downward vertical, positive towards ``+x``.  The pivot is drawn as

* ``"fixed"`` -- a hatched ceiling;
* ``"cart"``  -- a cart on two wheels on a hatched rail, displaced by ``theta_0`` from the origin ``O``;
* ``"tilt"``  -- a platform tilted by ``alpha`` about the hinge at the pivot, with the ``alpha`` arc to
  the horizontal; hinge springs ``k_ri`` are drawn as spirals around the joints.

Lengths are in the chain's units (metres); the drawing is scaled so that text and line sizes follow the
mean link length.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence

import numpy as np
from matplotlib import patheffects
from matplotlib.axes import Axes
from matplotlib.lines import Line2D
from matplotlib.patches import Arc, Circle, ConnectionPatch, FancyArrowPatch, FancyBboxPatch, Polygon
from numpy.typing import ArrayLike, NDArray

from .._validation import integers
from ..model import Chain, bob_positions

INK = "0.12"
BOB = "0.3"
HIGHLIGHT = "#c0392b"  # the "selected" pendulum of Figs. 6-7
ADDED = "#2e6fba"  # links added in Figs. 6-7
FILL = "0.9"
LABEL_SIZE = 11
LABEL_KINDS = ("angles", "lengths", "masses", "springs")
_HALO = [patheffects.withStroke(linewidth=4.5, foreground="white")]


def joint_positions(chain: Chain, angles: ArrayLike) -> NDArray[np.float64]:
    """Pivot and bob positions, shape ``(n + 1, 2)``: row 0 is the pivot, row ``i`` bob ``i``.

    Parameters
    ----------
    chain : Chain
        The system drawn.
    angles : array_like, shape (chain.ndof,)
        The paper's coordinates: link angles ``theta_1 ... theta_n`` in rad from the downward vertical,
        preceded for the cart by its displacement ``theta_0`` (m), which is the pivot's ``x``.  A mode
        shape (a column of :func:`pendpaper.modal.modes` ``.shapes``) times a small amplitude is a valid input.
        For the tilt pivot give the angles after tilt, ``theta'_k``, measured from the true vertical.
    """
    q = np.asarray(angles, dtype=float)
    if q.shape != (chain.ndof,) or not np.all(np.isfinite(q)):
        raise ValueError(f"angles must be {chain.ndof} finite numbers (the chain's coordinates), got {angles!r}")
    x, y = bob_positions(chain, q)
    return np.column_stack((x, y))


def bob_radii(chain: Chain, scale: float) -> NDArray[np.float64]:
    """Bob radii: ``0.09 * scale`` for the heaviest bob, the others by the cube root of the mass ratio."""
    return 0.09 * scale * np.cbrt(chain.masses / chain.masses.max())


def _subscripted(symbol: str, name: str) -> str:
    return f"${symbol}_{{{name}}}$"


def _label(ax: Axes, xy: ArrayLike, text: str, **kw: object) -> None:
    opts = {"ha": "center", "va": "center", "fontsize": LABEL_SIZE, "color": INK, "zorder": 6}
    ax.text(*np.asarray(xy, dtype=float), text, **(opts | kw))


def _vec(x: float, y: float) -> NDArray[np.float64]:
    return np.array([x, y], dtype=float)


def _rot(alpha: float) -> NDArray[np.float64]:
    c, s = np.cos(alpha), np.sin(alpha)
    return np.array([[c, -s], [s, c]])


def hatched_line(ax: Axes, start: ArrayLike, end: ArrayLike, scale: float, *, side: float = 1.0) -> None:
    """A support surface from ``start`` to ``end``: a line with short hatch strokes on its ``side``.

    ``side=+1`` hatches to the left of the direction ``start -> end`` (above a left-to-right line),
    ``-1`` to the right (below it).
    """
    a, b = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    length = float(np.hypot(*(b - a)))
    along = (b - a) / length
    normal = side * np.array([-along[1], along[0]])
    stroke = 0.09 * scale * (normal - along) / np.sqrt(2)
    ax.plot(*np.column_stack((a, b)), color=INK, lw=1.6, solid_capstyle="butt", zorder=2)
    for t in np.arange(0.08 * scale, length + 1e-9, 0.09 * scale):
        p = a + t * along
        ax.plot(*np.column_stack((p, p + stroke)), color=INK, lw=0.8, zorder=2)


def _cart(ax: Axes, pivot: NDArray[np.float64], scale: float, kinds: set[str]) -> float:
    """Cart, wheels and rail; the origin ``O`` and ``theta_0`` arrow with the "angles" labels.

    Returns the depth below the pivot that the rail and its hatching reach.
    """
    x0 = float(pivot[0])
    w, h, r = 0.9 * scale, 0.34 * scale, 0.07 * scale
    ax.add_patch(FancyBboxPatch((x0 - w / 2, -h / 2), w, h, boxstyle=f"round,pad=0,rounding_size={0.04 * scale}",
                                facecolor=FILL, edgecolor=INK, lw=1.4, zorder=3))
    for dx in (-0.3 * w, 0.3 * w):
        ax.add_patch(Circle((x0 + dx, -h / 2 - r), r, facecolor="white", edgecolor=INK, lw=1.4, zorder=3))
    rail = -h / 2 - 2 * r
    shown = "angles" in kinds and abs(x0) > 0.05 * scale
    left = min(0.0, x0) - w / 2 - 0.35 * scale
    right = max(0.0, x0) + w / 2 + 0.35 * scale
    hatched_line(ax, (left, rail), (right, rail), scale, side=-1)
    if "masses" in kinds:
        _label(ax, (x0 - 0.25 * w, 0.0), _subscripted("m", "0"))
    if shown:
        top = h / 2 + 0.25 * scale
        ax.plot([0.0, 0.0], [rail, top + 0.1 * scale], color=INK, lw=0.8, ls="-.", zorder=1)
        ax.plot([x0, x0], [h / 2, top + 0.1 * scale], color=INK, lw=0.8, ls="-.", zorder=1)
        _label(ax, (-0.06 * scale, rail + 0.1 * scale), "$O$", ha="right")
        ax.add_patch(FancyArrowPatch((0, top), (x0, top), arrowstyle="-|>", mutation_scale=12, color=INK,
                                     lw=1.1, shrinkA=0, shrinkB=0, zorder=4))
        _label(ax, (x0 / 2, top + 0.13 * scale), _subscripted(r"\theta", "0"))
    return h / 2 + 2 * r + 0.09 * scale


def _platform(ax: Axes, pivot: NDArray[np.float64], alpha: float, scale: float, labels: bool) -> None:
    """The tilting platform: a slab rotated by ``alpha`` about the hinge, and the ``alpha`` arc."""
    w, t = 1.6 * scale, 0.1 * scale
    corners = np.array([[-w / 2, 0], [w / 2, 0], [w / 2, t], [-w / 2, t]]) @ _rot(alpha).T + pivot
    ax.add_patch(Polygon(corners, closed=True, facecolor=FILL, edgecolor=INK, lw=1.4, zorder=3))
    hatched_line(ax, corners[3], corners[2], scale, side=1)
    if labels and abs(alpha) > 1e-9:
        reach = 0.6 * w
        ax.plot([pivot[0], pivot[0] + reach], [pivot[1], pivot[1]], color=INK, lw=0.8, ls="--", zorder=1)
        radius = 0.4 * w
        lo, hi = sorted((0.0, np.degrees(alpha)))
        ax.add_patch(Arc(pivot, 2 * radius, 2 * radius, theta1=lo, theta2=hi, color=INK, lw=1.0, zorder=4))
        mid = alpha / 2
        _label(ax, pivot + (radius + 0.14 * scale) * np.array([np.cos(mid), np.sin(mid)]), r"$\alpha$")


def _ceiling(ax: Axes, pivot: NDArray[np.float64], scale: float) -> None:
    half = 0.6 * scale
    hatched_line(ax, pivot - _vec(half, 0.0), pivot + _vec(half, 0.0), scale, side=1)


def _spring(ax: Axes, centre: NDArray[np.float64], inner: float, outer: float, color: str) -> None:
    """A torsion (spiral) spring around a joint: 1.75 turns from radius ``inner`` to ``outer``."""
    phi = np.linspace(0.0, 3.5 * np.pi, 160)
    rho = inner + (outer - inner) * phi / phi[-1]
    start = np.pi / 2
    ax.plot(centre[0] + rho * np.cos(phi + start), centre[1] + rho * np.sin(phi + start), color=color, lw=0.9,
            zorder=5)


def _angle(ax: Axes, joint: NDArray[np.float64], theta: float, radius: float, text: str, scale: float) -> None:
    """Dashed vertical below ``joint``, the arc from it to the link at ``theta``, and the label.

    The label sits in the wedge between the vertical and the link when the wedge is wide enough there,
    otherwise just outside the vertical, level with the arc.
    """
    ax.plot([joint[0], joint[0]], [joint[1], joint[1] - radius - 0.3 * scale], color=INK, lw=0.8, ls="--",
            zorder=1)
    lo, hi = sorted((270.0, 270.0 + np.degrees(theta)))
    ax.add_patch(Arc(joint, 2 * radius, 2 * radius, theta1=lo, theta2=hi, color=INK, lw=1.0, zorder=4))
    reach = radius + 0.17 * scale
    if reach * np.sin(abs(theta)) >= 0.3 * scale:
        mid = -np.pi / 2 + theta / 2
        _label(ax, joint + reach * np.array([np.cos(mid), np.sin(mid)]), text)
    else:
        side = np.sign(theta) or 1.0
        _label(ax, joint + _vec(-side * 0.05 * scale, -radius), text, ha="right" if side > 0 else "left")


def _kinds(labels: bool | Collection[str]) -> set[str]:
    if isinstance(labels, bool):
        return set(LABEL_KINDS) if labels else set()
    kinds = set(labels)
    unknown = kinds - set(LABEL_KINDS)
    if unknown:
        raise ValueError(f"labels must be a bool or a collection of {LABEL_KINDS}, got {labels!r}")
    return kinds


def _link_numbers(name: str, values: Collection[int], n: int) -> set[int]:
    return set(integers(name, values, low=1, high=n, what="a link number"))


def draw_chain(
    ax: Axes,
    chain: Chain,
    angles: ArrayLike,
    *,
    alpha: float = 0.0,
    labels: bool | Collection[str] = True,
    names: Sequence[str] | None = None,
    highlight: Collection[int] = (),
    added: Collection[int] = (),
    dotted: Collection[int] = (),
    scale: float | None = None,
) -> NDArray[np.float64]:
    """Draw ``chain`` at ``angles`` on ``ax`` as a schematic; return the joint positions.

    Parameters
    ----------
    ax : Axes
        Where to draw (finish with :func:`finish_axes`).
    chain : Chain
        The system; its pivot decides what is drawn at the top, its masses the bob sizes.
    angles : array_like, shape (chain.ndof,)
        The paper's coordinates (see :func:`joint_positions`).
    alpha : float
        Tilt of the platform in rad (tilt pivot only; positive turns the platform the way positive
        ``theta`` turns a link).  With a non-zero tilt the angles are labelled ``theta'_k``.
    labels : bool or collection of {"angles", "lengths", "masses", "springs"}
        Which labels to draw; ``True`` for all of them ("springs" applies to the tilt pivot).
    names : sequence of str, optional
        Subscripts of link ``k``'s labels (default ``"1" ... "n"``); Fig. 4 uses ``"n"`` for the last.
    highlight : collection of int
        Bobs (1-based) drawn in the highlight colour: the "selected" pendulum of Figs. 6-7.
    added : collection of int
        Links (1-based) drawn in the "added" colour.
    dotted : collection of int
        Links (1-based) drawn dotted, without angle and length labels, standing for "and so on" (Fig. 4);
        the bob below keeps its mass label.
    scale : float, optional
        Size of pivot, bobs and label offsets; default the mean link length.

    Returns
    -------
    ndarray, shape (n + 1, 2)
        The pivot and the bob centres, as :func:`joint_positions`.
    """
    kinds = _kinds(labels)
    n = chain.n
    names = [str(k) for k in range(1, n + 1)] if names is None else list(names)
    if len(names) != n:
        raise ValueError(f"names must have one entry per link ({n}), got {names!r}")
    highlight, added, dotted = (_link_numbers(key, v, n) for key, v in
                                (("highlight", highlight), ("added", added), ("dotted", dotted)))
    if alpha and chain.pivot != "tilt":
        raise ValueError(f"alpha applies only to pivot='tilt', got {alpha!r} for pivot={chain.pivot!r}")
    scale = float(np.mean(chain.lengths)) if scale is None else scale
    pos = joint_positions(chain, angles)
    theta = np.asarray(angles, dtype=float)[-n:]
    radii = bob_radii(chain, scale)

    clearance = 0.0
    if chain.pivot == "cart":
        clearance = _cart(ax, pos[0], scale, kinds)
    elif chain.pivot == "tilt":
        _platform(ax, pos[0], alpha, scale, "angles" in kinds)
    else:
        _ceiling(ax, pos[0], scale)
    hinge = 0.035 * scale
    ax.add_patch(Circle(pos[0], hinge, facecolor="white", edgecolor=INK, lw=1.3, zorder=8))
    springs = chain.pivot == "tilt" and "springs" in kinds
    # spring k sits around joint k - 1 (the pivot for k = 1): inner and outer radius
    inner = np.concatenate(([hinge], radii[:-1])) + 0.025 * scale
    outer = inner + 0.06 * scale

    prime = "'" if alpha else ""
    for k in range(1, n + 1):
        top, bottom, length, th, name = pos[k - 1], pos[k], chain.lengths[k - 1], theta[k - 1], names[k - 1]
        color = ADDED if k in added else INK
        ax.plot(*np.column_stack((top, bottom)), color=color, lw=2.2, ls=":" if k in dotted else "-",
                solid_capstyle="round", zorder=5, path_effects=_HALO)
        face = HIGHLIGHT if k in highlight else (ADDED if k in added else BOB)
        bob = Circle(bottom, radii[k - 1], facecolor=face, edgecolor=INK, lw=1.2, zorder=7)
        bob.set_gid(f"bob{k}")
        ax.add_patch(bob)
        if springs:
            _spring(ax, top, inner[k - 1], outer[k - 1], color)
            side = -(np.sign(th) or 1.0) if k == 1 else -1.0  # left of a bob: its mass label is on the right
            _label(ax, top + _vec(side * (outer[k - 1] + 0.06 * scale), -0.13 * scale), _subscripted("k", f"r{name}"),
                   ha="right" if side < 0 else "left")
        if "masses" in kinds:
            ring = outer[k] if springs and k < n else radii[k - 1]
            _label(ax, bottom + _vec(ring + 0.07 * scale, 0.0), _subscripted("m", name), ha="left",
                   color=HIGHLIGHT if k in highlight else INK)
        if k in dotted:
            continue
        first = clearance if k == 1 else 0.0
        if "angles" in kinds:
            radius = max(0.38 * length, first + 0.15 * scale)
            _angle(ax, top, th, radius, _subscripted(r"\theta" + prime, name), scale)
        if "lengths" in kinds:
            frac = max(0.5, (first + 0.25 * scale) / length)
            normal = (np.sign(th) or 1.0) * np.array([np.cos(th), np.sin(th)])
            _label(ax, top + frac * (bottom - top) + 0.14 * scale * normal, _subscripted("l", name))
    return pos


def finish_axes(axes: Sequence[Axes], margin: float = 0.12) -> None:
    """Equal aspect, axes off, and one common data window (so several panels share a scale)."""
    boxes = np.array([ax.dataLim.get_points() for ax in axes])
    lo, hi = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
    pad = margin * float(np.max(hi - lo))
    for ax in axes:
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect("equal", adjustable="box")
        ax.set_axis_off()


def panel_arrow(left: Axes, right: Axes, text: str, height: float = 0.55) -> None:
    """A fat grey arrow from panel ``left`` to panel ``right`` at axes height ``height``, ``text`` above it."""
    con = ConnectionPatch((1.0, height), (0.0, height), coordsA=left.transAxes, coordsB=right.transAxes,
                          arrowstyle="simple,head_width=1.0,tail_width=0.4", mutation_scale=16, color="0.6", lw=0)
    left.get_figure().add_artist(con)
    left.annotate(text, (1.0, height), xycoords="axes fraction", xytext=(0, 10), textcoords="offset points",
                  ha="left", va="bottom", fontsize=9, color="0.35")


def growth_legend(ax: Axes) -> None:
    """Legend of Figs. 6-7: the added links and the selected pendulum."""
    handles = [Line2D([], [], color=ADDED, lw=2.2, marker="o", markersize=7, markeredgecolor=INK, label="added links"),
               Line2D([], [], ls="", marker="o", markersize=8, color=HIGHLIGHT, markeredgecolor=INK,
                      label="selected pendulum")]
    ax.legend(handles=handles, loc="lower left", frameon=False)
