"""The paper's conclusions as executable checks.

Every qualitative conclusion of Sect. 7 of the paper -- and the summary claims of
Sects. 6.1-6.2 it repeats, plus the tilting-pivot claims of Sect. 6.2 -- is a
:class:`Claim`: the paper's words, where they are, and a test run over a range
of systems (the paper's equal-link baseline for ``n = 1 ... 25`` and chains with
random masses, lengths, cart masses and hinge stiffnesses drawn with a fixed
seed).  :func:`evaluate` returns a :class:`ClaimResult` with the verdict and the
first counterexample found, as a :class:`Witness` that anyone can recompute.

Words are read the way the paper uses them: "the frequency of the k-th pendulum"
is the k-th lowest non-zero natural frequency (mode ``k``); a mass "increase"
is a tenfold one (the paper's 1 -> 10 kg; a hundredfold for the translating
top-mass claim, see :data:`CART_TOP_FACTOR`) and a frequency "increases" when it
ends above where it started.  Where the paper says a change of lengths or of
stiffness moves *every* frequency one way, the sweep (lengths 0.1 ... 3 m,
stiffness times 1 ... 10) is tested step by step.  A change smaller than
:data:`RTOL` times the largest frequency is rounding: it contradicts nothing.

Verdicts: ``"holds"`` -- no system tested contradicts it; ``"does not hold"`` --
at least half of the systems tested do; ``"holds only partly"`` -- in between.

>>> from pendpaper import claims
>>> r = claims.evaluate("stiffness-raises-frequencies")
>>> r.verdict, r.failed
('holds', 0)
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from functools import cache
from itertools import pairwise

import numpy as np
from numpy.typing import NDArray

from .chain import Chain
from .modal import natural_frequencies
from .sweep import chain_at, vary

VERDICTS = ("holds", "holds only partly", "does not hold")
SEED = 20230917
"""Seed of the random systems, fixed so that the verdicts and counterexamples are reproducible."""
N_MAX = 25
"""Largest baseline chain tested (the paper's largest is 25 links, Fig. 9)."""
RANDOM_COUNT = 40
"""Random systems per pivot and claim."""
FACTORS = np.linspace(1.0, 10.0, 46)
"""A hinge stiffness is swept step by step from its value to ten times it (the paper's 1 -> 10 N m/rad)."""
LENGTHS = np.linspace(0.1, 3.0, 59)
"""Lengths are swept over the paper's 0.1 ... 3 m."""
RTOL = 1e-9
"""A change smaller than this times the largest frequency is rounding, not a change."""

# ---------------------------------------------------------------------------- results


@dataclass(frozen=True, eq=False)
class Witness:
    """A counterexample: one mode's frequency moves the wrong way between two systems.

    Attributes
    ----------
    before, after : Chain
        The system before and after the change the claim is about.
    mode_before, mode_after : int
        The mode compared (1-based, non-zero modes), in each system; they differ
        when links are added above (the selected pendulum's number shifts).
    direction : {"rise", "fall", "match"}
        What the claim says the frequency does ("match": stays within
        :data:`LIMIT_RTOL`, for a limit).
    change : str
        The change, in words (e.g. ``"m_1 from 1 to 10 kg"``).
    """

    before: Chain
    after: Chain
    mode_before: int
    mode_after: int
    direction: str
    change: str

    @property
    def omega_before(self) -> float:
        """The mode's frequency before the change, rad/s."""
        return float(_elastic(self.before)[self.mode_before - 1])

    @property
    def omega_after(self) -> float:
        """The mode's frequency after the change, rad/s."""
        return float(_elastic(self.after)[self.mode_after - 1])

    @property
    def contradicts(self) -> bool:
        """Recomputed now: does the frequency really move against ``direction`` (beyond rounding)?"""
        a, b = self.omega_before, self.omega_after
        if self.direction == "match":
            return abs(b - a) > LIMIT_RTOL * abs(a)
        tol = RTOL * max(_elastic(self.before).max(), _elastic(self.after).max())
        return b < a - tol if self.direction == "rise" else b > a + tol

    def describe(self) -> str:
        """One platform-stable sentence (frequencies at 5 decimals)."""
        modes = (f"omega_{self.mode_before}" if self.mode_before == self.mode_after
                 else f"omega_{self.mode_before} -> omega_{self.mode_after}")
        verb = f"should {self.direction}"
        return (f"{describe_chain(self.before)}; {self.change}: {modes} goes "
                f"{self.omega_before:.5f} -> {self.omega_after:.5f} rad/s ({verb})")


@dataclass(frozen=True)
class Family:
    """One family of systems a claim was tested on, with how many contradict it."""

    name: str
    tested: int
    failed: int


@dataclass(frozen=True, eq=False)
class ClaimResult:
    """The outcome of testing a claim."""

    id: str
    claim: str
    where: str
    verdict: str
    families: tuple[Family, ...]
    counterexample: Witness | None
    proof: str

    @property
    def tested(self) -> int:
        """Systems tested, over every family."""
        return sum(f.tested for f in self.families)

    @property
    def failed(self) -> int:
        """Systems that contradict the claim."""
        return sum(f.failed for f in self.families)


# ---------------------------------------------------------------------------- systems


def _elastic(chain: Chain) -> NDArray[np.float64]:
    """Non-zero natural frequencies (the cart's rigid-body zero dropped), ascending."""
    w = natural_frequencies(chain)
    return w[1:] if chain.pivot == "cart" else w


def _sweep(chain: Chain, parameter: str, values: NDArray[np.float64], link: int | None = None) -> NDArray[np.float64]:
    w = vary(chain, parameter, values, link=link)
    return w[:, 1:] if chain.pivot == "cart" else w


def _fmt(values: NDArray[np.float64]) -> str:
    if np.all(values == values[0]):
        return f"{values[0]:.3g} each"
    return "[" + ", ".join(f"{v:.3g}" for v in values) + "]"


def describe_chain(chain: Chain) -> str:
    """A short platform-stable description: pivot, n, masses, lengths, cart mass or stiffnesses."""
    parts = [f"{chain.pivot}, n={chain.n}", f"m={_fmt(chain.masses)} kg", f"l={_fmt(chain.lengths)} m"]
    if chain.cart_mass is not None:
        parts.append(f"m0={chain.cart_mass:.3g} kg")
    if chain.stiffness is not None:
        parts.append(f"k_r={_fmt(chain.stiffness)} N m/rad")
    return "(" + ", ".join(parts) + ")"


def baseline(pivot: str, ns: Sequence[int]) -> list[Chain]:
    """The paper's equal-link chains (1 kg, 1 m, cart 1 kg, k_r = 1 N m/rad) for each ``n``."""
    return [Chain.uniform(n, pivot) for n in ns]


def random_chains(pivot: str, count: int = RANDOM_COUNT, n_range: tuple[int, int] = (2, 12),
                  seed: int = SEED) -> list[Chain]:
    """``count`` chains with log-uniform random parameters, sorted by ``n``.

    Masses 0.2-5 kg, lengths 0.2-3 m, cart mass 0.2-5 kg, hinge stiffnesses
    0.1-10 N m/rad, ``n`` uniform in ``n_range`` (inclusive).  The same seed
    gives the same chains on every platform (numpy's PCG64 generator).
    """
    if pivot not in ("fixed", "cart", "tilt"):
        raise ValueError(f"pivot must be 'fixed', 'cart' or 'tilt', got {pivot!r}")
    lo, hi = n_range
    if not 1 <= lo <= hi:
        raise ValueError(f"n_range must be (lo, hi) with 1 <= lo <= hi, got {n_range!r}")
    rng = np.random.default_rng([seed, ("fixed", "cart", "tilt").index(pivot)])

    def logu(a: float, b: float, size: int | None = None) -> NDArray[np.float64]:
        return np.round(np.exp(rng.uniform(np.log(a), np.log(b), size)), 3)

    out = []
    for _ in range(count):
        n = int(rng.integers(lo, hi + 1))
        m, ln = logu(0.2, 5.0, n), logu(0.2, 3.0, n)
        m0, kr = float(logu(0.2, 5.0)), logu(0.1, 10.0, n)
        if pivot == "cart":
            out.append(Chain.cart(m, ln, m0))
        elif pivot == "tilt":
            out.append(Chain.tilt(m, ln, kr))
        else:
            out.append(Chain.fixed(m, ln))
    return sorted(out, key=lambda c: c.n)


# ---------------------------------------------------------------------------- generic checks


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


# ---------------------------------------------------------------------------- the claims' tests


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


CART_TOP_FACTOR = 100.0
"""How many times m_1 is raised for the translating top-mass claim.

The bottom mode's dip moves to larger m_1 as n grows (Chapter 7 locates it), so
the paper's 1 -> 10 kg window would cut the claimed rise off."""


def _cart_top_mass(chain: Chain) -> Witness | None:
    return _end_to_end(chain, "mass", 1, CART_TOP_FACTOR, {1: "fall", chain.n: "rise"})


def _cart_top_mass_others(chain: Chain) -> Witness | None:
    return _end_to_end(chain, "mass", 1, 10.0, _all_modes(chain, "rise", skip=(1,)))


def _cart_middle_mass(chain: Chain) -> Witness | None:
    n = chain.n
    return _first(_end_to_end(chain, "mass", k, 10.0, {j: "rise" for j in range(n - k + 1, n + 1)})
                  for k in range(2, n))


def _bottom_mass(chain: Chain) -> Witness | None:
    skip_top = chain.pivot == "tilt"
    expect = _all_modes(chain, "rise", skip=(1,) if skip_top else ())
    if skip_top:
        expect = {1: "fall", **expect}
    return _end_to_end(chain, "mass", chain.n, 10.0, expect)


CART_MASSES = np.geomspace(1.0, 1e6, 25)
"""Cart masses of the limit claim, 1 ... 10^6 times the system's own."""
LIMIT_RTOL = 1e-4
"""At 10^6 times its cart mass a chain must be this close (relative) to the fixed chain."""


def _cart_limit(chain: Chain) -> Witness | None:
    values = _value(chain, "cart_mass", None) * CART_MASSES
    heavy, fixed = chain.replace(cart_mass=values[-1]), chain.replace(pivot="fixed")
    change = f"m_0 = {values[-1]:.3g} kg compared with the fixed pivot"
    return _stepwise(chain, "cart_mass", None, values, "fall") or _failing(
        Witness(heavy, fixed, k, k, "match", change) for k in range(1, chain.n + 1))


def _tilt_top_mass(chain: Chain) -> Witness | None:
    return _end_to_end(chain, "mass", 1, 10.0, {1: "rise", **_all_modes(chain, "fall", skip=(1,))})


def tilt_middle_mass_rule(n: int, k: int) -> dict[int, str]:
    """Sect. 6.2.2's rule for raising m_k (1 < k < n) under tilt: mode -> "rise" / "fall".

    The bottom-most ``k - 1`` modes (``n - k + 2 ... n``) and the top mode rise, the
    rest fall; except for ``k = n - 1`` with ``n > 4``, where the top mode falls.
    """
    if not 1 < k < n:
        raise ValueError(f"k must be a middle link 2..{n - 1} of the {n}-pendulum, got {k!r}")
    rising = set(range(n - k + 2, n + 1))
    if not (k == n - 1 and n > 4):
        rising.add(1)
    return {j: "rise" if j in rising else "fall" for j in range(1, n + 1)}


def _tilt_middle_mass(chain: Chain) -> Witness | None:
    n = chain.n
    return _first(_end_to_end(chain, "mass", k, 10.0, tilt_middle_mass_rule(n, k)) for k in range(2, n))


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
    """A witness whose compared quantity is the gain of a mode when k_r1 goes to ``stiffness``."""

    stiffness: float = 10.0

    def _gain(self, chain: Chain, mode: int) -> float:
        return float(_elastic(chain.with_link(1, stiffness=self.stiffness))[mode - 1] - _elastic(chain)[mode - 1])

    @property
    def omega_before(self) -> float:
        return self._gain(self.before, self.mode_before)

    @property
    def omega_after(self) -> float:
        return self._gain(self.after, self.mode_after)

    def describe(self) -> str:
        return (f"uniform chain {describe_chain(self.before)} grown to n={self.after.n}; {self.change}: "
                f"{self.omega_before:.5f} (n={self.before.n}) -> {self.omega_after:.5f} rad/s (n={self.after.n}) "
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


# ---------------------------------------------------------------------------- the claims


@dataclass(frozen=True)
class Claim:
    """A claim of the paper and how it is tested.

    ``families`` holds ``(name, systems)`` pairs, ``systems()`` returning the
    family's chains; ``check(chain)`` returns a :class:`Witness` when the chain contradicts the
    claim, else ``None``.  ``expected`` is the verdict the book states (the
    tests and the book's checked cells hold it).
    """

    id: str
    claim: str
    where: str
    expected: str
    check: Callable[[Chain], Witness | None]
    families: tuple[tuple[str, Callable[[], list[Chain]]], ...]
    proof: str = ""
    conclusion: bool = True
    """True for the conclusions of Sect. 7 (Chapter 7's table); False for Sect. 6.2-only claims."""


def _fam(pivot: str, lo: int = 1, hi: int = N_MAX, count: int = RANDOM_COUNT,
         n_range: tuple[int, int] = (2, 12)) -> tuple[tuple[str, Callable[[], list[Chain]]], ...]:
    """The baseline chains n = lo..hi and ``count`` random chains with n in ``n_range``."""
    return (
        (f"{pivot} baseline n={lo}..{hi}", lambda: baseline(pivot, range(lo, hi + 1))),
        (f"{pivot} random n={n_range[0]}..{n_range[1]}", lambda: random_chains(pivot, count, n_range)),
    )


_PROOF_PIVOT = (
    "Tilt: K = K_fixed + D^T diag(k_r) D with the same M, and D^T diag(k_r) D is positive semidefinite (definite "
    "when every k_r > 0), so by Courant-Fischer no omega_k falls (every one rises when every k_r > 0). "
    "Cart: the fixed chain is the cart chain with theta_0 = 0 imposed, so by Cauchy interlacing "
    "omega_k(fixed) <= omega_k(cart) for every non-zero mode k."
)
_PROOF_ABOVE_TILT = (
    "Tilt (and fixed) pivot: the old chain is the new one with the added links held at theta = 0, so Cauchy "
    "interlacing gives omega_{k+a}(new) >= omega_k(old). No such argument exists for the cart (holding the new "
    "links makes the old chain's cart heavier) nor for links added below."
)
_PROOF_LENGTH = (
    "Fixed and cart pivots: in the bobs' horizontal positions the mass matrix is diag(m) and the stiffness "
    "sum_j (g T_j / l_j)(u_j - u_{j-1})^2, which only decreases as l_j grows, so by Courant-Fischer no "
    "frequency rises. The tilt model's hinge term k_rj (theta_j - theta_{j-1})^2 with theta_j = (u_j - u_{j-1})/l_j "
    "is not monotone in l_j, and the argument fails."
)
_PROOF_STIFFNESS = (
    "dK/dk_rj = d_j d_j^T (d_j the j-th row of the hinge difference matrix) is positive semidefinite, so by "
    "Courant-Fischer no frequency decreases when a hinge stiffens; it rises strictly unless the mode leaves "
    "that hinge unbent."
)
_PROOF_CART = (
    "Eliminating theta_0 leaves the angle mass matrix M_theta - c c^T / (m0 + sum m) (c_j = l_j T_j), which "
    "grows towards M_theta as m0 grows: every frequency falls monotonically to the fixed chain's, with a gap "
    "of order 1/m0."
)

CLAIMS: dict[str, Claim] = {
    c.id: c
    for c in (
        Claim("pivot-raises-frequencies",
              "translating or tilting a multiple pendulum system increases the angular frequency of the "
              "pendulums involved", "Sect. 7; Sect. 6.1.2 (Fig. 20)", "holds", _pivot_raises,
              _fam("cart") + _fam("tilt"), _PROOF_PIVOT),
        Claim("adding-below-lowers",
              "adding pendulums below a selected pendulum decreases the angular frequency of the pendulum "
              "... consistent for both translating and tilting systems",
              "Sect. 7; Sects. 6.1.1, 6.2.1 (Figs. 9, 35)", "holds only partly", _adding("below"),
              _fam("cart") + _fam("tilt")),
        Claim("adding-above-raises",
              "adding pendulums above a selected pendulum increases the angular frequency of that particular "
              "pendulum ... consistent for both translating and tilting systems",
              "Sect. 7; Sects. 6.1.1, 6.2.1 (Figs. 8, 36)", "holds only partly", _adding("above"),
              _fam("cart") + _fam("tilt"), _PROOF_ABOVE_TILT),
        Claim("cart-top-mass",
              "for the translating pendulum system, when the mass of the top pendulum increases, the frequency "
              "of the bottom pendulum increases rapidly after a slight dip, while the frequency of the top "
              "pendulum itself gradually decreases",
              "Sect. 7; Sect. 6.1.2 (Figs. 14-16)", "holds only partly", _cart_top_mass, _fam("cart", 2)),
        Claim("cart-top-mass-others-rise",
              "[tilting is] completely opposite to the translating pendulum system, where the frequency of all "
              "the pendulums except the top pendulum increases [with the mass of the top pendulum]",
              "Sect. 7", "does not hold", _cart_top_mass_others, _fam("cart", 2)),
        Claim("cart-middle-mass",
              "for changes in the mass of middle pendulums, we see an increase in the frequency of several "
              "pendulums depending on which pendulum's mass is being varied (Sect. 6.1.2: raising m_k increases "
              "the frequency of the bottom-most k pendulums)",
              "Sect. 7; Sect. 6.1.2 (Figs. 17-18)", "does not hold", _cart_middle_mass, _fam("cart", 3)),
        Claim("cart-bottom-mass",
              "the increase in the mass of the bottom pendulum increases the frequency of all the pendulums in "
              "the system", "Sect. 7; Sect. 6.1.2 (Fig. 19)", "holds only partly", _bottom_mass, _fam("cart")),
        Claim("cart-mass-fixed-limit",
              "as the mass of the cart increases, the behavior of the system is more similar to that of a fixed "
              "pivot system", "Sect. 7; Sect. 6.1.2 (Figs. 12-13)", "holds", _cart_limit, _fam("cart"),
              _PROOF_CART),
        Claim("tilt-top-mass",
              "for tilting multiple pendulum systems, the increase in mass of the top pendulum results in a "
              "decrease in the angular frequency of all pendulums except the top pendulum itself [whose "
              "frequency increases, Sect. 6.2.2]", "Sect. 7; Sect. 6.2.2 (Fig. 37)", "does not hold",
              _tilt_top_mass, _fam("tilt", 2)),
        Claim("tilt-bottom-mass",
              "the increase in mass of the ... bottom pendulums, however, results in an increase in the angular "
              "frequencies (Sect. 6.2.2: of all pendulums except the top one, which decreases)",
              "Sect. 7; Sect. 6.2.2 (Figs. 40-41)", "holds", _bottom_mass, _fam("tilt", 2)),
        Claim("tilt-middle-mass",
              "for an increase in mass of k-th pendulum (k != 1, k != n), the angular frequencies of the "
              "bottom-most k - 1 pendulums increase along with the top pendulum, whereas the remaining decrease; "
              "exception k = n - 1 for n > 4, where the top pendulum's decreases",
              "Sect. 6.2.2 (Figs. 38-39); Sect. 7 (middle masses)", "does not hold", _tilt_middle_mass,
              _fam("tilt", 3)),
        Claim("lengths-lower-frequencies",
              "an increase in the lengths of the pendulums in either of the systems, translating or tilting, "
              "decreases the angular frequencies of the pendulums in the system",
              "Sect. 7; Sects. 6.1.3, 6.2.3 (Figs. 26-34, 42-45)", "holds only partly", _every_link(_length),
              _fam("cart", 1, 8, 12, (2, 6)) + _fam("tilt", 1, 8, 12, (2, 6)), _PROOF_LENGTH),
        Claim("stiffness-raises-frequencies",
              "when the stiffness of the pendulums is increased in the tilting pendulum system, the angular "
              "frequencies of the pendulums increase", "Sect. 7; Sect. 6.2.4 (Figs. 46-50)", "holds",
              _every_link(_stiffness), _fam("tilt", 1, 8, 12, (2, 6)), _PROOF_STIFFNESS),
        Claim("stiffness-gain-falls-with-n",
              "the rate of increase in the angular frequency decreases as the number of pendulums is increased, "
              "for the same increase in stiffness [of the top pendulum]", "Sect. 6.2.4 (Figs. 46-47)",
              "holds only partly", _stiffness_rate,
              tuple((f"uniform tilt chains n=1..{N_MAX}, l={ln:g} m, k_r={s:g} N m/rad",
                     (lambda ln=ln, s=s: [Chain.uniform(1, "tilt", length=ln, stiffness=s)]))
                    for s in (0.1, 1.0, 10.0, 100.0) for ln in (0.5, 1.0, 2.0)),
              conclusion=False),
        Claim("stiffness-nearer-bottom-higher",
              "the results show a slight increase in angular frequencies when the considered pendulum for which "
              "the stiffness is increased has k closer to n ... slightly higher for 49 than 48 since (k = 4) is "
              "closer to n", "Sect. 6.2.4 (Figs. 48-49)", "does not hold", _stiffness_position,
              _fam("tilt", 2, 12), conclusion=False),
    )
}


# ---------------------------------------------------------------------------- evaluation


@cache
def evaluate(claim_id: str) -> ClaimResult:
    """Test one claim over all its families (cached: the systems are fixed)."""
    if claim_id not in CLAIMS:
        raise ValueError(f"claim_id must be one of {sorted(CLAIMS)}, got {claim_id!r}")
    claim = CLAIMS[claim_id]
    families, first = [], None
    for name, systems in claim.families:
        chains = systems()
        witnesses = [claim.check(c) for c in chains]
        failed = [w for w in witnesses if w is not None]
        families.append(Family(name, len(chains), len(failed)))
        first = first or (failed[0] if failed else None)
    tested, n_failed = sum(f.tested for f in families), sum(f.failed for f in families)
    verdict = VERDICTS[0] if n_failed == 0 else VERDICTS[2] if 2 * n_failed >= tested else VERDICTS[1]
    return ClaimResult(claim.id, claim.claim, claim.where, verdict, tuple(families), first, claim.proof)


def evaluate_all(conclusions_only: bool = False) -> list[ClaimResult]:
    """Every claim's result (only Sect. 7's conclusions if ``conclusions_only``)."""
    return [evaluate(cid) for cid, c in CLAIMS.items() if c.conclusion or not conclusions_only]


def table(results: Sequence[ClaimResult]) -> str:
    """A fixed-width verdict table: id | verdict | systems tested | contradicting."""
    width = max(len(r.id) for r in results)
    lines = [f"{'claim':<{width}}  {'verdict':<17}  {'tested':>6}  {'contra':>6}"]
    lines += [f"{r.id:<{width}}  {r.verdict:<17}  {r.tested:>6}  {r.failed:>6}" for r in results]
    return "\n".join(lines)


def report(result: ClaimResult, width: int = 110) -> str:
    """Platform-stable text: the verdict, each family's count, the proof (if any), the first counterexample."""
    lines = [f"verdict: {result.verdict} ({result.failed} of {result.tested} systems contradict it)"]
    name_width = max(len(f.name) for f in result.families)
    lines += [f"  {f.name:<{name_width}}  {f.tested:3d} tested, {f.failed:3d} contradict" for f in result.families]
    if result.proof:
        lines += textwrap.wrap("proof: " + result.proof, width, subsequent_indent="  ")
    if result.counterexample is not None:
        lines += textwrap.wrap("first counterexample: " + result.counterexample.describe(), width,
                               subsequent_indent="  ")
    return "\n".join(lines)


def check(ids: Sequence[str] | None = None, conclusions_only: bool = False) -> list[ClaimResult]:
    """Print the verdict table; raise if a verdict differs from the one the book states.

    Raises
    ------
    AssertionError
        When a claim's verdict is not its ``expected`` verdict.
    """
    results = evaluate_all(conclusions_only) if ids is None else [evaluate(i) for i in ids]
    print(table(results))
    changed = [f"{r.id}: {r.verdict} (expected {CLAIMS[r.id].expected})" for r in results
               if r.verdict != CLAIMS[r.id].expected]
    if changed:
        raise AssertionError(f"claim verdicts changed: {changed}")
    return results
