"""Bad input, round two: the shared checks, NumPy integers everywhere, grow and tilt functions that fail."""

import re

import numpy as np
import pytest

import pendpaper as pp
from pendpaper import continuum, nonlinear, response, sweep, veering
from pendpaper._validation import finite, finite_array, integer, positive, positive_array
from pendpaper.continuum._hanging_chain import uniform_chain
from pendpaper.nonlinear._model import equations_of_motion
from pendpaper.published._registry import chain_for
from pendpaper.sweep._vary import grow
from pendpaper.symbolic import chain_symbols
from pendpaper.symbolic._series import taylor_polynomial
from pendpaper.veering._veering import link_mode

NUMPY_INTEGERS = [np.int64(2), np.int32(2), np.uint8(2), np.array(2)]


# ---------------------------------------------------------------------------------------------- the helpers
@pytest.mark.parametrize("value", [2, *NUMPY_INTEGERS])
def test_integer_accepts_python_and_numpy_integers(value):
    out = integer("k", value, low=1, high=3)
    assert out == 2 and type(out) is int


@pytest.mark.parametrize(
    ("value", "kwargs", "message"),
    [
        (True, {}, "k must be an integer, got True"),
        (np.True_, {"low": 0}, "k must be an integer >= 0, got np.True_"),
        (2.0, {"low": 1}, "k must be an integer >= 1, got 2.0"),
        (np.float64(1.7), {"high": 3}, "k must be an integer <= 3, got np.float64(1.7)"),
        ("12", {"low": 0}, "k must be an integer >= 0, got '12'"),
        (np.array([2]), {}, "k must be an integer, got array([2])"),
        (None, {}, "k must be an integer, got None"),
        (4, {"low": 1, "high": 3, "what": "a link number"}, "k must be a link number in 1..3, got 4"),
        (np.int64(0), {"low": 1, "high": 3}, "k must be an integer in 1..3, got np.int64(0)"),
    ],
)
def test_integer_refuses_naming_the_parameter_and_value(value, kwargs, message):
    with pytest.raises(ValueError) as info:
        integer("k", value, **kwargs)
    assert str(info.value) == message


def test_real_number_checks():
    assert finite("x", np.float32(0.5)) == 0.5 and finite("x", np.array(-3)) == -3.0
    assert positive("x", 0, allow_zero=True) == 0.0
    for value, message in [(True, "x must be a real number, got True"), ("1", "x must be a real number, got '1'"),
                           (1j, "x must be a real number, got 1j"), (np.nan, "x must be finite, got nan")]:
        with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
            finite("x", value)
    with pytest.raises(ValueError, match="x must be > 0, got 0"):
        positive("x", 0)
    with pytest.raises(ValueError, match="x must be >= 0, got -1"):
        positive("x", -1, allow_zero=True)
    np.testing.assert_array_equal(finite_array("v", [1, 2.5]), [1.0, 2.5])
    with pytest.raises(ValueError, match=r"v must be finite, got inf at index 1 of \[1, inf\]"):
        finite_array("v", [1, np.inf])
    with pytest.raises(ValueError, match=r"v must be > 0, got -2.0 at index 1 of \[1, -2\]"):
        positive_array("v", [1, -2])


# ---------------------------------------------------------------------------------------------- NumPy integers
def _trajectory():
    return nonlinear.simulate(pp.Chain.uniform(2, "fixed"), [0.01, 0.01], t_end=10.0, samples=np.int64(200),
                             rtol=1e-8)


@pytest.mark.parametrize("two", NUMPY_INTEGERS)
@pytest.mark.parametrize(
    "call",
    [
        lambda two: pp.Chain.uniform(two, "tilt"),
        lambda two: pp.Chain.uniform(3, "cart").with_link(two, mass=2.0),
        lambda two: pp.Chain.uniform(3, "cart").add_links(two),
        lambda two: pp.natural_frequencies(pp.Chain.uniform(3, "cart"), k=two),
        lambda two: pp.modes(pp.Chain.uniform(3, "tilt"), k=two).shapes,
        lambda two: sweep.vary(pp.Chain.uniform(3, "fixed"), "mass", [1.0, 2.0], link=two),
        lambda two: sweep.derivative(pp.Chain.uniform(3, "tilt"), "stiffness", link=two),
        lambda two: grow(pp.Chain.uniform(2, "fixed"), [two, 0]),
        lambda two: continuum.hanging_chain_frequencies(two, 1.0),
        lambda two: uniform_chain(two, 1.0, 1.0).masses,
        lambda two: response.ground_transmissibility(pp.Chain.uniform(3, "fixed"), [1.0], response.Structural(0.1),
                                                     bob=two),
        lambda two: link_mode(pp.Chain.uniform(3, "fixed"), two)[0],
        lambda two: chain_for({"pivot": "cart", "n": two}).masses,
        lambda two: chain_symbols("cart", two).n,
        lambda two: taylor_polynomial(chain_symbols("fixed", 1).q[0] ** 3, chain_symbols("fixed", 1).q, two),
        lambda two: nonlinear.excite_modes(pp.Chain.uniform(3, "fixed"), 0.1, np.array([two])),
        lambda two: nonlinear.backbone(pp.Chain.uniform(2, "fixed"), two, [0.0], link=two).frequency,
        lambda two: nonlinear.peak_frequencies(_trajectory(), two, coordinate=np.int64(1), pad=two),
    ],
)
def test_numpy_integers_are_accepted_wherever_an_int_is(call, two):
    got, want = call(two), call(2)
    if isinstance(want, pp.Chain):
        assert got == want
    elif isinstance(want, list):
        assert all(np.array_equal(a, b) for a, b in zip(got, want, strict=True))
    else:
        assert np.array_equal(got, want) if isinstance(want, np.ndarray) else got == want


def test_mode_sweep_and_drawing_take_numpy_integers():
    sweep_ = veering.ModeSweep.of(pp.Chain.uniform(3, "fixed"), "mass", [1.0, 2.0, 3.0], link=np.int64(2))
    assert np.array_equal(sweep_.gap(np.int64(1)), sweep_.gap(1))
    assert veering.ModeSweep(sweep_.values, sweep_.frequencies, sweep_.shapes, first_mode=np.int64(1)).first_mode == 1
    from pendpaper.figures.draw import draw_chain
    from pendpaper.figures.style import new_figure

    _, (ax,) = new_figure()
    draw_chain(ax, pp.Chain.uniform(2, "fixed"), [0.1, 0.2], highlight=[np.int64(2)])
    with pytest.raises(ValueError, match=r"highlight must be a link number in 1\.\.2, got 3"):
        draw_chain(ax, pp.Chain.uniform(2, "fixed"), [0.1, 0.2], highlight=[3])


@pytest.mark.parametrize("bad", [True, 2.0, np.float64(2.0), "2", np.array([2])])
def test_counts_and_numbers_are_not_floats_or_strings(bad):
    chain = pp.Chain.uniform(3, "cart")
    for call, name in [(lambda: pp.Chain.uniform(bad, "cart"), "n"), (lambda: chain.with_link(bad, mass=1.0), "link"),
                       (lambda: chain.add_links(bad), "count"), (lambda: pp.natural_frequencies(chain, k=bad), "k"),
                       (lambda: chain_for({"pivot": "cart", "n": bad}), "system n"),
                       (lambda: continuum.hanging_chain_roots(bad), "k")]:
        with pytest.raises(ValueError, match=rf"^{name} must be an? .*, got {re.escape(repr(bad))}$"):
            call()


# ---------------------------------------------------------------------------------------------- grow
@pytest.mark.parametrize(
    ("counts", "message"),
    [
        ([1.7], "counts[0] must be an integer >= 0, got 1.7"),
        ([1, 2.0], "counts[1] must be an integer >= 0, got 2.0"),
        ([1, -1], "counts[1] must be an integer >= 0, got -1"),
        (["1"], "counts[0] must be an integer >= 0, got '1'"),
        ("12", "counts must be a sequence of integers >= 0, got '12'"),
        (3, "counts must be a sequence of integers >= 0, got 3"),
        (np.array(3), "counts must be a sequence of integers >= 0, got array(3)"),
    ],
)
def test_grow_refuses_counts_that_are_not_integers(counts, message):
    with pytest.raises(ValueError) as info:
        grow(pp.Chain.uniform(2, "cart"), counts)
    assert str(info.value) == message


def test_grow_counts_may_be_numpy_integers():
    chain = pp.Chain.uniform(2, "cart")
    got = grow(chain, np.arange(3))
    assert [w.size for w in got] == [3, 4, 5]
    np.testing.assert_array_equal(got[2], pp.natural_frequencies(chain.add_links(2)))


# ---------------------------------------------------------------------------------------------- tilt functions
TILT = pp.Chain.uniform(2, "tilt")


@pytest.mark.parametrize(
    ("alpha", "message"),
    [
        (lambda t: np.nan, r"alpha\(t\) at t = 0\.0 must be finite, got nan"),
        (lambda t: np.inf if t > 0.5 else 0.01 * t, r"alpha\(t\) at t = 0\.5\d* must be finite, got inf"),
        (lambda t: "level", r"alpha\(t\) at t = 0\.0 must be a real number, got 'level'"),
        (lambda t: np.array([0.0, 0.1]), r"alpha\(t\) at t = 0\.0 must be a real number, got array"),
        (lambda t: None, r"alpha\(t\) at t = 0\.0 must be a real number, got None"),
    ],
)
def test_a_tilt_function_that_fails_is_refused_at_once(alpha, message):
    # the integrator used to shrink its step for ever on a NaN: now the first bad value raises
    with pytest.raises(ValueError, match=message):
        nonlinear.simulate(TILT, [0.1, 0.1], t_end=1.0, samples=11, alpha=alpha)
    with pytest.raises(ValueError, match=message.split(" at t")[0]):
        equations_of_motion(TILT, alpha)(0.0 if "0\\.0" in message else 0.6, np.zeros(4))


def test_a_tilt_function_of_numpy_scalars_is_fine():
    tr = nonlinear.simulate(TILT, [0.1, 0.1], t_end=1.0, samples=11, alpha=lambda t: np.float32(0.01) * np.sin(t))
    assert np.isfinite(tr.q).all() and tr.alpha.dtype == np.float64


def test_a_diverging_state_is_refused_naming_it():
    rhs = equations_of_motion(pp.Chain.uniform(2, "fixed"))
    with pytest.raises(ValueError, match=r"y must be finite, got array\(\[.*nan.*\]\) at t = 0\.5"):
        rhs(0.5, np.array([0.1, np.nan, 0.0, 0.0]))
    with pytest.raises(ValueError, match=r"q and qdot must keep the accelerations finite, got .*1\.e\+200"):
        nonlinear.simulate(pp.Chain.uniform(2, "fixed"), [0.1, 0.1], [1e200, 0.0], t_end=1.0, samples=11)



# ------------------------------------------------------------ a wrong type is a TypeError, a wrong value a ValueError
WRONG_TYPES = [
    (lambda: pp.natural_frequencies("chain"), "chain must be a pendpaper.Chain, got 'chain'"),
    (lambda: pp.natural_frequencies(pp.Chain.uniform(2, "cart"), k=1.0), "k must be an integer in 1..3, got 1.0"),
    (lambda: pp.Chain.fixed("ab", [1.0]), "masses must be a sequence of real numbers, got 'ab'"),
    (lambda: pp.Chain.uniform(2, 3), r"pivot must be one of \('fixed', 'cart', 'tilt'\), got 3"),
    (lambda: pp.Chain.cart([1.0], [1.0], cart_mass="1"), "cart_mass must be a real number, got '1'"),
    (lambda: sweep.vary(pp.Chain.uniform(2, "cart"), "mass", [1, 2], link=1.5), "link must be a link number"),
    (lambda: response.ground_transmissibility([1.0], [1.0], response.Structural(0.1)),
     "chain must be a pendpaper"),
    (lambda: pp.nonlinear.simulate(pp.Chain.uniform(2, "fixed"), [0.1, 0.0], t_end="1"), "t_end must be"),
    (lambda: response.thermal_noise(pp.Chain.uniform(2, "fixed"), 1.0, 0.1), "damping must be a ViscousLinks"),
    (lambda: chain_for([("pivot", "cart")]), "system must be a dict"),
]
WRONG_VALUES = [
    (lambda: pp.natural_frequencies(pp.Chain.uniform(2, "cart"), k=4), "k must be an integer in 1..3, got 4"),
    (lambda: pp.Chain.uniform(2, "hinged"), "pivot must be one of"),
    (lambda: pp.Chain.fixed([-1.0], [1.0]), "masses must be > 0"),
    (lambda: pp.natural_frequencies(pp.Chain.uniform(2, "cart"), method="fast"), "method must be one of"),
]


@pytest.mark.parametrize(("call", "message"), WRONG_TYPES)
def test_a_wrong_type_raises_type_error_naming_the_argument(call, message):
    with pytest.raises(TypeError, match=message):
        call()


@pytest.mark.parametrize(("call", "message"), WRONG_VALUES)
def test_a_wrong_value_raises_value_error_and_not_type_error(call, message):
    with pytest.raises(ValueError, match=message) as caught:
        call()
    assert not isinstance(caught.value, TypeError)
