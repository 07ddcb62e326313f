"""The whole suspension (:mod:`pendpaper.response._suspension`): massive fibres, thermoelastic loss, vertical springs.

Each against an independent statement: the limits of the fibre's spring (the string's violin modes, the pendulum
shortened by its bending lengths, the massless link), Zener's relaxation peak, the vertical chain's springs, the
fluctuation-dissipation theorem for one vertical mass, and the refusals naming their parameter.
"""

import numpy as np
import pytest
from scipy.constants import k as k_B

import pendpaper as pp
from pendpaper import response

TENSION, LENGTH, MU = 97.1, 0.59, 2.9e-4  # N per fibre, m, kg/m: aLIGO's fibres
EI = 72e9 * np.pi * 4e-4**4 / 4  # N m^2: silica, bending at its 400 um ends


def fiber(ei=EI, loss=0.0, mu=MU):
    return response.Fiber(4, mu, ei, response.Structural(loss))


def test_the_static_fibre_is_a_pendulum_shortened_by_its_bending_lengths():
    """``k(0) = N T / (l - 2 d)``, ``d = sqrt(E I / T)``; with a loss angle ``phi`` the bending length grows as
    ``sqrt(1 + i phi)``, so ``Im k / Re k = phi d / (l - 2 d)`` to first order: the dilution ``(l - 2 d) / d``."""
    d = np.sqrt(EI / TENSION)
    k = fiber(loss=1e-6).stiffness(0.0, TENSION, LENGTH)[0]
    assert k.real == pytest.approx(4 * TENSION / (LENGTH - 2 * d), rel=1e-11)
    assert k.imag / k.real == pytest.approx(1e-6 * d / (LENGTH - 2 * d), rel=1e-5)


def test_a_light_fibre_is_the_point_mass_link_and_a_limp_one_a_string():
    """A fibre of negligible mass is the static spring at every frequency (to ``(kappa l)^2 / 3``); without bending
    stiffness its violin modes are the string's ``p / (2 l) sqrt(T / mu)``, and with it a little higher, each
    a pole of :meth:`~pendpaper.response.Fiber.stiffness`."""
    w = 2 * np.pi * np.array([1.0, 100.0, 1000.0])
    light = fiber(mu=1e-12).stiffness(w, TENSION, LENGTH)
    static = fiber(mu=1e-12).stiffness(0.0, TENSION, LENGTH)[0]
    kl2 = (w * np.sqrt(1e-12 / TENSION) * LENGTH) ** 2
    assert np.all(np.abs(light / static - 1) <= kl2 / 2)  # the fibre's mass, a third of it moving: (kappa l)^2 / 3
    string = np.arange(1, 4) / (2 * LENGTH) * np.sqrt(TENSION / MU)
    assert np.allclose(fiber(ei=1e-16).violin_frequencies(TENSION, LENGTH, 3), string, rtol=1e-8)
    violins = fiber().violin_frequencies(TENSION, LENGTH, 3)
    assert np.all(violins > string) and np.all(violins < string * LENGTH / (LENGTH - 2 * np.sqrt(EI / TENSION)))
    for f in violins:  # |k| passes through infinity: the sign of 1 / k changes across each
        inverse = 1 / fiber().stiffness(2 * np.pi * f * np.array([1 - 1e-9, 1 + 1e-9]), TENSION, LENGTH).real
        assert inverse[0] * inverse[1] < 0


def test_the_violin_modes_are_the_beaded_strings():
    """An independent model: the fibres' mass as 600 beads on a string at their tension (a hanging chain of
    pendpaper's), its lowest modes above the test mass's pendulum modes against the limp fibre's, to the bead
    discretization's ``(p pi / (beads + 1))^2 / 24`` (each bead the mass of its spacing)."""
    beads = 600
    mass = 4 * MU * LENGTH
    chain = pp.Chain.fixed([*[mass / (beads + 1)] * beads, 1e9], [LENGTH / (beads + 1)] * (beads + 1),
                           g=4 * TENSION / 1e9)  # a test mass so heavy that it is held: the string's ends fixed
    f = pp.natural_frequencies(chain, k=4, unit="Hz")[1:]  # the first is the heavy mass swinging
    expected = fiber(ei=1e-16).violin_frequencies(TENSION, LENGTH, 3)
    p = np.arange(1, 4)
    assert np.allclose(f / expected, 1, atol=np.max((p * np.pi / beads) ** 2 / 24) * 2 + 1e-6), f / expected


def test_the_relaxation_peaks_at_one_over_tau():
    """Zener's peak: ``eta + delta / 2`` at ``omega tau = 1``, ``eta + delta omega tau`` far below it and
    ``eta + delta / (omega tau)`` far above; the factors are ``1 + i eta(omega)`` on every link."""
    loss = response.Anelastic([1e-6, 2e-6], delta=[4e-6, 0.0], tau=[0.01, 0.0])
    eta = loss.loss([100.0, 1e-3, 1e7], 2)
    assert eta[0, 0] == pytest.approx(1e-6 + 2e-6, rel=1e-15)
    assert eta[1, 0] == pytest.approx(1e-6 + 4e-6 * 1e-5, rel=1e-9)
    assert eta[2, 0] == pytest.approx(1e-6 + 4e-6 / 1e5, rel=1e-9)
    assert np.all(eta[:, 1] == 2e-6)
    a, b = loss.factors(np.array([100.0]), np.ones(2))
    assert np.array_equal(a, 1 + 1j * eta[:1]) and a is b
    assert not loss.uniform()


def test_the_vertical_chain_has_the_vertical_springs():
    """:meth:`~pendpaper.response.Suspension.vertical_chain`: the same masses, link ``j``'s spring
    ``g T_j / l_j`` the given ``kv_j`` (to rounding), and the vertical loss."""
    quad = pp.Chain.fixed([22.1, 21.8, 39.6, 39.6], [0.416, 0.277, 0.341, 0.59], g=9.80665)
    kv = np.array([3400.0, 3900.0, 5200.0, 7.3e4])
    sus = response.Suspension(response.Structural(1e-6), vertical=kv, vertical_loss=response.Structural(1e-4))
    chain, loss = sus.vertical_chain(quad)
    assert np.array_equal(chain.masses, quad.masses) and loss is sus.vertical_loss
    assert np.allclose(chain.g * chain.hanging_mass / chain.lengths, kv, rtol=1e-15)


def test_the_vertical_thermal_noise_of_one_mass_is_the_fdt():
    """One mass on a vertical spring ``kv (1 + i eta)``: ``S_z = 4 k_B T eta kv / (omega ((kv - m omega^2)^2 +
    (eta kv)^2))``; the total along a beam tilted by ``theta`` is ``sqrt(S_x + theta^2 S_z)``."""
    one = pp.Chain.fixed([40.0], [0.6])
    sus = response.Suspension(response.Structural(1e-6), vertical=[4e4], vertical_loss=response.Structural(1e-4),
                              coupling=1e-3)
    w = 2 * np.pi * np.array([1.0, 5.0, 30.0, 300.0])
    z = response.thermal_noise(one, w, sus, temperature=290.0, direction="vertical")
    expected = np.sqrt(4 * k_B * 290.0 * 1e-4 * 4e4 / (w * ((4e4 - 40.0 * w**2) ** 2 + 16.0)))
    assert np.allclose(z, expected, rtol=1e-12)
    x = response.thermal_noise(one, w, sus, temperature=290.0)
    assert np.array_equal(x, response.thermal_noise(one, w, response.Structural(1e-6), temperature=290.0))
    total = response.thermal_noise(one, w, sus, temperature=290.0, direction="total")
    assert np.allclose(total, np.sqrt(x**2 + 1e-6 * z**2), rtol=1e-15)


def test_the_refusals_name_their_parameter():
    one = pp.Chain.fixed([40.0], [0.6])
    plain = response.Structural(1e-6)
    with pytest.raises(ValueError, match="direction must be one of"):
        response.thermal_noise(one, 1.0, plain, direction="sideways")
    with pytest.raises(ValueError, match="needs damping to be a Suspension with vertical springs"):
        response.thermal_noise(one, 1.0, plain, direction="total")
    unknown = response.Suspension(plain, vertical=[4e4], coupling=float("nan"))
    with pytest.raises(ValueError, match="coupling"):
        response.thermal_noise(one, 1.0, unknown, direction="total")
    assert response.thermal_noise(one, 1.0, unknown, direction="vertical")[0] == 0.0  # no vertical loss
    with pytest.raises(ValueError, match="vertical must hold one stiffness per link"):
        response.Suspension(plain, vertical=[1.0, 2.0]).vertical_chain(one)
    with pytest.raises(ValueError, match="vertical must be"):
        response.Suspension(plain).vertical_chain(one)
    with pytest.raises(ValueError, match="vertical must be > 0"):
        response.Suspension(plain, vertical=[-1.0])
    with pytest.raises(pp.ArgumentTypeError, match="horizontal must be a damping model"):
        response.Suspension("lossy")
    with pytest.raises(pp.ArgumentTypeError, match="fiber must be a Fiber"):
        response.Suspension(plain, fiber=1.0)
    with pytest.raises(pp.ArgumentTypeError, match="loss must be one Anelastic or Structural"):
        response.Fiber(4, MU, EI, response.Structural([1e-6, 1e-6]))
    with pytest.raises(ValueError, match="linear_density must be > 0"):
        response.Fiber(4, 0.0, EI, plain)
    with pytest.raises(ValueError, match="damping must not depend on frequency for quality factors"):
        response.quality_factors(one, response.Anelastic(1e-6, 1e-6, 1e-2))
    with pytest.raises(ValueError, match="lengths must be given"):
        response.Suspension(plain, fiber=fiber()).factors(np.ones(1), np.ones(1))
