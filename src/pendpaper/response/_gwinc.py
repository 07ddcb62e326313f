"""From pygwinc: a ``gwinc`` suspension description (``ifo.Suspension``) as a Chain and its whole loss model.

pygwinc (``gwinc``, the gravitational-wave interferometer noise calculator) describes a
multistage suspension as a struct whose ``Stage`` list runs **from the test mass up**
(its ``Stage[0]`` is the bottom), each with ``Mass`` (kg), ``Length`` (m),
``WireRadius`` (m, NaN for the fibre stage), ``NWires``, the blade's vertical stiffness ``K``
(N/m) and thickness ``Blade`` (m), and optionally ``Dilution`` and ``WireMaterial``; the
materials (``C70Steel``, ``Silica``, ``MaragingSteel``, ...) carry ``Y`` (Pa), ``Phi``, ``Rho``
and the thermoelastic constants.  :func:`from_gwinc` reads that struct (a ``gwinc.Struct`` or
the nested dicts of its ``to_dict()``: pendpaper does not import ``gwinc``) and follows
``gwinc.suspension.suspQuad``:

* the chain: the stages reversed (top first), ``g`` = 9.80665 m/s^2 (gwinc's
  ``scipy.constants.g``), so each link's spring is pygwinc's ``k = g M_below / l``;
* the wire of a stage: ``WireRadius``, else the fibre's (``Fiber.Radius``, or
  ``Ribbon.Width`` for ribbons); material ``WireMaterial``, else silica for the bottom
  stage and C70 steel above; the bottom stage's bending geometry is the fibre's
  (tapered: the end radius ``Fiber.EndRadius``; ribbon: ``W t^3 / 12``);
* the horizontal loss angle: ``phi (1 + mu_h d_s)`` (bulk plus surface loss, ``d_s``
  the material's ``Dissdepth``) and the thermoelastic peak of ``gwinc.suspension.wireTELoss``
  (an :class:`~pendpaper.response.Anelastic` loss), diluted by the stage's ``Dilution`` when
  it is a number, else by ``l / sqrt(Y I / T)``;
* the bottom stage as massive fibres (:class:`~pendpaper.response.Fiber`: ``rho A`` per
  length, ``Y I``, the undiluted loss): violin modes, flexure and the dilution follow;
* the vertical springs: each stage's blade ``K`` with the blade's bulk and thermoelastic
  loss (``bladeTELoss``); the bottom stage's fibres stretching, ``N Y / sum(l_i / A_i)`` over
  a tapered fibre's ends and middle, with the loss ``phi (1 + mu_v d_s)``, in series with its
  blade if it has one (a stage without a blade: its wires' stretch);
* the coupling angle: ``VHCoupling.theta``, else the arm length over the Earth's radius
  (``Infrastructure.Length / R_earth``, when given the whole ``ifo``), as pygwinc's
  ``precomp_suspension``.

What it leaves out: per-stage temperatures (``Suspension.Temp`` serves every stage and its
thermoelastic loss), the fibres' longitudinal waves (their first is near 5 kHz, and their
mass is ``1e-5`` of the test mass's), and pitch, yaw and roll.
"""

from __future__ import annotations

import numbers
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from .._namespace import set_module
from .._validation import ArgumentTypeError
from ..model import Chain
from ._damping import Anelastic
from ._suspension import Fiber, Suspension

GWINC_G = 9.80665
"""Standard gravity, m/s^2: pygwinc's ``gwinc.const.g`` (``scipy.constants.g``)."""


def _get(struct: Any, key: str, default: Any = None) -> Any:
    """``struct[key]`` for a ``gwinc.Struct`` or a dict; ``default`` when it is absent."""
    if isinstance(struct, Mapping):
        return struct.get(key, default)
    try:
        return struct[key] if key in struct else default
    except TypeError:
        return getattr(struct, key, default)


def _number(struct: Any, key: str) -> float:
    value = _get(struct, key)
    return float("nan") if value is None else float(value)


def _thermoelastic(tension: float, area_end: float, temperature: float, material: Any, ribbon: float | None
                   ) -> tuple[float, float]:
    """pygwinc's ``wireTELoss`` as ``(delta, tau)``: a wire's thermoelastic loss ``delta omega tau / (1 + (omega
    tau)^2)`` in bending."""
    rho, c, k, y = (_number(material, key) for key in ("Rho", "C", "K", "Y"))
    alpha, beta = _number(material, "Alpha"), _number(material, "dlnEdT")
    tau = 7.37e-2 * 4 * (rho * c * area_end) / (np.pi * k) if ribbon is None else rho * c * ribbon**2 / (k * np.pi**2)
    delta = (alpha - tension * beta / (area_end * y)) ** 2 * y * temperature / (rho * c)
    return float(delta), float(tau)


EARTH_RADIUS = 6.3781e6
"""The Earth's radius in m: pygwinc's ``gwinc.const.R_earth``."""


def _blade(stage: Any, material: Any, temperature: float) -> tuple[float, float, float, float]:
    """A stage's blade: ``(K, phi, delta, tau)``, pygwinc's ``bladeTELoss`` (NaN ``K`` without a blade)."""
    rho, c, k, y, alpha = (_number(material, key) for key in ("Rho", "C", "K", "Y", "Alpha"))
    tau = rho * c * _number(stage, "Blade") ** 2 / (k * np.pi**2)
    return _number(stage, "K"), _number(material, "Phi"), y * alpha**2 * temperature / (rho * c), tau


def _coupling(struct: Any, suspension: Any, coupling: float | None) -> float:
    if coupling is not None:
        return float(coupling)
    theta = _get(_get(suspension, "VHCoupling", {}) or {}, "theta")
    if theta is not None:
        return float(theta)
    arm = _get(_get(struct, "Infrastructure", {}) or {}, "Length")
    return float("nan") if arm is None else float(arm) / EARTH_RADIUS


@set_module("pendpaper.response")
def from_gwinc(suspension: Any, *, coupling: float | None = None) -> tuple[Chain, Suspension]:
    """A pygwinc suspension as a fixed-pivot :class:`~pendpaper.model.Chain` and its whole loss model.

    Parameters
    ----------
    suspension : gwinc.struct.Struct or dict
        pygwinc's suspension struct, e.g. ``gwinc.load_budget("aLIGO").ifo.Suspension``
        (stages listed from the test mass up), or its ``to_dict()``; or the whole ``ifo``, whose
        arm length gives the coupling angle.
    coupling : float, optional
        The vertical-to-beam-line coupling angle in rad; default ``VHCoupling.theta``, else the arm
        length over the Earth's radius, else NaN (unknown: ``direction="total"`` then refuses).

    Returns
    -------
    chain : Chain
        Top stage first; ``g`` pygwinc's, 9.80665 m/s^2.
    loss : Suspension
        As :class:`~pendpaper.response.Suspension` describes: ``loss.horizontal`` the point-mass chain's diluted loss,
        ``loss.fiber`` the bottom stage's fibres, ``loss.vertical`` and ``loss.vertical_loss`` the
        vertical springs, ``loss.coupling`` the angle.

    Raises
    ------
    ArgumentTypeError
        For a ``suspension`` that is not a struct (a string, a number, a list, None).
    ValueError
        For a struct without stages, or a stage whose numbers are not positive.

    Examples
    --------
    >>> import pendpaper as pp
    >>> stage = {"Mass": 40.0, "Length": 0.6, "NWires": 4, "K": float("nan"), "WireRadius": float("nan")}
    >>> silica = {"Y": 7.2e10, "Phi": 4e-10, "Rho": 2200.0, "C": 772.0, "K": 1.38, "Alpha": 3.9e-7, "dlnEdT": 1.5e-4}
    >>> sus = {"Stage": [stage], "FiberType": "Round", "Fiber": {"Radius": 2e-4}, "Temp": 290.0, "Silica": silica}
    >>> chain, loss = pp.response.from_gwinc(sus, coupling=6.3e-4)
    >>> chain, loss.fiber.wires, round(loss.vertical[0])
    (Chain(pivot='fixed', masses=[40.], lengths=[0.6], g=9.80665), 4.0, 60319)
    """
    whole = _get(suspension, "Suspension") if not isinstance(suspension, (str, bytes)) else None
    struct, suspension = (suspension, whole) if whole is not None else (suspension, suspension)
    if suspension is None or isinstance(suspension, (str, bytes, numbers.Number, Sequence)):
        raise ArgumentTypeError(f"suspension must be a struct (gwinc's ifo.Suspension, a dict or an object with a "
                                f"Stage attribute), got {suspension!r}")
    stages = list(_get(suspension, "Stage") or [])[::-1]
    if not stages:
        raise ValueError(f"suspension must list its stages under 'Stage', got {suspension!r}")
    chain = Chain.fixed([_number(s, "Mass") for s in stages], [_number(s, "Length") for s in stages], g=GWINC_G)
    fiber_type = _get(suspension, "FiberType", "Round")
    fibre, ribbon = _get(suspension, "Fiber", {}), _get(suspension, "Ribbon", {})
    temperature = _number(suspension, "Temp")
    load = GWINC_G * np.cumsum(chain.masses[::-1])[::-1]
    horizontal = np.zeros((3, chain.n))  # eta, delta, tau of each link
    vertical, vertical_loss = np.zeros(chain.n), np.zeros((3, chain.n))
    fiber = None
    for j, stage in enumerate(stages):
        last = j == len(stages) - 1
        radius = _number(stage, "WireRadius")
        if np.isnan(radius):
            radius = _number(ribbon, "Width") if fiber_type == "Ribbon" else _number(fibre, "Radius")
        count = _number(stage, "NWires")
        material = _get(suspension, _get(stage, "WireMaterial") or ("Silica" if last else "C70Steel"))
        area = area_end = np.pi * radius**2
        inertia, mu_v, thickness, end_length = np.pi * radius**4 / 4, 2 / radius, None, 0.0
        mu_h = 2 * mu_v
        if last and fiber_type == "Ribbon":
            thickness = _number(ribbon, "Thickness")
            area = area_end = radius * thickness
            inertia = radius * thickness**3 / 12
            mu_v = 2 * (radius + thickness) / (radius * thickness)
            mu_h = mu_v * (3 * count * radius + thickness) / (count * radius + thickness)
        elif last and fiber_type == "Tapered":
            end = _number(fibre, "EndRadius")
            area_end, inertia, mu_h = np.pi * end**2, np.pi * end**4 / 4, 4 / end
            end_length = _number(fibre, "EndLength")
        depth = float(_get(material, "Dissdepth", 0.0) or 0.0)
        phi = _number(material, "Phi")
        tension = load[j] / count
        delta, tau = _thermoelastic(tension, area_end, temperature, material, thickness)
        dilution = _number(stage, "Dilution")
        if np.isnan(dilution):
            dilution = chain.lengths[j] / np.sqrt(_number(material, "Y") * inertia / tension)
        horizontal[:, j] = phi * (1 + mu_h * depth) / dilution, delta / dilution, tau
        y, length = _number(material, "Y"), chain.lengths[j]
        stretch = count * y / ((length - 2 * end_length) / area + 2 * end_length / area_end)
        blade = _blade(stage, _get(suspension, _get(stage, "BladeMaterial") or "MaragingSteel"), temperature)
        if last:
            fiber = Fiber(count, _number(material, "Rho") * area, y * inertia,
                          Anelastic(phi * (1 + mu_h * depth), delta, tau))
        if np.isnan(blade[0]) or last:
            vertical[j], vertical_loss[:, j] = stretch, (phi * (1 + mu_v * depth), 0.0, 0.0)
        if not np.isnan(blade[0]):  # the blade alone, or in series with the fibres' stretch (to first order in loss)
            share = 1.0 if not last else stretch / (blade[0] + stretch)
            eta = blade[1] * share + (0.0 if not last else vertical_loss[0, j] * (1 - share))
            vertical[j] = blade[0] * share
            vertical_loss[:, j] = eta, blade[2] * share, blade[3]
    return chain, Suspension(Anelastic(*horizontal), fiber=fiber, vertical=vertical,
                             vertical_loss=Anelastic(*vertical_loss), coupling=_coupling(struct, suspension, coupling))
