"""Backbone stability: Floquet multipliers, the 2:1 internal resonance of the cart double pendulum, branching.

The reference numbers (cart double pendulum, unit masses and lengths, cart 1 kg, g = 9.81; amplitude =
largest link angle): the mode-1 backbone is unstable between 32.550 and 34.263 degrees, multipliers
1.01469 and 0.98552 at 33 degrees.
"""

from types import SimpleNamespace

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize

import pendpaper as pp
from pendpaper import nonlinear as bb
from pendpaper import nonlinear as sm
from pendpaper.nonlinear import simple_pendulum_ratio
from pendpaper.nonlinear._floquet import MIN_STEP, BranchPoint, _Orbits, branching_family
from pendpaper.nonlinear._model import equations_of_motion

CART2 = pp.Chain.uniform(2, "cart")
EDGES_DEG = (32.5502, 34.2631)


@pytest.fixture(scope="module")
def mode1():
    """The mode-1 backbone of the cart double pendulum through the unstable band."""
    return bb.backbone(CART2, 1, np.radians([10.0, 30.0, 33.0, 34.28, 36.0]))


def orbit(chain, y0, t_end, rtol=1e-12):
    """Independent integration: scipy's DOP853 on simulate.equations_of_motion."""
    sol = scipy.integrate.solve_ivp(equations_of_motion(chain), (0.0, t_end), y0, method="DOP853", rtol=rtol,
                                    atol=1e-14)
    return sol.y[:, -1]


def finite_difference_multipliers(chain, q0, frequency, h=1e-6):
    """Monodromy matrix by central differences of whole-period integrations; the 2 (n - 1) eigenvalues farthest
    from 1 (every other one is trivial)."""
    y0 = np.r_[q0, np.zeros(chain.ndof)]
    period = 2 * np.pi / frequency
    mono = np.column_stack([(orbit(chain, y0 + h * e, period) - orbit(chain, y0 - h * e, period)) / (2 * h)
                            for e in np.eye(y0.size)])
    lam = np.linalg.eigvals(mono)
    return lam[np.argsort(-np.abs(lam - 1))][: 2 * (chain.n - 1)]


def half_period_defect(chain, q0, frequency):
    """max |q(T/2) + q(0)| over the angles: zero on the symmetric backbone."""
    y = orbit(chain, np.r_[q0, np.zeros(chain.ndof)], np.pi / frequency, rtol=1e-11)
    cart = int(chain.pivot == "cart")
    return np.abs(y[cart : chain.ndof] + q0[cart:]).max()


# ---------------------------------------------------------------- the variational equations
@pytest.mark.parametrize("chain", [CART2, pp.Chain.tilt([1.0, 2.0, 0.5], [1.0, 0.7, 1.3], [0.5, 2.0, 1.0]),
                                   pp.Chain.cart([2.0, 1.0, 0.5], [0.5, 1.0, 1.5], cart_mass=0.7)])
def test_analytic_jacobian_matches_finite_differences_of_the_equations_of_motion(chain):
    rhs = equations_of_motion(chain)
    orbits = _Orbits(chain, 1.0, 1e-11, 1e-13)
    for seed in range(3):
        y = np.random.default_rng(seed).normal(scale=1.0, size=2 * chain.ndof)
        ydot, jac = orbits.jacobian(y)
        fd = np.column_stack([(rhs(0, y + 1e-6 * e) - rhs(0, y - 1e-6 * e)) / 2e-6 for e in np.eye(y.size)])
        np.testing.assert_allclose(ydot, rhs(0, y), rtol=1e-13, atol=1e-13)
        np.testing.assert_allclose(jac, fd, atol=1e-7 * np.abs(fd).max())


# ---------------------------------------------------------------- the reviewer's numbers
@pytest.mark.slow
def test_unstable_band_of_the_cart_double_pendulum(mode1):
    crossings = [(p.kind, p.family) for p in mode1.branch_points]
    assert crossings == [(1, "odd"), (1, "brake")]  # only these two between 0 and 36 degrees
    edges = [np.degrees(p.amplitude) for p in mode1.branch_points]
    np.testing.assert_allclose(edges, EDGES_DEG, atol=2e-4)
    assert list(mode1.stable) == [True, True, False, True, True]
    at33 = mode1.multipliers[2]
    np.testing.assert_allclose(at33.imag, 0.0, atol=1e-12)  # a real pair: exponential growth ...
    np.testing.assert_allclose(at33.real, [1.014692, 0.985520], atol=2e-6)
    assert at33.real.prod() == pytest.approx(1.0, abs=1e-9)  # ... reciprocal, as a Hamiltonian system's must be
    np.testing.assert_allclose(np.abs(mode1.multipliers[[0, 1, 3, 4]]), 1.0, atol=1e-9)  # elsewhere on the circle


def test_multipliers_at_the_band_edges_are_at_plus_one(mode1):
    for p in mode1.branch_points:
        q0 = p.q0
        lam = bb.floquet_multipliers(CART2, q0, p.frequency)
        np.testing.assert_allclose(lam, 1.0, atol=1e-4)  # a double multiplier: computed to sqrt(error)


def test_small_amplitude_multipliers_are_the_linear_frequency_ratio():
    """Near rest the perturbation is the other linear mode: multipliers exp(+-2 pi i omega_2 / omega_1)."""
    w = pp.natural_frequencies(CART2)[1:]
    b = bb.backbone(CART2, 1, [0.0, 1e-3])
    want = np.exp(2j * np.pi * w[1] / w[0] * np.array([1, -1]))
    np.testing.assert_allclose(np.sort_complex(b.multipliers[0]), np.sort_complex(want), atol=1e-12)
    np.testing.assert_allclose(np.sort_complex(b.multipliers[1]), np.sort_complex(want), atol=1e-5)


# ---------------------------------------------------------------- an independent computation
@pytest.mark.parametrize("index", [1, 2])  # 30 degrees (stable) and 33 degrees (unstable)
def test_multipliers_agree_with_a_finite_difference_monodromy(mode1, index):
    fd = finite_difference_multipliers(CART2, mode1.q0[index], mode1.frequency[index])
    got = mode1.multipliers[index]
    np.testing.assert_allclose(np.sort_complex(got), np.sort_complex(fd), atol=1e-6)
    # the whole-period variational integration (no symmetry used) agrees too
    full = bb.floquet_multipliers(CART2, mode1.q0[index], mode1.frequency[index])
    np.testing.assert_allclose(np.sort_complex(full), np.sort_complex(got), atol=1e-8)


def test_unstable_orbit_grows_at_the_rate_of_its_multiplier(mode1):
    """At 33 degrees a perturbation along the unstable eigenvector grows by 1.0147 per period."""
    q0, w = mode1.q0[2], mode1.frequency[2]
    y0, period, h = np.r_[q0, np.zeros(3)], 2 * np.pi / w, 1e-7
    mono = np.column_stack([(orbit(CART2, y0 + h * e, period) - orbit(CART2, y0 - h * e, period)) / (2 * h)
                            for e in np.eye(6)])
    lam, vec = np.linalg.eig(mono)
    k = int(np.argmax(np.abs(lam)))
    v = vec[:, k].real / np.linalg.norm(vec[:, k].real)
    y = y0 + 1e-6 * v
    for _ in range(3):
        y = orbit(CART2, y, period)
    growth = np.linalg.norm(y - y0) / 1e-6
    assert growth == pytest.approx(mode1.multipliers[2][0].real ** 3, rel=2e-3)


# ---------------------------------------------------------------- branch jumping
def naive_backbone_point(chain, amplitude):
    """The continuation this module replaced: from rest at the linear mode scaled to ``amplitude`` (largest
    angle pinned), shoot for a half period at which every velocity vanishes; no symmetry imposed."""
    lin = pp.modes(chain)
    omega, phi = lin.frequencies[1], lin.shapes[1:, 1]
    phi = phi / np.abs(phi).max()
    pin, free, nd = int(np.argmax(np.abs(phi))), np.delete(np.arange(chain.n), int(np.argmax(np.abs(phi)))), chain.ndof
    rhs = equations_of_motion(chain)

    def angles(z):
        out = np.empty(chain.n)
        out[pin], out[free] = np.sign(phi[pin]) * amplitude, amplitude * z[:-1]
        return out

    def residual(z):
        y0 = np.zeros(2 * nd)
        y0[1:nd] = angles(z)
        end = scipy.integrate.solve_ivp(rhs, (0.0, z[-1] * np.pi / omega), y0, method="DOP853", rtol=1e-11,
                                        atol=1e-13).y[:, -1]
        return end[nd + 1 :] / (amplitude * omega)

    found = scipy.optimize.root(residual, np.append(phi[free], 1.0), method="hybr", options={"xtol": 1e-10})
    assert np.abs(found.fun).max() < 1e-8
    q0 = np.zeros(nd)
    q0[1:] = angles(found.x)
    return SimpleNamespace(q0=q0[None], frequency=np.array([omega / found.x[-1]]))


def test_naive_continuation_jumps_but_the_robust_one_stays_on_the_backbone(mode1):
    amp = np.radians(34.28)  # just past the band's upper edge, where the brake family has branched off
    naive = naive_backbone_point(CART2, amp)
    assert half_period_defect(CART2, naive.q0[0], naive.frequency[0]) > 5e-4  # not the symmetric mode
    assert half_period_defect(CART2, mode1.q0[3], mode1.frequency[3]) < 1e-8
    assert abs(naive.q0[0, 1] - mode1.q0[3, 1]) > np.radians(0.005)
    assert mode1.stable[3]
    lam = bb.floquet_multipliers(CART2, naive.q0[0], naive.frequency[0])
    assert np.abs(lam).max() > 1 + 1e-4  # the naive point is an unstable motion of another family


def test_robust_backbone_agrees_with_the_naive_one_away_from_the_band(mode1):
    for i, deg in zip((0, 1, 4), (10.0, 30.0, 36.0), strict=True):
        naive = naive_backbone_point(CART2, np.radians(deg))
        assert mode1.frequency[i] == pytest.approx(naive.frequency[0], rel=1e-10)
        np.testing.assert_allclose(mode1.q0[i, 1:], naive.q0[0, 1:], atol=1e-9)


def test_continuation_does_not_step_over_a_narrow_band():
    """Asked only for 60 degrees, the continuation still finds (and locates) both edges."""
    b = bb.backbone(CART2, 1, [np.radians(40.0)])
    np.testing.assert_allclose([np.degrees(p.amplitude) for p in b.branch_points], EDGES_DEG, atol=2e-4)
    assert b.stable[0]


# ---------------------------------------------------------------- the branching families
@pytest.mark.parametrize(("which", "stable"), [(0, True), (1, False)])
def test_branching_families_are_periodic_asymmetric_motions(mode1, which, stable):
    point = mode1.branch_points[which]
    fam = branching_family(CART2, point, step=0.02, max_points=3)
    assert fam.amplitude[0] == pytest.approx(point.amplitude, abs=1e-6)
    assert fam.asymmetry[0] < 1e-6 < 1e-3 < fam.asymmetry[-1]  # leaves the symmetric motion
    assert np.all(np.diff(fam.amplitude) > 0)  # both families exist above their branch point
    assert fam.stable[-1] == stable  # the odd family is stable, the brake family unstable
    # independently: integrated over a whole period, the last motion returns to its start ...
    y0, period = fam.y0[-1], 2 * np.pi / fam.frequency[-1]
    np.testing.assert_allclose(orbit(CART2, y0, period)[1:], y0[1:], atol=1e-8)
    # ... but half a period later it is not the mirror image (the backbone's symmetry is broken)
    half = orbit(CART2, y0, period / 2)
    assert np.abs(half[1:] + y0[1:]).max() > 1e-3


def test_naive_jump_lands_on_the_brake_family(mode1):
    """The naive point is on the brake family: on the half that :func:`branching_family` follows, or its image
    under the broken symmetry, -q(t + T/2) (at rest at T/2), on the other half."""
    fam = branching_family(CART2, mode1.branch_points[1], step=0.003, max_points=5)
    naive = naive_backbone_point(CART2, np.radians(34.28))
    mirror = -orbit(CART2, np.r_[naive.q0[0], np.zeros(3)], np.pi / naive.frequency[0])[:3]
    # the family is smooth in its asymmetry s (theta_2 grows like s^2 from the branch point): find the s of
    # the point's theta_2, then compare theta_1 and the frequency there
    fit = {k: np.polynomial.Polynomial.fit(fam.asymmetry, v, 4) for k, v in
           (("theta1", fam.y0[:, 1]), ("theta2", fam.y0[:, 2]), ("frequency", fam.frequency))}
    on = []
    for q0 in (naive.q0[0], mirror):
        roots = (fit["theta2"] - q0[2]).roots()
        s = [r.real for r in roots if abs(r.imag) < 1e-12 and 0 < r.real < fam.asymmetry.max()]
        on.append(len(s) == 1 and abs(fit["theta1"](s[0]) - q0[1]) < 1e-8)
        if on[-1]:
            assert fit["frequency"](s[0]) == pytest.approx(naive.frequency[0], rel=1e-9)
    assert sorted(on) == [False, True]  # on one half exactly (the two differ in theta_1 at first order in s)


def test_the_half_followed_and_the_branch_points_stability_are_rules_not_rounding(mode1, mode2):
    """At a branch point the null space is two-dimensional, so the sign of the direction the family leaves in is
    rounding's unless fixed by rule: branch points moved by -+4e-10 rad (well within their 1e-10-rad location
    and the multipliers' accuracy) give the same half, and the same stability at the branch point, whose critical
    pair is at +1 (here the only pair: marginal, counted stable).  Before the rule each of these three flipped."""
    for point in (*mode1.branch_points, *mode2.branch_points):
        fams = [branching_family(CART2, point._replace(amplitude=point.amplitude + d,
                                                       q0=point.q0 * (1 + d / point.amplitude)),
                                 step=0.02, max_points=3) for d in (-4e-10, 4e-10)]
        np.testing.assert_allclose(fams[0].y0, fams[1].y0, atol=1e-6, err_msg=point.family)
        assert fams[0].stable.tolist() == fams[1].stable.tolist() and fams[0].stable[0], point.family


def test_a_pair_passing_minus_one_along_the_circle_is_not_a_band():
    """Where the monodromy's pair passes -1 on the circle (the fixed double pendulum's mode 2 near 27.95 degrees)
    the watched product prod(1 + lambda) has a minimum of zero, whose sign is rounding: there the computed pair may
    come out real, off the circle by the multipliers' error.  A band needs a real pair off the circle by more than
    the stability test's width; the sign of the product alone would take the rounding-size pair for one."""
    from pendpaper.nonlinear._backbones import _off_circle
    from pendpaper.nonlinear._floquet import STABILITY_TOL, _crossing

    for pair in ([-1 - 1e-9, -1 / (1 + 1e-9)], np.exp([1j * (np.pi - 1e-11), -1j * (np.pi - 1e-11)])):
        lam = np.array(pair, dtype=complex)
        assert not _off_circle(lam, -1)
    rounding = np.array([-1 - 1e-9, -1 / (1 + 1e-9)], dtype=complex)
    assert _crossing(rounding, -1) < 0  # the old rule: a band
    band = np.array([-1 - 10 * STABILITY_TOL, -1 / (1 + 10 * STABILITY_TOL), 0.5 + 0.5j, 0.5 - 0.5j])
    assert _off_circle(band, -1) and not _off_circle(band, 1)


# ---------------------------------------------------------------- the other backbones of the chapter
def test_single_pendulum_has_no_nontrivial_multipliers():
    b = bb.backbone(pp.Chain.fixed([1.0], [1.0]), 1, np.radians([30.0, 60.0]))
    assert b.multipliers.shape == (2, 0)
    assert b.stable.all() and b.branch_points == ()
    np.testing.assert_allclose(b.frequency / np.sqrt(9.81), simple_pendulum_ratio(np.radians([30.0, 60.0])),
                               rtol=1e-9)


@pytest.fixture(scope="module")
def fixed2_mode2():
    """The fixed double pendulum's mode-2 backbone to 60 degrees and on past its branch point at 61.95 degrees: one
    continuation for the two tests of that mode (stable to 60 degrees; the branch point and the points either side)."""
    return bb.backbone(pp.Chain.uniform(2, "fixed"), 2, np.radians([30.0, 60.0, 61.9, 62.0]))


@pytest.mark.slow
@pytest.mark.parametrize("mode", [1, 2])
def test_fixed_pivot_double_pendulum_backbones_are_stable_to_60_degrees(mode, request):
    b = (request.getfixturevalue("fixed2_mode2") if mode == 2
         else bb.backbone(pp.Chain.uniform(2, "fixed"), mode, np.radians([30.0, 60.0])))
    to60 = b.amplitude <= np.radians(60.0)
    assert to60.sum() == 2
    assert [p for p in b.branch_points if p.amplitude <= np.radians(60.0)] == []
    assert b.stable[to60].all()
    np.testing.assert_allclose(np.abs(b.multipliers[to60]), 1.0, atol=1e-9)


@pytest.fixture(scope="module")
def mode2():
    """The mode-2 backbone of the cart double pendulum past its branch point at 42.36 degrees."""
    return bb.backbone(CART2, 2, np.radians([40.0, 45.0, 60.0]))


@pytest.mark.slow
def test_cart_double_pendulum_mode_2_loses_stability_at_42_degrees(mode2):
    """One branch point near 42.4 degrees, located by the backbone to about 1e-10 rad: checked by the monodromy of
    central differences of whole-period integrations (scipy's DOP853, :func:`finite_difference_multipliers`,
    accurate to its ``rtol / h = 1e-6``) ``1e-5`` rad either side, where the critical pair is on the circle (to that
    accuracy) and then real, ``1 + 0.0136`` (it leaves +1 as the square root of the distance, ``~4 sqrt(1e-5)``);
    and at 45 and 60 degrees the backbone's multipliers against the same monodromy, to 1e-6 relative."""
    b = mode2
    assert [(p.kind, p.family) for p in b.branch_points] == [(1, "non-reversible")]
    edge = b.branch_points[0].amplitude
    assert round(float(np.degrees(edge)), 1) == 42.4
    assert list(b.stable) == [True, False, False]
    near = bb.backbone(CART2, 2, [edge - 1e-5, edge + 1e-5])
    before, after = (finite_difference_multipliers(CART2, near.q0[i], near.frequency[i]) for i in (0, 1))
    np.testing.assert_allclose(np.abs(before), 1.0, atol=1e-6)
    assert np.abs(before.imag).min() > 1e-3  # a complex pair, still on the circle
    assert np.abs(after.imag).max() < 1e-9 and after.real.max() > 1 + 1e-3  # a real pair: it has passed +1
    for i in (1, 2):
        fd = finite_difference_multipliers(CART2, b.q0[i], b.frequency[i])
        np.testing.assert_allclose(np.sort_complex(b.multipliers[i]), np.sort_complex(fd), rtol=1e-6, atol=0)
    np.testing.assert_allclose(b.multipliers[1:].prod(axis=1).real, 1.0, atol=1e-8)


def half_period_map_near_plus_one(chain, q0, frequency, h=1e-6):
    """How many eigenvalues of the half-period map -Phi(T/2) (central differences of half-period integrations,
    no symmetry used) lie within 1e-3 of +1 and of -1."""
    y0, half = np.r_[q0, np.zeros(chain.ndof)], np.pi / frequency
    phi = np.column_stack([(orbit(chain, y0 + h * e, half) - orbit(chain, y0 - h * e, half)) / (2 * h)
                           for e in np.eye(y0.size)])
    mu = np.linalg.eigvals(-phi)
    return int(np.sum(np.abs(mu - 1) < 1e-3)), int(np.sum(np.abs(mu + 1) < 1e-3))


def test_branch_points_are_classified_by_the_half_period_map(mode1, mode2):
    """Cart: the time shift and energy give two eigenvalues +1 of -Phi(T/2), the translation and momentum two at -1.
    The critical pair adds two at -1 at the mode-1 band edges (the branch breaks q(t + T/2) = -q(t)) but two at +1
    at the mode-2 branch point (the branch keeps it)."""
    for p, want in ((mode1.branch_points[0], (2, 4)), (mode1.branch_points[1], (2, 4)),
                    (mode2.branch_points[0], (4, 2))):
        assert half_period_map_near_plus_one(CART2, p.q0, p.frequency) == want


def test_the_non_reversible_family_keeps_the_half_period_symmetry_and_breaks_both_reversals(mode2):
    point = mode2.branch_points[0]
    fam = branching_family(CART2, point, step=0.04, max_points=4)
    assert fam.amplitude[0] == pytest.approx(point.amplitude, abs=1e-6)
    assert fam.asymmetry[0] < 1e-6 < 1e-2 < fam.asymmetry[-1] and np.all(np.diff(fam.amplitude) > 0)
    assert fam.stable[1:].all()  # [0] is the branch point; the family takes over the stability (supercritical)
    y0, period = fam.y0[-1], 2 * np.pi / fam.frequency[-1]
    np.testing.assert_allclose(orbit(CART2, y0, period)[[1, 2, 4, 5]], y0[[1, 2, 4, 5]], atol=1e-8)  # periodic
    np.testing.assert_allclose(orbit(CART2, y0, period / 2)[[1, 2, 4, 5]], -y0[[1, 2, 4, 5]], atol=1e-8)  # S kept
    run = sm.simulate(CART2, y0[:3], y0[3:], t_end=period, samples=2001, rtol=1e-12, atol=1e-13)
    # a reversible motion has an instant at rest (brake) or in the hanging configuration (odd); this one has neither
    assert np.abs(run.qdot[:, 1:]).max(axis=1).min() > 0.05 and np.abs(run.q[:, 1:]).max(axis=1).min() > 0.05
    fd = finite_difference_general(CART2, y0, period)
    np.testing.assert_allclose(np.sort_complex(fam.multipliers[-1]), np.sort_complex(fd), atol=1e-5)


def finite_difference_general(chain, y0, period, h=1e-6):
    """Nontrivial multipliers from central differences of whole-period integrations from any state: the 2 (n - 1)
    eigenvalues farthest from 1."""
    mono = np.column_stack([(orbit(chain, y0 + h * e, period) - orbit(chain, y0 - h * e, period)) / (2 * h)
                            for e in np.eye(y0.size)])
    lam = np.linalg.eigvals(mono)
    return lam[np.argsort(-np.abs(lam - 1))][: 2 * (chain.n - 1)]


@pytest.mark.slow
def test_a_band_narrower_than_the_smallest_step_is_not_stepped_over():
    """The fixed triple's mode 1 is unstable in a band 0.013 degrees wide near 32.65 degrees, narrower than
    MIN_STEP: asked only for 40 degrees, the continuation finds it; the whole-period multipliers confirm it."""
    fixed3 = pp.Chain.uniform(3, "fixed")
    b = bb.backbone(fixed3, 1, [np.radians(40.0)])
    assert [(p.kind, p.family) for p in b.branch_points] == [(1, "odd"), (1, "brake")]
    lo, hi = (p.amplitude for p in b.branch_points)
    assert 0 < hi - lo < MIN_STEP and np.degrees(lo) == pytest.approx(32.646, abs=1e-3)
    inside = bb.backbone(fixed3, 1, [0.5 * (lo + hi), lo - 1e-3, hi + 1e-3])
    assert list(inside.stable) == [False, True, True]
    lam = bb.floquet_multipliers(fixed3, inside.q0[0], inside.frequency[0])
    assert np.abs(lam).max() > 1 + 1e-5 and abs(lam[0].imag) < 1e-9  # a real pair: unstable


@pytest.mark.slow
def test_fixed_double_pendulum_mode_2_loses_stability_at_61_95_degrees(fixed2_mode2):
    b = fixed2_mode2
    assert [(p.kind, p.family) for p in b.branch_points] == [(1, "non-reversible")]
    assert np.degrees(b.branch_points[0].amplitude) == pytest.approx(61.9457, abs=1e-4)
    assert list(b.stable[2:]) == [True, False]  # at 61.9 and 62 degrees


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: bb.backbone(CART2, 0, [0.1]), r"mode must be an integer in 1\.\.2, got 0"),
        (lambda: bb.backbone(CART2, 1, [0.1, 3.2]), r"amplitudes must be angles in \[0, pi\) rad, got \[0\.1, 3\.2\]"),
        (lambda: bb.backbone(CART2, 1, [0.1], link=3), r"link must be an integer in 1\.\.2, got 3"),
        (lambda: bb.backbone(CART2, 1, [0.1], rtol=0.0), r"rtol must be > 0, got 0\.0"),
        (lambda: bb.floquet_multipliers(CART2, [0.1, 0.2], 3.0), r"q0 must hold 3 numbers .*\[0\.1, 0\.2\]"),
        (lambda: bb.floquet_multipliers(CART2, [0.0, 0.1, 0.1], -3.0), r"frequency must be > 0, got -3\.0"),
        (lambda: bb.floquet_multipliers(CART2, [0.0, 0.1, 0.1], 3.0), r"q0 and frequency must give a periodic"),
        (lambda: branching_family(CART2, BranchPoint(1, 0.6, 3.3, np.zeros(3), -1, "period-doubling")),
         r"point must be a crossing of \+1 \(kind = 1\), got kind = -1"),
        (lambda: branching_family(CART2, BranchPoint(1, 0.6, 3.3, np.zeros(3), 0, "Krein")),
         r"point must be a crossing of \+1 \(kind = 1\), got kind = 0"),
        (lambda: branching_family(CART2, BranchPoint(1, 0.6, 3.3, np.zeros(3), 1, "odd"), step=-1),
         r"step must be > 0, got -1"),
        (lambda: branching_family(CART2, BranchPoint(1, 0.6, 3.3, np.zeros(3), 1, "odd"), max_amplitude=0),
         r"max_amplitude must be > 0, got 0"),
        (lambda: branching_family(CART2, BranchPoint(1, 0.6, 3.3, np.zeros(3), 1, "odd"), max_points=1),
         r"max_points must be an integer >= 2, got 1"),
    ],
)
def test_bad_input_raises_naming_parameter_and_value(call, match):
    with pytest.raises(ValueError, match=match):
        call()
