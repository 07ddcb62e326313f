"""Horizontal-position model, ground transmissibility and cart force response with light damping."""

import numpy as np
import pytest
from scipy.linalg import eigh

import pendpaper as pp
from pendpaper.continuum import uniform_chain
from pendpaper.model import horizontal_displacements
from pendpaper.model._coordinates import dof_masses, mass_spring_line
from pendpaper.response import Structural, ViscousLinks, cart_force_response, ground_transmissibility
from pendpaper.response._ground import loglog_slope

CHAINS = [
    pp.Chain.fixed([1.0, 2.0, 0.5], [0.7, 1.0, 1.3]),
    pp.Chain.cart([1.0, 2.0, 0.5], [0.7, 1.0, 1.3], cart_mass=0.8),
    pp.Chain.tilt([1.0, 2.0, 0.5], [0.7, 1.0, 1.3], stiffness=[3.0, 0.5, 2.0]),
]
LIGHT = (Structural(1e-3), ViscousLinks(1e-5))


@pytest.mark.parametrize("chain", CHAINS, ids=lambda c: c.pivot)
def test_mass_spring_line_has_the_papers_frequencies(chain):
    pm = mass_spring_line(chain)
    dof = slice(1, None) if chain.pivot != "cart" else slice(None)
    w2 = eigh(pm.stiffness[dof, dof], np.diag(pm.masses[dof]), eigvals_only=True)
    assert np.allclose(np.sqrt(np.clip(w2, 0, None)), pp.natural_frequencies(chain), atol=1e-7)
    assert np.allclose(pm.stiffness @ np.ones(chain.n + 1), 0.0, atol=1e-12)  # rigid translation is free


@pytest.mark.parametrize("chain", CHAINS, ids=lambda c: c.pivot)
def test_positions_carry_the_kinetic_energy(chain):
    md = pp.modes(chain)
    x = horizontal_displacements(chain, md.shapes)
    masses = dof_masses(chain)
    assert np.allclose(x.T @ (masses[:, None] * x), np.eye(chain.ndof), atol=1e-10)
    assert np.allclose(horizontal_displacements(chain, md.shapes[:, 1]), x[:, 1])


@pytest.mark.parametrize("n", [1, 2, 3, 4])
@pytest.mark.parametrize("damping", LIGHT, ids=type)
def test_rolloff_is_omega_to_minus_2n(n, damping):
    chain = uniform_chain(n, 1.0, 1.0)
    top = pp.natural_frequencies(chain)[-1]
    band = np.geomspace(10 * top, 100 * top, 50)
    slope = loglog_slope(band, ground_transmissibility(chain, band, damping))
    assert abs(slope + 2 * n) < 0.1, slope


@pytest.mark.parametrize("n", [1, 2, 3])
def test_viscous_links_end_the_rolloff_above_one_over_beta(n):
    beta = 1.0  # s; far above 1 / beta every dashpot transmits like a spring of stiffness omega beta k
    band = np.geomspace(1e3, 1e4, 20)
    slope = loglog_slope(band, ground_transmissibility(uniform_chain(n, 1.0, 1.0), band, ViscousLinks(beta)))
    assert abs(slope + n) < 0.1, slope


@pytest.mark.parametrize("chain", [CHAINS[0], CHAINS[2]], ids=lambda c: c.pivot)
def test_resonance_peaks_at_the_natural_frequencies(chain):
    for w_r in pp.natural_frequencies(chain):
        grid = w_r * np.linspace(0.99, 1.01, 4001)
        h = np.abs(ground_transmissibility(chain, grid, Structural(1e-3)))
        assert grid[np.argmax(h)] == pytest.approx(w_r, rel=1e-5)
        assert h.max() > 10 * h[0]


@pytest.mark.parametrize("damping", LIGHT, ids=type)
def test_unit_static_gain(damping):
    for chain in (CHAINS[0], CHAINS[2]):
        h = ground_transmissibility(chain, [0.0, 1e-6], damping)
        assert h[0] == pytest.approx(1.0, abs=1e-12)  # the response's accuracy (test_response_accuracy)
        assert h[1] == pytest.approx(1.0, abs=1e-9)
        assert ground_transmissibility(chain, 0.0, damping, bob=1)[0] == pytest.approx(1.0, abs=1e-12)


def test_cart_receptance_zeros_are_the_fixed_chain_and_poles_the_cart_chain():
    chain = CHAINS[1]
    fixed = pp.natural_frequencies(chain.replace(pivot="fixed"))
    r = cart_force_response(chain, fixed, Structural(0.0))
    assert np.allclose(r[:, 0], 0.0, atol=1e-12)  # antiresonances: the cart held still by the chain
    near_pole = pp.natural_frequencies(chain)[1] * (1 + 1e-6)
    assert abs(cart_force_response(chain, near_pole, Structural(0.0))[0, 0]) > 1e3


def test_cart_moves_as_the_whole_system_slowly_and_alone_quickly():
    chain = CHAINS[1]
    slow, fast = 1e-3, 1e4
    r = cart_force_response(chain, [slow, fast], ViscousLinks(1e-6))
    assert r[0, 0] * slow**2 == pytest.approx(-1 / (chain.cart_mass + chain.total_mass), rel=1e-5)
    assert r[1, 0] * fast**2 == pytest.approx(-1 / chain.cart_mass, rel=1e-5)
    assert np.allclose(r[0], r[0, 0], rtol=1e-5)  # slowly, everything moves together


@pytest.mark.parametrize("chain", [CHAINS[0], CHAINS[2]], ids=lambda c: c.pivot)
def test_far_above_the_resonances_the_response_underflows_to_zero(chain):
    """``-m omega^2`` swamps everything: the bobs stand still (0, not an overflow error or NaN), and the platform
    sensor reads the frame turning beneath them (``-Lambda_b``); the hinged chain's refinement stays out of it."""
    far = [1e200, 1e300]  # the receptance -1 / (m omega^2) itself below the double range
    assert np.all(ground_transmissibility(chain, far, Structural(1e-3)) == 0)
    assert np.all(pp.response.force_response(chain, far, Structural(1e-3)) == 0)
    if chain.pivot == "tilt":
        assert np.all(pp.response.tilt_transmissibility(chain, far, Structural(1e-3)) == 0)
        reading = pp.response.tilt_sensor_reading(chain, [1e100, 1e150], Structural(1e-3))
        assert np.allclose(reading, -chain.total_length, rtol=1e-12, atol=0)  # solved: the response's accuracy


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: Structural(-0.1), "eta must be >= 0, got -0.1"),
        (lambda: ViscousLinks(float("nan")), "beta must be finite, got nan"),
        (lambda: ground_transmissibility(CHAINS[0], [-1.0], Structural(0.01)), "omega must be finite"),
        (lambda: ground_transmissibility(CHAINS[0], [1.0], Structural(0.01), bob=4),
         "bob must be a bob number in 1..3"),
        (lambda: ground_transmissibility(CHAINS[1], [1.0], Structural(0.01)), "got pivot='cart'"),
        (lambda: cart_force_response(CHAINS[0], [1.0], Structural(0.01)), "pivot='cart' for a force"),
        (lambda: cart_force_response(CHAINS[1], [0.0, 1.0], Structural(0.01)), r"omega must be finite .* > 0"),
        (lambda: loglog_slope([1.0, 2.0], [1.0]), "response must be non-zero with one value per omega"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


@pytest.mark.parametrize("pivot", ["fixed", "cart", "tilt"])
def test_an_undamped_drive_within_16_n_eps_of_a_resonance_is_refused(pivot):
    """``RESONANCE_ULPS``: an undamped drive whose ``omega^2`` is within ``16 n eps`` of a squared natural frequency
    (relative to it; for a tilt chain, whose banded solver is accurate relative to the highest mode, relative to
    the highest's square) is at the resonance and refused; ``4 n eps`` off is refused, ``64 n eps`` off answered
    (large, finite).  So mode 1 of the tilt chain is refused ``4 n eps omega_3^2`` off, several times ``16 n eps``
    of its own square."""
    from pendpaper.response import force_response

    chain = pp.Chain.uniform(3, pivot)
    w = pp.natural_frequencies(chain)
    w = w[w > 0]
    response = cart_force_response if pivot == "cart" else lambda c, x, d: force_response(c, x, d, at=1)
    eps, n = np.finfo(float).eps, chain.ndof
    for j in range(w.size):
        scale = w[-1] ** 2 if pivot == "tilt" else w[j] ** 2
        for offset, refused in ((4, True), (64, False)):
            drive = np.sqrt(w[j] ** 2 + offset * n * eps * scale)
            if refused:
                with pytest.raises(ValueError, match=rf"the frequency of mode {j + 1}"):
                    response(chain, [drive], Structural(0.0))
            else:
                assert np.isfinite(response(chain, [drive], Structural(0.0))).all()
