"""The nonlinear model: its linearization is the paper's, it conserves energy, its spectra and backbones."""

import numpy as np
import pytest
import scipy.integrate
from hypothesis import given, settings
from hypothesis import strategies as st
from profiles import examples
from scipy.optimize import fsolve

import pendpaper as pp
from pendpaper import nonlinear as sm
from pendpaper.nonlinear import simple_pendulum_ratio
from pendpaper.nonlinear._model import equations_of_motion, mass_matrix_at, potential_energy, stiffness_matrix_at

PIVOTS = ("fixed", "cart", "tilt")


def chain_of(pivot: str, n: int, seed: int) -> pp.Chain:
    """A non-uniform chain, so that no symmetry hides an error."""
    rng = np.random.default_rng(seed)
    m, lengths = rng.uniform(0.3, 3.0, n), rng.uniform(0.3, 2.0, n)
    if pivot == "cart":
        return pp.Chain.cart(m, lengths, cart_mass=rng.uniform(0.3, 3.0))
    if pivot == "tilt":
        return pp.Chain.tilt(m, lengths, stiffness=rng.uniform(0.0, 5.0, n))
    return pp.Chain.fixed(m, lengths)


def gradient(f, q, h=1e-6):
    e = np.eye(q.size) * h
    return np.array([(f(q + d) - f(q - d)) / (2 * h) for d in e])


def hessian(f, q, h=1e-4):
    e = np.eye(q.size) * h
    return np.array([[(f(q + a + b) - f(q + a - b) - f(q - a + b) + f(q - a - b)) / (4 * h * h) for b in e] for a in e])


# ---------------------------------------------------------------- the linearization is the paper's
@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", [1, 3, 5])
def test_mass_matrix_at_rest_is_the_papers(pivot, n):
    """The same products ``T_max(j,k) l_j l_k`` (``cos 0 = 1``), summed in another order: ``n eps`` at most."""
    c = chain_of(pivot, n, seed=n)
    np.testing.assert_allclose(mass_matrix_at(c, np.zeros(c.ndof)), c.mass_matrix(), rtol=1e-14, atol=0)


@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", [1, 3, 5])
def test_hessian_of_potential_at_rest_is_the_papers_stiffness(pivot, n):
    """Central differences of the potential to ``1e-6`` (truncation ``h^2``, rounding ``eps / h^2``); the analytic
    tangent stiffness at rest, the same terms (``cos 0 = 1``) in another order, to ``n eps``."""
    c = chain_of(pivot, n, seed=10 + n)
    k = hessian(lambda q: potential_energy(c, q), np.zeros(c.ndof))
    np.testing.assert_allclose(k, c.stiffness_matrix(), rtol=0, atol=1e-6 * np.abs(c.stiffness_matrix()).max())
    np.testing.assert_allclose(stiffness_matrix_at(c, np.zeros(c.ndof)), c.stiffness_matrix(), rtol=1e-14, atol=0)


@pytest.mark.parametrize("pivot", PIVOTS)
def test_tangent_stiffness_is_the_hessian_away_from_rest(pivot):
    c = chain_of(pivot, 4, seed=21)
    q = np.random.default_rng(4).uniform(-2.0, 2.0, c.ndof)
    k = hessian(lambda x: potential_energy(c, x, 0.0), q)
    np.testing.assert_allclose(stiffness_matrix_at(c, q), k, rtol=0, atol=1e-6 * np.abs(k).max())


@settings(max_examples=examples(30), deadline=None)
@given(pivot=st.sampled_from(PIVOTS), n=st.integers(1, 5), seed=st.integers(0, 10**6),
       alpha=st.floats(-0.5, 0.5))
def test_forces_and_mass_matrix_are_those_of_the_energies(pivot, n, seed, alpha):
    """Away from rest: M(q) qddot = -grad V at zero velocity, and qdot^T M(q) qdot / 2 is the bob kinetic energy."""
    c = chain_of(pivot, n, seed)
    alpha = alpha if pivot == "tilt" else 0.0
    rng = np.random.default_rng(seed)
    q, v = rng.uniform(-2.5, 2.5, c.ndof), rng.normal(size=c.ndof)
    rhs = equations_of_motion(c, alpha=alpha)
    acc = rhs(0.0, np.concatenate((q, np.zeros(c.ndof))))[c.ndof :]
    grad = gradient(lambda x: potential_energy(c, x, alpha), q)
    m = mass_matrix_at(c, q)
    np.testing.assert_allclose(m @ acc, -grad, atol=1e-6 * (1 + np.abs(grad).max()))
    kinetic = sm.energy(c, np.concatenate((q, v)), alpha) - potential_energy(c, q, alpha)
    assert kinetic == pytest.approx(0.5 * v @ m @ v, rel=1e-12)
    assert np.linalg.eigvalsh(m).min() > 0


@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", [2, 3])
def test_accelerations_satisfy_the_symbolic_euler_lagrange_equations(pivot, n):
    """pendpaper.symbolic derives the equations from the Lagrangian with sympy; our rhs must solve them."""
    import sympy as sp

    from pendpaper import symbolic

    c, s = chain_of(pivot, n, seed=30 + n), symbolic.chain_symbols(pivot, n)
    values = dict(zip(s.masses, c.masses, strict=True)) | dict(zip(s.lengths, c.lengths, strict=True)) | {s.g: c.g}
    if pivot == "cart":
        values[s.cart_mass] = c.cart_mass
    if pivot == "tilt":
        values |= dict(zip(s.stiffness, c.stiffness, strict=True))
    tilt = tuple(s.tilt) if s.tilt else ()
    residual = sp.lambdify((s.q, s.qd, s.qdd, tilt), symbolic.equations_of_motion(pivot, n).subs(values), "numpy")
    rng = np.random.default_rng(n)
    for _ in range(5):
        q, v = rng.uniform(-3, 3, c.ndof), rng.normal(size=c.ndof)
        alpha = rng.uniform(-0.5, 0.5) if pivot == "tilt" else 0.0
        acc = equations_of_motion(c, alpha=alpha)(0.0, np.concatenate((q, v)))[c.ndof :]
        res = np.ravel(residual(q, v, acc, (alpha, rng.normal(), rng.normal()) if tilt else ()))
        assert np.abs(res).max() < 1e-12 * (1 + np.abs(acc).max()) * c.total_mass * c.total_length**2


def test_mass_matrix_is_batched():
    c = chain_of("cart", 3, seed=3)
    q = np.random.default_rng(0).normal(size=(4, 2, c.ndof))
    batch = mass_matrix_at(c, q)
    assert batch.shape == (4, 2, c.ndof, c.ndof)
    # the same elementwise products (cosines of the same differences) batched: at most a rounding, eps
    np.testing.assert_allclose(batch[2, 1], mass_matrix_at(c, q[2, 1]), rtol=1e-15)


# ---------------------------------------------------------------- conservation
@pytest.mark.slow
def test_energy_and_momentum_are_conserved_over_100_periods():
    c = pp.Chain.uniform(2, "cart")
    slowest = pp.natural_frequencies(c)[1]
    tr = sm.simulate(c, sm.excite_modes(c, 0.5), t_end=100 * 2 * np.pi / slowest, samples=500)  # rtol 1e-11
    e = tr.energy()
    assert np.abs(e - e[0]).max() / e[0] < 1e-9
    p = np.einsum("sj,sj->s", mass_matrix_at(c, tr.q)[:, 0, :], tr.qdot)
    assert np.abs(p).max() < 1e-10
    assert np.abs(tr.q[:, 1:]).max() > 0.5  # the motion is not small


@pytest.mark.slow
def test_constant_tilt_conserves_energy_about_the_tilted_equilibrium():
    c = chain_of("tilt", 3, seed=7).replace(stiffness=[4.0, 1.0, 2.0])
    alpha = 0.3
    q_eq = fsolve(lambda q: gradient(lambda x: potential_energy(c, x, alpha), q), np.full(3, alpha), xtol=1e-13)
    still = sm.simulate(c, q_eq, alpha=alpha, t_end=5.0, samples=50)
    assert np.abs(still.q - q_eq).max() < 1e-8
    assert 0 < q_eq[0] < alpha  # gravity pulls the top link back towards the vertical
    tr = sm.simulate(c, q_eq + 0.4, alpha=alpha, t_end=30.0, samples=500, rtol=1e-12)
    e = tr.energy()
    assert np.abs(e - e[0]).max() / e[0] < 1e-9


def test_prescribed_tilt_does_the_work_of_the_top_hinge():
    """dE/dt = dV/dalpha * alpha' = -k_r1 (theta_1 - alpha) alpha' for a moving platform."""
    c = pp.Chain.uniform(2, "tilt", stiffness=3.0)
    tr = sm.simulate(c, np.zeros(2), alpha=lambda t: 0.2 * np.sin(2.0 * t), t_end=10.0, samples=20001)
    power = -3.0 * (tr.q[:, 0] - tr.alpha) * 0.4 * np.cos(2.0 * tr.t)
    work = scipy.integrate.cumulative_trapezoid(power, tr.t, initial=0.0)
    e = tr.energy()
    assert np.abs(e - e[0]).max() > 0.01
    np.testing.assert_allclose(e - e[0], work, atol=1e-6)


# ---------------------------------------------------------------- spectra
@pytest.mark.parametrize("pivot", PIVOTS)
@pytest.mark.parametrize("n", [2, 3, 5])
def test_small_amplitude_spectrum_peaks_at_the_linear_frequencies(pivot, n):
    c = pp.Chain.uniform(n, pivot)
    linear = pp.natural_frequencies(c)[int(pivot == "cart") :]
    samples = int(40.0 * linear[-1] / np.pi * 1.5)
    tr = sm.simulate(c, sm.excite_modes(c, 1e-3), t_end=40.0, samples=samples, rtol=1e-8)
    peaks = sm.peak_frequencies(tr)
    assert peaks.size == n
    assert np.abs(peaks - linear).max() < 0.01 * tr.resolution


def test_spectrum_amplitude_of_a_sinusoid_and_a_chosen_coordinate():
    c = pp.Chain.fixed([1.0], [1.0])
    a = 1e-3
    tr = sm.simulate(c, [a], t_end=80.0, samples=1000, rtol=1e-10)
    spec = sm.spectrum(tr, 1 - 1)
    assert spec.amplitude.max() == pytest.approx(a, rel=2e-3)
    assert sm.peak_frequencies(tr, 1, coordinate=[2.0])[0] == pytest.approx(np.sqrt(9.81), rel=1e-5)
    np.testing.assert_allclose(sm.spectrum(tr, [2.0]).amplitude, 2 * spec.amplitude, rtol=1e-12)


def sampled(signal, duration=100.0, samples=4001):
    """A Trajectory of a single pendulum (3.13 rad/s, below the Nyquist frequency) whose angle is ``signal(t)``."""
    from pendpaper.nonlinear._integration import Trajectory

    t = np.linspace(0.0, duration, samples)
    q = signal(t)[:, None]
    return Trajectory(pp.Chain.fixed([1.0], [1.0]), t, q, np.zeros_like(q), np.zeros_like(t))


def test_the_window_keeps_side_lobes_below_105_db_beyond_its_main_lobe():
    """The Kaiser window (``KAISER_BETA = 14``): the spectrum of one sinusoid falls without a side lobe out to the
    main lobe's first zero, ``sqrt(1 + (beta / pi)^2) = 4.57`` resolution bins (``MAIN_LOBE = 4.6``), and beyond it
    stays below -105 dB of the peak (the documented side-lobe level; ``beta = 14`` gives about -106 dB); the
    peak is the sinusoid's amplitude to the window's scalloping at ``pad = 8`` (< 0.1%)."""
    w0 = 2.0
    tr = sampled(lambda t: 0.3 * np.sin(w0 * t + 0.4))
    spec = sm.spectrum(tr, 0)
    bins = (spec.frequencies - w0) / (2 * np.pi / tr.duration)  # distance from the tone, in resolution bins
    peak = spec.amplitude.max()
    assert peak == pytest.approx(0.3, rel=1e-3)
    falling = spec.amplitude[(bins >= 0) & (bins <= 4.5)]
    assert np.all(np.diff(falling) < 0)  # no side lobe inside the main lobe
    outside = spec.amplitude[(np.abs(bins) > 4.6) & (spec.frequencies > 0.2)]
    assert 20 * np.log10(outside.max() / peak) < -105


def test_peaks_closer_than_the_main_lobe_are_not_resolved():
    """``peak_frequencies`` skips a local maximum closer than ``MAIN_LOBE`` (4.6 bins) to a larger peak: of two
    tones 3 bins apart (whose spectrum has two local maxima) only the larger is returned, the other peak found
    being a side lobe beyond the main lobe; ten bins apart both are, each to a hundredth of a bin (the parabolic
    interpolation of the log spectrum)."""
    step = 2 * np.pi / 100.0
    for apart in (3, 10):
        tr = sampled(lambda t, a=apart: 1e-3 * (np.sin(2.0 * t) + 0.5 * np.sin((2.0 + a * step) * t)))
        peaks = sm.peak_frequencies(tr, 2, coordinate=0)
        if apart > 4.6:
            np.testing.assert_allclose(peaks, [2.0, 2.0 + apart * step], atol=0.01 * step)
        else:  # the larger tone, and a side lobe beyond the main lobe; not the smaller tone
            assert np.abs(peaks - 2.0).min() < 0.2 * step and np.diff(peaks)[0] > 4.6 * step, peaks
            assert np.abs(peaks - (2.0 + apart * step)).min() > step, peaks


# ---------------------------------------------------------------- backbones
@pytest.mark.parametrize("pivot", PIVOTS)
def test_small_amplitude_backbone_is_the_linear_frequency(pivot):
    """omega(A) = omega_lin (1 - c A^2 + ...): the shift quadruples when A doubles, and it softens."""
    c = pp.Chain.uniform(2, pivot)
    linear = pp.natural_frequencies(c)[int(pivot == "cart") :]
    for mode in (1, 2):
        b = sm.backbone(c, mode, [0.0, 1e-3, 2e-3])
        assert b.frequency[0] == pytest.approx(linear[mode - 1], rel=1e-13)
        shift = linear[mode - 1] - b.frequency[1:]
        assert 0 < shift[0] < 1e-5 * linear[mode - 1]
        assert shift[1] / shift[0] == pytest.approx(4.0, rel=1e-3)


@pytest.mark.slow
def test_single_pendulum_backbone_is_the_elliptic_integral():
    c = pp.Chain.fixed([2.0], [1.5])
    amps = np.array([1.2, 0.3, 0.8])  # any order
    b = sm.backbone(c, 1, amps)
    np.testing.assert_allclose(b.frequency / np.sqrt(9.81 / 1.5), simple_pendulum_ratio(amps), rtol=1e-8)
    np.testing.assert_allclose(b.q0[:, 0], amps)
    assert simple_pendulum_ratio(0.1) == pytest.approx(1 - 0.1**2 / 16, abs=1e-6)


@pytest.mark.slow
def test_pendulum_on_a_cart_backbone_matches_quadrature():
    """One link on a cart: with zero momentum the period is a one-dimensional quadrature."""
    m0, m1, ell, g, amp = 0.7, 1.3, 0.9, 9.81, 1.0
    c = pp.Chain.cart([m1], [ell], cart_mass=m0)
    mu = m1 / (m0 + m1)

    def integrand(phi):  # theta = A sin(phi), from T = 4 int_0^A sqrt(a(theta) / (2 (V(A) - V(theta)))) dtheta
        th = amp * np.sin(phi)
        inertia = m1 * ell**2 * (1 - mu * np.cos(th) ** 2)
        return np.sqrt(inertia / (2 * m1 * g * ell * (np.cos(th) - np.cos(amp)))) * amp * np.cos(phi)

    period = 4 * scipy.integrate.quad(integrand, 0, np.pi / 2, epsabs=1e-13, epsrel=1e-13)[0]
    assert sm.backbone(c, 1, [amp]).frequency[0] == pytest.approx(2 * np.pi / period, rel=1e-8)


@pytest.mark.slow
def test_backbone_orbit_is_periodic_at_large_amplitude():
    c = pp.Chain.uniform(2, "cart")
    b = sm.backbone(c, 2, [np.radians(40)])
    period = 2 * np.pi / b.frequency[0]
    assert np.abs(b.q0[0, 1:]).max() == pytest.approx(np.radians(40))
    tr = sm.simulate(c, b.q0[0], t_end=5 * period, samples=11)
    np.testing.assert_allclose(tr.q[::2], np.tile(b.q0[0], (6, 1)), atol=1e-7)
    assert np.abs(tr.q[1::2] + b.q0[0]).max() < 1e-7  # half a period later: the mirror image
    assert b.frequency[0] < 0.8 * pp.natural_frequencies(c)[2]


def test_backbone_on_a_chosen_link():
    c = pp.Chain.uniform(2, "fixed")
    b = sm.backbone(c, 1, [0.2], link=1)
    assert b.q0[0, 0] == pytest.approx(0.2)
    assert abs(b.q0[0, 1]) > 0.2


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda c: sm.simulate(c, [0.1, 0.2], t_end=1.0), r"q0 must hold 3 numbers .*\[0\.1, 0\.2\]"),
        (lambda c: sm.simulate(c, [0, 0.1, np.nan], t_end=1.0), r"q0 must be finite, got nan at index 2"),
        (lambda c: sm.simulate(c, [0, 0.1, 0.1], [1, 2], t_end=1.0), r"qdot0 must hold 3 numbers"),
        (lambda c: sm.simulate(c, [0, 0.1, 0.1], t_end=0.0), r"t_end must be > 0, got 0\.0"),
        (lambda c: sm.simulate(c, [0, 0.1, 0.1], t_end=1.0, samples=1), r"samples must be an integer >= 2, got 1"),
        (lambda c: sm.simulate(c, [0, 0.1, 0.1], t_end=1.0, method="Euler"), r"method must be one of .*'Euler'"),
        (lambda c: sm.simulate(c, [0, 0.1, 0.1], t_end=1.0, rtol=-1), r"rtol must be .* got -1"),
        (lambda c: sm.simulate(c, [0, 0.1, 0.1], t_end=1.0, alpha=0.1), r"alpha .* pivot='tilt', got 0\.1"),
        (lambda c: equations_of_motion(c, alpha=lambda t: t), r"alpha .* pivot='tilt', got a function"),
        (lambda c: sm.energy(c, np.zeros(5)), r"y must have last axis 2\*ndof = 6 .* shape \(5,\)"),
        (lambda c: mass_matrix_at(c, np.zeros(2)), r"q must have last axis ndof = 3, got shape \(2,\)"),
        (lambda c: sm.backbone(c, 0, [0.1]), r"mode must be an integer in 1\.\.2, got 0"),
        (lambda c: sm.backbone(c, 3, [0.1]), r"mode must be an integer in 1\.\.2, got 3"),
        (lambda c: sm.backbone(c, 1, [0.1, 3.2]), r"amplitudes must be angles in \[0, pi\) rad, got \[0\.1, 3\.2\]"),
        (lambda c: sm.backbone(c, 1, [0.1], link=3), r"link must be an integer in 1\.\.2, got 3"),
        (lambda c: sm.excite_modes(c, -0.1), r"amplitude must be > 0, got -0\.1"),
        (lambda c: sm.excite_modes(c, 0.1, [1, 4]), r"modes\[1\] must be a mode number in 1\.\.2, got 4"),
        (lambda c: simple_pendulum_ratio(-1.0), r"amplitude must be angles in \[0, pi\) rad, got -1\.0"),
    ],
)
def test_bad_input_raises_naming_parameter_and_value(call, match):
    with pytest.raises(ValueError, match=match):
        call(pp.Chain.uniform(2, "cart"))


def test_bad_spectrum_input():
    c = pp.Chain.uniform(2, "fixed")
    tr = sm.simulate(c, [0.01, 0.01], t_end=10.0, samples=200, rtol=1e-8)
    with pytest.raises(ValueError, match=r"coordinate must be 'bottom-x', an index 0\.\.1 .* got 'top-x'"):
        sm.spectrum(tr, "top-x")
    with pytest.raises(ValueError, match=r"coordinate must be an integer in 0\.\.1, got 2"):
        sm.spectrum(tr, 2)
    with pytest.raises(ValueError, match=r"pad must be an integer >= 1, got 0"):
        sm.spectrum(tr, pad=0)
    with pytest.raises(ValueError, match=r"count must be an integer >= 1, got 0"):
        sm.peak_frequencies(tr, 0)
    with pytest.raises(TypeError, match=r"trajectory must be a Trajectory"):
        sm.spectrum(tr.q)
    coarse = sm.simulate(c, [0.01, 0.01], t_end=10.0, samples=12, rtol=1e-8)
    with pytest.raises(ValueError, match=r"trajectory sampling is too coarse: Nyquist frequency 3\.456 rad/s"):
        sm.spectrum(coarse)
