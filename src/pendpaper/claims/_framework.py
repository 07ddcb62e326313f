"""The claim framework: counterexamples, the families of systems claims are tested on, results.

See :mod:`pendpaper.claims` for how claims are read and judged.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .._validation import one_of
from ..modal import natural_frequencies
from ..model import PIVOTS, Chain
from ..sweep import vary

VERDICTS = ("holds", "holds for the paper's chains, not in general", "holds only partly", "does not hold")
"""The verdicts, from no system contradicting a claim to at least half of them contradicting it."""
SEED = 20230917
"""Seed of the random systems, fixed so that the verdicts and counterexamples are reproducible."""
N_MAX = 25
"""Largest baseline chain tested (the paper's largest is 25 links, Fig. 9)."""
RANDOM_COUNT = 40
"""Random systems per pivot and claim."""
RTOL = 1e-9
"""A change smaller than this times the largest frequency is rounding, not a change."""
LIMIT_RTOL = 1e-4
"""For a limit ("match"): the two systems' frequencies must agree to this (relative)."""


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

    def measure(self, chain: Chain, mode: int) -> float:
        """The quantity the claim is about, for ``mode`` of ``chain``: here its frequency, rad/s."""
        return float(_elastic(chain)[mode - 1])

    @property
    def value_before(self) -> float:
        """The compared quantity before the change (:meth:`measure`)."""
        return self.measure(self.before, self.mode_before)

    @property
    def value_after(self) -> float:
        """The compared quantity after the change (:meth:`measure`)."""
        return self.measure(self.after, self.mode_after)

    @property
    def contradicts(self) -> bool:
        """Recomputed now: does the frequency really move against ``direction`` (beyond rounding)?"""
        a, b = self.value_before, self.value_after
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
                f"{self.value_before:.5f} -> {self.value_after:.5f} rad/s ({verb})")


@dataclass(frozen=True)
class Family:
    """One family of systems a claim was tested on, with how many contradict it.

    ``paper`` marks the paper's own chains: equal links of 1 kg and 1 m, cart 1 kg, hinges 1 N m/rad.
    """

    name: str
    tested: int
    failed: int
    paper: bool = False


def verdict(families: Sequence[Family]) -> str:
    """The verdict on a claim from the families it was tested on (one of :data:`VERDICTS`).

    ``"holds"``: no system contradicts it.  ``"holds for the paper's chains, not in
    general"``: none of the paper's own chains does, other chains do -- a limit of the
    claim's scope rather than an error in the paper's results.  Otherwise ``"does not
    hold"`` when at least half of all the systems tested contradict it, ``"holds only
    partly"`` when fewer do.
    """
    tested, failed = sum(f.tested for f in families), sum(f.failed for f in families)
    if failed == 0:
        return VERDICTS[0]
    if any(f.paper for f in families) and not any(f.failed for f in families if f.paper):
        return VERDICTS[1]
    return VERDICTS[3] if 2 * failed >= tested else VERDICTS[2]


REPORT_WIDTH = 110
"""The width a claim's result is wrapped to (``str(result)``)."""


@dataclass(frozen=True, eq=False)
class ClaimResult:
    """The outcome of testing a claim; ``str(result)`` is its report (verdict, counts, proof, counterexample).

    Examples
    --------
    >>> import pendpaper as pp
    >>> result = pp.claims.evaluate("cart-mass-fixed-limit")
    >>> result.verdict, result.counterexample is None
    ('holds', True)
    """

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

    def __str__(self) -> str:
        """Platform-stable text: the verdict, each family's count, the proof (if any), the first counterexample."""
        lines = [f"verdict: {self.verdict} ({self.failed} of {self.tested} systems contradict it)"]
        name_width = max(len(f.name) for f in self.families)
        lines += [f"  {f.name:<{name_width}}  {f.tested:3d} tested, {f.failed:3d} contradict" for f in self.families]
        if self.proof:
            lines += textwrap.wrap("proof: " + self.proof, REPORT_WIDTH, subsequent_indent="  ")
        if self.counterexample is not None:
            lines += textwrap.wrap("first counterexample: " + self.counterexample.describe(), REPORT_WIDTH,
                                   subsequent_indent="  ")
        return "\n".join(lines)


@dataclass(frozen=True)
class Claim:
    """A claim of the paper and how it is tested.

    ``families`` holds ``(name, systems, paper)`` triples, ``systems()`` returning the
    family's chains; ``check(chain)`` returns a :class:`Witness` when the chain contradicts the
    claim, else ``None``.  ``expected`` is the verdict the book states (the
    tests and the book's checked cells hold it).
    """

    id: str
    claim: str
    where: str
    expected: str
    check: Callable[[Chain], Witness | None]
    families: tuple[tuple[str, Callable[[], list[Chain]], bool], ...]
    proof: str = ""
    conclusion: bool = True
    """True for the conclusions of Sect. 7 (Chapter 7's table); False for Sect. 6.2-only claims."""


# ---------------------------------------------------------------------------- systems


_SPECTRA: ContextVar[dict[int, tuple[Chain, NDArray[np.float64]]] | None] = ContextVar("_SPECTRA", default=None)
"""Within :func:`remembered_spectra`: each chain's frequencies by the chain's id, the chain kept beside them."""


@contextmanager
def remembered_spectra() -> Iterator[None]:
    """Within, :func:`_elastic` solves each chain object once.

    A claim's check compares the same two chains in every mode (one :class:`Witness` per mode, each asking for
    both spectra, and again for its rounding tolerance): without this the frequencies of a pair of chains of
    ``n`` links are computed ``4 n`` times instead of twice.  Chains are immutable, so a chain's frequencies stay
    its own; it is kept beside them so that its id is not given to another chain while they are remembered.
    """
    token = _SPECTRA.set({})
    try:
        yield
    finally:
        _SPECTRA.reset(token)


def _elastic(chain: Chain) -> NDArray[np.float64]:
    """Non-zero natural frequencies (the cart's rigid-body zero dropped), ascending (read-only)."""
    memo = _SPECTRA.get()
    if memo is not None and id(chain) in memo:
        return memo[id(chain)][1]
    w = natural_frequencies(chain)
    w = w[1:] if chain.pivot == "cart" else w
    w.flags.writeable = False
    if memo is not None:
        memo[id(chain)] = (chain, w)
    return w


def _sweep(chain: Chain, parameter: str, values: NDArray[np.float64], link: int | None = None) -> NDArray[np.float64]:
    w = vary(chain, parameter, values, link=link)
    return w[:, 1:] if chain.pivot == "cart" else w


def _exact(value: float) -> str:
    """The shortest decimal that reads back as exactly ``value`` (so a reader can type it in): 0.261, 2.5, 10."""
    text = repr(float(value))
    return text.removesuffix(".0")


def _fmt(values: NDArray[np.float64]) -> str:
    if np.all(values == values[0]):
        return f"{_exact(values[0])} each"
    return "[" + ", ".join(_exact(v) for v in values) + "]"


def describe_chain(chain: Chain) -> str:
    """A short platform-stable description: pivot, n, masses, lengths, cart mass or stiffnesses."""
    parts = [f"{chain.pivot}, n={chain.n}", f"m={_fmt(chain.masses)} kg", f"l={_fmt(chain.lengths)} m"]
    if chain.cart_mass is not None:
        parts.append(f"m0={_exact(chain.cart_mass)} kg")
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
    one_of("pivot", pivot, PIVOTS)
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
