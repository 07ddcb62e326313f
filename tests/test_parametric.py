"""The vertically driven pivot (pendpaper.parametric): Floquet multipliers against Mathieu's equation, Kapitza's and
Acheson's thresholds, first-order tongue widths, Hill's method; the nonlinear chain with ``lift=``."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.special import mathieu_a, mathieu_b

import pendpaper as pp
from pendpaper import parametric
from pendpaper.parametric._window import STABILITY_TOL

G = pp.Chain.uniform(1, "fixed").g
PENDULUM = pp.Chain.fixed([1.0], [1.0])


def mathieu_threshold(chain: pp.Chain, a: float) -> float:
    """The upright window's lower end of a chain without hinges: every mode's Mathieu threshold (a_0), the largest."""
    w = pp.natural_frequencies(chain)
    w = w[w > 0]
    return float(max(2 * w / np.sqrt(-mathieu_a(0, 2 * a * w**2 / chain.g))))


@pytest.mark.parametrize("ratio", [0.05, 0.01])
def test_kapitza_threshold_is_mathieus_and_tends_to_sqrt_2gl_over_a(ratio):
    low, high = parametric.upright_window(PENDULUM, ratio)
    assert high == np.inf
    assert low == pytest.approx(mathieu_threshold(PENDULUM, ratio), rel=1e-8)
    excess = low / (np.sqrt(2 * G) / ratio) - 1  # -a_0(q) = q^2/2 - 7 q^4/128 + O(q^6), q = 2 a / l
    assert abs(excess - 7 / 32 * ratio**2) < 2 * ratio**4


@pytest.mark.parametrize("chain", [pp.Chain.uniform(2, "fixed"), pp.Chain.uniform(3, "fixed"),
                                   pp.Chain.fixed([1.0, 2.5], [0.4, 1.3]), pp.Chain.uniform(2, "cart")],
                         ids=["double", "triple", "unequal", "cart"])
def test_without_hinges_the_window_is_every_modes_mathieu_window(chain):
    """The drive multiplies the stiffness itself: the modes decouple into Mathieu equations (Acheson's theorem)."""
    w = pp.natural_frequencies(chain)
    w = w[w > 0]
    q_limit = brentq(lambda q: mathieu_b(1, q), 0.5, 1.5)  # b_1(q) = 0: the highest mode pumped at any frequency
    limit = q_limit / 2 * chain.g / w[-1] ** 2
    assert q_limit / 2 == pytest.approx(0.454, abs=5e-4)  # Acheson's 0.450, from the truncated series of b_1
    for a in (0.3 * limit, 0.9 * limit):
        low, high = parametric.upright_window(chain, a)
        assert high == np.inf and low == pytest.approx(mathieu_threshold(chain, a), rel=1e-8)
    a = 1.05 * limit  # the highest mode's b_1 boundary closes the window from above, or shuts it
    low, high = parametric.upright_window(chain, a)
    beyond = [2 * wk / np.sqrt(-mathieu_b(1, 2 * a * wk**2 / chain.g)) for wk in w
              if mathieu_b(1, 2 * a * wk**2 / chain.g) < 0]
    if min(beyond) > mathieu_threshold(chain, a):
        assert (low, high) == pytest.approx((mathieu_threshold(chain, a), min(beyond)), rel=1e-8)
    else:
        assert np.isnan([low, high]).all()


def test_hanging_principal_tongue_boundaries_are_mathieus_a1_and_b1():
    a = 0.05  # q = 2 a / l; the tongue at Omega = 2 omega: delta = 4 g / (l Omega^2) between b_1(q) and a_1(q)
    q = 2 * a
    edges = [2 * np.sqrt(G) / np.sqrt(mathieu_a(1, q)), 2 * np.sqrt(G) / np.sqrt(mathieu_b(1, q))]
    just = np.array([edges[0] * (1 - 1e-6), edges[0] * (1 + 1e-6), edges[1] * (1 - 1e-6), edges[1] * (1 + 1e-6)])
    radius = np.abs(parametric.multipliers(PENDULUM, a, just)).max(axis=-1)
    assert list(radius <= 1 + STABILITY_TOL) == [True, False, False, True]


@pytest.mark.parametrize(("chain", "upright"), [(pp.Chain.uniform(3, "tilt"), False),
                                                (pp.Chain.uniform(3, "tilt"), True),
                                                (pp.Chain.uniform(2, "cart"), False)])
def test_hill_and_the_half_period_map_agree_to_1e_8(chain, upright):
    a, omega = np.array([0.02, 0.12, 0.2]), np.array([9.0, 25.0, 47.0])
    by_map = np.abs(parametric.multipliers(chain, a, omega, upright=upright)).max(axis=-1)
    by_hill = np.abs(parametric.multipliers(chain, a, omega, upright=upright, method="hill")).max(axis=-1)
    np.testing.assert_allclose(by_map, by_hill, rtol=1e-8)


@pytest.mark.parametrize("chain", [pp.Chain.uniform(3, "tilt"), pp.Chain.uniform(2, "cart")], ids=["tilt", "cart"])
def test_without_drive_the_multipliers_are_the_natural_frequencies_over_a_period(chain):
    """At a vanishing amplitude ``lambda = exp(+-i omega_k T)``: the hanging chain's modes (the cart eliminated)."""
    omega = 17.3
    lam = parametric.multipliers(chain, 1e-12, omega)
    w = pp.natural_frequencies(chain)
    w = w[w > 0]
    expected = np.exp(1j * np.concatenate((w, -w)) * 2 * np.pi / omega)
    assert np.allclose(np.abs(lam), 1, atol=1e-10)
    near = np.abs(lam[:, None] - expected[None, :])  # each one the other's nearest (conjugates share a real part,
    assert near.min(axis=0).max() < 1e-9 and near.min(axis=1).max() < 1e-9  # so no sort pairs them reliably)


def test_multipliers_come_in_reciprocal_pairs_and_broadcast():
    lam = parametric.multipliers(pp.Chain.uniform(3, "tilt"), [[0.05], [0.2]], [8.0, 30.0, 90.0], upright=True)
    assert lam.shape == (2, 3, 6)
    modulus = np.sort(np.abs(lam), axis=-1)
    np.testing.assert_allclose(modulus * modulus[..., ::-1], 1.0, rtol=1e-9)


def edge(chain, a, lo, hi, stable_at_lo):
    """A stability boundary between ``lo`` and ``hi`` (rad/s) by bisection on the multipliers."""
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        ok = np.abs(parametric.multipliers(chain, a, mid)).max() <= 1 + STABILITY_TOL
        lo, hi = (mid, hi) if ok == stable_at_lo else (lo, mid)
    return 0.5 * (lo + hi)


@pytest.mark.slow
@pytest.mark.parametrize(("chain", "label"), [(pp.Chain.uniform(2, "fixed"), "2ω1"),
                                              (pp.Chain.uniform(3, "tilt"), "ω2+ω3")])
def test_tongue_widths_are_first_order_perturbation_theorys(chain, label):
    """Delta Omega = (a Omega_0^2 / g) |B_ij| / sqrt(omega_i omega_j), to O(a) relative (here a omega_max^2 / g)."""
    a = 1e-3
    (tongue,) = [t for t in parametric.chart(chain, [a], [1.0]).tongues() if t.label == label]
    half = tongue.width(a)
    inside = tongue.centre
    assert np.abs(parametric.multipliers(chain, a, inside)).max() > 1 + STABILITY_TOL
    left = edge(chain, a, inside - 3 * half, inside, True)
    right = edge(chain, a, inside, inside + 3 * half, False)
    bound = 2 * a * pp.natural_frequencies(chain)[-1] ** 2 / chain.g
    assert (right - left) / tongue.width(a) == pytest.approx(1, abs=bound)


def test_no_tongue_at_a_difference_frequency_and_none_between_modes_without_hinges():
    tilt = pp.Chain.uniform(3, "tilt")
    w = pp.natural_frequencies(tilt)
    line = np.linspace(0.97, 1.03, 61) * (w[2] - w[0])
    assert np.all(np.abs(parametric.multipliers(tilt, 0.01, line)).max(axis=-1) <= 1 + STABILITY_TOL)
    labels = [t.label for t in parametric.chart(pp.Chain.uniform(3, "fixed"), [0.01], [1.0]).tongues()]
    assert labels == ["2ω1", "2ω2", "2ω3"]
    assert [t.label for t in parametric.chart(tilt, [0.01], [1.0]).tongues()] == [
        "2ω1", "ω1+ω2", "2ω2", "ω1+ω3", "ω2+ω3", "2ω3"]


def test_stiff_hinges_hold_the_chain_up_without_drive():
    """Statically stable upright: a slow drive changes nothing; the window's band reaches to infinity from below
    the principal tongue of the upright chain's highest mode."""
    stiff = pp.Chain.uniform(2, "tilt", stiffness=100.0)
    upright = np.sqrt(np.linalg.eigvals(np.linalg.solve(stiff.mass_matrix(), stiff.stiffness_matrix()
                                                        - 2 * np.diag(stiff.g * stiff.lengths * stiff.hanging_mass))))
    assert np.all(upright.imag == 0)
    assert np.abs(parametric.multipliers(stiff, 0.01, 0.05 * upright.real.min(), upright=True)).max() <= 1 + 1e-7
    low, high = parametric.upright_window(stiff, 0.01)
    assert high == np.inf and 0 <= low < 2.5 * upright.real.max()


def test_window_in_hz_and_no_window():
    rad = parametric.upright_window(PENDULUM, 0.05)
    hz = parametric.upright_window(PENDULUM, 0.05, unit="Hz")
    assert hz[0] == pytest.approx(rad[0] / (2 * np.pi), rel=1e-12)
    assert np.isnan(parametric.upright_window(pp.Chain.uniform(3, "fixed"), 0.5)).all()


def test_chart_csv_reads_back_and_plot_draws(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    c = parametric.chart(PENDULUM, [0.02, 0.1], [6.0, 6.26, 9.0], unit="rad/s")
    rows = np.loadtxt(c.to_csv().splitlines(), delimiter=",", comments="#", skiprows=3)
    np.testing.assert_array_equal(rows[:, 3].reshape(2, 3), c.radius)
    assert rows[:, 4].tolist() == c.stable.ravel().astype(float).tolist()
    assert c.plot().get_xlabel().endswith("(rad/s)")
    up = parametric.chart(PENDULUM, [0.01, 0.1], [50.0, 500.0], upright=True)
    assert up.tongues() == () and up.plot().get_legend() is not None


@pytest.mark.parametrize(("call", "error", "match"), [
    (lambda: parametric.multipliers("chain", 0.1, 1.0), TypeError, r"chain must be a pendpaper\.Chain, got 'chain'"),
    (lambda: parametric.multipliers(PENDULUM, -0.1, 1.0), ValueError, r"amplitude must be positive .* got -0\.1"),
    (lambda: parametric.multipliers(PENDULUM, 0.1, [1.0, np.nan]), ValueError, r"frequency must be positive"),
    (lambda: parametric.multipliers(PENDULUM, "a", 1.0), TypeError, r"amplitude must be real numbers, got 'a'"),
    (lambda: parametric.chart(PENDULUM, [0.1], [True]), TypeError, r"frequencies must be real numbers, got \[True\]"),
    (lambda: parametric.multipliers(PENDULUM, 0.1, 1.0, method="rk4"), ValueError, r"method must be one of"),
    (lambda: parametric.multipliers(PENDULUM, 0.1, 1.0, unit="rpm"), ValueError, r"unit must be one of"),
    (lambda: parametric.upright_window(PENDULUM, "big"), TypeError, r"amplitude must be a real number, got 'big'"),
    (lambda: parametric.chart(PENDULUM, [[0.1]], [1.0]), ValueError, r"must be one-dimensional"),
    (lambda: parametric.chart(PENDULUM, [0.1], [1.0]).tongues(order=0), ValueError, r"order must be an integer"),
])
def test_bad_arguments_name_the_argument_and_the_value(call, error, match):
    with pytest.raises(error, match=match):
        call()


# ---------------------------------------------------------------------------- the nonlinear chain, lift=
def kapitza_run(factor: float, t_end: float = 3.0):
    a = 0.05
    omega = factor * parametric.upright_window(PENDULUM, a)[0]
    return pp.nonlinear.simulate(PENDULUM, [np.pi - 0.1], t_end=t_end, samples=301,
                                 lift=lambda t: -a * omega**2 * np.cos(omega * t), rtol=1e-9, atol=1e-10)


def test_the_nonlinear_pendulum_stands_inside_the_window_and_falls_outside():
    assert np.abs(np.pi - kapitza_run(1.3).q[:, 0]).max() < 0.2
    assert np.abs(np.pi - kapitza_run(0.8).q[:, 0]).max() > np.pi / 2


def test_lift_enters_as_gravity_scaled_by_one_plus_lift_over_g():
    """A constant lift is a change of g: the motion is the one of the same chain under g + lift."""
    chain = pp.Chain.uniform(2, "tilt")
    lifted = pp.nonlinear.simulate(chain, [0.3, -0.2], t_end=2.0, samples=51, lift=lambda t: 3.0)
    heavier = pp.nonlinear.simulate(chain.replace(g=chain.g + 3.0), [0.3, -0.2], t_end=2.0, samples=51)
    np.testing.assert_allclose(lifted.q, heavier.q, atol=1e-9)


def test_lift_zero_and_force_zero_change_nothing():
    cart = pp.Chain.uniform(2, "cart")
    plain = pp.nonlinear.simulate(cart, [0.0, 0.2, 0.1], t_end=1.0, samples=11)
    same = pp.nonlinear.simulate(cart, [0.0, 0.2, 0.1], t_end=1.0, samples=11, lift=lambda t: 0.0,
                                 force=lambda t, y: 0.0)
    np.testing.assert_array_equal(plain.y, same.y)


def test_a_force_on_the_cart_is_the_rate_of_the_horizontal_momentum():
    cart = pp.Chain.uniform(2, "cart")
    run = pp.nonlinear.simulate(cart, [0.0, 0.2, 0.1], t_end=1.0, samples=11, force=lambda t, y: 2.5)
    from pendpaper.nonlinear import mass_matrix_at

    momentum = np.einsum("sj,sj->s", mass_matrix_at(cart, run.q)[:, 0, :], run.qdot)
    np.testing.assert_allclose(momentum, 2.5 * run.t, atol=1e-9)


@pytest.mark.parametrize(("kwargs", "error", "match"), [
    ({"lift": 3.0}, TypeError, r"lift \(the pivot's vertical acceleration .*\) must be a function of time or None"),
    ({"force": 1.0}, TypeError, r"force \(on the cart, N\) must be a function force\(t, y\) or None, got 1\.0"),
    ({"force": lambda t, y: 1.0}, ValueError, r"force \(on the cart\) applies only to pivot='cart', got pivot='fixed'"),
])
def test_bad_lift_and_force(kwargs, error, match):
    with pytest.raises(error, match=match):
        pp.nonlinear.simulate(PENDULUM, [0.1], t_end=1.0, **kwargs)
