"""dqds stopped early (pendpaper.dqds) and the sliced full spectrum built on it (pendpaper.modal.spectrum)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import pendpaper as pp
import pendpaper.dqds
from pendpaper._lapack import bidiagonal_singular_values, tridiagonal_count_below, tridiagonal_eigenvalues
from pendpaper.dqds import lowest_eigenvalues, lowest_singular_values
from pendpaper.modal import (
    LANCZOS_MIN_LINKS,
    SLICE,
    SLICED_MIN_LINKS,
    _hinged_eigenvalues,
    _sliced_spectrum,
    spectrum,
    spectrum_cut,
)
from pendpaper.positions import ChainArrays, bidiagonal, hinged_band, link_gram
from pendpaper.reference import reference_frequencies

EPS = np.finfo(float).eps


def random_bidiagonal(size, seed):
    """Entries over 12 decades; some negligible off-diagonals (the array splits) and zeros (singular, decoupled)."""
    rng = np.random.default_rng(seed)
    d, f = np.exp(rng.uniform(-14, 14, size)), np.exp(rng.uniform(-14, 14, size - 1))
    if size > 4 and seed % 3 == 0:
        f[rng.integers(0, size - 1, 2)] *= 1e-40
    if seed % 5 == 0:
        d[rng.integers(0, size)] = 0.0
    if size > 2 and seed % 7 == 0:
        f[rng.integers(0, size - 1)] = 0.0
    return d, f


@settings(max_examples=150, deadline=None)
@given(size=st.integers(1, 120), seed=st.integers(0, 2**32 - 1))
def test_all_singular_values_match_lapack_dlasq1(size, seed):
    d, f = random_bidiagonal(size, seed)
    got = lowest_singular_values(d, f)
    expected = bidiagonal_singular_values(d[None], f[None])[0]
    assert got.shape == (size,) and np.all(np.diff(got) >= 0)
    # both to high relative accuracy: a few ulps per row apart (zeros exactly)
    np.testing.assert_allclose(got, expected, rtol=8 * size * EPS, atol=0)


@settings(max_examples=100, deadline=None)
@given(size=st.integers(2, 120), seed=st.integers(0, 2**32 - 1), data=st.data())
def test_stopping_early_returns_exactly_the_smallest_of_the_full_run(size, seed, data):
    """The steps before the stop are those of the full run, so the values are identical, not just close."""
    d, f = random_bidiagonal(size, seed)
    full = lowest_singular_values(d, f)
    count = data.draw(st.integers(1, size))
    np.testing.assert_array_equal(lowest_singular_values(d, f, count=count), full[:count])
    cut = data.draw(st.sampled_from(list(np.unique(full[full > 0])) or [1.0]))
    np.testing.assert_array_equal(lowest_singular_values(d, f, below=cut), full[full < cut])


def test_closed_form_string_at_high_relative_accuracy():
    """All-ones bidiagonal: sigma_j = 2 sin((2j - 1) pi / (2 (2n + 1))), down to 1.6e-3 of the largest."""
    n = 2000
    j = np.arange(1, 11)
    exact = 2 * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))
    got = lowest_singular_values(np.ones(n), np.ones(n - 1), count=10)
    assert np.max(np.abs(got - exact) / exact) < 4 * n * EPS  # dqds: O(n eps), relative, whatever the magnitude


@pytest.mark.parametrize("scale", [1.0, 1e200, 1e-200])
def test_scaling_keeps_extreme_magnitudes(scale):
    """Squared, these entries would overflow or underflow; scaled by a power of two first, none is lost."""
    d, f = np.array([3e100, 1e-100, 2.0]) * scale, np.array([1e90, 5e-101]) * scale
    expected = bidiagonal_singular_values(d[None], f[None])[0]
    assert expected[0] > 0
    np.testing.assert_allclose(lowest_singular_values(d, f), expected, rtol=1e-14)
    np.testing.assert_allclose(lowest_singular_values(d, f, count=1), expected[:1], rtol=1e-14)


@pytest.mark.parametrize(("q", "e", "kwargs", "message"), [
    ([1.0, 2.0], [1.0, 1.0], {}, "shapes"),
    ([], [], {}, "shapes"),
    ([1.0, -2.0], [1.0], {}, "q must hold finite non-negative"),
    ([1.0, 2.0], [np.nan], {}, "e must hold finite non-negative"),
    ([1.0, 2.0], [np.inf], {}, "e must hold finite non-negative"),
    ([1.0, 2.0], [1.0], {"count": 0}, "count must be in 1..2, got 0"),
    ([1.0, 2.0], [1.0], {"count": 3}, "count must be in 1..2, got 3"),
    ([1.0, 2.0], [1.0], {"count": 1.5}, "count must be in 1..2, got 1.5"),
    ([1.0, 2.0], [1.0], {"below": 0.0}, "below must be positive, got 0.0"),
    ([1.0, 2.0], [1.0], {"below": np.nan}, "below must be positive, got nan"),
])
def test_bad_input_is_named(q, e, kwargs, message):
    with pytest.raises(ValueError, match=message):
        lowest_eigenvalues(q, e, **kwargs)


def test_tridiagonal_helpers_against_numpy():
    rng = np.random.default_rng(1)
    d, e = rng.uniform(1, 3, 60), rng.uniform(-1, 1, 59)
    exact = np.linalg.eigvalsh(np.diag(d) + np.diag(e, 1) + np.diag(e, -1))
    np.testing.assert_allclose(tridiagonal_eigenvalues(d, e), exact, rtol=0, atol=1e-13)
    for value in (0.3, 1.0, 2.2, 3.5, 9.0):
        assert tridiagonal_count_below(d, e, value) == np.count_nonzero(exact < value)


# ---------------------------------------------------------------------------------------------- sliced spectrum
def random_chain(pivot, n, seed, spread):
    rng = np.random.default_rng(seed)
    m, lengths = np.exp(rng.uniform(-spread, spread, (2, n)))
    return pp.Chain.fixed(m, lengths) if pivot == "fixed" else pp.Chain.cart(m, lengths, cart_mass=2.0)


@pytest.mark.parametrize("pivot", ["fixed", "cart"])
@pytest.mark.parametrize(("n", "spread"),
                         [(SLICED_MIN_LINKS, 0.0), (SLICED_MIN_LINKS + 177, 0.1), (1500, 0.0), (1000, 2.3)])
def test_sliced_spectrum_agrees_with_dqds_throughout(pivot, n, spread):
    """Uniform or mildly graded chains are sliced; a wide random spread is left to dqds alone."""
    chain = pp.Chain.uniform(n, pivot) if spread == 0 else random_chain(pivot, n, n, spread)
    arrays = ChainArrays.from_chain(chain)
    sliced = _sliced_spectrum(arrays)
    assert (sliced is None) == (spread > 1)
    omega = spectrum(arrays)[0]
    expected = bidiagonal_singular_values(*bidiagonal(arrays))[0]
    rigid = int(pivot == "cart")
    assert (omega[0] == expected[0] == 0.0) if rigid else (omega[0] > 0)
    # below the cut dqds (O(n eps) apart from dlasq1's own dqds); above it dsterf: eps / SLICE relative to omega^2
    rel = np.abs(omega[rigid:] - expected[rigid:]) / expected[rigid:]
    assert rel.max() < max(EPS / SLICE, 4 * n * EPS)
    if sliced is not None:
        gram_d, gram_e = (a[0] for a in link_gram(arrays))
        assert 0 < np.count_nonzero(omega[rigid:] ** 2 < spectrum_cut(gram_d, gram_e))


@pytest.mark.parametrize("pivot", ["fixed", "cart"])
def test_sliced_spectrum_against_mpmath_on_both_sides_of_the_cut(pivot):
    chain = pp.Chain.uniform(SLICED_MIN_LINKS, pivot)
    arrays = ChainArrays.from_chain(chain)
    assert _sliced_spectrum(arrays) is not None
    assert _sliced_spectrum(ChainArrays.from_chain(pp.Chain.uniform(SLICED_MIN_LINKS - 1, pivot))) is None
    omega = pp.natural_frequencies(chain)
    gram_d, gram_e = (a[0] for a in link_gram(arrays))
    cut = np.sqrt(spectrum_cut(gram_d, gram_e))
    first_above = int(np.searchsorted(omega, cut))
    rigid = int(pivot == "cart")
    picks = [rigid, rigid + 1, first_above - 1, first_above, first_above + 1, chain.ndof - 1]
    ref = reference_frequencies(chain, picks, digits=25)
    err = [float(abs(omega[i] - r) / r) for i, r in zip(picks, ref, strict=True)]
    assert max(err) < EPS / SLICE, err


def test_long_tilt_chain_lowest_modes_from_lanczos_beside_the_banded_solver():
    """Each mode from the solver with the smaller error bound: at most eps omega_max / omega_1 relative to omega^2."""
    chain = pp.Chain.uniform(LANCZOS_MIN_LINKS, "tilt")
    arrays = ChainArrays.from_chain(chain)
    assert _sliced_spectrum(ChainArrays.from_chain(pp.Chain.uniform(LANCZOS_MIN_LINKS - 1, "tilt"))) is None
    omega = spectrum(arrays)[0]
    banded = np.sqrt(_hinged_eigenvalues(hinged_band(arrays)))[0]
    np.testing.assert_array_equal(omega, pp.natural_frequencies(chain))
    np.testing.assert_array_equal(omega[32:], banded[32:])  # above the Lanczos modes, the banded values
    picks = [0, 1, 2, 31, 32, chain.n - 1]
    ref = [float(r) for r in reference_frequencies(chain, picks, digits=25)]
    err = np.array([abs(omega[i] - r) / r for i, r in zip(picks, ref, strict=True)])
    banded_err = np.array([abs(banded[i] - r) / r for i, r in zip(picks, ref, strict=True)])
    assert err.max() < EPS * omega[-1] / omega[0]
    assert err[0] < banded_err[0] / 100  # the lowest mode, where the banded solver is weakest


@pytest.fixture
def dqds_steps(monkeypatch):
    """A list that grows by one at every dqds step (LAPACK ``dlasq3`` call)."""
    steps = []
    real = pendpaper.dqds.DLASQ3

    def counted(*args):
        steps.append(1)
        real(*args)

    monkeypatch.setattr(pendpaper.dqds, "DLASQ3", counted)
    return steps


@pytest.mark.parametrize("n", [10**4, 10**5])
def test_the_k_lowest_take_a_number_of_steps_independent_of_n(dqds_steps, n):
    """Each dqds step is one O(n) sweep; the five lowest need a few dozen of them at any length."""
    omega = pp.natural_frequencies(pp.Chain.uniform(n, "fixed"), k=5)
    assert np.all(np.diff(omega) > 0)
    assert 5 <= len(dqds_steps) <= 60


def test_a_zero_coupling_splits_the_array_and_still_stops_early(dqds_steps):
    """Two decoupled blocks, the array reversed (its last q the larger): the smallest come from the lower block."""
    d = np.r_[np.full(200, 1e-3), np.linspace(5.0, 9.0, 200)]
    f = np.r_[np.full(199, 1e-3), 0.0, np.full(199, 1.0)]
    full = lowest_singular_values(d, f)
    all_steps = len(dqds_steps)
    np.testing.assert_allclose(full, bidiagonal_singular_values(d[None], f[None])[0], rtol=1e-13)
    dqds_steps.clear()
    np.testing.assert_array_equal(lowest_singular_values(d, f, count=3), full[:3])
    assert len(dqds_steps) < all_steps / 10
