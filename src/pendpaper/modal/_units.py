"""Reduced units: a chain rescaled by powers of two, exactly, so that its arithmetic stays in range.

The natural frequencies depend only on the mass ratios, the length ratios, the
hinge stiffnesses relative to ``m g l`` and on ``sqrt(g / l)``.  Every solver
(:mod:`pendpaper.modal`) and the forced response (:mod:`pendpaper.response`)
therefore works on the chain scaled to a heaviest bob, a longest link and a ``g``
of order one, and scales the results back: power-of-two scaling rounds nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .._namespace import set_module
from .._validation import ArgumentTypeError
from .._validation import chain as check_chain
from ..model import Chain, ChainArrays
from ._forms import hinged_band, link_gram

Array = NDArray[np.float64]

_TINY, _HUGE = float(np.finfo(np.float64).tiny), float(np.finfo(np.float64).max)


class Units(NamedTuple):
    """Powers of two from reduced chains back to the given ones, one per chain (row): what :func:`reduced_chain`
    returns beside the reduced chain.

    Given = reduced times ``2**e``: masses (and the cart) with ``e = mass`` (even),
    lengths with ``length``, ``g`` with ``length + 2 time``, hinge stiffnesses with
    ``mass + 2 length + 2 time`` (like ``m g l``) and so frequencies with ``time``
    (like ``sqrt(g / l)``).

    Attributes
    ----------
    mass, length, time : ndarray of int64, shape (p,)
        The exponents, one per chain.

    Examples
    --------
    >>> import pendpaper as pp
    >>> _, units = pp.modal.reduced_chain(pp.Chain.fixed([8.0], [0.25], g=9.81))
    >>> int(units.mass[0]), int(units.length[0]), int(units.time[0])
    (2, -2, 1)
    """

    mass: NDArray[np.int64]
    length: NDArray[np.int64]
    time: NDArray[np.int64]


def _exponent(x: Array) -> NDArray[np.int64]:
    """``e`` with ``x = f 2**e``, ``0.5 <= f < 1``."""
    return np.frexp(x)[1].astype(np.int64)


def _where(p: int, row: int) -> str:
    return f" (chain {row} of {p})" if p > 1 else ""


def _check_ratios(name: str, reduced: Array, given: Array, reference: Callable[[int], str]) -> None:
    """Refuse ``given`` (p, k) where its ratio ``reduced`` to the reference is not a normal double (0 is exact)."""
    bad = ~(((reduced >= _TINY) | (given == 0)) & (reduced <= _HUGE))
    if bad.any():
        row, i = (int(x) for x in np.argwhere(bad)[0])
        at = f" at index {i}" if given.shape[1] > 1 else ""
        raise ValueError(f"{name} must be within a factor of about 1e307 of {reference(row)} (the ratio is not a "
                         f"normal double), got {float(given[row, i])!r}{at}{_where(given.shape[0], row)}")


def reduced(arrays: ChainArrays) -> tuple[ChainArrays, Units]:
    """The chains rescaled by powers of two (exactly) so that the heaviest bob, the longest link and ``g`` are O(1).

    The natural frequencies depend only on the mass ratios, the length ratios,
    the hinge stiffnesses relative to ``m g l`` and on ``sqrt(g / l)``: so masses
    of :math:`10^{308}` kg (whose sum overflows), a ``g`` of :math:`10^{308}` or links of
    :math:`10^{-300}` m are solved in these units and the frequencies scaled back by
    ``2**time`` (:func:`restored_frequencies`).  Power-of-two scaling rounds
    nothing, so a chain that needs no rescaling gives the same result either way.

    Raises
    ------
    ValueError
        Naming the parameter, if a ratio that the frequencies depend on is not a
        normal double (a mass below about :math:`10^{-307}` times the heaviest bob's, a
        length below about :math:`10^{-307}` times the longest, a cart mass or a non-zero
        hinge stiffness beyond ``1e+-307`` times its reference): it would hold
        fewer digits than a double, or none.  Or if, even so, a squared frequency
        in these units overflows (a very light bob under a very heavy load, a link
        far shorter than the longest, a very stiff hinge): the chain's frequencies
        then span more than the double range.
    """
    if not isinstance(arrays, ChainArrays):
        raise ArgumentTypeError(f"arrays must be a pendpaper.model.ChainArrays, got {arrays!r}")
    mass = 2 * ((_exponent(arrays.masses.max(axis=1)) - 1) // 2)  # heaviest bob in [1, 4)
    length = _exponent(arrays.lengths.max(axis=1)) - 1  # longest link in [1, 2)
    time = (_exponent(arrays.g) - 3 - length) // 2  # g in [4, 16), like 9.81
    units = Units(mass, length, time)
    p = arrays.masses.shape[0]

    def bob(row: int) -> str:
        return f"the heaviest bob ({float(arrays.masses[row].max())!r} kg)"

    with np.errstate(over="ignore", under="ignore"):
        masses = np.ldexp(arrays.masses, -mass[:, None])
        lengths = np.ldexp(arrays.lengths, -length[:, None])
        g = np.ldexp(arrays.g, -(length + 2 * time))
        cart = None if arrays.cart_mass is None else np.ldexp(arrays.cart_mass, -mass)
        hinge = -(mass + 2 * length + 2 * time)[:, None]
        hinges = None if arrays.stiffness is None else np.ldexp(arrays.stiffness, hinge)
    _check_ratios("masses", masses, arrays.masses, bob)
    _check_ratios("lengths", lengths, arrays.lengths,
                  lambda row: f"the longest link ({float(arrays.lengths[row].max())!r} m)")
    if cart is not None:
        _check_ratios("cart_mass", cart[:, None], arrays.cart_mass[:, None], bob)  # type: ignore[index]
    if hinges is not None:
        _check_ratios("stiffness", hinges, arrays.stiffness, lambda row: (  # type: ignore[arg-type]
            f"m g l (heaviest bob {float(arrays.masses[row].max())!r} kg, g = {float(arrays.g[row])!r} m/s^2, "
            f"longest link {float(arrays.lengths[row].max())!r} m)"))
    unit = ChainArrays(arrays.pivot, masses, lengths, cart, hinges, g)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        operator = hinged_band(unit) if hinges is not None else np.concatenate(link_gram(unit), axis=1)
    finite = np.isfinite(operator).all(axis=tuple(range(1, operator.ndim)))
    if not finite.all():
        row = int(np.flatnonzero(~finite)[0])
        raise ValueError(f"{_parameters(arrays)} span too wide a range: the chain's squared natural frequencies "
                         f"in units of g / max(lengths) overflow (a very light bob under a heavy load, a very short "
                         f"link or a very stiff hinge){_where(p, row)}")
    return unit, units


def _parameters(arrays: ChainArrays) -> str:
    names = ["masses", "lengths"] + ["cart_mass"] * (arrays.cart_mass is not None)
    names += ["stiffness"] * (arrays.stiffness is not None)
    return f"{', '.join(names[:-1])} and {names[-1]}"


@set_module("pendpaper.modal")
def reduced_chain(chain: Chain) -> tuple[Chain, Units]:
    """The chain in reduced units: rescaled by powers of two (exactly) so that its heaviest bob, its longest link
    and ``g`` are of order one.

    The natural frequencies depend only on the mass ratios, the length ratios, the hinge stiffnesses relative
    to ``m g l`` and on ``sqrt(g / l)``: every solver of :mod:`pendpaper.modal`, and the forced response of
    :mod:`pendpaper.response`, works on this chain and scales back by the powers of two in ``units``
    (frequencies by ``2**units.time``).  Power-of-two scaling rounds nothing, so bobs of :math:`10^{308}` kg (whose sum
    overflows), a ``g`` of :math:`10^{308}` or links of :math:`10^{-300}` m give the right frequencies.

    Parameters
    ----------
    chain : Chain
        The system.

    Returns
    -------
    reduced : Chain
        The same chain in reduced units: heaviest bob in [1, 4) kg, longest link in [1, 2) m, ``g`` in
        [4, 16) m/s².
    units : Units
        The exponents back to ``chain``'s units.

    Raises
    ------
    ValueError
        Naming the parameter, if a ratio the frequencies depend on is not a normal double (a mass below about
        :math:`10^{-307}` times the heaviest bob's, ...), or the squared frequencies overflow even in these units.

    Examples
    --------
    >>> import pendpaper as pp
    >>> chain = pp.Chain.fixed([1e300, 1e300], [1e-3, 1e-3])
    >>> unit, units = pp.modal.reduced_chain(chain)
    >>> unit.masses.round(3), unit.lengths, int(units.time[0])
    (array([1.493, 1.493]), array([1.024, 1.024]), 5)
    >>> (pp.natural_frequencies(unit) * 2.0 ** units.time[0]).round(3)   # the chain's frequencies, rad/s
    array([ 75.806, 183.012])
    """
    unit, units = reduced(ChainArrays.from_chain(check_chain("chain", chain)))
    return unit.chain(), units


def restored_frequencies(arrays: ChainArrays, units: Units, omega: Array) -> Array:
    """Frequencies (p, k) of the :func:`reduced` chains in rad/s for the given ``arrays``: ``omega 2**time``.

    For the cart, column 0 is the rigid-body mode (0).

    Raises
    ------
    ValueError
        If a non-zero frequency is not a normal double in rad/s (``g`` too large
        or too small for the lengths), or was not resolved in the reduced units.
    """
    rigid = int(arrays.cart_mass is not None)
    with np.errstate(over="ignore", under="ignore"):
        out = np.ldexp(omega, units.time[:, None])
    bad = ~((out[:, rigid:] >= _TINY) & (out[:, rigid:] <= _HUGE))
    if bad.any():
        row, k = (int(x) for x in np.argwhere(bad)[0])
        w, where = float(omega[row, rigid + k]), _where(omega.shape[0], row)
        if not (np.isfinite(w) and w > 0):
            raise ValueError(f"{_parameters(arrays)} span too wide a range: frequency {rigid + k} of the chain "
                             f"came out as {w!r} in reduced units{where}")
        decimal = np.log10(w) + float(units.time[row]) * np.log10(2.0)
        raise ValueError(f"g must give natural frequencies within the double range for these lengths: g = "
                         f"{float(arrays.g[row])!r} m/s^2 with links up to {float(arrays.lengths[row].max())!r} m "
                         f"gives one of about 1e{decimal:.0f} rad/s{where}")
    return out
