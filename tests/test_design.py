"""The inverse problem (pp.design): round trips through the forward solver, the n = 2 closed form, the least
frequency ratio over all lengths, widely spread chains certified by 50-digit Newton (mpmath), bad input."""

import math
import re
import warnings

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples
from scipy.optimize import least_squares, minimize

import pendpaper as pp
from pendpaper import design
from pendpaper.design import _homotopy
from pendpaper.design._stages import coupling_matrix
from pendpaper.model import ChainArrays

G = 9.81


def elastic(chain):
    return pp.natural_frequencies(chain)[int(chain.pivot == "cart"):]


values = st.floats(min_value=0.2, max_value=5.0)


@st.composite
def chains(draw, max_n):
    pivot = draw(st.sampled_from(("fixed", "cart")))
    n = draw(st.integers(min_value=1, max_value=max_n))
    masses, lengths = draw(st.lists(values, min_size=n, max_size=n)), draw(st.lists(values, min_size=n, max_size=n))
    return pp.Chain(pivot, masses, lengths, cart_mass=draw(values) if pivot == "cart" else None)


# ---------------------------------------------------------------------------------------------- round trips
@settings(max_examples=examples(40), deadline=None)
@given(chains(max_n=4))
def test_round_trip_reproduces_the_frequencies_and_finds_the_lengths(chain):
    """frequencies -> chain_for -> the forward solver gives them back to 1e-12 (measured: at most 9e-15 up to n = 5);
    the chain's own lengths are among design.solutions (measured: 100 of 100 random chains up to n = 5), to 1e-9
    as a rule but only to about sqrt(eps) at a double root such as equal links (measured 4e-8): tolerance 2e-7."""
    target = elastic(chain)
    found = design.chain_for(target, chain.masses, pivot=chain.pivot, cart_mass=chain.cart_mass)
    assert found.pivot == chain.pivot and np.array_equal(found.masses, chain.masses)
    np.testing.assert_allclose(elastic(found), target, rtol=1e-12)
    every = design.solutions(target, chain.masses, pivot=chain.pivot, cart_mass=chain.cart_mass)
    assert every[0] == found and len(every) <= math.factorial(chain.n)
    for other in every:
        np.testing.assert_allclose(elastic(other), target, rtol=1e-12)
    assert any(np.allclose(c.lengths, chain.lengths, rtol=2e-7, atol=0) for c in every)
    spreads = [c.lengths.max() / c.lengths.min() for c in every]
    assert spreads == sorted(spreads) or np.allclose(spreads[0], min(spreads))  # the most nearly uniform first


def test_five_links_and_beyond():
    """n = 5 by the complete homotopy, n = 8 by the search from several starts: checked by the forward solver."""
    for chain in (pp.Chain.cart([1.0, 2.0, 0.5, 1.5, 0.8], [0.7, 1.2, 2.0, 0.4, 1.0], cart_mass=3.0),
                  pp.Chain.cart(np.ones(8), [1.2, 0.8, 1.5, 0.6, 1.0, 1.9, 0.7, 1.1], cart_mass=1.0)):
        target = elastic(chain)
        found = design.chain_for(target, chain.masses, pivot="cart", cart_mass=chain.cart_mass)
        np.testing.assert_allclose(elastic(found), target, rtol=1e-12)


def test_g_scales_the_lengths():
    a = design.chain_for([2.0, 6.0, 11.0], [1.0, 2.0, 1.0])
    b = design.chain_for([2.0, 6.0, 11.0], [1.0, 2.0, 1.0], g=2 * G)
    np.testing.assert_allclose(b.lengths, 2 * a.lengths, rtol=1e-12)
    assert b.g == 2 * G


# ---------------------------------------------------------------------------------------------- n = 2, closed form
def quadratic_lengths(w1, w2, m1, m2):
    """Fixed double pendulum: c_1 = g (1 + q) / l_1, c_2 = g (1 + q) / l_2 are the roots of
    t^2 - (w1^2 + w2^2) t + (1 + q) w1^2 w2^2 (trace and determinant of M^-1 K), q = m2 / m1."""
    q = m2 / m1
    s, p = w1**2 + w2**2, (1 + q) * w1**2 * w2**2
    root = math.sqrt(s * s - 4 * p)
    return sorted(G * (1 + q) / t for t in ((s - root) / 2, (s + root) / 2))


@pytest.mark.parametrize(("m1", "m2"), [(1.0, 1.0), (2.0, 0.5), (0.3, 4.0)])
def test_double_pendulum_closed_form(m1, m2):
    q = m2 / m1
    bound = math.sqrt(q) + math.sqrt(1 + q)
    assert design.realizability_bound([m1, m2]) == pytest.approx(bound, rel=1e-14)
    # equal links are the boundary: their frequency ratio is the bound
    w = pp.natural_frequencies(pp.Chain.fixed([m1, m2], [0.8, 0.8]))
    assert w[1] / w[0] == pytest.approx(bound, rel=1e-13)
    # just inside: two solutions, the same two lengths swapped, the longer on top returned
    w1 = 2.0
    for ratio in (bound * (1 + 1e-6), 1.5 * bound, 10 * bound):
        every = design.solutions([w1, ratio * w1], [m1, m2])
        short, long = quadratic_lengths(w1, ratio * w1, m1, m2)
        assert len(every) == 2
        np.testing.assert_allclose(every[0].lengths, [long, short], rtol=1e-9)
        np.testing.assert_allclose(every[1].lengths, [short, long], rtol=1e-9)
    # just outside: the condition that fails is stated
    with pytest.raises(ValueError, match=re.escape(f"omega_2 / omega_1 = {bound * (1 - 1e-6):.6g} must be >= "
                                                   f"{bound:.6g}")):
        design.chain_for([w1, bound * (1 - 1e-6) * w1], [m1, m2])


def test_equal_masses_need_one_plus_root_two():
    """The issue's claim: equal masses on a fixed pivot need omega_2 / omega_1 >= 1 + sqrt(2) = cot(pi / 8)."""
    # ten roundings, amplified by 1 / (1 - sqrt(kappa)) = 3.4 in the quotient: 4e-15
    assert design.realizability_bound([3.0, 3.0]) == pytest.approx(1 + math.sqrt(2), rel=1e-14)
    design.chain_for([1.0, (1 + math.sqrt(2)) * (1 + 1e-9)], [3.0, 3.0])
    with pytest.raises(ValueError, match=r"must be >= 2\.41421"):
        design.chain_for([1.0, (1 + math.sqrt(2)) * (1 - 1e-9)], [3.0, 3.0])


def test_cart_double_pendulum_bound():
    """Cart: the nonzero omega^2 have trace s_1/mu_01 + s_2/mu_12 and product s_1 s_2 (m_0+m_1+m_2)/(m_0 m_1 m_2),
    so the bound is sqrt(q) + sqrt(1 + q) with q = m_0 m_2 / (m_1 (m_0 + m_1 + m_2)); checked at the boundary."""
    m0, m1, m2 = 1.5, 0.7, 2.0
    q = m0 * m2 / (m1 * (m0 + m1 + m2))
    bound = math.sqrt(q) + math.sqrt(1 + q)
    assert design.realizability_bound([m1, m2], cart_mass=m0) == pytest.approx(bound, rel=1e-14)
    design.chain_for([1.0, bound * (1 + 1e-6)], [m1, m2], pivot="cart", cart_mass=m0)
    with pytest.raises(ValueError, match=r"frequencies are not realizable .* must be >= "):
        design.chain_for([1.0, bound * (1 - 1e-6)], [m1, m2], pivot="cart", cart_mass=m0)


# ---------------------------------------------------------------------------------------------- the least ratio
EPS = np.finfo(float).eps


def frequency_ratio(masses, log_lengths, cart_mass=None):
    pivot = "fixed" if cart_mass is None else "cart"
    w = elastic(pp.Chain(pivot, masses, np.exp(log_lengths), cart_mass=cart_mass))
    return w[-1] / w[0]


def least_ratio_by_optimization(masses, cart_mass=None, starts=3):
    """The least omega_n / omega_1 over the lengths, by BFGS on ln(omega_n / omega_1) in ln l from ``starts``
    fixed starts: independent of the bound's derivation (the forward solver only)."""
    rng = np.random.default_rng(len(masses))
    best = np.inf
    for _ in range(starts):
        fit = minimize(lambda z: np.log(frequency_ratio(masses, z, cart_mass)), rng.uniform(-1.0, 1.0, len(masses)),
                       method="BFGS", options={"gtol": 1e-12})
        best = min(best, float(np.exp(fit.fun)))
    return best


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_the_least_ratio_of_equal_masses_is_cot_pi_over_4n(n):
    """Equal masses on a fixed pivot: ``realizability_bound`` is ``cot(pi / (4 n))`` (its closed form: 1 + sqrt 2,
    2 + sqrt 3, ...), the dqds computation of the general case agrees with it (masses one ulp apart, so that path
    is taken: to its ``8 N eps`` and the perturbation's ``N eps``), and minimizing the forward solver's
    ``omega_n / omega_1`` over the lengths comes down to it (to 1e-9: BFGS on a smooth minimum) and never below it
    (beyond the forward solver's ``8 N eps`` in a ratio)."""
    bound = design.realizability_bound(np.ones(n))
    assert bound == pytest.approx(1 / math.tan(math.pi / (4 * n)), rel=4 * EPS)
    assert bound == pytest.approx({2: 1 + math.sqrt(2), 3: 2 + math.sqrt(3)}.get(n, bound), rel=4 * EPS)
    nudged = np.ones(n) + EPS * np.arange(n)
    assert design.realizability_bound(nudged) == pytest.approx(bound, rel=16 * n * EPS)
    least = least_ratio_by_optimization(np.ones(n))
    assert bound * (1 - 8 * n * EPS) <= least <= bound * (1 + 1e-9)


@settings(max_examples=examples(30), deadline=None)
@given(chains(max_n=5))
def test_no_lengths_beat_the_bound_and_equal_stage_frequencies_meet_it(chain):
    """Any masses, either pivot: no chain has a smaller ``omega_n / omega_1`` than ``realizability_bound`` (to the
    forward solver's ``8 N eps``), and the chain whose stages all have one frequency (``d_j = 1 / H_jj``,
    ``l_j = g T_j / (m_j d_j)``) meets it (to that, and the bound's own ``8 N eps``); the bound is at least the
    largest of its ``2 x 2`` blocks' (the previous, weaker, bound)."""
    m, m0 = chain.masses, chain.cart_mass
    bound = design.realizability_bound(m, cart_mass=m0)
    size = chain.n + (m0 is not None)
    w = elastic(chain)
    assert w[-1] / w[0] >= bound * (1 - 8 * size * EPS)
    h = coupling_matrix(m, cart_mass=m0)
    hanging = np.cumsum(m[::-1])[::-1]
    met = frequency_ratio(m, np.log(chain.g * hanging * np.diag(h) / m), m0)
    assert met == pytest.approx(bound, rel=16 * size * EPS)
    root = np.sqrt(np.diag(h, 1) ** 2 / (np.diag(h)[:-1] * np.diag(h)[1:]))
    assert bound >= np.sqrt((1 + root) / (1 - root)).max(initial=1.0) * (1 - 8 * size * EPS)


@pytest.mark.parametrize(("masses", "cart_mass"), [([1.0, 1.0, 1.0, 1.0], None), ([2.0, 0.3, 4.0], 0.5)])
def test_targets_on_the_bound_are_built(masses, cart_mass):
    """The chain of equal stage frequencies is where the bound is met, a corner of the realizable set: its own
    frequencies are designed (one chain), reproduced to 1e-12, its lengths found to about ``sqrt(eps)``, and the
    least ratio by optimization over the lengths is the bound (to 1e-9)."""
    m = np.array(masses)
    pivot = "fixed" if cart_mass is None else "cart"
    h = coupling_matrix(m, cart_mass=cart_mass)
    lengths = G * np.cumsum(m[::-1])[::-1] * np.diag(h) / m
    target = elastic(pp.Chain(pivot, m, lengths, cart_mass=cart_mass))
    every = design.solutions(target, m, pivot=pivot, cart_mass=cart_mass)
    assert len(every) == 1
    np.testing.assert_allclose(elastic(every[0]), target, rtol=1e-12)
    np.testing.assert_allclose(every[0].lengths, lengths, rtol=1e-6)
    least = least_ratio_by_optimization(m, cart_mass)
    assert least == pytest.approx(design.realizability_bound(m, cart_mass=cart_mass), rel=1e-9)


def test_the_refusal_states_the_least_ratio():
    """Equal masses, three links: 3.5 is above the old 2 x 2 bound (2.41421) but below cot(pi / 12) = 2 + sqrt 3, so
    it is refused by the necessary and sufficient ratio test, whose message gives the bound."""
    with pytest.raises(ValueError, match=r"omega_3 / omega_1 = 3\.5 must be >= 3\.73205, the least ratio any lengths"):
        design.chain_for([1.0, 2.0, 3.5], [1.0, 1.0, 1.0])


# ---------------------------------------------------------------------------------------------- wide spreads
def certified_roots(masses, target, starts, digits=50):
    """Newton's method at ``digits`` digits (mpmath), independent of the package's solvers, on the design equations
    ``f_i(y) = det(lambda_i I - D H) / (lambda_i prod_{k != i} (lambda_i - lambda_k)) = 0`` in ``y = ln d``
    (``f_i`` is about ``(lambda_i - mu_i) / lambda_i``, ``mu`` the spectrum of ``D H``: well scaled), from each
    start (real or complex), with the Jacobian ``J`` of the start throughout (the chord method: a start within
    ``delta`` of a simple root gains a factor of about ``delta`` a step, and each step costs one evaluation instead
    of ``n + 1``).  Returns each root, its residual and ``|det J|`` (a simple root if well away from 0; ``J`` is the
    root's to about ``delta``, far inside that margin)."""
    with mpmath.workdps(digits):
        m = [mpmath.mpf(float(x)) for x in masses]
        r = [mpmath.mpf(0)] + [a / b for a, b in zip(m[1:], m[:-1], strict=True)]  # fixed pivot
        lam = [mpmath.mpf(float(w)) ** 2 for w in target]
        n = len(m)
        weight = [lam[i] * mpmath.fprod(lam[i] - lam[k] for k in range(n) if k != i) for i in range(n)]

        def f(y):
            d = [mpmath.exp(v) for v in y]
            diagonal = [dj * (1 + rj) for dj, rj in zip(d, r, strict=True)]  # of D H; the products of its
            coupling = [None] + [d[j] * d[j - 1] * r[j] for j in range(1, n)]  # off-diagonal pairs
            out = []
            for i in range(n):  # the leading principal minors of lambda_i I - D H, by their three-term recurrence
                before, p = mpmath.mpf(1), lam[i] - diagonal[0]
                for j in range(1, n):
                    before, p = p, (lam[i] - diagonal[j]) * p - coupling[j] * before
                out.append(p / weight[i])
            return out

        step_size, roots = mpmath.mpf(10) ** (-digits // 2), []
        for start in starts:
            y = [mpmath.mpmathify(complex(v)) if np.iscomplexobj(v) else mpmath.mpf(float(v)) for v in start]
            fy, jac = f(y), mpmath.matrix(n, n)
            for j in range(n):  # forward differences: the Jacobian to 1e-25
                fj = f([v + step_size if k == j else v for k, v in enumerate(y)])
                for i in range(n):
                    jac[i, j] = (fj[i] - fy[i]) / step_size
            lu, pivots = mpmath.mp.LU_decomp(jac)  # once per start (kept for det)
            for _ in range(30):  # the chord method: each step gains as many digits as the start is close (1e-8)
                step = mpmath.mp.U_solve(lu, mpmath.mp.L_solve(lu, mpmath.matrix(fy), pivots))
                y = [v - s for v, s in zip(y, step, strict=True)]
                fy = f(y)
                if max(abs(s) for s in step) < mpmath.mpf(10) ** (8 - digits):
                    break
            roots.append((y, max(abs(v) for v in fy), abs(mpmath.det(jac))))
        return roots


def assert_certified(masses, target, starts):
    """Every start converges at 50 digits to a simple root (residual below 1e-40, ``|det J| > 1e-3``) within 1e-8
    of it (a simple root's double-precision solution is far closer: measured 8e-12 at most), and the roots are
    pairwise distinct (farther apart than 1e-3 in ``ln d``). Returns how many are real (real ``y``: ``d > 0``)."""
    roots = certified_roots(masses, target, starts)
    for (y, residual, det), start in zip(roots, starts, strict=True):
        assert residual < 1e-40 and det > 1e-3
        assert max(abs(complex(v) - complex(s)) for v, s in zip(y, start, strict=True)) < 1e-8
    for i, (a, _, _) in enumerate(roots):
        for b, _, _ in roots[:i]:
            assert max(abs(u - v) for u, v in zip(a, b, strict=True)) > 1e-3
    return sum(all(abs(mpmath.im(v)) < 1e-30 for v in y) for y, _, _ in roots)


def stages_of(chains_found):
    """``ln d_j = ln(g T_j / (m_j l_j))`` of each chain (the design equations' unknowns)."""
    return [np.log(c.g * np.cumsum(c.masses[::-1])[::-1] / (c.masses * c.lengths)) for c in chains_found]


SPREAD = [  # (masses, lengths, how many chains share the frequencies): fixed pivot
    ([0.5, 0.002, 1.5, 270.0, 320.0], [11.4, 6.5, 0.003, 35.0, 0.001], 16),  # the issue's: spread 7.2e4, refused
    # seed 190 of five links drawn log-uniformly from 10^(-2.5 ... 2.5) kg and m: spread 2.5e4, masses 3.5e4; the
    # previous acceptance (numpy's eigh, 1e-9 in ln lambda) kept 2 of the 16
    ([1.44, 0.008, 283.015, 5.876, 2.778], [88.471, 3.738, 0.012, 16.754, 294.911], 16),
    ([1.0, 1.0, 1.0, 1.0], [1.0, 1e-3, 1e-6, 1e-9], 24),  # spread 1e9: every one of the 4! solutions is a chain
]


@pytest.mark.parametrize(("masses", "lengths", "count"), SPREAD, ids=["issue", "seed-190", "four-decades"])
def test_widely_spread_chains_are_found_with_every_other_solution(masses, lengths, count):
    """Each chain's own frequencies as targets: ``chain_for`` builds one, ``solutions`` returns ``count`` chains,
    the chain itself among them (to 1e-9), each reproducing the targets to 1e-12 and each a simple root at 50
    digits (mpmath, :func:`assert_certified`), no path lost.  With all ``n! = 24`` found for four links, the
    count is complete: the system has exactly ``n!`` solutions (Friedland 1977)."""
    target = pp.natural_frequencies(pp.Chain.fixed(masses, lengths))
    np.testing.assert_allclose(pp.natural_frequencies(design.chain_for(target, masses)), target, rtol=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a lost path warns
        every = design.solutions(target, masses)
    assert len(every) == count
    assert any(np.allclose(c.lengths, lengths, rtol=1e-9, atol=0) for c in every)
    for c in every:
        np.testing.assert_allclose(pp.natural_frequencies(c), target, rtol=1e-12)
    assert assert_certified(masses, target, stages_of(every)) == count


@pytest.mark.slow
@pytest.mark.parametrize(("masses", "lengths", "count"), SPREAD[:2], ids=["issue", "seed-190"])
def test_the_homotopy_reaches_every_solution_of_widely_spread_chains(masses, lengths, count):
    """Five links: every one of the 120 paths ends, each end converges at 50 digits to a simple root, and the 120
    roots are distinct, so they are all the solutions (Friedland: exactly ``n!``); exactly ``count`` of them are
    real (and so positive: real ``ln d``), the chains ``solutions`` returns."""
    target = pp.natural_frequencies(pp.Chain.fixed(masses, lengths))
    logs = 2 * np.log(target)
    ends, lost = _homotopy.all_solutions(coupling_matrix(masses), np.exp(logs - logs.mean()))
    assert lost == 0 and len(ends) == 120
    assert assert_certified(masses, target, [np.log(d) + logs.mean() for d in ends]) == count


@pytest.mark.slow
def test_seeded_wide_chains_round_trip():
    """Eight five-link chains, masses and lengths drawn log-uniformly over five decades each (seeded), four on
    each pivot: the chain's own lengths are among ``design.solutions`` of its frequencies (to 1e-8), and every solution
    gives them back to 1e-12."""
    rng = np.random.default_rng(2026)
    for k in range(8):
        masses, lengths = 10 ** rng.uniform(-2.5, 2.5, 5), 10 ** rng.uniform(-2.5, 2.5, 5)
        cart_mass = 10 ** rng.uniform(-2.5, 2.5) if k % 2 else None
        chain = pp.Chain("fixed" if cart_mass is None else "cart", masses, lengths, cart_mass=cart_mass)
        target = elastic(chain)
        every = design.solutions(target, masses, pivot=chain.pivot, cart_mass=cart_mass)
        assert any(np.allclose(c.lengths, lengths, rtol=1e-8, atol=0) for c in every), k
        for c in every:
            np.testing.assert_allclose(elastic(c), target, rtol=1e-12)


# ---------------------------------------------------------------------------------------------- unrealizable, n = 3
def brute_force_finds_none(target, masses, starts=300):
    """Independent of the homotopy: Levenberg-Marquardt on the forward solver's log-frequencies in log-lengths,
    from ``starts`` random lengths in 0.05-20 m; True when none reaches a misfit below 1e-9.

    The solver is ``natural_frequencies``' own, :func:`pendpaper.modal.batch_frequencies`, called without the
    checks ``natural_frequencies`` makes of its arguments on each of the ~18,000 calls (more than half of a call on
    three links): the same frequencies to the bit."""
    rng = np.random.default_rng(1)

    def misfit(y):
        chain = ChainArrays.from_chain(pp.Chain.fixed(masses, np.exp(y)))
        return np.log(pp.modal.batch_frequencies(chain)[0]) - np.log(target)

    for _ in range(starts):
        fit = least_squares(misfit, rng.uniform(np.log(0.05), np.log(20), len(masses)), method="lm", max_nfev=400)
        if np.max(np.abs(fit.fun)) < 1e-9:
            return False
    return True


@pytest.mark.slow
def test_beyond_the_uniform_chain_no_lengths_exist():
    """Equal links of equal masses are a double root, on the edge of the realizable set: nudged one way their
    frequencies are realized (and checked), the other way no lengths exist although the ratio test passes."""
    w = pp.natural_frequencies(pp.Chain.uniform(3, "fixed"))
    inside, outside = w * [1, 1.001, 1], w * [1.001, 1, 1]
    np.testing.assert_allclose(pp.natural_frequencies(design.chain_for(inside, [1, 1, 1])), inside, rtol=1e-12)
    assert outside[-1] / outside[0] > design.realizability_bound([1, 1, 1])
    with pytest.raises(ValueError, match=r"none of the 6 solutions of the design equations is real and positive"):
        design.chain_for(outside, [1, 1, 1])
    assert brute_force_finds_none(outside, [1.0, 1.0, 1.0])


# ---------------------------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"frequencies": [1.0, 3.0], "masses": [1.0, 1.0], "pivot": "tilt"}, "pivot='tilt' is not supported"),
        ({"frequencies": [1.0, 3.0], "masses": [1.0, 1.0], "pivot": "hinge"}, "pivot must be one of"),
        ({"frequencies": [1.0, 3.0], "masses": [1.0, 1.0], "pivot": "cart"}, "cart_mass is required"),
        ({"frequencies": [1.0, 3.0], "masses": [1.0, 1.0], "cart_mass": 2.0}, "cart_mass applies only to pivot='cart'"),
        ({"frequencies": [1.0, 3.0, 9.0], "masses": [1.0, 1.0]}, "frequencies must hold one value per mass (2), got 3"),
        ({"frequencies": [3.0, 1.0], "masses": [1.0, 1.0]}, "frequencies must be strictly increasing"),
        ({"frequencies": [3.0, 3.0], "masses": [1.0, 1.0]}, "frequencies must be strictly increasing"),
        ({"frequencies": [-1.0, 3.0], "masses": [1.0, 1.0]}, "frequencies must be > 0, got -1.0 at index 0"),
        ({"frequencies": [1.0, np.nan], "masses": [1.0, 1.0]}, "frequencies must be finite, got nan at index 1"),
        ({"frequencies": [1.0, 3.0], "masses": [1.0, 0.0]}, "masses must be > 0, got 0.0 at index 1"),
        ({"frequencies": [], "masses": []}, "masses must hold at least one link"),
        ({"frequencies": [1.0, 3.0], "masses": [1.0, 1.0], "g": 0.0}, "g must be > 0, got 0.0"),
    ],
)
def test_bad_input_names_the_argument(kwargs, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        design.chain_for(**kwargs)


def test_solutions_refuses_long_chains():
    with pytest.raises(ValueError, match="masses must hold at most PERMUTED_MAX_LINKS = 5 links, got 6"):
        design.solutions(np.arange(1.0, 7.0) ** 2, np.ones(6))


# ---------------------------------------------------------------------------------------------- Newton's stop
@pytest.mark.parametrize("offset", [3e-12, 3e-14])
def test_newton_stops_at_a_residual_of_1e_13_in_the_logarithms(offset):
    """Newton's stopping test is documented as 1e-13 relative in ``omega^2`` (``_TOL``); a round trip is checked to
    1e-12 in ``omega``, so a stop an order of magnitude looser would let the targets' error through.

    Scaling every stage ``d_j`` by ``e^c`` scales the spectrum of ``D^{1/2} H D^{1/2}`` by ``e^c``: a start
    ``y* + c`` has the residual ``c`` in every ``ln omega^2``, exactly, and Newton's first step (its Jacobian's rows
    sum to 1) goes back to ``y*``.  Above the stop (3e-12) it must step, to ``y*`` within the rounding of the
    spectrum, ``n eps`` times its spread (``< 1e-14`` here); below it (3e-14) it must return the start untouched.
    """
    from pendpaper.design._inverse import _Line, _newton

    line = _Line(np.array([1.0, 2.0, 0.5]), None)
    best = np.log([1.5, 0.8, 2.0])
    target = line.logs(best)
    start = best + offset
    np.testing.assert_allclose(line.logs(start) - target, offset, rtol=0, atol=5e-15)  # n eps spread
    found = _newton(line, start, target)
    if offset > 1e-13:
        np.testing.assert_allclose(found, best, rtol=0, atol=1e-14)
        assert np.abs(line.logs(found) - target).max() < 1e-13
    else:
        assert found is start


def test_equal_links_lie_on_the_boundary_and_are_accepted():
    """Equal links' frequency ratio is the realizability bound itself, computed to rounding: a few ``eps`` either
    side (measured below it for 18 of 50 mass ratios).  ``BOUNDARY_RTOL`` (1e-12) counts such targets as on the
    bound, and design returns the equal links (a double root: to ``sqrt(eps)``, asserted 1e-6); ``1e-10`` below the
    bound the targets are refused by the necessary condition, whose message names it."""
    for m2 in np.linspace(0.1, 5.0, 25):
        w = pp.natural_frequencies(pp.Chain.fixed([1.0, m2], [0.8, 0.8]))
        np.testing.assert_allclose(design.chain_for(w, [1.0, m2]).lengths, 0.8, rtol=1e-6)
        below = [w[0], w[0] * design.realizability_bound([1.0, m2]) * (1 - 1e-10)]
        with pytest.raises(ValueError, match="must be >= "):
            design.chain_for(below, [1.0, m2])


@pytest.mark.parametrize(("masses", "lengths"), [
    ([0.726, 0.791, 2.564, 0.959, 2.529, 0.317], [0.362, 0.37, 2.809, 2.488, 0.244, 2.808]),  # continuation
    ([2.385, 1.256, 2.132, 2.105, 2.446, 2.473], [2.495, 1.454, 0.663, 1.783, 1.173, 0.309]),  # least squares
])
def test_beyond_five_links_the_shuffled_starts_find_what_the_ordered_ones_miss(masses, lengths):
    """Six links, past ``PERMUTED_MAX_LINKS``: from the three ordered starts (equal links, the decoupled stages in
    order and reversed) every path meets a fold, and a start with the targets shuffled (one of ``SHUFFLED_STARTS``)
    finds a chain, which the forward solver confirms to 1e-12 (the round trip's bound above)."""
    target = pp.natural_frequencies(pp.Chain.fixed(masses, lengths))
    found = design.chain_for(target, masses)
    np.testing.assert_allclose(pp.natural_frequencies(found), target, rtol=1e-12)


def test_lost_paths_are_reported(monkeypatch):
    """A homotopy that loses paths (here: all six, by a stand-in) is not a proof: ``solutions`` warns with the count
    and ``chain_for``'s refusal says so, beside the least ratio."""
    from pendpaper.design import _inverse

    monkeypatch.setattr(_inverse, "all_solutions", lambda h, lam: (np.empty((0, 3), complex), 6))
    target = pp.natural_frequencies(pp.Chain.fixed([1.0, 2.0, 0.5], [1.0, 0.7, 1.3]))
    with pytest.warns(RuntimeWarning, match="6 of the 6 homotopy paths could not be followed or jumped"):
        assert design.solutions(target, [1.0, 2.0, 0.5]) == []
    with pytest.raises(ValueError, match=r"passes the least ratio .* \(6 of the 6 homotopy paths could not be followed "
                                         r"or jumped: not a proof\)"):
        design.chain_for(target, [1.0, 2.0, 0.5])
