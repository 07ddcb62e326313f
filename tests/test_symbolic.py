"""Symbolic derivations (pendpaper.symbolic): against the numeric core, sympy.physics.mechanics and the paper.

The paper's printed equations and the ledger that compares them are the book's own tooling (``book/_lib``, on the
notebooks' path); the tests reach them through ``sys.path``, as they reach ``book/_ext``.
"""

import json
import sys
import tomllib
from functools import cache
from importlib.resources import files
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples

import pendpaper as pp
from pendpaper import symbolic as sym

BOOK = Path(__file__).resolve().parent.parent / "book"
sys.path.insert(0, str(BOOK))
from _lib import printed  # noqa: E402
from _lib.ledger import Ledger, agree, trig_normal_form  # noqa: E402

PIVOTS = ("fixed", "cart", "tilt")
N = range(1, 6)


def zero(matrix: sp.Matrix) -> bool:
    return sp.expand(matrix).is_zero_matrix


@cache
def numeric_matrices(pivot: str, n: int):
    """The symbolic M, K as numeric functions of (masses, lengths, g, cart mass or stiffnesses)."""
    M, K, symbols = sym.linearized_matrices(pivot, n)
    extra = {"fixed": (), "cart": (symbols.get("cart_mass"),), "tilt": symbols.get("stiffness", ())}[pivot]
    args = [*symbols["masses"], *symbols["lengths"], symbols["g"], *extra]
    return sp.lambdify(args, M, "numpy"), sp.lambdify(args, K, "numpy")


def chain_for(pivot: str, masses, lengths, g, extra):
    if pivot == "cart":
        return pp.Chain.cart(masses, lengths, cart_mass=extra[0], g=g), extra
    if pivot == "tilt":
        return pp.Chain.tilt(masses, lengths, stiffness=extra, g=g), extra
    return pp.Chain.fixed(masses, lengths, g=g), extra


positive = st.floats(0.1, 10, allow_nan=False)


@settings(max_examples=examples(30), deadline=None)
@given(pivot=st.sampled_from(PIVOTS), n=st.integers(1, 5), data=st.data())
@pytest.mark.slow
def test_symbolic_matrices_equal_the_numeric_core(pivot, n, data):
    masses, lengths = (data.draw(st.lists(positive, min_size=n, max_size=n)) for _ in range(2))
    g = data.draw(positive)
    extra = data.draw(st.lists(positive, min_size=n, max_size=n) if pivot == "tilt" else
                      st.lists(positive, min_size=1, max_size=1) if pivot == "cart" else st.just([]))
    chain, extra_args = chain_for(pivot, masses, lengths, g, extra)
    mass, stiffness = numeric_matrices(pivot, n)
    args = [*masses, *lengths, g, *extra_args]
    np.testing.assert_allclose(mass(*args), chain.mass_matrix(), rtol=1e-12, atol=0)
    np.testing.assert_allclose(stiffness(*args), chain.stiffness_matrix(), rtol=1e-12, atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", range(1, 5))
def test_mechanics_derivation_agrees(pivot, n):
    M, K, symbols = sym.linearized_matrices(pivot, n)
    M_mech, K_mech, B_mech = sym.mechanics_matrices(pivot, n)
    assert zero(M - M_mech) and zero(K - K_mech)
    if pivot == "tilt":  # the prescribed tilt drives theta'_1 through the first hinge, and nothing else
        assert B_mech == sp.Matrix([symbols["stiffness"][0], *[0] * (n - 1)])
    else:
        assert B_mech.shape[1] == 0


@pytest.mark.slow
@pytest.mark.parametrize("pivot", PIVOTS)
def test_hessians_are_the_coefficients_of_the_linearized_equations(pivot):
    for n in N:
        s = sym.chain_symbols(pivot, n)
        M, K, _ = sym.linearized_matrices(pivot, n)
        equations = sym.linearized_equations(pivot, n)
        assert zero(equations.jacobian(s.qdd) - M) and zero(equations.jacobian(s.q) - K)
        assert equations.jacobian(s.qd).is_zero_matrix


@pytest.mark.parametrize("pivot", PIVOTS)
def test_linearization_via_quadratic_lagrangian_equals_linearizing_the_equations(pivot):
    for n in (1, 2):
        s = sym.chain_symbols(pivot, n)
        eom = sym.equations_of_motion(pivot, n)
        small = list(s.at_rest)
        direct = eom.jacobian(small).subs(s.at_rest) * sp.Matrix(small)
        assert zero(direct - sym.linearized_equations(pivot, n))


@pytest.mark.slow
def test_the_tilt_drops_out_of_M_and_K_and_is_a_forcing():
    for n in N:
        s = sym.chain_symbols("tilt", n)
        M, K, symbols = sym.linearized_matrices("tilt", n)
        assert not (M.free_symbols | K.free_symbols) & set(s.tilt)
        assert symbols["tilt"] == s.tilt
        assert sym.linearized_forcing("tilt", n) == sp.Matrix([s.stiffness[0] * s.tilt[0], *[0] * (n - 1)])
        assert sym.linearized_forcing("cart", n).is_zero_matrix


def test_cart_single_pendulum_closed_form():
    M, K, sy = sym.linearized_matrices("cart", 1)
    w2 = sp.Symbol("w2")
    roots = set(sp.solve((K - w2 * M).det(), w2))
    m0, (m1,), (l1,), g = sy["cart_mass"], sy["masses"], sy["lengths"], sy["g"]
    assert roots == {0, g * (m0 + m1) / (m0 * l1)}


GENERAL_FORMULAS = {  # pivot: K, M, the matrix of the frequency equation, the linear equations of motion
    "cart": (printed.EQ44, printed.EQ45, printed.EQ46, printed.EQ36),
    "tilt": (printed.EQ77, printed.EQ78, printed.EQ79, printed.EQ74),
}


@pytest.mark.parametrize("pivot", GENERAL_FORMULAS)
@pytest.mark.parametrize("n", N)
def test_paper_general_formulas(pivot, n):
    stiffness, mass, frequency, motion = GENERAL_FORMULAS[pivot]
    M, K, _ = sym.linearized_matrices(pivot, n)
    assert zero(printed.matrix(stiffness, pivot, n) - K)
    assert zero(printed.matrix(mass, pivot, n) - M)
    assert zero(printed.matrix(frequency, pivot, n) - (K - printed.omega**2 * M))
    first = 0 if pivot == "cart" else 1  # the paper's index of the first coordinate
    for k, equation in enumerate(sym.linearized_equations(pivot, n), start=first):
        assert agree(printed.instantiate(motion, pivot, n, k=k), equation)


@pytest.mark.parametrize("n", N)
def test_cart_formulas_need_l0_zero(n):
    l0 = sp.Symbol("l_0")
    assert not agree(printed.instantiate(printed.EQ36, "cart", n, k=0, l0=l0), sym.linearized_equations("cart", n)[0])
    assert printed.matrix(printed.EQ44, "cart", n, l0=l0)[0, 0] != 0


def test_printed_errata_stay_errata():
    assert not agree(printed.instantiate(printed.EQ24_FIRST, "cart", 2), sym.potential_energy("cart", 2))
    assert agree(printed.instantiate(printed.EQ24, "cart", 2), sym.potential_energy("cart", 2))
    assert not agree(printed.instantiate(printed.EQ66_FIRST, "tilt", 2), sym.potential_energy("tilt", 2).subs(
        dict.fromkeys(sym.chain_symbols("tilt", 2).stiffness, 0)))
    assert not agree(printed.instantiate(printed.EQ25, "cart", 2), sym.lagrangian("cart", 2))
    equal = dict.fromkeys(sym.chain_symbols("cart", 2).masses, sp.Symbol("m"))
    assert agree(printed.instantiate(printed.EQ25, "cart", 2).subs(equal), sym.lagrangian("cart", 2).subs(equal))
    L28 = printed.instantiate(printed.EQ28, "cart", 2)
    assert not agree(L28, sym.quadratic_lagrangian("cart", 2))
    s = sym.chain_symbols("cart", 2)
    momentum = sp.diff(L28, s.qd[1])
    assert agree(printed.instantiate(printed.EQ33_REPAIRED, "cart", 2, k=1), momentum)
    assert not agree(printed.instantiate(printed.EQ33, "cart", 2, k=1), momentum)


def test_printed_sums():
    i = printed.i
    assert printed.expand_sums(sp.Sum(printed.m[i], (i, 1, 0))) == 0
    assert printed.expand_sums(sp.Sum(printed.m[i], (i, 2, 3))) == printed.m[2] + printed.m[3]
    assert printed.instantiate(printed.EQ21_X, "cart", 2, i=2) == sym.positions("cart", 2)[1][0]


def test_agree_decides_trigonometric_identities():
    x, y = sp.symbols("x y")
    assert trig_normal_form(sp.sin(x + y) ** 2 + sp.cos(x + y) ** 2 - 1) == 0
    assert agree(sp.cos(x - y), sp.cos(x) * sp.cos(y) + sp.sin(x) * sp.sin(y))
    assert not agree(sp.cos(x - y), sp.cos(x) * sp.cos(y) - sp.sin(x) * sp.sin(y))
    assert agree(sp.Matrix([sp.sin(2 * x)]), sp.Matrix([2 * sp.sin(x) * sp.cos(x)]))
    assert not agree(sp.Matrix([x, x]), sp.Matrix([x]))


def test_taylor_polynomial_matches_series():
    x, y = sp.symbols("x y")
    expr = sp.cos(x + y) * sp.exp(x) + sp.sin(x) * y
    got = sym.taylor_polynomial(expr, [x, y], 3).subs(y, 2 * x)
    assert sp.expand(got - sp.series(expr.subs(y, 2 * x), x, 0, 4).removeO()) == 0


def test_time_derivative_and_euler_lagrange():
    s = sym.chain_symbols("fixed", 1)
    (q, qd, qdd), m, length, g = s.coordinates[0], s.masses[0], s.lengths[0], s.g
    assert sym.time_derivative(sp.sin(q), s.coordinates) == sp.cos(q) * qd
    eom = sym.euler_lagrange(m * length**2 * qd**2 / 2 + m * g * length * sp.cos(q), s.coordinates)
    assert sp.expand(eom[0] - (m * length**2 * qdd + m * g * length * sp.sin(q))) == 0


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: sym.linearized_matrices("hinge", 2), "pivot must be one of"),
        (lambda: sym.linearized_matrices("cart", 0), "n must be an integer >= 1, got 0"),
        (lambda: sym.chain_symbols("tilt", -1), "n must be an integer >= 1, got -1"),
        (lambda: sym.mechanics_matrices("tilt", 0), "n must be an integer >= 1, got 0"),
        (lambda: printed.instantiate(printed.EQ36, "cart", 2, q=1), r"indices must be among .*, got \['q'\]"),
        (lambda: printed.matrix(printed.EQ44, "cart", 0), "n must be an integer >= 1, got 0"),
        (lambda: sym.taylor_polynomial(sp.Symbol("x"), [sp.Symbol("x")], -1), "degree must be an integer >= 0, got -1"),
        (lambda: sym.taylor_polynomial(1 / (1 + sp.Symbol("x")), [sp.Symbol("x")], 2), "expr must be a polynomial"),
        (lambda: sym.time_derivative(sym.chain_symbols("fixed", 1).qdd[0], sym.chain_symbols("fixed", 1).coordinates),
         "expr must not contain accelerations"),
        (lambda: sym.chain_symbols("cart", 2).values(pp.Chain.uniform(3, "cart")),
         "chain must have pivot='cart' and n=2"),
    ],
)
def test_bad_arguments_raise_value_error(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def test_error_messages_name_the_parameter_and_value():
    with pytest.raises(ValueError, match=r"pivot must be one of .*got 'hinge'"):
        sym.linearized_matrices("hinge", 2)
    with pytest.raises(ValueError, match=r"n must be an integer >= 1, got 0"):
        sym.linearized_equations("cart", 0)


def test_ledger_raises_on_a_changed_outcome_and_on_a_missing_equation(capsys):
    x = sp.Symbol("x")
    ledger = Ledger([1, 2])
    assert ledger.compare("1", sp.sin(x) ** 2 + sp.cos(x) ** 2, 1, show=False)
    assert not ledger.compare("2", x, -x, erratum="eq52-repeated", show=False)
    assert "erratum eq52-repeated" in str(ledger.check())
    with pytest.raises(ValueError, match="erratum must be an id"):
        ledger.compare("2", x, x, erratum="no-such-erratum", show=False)
    wrong = Ledger([1, 2])
    wrong.compare("1", x, 2 * x, show=False)
    assert not wrong.check(enforce=False).ok
    with pytest.raises(pp.CheckFailed, match=r"\(1\).*equations not accounted for: \[2\]"):
        wrong.check()  # raising is the default


def test_every_equation_erratum_has_its_target_in_a_chapter():
    entries = tomllib.loads(files("pendpaper").joinpath("data/errata/equations.toml").read_text())["erratum"]
    sources = "".join("".join(cell["source"]) for path in BOOK.glob("0[2-5]-*.ipynb")
                      for cell in json.loads(path.read_text())["cells"] if cell["cell_type"] == "markdown")
    for entry in entries:
        assert entry["label"] == f"erratum-{entry['id']}"
        assert f"({entry['label']})=" in sources, entry["id"]


@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", [1, 3])
def test_the_potential_is_gravity_plus_hinges_and_the_chain_starts_at_the_pivot(pivot, n):
    s = sym.chain_symbols(pivot, n)
    gravity, hinges = sym.gravitational_energy(pivot, n), sym.hinge_energy(pivot, n)
    assert sp.expand(gravity + hinges - sym.potential_energy(pivot, n)) == 0
    assert (hinges == 0) == (pivot != "tilt")
    x0, y0 = sym.pivot_position(pivot, n)
    (x1, y1), *_ = sym.positions(pivot, n)
    angle, length = s.angles[0], s.lengths[0]
    assert sp.simplify(x1 - x0 - length * sp.sin(angle)) == 0 and sp.simplify(y1 - y0 + length * sp.cos(angle)) == 0
    assert y0 == 0 and x0 == (s.q[0] if pivot == "cart" else 0)


def test_the_hinge_bendings_add_up_to_the_bottom_links_angle_to_the_platform():
    s = sym.chain_symbols("tilt", 4)
    bending = sym.hinge_bending(4)
    assert len(bending) == 4 and sp.expand(sum(bending) - (s.q[-1] - s.tilt[0])) == 0
    assert sp.expand(sym.hinge_energy("tilt", 4)
                     - sum(k * b**2 for k, b in zip(s.stiffness, bending, strict=True)) / 2) == 0
    with pytest.raises(ValueError, match="n must be an integer >= 1, got 0"):
        sym.hinge_bending(0)


def test_show_displays_the_equation_and_names_a_bad_argument(capsys):
    sym.show(r"\omega^2", sp.Symbol("g") / sp.Symbol("l"))
    assert "Math object" in capsys.readouterr().out
    with pytest.raises(TypeError, match="lhs must be a string of LaTeX, got 1"):
        sym.show(1, sp.Symbol("g"))
    with pytest.raises(TypeError, match="expr must be a sympy expression or matrix, got 'g'"):
        sym.show("g", "g")
