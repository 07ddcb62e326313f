"""Parameter sweeps (vary one parameter, add links) and extrema: the implementation of :mod:`pendpaper.sweep`."""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._frequency import check_unit, from_angular
from .._namespace import set_module
from .._validation import chain as check_chain
from .._validation import integer, integers, one_of, positive, real_array
from ..modal import METHODS, batch_frequencies, natural_frequencies
from ..model import Chain, ChainArrays
from ._parameters import PARAMETERS, PER_LINK

_FIELDS = {"mass": "masses", "length": "lengths", "stiffness": "stiffness"}  # the ChainArrays rows they set


@set_module("pendpaper.sweep")
def chain_at(chain: Chain, parameter: str, value: float, link: int | None = None) -> Chain:
    """The chain with one parameter set to ``value``: one point of a sweep (:func:`vary`).

    Parameters
    ----------
    chain : Chain
        The chain; every other parameter stays as it is.
    parameter : {"mass", "length", "stiffness", "cart_mass", "mass_scale", "g"}
        What is set (:data:`PARAMETERS`; their units are those of :func:`vary`).  ``"mass_scale"`` multiplies
        every mass, the cart's too, by ``value``.
    value : float
        The new value: > 0 (``"stiffness"``: >= 0).
    link : int, optional
        For ``"mass"``, ``"length"`` and ``"stiffness"`` (and only for them, where it is required): the link,
        1-based from the top.

    Returns
    -------
    Chain

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.sweep.chain_at(pp.Chain.uniform(2, "cart"), "mass", 5.0, link=1).masses
    array([5., 1.])
    >>> pp.sweep.chain_at(pp.Chain.uniform(2, "cart"), "mass_scale", 2.0).cart_mass
    2.0
    """
    check_chain("chain", chain)
    one_of("parameter", parameter, PARAMETERS)
    if parameter in PER_LINK:
        if link is None:
            raise ValueError(f"link is required for parameter={parameter!r}, got None")
        return chain.with_link(link, **{parameter: value})
    if link is not None:
        raise ValueError(f"link applies only to per-link parameters {PER_LINK}, got link={link!r}")
    if parameter == "mass_scale":
        value = positive("mass_scale", value)
        cart = None if chain.cart_mass is None else chain.cart_mass * value
        return chain.replace(masses=chain.masses * value, cart_mass=cart)
    return chain.replace(**{parameter: value})


def _sweep_values(parameter: str, values: ArrayLike) -> NDArray[np.float64]:
    """``values`` of ``parameter`` as a 1-D float array, each finite and > 0 (``"stiffness"``: >= 0)."""
    vals = real_array("values", values)
    if vals.ndim != 1:
        raise ValueError(f"values must be one-dimensional, got shape {vals.shape}")
    bad = ~(np.isfinite(vals) & (vals >= 0 if parameter == "stiffness" else vals > 0))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        bound = ">= 0" if parameter == "stiffness" else "> 0"
        raise ValueError(f"values must be finite and {bound} for parameter={parameter!r}, got {float(vals[i])!r} "
                         f"at index {i} of {values!r}")
    return vals


def _sweep_arrays(chain: Chain, parameter: str, values: NDArray[np.float64], link: int | None) -> ChainArrays:
    """The chains of a sweep, one row per value, as :func:`chain_at` would build them one by one."""
    arrays = ChainArrays.from_chain(chain, values.size)
    if parameter in PER_LINK:
        assert link is not None
        getattr(arrays, _FIELDS[parameter])[:, link - 1] = values
        return arrays
    if parameter == "mass_scale":
        arrays.masses[:] *= values[:, None]
        return arrays._replace(cart_mass=None if arrays.cart_mass is None else arrays.cart_mass * values)
    return arrays._replace(**{parameter: values.copy()})


@set_module("pendpaper.sweep")
def vary(
    chain: Chain, parameter: str, values: ArrayLike, *, link: int | None = None, method: str = "auto",
    unit: str = "rad/s",
) -> NDArray[np.float64]:
    r"""Natural frequencies along a one-parameter sweep.

    The structured solver (``method="auto"`` or ``"structured"``) builds the
    factors of every point at once (:class:`pendpaper.model.ChainArrays`) and
    returns what :func:`~pendpaper.modal.natural_frequencies` gives point by point;
    ``method="dense"`` solves the paper's matrices point by point.

    Parameters
    ----------
    chain : Chain
        The chain whose parameter is swept; every other parameter stays as it is.
    parameter : {"mass", "length", "stiffness", "cart_mass", "mass_scale", "g"}
        What is swept (the names in ``PARAMETERS``):

        * ``"mass"``: the bob mass ``m_k`` of link ``link``, kg, each value > 0;
        * ``"length"``: the link length ``l_k`` of link ``link``, m, > 0;
        * ``"stiffness"``: the hinge stiffness ``k_rk`` of hinge ``link`` (``k_r1`` joins the
          top link to the platform), N m/rad, >= 0; tilting pivot only;
        * ``"cart_mass"``: the cart mass ``m_0``, kg, > 0; translating pivot (cart) only;
        * ``"mass_scale"``: a factor, > 0, multiplying every mass (bobs and cart) of ``chain``;
        * ``"g"``: the gravitational acceleration, m/s², > 0.
    values : array_like
        The values of ``parameter``, one-dimensional (one sweep point each), in the units above.
    link : int, optional
        For ``"mass"``, ``"length"`` and ``"stiffness"`` (and only for them, where it is
        required): the link swept, 1-based from the top as in the paper, ``1 <= link <= chain.n``.
    method : {"auto", "structured", "dense"}
        The solver (see above); all three give the same frequencies to rounding.
    unit : {"rad/s", "Hz"}
        The unit of the frequencies returned: angular (the default) or ordinary, :math:`\omega / 2\pi`.

    Returns
    -------
    ndarray, shape (len(values), chain.ndof)
        Row ``i`` holds the ascending frequencies (in ``unit``) at ``values[i]``.

    Raises
    ------
    ValueError
        For a bad parameter, link or value, or a point whose chain is beyond the
        double range (:func:`~pendpaper.modal.natural_frequencies`; the message gives the
        point's row as ``chain i of p``).

    Examples
    --------
    >>> import pendpaper as pp
    >>> w = pp.sweep.vary(pp.Chain.uniform(2, "cart"), "cart_mass", [1.0, 20.0])
    >>> w.round(3)
    array([[0.   , 3.527, 6.813],
           [0.   , 2.496, 5.83 ]])
    """
    one_of("method", method, METHODS)
    check_unit(unit)
    chain_at(chain, parameter, 1.0, link)  # the chain, parameter, link and pivot must fit together, as for one point
    vals = _sweep_values(parameter, values)
    if method == "dense":
        return np.array([natural_frequencies(chain_at(chain, parameter, float(v), link), method=method, unit=unit)
                         for v in vals]).reshape(vals.size, chain.ndof)
    return from_angular(batch_frequencies(_sweep_arrays(chain, parameter, vals, link)), unit)


@set_module("pendpaper.sweep")
def grow(chain: Chain, counts: Sequence[int], where: str = "below") -> list[NDArray[np.float64]]:
    """Frequencies as ``counts[i]`` unit links (1 kg, 1 m, k_r = 1) are added ``"below"`` or ``"above"``.

    The paper's Figs. 35-36 and Sect. 6.1's sweeps of the number of links
    (:meth:`pendpaper.model.Chain.add_links` for one count).

    Parameters
    ----------
    chain : Chain
        The chain to grow.
    counts : sequence of int
        How many links to add, each >= 0 (Python or NumPy integers; not floats).
    where : {"below", "above"}
        Add them below the bottom bob or between the pivot and the top link.

    Returns
    -------
    list of ndarray
        One array of frequencies (rad/s) per count, since the number of modes changes.

    Examples
    --------
    >>> import pendpaper as pp
    >>> [w.round(3) for w in pp.sweep.grow(pp.Chain.uniform(1, "fixed"), [0, 1])]
    [array([3.132]), array([2.397, 5.787])]
    """
    check_chain("chain", chain)
    one_of("where", where, ("below", "above"))
    return [natural_frequencies(chain.add_links(c, where)) for c in integers("counts", counts, low=0)]


class Extremum(NamedTuple):
    """Where a frequency (or a gap between two) is least or greatest along a sweep.

    Attributes
    ----------
    at : float
        The parameter's value there.
    value : float
        The frequency (or gap) there, rad/s.
    interior : bool
        True for a stationary point inside the range; False when the extremum
        is at an end of it (then ``at`` is that end).

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> chain = pp.Chain.uniform(8, "cart")
    >>> e = pp.sweep.extremum(chain, "length", np.linspace(0.1, 1.0, 91), (5, 4), link=7)
    >>> f"{e.at:.6f}", f"{e.value:.6f}", e.interior
    ('0.751831', '1.702289', True)
    """

    at: float
    value: float
    interior: bool


@set_module("pendpaper.sweep")
def extremum(
    chain: Chain,
    parameter: str,
    values: ArrayLike,
    mode: int | tuple[int, int],
    *,
    link: int | None = None,
    kind: str = "min",
) -> Extremum:
    """The least (or greatest) frequency of one mode, or gap between two, along a sweep, located to ~1e-8.

    The sweep ``values`` brackets it on a grid, and bounded Brent minimization
    between the grid's neighbours of the best point locates it, so the result
    does not carry the grid's resolution.

    Parameters
    ----------
    chain : Chain
        The chain swept.
    parameter, link :
        As for :func:`vary`.
    values : array_like
        The grid over the range, increasing (at least 3 points).
    mode : int or (int, int)
        A column of :func:`vary`'s result (0-based, as in NumPy: ``-1`` the highest;
        for a cart chain column 0 is the zero rigid-body mode), or a pair
        ``(i, j)`` for the gap ``w[:, i] - w[:, j]``.
    kind : {"min", "max"}
        Least or greatest.

    Returns
    -------
    Extremum

    Raises
    ------
    ValueError
        For a bad ``kind`` or ``mode``, or ``values`` not increasing.

    Examples
    --------
    >>> import pendpaper as pp
    >>> dip = pp.sweep.extremum(pp.Chain.uniform(3, "cart"), "mass", [1, 2, 3, 4], -1, link=1)
    >>> round(dip.at, 3), dip.interior
    (2.051, True)
    """
    from scipy.optimize import minimize_scalar  # only here: keeps `import pendpaper` light

    chain_at(chain, parameter, 1.0, link)  # the chain, parameter, link and pivot must fit together
    one_of("kind", kind, ("min", "max"))
    grid = _sweep_values(parameter, values)
    if grid.size < 3 or not np.all(np.diff(grid) > 0):
        raise ValueError(f"values must be an increasing grid of at least 3 points, got {values!r}")
    columns = (mode,) if not isinstance(mode, tuple) else mode
    if len(columns) not in (1, 2):
        raise ValueError(f"mode must be a column or a pair of columns, got {mode!r}")
    columns = tuple(integer("mode", c, low=-chain.ndof, high=chain.ndof - 1) for c in columns)
    sign = 1.0 if kind == "min" else -1.0

    def along(w: NDArray[np.float64]) -> NDArray[np.float64]:
        return sign * (w[:, columns[0]] - (w[:, columns[1]] if len(columns) == 2 else 0.0))

    on_grid = along(vary(chain, parameter, grid, link=link))
    i = int(np.argmin(on_grid))
    if i in (0, grid.size - 1):
        return Extremum(float(grid[i]), float(sign * on_grid[i]), False)
    found = minimize_scalar(lambda x: float(along(vary(chain, parameter, [x], link=link))[0]),
                            bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                            options={"xatol": 1e-10 * max(1.0, abs(grid[i]))})
    best = min((found.fun, found.x), (on_grid[i], grid[i]))
    return Extremum(float(best[1]), float(sign * best[0]), True)
