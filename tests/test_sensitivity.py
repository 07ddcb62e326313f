"""Exact eigenvalue sensitivities (pp.sweep.derivative, pp.sweep.sensitivity): against differences and mpmath."""

import re

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples

import pendpaper as pp
from pendpaper import sweep
from pendpaper.sweep._sensitivity import CLUSTER_RTOL
from pendpaper.sweep._vary import chain_at
from pendpaper.testing import reference_frequencies

PIVOTS = ("fixed", "cart", "tilt")


def value_of(chain, parameter, link=None):
    """The current value of ``parameter`` of ``chain`` (1 for ``mass_scale``)."""
    fields = {"mass": chain.masses, "length": chain.lengths, "stiffness": chain.stiffness}
    if parameter in fields:
        return float(fields[parameter][link - 1])
    return {"cart_mass": chain.cart_mass, "mass_scale": 1.0, "g": chain.g}[parameter]


def parameters_of(chain):
    """Every (parameter, link) that applies to ``chain``."""
    out = [("mass", k) for k in range(1, chain.n + 1)] + [("length", k) for k in range(1, chain.n + 1)]
    if chain.pivot == "tilt":
        out += [("stiffness", k) for k in range(1, chain.n + 1)]
    if chain.pivot == "cart":
        out.append(("cart_mass", None))
    return [*out, ("mass_scale", None), ("g", None)]


def log_error(chain, parameter, link, found, reference):
    """Largest absolute error in ``d ln omega / d ln p`` over the non-rigid modes."""
    omega = pp.natural_frequencies(chain)
    first = int(chain.pivot == "cart")
    scale = value_of(chain, parameter, link) / omega[first:]
    return float(np.max(np.abs(found[first:] - reference[first:]) * scale))


# ---------------------------------------------------------------------------------------------- differences
DIFFERENCE_CHAINS = [
    pp.Chain.fixed([1.0, 2.5, 0.4, 1.7], [0.6, 1.3, 0.9, 2.0]),
    pp.Chain.cart([0.8, 3.0, 1.1], [1.4, 0.5, 1.0], cart_mass=2.2),
    pp.Chain.tilt([1.2, 0.7, 2.0], [0.9, 1.6, 0.4], stiffness=[3.0, 0.5, 1.5]),
    pp.Chain.uniform(8, "cart"),
    pp.Chain.uniform(5, "tilt", stiffness=10.0),
]


@pytest.mark.parametrize("chain", DIFFERENCE_CHAINS, ids=lambda c: f"{c.pivot}{c.n}")
def test_derivative_agrees_with_central_differences_of_vary(chain):
    """Central differences of ``sweep.vary`` with a relative step 1e-5: agreement to 1e-9 in d ln w / d ln p.

    Measured: at most 2e-10 (truncation ~1e-10, rounding ~1e-11).
    """
    for parameter, link in parameters_of(chain):
        p = value_of(chain, parameter, link)
        h = 1e-5 * p
        w = sweep.vary(chain, parameter, [p - h, p + h], link=link)
        differences = (w[1] - w[0]) / (2 * h)
        found = sweep.derivative(chain, parameter, link=link)
        assert log_error(chain, parameter, link, found, differences) < 1e-9, (parameter, link)


# ---------------------------------------------------------------------------------------------- mpmath
dyadic = st.integers(min_value=4, max_value=160).map(lambda k: k / 16)  # 0.25 .. 10, exact with few bits


@st.composite
def small_chains(draw, pivot):
    n = draw(st.integers(min_value=1, max_value=3))
    masses, lengths = draw(st.lists(dyadic, min_size=n, max_size=n)), draw(st.lists(dyadic, min_size=n, max_size=n))
    g = draw(st.integers(min_value=16, max_value=320).map(lambda k: k / 16))
    if pivot == "cart":
        return pp.Chain.cart(masses, lengths, cart_mass=draw(dyadic), g=g)
    if pivot == "tilt":
        return pp.Chain.tilt(masses, lengths, stiffness=draw(st.lists(dyadic, min_size=n, max_size=n)), g=g)
    return pp.Chain.fixed(masses, lengths, g=g)


def mpmath_derivative(chain, parameter, link):
    """``d omega / d p`` by Richardson-extrapolated central differences of 40-digit mpmath frequencies.

    The steps ``p * 2**-24`` and ``p * 2**-25`` move the dyadic parameters exactly, so the error is the
    extrapolation's O(h^4) ~ 1e-29 relative plus mpmath's rounding over h, ~1e-33.
    """
    p = value_of(chain, parameter, link)
    indices = range(chain.ndof)

    def central(step):
        plus = chain_at(chain, parameter, p + step, link)
        minus = chain_at(chain, parameter, p - step, link)
        with mpmath.workdps(45):
            wp = reference_frequencies(plus, indices, digits=40)
            wm = reference_frequencies(minus, indices, digits=40)
            return [(a - b) / (2 * mpmath.mpf(step)) for a, b in zip(wp, wm, strict=True)]

    coarse, fine = central(p * 2.0**-24), central(p * 2.0**-25)
    return np.array([float((4 * f - c) / 3) for f, c in zip(fine, coarse, strict=True)])


@pytest.mark.parametrize("pivot", PIVOTS)
@settings(max_examples=examples(12), deadline=None)
@given(data=st.data())
def test_derivative_agrees_with_mpmath(pivot, data):
    """Against high-precision differences: d ln w / d ln p to 1e-12 absolute.

    Measured over 24 chains (8 per pivot) and every parameter of each: at most 2.6e-16 (fixed, cart),
    6.3e-15 (tilt, whose banded solver is accurate relative to the highest mode).
    """
    chain = data.draw(small_chains(pivot))
    parameter, link = data.draw(st.sampled_from(parameters_of(chain)))
    found = sweep.derivative(chain, parameter, link=link)
    assert log_error(chain, parameter, link, found, mpmath_derivative(chain, parameter, link)) < 1e-12


def test_rigid_mode_has_derivative_zero():
    chain = pp.Chain.uniform(3, "cart")
    for parameter, link in parameters_of(chain):
        assert sweep.derivative(chain, parameter, link=link)[0] == 0.0


# ---------------------------------------------------------------------------------------------- identities
hinge_free = st.builds(
    lambda pivot, masses, lengths, cart: pp.Chain(pivot, masses[: len(lengths)], lengths[: len(masses)],
                                                 cart_mass=cart if pivot == "cart" else None),
    st.sampled_from(("fixed", "cart")),
    st.lists(st.floats(0.05, 20.0), min_size=1, max_size=12),
    st.lists(st.floats(0.05, 20.0), min_size=1, max_size=12),
    st.floats(0.05, 20.0),
)


@settings(max_examples=examples(60), deadline=None)
@given(hinge_free)
def test_identities_of_hinge_free_chains(chain):
    """omega^2 is homogeneous of degree 1 in g, 0 in the masses, -1 in the lengths.

    Each sensitivity is a Rayleigh quotient of a computed mode over its computed ``omega^2``, both to high relative
    accuracy for these hinge-free chains (bidiagonal dqds and its vectors: ``~n eps``, ``3e-15`` at 12 links, times
    the mass and length ratios' conditioning): 1e-12 for one, 1e-11 for a sum over up to 12 links."""
    s = sweep.sensitivity(chain)
    masses = [p for p in s.parameters if p.startswith("m_")]
    lengths = [p for p in s.parameters if p.startswith("l_")]
    np.testing.assert_allclose(s["g"], 0.5, rtol=0, atol=1e-12)
    np.testing.assert_allclose(sum(s[p] for p in masses), 0.0, rtol=0, atol=1e-11)
    np.testing.assert_allclose(sum(s[p] for p in lengths), -0.5, rtol=0, atol=1e-11)
    np.testing.assert_allclose(sweep.derivative(chain, "mass_scale"), 0.0, rtol=0, atol=1e-11 * s.frequencies.max())


def double_pendulum_sensitivities(masses, lengths, g):
    """``d ln omega_k / d ln p`` of a fixed double pendulum from its closed form, at 40 digits.

    ``t = omega^2`` are the roots of ``t^2 - S t + P`` with ``S = g (1 + q) (1 / l_1 + 1 / l_2)`` and
    ``P = (1 + q) g^2 / (l_1 l_2)``, ``q = m_2 / m_1`` (trace and determinant of ``M^-1 K``); implicitly
    ``dt = (t dS - dP) / (2 t - S)``, and ``d ln omega / d ln p = p dt / (2 t dp)``.  Rows: modes; columns
    ``m_1, m_2, l_1, l_2, g``.
    """
    with mpmath.workdps(40):
        m1, m2, l1, l2, gg = (mpmath.mpf(x) for x in (*masses, *lengths, g))
        q = m2 / m1
        s, p = gg * (1 + q) * (1 / l1 + 1 / l2), (1 + q) * gg**2 / (l1 * l2)
        dq = {"m1": -q / m1, "m2": 1 / m1}
        partials = [  # (dS/dp, dP/dp, p)
            *((gg * (1 / l1 + 1 / l2) * dq[k], gg**2 / (l1 * l2) * dq[k], m) for k, m in (("m1", m1), ("m2", m2))),
            (-gg * (1 + q) / l1**2, -p / l1, l1), (-gg * (1 + q) / l2**2, -p / l2, l2), (s / gg, 2 * p / gg, gg)]
        roots = [(s - mpmath.sqrt(s**2 - 4 * p)) / 2, (s + mpmath.sqrt(s**2 - 4 * p)) / 2]
        return np.array([[float(x * (t * ds - dp) / (2 * t - s) / (2 * t)) for ds, dp, x in partials]
                         for t in roots])


@pytest.mark.parametrize(("masses", "lengths"), [((1.0, 1.0), (1.0, 1.0)), ((1.0, 0.25), (0.6, 1.3)),
                                                 ((0.4, 3.0), (2.0, 0.7))])
def test_sensitivity_matrix_of_a_double_pendulum_against_its_closed_form(masses, lengths):
    """The whole table of a fixed double pendulum against the derivatives of its closed form: to 1e-12,
    the bound of :func:`test_derivative_agrees_with_mpmath` (the modes are accurate to ``eps`` over the relative
    gap, here at least 0.4: ``~1e-15``)."""
    chain = pp.Chain.fixed(list(masses), list(lengths), g=9.75)
    s = sweep.sensitivity(chain)
    assert s.parameters == ("m_1", "m_2", "l_1", "l_2", "g") and s.modes.tolist() == [1, 2]
    np.testing.assert_allclose(s.values, double_pendulum_sensitivities(masses, lengths, 9.75), rtol=0, atol=1e-12)
    np.testing.assert_allclose(s.frequencies, pp.natural_frequencies(chain), rtol=0, atol=0)


@pytest.mark.parametrize("chain", DIFFERENCE_CHAINS, ids=lambda c: f"{c.pivot}{c.n}")
def test_sensitivity_matrix_agrees_with_differences_in_the_logarithms(chain):
    """Each column against central differences of ``ln omega`` in ``ln p`` (steps ``p e^{+-1e-5}``): to 1e-9, the
    truncation ``~h^2 = 1e-10`` plus rounding ``eps / h ~ 1e-11`` (as :func:`test_derivative_agrees_with_central
    _differences_of_vary`).  Labels and shapes: the paper's names, the cart's m_0 before g, no rigid mode."""
    s = sweep.sensitivity(chain)
    first = int(chain.pivot == "cart")
    names = {"mass": "m_", "length": "l_", "stiffness": "k_r"}
    for parameter, link in parameters_of(chain):
        if parameter == "mass_scale":
            continue
        label = {"cart_mass": "m_0", "g": "g"}.get(parameter) or f"{names[parameter]}{link}"
        p = value_of(chain, parameter, link)
        w = sweep.vary(chain, parameter, [p * np.exp(-1e-5), p * np.exp(1e-5)], link=link)
        logs = (np.log(w[1, first:]) - np.log(w[0, first:])) / 2e-5
        np.testing.assert_allclose(s[label], logs, rtol=0, atol=1e-9, err_msg=label)
    assert s.values.shape == (chain.ndof - first, len(parameters_of(chain)) - 1)
    assert s.parameters[-1] == "g" and (s.parameters[-2] == "m_0") == (chain.pivot == "cart")
    assert "m_1" in repr(s) and "<table>" in s._repr_html_()


def test_sensitivity_plot():
    import matplotlib

    matplotlib.use("Agg")
    ax = sweep.sensitivity(DIFFERENCE_CHAINS[2]).plot()
    assert [t.get_text() for t in ax.get_xticklabels()][-2:] == ["$k_{r3}$", "$g$"]
    matplotlib.pyplot.close(ax.figure)


# ---------------------------------------------------------------------------------------------- veering
def test_veering_pair_gives_the_one_sided_derivatives():
    """A bob of 1e-20 kg below a 1 kg one, both on 1 m links: omega_1, omega_2 within 1e-10 (relative).

    The projected-cluster derivatives in l_1 are the slopes of the two branches through the veering
    (one follows l_1, one does not), sorted ascending for an increasing l_1, reversed for a decreasing one;
    second-order one-sided differences over steps of 1e-3 (far wider than the veering) agree to 1e-5.
    """
    chain = pp.Chain.fixed([1.0, 1e-20], [1.0, 1.0])
    omega = pp.natural_frequencies(chain)
    assert 0 < (omega[1] - omega[0]) / omega[1] < CLUSTER_RTOL
    found = sweep.derivative(chain, "length", link=1)
    np.testing.assert_allclose(found, [-omega[0] / 2, 0.0], atol=1e-12)
    h = 1e-3
    w = sweep.vary(chain, "length", [1 - 2 * h, 1 - h, 1.0, 1 + h, 1 + 2 * h], link=1)
    right = (-3 * w[2] + 4 * w[3] - w[4]) / (2 * h)
    left = (3 * w[2] - 4 * w[1] + w[0]) / (2 * h)
    np.testing.assert_allclose(right, found, rtol=0, atol=1e-5)
    np.testing.assert_allclose(left, found[::-1], rtol=0, atol=1e-5)


@pytest.mark.parametrize("gap", [5e-9, 2e-8])
def test_frequencies_closer_than_1e_8_are_one_cluster(gap):
    """The documented cluster width is 1e-8 (``CLUSTER_RTOL``), on either side of which the derivative means two
    different things.  A bob of ``gap**2`` kg below a 1 kg one, both on 1 m links, veers with relative gap ``gap``.

    Inside (5e-9): one cluster, the projected problem's one-sided slopes, ``-omega / 2`` (the branch that follows
    ``l_1``) and 0, sorted.  Outside (2e-8): two simple eigenvalues, each differentiable, at the veering's centre
    both ``~ -omega / 4``: against central differences of 40-digit mpmath frequencies with the exact step
    ``2**-40`` (truncation ``(h / width)^2 ~ 1e-7`` of the veering's width ``~4e-8``); tolerance 1e-6 relative,
    above the modes' own error ``eps / gap ~ 1e-8`` (Davis-Kahan).
    """
    chain = pp.Chain.fixed([1.0, gap**2], [1.0, 1.0])
    omega = pp.natural_frequencies(chain)
    assert (omega[1] - omega[0]) / omega[1] == pytest.approx(gap, rel=1e-3)
    found = sweep.derivative(chain, "length", link=1)
    if gap < 1e-8:  # the slopes at the crossing, whose frequency is defined to the cluster's width
        np.testing.assert_allclose(found, [-omega.mean() / 2, 0.0], rtol=0, atol=gap * omega[1])
        return
    h = 2.0**-40
    plus, minus = (reference_frequencies(chain_at(chain, "length", 1 + s * h, 1), [0, 1], digits=40) for s in (1, -1))
    central = np.array([float((a - b) / (2 * h)) for a, b in zip(plus, minus, strict=True)])
    np.testing.assert_allclose(found, central, rtol=1e-6)
    np.testing.assert_allclose(found, -omega / 4, rtol=1e-3)  # the centre: each branch half the slope


# ---------------------------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: sweep.derivative(pp.Chain.uniform(2, "fixed"), "mas", link=1), "parameter must be one of"),
        (lambda: sweep.derivative(pp.Chain.uniform(2, "fixed"), "mass"), "link is required for parameter='mass'"),
        (lambda: sweep.derivative(pp.Chain.uniform(2, "fixed"), "mass", link=3), "link must be a link number in 1..2"),
        (lambda: sweep.derivative(pp.Chain.uniform(2, "fixed"), "g", link=1), "link applies only to per-link"),
        (lambda: sweep.derivative(pp.Chain.uniform(2, "fixed"), "stiffness", link=1), "only to pivot='tilt'"),
        (lambda: sweep.derivative(pp.Chain.uniform(2, "tilt"), "cart_mass"), "only to pivot='cart'"),
        (lambda: sweep.sensitivity(pp.Chain.uniform(2, "fixed"))["k_r1"], "parameter must be one of"),
    ],
)
def test_bad_input_names_the_argument(call, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        call()


def test_derivative_in_hz_is_the_derivative_of_f():
    chain = pp.Chain.uniform(3, "tilt")
    h = 1e-6
    f = pp.sweep.vary(chain, "length", [1 - h, 1 + h], link=2, unit="Hz")
    np.testing.assert_allclose(pp.sweep.derivative(chain, "length", link=2, unit="Hz"), (f[1] - f[0]) / (2 * h),
                               rtol=1e-7)
    with pytest.raises(ValueError, match=r"unit must be one of \('rad/s', 'Hz'\), got 'rpm'"):
        pp.sweep.derivative(chain, "g", unit="rpm")
