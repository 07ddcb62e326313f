"""dqds stopped early (pendpaper._linalg.dqds); the full spectrum sliced in one pass (pendpaper.batch_frequencies)."""

from itertools import pairwise, zip_longest

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples

import pendpaper as pp
import pendpaper._linalg.dqds
from pendpaper._linalg.dqds import (
    lowest_eigenvalues,
    lowest_singular_values,
    relative_error_bound,
    sliced_eigenvalues,
    sliced_singular_values,
)
from pendpaper._linalg.lapack import (
    bidiagonal_singular_values,
    error_bound,
    tridiagonal_count_below,
    tridiagonal_eigenvalues,
)
from pendpaper.modal._bidiagonal import SLICE, SLICED_MAX_SHARE, SLICED_MIN_LINKS, spectrum_cut
from pendpaper.modal._forms import bidiagonal
from pendpaper.modal._hinged import FLEXIBLE_MODES, LANCZOS_MIN_LINKS, _tridiagonal_frequencies, tridiagonal_error
from pendpaper.modal._solve import batch_frequencies
from pendpaper.model import ChainArrays
from pendpaper.testing import reference_frequencies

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


def exact_singular_values(d, f, digits=40):
    """The singular values of the bidiagonal ``(d, f)``, ascending, as mpmath numbers: bisection on Sturm counts.

    Each block between zero couplings apart: it has one zero singular value if it has a zero on its diagonal (its
    rank is one short, the couplings being nonzero), and the others are the positive eigenvalues of its Golub-Kahan
    form, the zero-diagonal tridiagonal with off-diagonal ``d_1, f_1, d_2, ...``, found by bisection in the logarithm.
    Sturm counts of that form are relatively robust (Demmel & Kahan 1990), so ``digits`` need not grow with the range
    of the entries; mpmath's exponent does not overflow.
    """
    values = []
    with mpmath.workdps(digits):
        cuts = [0, *(np.flatnonzero(np.asarray(f) == 0) + 1), len(d)]
        for start, stop in pairwise(cuts):
            pairs = zip_longest(d[start:stop], f[start : stop - 1])
            squares = [mpmath.mpf(float(x)) ** 2 for pair in pairs for x in pair if x is not None]

            def count_below(x, squares=squares, size=stop - start):
                pivot, count = -x, 0
                for square in squares:
                    count += pivot < 0
                    pivot = -x - square / (pivot if pivot != 0 else mpmath.mpf(10) ** -10000)
                return count + (pivot < 0) - size

            zeros = int(np.any(np.asarray(d[start:stop]) == 0))
            values += [mpmath.mpf(0)] * zeros
            for i in range(zeros, stop - start):
                low, high = mpmath.log(mpmath.mpf(10) ** -2000), mpmath.log(sum(mpmath.sqrt(s) for s in squares) + 1)
                while high - low > 1e-24:
                    middle = (low + high) / 2
                    low, high = (low, middle) if count_below(mpmath.exp(middle)) > i else (middle, high)
                values.append(mpmath.exp((low + high) / 2))
    return sorted(values)


def relative_errors(got, exact):
    """``|got - exact| / exact`` for each value, as floats; 0 where both are 0, infinite where only ``exact`` is."""
    assert len(got) == len(exact)
    return np.array([float(abs(mpmath.mpf(float(g)) - x) / x) if x else (0.0 if g == 0 else np.inf)
                     for g, x in zip(got, exact, strict=True)])


@settings(max_examples=examples(150), deadline=None)
@given(size=st.integers(1, 120), seed=st.integers(0, 2**32 - 1))
def test_all_singular_values_match_lapack_dlasq1(size, seed):
    d, f = random_bidiagonal(size, seed)
    got = lowest_singular_values(d, f)
    expected = bidiagonal_singular_values(d[None], f[None])[0]
    assert got.shape == (size,) and np.all(np.diff(got) >= 0)
    # both to high relative accuracy, each within dqds' bound (zeros exactly)
    np.testing.assert_allclose(got, expected, rtol=2 * relative_error_bound(size), atol=0)


@settings(max_examples=examples(100), deadline=None)
@given(size=st.integers(2, 120), seed=st.integers(0, 2**32 - 1), data=st.data())
@pytest.mark.slow
def test_stopping_early_returns_exactly_the_smallest_of_the_full_run(size, seed, data):
    """The steps before the stop are those of the full run, so the values are identical, not just close."""
    d, f = random_bidiagonal(size, seed)
    full = lowest_singular_values(d, f)
    count = data.draw(st.integers(1, size))
    np.testing.assert_array_equal(lowest_singular_values(d, f, count=count), full[:count])
    cut = data.draw(st.sampled_from(list(np.unique(full[full > 0])) or [1.0]))
    np.testing.assert_array_equal(lowest_singular_values(d, f, below=cut), full[full < cut])


@pytest.mark.slow
def test_a_zero_diagonal_entry_keeps_its_tiny_coupling():
    """The counterexample hypothesis found (size 54, seed 1680): d_1 = 0 with f_1 = 7e-37 beside d_2 = 8e-4.

    Reversed to the bottom, the zero was deflated at the first step by dlasq3's test of the previous array's e against
    the q above it -- but there was no previous array: the coupling was dropped, and the second smallest singular
    value, about 1.16e-43, came out 2.5e-9 off.  dlasq2's opening dqd sweeps provide that array.  (The entries come
    from NumPy's exp, whose last bit depends on the CPU: they are compared with their own exact singular values.)
    """
    d, f = random_bidiagonal(54, 1680)
    assert d[0] == 0 and 0 < f[0] < 1e-36
    exact = exact_singular_values(d, f)
    assert 1e-44 < exact[1] < 1e-42  # the value that was lost
    got = lowest_singular_values(d, f)
    assert got[0] == 0 and relative_errors(got, exact).max() < relative_error_bound(d.size)  # 3.6 eps measured
    dlasq1 = bidiagonal_singular_values(d[None], f[None])[0]
    np.testing.assert_allclose(got, dlasq1, rtol=2 * relative_error_bound(d.size), atol=0)
    np.testing.assert_array_equal(lowest_singular_values(d, f, count=2), got[:2])


@pytest.mark.parametrize(("d", "f"), [
    pytest.param([0, 1, 2, 3], [1, 1, 1], id="zero-first"),
    pytest.param([1, 2, 3, 0], [1, 1, 1], id="zero-last"),
    pytest.param([1, 0, 0, 3, 4], [1, 1, 1, 1], id="two-zeros-adjacent"),
    pytest.param([0, 2, 3, 0, 4], [1, 1, 1, 1], id="two-zeros-apart"),
    pytest.param([0, 0, 0, 0], [1, 2, 3], id="zero-diagonal"),
    pytest.param([1, 0, 2, 3], [0, 1, 0], id="zeros-both"),
    pytest.param([1, 1, 1, 0], [1, 1e10, 1e-15], id="zero-last-below-a-tiny-coupling"),
    pytest.param([1, 1, 1, 1e-20], [1, 1e10, 1e-15], id="tiny-last-below-a-tiny-coupling"),
    pytest.param([0, 1, 1, 1], [1e-15, 1e10, 1], id="zero-first-above-a-tiny-coupling"),
    pytest.param([0, 1, 1, 0, 1], [1, 1e-200, 1, 0], id="zeros-around-a-tiny-coupling"),
    pytest.param([1, 2, 3, 4, 5], [1, 1e-40, 1, 1e-40], id="negligible-couplings"),
    pytest.param([1e10, 1, 1e-10, 1e-20], [1e-30, 1e-40, 1e-50], id="negligible-couplings-graded"),
    pytest.param([2.3e-39, 1.3e-16, 3.1e-14, 1.3e16, 4.5e-8, 3.6e-42, 6.8e-28, 7.2e-39],
                 [1.3e-42, 2.2e21, 6.5e22, 1.1e-30, 3.2e14, 1.6e17, 1.3e17], id="65-decades-smallest-4e-191"),
    pytest.param([1e300, 2e299, 1e-300, 3e-299], [1e299, 0, 1e-300], id="600-decades-zero-coupling"),
    pytest.param([1e300, 2e299, 1e-300, 3e-299], [1e299, 1e259, 1e-300], id="600-decades-negligible-coupling"),
    pytest.param([1e-300, 3e-299, 1e300, 2e299], [1e-300, 1e259, 1e299], id="600-decades-reversed"),
    pytest.param([1e300, 2e299, 0, 3e-299, 1e-300], [1e299, 1e259, 1e-300, 2e-300], id="600-decades-zero-below"),
    pytest.param([1e300, 1e-300, 1, 1e150], [0, 0, 0], id="600-decades-diagonal"),
    pytest.param(10.0 ** np.arange(300, -301, -100), 10.0 ** np.arange(200, -301, -100), id="600-decades-graded"),
])
def test_hand_made_bidiagonals_against_mpmath(d, f):
    """Zero entries, zero and negligible couplings, entries over 600 decades: each value to a few ulps per row."""
    d, f = np.array(d, dtype=float), np.array(f, dtype=float)
    exact = exact_singular_values(d, f)
    got = lowest_singular_values(d, f)
    assert got.shape == d.shape and np.all(np.diff(got) >= 0)
    assert relative_errors(got, exact).max() < relative_error_bound(d.size)  # zeros exactly zero
    for count in range(1, d.size + 1):
        np.testing.assert_array_equal(lowest_singular_values(d, f, count=count), got[:count])


@settings(max_examples=examples(50), deadline=None)
@given(sizes=st.lists(st.integers(1, 12), min_size=2, max_size=4), seed=st.integers(0, 2**32 - 1), data=st.data())
def test_blocks_too_far_apart_to_share_a_scale_are_solved_apart(sizes, seed, data):
    """Blocks 2^620 apart in scale (one scale serves 2^458) joined by zero couplings: their values merged, exactly."""
    rng = np.random.default_rng(seed)
    shifts = data.draw(st.permutations([-950 + 620 * k for k in range(len(sizes))]))
    blocks = [(np.ldexp(rng.uniform(1, 2, n), s), np.ldexp(rng.uniform(0, 1, n - 1), s))
              for n, s in zip(sizes, shifts, strict=True)]
    d = np.concatenate([block[0] for block in blocks])
    f = np.concatenate([np.r_[block[1], 0.0] for block in blocks])[:-1]
    full = lowest_singular_values(d, f)
    np.testing.assert_array_equal(full, np.sort(np.concatenate([lowest_singular_values(*block) for block in blocks])))
    count = data.draw(st.integers(1, d.size))
    np.testing.assert_array_equal(lowest_singular_values(d, f, count=count), full[:count])
    cut = data.draw(st.sampled_from(list(full)))
    np.testing.assert_array_equal(lowest_singular_values(d, f, below=cut), full[full < cut])


def test_closed_form_string_at_high_relative_accuracy():
    """All-ones bidiagonal: sigma_j = 2 sin((2j - 1) pi / (2 (2n + 1))), down to 1.6e-3 of the largest."""
    n = 2000
    j = np.arange(1, 11)
    exact = 2 * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))
    got = lowest_singular_values(np.ones(n), np.ones(n - 1), count=10)
    assert np.max(np.abs(got - exact) / exact) < relative_error_bound(n)  # relative, whatever the magnitude


@pytest.mark.parametrize("scale", [1.0, 1e200, 1e-200])
def test_scaling_keeps_extreme_magnitudes(scale):
    """Squared, these entries would overflow or underflow; scaled by a power of two first, none is lost."""
    d, f = np.array([3e100, 1e-100, 2.0]) * scale, np.array([1e90, 5e-101]) * scale
    expected = bidiagonal_singular_values(d[None], f[None])[0]
    assert expected[0] > 0
    np.testing.assert_allclose(lowest_singular_values(d, f), expected, rtol=2 * relative_error_bound(3))
    np.testing.assert_allclose(lowest_singular_values(d, f, count=1), expected[:1], rtol=2 * relative_error_bound(3))


@pytest.mark.parametrize(("q", "e", "kwargs", "message"), [
    ([1.0, 2.0], [1.0, 1.0], {}, "shapes"),
    ([], [], {}, "shapes"),
    ([1.0, -2.0], [1.0], {}, "q must hold finite non-negative"),
    ([1.0, 2.0], [np.nan], {}, "e must hold finite non-negative"),
    ([1.0, 2.0], [np.inf], {}, "e must hold finite non-negative"),
    ([1.0, 2.0], [1.0], {"count": 0}, "count must be an integer in 1..2, got 0"),
    ([1.0, 2.0], [1.0], {"count": 3}, "count must be an integer in 1..2, got 3"),
    ([1.0, 2.0], [1.0], {"below": 0.0}, "below must be positive, got 0.0"),
    ([1.0, 2.0], [1.0], {"below": np.nan}, "below must be positive, got nan"),
])
def test_bad_input_is_named(q, e, kwargs, message):
    with pytest.raises(ValueError, match=message):
        lowest_eigenvalues(q, e, **kwargs)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"count": 0}, r"count must be .*1\.\.4, got 0"),
    ({"count": 5}, r"count must be .*1\.\.4, got 5"),
    ({"below": -1.0}, r"below must be .*, got -1\.0"),
    ({"below": np.nan}, r"below must be .*, got nan"),
])
def test_bad_input_is_named_when_blocks_are_solved_apart(kwargs, message):
    """Entries over 600 decades take the path that scales and solves the blocks apart: the same checks."""
    with pytest.raises(ValueError, match=message):
        lowest_singular_values([1e300, 2e299, 1e-300, 3e-299], [1e299, 0, 1e-300], **kwargs)


def test_tridiagonal_helpers_against_numpy():
    rng = np.random.default_rng(1)
    d, e = rng.uniform(1, 3, 60), rng.uniform(-1, 1, 59)
    exact = np.linalg.eigvalsh(np.diag(d) + np.diag(e, 1) + np.diag(e, -1))
    np.testing.assert_allclose(tridiagonal_eigenvalues(d, e), exact, rtol=0, atol=2 * error_bound(60, 5.0))  # ||T|| < 5
    for value in (0.3, 1.0, 2.2, 3.5, 9.0):
        assert tridiagonal_count_below(d, e, value) == np.count_nonzero(exact < value)


# ---------------------------------------------------------------------------------------------- sliced spectrum
def random_chain(pivot, n, seed, spread):
    rng = np.random.default_rng(seed)
    m, lengths = np.exp(rng.uniform(-spread, spread, (2, n)))
    return pp.Chain.fixed(m, lengths) if pivot == "fixed" else pp.Chain.cart(m, lengths, cart_mass=2.0)


@settings(max_examples=examples(60), deadline=None)
@given(size=st.integers(1, 120), seed=st.integers(0, 2**32 - 1), fraction=st.integers(1, 40))
def test_the_sliced_pass_gives_every_eigenvalue_once(size, seed, fraction):
    """dqds up to the cut, dsterf on what it leaves: well below the cut dqds' very values, above within eps G."""
    d, f = random_bidiagonal(size, seed)
    q, e = d**2, f**2
    largest = spectrum_cut(q + np.r_[0.0, e], d[:-1] * f) / SLICE  # Gershgorin's bound G on the eigenvalues
    cut = largest * 2.0**-fraction or 1.0  # (a zero matrix: any cut)
    full = lowest_eigenvalues(q, e)
    got = sliced_eigenvalues(q, e, cut)
    assert got.shape == (size,) and np.all(np.diff(got) >= 0)
    well_below = full < cut / 2  # dsterf's values lie above cut - eps G
    np.testing.assert_array_equal(got[well_below], full[well_below])  # the same dqds steps
    assert np.all(np.abs(got - full) <= error_bound(size, largest) + 2 * relative_error_bound(size) * full)


@pytest.mark.parametrize("pivot", ["fixed", "cart"])
@pytest.mark.parametrize(("n", "spread"),
                         [(SLICED_MIN_LINKS, 0.0), (SLICED_MIN_LINKS + 177, 0.1), (1500, 0.0), (1000, 4.6)])
def test_sliced_spectrum_agrees_with_dqds_throughout(pivot, n, spread):
    """Uniform or mildly graded chains are sliced; a wide random spread (most modes below the cut) left to dqds."""
    chain = pp.Chain.uniform(n, pivot) if spread == 0 else random_chain(pivot, n, n, spread)
    arrays = ChainArrays.from_chain(chain)
    d, e = (a[0] for a in bidiagonal(arrays))
    gram_d, gram_e = d**2 + np.r_[0.0, e**2], d[:-1] * e
    cut = spectrum_cut(gram_d, gram_e)
    sliced = tridiagonal_count_below(gram_d, gram_e, cut) <= SLICED_MAX_SHARE * d.size
    assert sliced == (spread < 1)
    omega = batch_frequencies(arrays)[0]
    if sliced:
        np.testing.assert_array_equal(omega[int(pivot == "cart") :],
                                      sliced_singular_values(d, e, np.sqrt(cut))[int(pivot == "cart") :])
    expected = bidiagonal_singular_values(d[None], e[None])[0]
    rigid = int(pivot == "cart")
    assert (omega[0] == expected[0] == 0.0) if rigid else (omega[0] > 0)
    # below the cut dqds (each within its bound of dlasq1's own dqds); above it dsterf: eps / SLICE relative to omega^2
    rel = np.abs(omega[rigid:] - expected[rigid:]) / expected[rigid:]
    assert rel.max() < max(EPS / SLICE, 2 * relative_error_bound(n + rigid))
    assert 0 < np.count_nonzero(omega[rigid:] ** 2 < cut)


@pytest.mark.slow
@pytest.mark.parametrize("pivot", ["fixed", "cart"])
def test_sliced_spectrum_against_mpmath_on_both_sides_of_the_cut(pivot):
    chain = pp.Chain.uniform(SLICED_MIN_LINKS, pivot)
    arrays = ChainArrays.from_chain(chain)
    omega = pp.natural_frequencies(chain)
    d, e = (a[0] for a in bidiagonal(arrays))
    cut = np.sqrt(spectrum_cut(d**2 + np.r_[0.0, e**2], d[:-1] * e))
    first_above = int(np.searchsorted(omega, cut))
    rigid = int(pivot == "cart")
    picks = [rigid, rigid + 1, first_above - 1, first_above, first_above + 1, chain.ndof - 1]
    ref = reference_frequencies(chain, picks, digits=25)
    err = [float(abs(omega[i] - r) / r) for i, r in zip(picks, ref, strict=True)]
    assert max(err) < EPS / SLICE, err  # dsterf's eps G at the cut, G / 2^12 (dqds' own bound is smaller)


@pytest.mark.slow
def test_long_tilt_chain_lowest_modes_from_lanczos_beside_the_singular_values():
    """Each mode from the solver with the smaller error bound; the lowest mode far better than T's singular value."""
    chain = pp.Chain.uniform(LANCZOS_MIN_LINKS, "tilt")
    arrays = ChainArrays.from_chain(chain)
    omega = batch_frequencies(arrays)[0]
    plain = _tridiagonal_frequencies(arrays)[0]
    np.testing.assert_array_equal(omega, pp.natural_frequencies(chain))
    np.testing.assert_array_equal(omega[FLEXIBLE_MODES:], plain[FLEXIBLE_MODES:])  # above them, T's values
    picks = [0, 1, 2, FLEXIBLE_MODES - 1, FLEXIBLE_MODES, chain.n - 1]
    ref = [float(r) for r in reference_frequencies(chain, picks, digits=25)]
    err = np.array([abs(omega[i] - r) / r for i, r in zip(picks, ref, strict=True)])
    plain_err = np.array([abs(plain[i] - r) / r for i, r in zip(picks, ref, strict=True)])
    bound = tridiagonal_error(omega)[picks]
    assert np.all(err <= bound)
    assert err[0] < plain_err[0] / 10  # the lowest mode, where T's singular values are weakest


@pytest.fixture
def dqds_steps(monkeypatch):
    """A list that grows by one at every dqds step (LAPACK ``dlasq3`` call)."""
    steps = []
    real = pendpaper._linalg.dqds.routine

    def counted(*args):
        steps.append(1)
        real("dlasq3")(*args)

    monkeypatch.setattr(pendpaper._linalg.dqds, "routine", lambda name: counted if name == "dlasq3" else real(name))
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
    dlasq1 = bidiagonal_singular_values(d[None], f[None])[0]
    np.testing.assert_allclose(full, dlasq1, rtol=2 * relative_error_bound(d.size))
    dqds_steps.clear()
    np.testing.assert_array_equal(lowest_singular_values(d, f, count=3), full[:3])
    assert len(dqds_steps) < all_steps / 10
