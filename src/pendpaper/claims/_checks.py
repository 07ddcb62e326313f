"""The tests the claims run: each takes a chain and returns a :class:`Witness` that contradicts its claim, or None.

:data:`CHECKS` names them for the claim catalogue (``data/claims.toml``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from itertools import pairwise

import numpy as np
from numpy.typing import NDArray

from .._namespace import set_module
from ..model import Chain
from ..sweep import chain_at
from ._framework import N_MAX, RTOL, Witness, _elastic, _sweep, describe_chain

FACTORS = np.linspace(1.0, 10.0, 46)
"""A hinge stiffness is swept step by step from its value to ten times it (1 -> 10 N m/rad: the book's range,
the paper states none; its Fig. 46 end values point to about 10)."""
LENGTHS = np.linspace(0.1, 3.0, 59)
"""Lengths are swept over the paper's 0.1 ... 3 m."""


def _first(witnesses: Iterator[Witness | None]) -> Witness | None:
    return next((w for w in witnesses if w is not None), None)


def _failing(witnesses: Iterable[Witness]) -> Witness | None:
    """The first candidate that really contradicts its claim."""
    return next((w for w in witnesses if w.contradicts), None)


def _moves(before: Chain, after: Chain, change: str, expect: dict[int, str], shift: int = 0) -> Witness | None:
    """The first mode ``k`` in ``expect`` (k -> "rise"/"fall") that moves the other way from ``before`` to ``after``."""
    return _failing(Witness(before, after, k, k + shift, direction, change) for k, direction in expect.items())


_SYMBOL = {"mass": "m_{}", "length": "l_{}", "stiffness": "k_r{}", "cart_mass": "m_0"}
_UNIT = {"mass": "kg", "length": "m", "stiffness": "N m/rad", "cart_mass": "kg"}


def _value(chain: Chain, parameter: str, link: int | None) -> float:
    if parameter == "cart_mass":
        assert chain.cart_mass is not None
        return chain.cart_mass
    arr = {"mass": chain.masses, "length": chain.lengths, "stiffness": chain.stiffness}[parameter]
    assert arr is not None and link is not None
    return float(arr[link - 1])


def _change(parameter: str, link: int | None, a: float, b: float) -> str:
    return f"{_SYMBOL[parameter].format(link)} from {a:.4g} to {b:.4g} {_UNIT[parameter]}"


def _end_to_end(chain: Chain, parameter: str, link: int, factor: float, expect: dict[int, str]) -> Witness | None:
    """Net change of the modes in ``expect`` when ``parameter`` of ``link`` is multiplied by ``factor``."""
    start = _value(chain, parameter, link)
    after = chain_at(chain, parameter, start * factor, link)
    return _moves(chain, after, _change(parameter, link, start, start * factor), expect)


def _stepwise(chain: Chain, parameter: str, link: int | None, values: NDArray[np.float64],
              direction: str) -> Witness | None:
    """Every mode moves ``direction`` at every step of the sweep (tested on the sweep's grid)."""
    w = _sweep(chain, parameter, values, link)
    step = np.diff(w, axis=0)
    tol = RTOL * w.max()
    bad = np.argwhere(step < -tol) if direction == "rise" else np.argwhere(step > tol)
    if bad.size == 0:
        return None
    i, j = (int(x) for x in bad[0])
    before, after = chain_at(chain, parameter, values[i], link), chain_at(chain, parameter, values[i + 1], link)
    return Witness(before, after, j + 1, j + 1, direction, _change(parameter, link, values[i], values[i + 1]))


def _all_modes(chain: Chain, direction: str, skip: Sequence[int] = ()) -> dict[int, str]:
    return {k: direction for k in range(1, chain.n + 1) if k not in skip}


def _pivot_raises(chain: Chain) -> Witness | None:
    fixed = chain.replace(pivot="fixed")
    what = "fixed pivot -> cart" if chain.pivot == "cart" else "fixed pivot -> tilting platform with hinges"
    return _moves(fixed, chain, what, _all_modes(chain, "rise"))


def _adding(where: str) -> Callable[[Chain], Witness | None]:
    def check(chain: Chain) -> Witness | None:
        def one(count: int) -> Witness | None:
            after = chain.add_links(count, where)
            shift = count if where == "above" else 0
            expect = _all_modes(chain, "fall" if where == "below" else "rise")
            return _moves(chain, after, f"{count} unit link(s) added {where}", expect, shift)

        return _first(one(c) for c in (1, 3))

    return check


MASS_FACTOR = 10.0
"""How many times a bob's mass is raised for every mass claim: 1 -> 10 kg, the book's one range rule (the paper
states no range for its mass sweeps).  It cuts off the cart's top-mass claim for the longer chains, whose bottom
mode is still in its dip at 10 kg (Chapter 7 locates the dip)."""


def _cart_top_mass(chain: Chain) -> Witness | None:
    return _end_to_end(chain, "mass", 1, MASS_FACTOR, {1: "fall", chain.n: "rise"})


def _cart_top_mass_others(chain: Chain) -> Witness | None:
    return _end_to_end(chain, "mass", 1, MASS_FACTOR, _all_modes(chain, "rise", skip=(1,)))


def _cart_middle_mass(chain: Chain) -> Witness | None:
    n = chain.n
    return _first(_end_to_end(chain, "mass", k, MASS_FACTOR, {j: "rise" for j in range(n - k + 1, n + 1)})
                  for k in range(2, n))


def _bottom_mass(chain: Chain) -> Witness | None:
    skip_top = chain.pivot == "tilt"
    expect = _all_modes(chain, "rise", skip=(1,) if skip_top else ())
    if skip_top:
        expect = {1: "fall", **expect}
    return _end_to_end(chain, "mass", chain.n, MASS_FACTOR, expect)


CART_MASSES = np.geomspace(1.0, 1e6, 25)
"""Cart masses of the limit claim, 1 ... 10^6 times the system's own (at the last, within ``LIMIT_RTOL``)."""


def _cart_limit(chain: Chain) -> Witness | None:
    values = _value(chain, "cart_mass", None) * CART_MASSES
    heavy, fixed = chain.replace(cart_mass=values[-1]), chain.replace(pivot="fixed")
    change = f"m_0 = {values[-1]:.3g} kg compared with the fixed pivot"
    return _stepwise(chain, "cart_mass", None, values, "fall") or _failing(
        Witness(heavy, fixed, k, k, "match", change) for k in range(1, chain.n + 1))


def _tilt_top_mass(chain: Chain) -> Witness | None:
    return _end_to_end(chain, "mass", 1, MASS_FACTOR, {1: "rise", **_all_modes(chain, "fall", skip=(1,))})


@set_module("pendpaper.claims")
def tilt_middle_mass_rule(n: int, k: int) -> dict[int, str]:
    """Sect. 6.2.2's rule for raising m_k (1 < k < n) under tilt: mode -> "rise" / "fall".

    The bottom-most ``k - 1`` modes (``n - k + 2 ... n``) and the top mode rise, the
    rest fall; except for ``k = n - 1`` with ``n > 4``, where the top mode falls.

    Examples
    --------
    >>> import pendpaper as pp
    >>> pp.claims.tilt_middle_mass_rule(5, 3)
    {1: 'rise', 2: 'fall', 3: 'fall', 4: 'rise', 5: 'rise'}
    """
    if not 1 < k < n:
        raise ValueError(f"k must be a middle link 2..{n - 1} of the {n}-pendulum, got {k!r}")
    rising = set(range(n - k + 2, n + 1))
    if not (k == n - 1 and n > 4):
        rising.add(1)
    return {j: "rise" if j in rising else "fall" for j in range(1, n + 1)}


def _tilt_middle_mass(chain: Chain) -> Witness | None:
    n = chain.n
    return _first(_end_to_end(chain, "mass", k, MASS_FACTOR, tilt_middle_mass_rule(n, k)) for k in range(2, n))


def _every_link(sweep: Callable[[Chain, int], Witness | None]) -> Callable[[Chain], Witness | None]:
    def check(chain: Chain) -> Witness | None:
        return _first(sweep(chain, k) for k in range(1, chain.n + 1))

    return check


def _length(chain: Chain, k: int) -> Witness | None:
    return _stepwise(chain, "length", k, LENGTHS, "fall")


def _stiffness(chain: Chain, k: int) -> Witness | None:
    return _stepwise(chain, "stiffness", k, _value(chain, "stiffness", k) * FACTORS, "rise")


def _stiffness_rate(chain: Chain) -> Witness | None:
    """Raising k_r1 tenfold raises mode j less in the (n+1)- than in the n-pendulum, for every j <= n."""
    link = (float(chain.masses[0]), float(chain.lengths[0]), float(chain.stiffness[0]))

    def gain(c: Chain) -> NDArray[np.float64]:
        return _elastic(c.with_link(1, stiffness=10 * link[2])) - _elastic(c)

    small, g_small = chain, gain(chain)
    for _ in range(N_MAX - chain.n):
        big = small.add_links(1, "below", mass=link[0], length=link[1], stiffness=link[2])
        g_big = gain(big)
        worse = np.flatnonzero(g_big[: small.n] > g_small + RTOL * _elastic(big).max())
        if worse.size:
            j = int(worse[0]) + 1
            return _GainWitness(small, big, j, j, "fall", f"k_r1 x 10, gain of omega_{j}", 10 * link[2])
        small, g_small = big, g_big
    return None


@dataclass(frozen=True, eq=False)
class _GainWitness(Witness):
    """A witness whose compared quantity is a mode's gain in frequency when k_r1 goes to ``stiffness``."""

    stiffness: float = 10.0

    def measure(self, chain: Chain, mode: int) -> float:
        """The gain of ``mode``'s frequency, rad/s, when ``chain``'s k_r1 goes to ``stiffness``."""
        return float(_elastic(chain.with_link(1, stiffness=self.stiffness))[mode - 1] - _elastic(chain)[mode - 1])

    def describe(self) -> str:
        return (f"uniform chain {describe_chain(self.before)} grown to n={self.after.n}; {self.change}: "
                f"{self.value_before:.5f} (n={self.before.n}) -> {self.value_after:.5f} rad/s (n={self.after.n}) "
                "(should fall)")


POSITION_STIFFNESS = 10.0
"""Stiffness given to one hinge when comparing hinge positions (Figs. 48-49 end at 10 N m/rad)."""


def _stiffness_position(chain: Chain) -> Witness | None:
    """A stiff hinge nearer the bottom (k -> k + 1) gives every mode a higher frequency."""
    variants = [chain.with_link(k, stiffness=POSITION_STIFFNESS) for k in range(1, chain.n + 1)]
    return _first(
        _moves(a, b, f"k_r{k} = {POSITION_STIFFNESS:g} moved to k_r{k + 1} = {POSITION_STIFFNESS:g} (rest as before)",
               _all_modes(chain, "rise"))
        for k, (a, b) in enumerate(pairwise(variants), start=1)
    )


DRIVE_AMPLITUDE = 0.05
"""The vertical drive's amplitude for :func:`_vertical_drive`, in units of ``g / omega_N^2`` (``omega_N`` the chain's
highest frequency on its own pivot): small, so that every window reaches to infinity (Acheson's bound is 0.45)."""


@dataclass(frozen=True, eq=False)
class _ThresholdWitness(Witness):
    """A witness whose compared quantity is the drive frequency that holds the chain upright (the window's low end)
    under a vertical drive of ``amplitude`` m (:func:`pendpaper.parametric.upright_window`)."""

    amplitude: float = 0.0

    def measure(self, chain: Chain, mode: int) -> float:
        """The lower end of the chain's upright window, rad/s (``mode`` unused: the window is the chain's)."""
        from ..parametric import upright_window  # loaded with the first such claim, not with pendpaper

        return upright_window(chain, self.amplitude)[0]

    @property
    def contradicts(self) -> bool:
        """The threshold on the moving pivot above the fixed one's, beyond the windows' accuracy (1e-7)."""
        return self.value_after > self.value_before * (1 + 1e-7)

    def describe(self) -> str:
        return (f"{describe_chain(self.after)}, driven vertically with a = {self.amplitude:.4g} m: held upright from "
                f"{self.value_after:.5f} rad/s, against {self.value_before:.5f} rad/s on a fixed pivot (should fall)")


def _vertical_drive(chain: Chain) -> Witness | None:
    """The pivot's translation or tilt lowers the drive frequency that holds the chain upright (Kapitza's window)."""
    fixed = Chain.fixed(chain.masses, chain.lengths, chain.g)
    amplitude = DRIVE_AMPLITUDE * chain.g / float(_elastic(chain)[-1]) ** 2
    w = _ThresholdWitness(fixed, chain, 1, 1, "fall", "the fixed pivot made a cart or a tilting platform", amplitude)
    return w if w.contradicts else None


CHECKS: dict[str, Callable[[Chain], Witness | None]] = {
    "pivot-raises": _pivot_raises,
    "adding-below": _adding("below"),
    "adding-above": _adding("above"),
    "cart-top-mass": _cart_top_mass,
    "cart-top-mass-others": _cart_top_mass_others,
    "cart-middle-mass": _cart_middle_mass,
    "bottom-mass": _bottom_mass,
    "cart-limit": _cart_limit,
    "tilt-top-mass": _tilt_top_mass,
    "tilt-middle-mass": _tilt_middle_mass,
    "every-link-length": _every_link(_length),
    "every-link-stiffness": _every_link(_stiffness),
    "stiffness-rate": _stiffness_rate,
    "stiffness-position": _stiffness_position,
    "vertical-drive": _vertical_drive,
}
"""The claims' tests by name, as ``data/claims.toml`` refers to them."""
