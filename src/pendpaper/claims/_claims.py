"""The claim catalogue, its evaluation and the verdict table: the implementation of :mod:`pendpaper.claims`."""

from __future__ import annotations

import tomllib
from collections.abc import Callable, Iterator, Mapping, Sequence
from functools import cache
from importlib.resources import files
from types import MappingProxyType
from typing import Any

from .._checking import Column, Report
from .._namespace import set_module
from .._validation import one_of, strings
from ..model import Chain
from ._checks import CHECKS
from ._framework import (
    N_MAX,
    RANDOM_COUNT,
    VERDICTS,
    Claim,
    ClaimResult,
    Family,
    baseline,
    random_chains,
    remembered_spectra,
    verdict,
)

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


@cache
def _catalogue() -> Mapping[str, Claim]:
    raw = tomllib.loads(files("pendpaper").joinpath("data/claims.toml").read_text(encoding="utf-8"))["claim"]
    claims = [_claim(c) for c in raw]
    if len({c.id for c in claims}) != len(claims):
        raise ValueError("claim ids in data/claims.toml must be unique")
    return MappingProxyType({c.id: c for c in claims})


class _Catalogue(Mapping[str, Claim]):
    """The claims by id, read from ``data/claims.toml`` when first looked at (not at import), read-only: the
    verdicts :func:`evaluate` caches stay those of the claims as read."""

    def __getitem__(self, key: str) -> Claim:
        return _catalogue()[key]

    def __iter__(self) -> Iterator[str]:
        return iter(_catalogue())

    def __len__(self) -> int:
        return len(_catalogue())

    def __repr__(self) -> str:
        return f"CLAIMS({', '.join(map(repr, self))})"


CLAIMS: Mapping[str, Claim] = _Catalogue()
"""Every claim, by id, in the order of ``data/claims.toml`` (read on first use); read-only, each claim frozen."""


@set_module("pendpaper.claims")
@cache
def evaluate(claim_id: str) -> ClaimResult:
    """Test one claim over all its families (cached: the systems are fixed).

    Examples
    --------
    >>> import pendpaper as pp
    >>> result = pp.claims.evaluate("cart-top-mass")
    >>> result.verdict
    'does not hold'
    >>> result.counterexample.change, result.counterexample.direction
    ('m_1 from 1 to 10 kg', 'rise')
    """
    claim = CLAIMS[one_of("claim_id", claim_id, sorted(CLAIMS))]
    families, first = [], None
    for name, systems, paper in claim.families:
        chains = systems()
        with remembered_spectra():
            witnesses = [claim.check(c) for c in chains]
        failed = [w for w in witnesses if w is not None]
        families.append(Family(name, len(chains), len(failed), paper))
        first = first or (failed[0] if failed else None)
    return ClaimResult(claim.id, claim.claim, claim.where, verdict(families), tuple(families), first, claim.proof)


def evaluate_all(conclusions_only: bool = False) -> list[ClaimResult]:
    """Every claim's result (only Sect. 7's conclusions if ``conclusions_only``)."""
    return [evaluate(cid) for cid, c in CLAIMS.items() if c.conclusion or not conclusions_only]


@set_module("pendpaper.claims")
def check(ids: Sequence[str] | None = None, conclusions_only: bool = False, *, enforce: bool = True) -> Report:
    """Test the claims and tabulate their verdicts: claim | verdict | systems tested | contradicting.

    Parameters
    ----------
    ids : sequence of str, optional
        The claims (default: every one in :data:`CLAIMS`).
    conclusions_only : bool, default False
        Only Sect. 7's conclusions (when ``ids`` is not given).
    enforce : bool, default True
        Raise :class:`~pendpaper.CheckFailed` if a verdict is not the one the book states; ``enforce=False``
        returns the report with its ``failures`` instead.

    Returns
    -------
    Report
        One row per claim (the :class:`ClaimResult` objects are its items); ``failures`` lists the claims whose
        verdict is not the book's.

    Raises
    ------
    CheckFailed
        Unless ``enforce=False``, when ``failures`` is not empty.

    Examples
    --------
    >>> import pendpaper as pp
    >>> print(pp.claims.check(["stiffness-raises-frequencies"]))
    claim                         verdict  tested  contra
    stiffness-raises-frequencies  holds        20       0
    """
    if ids is None:
        results = evaluate_all(conclusions_only)
    else:
        results = [evaluate(one_of(f"ids[{i}]", c, sorted(CLAIMS))) for i, c in enumerate(strings("ids", ids))]
    report = Report(
        "the paper's claims tested",
        (Column("claim"), Column("verdict"), Column("tested", ">", 6), Column("contra", ">", 6)),
        tuple((r.id, r.verdict, str(r.tested), str(r.failed)) for r in results), tuple(results),
        failures=tuple(f"{r.id}: {r.verdict} (expected {CLAIMS[r.id].expected})" for r in results
                       if r.verdict != CLAIMS[r.id].expected))
    return report.enforce() if enforce else report
