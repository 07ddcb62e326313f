"""Frequency units: ``unit="rad/s"`` (default) or ``"Hz"`` wherever a frequency goes in or comes out."""

import re

import numpy as np
import pytest

import pendpaper as pp
from pendpaper import response
from pendpaper.response._tilt import tilt_apparent_acceleration
from pendpaper.sweep._vary import chain_at

CHAIN = pp.Chain.fixed([22.1, 21.8, 39.6, 39.6], [0.416, 0.277, 0.341, 0.59], g=9.80665)  # the aLIGO quad


def test_a_single_pendulum_in_hz_is_sqrt_g_over_l_over_two_pi():
    f = pp.natural_frequencies(pp.Chain.fixed([2.0], [0.25]), unit="Hz")
    assert f[0] == pytest.approx(np.sqrt(9.81 / 0.25) / (2 * np.pi), rel=1e-15)


def test_modes_and_sweeps_in_hz():
    w = pp.natural_frequencies(CHAIN)
    md = pp.modes(CHAIN, unit="Hz")
    assert np.allclose(md.frequencies * 2 * np.pi, w, rtol=1e-15, atol=0)
    assert np.array_equal(md.shapes, pp.modes(CHAIN).shapes)
    hz = pp.sweep.vary(CHAIN, "mass", [20.0, 30.0], link=1, unit="Hz")
    for row, m in zip(hz, [20.0, 30.0], strict=True):
        direct = pp.natural_frequencies(chain_at(CHAIN, "mass", m, link=1))
        assert np.allclose(row * 2 * np.pi, direct, rtol=1e-14, atol=0)
    dense = pp.sweep.vary(CHAIN, "g", [9.80665], method="dense", unit="Hz")
    assert np.allclose(dense[0] * 2 * np.pi, w, rtol=1e-12)


def test_the_aligo_quad_modes_in_hz():
    """The issue's numbers: 0.4396, 0.9905, 1.9768, 3.3827 Hz."""
    assert pp.natural_frequencies(CHAIN, unit="Hz").round(4).tolist() == [0.4396, 0.9905, 1.9768, 3.3827]


@pytest.mark.parametrize("function", [response.ground_transmissibility, response.inertial_sensor_response])
def test_response_omega_in_hz(function):
    f = np.array([0.1, 0.7, 3.0, 40.0])
    damping = response.Structural(1e-3)
    assert np.array_equal(function(CHAIN, f, damping, unit="Hz"), function(CHAIN, 2 * np.pi * f, damping))


def test_tilt_and_cart_responses_take_hz():
    tilt = pp.Chain.tilt([1.0, 2.0], [0.5, 1.0], stiffness=[2.0, 1.0])
    cart = pp.Chain.cart([1.0, 2.0], [0.5, 1.0], cart_mass=1.5)
    f, d = np.array([0.2, 5.0]), response.ViscousLinks(1e-3)
    for function, c in [(response.tilt_transmissibility, tilt), (response.tilt_sensor_reading, tilt),
                        (tilt_apparent_acceleration, tilt), (response.cart_force_response, cart)]:
        assert np.array_equal(function(c, f, d, unit="Hz"), function(c, 2 * np.pi * f, d)), function


def test_backbone_frequency_in_hz_at_zero_amplitude_is_the_linear_mode():
    one = pp.Chain.fixed([1.0], [1.0])
    b = pp.nonlinear.backbone(one, 1, [0.0], unit="Hz")
    assert b.frequency[0] == pytest.approx(np.sqrt(9.81) / (2 * np.pi), rel=1e-12)


@pytest.mark.parametrize("call", [
    lambda u: pp.natural_frequencies(CHAIN, unit=u),
    lambda u: pp.modes(CHAIN, unit=u),
    lambda u: pp.sweep.vary(CHAIN, "g", [9.81], unit=u),
    lambda u: response.ground_transmissibility(CHAIN, [1.0], response.Structural(0.0), unit=u),
    lambda u: pp.nonlinear.backbone(CHAIN, 1, [0.0], unit=u),
])
@pytest.mark.parametrize("unit", ["rad", "Hertz", "kHz", None, 1.0])
def test_a_bad_unit_is_refused_naming_it(call, unit):
    with pytest.raises(ValueError if isinstance(unit, str) else TypeError,
                       match=r"unit must be one of \('rad/s', 'Hz'\), got " + re.escape(repr(unit))):
        call(unit)


@pytest.mark.parametrize(("spelled", "unit"), [("hz", "Hz"), ("HZ", "Hz"), ("Rad/S", "rad/s")])
def test_a_unit_is_read_in_any_case(spelled, unit):
    assert np.array_equal(pp.natural_frequencies(CHAIN, unit=spelled), pp.natural_frequencies(CHAIN, unit=unit))
    assert np.array_equal(pp.sweep.vary(CHAIN, "g", [9.81], unit=spelled), pp.sweep.vary(CHAIN, "g", [9.81], unit=unit))


def test_a_bad_frequency_in_hz_is_refused_naming_omega():
    with pytest.raises(ValueError, match="omega must be finite frequencies >= 0 Hz"):
        response.ground_transmissibility(CHAIN, [-1.0], response.Structural(0.0), unit="Hz")
    with pytest.raises(TypeError, match="omega must be finite frequencies"):
        response.ground_transmissibility(CHAIN, "x", response.Structural(0.0), unit="Hz")
