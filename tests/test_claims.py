"""The paper's conclusions as checks (pendpaper.claims): verdicts, counterexamples, the theorems behind them."""

from __future__ import annotations

import dataclasses
import json
import tomllib
from importlib.resources import files
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples

import pendpaper as pp
from pendpaper import claims
from pendpaper.claims import VERDICTS, _claims, tilt_middle_mass_rule
from pendpaper.claims._claims import evaluate_all
from pendpaper.claims._framework import Family, Witness, describe_chain, random_chains, verdict

IDS = list(claims.CLAIMS)


def elastic(chain: pp.Chain) -> np.ndarray:
    w = pp.natural_frequencies(chain)
    return w[1:] if chain.pivot == "cart" else w


SLOW_CLAIMS = {"pivot-lowers-kapitza-threshold"}
"""The claims whose evaluation takes over a second (``--durations``): run by ``make test``, not ``make check``."""


@pytest.mark.parametrize("claim_id", [pytest.param(c, marks=pytest.mark.slow) if c in SLOW_CLAIMS else c for c in IDS])
def test_verdict_is_the_one_the_book_states(claim_id):
    r = claims.evaluate(claim_id)
    assert r.verdict == claims.CLAIMS[claim_id].expected
    assert r.tested == sum(f.tested for f in r.families) > 0
    # the verdict rule
    paper = [f for f in r.families if f.paper]
    assert paper, "every claim is tested on some of the paper's own chains"
    if r.failed == 0:
        assert r.verdict == "holds" and r.counterexample is None
    elif sum(f.failed for f in paper) == 0:
        assert r.verdict == "holds for the paper's chains, not in general"
    elif 2 * r.failed >= r.tested:
        assert r.verdict == "does not hold"
    else:
        assert r.verdict == "holds only partly"


@pytest.mark.parametrize("claim_id", [i for i in IDS if claims.CLAIMS[i].expected != "holds"])
def test_counterexample_really_is_one(claim_id):
    w = claims.evaluate(claim_id).counterexample
    assert w is not None and w.contradicts
    if type(w) is Witness:  # a gain witness compares gains, checked by .contradicts above
        a, b = elastic(w.before)[w.mode_before - 1], elastic(w.after)[w.mode_after - 1]
        assert (b < a) if w.direction == "rise" else (b > a)
        assert f"{a:.5f} -> {b:.5f}" in w.describe()


def test_paper_counterexamples_are_the_baseline_ones():
    """The first counterexamples found are on the paper's own equal-link chains where they exist."""
    top = claims.evaluate("tilt-top-mass").counterexample
    assert (top.before.n, top.mode_before) == (8, 2)
    assert top.value_after - top.value_before > 0.01
    middle = claims.evaluate("tilt-middle-mass").counterexample
    assert middle.before == pp.Chain.uniform(5, "tilt") and middle.after.masses[2] == 10
    assert middle.mode_before == 3 and middle.direction == "fall"


def test_tilt_middle_mass_rule_matches_figs_38_39_but_not_m3():
    assert tilt_middle_mass_rule(5, 2) == {1: "rise", 2: "fall", 3: "fall", 4: "fall", 5: "rise"}
    assert tilt_middle_mass_rule(5, 4) == {1: "fall", 2: "fall", 3: "rise", 4: "rise", 5: "rise"}
    assert tilt_middle_mass_rule(4, 3) == {1: "rise", 2: "fall", 3: "rise", 4: "rise"}
    base = pp.Chain.uniform(5, "tilt")
    for k, rule_holds in ((2, True), (3, False), (4, True)):
        w = pp.sweep.vary(base, "mass", [1.0, 10.0], link=k)
        observed = {j + 1: "rise" if w[1, j] > w[0, j] else "fall" for j in range(5)}
        assert (observed == tilt_middle_mass_rule(5, k)) is rule_holds
    with pytest.raises(ValueError, match=r"k must be a middle link in 2\.\.4, got 5"):
        tilt_middle_mass_rule(5, 5)


def test_random_chains_are_reproducible_and_in_range():
    a, b = random_chains("tilt", 10), random_chains("tilt", 10)
    assert all(x == y for x, y in zip(a, b, strict=True))
    assert [c.n for c in a] == sorted(c.n for c in a)
    for c in random_chains("cart", 30, (2, 4)):
        assert 2 <= c.n <= 4 and 0.2 <= c.cart_mass <= 5
        assert np.all((c.masses >= 0.2) & (c.masses <= 5)) and np.all((c.lengths >= 0.2) & (c.lengths <= 3))
    assert random_chains("cart", 5)[0] != random_chains("cart", 5, seed=1)[0]
    with pytest.raises(ValueError, match=r"pivot must be one of \('fixed', 'cart', 'tilt'\), got 'wall'"):
        random_chains("wall")
    with pytest.raises(ValueError, match=r"n_range must be \(lo, hi\) with 1 <= lo <= hi, got \(3, 2\)"):
        random_chains("tilt", n_range=(3, 2))


def test_evaluate_rejects_unknown_claims():
    with pytest.raises(ValueError, match=r"claim_id must be one of .*, got 'gravity-is-optional'"):
        claims.evaluate("gravity-is-optional")


def lowered_by_moving_a_stiff_hinge_down(chain: pp.Chain) -> bool:
    """Independently of ``pendpaper.claims``: does moving a 10 N m/rad hinge from link ``k`` to ``k + 1`` (the rest
    as they were) lower some mode (relative to the highest frequency), for some ``k``?  Solved densely
    (``scipy.linalg.eigh`` on the paper's matrices), and decided only where the fall is clear: above ``1e-6``,
    far beyond the dense solver's ``n eps cond`` (``< 1e-12`` for these chains), or none beyond ``1e-9`` (the
    claims' ``RTOL``)."""
    import scipy.linalg

    def omega(k):
        c = chain.with_link(k, stiffness=10.0)
        return np.sqrt(scipy.linalg.eigh(c.stiffness_matrix(), c.mass_matrix(), eigvals_only=True))

    fall = max(np.max(omega(k) - omega(k + 1)) / omega(k).max() for k in range(1, chain.n))
    assert fall > 1e-6 or fall < 1e-9, fall  # no chain near the threshold
    return fall > 1e-6


def test_check_returns_the_table_and_raises_on_a_changed_verdict_when_enforcing(monkeypatch, capsys):
    """The table's counts for "stiffness-nearer-bottom-higher" against a count made here: its families (the paper's
    tilt chains n = 2..12 and the random ones, from ``claims.toml``) and for each the dense test above."""
    cid = "stiffness-nearer-bottom-higher"
    report = claims.check(ids=[cid])
    assert capsys.readouterr().out == ""
    out = str(report).splitlines()
    assert out[0].split() == ["claim", "verdict", "tested", "contra"]
    spec = next(c for c in tomllib.loads(files("pendpaper").joinpath("data/claims.toml").read_text())["claim"]
                if c["id"] == cid)
    (family,) = spec["families"]
    systems = [pp.Chain.uniform(n, "tilt") for n in range(family["lo"], family["hi"] + 1)]
    systems += random_chains("tilt", family.get("count", 40), tuple(family.get("n_range", (2, 12))))
    contra = sum(lowered_by_moving_a_stiff_hinge_down(c) for c in systems)
    assert 2 * contra >= len(systems)  # at least half contradict: "does not hold" (see verdict)
    assert out[1].split() == [cid, "does", "not", "hold", str(len(systems)), str(contra)]
    assert report[0].id == cid and "<td" in report._repr_html_()
    changed = {**claims.CLAIMS, cid: dataclasses.replace(claims.CLAIMS[cid], expected="holds")}  # CLAIMS is read-only
    monkeypatch.setattr(_claims, "_catalogue", lambda: changed)
    report = claims.check(ids=[cid], enforce=False)
    assert report.failures == ("stiffness-nearer-bottom-higher: does not hold (expected holds)",)
    with pytest.raises(pp.CheckFailed, match="stiffness-nearer-bottom-higher: does not hold"):
        claims.check(ids=[cid])  # raising is the default


def test_conclusions_table_holds_only_sect7_claims():
    ids = [r.id for r in evaluate_all(conclusions_only=True)]
    assert "stiffness-gain-falls-with-n" not in ids and "tilt-top-mass" in ids
    assert len(evaluate_all()) == len(claims.CLAIMS)


def test_describe_chain_is_short_and_stable():
    c = pp.Chain.tilt([1, 2.5], [1, 1], [10, 1])
    assert describe_chain(c) == "(tilt, n=2, m=[1, 2.5] kg, l=1 each m, k_r=[10, 1] N m/rad)"


# ---------------------------------------------------------------------------- the theorems the verdicts rest on
chains = st.builds(
    lambda n, seed: random_chains("tilt", 1, (n, n), seed=seed)[0],
    st.integers(1, 8), st.integers(0, 10**6),
)
carts = st.builds(
    lambda n, seed: random_chains("cart", 1, (n, n), seed=seed)[0],
    st.integers(1, 8), st.integers(0, 10**6),
)


@settings(max_examples=examples(40), deadline=None)
@given(chains, st.integers(1, 8), st.floats(1.01, 100.0))
def test_stiffening_any_hinge_never_lowers_a_frequency(chain, k, factor):
    k = min(k, chain.n)
    stiffer = chain.with_link(k, stiffness=float(chain.stiffness[k - 1]) * factor)
    w0, w1 = elastic(chain), elastic(stiffer)
    assert np.all(w1 >= w0 - 1e-9 * w1.max())


@settings(max_examples=examples(40), deadline=None)
@given(carts)
def test_fixed_frequencies_interlace_the_cart_ones(chain):
    """The fixed chain is the cart chain with theta_0 = 0: cart_{k-1} <= fixed_k <= cart_k (non-zero modes)."""
    cart, fixed = elastic(chain), elastic(chain.replace(pivot="fixed"))
    tol = 1e-9 * cart.max()
    assert np.all(fixed <= cart + tol)
    assert np.all(cart[:-1] <= fixed[1:] + tol)


@settings(max_examples=examples(40), deadline=None)
@given(chains, st.integers(1, 3))
def test_links_added_above_a_tilt_chain_raise_the_shifted_mode(chain, count):
    old, new = elastic(chain), elastic(chain.add_links(count, "above"))
    assert np.all(new[count:] >= old - 1e-9 * new.max())


@settings(max_examples=examples(30), deadline=None)
@given(carts, st.integers(1, 8), st.floats(0.1, 3.0), st.floats(1.01, 10.0))
def test_lengthening_a_link_on_a_cart_never_raises_a_frequency(chain, k, length, factor):
    k = min(k, chain.n)
    a = chain.with_link(k, length=length)
    b = chain.with_link(k, length=length * factor)
    wa, wb = elastic(a), elastic(b)
    assert np.all(wb <= wa + 1e-9 * wa.max())


def test_heavy_cart_tends_to_fixed_pivot_as_one_over_m0():
    c = pp.Chain.uniform(2, "cart")
    fixed = elastic(c.replace(pivot="fixed"))
    gaps = [elastic(c.replace(cart_mass=m0))[0] - fixed[0] for m0 in (1e3, 1e4)]
    assert gaps[0] > 0 and gaps[1] > 0
    assert gaps[0] / gaps[1] == pytest.approx(10, rel=1e-2)


# ---------------------------------------------------------------------------- errata and book
def test_every_claim_that_fails_has_an_erratum_and_its_label_is_in_the_book():
    entries = {}
    for name in ("conclusions", "results_tilt"):
        text = files("pendpaper").joinpath(f"data/errata/{name}.toml").read_text(encoding="utf-8")
        entries.update({e["id"]: e for e in tomllib.loads(text)["erratum"]})
    failing = {f"claim-{cid}" for cid in IDS if claims.evaluate(cid).verdict != "holds"}
    recorded = {eid for eid in entries if eid.removeprefix("claim-") in claims.CLAIMS}
    assert recorded == failing
    book = Path(__file__).resolve().parent.parent / "book"
    starts = set()
    for nb in ("06-2-tilting-pivot.ipynb", "07-conclusions.ipynb"):
        cells = json.loads((book / nb).read_text(encoding="utf-8"))["cells"]
        starts |= {"".join(c["source"]).splitlines()[0] for c in cells if c["cell_type"] == "markdown"}
    for e in entries.values():
        assert f"({e['label']})=" in starts, e["id"]
    for eid in failing:  # the counterexample's numbers are the ones the erratum quotes
        result = claims.evaluate(eid.removeprefix("claim-"))
        w = result.counterexample
        assert f"{w.value_before:.5f}" in entries[eid]["evidence"], eid
        # ... its parameters exactly, so that a reader typing them in gets the quoted frequencies
        before = w.before
        for value in [*before.masses, *before.lengths, *([before.cart_mass] if before.cart_mass else [])]:
            if value != 1.0:
                assert repr(float(value)).removesuffix(".0") in entries[eid]["evidence"], (eid, value)
        # an erratum that only overreaches is a "scope" erratum, counted apart from the errors
        scope = result.verdict == "holds for the paper's chains, not in general"
        assert entries[eid]["kind"] == ("scope" if scope else "claim"), eid


def test_a_counterexample_typed_in_from_its_description_gives_its_frequencies():
    """The review's complaint: parameters printed to 3 digits did not reproduce the quoted frequencies."""
    w = claims.evaluate("adding-below-lowers").counterexample
    text = describe_chain(w.before)
    masses = [float(x) for x in text.split("m=[")[1].split("]")[0].split(", ")]
    lengths = [float(x) for x in text.split("l=[")[1].split("]")[0].split(", ")]
    cart = float(text.split("m0=")[1].split(" ")[0])
    typed = pp.Chain.cart(masses, lengths, cart)
    assert typed == w.before
    assert f"{pp.natural_frequencies(typed)[w.mode_before]:.5f}" == f"{w.value_before:.5f}" == "7.43401"


def test_verdicts_distinguish_the_papers_chains_from_others():
    fam = Family
    assert verdict([fam("paper", 10, 0, True), fam("random", 10, 9)]) == VERDICTS[1]
    assert verdict([fam("paper", 10, 1, True), fam("random", 10, 9)]) == "does not hold"
    assert verdict([fam("paper", 10, 1, True), fam("random", 10, 1)]) == "holds only partly"
    assert verdict([fam("paper", 10, 0, True), fam("random", 10, 0)]) == "holds"
    assert verdict([fam("random", 10, 1)]) == "holds only partly"  # no paper family: no scope verdict
