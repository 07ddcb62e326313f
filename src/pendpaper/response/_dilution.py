r"""Dissipation dilution: the loss of a pendulum stage is its wires' bending loss, diluted by gravity.

A pendulum's restoring force is mostly gravity, which is lossless; only the small
part stored in the wires' elastic bending near their clamps dissipates.  A wire of
Young's modulus :math:`E`, radius :math:`r` (:math:`I = \pi r^4 / 4`) under tension :math:`T` bends
over the length :math:`d = \sqrt{E I / T}` at each end, and the stage's loss angle is the
wire's, :math:`\phi`, divided by the dilution factor

.. math::

    D = \frac{l}{\sqrt{E I / T}},

with :math:`T` the tension per wire: the weight below the stage shared among its :math:`N`
wires.  This is pygwinc's model (``gwinc.suspension.suspQuad``: ``dil = length /
d_bend``, ``d_bend = sqrt(Y I / tension)``, ``tension = M g / N``, and a horizontal
spring :math:`k = M g / l` with the imaginary part :math:`k \phi / D`): the stage becomes the
complex spring :math:`k_j (1 + i \phi_j / D_j)`, a :class:`~pendpaper.response.Structural`
model with :math:`\eta_j = \phi_j / D_j`, and the pendulum modes have :math:`Q \approx D / \phi` -- the
wire's own :math:`Q = 1 / \phi` times the dilution (exactly, for every mode, when every
stage has the same :math:`\phi / D`).

The aLIGO quadruple suspension (pygwinc's ``aLIGO`` budget; masses 22.1, 21.8, 39.6,
39.6 kg and lengths 0.416, 0.277, 0.341, 0.59 m, top first) hangs from steel wires
(:math:`E` = 212 GPa, :math:`\phi = 2 \times 10^{-4}`) of radii 520, 350, 310 um (2, 4, 4 wires) and
silica fibres (:math:`E` = 72 GPa) whose 400 um ends bend: the dilution factors are
about 93, 87, 121 and 153 (pygwinc's file takes 87, 80 and 106 for the steel stages).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import positive, positive_array
from ..model import Chain
from ._damping import Structural
from ._dynamics import springs


def _per_link(name: str, value: object, n: int, *, allow_zero: bool = False) -> NDArray[np.float64]:
    if np.ndim(value) == 0 and not isinstance(value, (str, bytes)):
        return np.full(n, positive(name, value, allow_zero=allow_zero))
    arr = positive_array(name, value, allow_zero=allow_zero)
    if arr.size != n:
        raise ValueError(f"{name} must be a scalar or hold one value per link ({n}), got {arr.size}: {value!r}")
    return arr


@set_module("pendpaper.response")
def dilution_factors(chain: Chain, youngs_modulus: ArrayLike, radius: ArrayLike, wires: ArrayLike
                     ) -> NDArray[np.float64]:
    r"""Each stage's dilution factor :math:`D_j = l_j / \sqrt{E_j I_j / T_j}` (pygwinc's ``length / d_bend``).

    Parameters
    ----------
    chain : Chain
        The suspension (its masses set the tensions: stage :math:`j` carries :math:`g (m_j + \ldots + m_n)`).
    youngs_modulus : float or array_like
        The wires' Young's modulus :math:`E` in Pa, > 0: one for every stage or one per stage (top first).
    radius : float or array_like
        The wires' radius in m, > 0 (:math:`I = \pi r^4 / 4`).
    wires : float or array_like
        How many wires share stage :math:`j`'s load, > 0 (the tension per wire is :math:`g T_j / N_j`).

    Returns
    -------
    ndarray, shape (n,)
        Dimensionless.

    Examples
    --------
    >>> import pendpaper as pp
    >>> quad = pp.Chain.fixed([22.1, 21.8, 39.6, 39.6], [0.416, 0.277, 0.341, 0.59], g=9.80665)
    >>> d = pp.response.dilution_factors(quad, [212e9, 212e9, 212e9, 72e9], [520e-6, 350e-6, 310e-6, 400e-6],
    ...                                  [2, 4, 4, 4])
    >>> d.round(1)
    array([ 92.6,  87.2, 121.2, 152.8])
    """
    check_chain("chain", chain)
    n = chain.n
    e = _per_link("youngs_modulus", youngs_modulus, n)
    r = _per_link("radius", radius, n)
    count = _per_link("wires", wires, n)
    tension = springs(chain) * chain.lengths / count  # g T_j / N_j, N per wire
    bending = np.sqrt(e * (np.pi * r**4 / 4) / tension)
    return chain.lengths / bending


@set_module("pendpaper.response")
def diluted_loss(
    chain: Chain, loss_angle: ArrayLike, youngs_modulus: ArrayLike | None = None, radius: ArrayLike | None = None,
    wires: ArrayLike | None = None, *, dilution: ArrayLike | None = None,
) -> Structural:
    r"""The suspension's loss from its wires: ``Structural(eta)`` with :math:`\eta_j = \phi_j / D_j` per stage.

    Parameters
    ----------
    chain : Chain
        The suspension.
    loss_angle : float or array_like
        The wires' loss angle :math:`\phi` (:math:`1 / Q` of the wire material in bending), >= 0; one
        or one per stage.  Surface and thermoelastic loss may be folded in (pygwinc's horizontal
        :math:`\phi (1 + \mu_h d_s) + \phi_{TE}`).
    youngs_modulus, radius, wires : float or array_like, optional
        The wires, as for :func:`dilution_factors`; needed unless ``dilution`` is given.
    dilution : float or array_like, optional
        The dilution factors themselves (> 0), when known otherwise (pygwinc's ``Stage.Dilution``).

    Returns
    -------
    Structural
        The loss model; its modes have :math:`Q \approx D / \phi` (:func:`pendpaper.response.quality_factors`).

    Examples
    --------
    >>> import pendpaper as pp
    >>> quad = pp.Chain.fixed([22.1, 21.8, 39.6, 39.6], [0.416, 0.277, 0.341, 0.59], g=9.80665)
    >>> loss = pp.response.diluted_loss(quad, 2e-4, dilution=100.0)  # steel wires, every stage diluted 100 times
    >>> loss, pp.response.quality_factors(quad, loss).round()
    (Structural(eta=[2e-06, 2e-06, 2e-06, 2e-06]), array([500000., 500000., 500000., 500000.]))
    """
    check_chain("chain", chain)
    phi = _per_link("loss_angle", loss_angle, chain.n, allow_zero=True)
    if dilution is not None:
        if youngs_modulus is not None or radius is not None or wires is not None:
            raise ValueError("dilution must be given alone, or youngs_modulus, radius and wires instead, got both")
        d = _per_link("dilution", dilution, chain.n)
    elif youngs_modulus is None or radius is None or wires is None:
        raise ValueError(f"youngs_modulus, radius and wires are all needed without dilution, got "
                         f"youngs_modulus={youngs_modulus!r}, radius={radius!r}, wires={wires!r}")
    else:
        d = dilution_factors(chain, youngs_modulus, radius, wires)
    return Structural(phi / d)
