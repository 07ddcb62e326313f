"""Parameter studies: vary one parameter of a chain, or add links above / below.

``parameter`` names what is varied:

================  ==========================================================
``"mass"``        bob mass ``m_k`` of link ``link`` (1-based), kg
``"length"``      link length ``l_k``, m
``"stiffness"``   hinge stiffness ``k_rk`` (tilt pivot), N m/rad
``"cart_mass"``   cart mass ``m_0`` (cart pivot), kg
``"mass_scale"``  every mass (bobs and cart) multiplied by the value
``"g"``           gravitational acceleration, m/s^2
================  ==========================================================
"""

from __future__ import annotations

import numbers
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .chain import Chain
from .modal import METHODS, natural_frequencies, spectrum
from .positions import ChainArrays

PARAMETERS = ("mass", "length", "stiffness", "cart_mass", "mass_scale", "g")
_PER_LINK = {"mass": "mass", "length": "length", "stiffness": "stiffness"}
_FIELDS = {"mass": "masses", "length": "lengths", "stiffness": "stiffness"}  # the ChainArrays rows they set


def chain_at(chain: Chain, parameter: str, value: float, link: int | None = None) -> Chain:
    """The chain with ``parameter`` (of link ``link``, 1-based) set to ``value``."""
    if parameter not in PARAMETERS:
        raise ValueError(f"parameter must be one of {PARAMETERS}, got {parameter!r}")
    if parameter in _PER_LINK:
        if link is None:
            raise ValueError(f"link is required for parameter={parameter!r}, got None")
        return chain.with_link(link, **{_PER_LINK[parameter]: value})
    if link is not None:
        raise ValueError(f"link applies only to per-link parameters {tuple(_PER_LINK)}, got link={link!r}")
    if parameter == "mass_scale":
        if isinstance(value, bool) or not isinstance(value, numbers.Real) or not np.isfinite(value) or value <= 0:
            raise ValueError(f"mass_scale must be a finite number > 0, got {value!r}")
        cart = None if chain.cart_mass is None else chain.cart_mass * value
        return chain.replace(masses=chain.masses * value, cart_mass=cart)
    return chain.replace(**{parameter: value})


def _sweep_arrays(chain: Chain, parameter: str, values: NDArray[np.float64], link: int | None) -> ChainArrays:
    """The chains of a sweep, one row per value, as :func:`chain_at` would build them one by one."""
    chain_at(chain, parameter, 1.0, link)  # the parameter, link and pivot must fit together, as for one point
    allowed = values >= 0 if parameter == "stiffness" else values > 0
    bad = ~(np.isfinite(values) & allowed)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        bound = ">= 0" if parameter == "stiffness" else "> 0"
        raise ValueError(
            f"values must be finite and {bound} for parameter={parameter!r}, got {float(values[i])!r} at index {i}"
        )
    arrays = ChainArrays.from_chain(chain, values.size)
    if parameter in _PER_LINK:
        assert link is not None
        getattr(arrays, _FIELDS[parameter])[:, link - 1] = values
        return arrays
    if parameter == "mass_scale":
        arrays.masses[:] *= values[:, None]
        return arrays._replace(cart_mass=None if arrays.cart_mass is None else arrays.cart_mass * values)
    return arrays._replace(**{parameter: values.copy()})


def vary(
    chain: Chain, parameter: str, values: ArrayLike, *, link: int | None = None, method: str = "auto"
) -> NDArray[np.float64]:
    """Natural frequencies along a one-parameter sweep.

    The structured solver (``method="auto"`` or ``"structured"``) builds the
    factors of every point at once (:class:`pendpaper.positions.ChainArrays`) and
    returns what :func:`pendpaper.natural_frequencies` gives point by point;
    ``method="dense"`` solves the paper's matrices point by point.

    Returns
    -------
    ndarray, shape (len(values), chain.ndof)
        Row ``i`` holds the ascending frequencies (rad/s) at ``values[i]``.

    Examples
    --------
    >>> import pendpaper as pp
    >>> w = pp.sweep.vary(pp.Chain.uniform(2, "cart"), "cart_mass", [1.0, 20.0])
    >>> w.round(3)
    array([[0.   , 3.527, 6.813],
           [0.   , 2.496, 5.83 ]])
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    vals = np.asarray(values, dtype=float)
    if vals.ndim != 1:
        raise ValueError(f"values must be one-dimensional, got shape {vals.shape}")
    if method == "dense":
        return np.array([natural_frequencies(chain_at(chain, parameter, float(v), link), method=method)
                         for v in vals]).reshape(vals.size, chain.ndof)
    return spectrum(_sweep_arrays(chain, parameter, vals, link))


def grow(chain: Chain, counts: Sequence[int], where: str = "below") -> list[NDArray[np.float64]]:
    """Frequencies as ``counts[i]`` unit links (1 kg, 1 m, k_r = 1) are added ``"below"`` or ``"above"``.

    Returns one array per count, since the number of modes changes.
    """
    return [natural_frequencies(chain.add_links(int(c), where)) for c in counts]
