r"""Exact eigenvalue sensitivities: :math:`\partial\omega_k / \partial p` from the modes; the logarithmic ones.

For :math:`K u = \omega^2 M u` with :math:`u^T M u = 1` the derivative of a simple eigenvalue is
:math:`\partial(\omega^2)/\partial p = u^T (\partial K/\partial p - \omega^2\, \partial M/\partial p)\, u`
(Rayleigh; Fox and Kapoor 1968), and :math:`\partial\omega / \partial p` is that over :math:`2\omega`.  The
matrices' derivatives are taken exactly, as quadratic forms of the mode shapes in the bob positions :math:`x`
(pivot :math:`x_0` first) where the mass is diagonal, :math:`\sum m_i x_i^2` (plus :math:`m_0 x_0^2` for a cart),
and the link angles :math:`\theta_j = (x_j - x_{j-1}) / l_j` carry the potential
:math:`\sum_j g T_j l_j \theta_j^2 + \sum_j k_{rj} (\theta_j - \theta_{j-1})^2` (halves dropped;
:math:`T_j = m_j + \ldots + m_n`, :math:`\theta_0 = 0`: the platform at zero tilt).  With
:math:`h = D^T k_r D \theta` the hinge force on each link (:func:`pendpaper.model.hinge_difference`):

==========================  ======================================================  ===============================
parameter                   :math:`\partial K / \partial p`                         :math:`\partial M / \partial p`
==========================  ======================================================  ===============================
:math:`m_k`                 :math:`g \sum_{j \le k} l_j \theta_j^2`                 :math:`x_k^2`
:math:`l_k`                 :math:`-g T_k \theta_k^2 - 2 \theta_k h_k / l_k`        0
:math:`k_{rk}`              :math:`(\theta_k - \theta_{k-1})^2`                     0
:math:`m_0`                 0                                                       :math:`x_0^2`
:math:`g`                   :math:`\sum_j T_j l_j \theta_j^2`                       0
every mass times :math:`s`  :math:`g \sum_j T_j l_j \theta_j^2` (at :math:`s = 1`)  :math:`\sum m x^2 = 1`
==========================  ======================================================  ===============================

(For :math:`l_k` the positions are held fixed while :math:`\theta_k = (x_k - x_{k-1}) / l_k` changes.)
Eigenvalues closer than ``CLUSTER_RTOL`` (relative, in :math:`\omega`) are treated as one repeated
eigenvalue: there the sorted frequencies are not differentiable, and the values returned are the
eigenvalues of the projected problem :math:`U^T (\partial K - \omega^2 \partial M)\, U` over the cluster's modes,
sorted ascending: the one-sided derivatives of the sorted frequencies as :math:`p` increases (as :math:`p`
decreases, the same numbers in the reverse order).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from .._frequency import check_unit, from_angular
from .._namespace import require, set_module
from .._validation import chain as check_chain
from .._validation import integer, one_of
from ..modal import Modes, modes
from ..model import Chain, horizontal_displacements
from ._parameters import PARAMETERS, PER_LINK

if TYPE_CHECKING:
    from matplotlib.axes import Axes

Array = NDArray[np.float64]
CLUSTER_RTOL = 1e-8
"""Frequencies closer than this (relative) form a cluster, differentiated as one repeated eigenvalue."""


def _forms(chain: Chain, a: Array, b: Array, parameter: str) -> tuple[Array, Array]:
    """``a_i^T dK b_i`` and ``a_i^T dM b_i`` per column ``i``: shape ``(n, k)`` per link, else ``(1, k)``."""
    n, g = chain.n, chain.g
    ta, tb = a[-n:], b[-n:]
    tt = ta * tb
    lengths, hanging = chain.lengths[:, None], chain.hanging_mass[:, None]
    zero = np.zeros((1, a.shape[1]))
    if parameter in ("mass", "cart_mass", "mass_scale"):
        xa, xb = horizontal_displacements(chain, a), horizontal_displacements(chain, b)
        xx = xa * xb
        if parameter == "mass":
            return g * np.cumsum(lengths * tt, axis=0), xx[-n:]
        if parameter == "cart_mass":
            return zero, xx[:1]
        weights = np.concatenate(([chain.cart_mass], chain.masses)) if chain.pivot == "cart" else chain.masses
        return g * (hanging * lengths * tt).sum(axis=0, keepdims=True), (weights[:, None] * xx).sum(0, keepdims=True)
    if parameter == "g":
        return (hanging * lengths * tt).sum(axis=0, keepdims=True), zero
    if parameter == "stiffness":
        return _bend(ta) * _bend(tb), np.zeros_like(tt)
    # length
    dk = -g * hanging * tt
    if chain.stiffness is not None:
        k = chain.stiffness[:, None]
        ha, hb = _bend_transposed(k * _bend(ta)), _bend_transposed(k * _bend(tb))
        dk = dk - (ta * hb + tb * ha) / lengths
    return dk, np.zeros_like(tt)


def _bend(theta: Array) -> Array:
    """``D theta`` (:func:`pendpaper.model.hinge_difference`): ``theta_j - theta_{j-1}``, ``theta_0 = 0``, in O(n)."""
    return np.diff(theta, axis=0, prepend=0.0)


def _bend_transposed(v: Array) -> Array:
    """``D^T v``: ``v_j - v_{j+1}``, ``v_{n+1} = 0``."""
    return v - np.concatenate((v[1:], np.zeros_like(v[:1])))


def _clusters(omega: Array) -> list[tuple[int, int]]:
    """``[start, stop)`` of each run of frequencies within ``CLUSTER_RTOL`` of its neighbour (the zero alone)."""
    runs, start = [], 0
    for i in range(1, omega.size + 1):
        if i == omega.size or not (omega[i] - omega[i - 1] <= CLUSTER_RTOL * omega[i] and omega[i - 1] > 0):
            runs.append((start, i))
            start = i
    return runs


def _derivatives(chain: Chain, parameter: str, found: Modes) -> Array:
    r""":math:`\partial\omega_k / \partial p` of every mode (columns), each instance of ``parameter`` (rows)."""
    omega, shapes = found
    lam = omega**2
    dk, dm = _forms(chain, shapes, shapes, parameter)
    dlam = dk - lam * dm
    for start, stop in _clusters(omega):
        if stop - start < 2:
            continue
        u = shapes[:, start:stop]
        i, j = np.meshgrid(np.arange(stop - start), np.arange(stop - start), indexing="ij")
        pk, pm = _forms(chain, u[:, i.ravel()], u[:, j.ravel()], parameter)
        mean = lam[start:stop].mean()
        projected = (pk - mean * pm).reshape(-1, stop - start, stop - start)
        projected = (projected + projected.transpose(0, 2, 1)) / 2
        dlam[:, start:stop] = np.linalg.eigvalsh(projected)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(omega > 0, dlam / (2 * omega), 0.0)
    return out


@set_module("pendpaper.sweep")
def derivative(chain: Chain, parameter: str, *, link: int | None = None, unit: str = "rad/s") -> Array:
    r"""The exact derivative :math:`\partial \omega_k / \partial p` of every natural frequency, from the modes.

    Parameters
    ----------
    chain : Chain
        The chain, at the point where the derivative is taken.
    parameter : {"mass", "length", "stiffness", "cart_mass", "mass_scale", "g"}
        As for :func:`pendpaper.sweep.vary`: a link's mass (kg), length (m) or hinge
        stiffness (N m/rad, tilt only), the cart mass (kg, cart only), a factor ``s``
        multiplying every mass (bobs and cart; the derivative at ``s = 1``), or g (m/s²).
    link : int, optional
        For ``"mass"``, ``"length"`` and ``"stiffness"`` (and only for them, where it is
        required): the link, 1-based from the top.
    unit : {"rad/s", "Hz"}
        The unit of the frequency in the derivative: rad/s (:math:`\partial \omega / \partial p`, the
        default) or Hz (:math:`\partial f / \partial p = (\partial \omega / \partial p) / 2\pi`).

    Returns
    -------
    ndarray, shape (chain.ndof,)
        :math:`\partial \omega_k / \partial p` in rad/s (or Hz) per unit of the parameter, in the order of
        :func:`~pendpaper.modal.natural_frequencies`; the cart's rigid mode has derivative 0.
        Within a cluster of frequencies closer than ``CLUSTER_RTOL`` (relative) the values are
        the eigenvalues of the projected problem, sorted ascending: the one-sided derivatives
        of the sorted frequencies as the parameter increases (see :mod:`pendpaper.sweep`).

    Raises
    ------
    ValueError
        For a bad chain, parameter or link, or a parameter the chain's pivot lacks.

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.Chain.uniform(2, "fixed")
    >>> pp.sweep.derivative(c, "g").round(6)      # omega ~ sqrt(g): d omega / d g = omega / (2 g)
    array([0.122181, 0.294972])
    >>> (pp.natural_frequencies(c) / (2 * c.g)).round(6)
    array([0.122181, 0.294972])
    >>> pp.sweep.derivative(c, "g", unit="Hz").round(6)  # d f / d g
    array([0.019446, 0.046946])
    """
    check_chain("chain", chain)
    one_of("parameter", parameter, PARAMETERS)
    check_unit(unit)
    per_link = parameter in PER_LINK
    if per_link:
        if link is None:
            raise ValueError(f"link is required for parameter={parameter!r}, got None")
        link = integer("link", link, low=1, high=chain.n, what="a link number")
    elif link is not None:
        raise ValueError(f"link applies only to per-link parameters {PER_LINK}, got link={link!r}")
    if parameter == "stiffness" and chain.pivot != "tilt":
        raise ValueError(f"parameter='stiffness' applies only to pivot='tilt', got pivot={chain.pivot!r}")
    if parameter == "cart_mass" and chain.pivot != "cart":
        raise ValueError(f"parameter='cart_mass' applies only to pivot='cart', got pivot={chain.pivot!r}")
    rows = _derivatives(chain, parameter, modes(chain))
    return from_angular(rows[link - 1] if per_link else rows[0], unit)


@dataclass(frozen=True, eq=False)
class Sensitivity:
    r"""Logarithmic sensitivities :math:`\partial \ln \omega_k / \partial \ln p_j` of a chain (:func:`sensitivity`).

    Attributes
    ----------
    values : ndarray, shape (k, p)
        ``k`` modes by ``p`` parameters: row ``i`` is mode ``modes[i]``, column ``j`` parameter ``parameters[j]``.
    parameters : tuple of str
        The paper's names: ``"m_1" ... "m_n"``, ``"l_1" ... "l_n"``, ``"k_r1" ... "k_rn"``
        (tilt), ``"m_0"`` (cart), ``"g"``.
    modes : ndarray, shape (k,)
        Mode numbers (integers), 1 = the lowest non-zero frequency.
    frequencies : ndarray, shape (k,)
        Those modes' frequencies, rad/s.

    Examples
    --------
    >>> import pendpaper as pp
    >>> s = pp.sweep.sensitivity(pp.Chain.uniform(2, "cart"))
    >>> s.parameters, s.modes.tolist()
    (('m_1', 'm_2', 'l_1', 'l_2', 'm_0', 'g'), [1, 2])
    >>> s.values.round(4)
    array([[ 0.0305,  0.1362, -0.1057, -0.3943, -0.1667,  0.5   ],
           [-0.1138,  0.2805, -0.3943, -0.1057, -0.1667,  0.5   ]])
    """

    values: Array
    parameters: tuple[str, ...]
    modes: NDArray[np.int64]
    frequencies: Array

    def __getitem__(self, parameter: str) -> Array:
        """The column of one parameter, e.g. ``s["m_1"]``: every mode's sensitivity to it."""
        one_of("parameter", parameter, self.parameters)
        return self.values[:, self.parameters.index(parameter)]

    def _rows(self) -> list[list[str]]:
        head = ["mode", "omega", *self.parameters]
        body = [[str(k), f"{w:.4g}", *(f"{v:+.3f}" for v in row)]
                for k, w, row in zip(self.modes, self.frequencies, self.values, strict=True)]
        return [head, *body]

    def __repr__(self) -> str:
        rows = self._rows()
        widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
        lines = ["  ".join(cell.rjust(w) for cell, w in zip(r, widths, strict=True)) for r in rows]
        return "Sensitivity d ln(omega) / d ln(p)\n" + "\n".join(lines)

    def _repr_html_(self) -> str:
        head, *body = self._rows()
        cells = "".join(f"<th>{h}</th>" for h in head)
        rows = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in body)
        return (f"<table><caption>Sensitivity d ln(&omega;) / d ln(p)</caption><thead><tr>{cells}</tr></thead>"
                f"<tbody>{rows}</tbody></table>")

    def plot(self, ax: Axes | None = None) -> Axes:
        """A heat map of ``values`` (modes down, parameters across), on ``ax`` or a new figure; returns the axes."""
        plt = require("matplotlib.pyplot", "Sensitivity.plot()", "figures")
        if ax is None:
            ax = plt.figure(figsize=(1.0 + 0.45 * len(self.parameters), 1.0 + 0.4 * len(self.modes))).gca()
        bound = float(np.abs(self.values).max(initial=0.0)) or 1.0
        image = ax.imshow(self.values, cmap="RdBu_r", vmin=-bound, vmax=bound, aspect="auto")
        ax.set_xticks(range(len(self.parameters)), [_tex(p) for p in self.parameters])
        ax.set_yticks(range(len(self.modes)), [str(k) for k in self.modes])
        ax.set_ylabel("mode")
        ax.grid(False)
        ax.figure.colorbar(image, ax=ax, label=r"$\partial \ln\omega / \partial \ln p$")
        return ax


def _tex(label: str) -> str:
    """``"k_r2"`` -> ``"$k_{r2}$"``, ``"m_0"`` -> ``"$m_{0}$"``, ``"g"`` -> ``"$g$"``."""
    symbol, _, index = label.partition("_")
    return f"${symbol}_{{{index}}}$" if index else f"${symbol}$"


@set_module("pendpaper.sweep")
def sensitivity(chain: Chain) -> Sensitivity:
    r"""The logarithmic sensitivities :math:`\partial \ln \omega_k / \partial \ln p_j` to every parameter of a chain.

    Each link's mass and length, each hinge stiffness (tilt), the cart mass (cart) and g; the
    cart's rigid mode (``ln 0``) is left out.  A zero hinge stiffness has sensitivity 0.

    Parameters
    ----------
    chain : Chain

    Returns
    -------
    Sensitivity

    Examples
    --------
    >>> import pendpaper as pp
    >>> s = pp.sweep.sensitivity(pp.Chain.uniform(2, "fixed"))
    >>> s.parameters
    ('m_1', 'm_2', 'l_1', 'l_2', 'g')
    >>> s.values.round(4)
    array([[ 0.0518, -0.0518, -0.25  , -0.25  ,  0.5   ],
           [-0.3018,  0.3018, -0.25  , -0.25  ,  0.5   ]])
    """
    check_chain("chain", chain)
    found = modes(chain)
    omega = found.frequencies
    first = int(chain.pivot == "cart")
    n = chain.n
    columns, labels = [], []
    families = [("mass", "m_", chain.masses), ("length", "l_", chain.lengths)]
    if chain.pivot == "tilt":
        assert chain.stiffness is not None
        families.append(("stiffness", "k_r", chain.stiffness))
    for parameter, prefix, values in families:
        columns.append(_derivatives(chain, parameter, found) * values[:, None])
        labels += [f"{prefix}{j}" for j in range(1, n + 1)]
    if chain.pivot == "cart":
        assert chain.cart_mass is not None
        columns.append(_derivatives(chain, "cart_mass", found) * chain.cart_mass)
        labels.append("m_0")
    columns.append(_derivatives(chain, "g", found) * chain.g)
    labels.append("g")
    table = np.vstack(columns)[:, first:] / omega[first:]
    return Sensitivity(table.T.copy(), tuple(labels), np.arange(1, chain.ndof - first + 1), omega[first:].copy())
