"""The published-number registry and the errata collected from it."""

import dataclasses

import pytest

import pendpaper as pp
import pendpaper.errata
import pendpaper.published as pub
import pendpaper.published._registry as registry
from pendpaper.errata._errata import KINDS, published_label

KNOWN_DISCREPANCIES = {
    "6.1.2-fig11-bottom",
    "6.1.2-fig12-20kg-top",
    "6.1.2-fig12-20kg-bottom",
    "6.2.4-fig46-top-k10",
    "6.2.4-fig46-middle-k10",
    "6.2.4-fig46-bottom-k10",
}


@pytest.fixture(scope="module")
def results():
    return pub.reproduce()


def test_registry_holds_every_printed_result(results):
    assert len(results) >= 60
    sections = {r.section for r in results}
    assert {"3.1", "6.1.1", "6.1.2", "6.1.3", "6.2.1", "6.2.2", "6.2.3", "6.2.4"} <= sections
    assert len({r.id for r in results}) == len(results)
    for r in results:
        assert r.quote and r.printed and r.system["pivot"] in ("fixed", "cart", "tilt")
        assert len(r.system["masses"]) == len(r.system["lengths"]) == r.system["n"]
        assert r.printed in r.quote or r.quantity == "argmin" or r.printed == "0"


def test_every_record_is_reproduced_or_explained(results):
    for r in results:
        assert r.status in ("reproduced", "discrepancy")
        assert r.status == r.expected, r.id
        if r.quantity == "parameter":  # judged by its group (test_an_unstated_sweep_end_...)
            assert r.status == "reproduced" or len(r.note) > 40, r.id
        elif r.status == "reproduced":
            assert abs(r.computed - r.value) <= r.tolerance * (1 + 1e-9), r.id
        else:
            assert abs(r.computed - r.value) > r.tolerance and len(r.note) > 40, r.id


def test_discrepancies_stay_discrepancies(results):
    # a change that silently "fixes" one of these is noticed here
    assert {r.id for r in results if r.status == "discrepancy"} == KNOWN_DISCREPANCIES


def test_eq41_values(results):
    by_id = {r.id: r for r in results}
    assert [by_id[f"3.1-eq41-omega{k}"].computed_at_printed_digits for k in range(3)] == ["0", "3.527", "6.813"]
    assert by_id["3.1-eq41-omega0"].computed == 0.0


def test_cart_mass_20kg_is_not_yet_the_fixed_pivot(results):
    by_id = {r.id: r for r in results}
    fixed = pp.natural_frequencies(pp.Chain.uniform(2, "fixed"))
    assert by_id["6.1.2-fig12-20kg-top"].computed > fixed[0] + 0.09
    assert f"{fixed[0]:.2f}" == by_id["6.1.2-fig12-20kg-top"].printed


def test_tolerance_is_one_unit_of_the_last_printed_digit():
    rec = pub.records(ids=["6.1.1-quadruple-second"])[0]
    assert (rec.printed, rec.decimals, rec.tolerance) == ("5.0227", 4, pytest.approx(1e-4))
    assert pub.records(ids=["3.1-eq41-omega0"])[0].tolerance == 1.0


def test_selection():
    assert {r.section for r in pub.records(section="6.1")} == {"6.1.1", "6.1.2", "6.1.3"}
    assert all(r.figure == 12 for r in pub.records(figure=12))
    with pytest.raises(ValueError, match="section '9' has no published numbers"):
        pub.records(section="9")
    with pytest.raises(ValueError, match=r"ids not in the registry: \['nope'\]"):
        pub.records(ids=["nope"])


def test_check_returns_a_table_prints_nothing_and_raises_on_drift_when_enforcing(capsys, monkeypatch):
    report = pub.check(section="3.1")
    assert capsys.readouterr().out == ""  # a library function returns; the CLI prints
    out = str(report)
    assert "3.1-eq41-omega1" in out and "3.527" in out and "3 numbers: 3 reproduced, 0 discrepancies" in out
    assert repr(report) == out and report.ok and [r.id for r in report][1] == "3.1-eq41-omega1"
    html = report._repr_html_()
    assert html.count("<tr>") == 4 and "<td" in html and "3.527" in html
    recs = registry._records()
    drifted = tuple(dataclasses.replace(r, expected="discrepancy") if r.id == "3.1-eq41-omega2" else r for r in recs)
    monkeypatch.setattr(registry, "_records", lambda: drifted)
    report = pub.check(section="3.1", enforce=False)  # not enforcing: the drift is in the report
    assert not report.ok and report.failures == ("3.1-eq41-omega2: reproduced, expected discrepancy",)
    assert "3.1-eq41-omega2" in str(report) and "<-- expected discrepancy" in str(report)
    with pytest.raises(pp.CheckFailed, match=r"3\.1-eq41-omega2") as caught:
        pub.check(section="3.1")  # raising is the default
    assert caught.value.report.failures == report.failures
    assert not isinstance(caught.value, AssertionError)


def test_argmin_record_finds_the_dip():
    r = pub.reproduce(ids=["6.1.2-fig14-dip"])[0]
    assert 1.9 < r.computed < 2.2


@pytest.mark.parametrize(
    ("system", "message"),
    [
        ({"n": 2}, "system must be a dict with at least 'pivot' and 'n'"),
        ({"pivot": "cart", "n": 0}, "system n must be an integer >= 1, got 0"),
        ({"pivot": "cart", "n": 2, "colour": 1}, "system has unknown key(s) ['colour']"),
        ({"pivot": "cart", "n": 2, "cart_mass": -1}, "cart_mass must be > 0, got -1"),
    ],
)
def test_chain_for_rejects_bad_systems(system, message):
    with pytest.raises(ValueError) as info:
        registry.chain_for(system)
    assert message in str(info.value)


def test_bad_records_are_rejected():
    good = {"id": "x", "section": "6.1.1", "quote": "q 1.0", "printed": "1.0", "system": {"pivot": "cart", "n": 2},
            "mode": 1}
    assert registry._record(good).system["cart_mass"] == 1.0
    for change, message in [
        ({"expected": "maybe"}, "expected must be one of"),
        ({"expected": "discrepancy"}, "a discrepancy needs a note"),
        ({"quantity": "argmin"}, "'sweep' goes with quantity='argmin'"),
        ({"quantity": "phase"}, "quantity must be one of"),
    ]:
        with pytest.raises(ValueError, match=message):
            registry._record({**good, **change})
    with pytest.raises(ValueError, match="lacks"):
        registry._record({k: v for k, v in good.items() if k != "mode"})


def test_errata_include_every_discrepancy_and_are_complete():
    items = pendpaper.errata.collect()
    numbers = {e.id for e in items if e.kind == "number"}
    assert numbers == {f"number-{i}" for i in KNOWN_DISCREPANCIES}
    assert len({e.id for e in items}) == len(items)
    for e in items:
        assert e.kind in KINDS and e.label and e.paper and e.correct and e.evidence
    assert published_label("6.1.2") == "published-check-6-1"


def test_discrepancy_notes_quote_the_value_the_model_gives_now(results):
    # the notes are prose written once; each must still state the model's current value, so a change in the
    # model that alters a discrepancy cannot leave a stale explanation behind
    for r in results:
        if r.status == "discrepancy":
            digits = (2,) if r.quantity == "parameter" else (3, 4, 5)  # a parameter is quoted as k_r1 = 6.52
            assert any(f"{r.computed:.{d}f}" in r.note for d in digits), (r.id, r.computed, r.note)


def test_an_unstated_sweep_end_is_solved_for_and_the_group_judged_together():
    """Fig. 46: the paper prints three end values of a k_r1 sweep whose end it does not state."""
    top, middle, bottom = pub.reproduce(ids=[f"6.2.4-fig46-{m}-k10" for m in ("top", "middle", "bottom")])
    assert (round(top.computed, 2), round(middle.computed, 2), round(bottom.computed, 2)) == (9.93, 6.52, 10.01)
    for r in (top, middle, bottom):  # each computed k_r1 gives the printed value, to rounding
        chain = r.chain().with_link(1, stiffness=r.computed)
        assert pp.natural_frequencies(chain)[r.mode - 1] == pytest.approx(r.value, abs=1e-9)
    # no k_r1 gives two of them to their printed digits: every one is a discrepancy
    assert (top.status, middle.status, bottom.status) == ("discrepancy", "discrepancy", "discrepancy")
    assert top.computed_at_printed_digits == "k_r1 = 9.93"
    # judged as a group: selecting one record alone gives it the same status
    assert pub.reproduce(ids=["6.2.4-fig46-top-k10"])[0].status == "discrepancy"


@pytest.mark.slow  # nine seconds of root finding: the full run, not `make check`
def test_the_interval_of_a_parameter_record_is_where_its_printed_digits_hold():
    """Independently: on a fine grid of k_r1, the modes within one unit of the last printed digit."""
    import numpy as np

    top, middle, bottom = pub.records(ids=[f"6.2.4-fig46-{m}-k10" for m in ("top", "middle", "bottom")])
    base = top.chain()

    def modes(grid):
        return np.array([pp.natural_frequencies(base.with_link(1, stiffness=k)) for k in grid])

    coarse = np.linspace(6.4, 10.1, 3701)  # steps of 1e-3 N m/rad: the narrowest interval (4e-3) holds 3 or more
    w = modes(coarse)
    for r in (top, middle, bottom):
        lo, hi = r.interval()
        hits = coarse[np.abs(w[:, r.mode - 1] - r.value) <= r.tolerance]
        fine = np.arange(hits.min() - 1e-3, hits.max() + 1.00001e-3, 1e-4)  # steps of 1e-4 across its ends
        inside = fine[np.abs(modes(fine)[:, r.mode - 1] - r.value) <= r.tolerance]
        assert lo == pytest.approx(inside.min(), abs=1.1e-4) and hi == pytest.approx(inside.max(), abs=1.1e-4)
    (t_lo, t_hi), (b_lo, b_hi) = top.interval(), bottom.interval()
    assert t_hi < b_lo  # disjoint: 9.913-9.941 and 10.003-10.007
    assert (round(t_lo, 3), round(t_hi, 3), round(b_lo, 3), round(b_hi, 3)) == (9.913, 9.941, 10.003, 10.007)
    at10 = pp.natural_frequencies(base.with_link(1, stiffness=10.0))
    assert abs(at10[0] - top.value) > top.tolerance and abs(at10[2] - bottom.value) > bottom.tolerance
    with pytest.raises(ValueError, match="interval applies to quantity='parameter' records, got 'frequency'"):
        pub.records(ids=["6.2.4-fig46-top-k1"])[0].interval()


def test_a_parameter_record_needs_a_group_and_a_sweep():
    raw = {"id": "x", "section": "6.2.4", "quote": "1.0", "printed": "1.0", "system": {"pivot": "tilt", "n": 1},
           "mode": 1, "quantity": "parameter"}
    with pytest.raises(ValueError, match="'sweep' goes with"):
        registry._record(raw)
    with pytest.raises(ValueError, match="'group' goes with"):
        registry._record({**raw, "sweep": {"parameter": "stiffness", "link": 1, "start": 1.0, "stop": 2.0}})


def test_errata_write_their_math_between_dollars():
    """The errata chapter renders math: LaTeX only inside $...$, with the $ balanced."""
    for e in pendpaper.errata.collect():
        for name in ("where", "paper", "correct", "evidence", "caveat"):
            text = getattr(e, name)
            assert text.count("$") % 2 == 0, (e.id, name)
            outside = text.split("$")[::2]
            assert not any("\\" in part for part in outside), (e.id, name, text)


def test_the_equation_errata_read_in_the_extracted_text_say_so():
    caveats = {e.id: e.caveat for e in pendpaper.errata.collect() if e.caveat}
    assert set(caveats) == {"eq33-missing-plus", "eq52-repeated", "eq73-duplicate"}
    assert all("extract" in text for text in caveats.values())


# ---------------------------------------------------------------------------------------------- units (issue 20)
PARAMETER_UNITS = {"stiffness": "N m/rad", "mass": "kg", "length": "m", "cart_mass": "kg"}  # SI, by hand


def test_each_correction_is_given_in_its_own_unit(results):
    """The Fig. 46 middle value is checked by a hinge stiffness, N m/rad, not a frequency in rad/s."""
    by_id = {r.id: r for r in results}
    for e in pendpaper.errata.collect():
        if e.source != "published":
            continue
        r = by_id[e.id.removeprefix("number-")]
        unit = "rad/s" if r.quantity == "frequency" else PARAMETER_UNITS[r.sweep["parameter"]]
        assert e.correct.endswith(f" {unit}"), (e.id, e.correct)
        assert r.computed_at_printed_digits in e.correct
    middle = next(e for e in pendpaper.errata.collect() if e.id == "number-6.2.4-fig46-middle-k10")
    assert middle.correct == "the printed value needs k_r1 = 6.52 N m/rad" and "rad/s" not in middle.correct


def test_check_says_what_the_computed_column_is_for_an_unstated_parameter():
    lines = str(pub.check(section="6.2.4")).splitlines()
    row = next(line for line in lines if line.startswith("6.2.4-fig46-top-k10 "))
    assert row.split()[1:] == ["2.1134", "Hz", "k_r1", "=", "9.93", "*", "discrepancy"]
    note = " ".join(line.strip() for line in lines if line.startswith(("* ", "  ")))
    assert note.startswith("* computed: the k_r1 (N m/rad) at which the model has the printed frequency")
    assert "another value of its figure to the printed digits" in note
    assert "*" not in str(pub.check(section="6.1.2"))  # no such record, no note
