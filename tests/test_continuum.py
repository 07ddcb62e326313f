"""The uniform chain's continuum limit: the hanging chain (Bessel J0) and its 1/N convergence."""

import numpy as np
import pytest
from scipy.special import j0, j1, jn_zeros

import pendpaper as pp
from pendpaper.continuum import (
    convergence,
    hanging_chain_frequencies,
    hanging_chain_roots,
    hanging_chain_shape,
    uniform_chain,
)
from pendpaper.model import horizontal_displacements

COUNTS = [100, 200, 400, 800, 1600]


def test_hanging_chain_frequencies_are_bessel_zeros():
    w = hanging_chain_frequencies(5, 2.0, g=9.81)
    assert np.allclose(w, jn_zeros(0, 5) / 2 * np.sqrt(9.81 / 2.0), rtol=1e-14)
    assert w[0] == pytest.approx(2.404825557695773 / 2 * np.sqrt(9.81 / 2.0))
    assert np.allclose(hanging_chain_frequencies(5, 8.0), w / 2)  # omega ~ L^(-1/2)


@pytest.mark.parametrize("mu", [0.01, 0.3, 1.0, 5.0, 100.0])
def test_cart_roots_solve_the_top_condition_between_the_zeros(mu):
    z = hanging_chain_roots(6, mu)
    assert np.allclose(mu * z / 2 * j0(z) + j1(z), 0.0, atol=1e-12)
    assert np.all(jn_zeros(0, 6) < z) and np.all(z < jn_zeros(1, 6))


def test_cart_roots_tend_to_free_and_fixed_tops():
    assert np.allclose(hanging_chain_roots(4, 1e-9), jn_zeros(1, 4), rtol=1e-8)  # weightless cart: free top
    assert np.allclose(hanging_chain_roots(4, 1e9), jn_zeros(0, 4), rtol=1e-8)  # infinitely heavy: fixed top


def test_fixed_chain_converges_at_order_one_with_error_minus_one_over_4n():
    c = convergence(COUNTS, k=5)
    assert np.all(np.abs(c.order - 1) < 0.1), c.order
    assert np.all(c.errors < 0)  # the discrete chain is slower: its mass sits half a link lower
    assert np.allclose(COUNTS[-1] * c.errors[-1], -0.25, atol=0.005)


def test_cart_chain_converges_to_the_cart_bessel_condition():
    c = convergence(COUNTS, k=5, cart_mass=1.0, total_mass=2.0)
    assert np.allclose(c.limit, hanging_chain_frequencies(5, 1.0, cart_ratio=0.5))
    assert np.all(np.abs(c.order - 1) < 0.1), c.order
    assert np.all(np.abs(c.errors[-1]) < 1e-3)


def shape_error(n, k=3):
    """Largest difference between the discrete modes (scaled to 1 at the bottom bob) and J0."""
    chain = uniform_chain(n, 1.0, 1.0)
    u = horizontal_displacements(chain, pp.modes(chain, k=k).shapes)
    height = 1.0 - np.arange(1, n + 1) / n  # bob i hangs i links below the pivot
    limit = np.column_stack([hanging_chain_shape(height, w) for w in hanging_chain_frequencies(k, 1.0)])
    return np.abs(u / u[-1] - limit).max(axis=0)


def test_discrete_mode_shapes_approach_j0():
    coarse, fine = shape_error(200), shape_error(400)
    assert np.all(fine < 0.012), fine
    assert np.all(fine < 0.55 * coarse)  # first order: halved as N doubles
    assert hanging_chain_shape(1.0, hanging_chain_frequencies(1, 1.0)[0]) == pytest.approx(0.0, abs=1e-15)


def test_uniform_chain_has_the_totals():
    c = uniform_chain(7, 3.5, 14.0, "cart", cart_mass=2.0)
    assert c.n == 7 and c.total_length == pytest.approx(3.5) and c.total_mass == pytest.approx(14.0)
    assert c.cart_mass == 2.0 and np.allclose(c.masses, 2.0) and np.allclose(c.lengths, 0.5)


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: uniform_chain(0, 1.0, 1.0), "n must be an integer >= 1, got 0"),
        (lambda: uniform_chain(3, -1.0, 1.0), "total_length must be > 0, got -1.0"),
        (lambda: uniform_chain(3, 1.0, 1.0, "cart"), "cart_mass is required"),
        (lambda: uniform_chain(3, 1.0, 1.0, cart_mass=1.0), "cart_mass applies only"),
        (lambda: uniform_chain(3, 1.0, 1.0, "tilt"), r"pivot must be one of \('fixed', 'cart'\), got 'tilt'"),
        (lambda: hanging_chain_frequencies(0, 1.0), "k must be an integer >= 1, got 0"),
        (lambda: hanging_chain_roots(2, 0.0), "cart_ratio must be > 0, got 0.0"),
        (lambda: hanging_chain_shape([-0.1], 1.0), "height must be finite and >= 0"),
        (lambda: convergence([10, 20], k=5), "at least two different N >= fit_from = 100"),
        (lambda: convergence([3, 200, 400], k=5), "counts must each be >= k = 5"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
