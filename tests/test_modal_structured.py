"""The structured solvers (bob-position coordinates) against the paper's dense eigenproblem and mpmath."""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
import scipy.linalg.lapack
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples

import pendpaper as pp
import pendpaper._linalg.lanczos
import pendpaper.modal
import pendpaper.testing._multiprecision
from pendpaper._linalg.dqds import relative_error_bound
from pendpaper._linalg.lanczos import NoConvergence, largest_eigenpairs
from pendpaper._linalg.lapack import bidiagonal_singular_values, error_bound
from pendpaper.modal._forms import (
    angle_stiffness,
    bidiagonal,
    flexibility,
    golub_kahan_path,
    hinged_band,
    hinged_tridiagonal,
    link_gram,
    stiffness_pivots,
)
from pendpaper.modal._hinged import LANCZOS_MIN_LINKS, flexibility_error
from pendpaper.modal._solve import batch_frequencies, frequency_error
from pendpaper.model import ChainArrays
from pendpaper.sweep import vary
from pendpaper.sweep._vary import chain_at, grow
from pendpaper.testing import hanging_chain_limit, long_chain_reference, reference_frequencies

PIVOTS = ("fixed", "cart", "tilt")


def random_chain(pivot, n, seed):
    rng = np.random.default_rng(seed)
    m, lengths = np.exp(rng.uniform(-2.3, 2.3, (2, n)))  # 0.1 ... 10
    if pivot == "fixed":
        return pp.Chain.fixed(m, lengths, g=float(rng.uniform(1, 20)))
    if pivot == "cart":
        return pp.Chain.cart(m, lengths, cart_mass=float(np.exp(rng.uniform(-2.3, 2.3))))
    return pp.Chain.tilt(m, lengths, stiffness=rng.uniform(0, 10, n))


def elastic(chain):
    return slice(1, None) if chain.pivot == "cart" else slice(None)


def relative_residual(chain, md):
    """``|K v - w^2 M v| / ((|K| + w^2 |M|) |v|)`` per mode, in the paper's coordinates."""
    m, k = chain.mass_matrix(), chain.stiffness_matrix()
    w2 = md.frequencies**2
    r = np.linalg.norm(k @ md.shapes - m @ md.shapes * w2, axis=0)
    return r / ((np.linalg.norm(k, 1) + w2 * np.linalg.norm(m, 1)) * np.linalg.norm(md.shapes, axis=0))


EPS = np.finfo(float).eps


def dense_error(chain, omega):
    """LAPACK's bound on each ``omega^2`` of the paper's pencil by ``eigh(K, M)``: ``eps kappa(M) (|K| / |M| + w^2)``.

    The LAPACK Users' Guide (sect. 4.10.1) bounds the error of eigenvalue ``lambda_i`` of the symmetric-definite
    pencil by ``EPSMCH / RCONDB^2 * (ANORM / BNORM + |lambda_i|)`` (1-norms, ``RCONDB^2`` about ``1 / kappa(M)``),
    here times ``p(n) = 4 n + 64`` (:func:`pendpaper._linalg.lapack.error_bound`); the structured solvers' errors are
    far smaller, so this bounds their difference from the dense solver too.
    """
    m, k = chain.mass_matrix(), chain.stiffness_matrix()
    scale = np.linalg.norm(k, 1) / np.linalg.norm(m, 1)
    return error_bound(chain.ndof, np.linalg.cond(m, 1) * (scale + omega**2))


def assert_same_frequencies(chain, omega, dense):
    """Agreement within the dense solver's own bound on ``omega^2`` (:func:`dense_error`)."""
    assert np.all(np.abs(omega**2 - dense**2) <= dense_error(chain, omega))


def residual_bound(chain, omega):
    """The bound on :func:`relative_residual` of each mode: the solvers' backward error, relative to the mode.

    A backward stable eigensolver's pair has residual at most LAPACK's ``p(n) eps ||A|| ||z||`` (``p(n) = 4 n + 64``);
    relative to the mode's own ``omega^2 ||z||`` that is ``p(n) eps (omega_max / omega)^2`` for the tilt chain's
    banded ``A = M^{-1/2} K M^{-1/2}``, and ``p(n) eps omega_max / omega`` for the singular vectors of the fixed and
    cart chains' ``C`` (Golub-Kahan form, whose eigenvalues are ``omega``).  The cart's rigid mode is exact.
    """
    ratio = np.ones_like(omega)
    elastic = omega > 0
    ratio[elastic] = pp.natural_frequencies(chain)[-1] / omega[elastic]
    return error_bound(chain.ndof, ratio ** (2 if chain.pivot == "tilt" else 1))


def assert_modes_match_dense(chain, md, dense):
    """Residual, M-orthonormality, and the dense shapes up to sign where the frequencies are well separated.

    The banded solver of the tilt chain is accurate relative to the largest
    frequency only, and its angles come from differences of positions: its lowest
    modes have the larger residual (for long chains still below the dense solver's).
    """
    m = chain.mass_matrix()
    assert np.abs(md.shapes.T @ m @ md.shapes - np.eye(md.shapes.shape[1])).max() < 1e-10
    assert np.all(relative_residual(chain, md) <= residual_bound(chain, md.frequencies))
    big = np.argmax(np.abs(md.shapes), axis=0)
    assert np.all(md.shapes[big, np.arange(big.size)] > 0)
    w = md.frequencies
    gap = np.full(w.size, np.inf)
    gap[1:] = np.diff(w)
    gap[:-1] = np.minimum(gap[:-1], np.diff(w))
    separated = gap > 1e-3 * w.max()
    diff = np.minimum(np.abs(md.shapes - dense.shapes), np.abs(md.shapes + dense.shapes)).max(axis=0)
    assert np.all(diff[separated] < 1e-7)


@settings(max_examples=examples(60), deadline=None)
@given(pivot=st.sampled_from(PIVOTS), n=st.integers(1, 40), seed=st.integers(0, 2**32 - 1))
def test_structured_agrees_with_the_dense_eigenproblem(pivot, n, seed):
    chain = random_chain(pivot, n, seed)
    omega = pp.natural_frequencies(chain)
    dense = pp.natural_frequencies(chain, method="dense")
    e = elastic(chain)
    assert omega.shape == (chain.ndof,) and np.all(np.diff(omega) > 0)
    np.testing.assert_allclose(omega[e], dense[e], rtol=1e-9)
    assert_same_frequencies(chain, omega, dense)
    if pivot == "cart":
        assert omega[0] == 0.0
    k = max(1, chain.ndof // 2)
    np.testing.assert_array_equal(pp.natural_frequencies(chain, k=k), omega[:k])
    np.testing.assert_array_equal(pp.natural_frequencies(chain, method="structured"), omega)
    md = pp.modes(chain, k=k)
    np.testing.assert_array_equal(md.frequencies, omega[:k])
    assert_modes_match_dense(chain, md, pp.modes(chain, k=k, method="dense"))


@settings(max_examples=examples(40), deadline=None)
@given(pivot=st.sampled_from(["fixed", "cart"]), n=st.integers(5, 500), seed=st.integers(0, 2**32 - 1),
       share=st.floats(0.01, 0.2))
@pytest.mark.slow
def test_few_lowest_by_dqds_stopped_early_match_the_full_spectrum(pivot, n, seed, share):
    """``k`` up to a fifth of the modes: dqds stopped early, against dqds run to the end and the dense solver.

    Against the dense solver only within its own bound (:func:`dense_error`): it loses the relative accuracy of the
    lowest modes of long chains.
    """
    chain = random_chain(pivot, n, seed)
    k = max(1, int(share * chain.ndof))
    lowest = pp.natural_frequencies(chain, k=k)
    full = pp.natural_frequencies(chain)
    np.testing.assert_allclose(lowest, full[:k], rtol=2 * relative_error_bound(chain.ndof), atol=0)
    dense = pp.natural_frequencies(chain, k=k, method="dense")
    assert np.all(np.abs(lowest**2 - dense**2) <= dense_error(chain, lowest))  # within the dense solver's bound
    md = pp.modes(chain, k=k)
    np.testing.assert_array_equal(md.frequencies, lowest)
    assert np.all(relative_residual(chain, md) <= residual_bound(chain, md.frequencies))


@pytest.mark.slow
@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", [100, 300, 500])
def test_longer_chains_every_mode(pivot, n):
    """Past 64 shapes the solvers that compute them all at once take over (MRRR, divide and conquer)."""
    chain = random_chain(pivot, n, n) if n != 300 else pp.Chain.uniform(n, pivot)
    md = pp.modes(chain)
    dense = pp.modes(chain, method="dense")
    assert_same_frequencies(chain, md.frequencies, dense.frequencies)
    np.testing.assert_array_equal(md.frequencies, pp.natural_frequencies(chain))
    assert_modes_match_dense(chain, md, dense)


@pytest.mark.parametrize("pivot", PIVOTS)
def test_the_cart_mode_is_exactly_zero_and_rigid(pivot):
    chain = pp.Chain.uniform(7, pivot)
    omega, md = pp.natural_frequencies(chain), pp.modes(chain, k=1)
    if pivot == "cart":
        assert omega[0] == 0.0 and md.frequencies.tolist() == [0.0]
        np.testing.assert_allclose(md.shapes[:, 0], np.r_[1 / np.sqrt(chain.cart_mass + chain.total_mass), [0] * 7])
    else:
        assert omega[0] > 0.0


@pytest.mark.parametrize("pivot", PIVOTS)
def test_accuracy_against_mpmath(pivot):
    """Each frequency within its documented bound (``frequency_error``), against 30 digits.

    dqds: ``4 N eps`` relative; the tilt chain: ``N eps omega_max / omega + 4 N eps`` from the singular values of
    ``T``, ``N eps (omega / omega_1)^2`` from the flexibility, whichever is the smaller.
    """
    chain = random_chain(pivot, 100, 7)
    picks = [0, 1, 2, 3, 4, 50, 99] if pivot != "cart" else [1, 2, 3, 4, 5, 50, 100]
    ref = reference_frequencies(chain, picks)
    full = pp.natural_frequencies(chain)
    omega = full[picks]
    dense = pp.natural_frequencies(chain, method="dense")[picks]
    err = np.array([float(abs(w - r) / r) for w, r in zip(omega, ref, strict=True)])
    dense_err = np.array([float(abs(w - r) / r) for w, r in zip(dense, ref, strict=True)])
    assert np.all(err <= frequency_error(pivot, full)[picks])
    assert err.max() < dense_err.max()  # and beats the paper's dense eigenproblem


def test_graded_tilt_chains_against_mpmath():
    """Masses, lengths and hinge stiffnesses over six decades: every frequency to 1e-12, and within its bound."""
    rng = np.random.default_rng(2030)
    masses, lengths, stiffness = 10.0 ** rng.uniform(-3, 3, (3, 60))
    chain = pp.Chain.tilt(masses, lengths, stiffness)
    omega = pp.natural_frequencies(chain)
    assert omega[-1] / omega[0] > 1e5  # graded indeed: the banded eigensolver loses ten digits on omega_1
    picks = [*range(0, 60, 3), 59]
    err = np.array([float(abs(omega[i] - r) / r) for i, r in zip(picks, reference_frequencies(chain, picks, 40),
                                                                  strict=True)])
    assert np.all(err <= frequency_error("tilt", omega)[picks])
    assert err.max() < 1e-12


@pytest.mark.parametrize("pivot", PIVOTS)
def test_reference_matches_mpmath_eigsy_on_the_papers_matrices(pivot):
    """The reference itself: against mpmath's dense eigensolver on the paper's M and K built in mpmath."""
    chain = random_chain(pivot, 5, 11)
    with mpmath.workdps(40):
        n, mp = chain.n, mpmath.mpf
        m, lengths, g = [mp(float(x)) for x in chain.masses], [mp(float(x)) for x in chain.lengths], mp(chain.g)
        tail = [sum(m[j:]) for j in range(n)]
        mass = mpmath.matrix(n, n)
        stiff = mpmath.matrix(n, n)
        for i in range(n):
            for j in range(n):
                mass[i, j] = lengths[i] * lengths[j] * tail[max(i, j)]
            stiff[i, i] = g * lengths[i] * tail[i]
            if chain.pivot == "tilt":
                kr = mp(float(chain.stiffness[i]))
                stiff[i, i] += kr
                if i:
                    stiff[i - 1, i - 1] += kr
                    stiff[i, i - 1] -= kr
                    stiff[i - 1, i] -= kr
        if chain.pivot == "cart":  # eliminate the cart by momentum (eq. 45): Schur complement of M
            total = mp(chain.cart_mass) + sum(m)
            for i in range(n):
                for j in range(n):
                    mass[i, j] -= lengths[i] * tail[i] * lengths[j] * tail[j] / total
        inv = mpmath.cholesky(mass) ** -1
        expected = sorted(mpmath.sqrt(x) for x in mpmath.eigsy(inv * stiff * inv.T, eigvals_only=True))
        first = int(chain.pivot == "cart")
        got = reference_frequencies(chain, range(first, first + n))
        assert max(abs(a - b) / b for a, b in zip(got, expected, strict=True)) < mpmath.mpf("1e-28")


@pytest.mark.slow
@pytest.mark.parametrize("pivot", PIVOTS)
def test_lowest_modes_of_a_long_chain(pivot):
    """dqds stopped early (fixed, cart) or Lanczos (tilt), against mpmath; shapes by inverse iteration or Lanczos."""
    n = LANCZOS_MIN_LINKS
    chain = random_chain(pivot, n, 3) if pivot != "fixed" else pp.Chain.uniform(n, pivot)
    count = 4 + (pivot == "cart")
    omega = pp.natural_frequencies(chain, k=count)
    ref = reference_frequencies(chain, range(count), digits=20)
    err = np.array([float(abs(w - r) / r) if r else abs(w) for w, r in zip(omega, ref, strict=True)])
    elastic = slice(int(pivot == "cart"), None)  # (the cart's rigid mode: exactly 0)
    # dqds stopped early, or Lanczos alone (its bound, N eps (omega / omega_1)^2)
    bound = relative_error_bound(chain.ndof) if pivot != "tilt" else flexibility_error(omega, chain.n)
    assert np.all(err[elastic] <= bound) and np.all(err[: int(pivot == "cart")] == 0)
    md = pp.modes(chain, k=count)
    np.testing.assert_array_equal(md.frequencies, omega)
    m = chain.mass_matrix()
    assert np.abs(md.shapes.T @ m @ md.shapes - np.eye(count)).max() < 1e-10
    assert np.all(relative_residual(chain, md) <= residual_bound(chain, omega))
    if pivot != "tilt":  # the full spectrum of the same chain, dqds below its cut
        full = batch_frequencies(ChainArrays.from_chain(chain))[0, :count]
        np.testing.assert_allclose(omega[elastic], full[elastic], rtol=2 * relative_error_bound(chain.ndof), atol=0)


def test_arpack_takes_over_when_lanczos_runs_out_of_steps(monkeypatch):
    chain = pp.Chain.uniform(LANCZOS_MIN_LINKS, "tilt")
    expected = pp.modes(chain, k=4)

    def no_luck(*args, **kwargs):
        raise NoConvergence("forced")

    monkeypatch.setattr(pendpaper.modal._hinged, "largest_eigenpairs", no_luck)
    got = pp.modes(chain, k=4)
    bound = flexibility_error(expected.frequencies, chain.n)  # each, Lanczos or ARPACK's restarted Lanczos
    assert np.all(np.abs(got.frequencies - expected.frequencies) <= 2 * bound * expected.frequencies)
    np.testing.assert_allclose(got.shapes, expected.shapes, atol=1e-9)


@pytest.mark.parametrize("pivot", ["fixed", "tilt"])
def test_flexibility_is_the_inverse_problem(pivot):
    """``H`` of :func:`pendpaper.modal._forms.flexibility` has the eigenvalues ``1 / omega^2`` of the elastic modes."""
    chain = random_chain(pivot, 30, 11)
    operator = flexibility(chain)
    h = operator.apply(np.eye(chain.n))  # every step a sum of positive terms: each entry within n eps relative
    np.testing.assert_allclose(h, h.T, rtol=2 * error_bound(chain.n, 1.0), atol=0)
    omega = pp.natural_frequencies(chain)[elastic(chain)]
    np.testing.assert_allclose(np.sort(1 / np.linalg.eigvalsh(h)), omega**2, rtol=1e-10)


def test_flexibility_is_for_a_pivot_that_does_not_move():
    with pytest.raises(ValueError, match="chain must hang from a pivot that does not move"):
        flexibility(pp.Chain.uniform(3, "cart"))


def test_lanczos_reports_no_convergence():
    diagonal = np.linspace(1.0, 2.0, 400)  # evenly spaced: slow convergence at the top
    with pytest.raises(NoConvergence, match="3 largest"):
        largest_eigenpairs(lambda x: diagonal[:, None] * x, 400, 3, vectors=False, max_steps=5)
    values, vectors = largest_eigenpairs(lambda x: diagonal[:, None] * x, 400, 3, vectors=True, max_steps=400)
    np.testing.assert_allclose(values, diagonal[::-1][:3], rtol=0, atol=error_bound(400, 2.0))  # LAPACK's, ||A|| = 2
    np.testing.assert_allclose(np.abs(vectors[-3:, ::-1]), np.eye(3), atol=1e-7)


@pytest.fixture
def references_solved_once(monkeypatch):
    """:func:`~pendpaper.testing.reference_frequencies` remembered for each chain and arguments, where
    :func:`~pendpaper.testing.long_chain_reference` calls it: a reference and its error estimate (the same
    interpolation through fewer nodes) solve the same node chains, each now once."""
    real, solved = pendpaper.testing._multiprecision.reference_frequencies, {}

    def remembered(chain, indices, digits=30):
        stiffness = None if chain.stiffness is None else chain.stiffness.tobytes()
        key = (chain.pivot, chain.masses.tobytes(), chain.lengths.tobytes(), chain.g, chain.cart_mass, stiffness,
               tuple(indices), digits)
        if key not in solved:
            solved[key] = real(chain, indices, digits)
        return solved[key]

    monkeypatch.setattr(pendpaper.testing._multiprecision, "reference_frequencies", remembered)


@pytest.mark.slow
def test_hanging_chain_limit_and_its_one_over_n_law(references_solved_once):
    """A uniform chain of unit length: omega_k (N) -> (j_0k / 2) sqrt(g) with N (omega / omega_inf - 1) -> -1/4."""
    n = 4000
    omega = pp.natural_frequencies(pp.Chain.uniform(n, "fixed", mass=1 / n, length=1 / n), k=3)
    limit = np.array([float(x) for x in hanging_chain_limit(3)])
    np.testing.assert_allclose(n * (omega / limit - 1), -0.25, atol=0.002)
    ref = np.array([float(x) for x in long_chain_reference(n, 3, "fixed")])
    # the oracle's own error, estimated as its docstring says: against the same interpolation through fewer nodes
    coarse = np.array([float(x) for x in long_chain_reference(n, 3, "fixed", nodes=(200, 400, 800))])
    np.testing.assert_allclose(omega, ref, rtol=np.max(np.abs(ref - coarse) / ref) + relative_error_bound(n))


def test_bidiagonal_singular_values_against_numpy():
    rng = np.random.default_rng(0)
    d, e = rng.uniform(0.1, 3, (3, 6)), rng.uniform(0.1, 3, (3, 5))
    got = bidiagonal_singular_values(d, e)
    for row in range(3):
        dense = np.diag(d[row]) + np.diag(e[row], 1)
        expected = np.sort(np.linalg.svd(dense, compute_uv=False))  # LAPACK's bound, then dqds' own
        assert np.all(np.abs(got[row] - expected) <= error_bound(6, expected[-1]) + relative_error_bound(6) * expected)
    np.testing.assert_array_equal(bidiagonal_singular_values(np.array([[-2.0]]), np.empty((1, 0))), [[2.0]])


@pytest.mark.parametrize("pivot", PIVOTS)
def test_bob_position_forms_against_the_papers_matrices(pivot):
    """The bidiagonal, Golub-Kahan, C C^T, pentadiagonal and hinged tridiagonal forms have the paper's frequencies.

    Each dense solve of a form within LAPACK's bound (:func:`pendpaper._linalg.lapack.error_bound`), the paper's
    pencil within the dense solver's (:func:`dense_error`): the squares are compared.
    """
    chain = random_chain(pivot, 6, 5)
    arrays = ChainArrays.from_chain(chain)
    dense = pp.natural_frequencies(chain, method="dense")
    top = dense[-1]
    tolerance = dense_error(chain, dense) + error_bound(2 * chain.ndof, top**2)

    def assert_squares(got, expected):
        assert np.all(np.abs(got**2 - expected**2) <= tolerance[-expected.size :])

    if pivot == "tilt":
        band = hinged_band(arrays)[0]
        a = np.diag(band[0]) + np.diag(band[1, :-1], -1) + np.diag(band[1, :-1], 1)
        a += np.diag(band[2, :-2], -2) + np.diag(band[2, :-2], 2)
        assert_squares(np.sqrt(np.linalg.eigvalsh(a)), dense)
        t_d, t_u, t_l = (x[0] for x in hinged_tridiagonal(arrays))
        assert_squares(np.linalg.svd(np.diag(t_d) + np.diag(t_u, 1) + np.diag(t_l, -1), compute_uv=False)[::-1], dense)
        return
    path = golub_kahan_path(arrays)[0]
    assert_squares(np.linalg.eigvalsh(np.diag(path, 1) + np.diag(path, -1))[-chain.ndof :], dense)
    d, e = bidiagonal(arrays)
    assert_squares(np.linalg.svd(np.diag(d[0]) + np.diag(e[0], 1), compute_uv=False)[::-1], dense)
    gram_d, gram_e = (x[0] for x in link_gram(arrays))
    gram = np.diag(gram_d) + np.diag(gram_e, 1) + np.diag(gram_e, -1)
    assert_squares(np.sqrt(np.clip(np.linalg.eigvalsh(gram), 0, None)), dense[elastic(chain)])


def test_stiffness_pivots_without_cancellation():
    """A hinge far stiffer than the links it joins: LAPACK's dpttrf cancels, the pivots here stay exact to O(n eps).

    Against the pivots of ``K_theta`` in exact rational arithmetic (``fractions``): ``d_j = K_jj - K_j,j-1^2 / d_j-1``.
    """
    chain = pp.Chain.tilt([1e-12, 1e-12, 1e-12], [1e-6, 1e-6, 1.0], [1e-9, 1e3, 1e-9])
    arrays = ChainArrays.from_chain(chain)
    diagonal, offdiagonal = (x[0] for x in angle_stiffness(arrays))
    a = chain.g * chain.lengths * chain.hanging_mass  # K_jj from its parts, each exact as a rational
    exact, previous = [], None
    for j in range(chain.n):
        kj = Fraction(float(chain.stiffness[j]))
        kn = Fraction(float(chain.stiffness[j + 1])) if j + 1 < chain.n else Fraction(0)
        pivot = Fraction(float(a[j])) + kj + kn - (kj**2 / previous if previous is not None else 0)
        exact.append(pivot)
        previous = pivot
    got = stiffness_pivots(arrays)[0]
    errors = [abs(Fraction(float(g)) - x) / x for g, x in zip(got, exact, strict=True)]
    assert max(errors) <= 4 * chain.n * EPS  # O(n eps): each step a sum and a ratio of positive numbers
    lapack_pivots = scipy.linalg.lapack.dpttrf(diagonal, offdiagonal)[0]
    assert np.max(np.abs(lapack_pivots - got) / got) > 1e-6  # what a subtraction loses here


SWEEPS = [
    ("cart", "cart_mass", None, np.geomspace(0.01, 100, 40)),
    ("fixed", "mass", 2, np.geomspace(1e-3, 1e3, 40)),
    ("tilt", "stiffness", 1, np.r_[0.0, np.geomspace(1e-3, 1e3, 39)]),
    ("tilt", "length", 3, np.linspace(0.1, 5, 40)),
    ("cart", "mass_scale", None, np.geomspace(1e-3, 1e3, 40)),
    ("fixed", "g", None, np.linspace(1, 20, 40)),
    ("cart", "length", 1, np.linspace(0.1, 20, 40)),
]


@pytest.mark.parametrize(("pivot", "parameter", "link", "values"), SWEEPS, ids=[s[1] + "-" + s[0] for s in SWEEPS])
@pytest.mark.parametrize("n", [3, 40])
def test_vectorized_sweep_equals_per_point_evaluation(pivot, parameter, link, values, n):
    chain = random_chain(pivot, n, n)
    w = vary(chain, parameter, values, link=link)
    per_point = np.array([pp.natural_frequencies(chain_at(chain, parameter, float(v), link)) for v in values])
    np.testing.assert_array_equal(w, per_point)
    dense = vary(chain, parameter, values[::8], link=link, method="dense")
    e = elastic(chain)
    np.testing.assert_allclose(w[::8, e], dense[:, e], rtol=1e-9)


def test_sweep_shapes_and_invariance():
    chain = pp.Chain.uniform(3, "cart")
    assert vary(chain, "cart_mass", []).shape == (0, 4)
    assert vary(pp.Chain.uniform(40, "tilt"), "g", []).shape == (0, 40)
    scaled = vary(chain, "mass_scale", [0.5, 2.0, 7.0])  # frequencies depend on mass ratios only
    # times 7 each mass rounds (relatively eps: at most (2N - 1) eps on each omega), then dqds' bound, twice
    np.testing.assert_allclose(scaled, np.tile(pp.natural_frequencies(chain), (3, 1)),
                               rtol=3 * relative_error_bound(chain.ndof))
    heavy = vary(chain, "cart_mass", [1e9])[0, 1:]  # a heavy cart is a fixed pivot
    np.testing.assert_allclose(heavy, pp.natural_frequencies(chain.replace(pivot="fixed")), rtol=1e-8)


@pytest.mark.parametrize(
    ("pivot", "parameter", "link", "values", "message"),
    [
        ("cart", "cart_mass", None, [1.0, -2.0], "values must be finite and > 0 for parameter='cart_mass', got -2.0"),
        ("tilt", "stiffness", 2, [0.0, np.nan], "values must be finite and >= 0 for parameter='stiffness', got nan"),
        ("fixed", "cart_mass", None, [1.0], "cart_mass applies only to pivot='cart'"),
        ("fixed", "stiffness", 1, [1.0], "stiffness applies only to pivot='tilt'"),
        ("fixed", "mass", None, [1.0], "link is required"),
        ("fixed", "mass", 9, [1.0], "k must be a link number in 1..3, got 9"),
        ("fixed", "colour", None, [1.0], "parameter must be one of"),
        ("fixed", "g", None, [[1.0]], "values must be one-dimensional"),
    ],
)
def test_sweep_validation(pivot, parameter, link, values, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        vary(pp.Chain.uniform(3, pivot), parameter, values, link=link)


def test_method_and_k_are_validated():
    chain = pp.Chain.uniform(3, "fixed")
    with pytest.raises(ValueError, match=r"method must be one of .* got 'fast'"):
        pp.natural_frequencies(chain, method="fast")
    with pytest.raises(ValueError, match="method must be one of"):
        pp.modes(chain, method="qr")
    with pytest.raises(ValueError, match="method must be one of"):
        vary(chain, "g", [9.81], method="qr")
    for bad in (0, 4, 2.0, True):
        with pytest.raises(TypeError if isinstance(bad, float | bool) else ValueError,
                           match=r"k must be an integer in 1\.\.3"):
            pp.natural_frequencies(chain, k=bad)


def test_grow_equals_per_count_evaluation():
    chain = pp.Chain.uniform(2, "tilt")
    got = grow(chain, [0, 1, 5], "above")
    for count, w in zip([0, 1, 5], got, strict=True):
        np.testing.assert_array_equal(w, pp.natural_frequencies(chain.add_links(count, "above")))
