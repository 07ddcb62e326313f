"""The paper's conclusions as executable checks.

Every qualitative conclusion of Sect. 7 of the paper -- and the summary claims of
Sects. 6.1-6.2 it repeats, plus the tilting-pivot claims of Sect. 6.2 -- is a
:class:`Claim`, read from ``data/claims.toml`` (the claims as data; the tests they
name are in ``_checks``): the paper's words, where they are, and a test run over a range
of systems (the paper's equal-link baseline for ``n = 1 ... 25`` and chains with
random masses, lengths, cart masses and hinge stiffnesses drawn with a fixed
seed).  :func:`evaluate` returns a :class:`ClaimResult` with the verdict and the
first counterexample found, as a :class:`Witness` that anyone can recompute.

Words are read the way the paper uses them: "the frequency of the k-th pendulum"
is the k-th lowest non-zero natural frequency (mode ``k``); a mass "increase"
is a tenfold one for every mass claim (1 -> 10 kg, :data:`MASS_FACTOR`: the book's
assumption, the paper states no range for its mass sweeps) and a frequency "increases" when it
ends above where it started.  Where the paper says a change of lengths or of
stiffness moves *every* frequency one way, the sweep (lengths 0.1 ... 3 m,
stiffness times 1 ... 10) is tested step by step.  A change smaller than
:data:`RTOL` times the largest frequency is rounding: it contradicts nothing.

Verdicts (:func:`verdict`): ``"holds"`` -- no system tested contradicts it;
``"holds for the paper's chains, not in general"`` -- none of the paper's own
equal-link chains does, but other chains do (counted apart from the errors);
``"does not hold"`` -- at least half of the systems tested do; ``"holds only
partly"`` -- in between.

>>> from pendpaper import claims
>>> r = claims.evaluate("stiffness-raises-frequencies")
>>> r.verdict, r.failed
('holds', 0)
"""

from __future__ import annotations

import textwrap
import tomllib
from collections.abc import Callable, Sequence
from functools import cache
from importlib.resources import files
from typing import Any

from ..._namespace import publish
from ..._validation import one_of
from ...model import Chain
from ._checks import CART_MASSES, CHECKS, FACTORS, LENGTHS, MASS_FACTOR, POSITION_STIFFNESS, tilt_middle_mass_rule
from ._framework import (
    LIMIT_RTOL,
    N_MAX,
    RANDOM_COUNT,
    RTOL,
    SEED,
    VERDICTS,
    Claim,
    ClaimResult,
    Family,
    Witness,
    baseline,
    describe_chain,
    random_chains,
    verdict,
)

__all__ = [
    "CART_MASSES",
    "CLAIMS",
    "FACTORS",
    "LENGTHS",
    "LIMIT_RTOL",
    "MASS_FACTOR",
    "N_MAX",
    "POSITION_STIFFNESS",
    "RANDOM_COUNT",
    "RTOL",
    "SEED",
    "VERDICTS",
    "Claim",
    "ClaimResult",
    "Family",
    "Witness",
    "baseline",
    "check",
    "describe_chain",
    "evaluate",
    "evaluate_all",
    "random_chains",
    "report",
    "table",
    "tilt_middle_mass_rule",
    "verdict",
]

Systems = Callable[[], list[Chain]]


def _families(spec: dict[str, Any]) -> list[tuple[str, Systems, bool]]:
    """The families one ``families`` entry of ``data/claims.toml`` stands for, each marked if it is the paper's."""
    if "uniform" in spec:
        pivot = spec["uniform"]
        return [(f"uniform {pivot} chains n=1..{N_MAX}, l={ln:g} m, k_r={s:g} N m/rad",
                 lambda ln=ln, s=s: [Chain.uniform(1, pivot, length=ln, stiffness=s)], ln == 1.0 and s == 1.0)
                for s in spec["stiffness"] for ln in spec["lengths"]]
    pivot, lo, hi = spec["pivot"], spec.get("lo", 1), spec.get("hi", N_MAX)
    count, n_range = spec.get("count", RANDOM_COUNT), tuple(spec.get("n_range", (2, 12)))
    return [(f"{pivot} baseline n={lo}..{hi}", lambda: baseline(pivot, range(lo, hi + 1)), True),
            (f"{pivot} random n={n_range[0]}..{n_range[1]}", lambda: random_chains(pivot, count, n_range), False)]


def _claim(raw: dict[str, Any]) -> Claim:
    if raw["expected"] not in VERDICTS:
        raise ValueError(f"claim {raw['id']!r}: expected must be one of {VERDICTS}, got {raw['expected']!r}")
    if raw["check"] not in CHECKS:
        raise ValueError(f"claim {raw['id']!r}: check must be one of {sorted(CHECKS)}, got {raw['check']!r}")
    families = tuple(f for spec in raw["families"] for f in _families(spec))
    return Claim(raw["id"], raw["claim"], raw["where"], raw["expected"], CHECKS[raw["check"]], families,
                 raw.get("proof", ""), raw.get("conclusion", True))


def _catalogue() -> dict[str, Claim]:
    raw = tomllib.loads(files("pendpaper").joinpath("paper/data/claims.toml").read_text(encoding="utf-8"))["claim"]
    claims = [_claim(c) for c in raw]
    if len({c.id for c in claims}) != len(claims):
        raise ValueError("claim ids in data/claims.toml must be unique")
    return {c.id: c for c in claims}


CLAIMS: dict[str, Claim] = _catalogue()
"""Every claim, by id, in the order of ``data/claims.toml``."""


@cache
def evaluate(claim_id: str) -> ClaimResult:
    """Test one claim over all its families (cached: the systems are fixed)."""
    claim = CLAIMS[one_of("claim_id", claim_id, sorted(CLAIMS))]
    families, first = [], None
    for name, systems, paper in claim.families:
        chains = systems()
        witnesses = [claim.check(c) for c in chains]
        failed = [w for w in witnesses if w is not None]
        families.append(Family(name, len(chains), len(failed), paper))
        first = first or (failed[0] if failed else None)
    return ClaimResult(claim.id, claim.claim, claim.where, verdict(families), tuple(families), first, claim.proof)


def evaluate_all(conclusions_only: bool = False) -> list[ClaimResult]:
    """Every claim's result (only Sect. 7's conclusions if ``conclusions_only``)."""
    return [evaluate(cid) for cid, c in CLAIMS.items() if c.conclusion or not conclusions_only]


def table(results: Sequence[ClaimResult]) -> str:
    """A fixed-width verdict table: id | verdict | systems tested | contradicting."""
    width, vw = max(len(r.id) for r in results), max(len(r.verdict) for r in results)
    lines = [f"{'claim':<{width}}  {'verdict':<{vw}}  {'tested':>6}  {'contra':>6}"]
    lines += [f"{r.id:<{width}}  {r.verdict:<{vw}}  {r.tested:>6}  {r.failed:>6}" for r in results]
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

publish("pendpaper.claims", __all__, globals())
