"""Bad input: one error contract at every entry, the shared checks that keep it, and input that used to hang.

The contract (``pendpaper._validation``): an argument of the wrong type raises :class:`pendpaper.ArgumentTypeError`,
a :class:`TypeError` that is not a :class:`ValueError`; a wrong value raises a :class:`ValueError` that is not a
:class:`TypeError`; each message names the argument and quotes the value.  :data:`ENTRIES` holds it at every
public entry (and at the private ones a notebook calls): one row per argument checked, so a new entry is one row.
The rules themselves (which integers are integers, which arrays are numbers) are tested once, on the checks.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Callable
from types import FunctionType, ModuleType
from typing import Any

import numpy as np
import pytest

import pendpaper as pp
from pendpaper import (
    claims,
    continuum,
    design,
    feedback,
    figures,
    modal,
    model,
    nonlinear,
    parametric,
    published,
    response,
    sweep,
    symbolic,
    testing,
    veering,
)
from pendpaper._validation import (
    finite,
    finite_array,
    instance,
    integer,
    integers,
    last_axis,
    positive,
    positive_array,
    real_array,
    strings,
)
from pendpaper.continuum import uniform_chain
from pendpaper.figures.draw import draw_chain
from pendpaper.figures.style import new_figure
from pendpaper.nonlinear import branching_family
from pendpaper.nonlinear._model import equations_of_motion
from pendpaper.published._registry import chain_for
from pendpaper.veering import link_mode

NUMPY_INTEGERS = [np.int64(2), np.int32(2), np.uint8(2), np.array(2)]
FIXED, CART, TILT = pp.Chain.uniform(2, "fixed"), pp.Chain.uniform(2, "cart"), pp.Chain.uniform(2, "tilt")
LOSS = response.Structural(0.1)
EYE = np.eye(4)
TRAJECTORY = nonlinear.simulate(FIXED, [0.01, 0.01], t_end=5.0, samples=64)
SWEEP = veering.ModeSweep.of(pp.Chain.uniform(3, "fixed"), "mass", [1.0, 2.0, 3.0], link=2)
_, (AXES,) = new_figure()
Q = symbolic.chain_symbols("fixed", 1).q[0]
LQR = feedback.lqr(CART)
DAMPING = feedback.active_damping(FIXED, [1.0])


# ---------------------------------------------------------------------------------------------- the checks
def test_a_type_error_is_not_a_value_error():
    assert issubclass(pp.ArgumentTypeError, TypeError) and not issubclass(pp.ArgumentTypeError, ValueError)


@pytest.mark.parametrize("value", [2, *NUMPY_INTEGERS])
def test_integer_accepts_python_and_numpy_integers(value):
    out = integer("k", value, low=1, high=3)
    assert out == 2 and type(out) is int


@pytest.mark.parametrize(
    ("value", "kwargs", "error", "message"),
    [
        (True, {}, TypeError, "k must be an integer, got True"),
        (np.True_, {"low": 0}, TypeError, "k must be an integer >= 0, got np.True_"),
        (2.0, {"low": 1}, TypeError, "k must be an integer >= 1, got 2.0"),
        (np.float64(1.7), {"high": 3}, TypeError, "k must be an integer <= 3, got np.float64(1.7)"),
        ("12", {"low": 0}, TypeError, "k must be an integer >= 0, got '12'"),
        (np.array([2]), {}, TypeError, "k must be an integer, got array([2])"),
        (None, {}, TypeError, "k must be an integer, got None"),
        (4, {"low": 1, "high": 3, "what": "a link number"}, ValueError, "k must be a link number in 1..3, got 4"),
        (np.int64(0), {"low": 1, "high": 3}, ValueError, "k must be an integer in 1..3, got np.int64(0)"),
    ],
)
def test_integer_refuses_naming_the_parameter_and_value(value, kwargs, error, message):
    with pytest.raises(error) as info:
        integer("k", value, **kwargs)
    assert str(info.value) == message and isinstance(info.value, TypeError) == (error is TypeError)


@pytest.mark.parametrize(
    ("counts", "error", "message"),
    [
        ([1.7], TypeError, "counts[0] must be an integer >= 0, got 1.7"),
        ([1, 2.0], TypeError, "counts[1] must be an integer >= 0, got 2.0"),
        ([1, -1], ValueError, "counts[1] must be an integer >= 0, got -1"),
        (["1"], TypeError, "counts[0] must be an integer >= 0, got '1'"),
        ("12", TypeError, "counts must be a sequence of integers >= 0, got '12'"),
        (3, TypeError, "counts must be a sequence of integers >= 0, got 3"),
        (np.array(3), TypeError, "counts must be a sequence of integers >= 0, got array(3)"),
    ],
)
def test_integers_are_a_sequence_of_integers(counts, error, message):
    with pytest.raises(error) as info:
        integers("counts", counts, low=0)
    assert str(info.value) == message and isinstance(info.value, TypeError) == (error is TypeError)
    assert integers("counts", np.arange(3), low=0) == [0, 1, 2]


def test_real_number_checks():
    assert finite("x", np.float32(0.5)) == 0.5 and finite("x", np.array(-3)) == -3.0
    assert positive("x", 0, allow_zero=True) == 0.0
    for value, message in [(True, "x must be a real number, got True"), ("1", "x must be a real number, got '1'"),
                           (1j, "x must be a real number, got 1j")]:
        with pytest.raises(TypeError, match=re.escape(message)):
            finite("x", value)
    for call, message in [(lambda: finite("x", np.nan), "x must be finite, got nan"),
                          (lambda: positive("x", 0), "x must be > 0, got 0"),
                          (lambda: positive("x", -1, allow_zero=True), "x must be >= 0, got -1")]:
        with pytest.raises(ValueError, match=re.escape(message)) as info:
            call()
        assert not isinstance(info.value, TypeError)


def test_array_checks():
    np.testing.assert_array_equal(finite_array("v", [1, 2.5]), [1.0, 2.5])
    already = np.array([1.0, 2.0])
    assert real_array("v", already) is already  # no copy of an array the package made (the solvers' inner loops)
    assert finite_array("v", already) is not already  # a copy, to keep
    for value in ["ab", [1, "a"], [True], [1, 1j], [None, 1.0]]:
        with pytest.raises(TypeError, match=rf"^v must be a sequence of real numbers, got {re.escape(repr(value))}$"):
            finite_array("v", value)
    for call, message in [(lambda: finite_array("v", [1, np.inf]), r"v must be finite, got inf at index 1 of \[1, "),
                          (lambda: positive_array("v", [1, -2]), r"v must be > 0, got -2.0 at index 1 of \[1, -2\]"),
                          (lambda: finite_array("v", [[1.0]]), r"v must be one-dimensional \(one value per link\)"),
                          (lambda: finite_array("v", [[1.0], [1.0, 2.0]]), r"v must be .* \(not ragged\)"),
                          (lambda: last_axis("q", [[0.0, 1.0]], 3, "ndof = 3"), r"q must have last axis ndof = 3"),
                          (lambda: last_axis("q", [[0.0, np.nan]], 2, "ndof = 2"), r"q must be finite, got nan at "
                                                                                   r"index \(0, 1\)")]:
        with pytest.raises(ValueError, match=message) as info:
            call()
        assert not isinstance(info.value, TypeError)


def test_strings_and_instances():
    assert strings("ids", ("a", "b")) == ["a", "b"] and instance("x", 3, int, "an int") == 3
    for call, message in [(lambda: strings("ids", "ab"), "ids must be a sequence of strings, got 'ab'"),
                          (lambda: strings("ids", ["a", 3]), "ids[1] must be a string, got 3"),
                          (lambda: instance("x", "3", int, "an int"), "x must be an int, got '3'")]:
        with pytest.raises(pp.ArgumentTypeError, match=re.escape(message)):
            call()


# ---------------------------------------------------------------------------------------------- every entry
Row = tuple[Callable[..., Any], dict[str, Any], str, Any, Any]
ENTRIES: list[Row] = [  # (function, its other arguments, the argument checked, a wrong type, a wrong value or None)
    # model
    (pp.Chain, {"pivot": "fixed", "lengths": [1.0]}, "masses", "ab", [-1.0]),
    (pp.Chain, {"masses": [1.0], "lengths": [1.0]}, "pivot", 3, "hinged"),
    (pp.Chain.fixed, {"masses": [1.0]}, "lengths", {1.0}, [0.0]),
    (pp.Chain.fixed, {"masses": [1.0], "lengths": [1.0]}, "g", "9.81", -9.81),
    (pp.Chain.cart, {"masses": [1.0], "lengths": [1.0]}, "cart_mass", "1", -1.0),
    (pp.Chain.tilt, {"masses": [1.0], "lengths": [1.0]}, "stiffness", "k", -1.0),
    (pp.Chain.uniform, {"pivot": "fixed"}, "n", 2.0, 0),
    (pp.Chain.uniform, {"n": 2, "pivot": "fixed"}, "mass", "1", 0.0),
    (FIXED.with_link, {"mass": 2.0}, "link", 1.5, 3),
    (FIXED.with_link, {"link": 1}, "length", "2", -2.0),
    (FIXED.add_links, {}, "count", 1.0, -1),
    (FIXED.add_links, {"count": 1}, "where", 1, "middle"),
    (FIXED.replace, {}, "g", "x", 0.0),
    (model.ChainArrays.from_chain, {}, "chain", "c", None),
    (model.ChainArrays.from_chain, {"chain": FIXED}, "points", 1.5, -1),
    (model.horizontal_displacements, {"chain": FIXED}, "shapes", "ab", [0.0, 0.0, 0.0]),
    (model.horizontal_displacements, {"shapes": [0.0, 0.0]}, "chain", [1.0], None),
    (model.relative_positions, {"theta": [[0.1], [0.2]]}, "lengths", "ab", None),
    (model.relative_positions, {"lengths": [1.0, 1.0]}, "theta", "ab", [0.1, 0.2]),
    (model.mass_spring_line, {}, "chain", "c", None),
    (model.dof_masses, {}, "chain", 2, None),
    (model.angle_mass_matrix, {}, "chain", None, None),
    (model.gravity_stiffness, {}, "chain", [1.0], None),
    (model.hinge_stiffness, {}, "chain", "t", None),
    (model.hinge_difference, {}, "n", 2.0, 0),
    (model.bob_positions, {"chain": FIXED}, "q", "ab", [0.1]),
    (model.bob_positions, {"q": [0.0, 0.0]}, "chain", 1, None),
    # modal
    (pp.natural_frequencies, {}, "chain", "chain", None),
    (pp.natural_frequencies, {"chain": CART}, "k", 1.0, 4),
    (pp.natural_frequencies, {"chain": CART}, "method", 1, "fast"),
    (pp.natural_frequencies, {"chain": CART}, "unit", 1, "kHz"),
    (pp.natural_frequencies, {"chain": CART}, "workers", 2.0, 0),
    (pp.modes, {}, "chain", None, None),
    (pp.modes, {"chain": TILT}, "k", "1", 0),
    (pp.modes, {"chain": TILT}, "unit", b"Hz", "hz!"),
    (modal.reduced_chain, {}, "chain", "c", None),
    (modal.batch_frequencies, {}, "arrays", FIXED, None),
    (modal.batch_frequencies, {"arrays": model.ChainArrays.from_chain(FIXED)}, "workers", 1.5, 0),
    (modal.frequency_error, {"omega": [1.0, 2.0]}, "pivot", 1, "hinged"),
    (modal.frequency_error, {"pivot": "fixed"}, "omega", "ab", [2.0, 1.0]),
    # sweep
    (sweep.vary, {"chain": FIXED, "parameter": "mass", "link": 1}, "values", "abc", [1.0, -1.0]),
    (sweep.vary, {"chain": FIXED, "values": [1.0], "link": 1}, "parameter", 1, "colour"),
    (sweep.vary, {"chain": FIXED, "parameter": "mass", "values": [1.0]}, "link", 1.5, 3),
    (sweep.vary, {"chain": FIXED, "parameter": "mass", "values": [1.0], "link": 1}, "unit", 2, "rpm"),
    (sweep.vary, {"parameter": "mass", "values": [1.0], "link": 1}, "chain", "c", None),
    (sweep.chain_at, {"parameter": "mass", "value": 1.0, "link": 1}, "chain", "c", None),
    (sweep.chain_at, {"chain": FIXED, "value": 1.0}, "parameter", 2, "weight"),
    (sweep.grow, {"chain": FIXED}, "counts", "12", [-1]),
    (sweep.grow, {"chain": FIXED, "counts": [1]}, "where", 1, "middle"),
    (sweep.derivative, {"chain": FIXED, "parameter": "mass"}, "link", "1", 0),
    (sweep.derivative, {"parameter": "mass", "link": 1}, "chain", 1.0, None),
    (sweep.derivative, {"chain": FIXED, "link": 1}, "parameter", None, "colour"),
    (sweep.sensitivity, {}, "chain", "c", None),
    (sweep.extremum, {"chain": FIXED, "parameter": "mass", "mode": 0, "link": 1}, "values", "abc", [3.0, 2.0, 1.0]),
    (sweep.extremum, {"chain": FIXED, "parameter": "mass", "values": [1.0, 2.0, 3.0], "link": 1}, "mode", 0.5, 7),
    (sweep.extremum, {"chain": FIXED, "parameter": "mass", "values": [1.0, 2.0, 3.0], "mode": 0, "link": 1}, "kind",
     1, "mean"),
    # design
    (design.chain_for, {"masses": [1.0, 1.0]}, "frequencies", "ab", [6.0, -2.0]),
    (design.chain_for, {"frequencies": [2.0, 6.0]}, "masses", "ab", [1.0, 0.0]),
    (design.chain_for, {"frequencies": [2.0, 6.0], "masses": [1.0, 1.0]}, "pivot", 1, "tilt"),
    (design.solutions, {"masses": [1.0, 1.0]}, "frequencies", {"a": 1}, [np.nan, 6.0]),
    (design.realizability_bound, {}, "masses", "ab", [1.0, -1.0]),
    (design.realizability_bound, {"masses": [1.0, 1.0]}, "cart_mass", "1", 0.0),
    # veering
    (veering.mac, {"phi_b": EYE}, "phi_a", "ab", np.full((4, 1), np.nan)),
    (veering.mac, {"phi_a": EYE, "phi_b": EYE}, "mass", "ab", [-1.0, 1.0, 1.0, 1.0]),
    (veering.track_modes, {}, "sweep", "s", None),
    (veering.veering_points, {}, "sweep", 1, None),
    (veering.veering_points, {"sweep": SWEEP}, "spread", "4", 0.5),
    (veering.veering_points, {"sweep": SWEEP}, "pairs", "12", [9]),
    (veering.ModeSweep.of, {"chain": FIXED, "parameter": "mass", "link": 1}, "values", "abc", [1.0, np.nan]),
    (veering.ModeSweep, {"values": SWEEP.values, "frequencies": SWEEP.frequencies, "shapes": SWEEP.shapes},
     "first_mode", 1.0, None),
    (SWEEP.gap, {}, "lower", 1.5, 9),
    (link_mode, {"chain": FIXED}, "link", 2.0, 3),
    (link_mode, {"link": 1}, "chain", "c", None),
    # continuum
    (continuum.hanging_chain_frequencies, {"length": 1.0}, "k", 2.0, 0),
    (continuum.hanging_chain_frequencies, {"k": 2}, "length", "1", -1.0),
    (continuum.hanging_chain_frequencies, {"k": 2, "length": 1.0}, "cart_ratio", "1", -1.0),
    (continuum.hanging_chain_roots, {}, "k", "3", -3),
    (continuum.hanging_chain_shape, {"omega": 1.0}, "height", "ab", [-1.0]),
    (continuum.hanging_chain_shape, {"height": [0.5]}, "omega", "1", np.nan),
    (continuum.convergence, {}, "counts", "ab", [0]),
    (continuum.convergence, {"counts": [10, 20]}, "k", 1.5, 0),
    (uniform_chain, {"total_length": 1.0, "total_mass": 1.0}, "n", 2.0, 0),
    # the multiprecision references
    (testing.reference_frequencies, {"indices": [1]}, "chain", [1.0], None),
    (testing.reference_frequencies, {"chain": FIXED}, "indices", "1", [2]),
    (testing.reference_frequencies, {"chain": FIXED, "indices": [1]}, "digits", "x", 0),
    (testing.hanging_chain_limit, {}, "k", 1.5, 0),
    (testing.hanging_chain_limit, {"k": 2}, "cart_ratio", "1", -1.0),
    (testing.hanging_chain_limit, {"k": 2}, "g", "g", 0.0),
    (testing.hanging_chain_limit, {"k": 2}, "digits", 30.0, 0),
    (testing.long_chain_reference, {"k": 2}, "n", 10.0, 0),
    (testing.long_chain_reference, {"n": 10}, "k", "2", 0),
    (testing.long_chain_reference, {"n": 10, "k": 2}, "pivot", 1, "tilt"),
    (testing.long_chain_reference, {"n": 10, "k": 2}, "nodes", "100", [100, 100]),
    # response
    (response.ViscousLinks, {}, "beta", "b", -1.0),
    (response.Structural, {}, "eta", "e", [0.1, -0.1]),
    (response.Dashpots, {}, "c", None, np.inf),
    (response.ground_transmissibility, {"chain": FIXED, "damping": LOSS}, "omega", "abc", [-1.0]),
    (response.ground_transmissibility, {"omega": [1.0], "damping": LOSS}, "chain", [1.0], None),
    (response.ground_transmissibility, {"chain": FIXED, "omega": [1.0]}, "damping", 0.1, None),
    (response.ground_transmissibility, {"chain": FIXED, "omega": [1.0], "damping": LOSS}, "bob", 1.0, 3),
    (response.ground_transmissibility, {"chain": FIXED, "omega": [1.0], "damping": LOSS}, "unit", 1, "Hertz"),
    (response.inertial_sensor_response, {"chain": FIXED, "damping": LOSS}, "omega", "abc", [-1.0]),
    (response.acceleration_sensitivity, {"chain": FIXED}, "bob", "1", 0),
    (response.acceleration_sensitivity, {}, "chain", 1, None),
    (response.cart_force_response, {"chain": CART, "damping": LOSS}, "omega", "abc", [np.inf]),
    (response.force_response, {"chain": FIXED, "damping": LOSS}, "omega", 1j, [-2.0]),
    (response.force_response, {"chain": FIXED, "omega": [1.0], "damping": LOSS}, "at", 1.0, 5),
    (response.thermal_noise, {"chain": FIXED, "damping": LOSS}, "omega", "abc", [-2.0]),
    (response.thermal_noise, {"chain": FIXED, "omega": [1.0], "damping": LOSS}, "temperature", "hot", -1.0),
    (response.thermal_noise, {"chain": FIXED, "omega": [1.0], "damping": LOSS}, "direction", 1, "up"),
    (response.loglog_slope, {"response": [1.0, 0.1]}, "omega", "abc", [1.0, -2.0]),
    (response.tilt_apparent_acceleration, {"chain": TILT, "damping": LOSS}, "omega", "abc", [-1.0]),
    (response.simulated_tilt_response, {"chain": TILT, "omega": [1.0]}, "amplitude", "a", -1.0),
    (response.ground_tilt_apparent_acceleration, {"chain": FIXED, "damping": LOSS, "height": 1.0}, "omega", "abc",
     [0.0]),
    (response.tilt_transmissibility, {"chain": TILT, "damping": LOSS}, "omega", "abc", [-1.0]),
    (response.tilt_sensor_reading, {"chain": TILT, "damping": LOSS}, "omega", "abc", [-1.0]),
    (response.ground_tilt_response, {"chain": FIXED, "damping": LOSS, "height": 1.0}, "omega", "abc", [-1.0]),
    (response.ground_tilt_response, {"chain": FIXED, "omega": [1.0], "damping": LOSS}, "height", "1", np.nan),
    (response.ground_tilt_sensor_reading, {"chain": FIXED, "damping": LOSS, "height": 1.0}, "omega", "abc", [-1.0]),
    (response.quality_factors, {"chain": FIXED}, "damping", "d", None),
    (response.quality_factors, {"damping": LOSS}, "chain", "c", None),
    (response.dilution_factors, {"chain": FIXED, "radius": 1e-4, "wires": 4}, "youngs_modulus", "E", -1.0),
    (response.dilution_factors, {"chain": FIXED, "youngs_modulus": 7e10, "wires": 4}, "radius", "r", 0.0),
    (response.dilution_factors, {"chain": FIXED, "youngs_modulus": 7e10, "radius": 1e-4}, "wires", "w", 0),
    (response.diluted_loss, {"chain": FIXED, "dilution": [10.0, 10.0]}, "loss_angle", "phi", -1.0),
    (response.diluted_loss, {"chain": FIXED, "loss_angle": 1e-4}, "dilution", "D", [-1.0, 10.0]),
    (response.from_gwinc, {}, "suspension", "sus", {"Stage": []}),
    # nonlinear
    (nonlinear.simulate, {"chain": FIXED, "t_end": 1.0}, "q0", "ab", [0.1]),
    (nonlinear.simulate, {"chain": FIXED, "q0": [0.1, 0.0], "t_end": 1.0}, "qdot0", "ab", [np.nan, 0.0]),
    (nonlinear.simulate, {"chain": FIXED, "q0": [0.1, 0.0]}, "t_end", "1", -1.0),
    (nonlinear.simulate, {"chain": FIXED, "q0": [0.1, 0.0], "t_end": 1.0}, "samples", 10.0, 1),
    (nonlinear.simulate, {"chain": FIXED, "q0": [0.1, 0.0], "t_end": 1.0}, "rtol", "1e-8", -1.0),
    (nonlinear.simulate, {"chain": FIXED, "q0": [0.1, 0.0], "t_end": 1.0}, "method", 1, "Euler"),
    (nonlinear.simulate, {"chain": TILT, "q0": [0.1, 0.0], "t_end": 1.0}, "alpha", "a", np.nan),
    (nonlinear.simulate, {"q0": [0.1, 0.0], "t_end": 1.0}, "chain", "c", None),
    (nonlinear.energy, {"chain": FIXED}, "y", "ab", [0.0, 0.0, 0.0]),
    (nonlinear.energy, {"y": np.zeros(4)}, "chain", "c", None),
    (nonlinear.excite_modes, {"chain": FIXED}, "amplitude", "a", np.inf),
    (nonlinear.excite_modes, {"chain": FIXED, "amplitude": 0.1}, "modes", "ab", [3]),
    (nonlinear.backbone, {"chain": FIXED, "amplitudes": [0.1]}, "mode", 1.0, 3),
    (nonlinear.backbone, {"chain": FIXED, "mode": 1}, "amplitudes", "ab", [-0.1]),
    (nonlinear.backbone, {"chain": FIXED, "mode": 1, "amplitudes": [0.1]}, "link", 1.5, 3),
    (nonlinear.backbone, {"chain": FIXED, "mode": 1, "amplitudes": [0.1]}, "unit", 0, "Hertz"),
    (nonlinear.floquet_multipliers, {"chain": FIXED, "frequency": 2.0}, "q0", "ab", [0.1]),
    (nonlinear.floquet_multipliers, {"chain": FIXED, "q0": [0.1, 0.1]}, "frequency", "2", -2.0),
    (nonlinear.krein_signatures, {"form": EYE}, "monodromy", "a", np.eye(3)),
    (nonlinear.krein_signatures, {"monodromy": EYE}, "form", "b", np.eye(3)),
    (nonlinear.krein_signatures, {"monodromy": EYE, "form": EYE}, "tol", "t", -1.0),
    (nonlinear.peak_frequencies, {}, "trajectory", "t", None),
    (nonlinear.peak_frequencies, {"trajectory": TRAJECTORY}, "count", 1.5, 0),
    (nonlinear.peak_frequencies, {"trajectory": TRAJECTORY}, "coordinate", 1.5, "top-z"),
    (nonlinear.spectrum, {"trajectory": TRAJECTORY}, "pad", 2.0, 0),
    (nonlinear.spectrum, {}, "trajectory", FIXED, None),
    (equations_of_motion, {"chain": TILT}, "alpha", "a", np.inf),
    (branching_family, {"chain": CART}, "point", "point", None),
    (nonlinear.simple_pendulum_ratio, {}, "amplitude", "a", [0.1, 4.0]),
    (nonlinear.mass_matrix_at, {"chain": FIXED}, "q", "ab", [0.1]),
    (nonlinear.mass_matrix_at, {"q": [0.0, 0.0]}, "chain", "c", None),
    (nonlinear.stiffness_matrix_at, {"chain": FIXED}, "q", "ab", [[0.1, np.nan]]),
    (nonlinear.stiffness_matrix_at, {"q": [0.0, 0.0]}, "chain", [1.0], None),
    (nonlinear.simulate, {"chain": FIXED, "q0": [0.1, 0.0], "t_end": 1.0}, "lift", 3.0, None),
    (nonlinear.simulate, {"chain": CART, "q0": [0.0, 0.1, 0.0], "t_end": 1.0}, "force", "f", None),
    # the vertically driven pivot
    (parametric.multipliers, {"amplitude": 0.1, "frequency": 1.0}, "chain", "c", None),
    (parametric.multipliers, {"chain": FIXED, "frequency": 1.0}, "amplitude", "a", [0.1, -0.1]),
    (parametric.multipliers, {"chain": FIXED, "amplitude": 0.1}, "frequency", [True], 0.0),
    (parametric.multipliers, {"chain": FIXED, "amplitude": 0.1, "frequency": 1.0}, "unit", 1, "rpm"),
    (parametric.multipliers, {"chain": FIXED, "amplitude": 0.1, "frequency": 1.0}, "method", 1, "euler"),
    (parametric.upright_window, {"chain": FIXED}, "amplitude", "a", -0.1),
    (parametric.upright_window, {"chain": FIXED, "amplitude": 0.1}, "unit", 2, "kHz"),
    (parametric.chart, {"chain": FIXED, "frequencies": [1.0]}, "amplitudes", "a", [0.0]),
    (parametric.chart, {"chain": FIXED, "amplitudes": [0.1]}, "frequencies", {1.0}, [-1.0]),
    (parametric.chart(FIXED, [0.1], [1.0]).tongues, {}, "order", 1.5, 0),
    # control from the cart
    (feedback.controllable, {}, "chain", "c", FIXED),
    (feedback.lqr, {}, "chain", 1, TILT),
    (feedback.lqr, {"chain": CART}, "Q", "q", -np.eye(6)),
    (feedback.lqr, {"chain": CART}, "R", "r", 0.0),
    (LQR.simulate, {"t": 1.0}, "initial", "x", [0.1]),
    (LQR.simulate, {"initial": [0.0, 0.1, 0.1]}, "t", "1", -1.0),
    (LQR.simulate, {"initial": [0.0, 0.1, 0.1], "t": 1.0}, "force_limit", "f", 0.0),
    (LQR.largest_recovered_tilt, {}, "resolution", "r", -0.01),
    (feedback.active_damping, {"gains": [1.0]}, "chain", "c", None),
    (feedback.active_damping, {"chain": FIXED}, "gains", "g", [-1.0]),
    (feedback.active_damping, {"chain": FIXED, "gains": [1.0]}, "at", 1, "bottom"),
    (DAMPING.noise_to_bottom, {"frequencies": [1.0], "gain": 1.0}, "sensor_noise", "n", [-1.0]),
    (DAMPING.ground_to_bottom, {"frequencies": [1.0], "ground": 1e-9}, "gain", "c", -1.0),
    (DAMPING.balanced_gain, {"sensor_noise": 1e-10, "ground": 1e-9}, "frequency", "f", -1.0),
    # the paper
    (published.records, {}, "section", 3, "9.9"),
    (published.records, {}, "figure", "12", 99),
    (published.records, {}, "ids", 3, ["no-such-id"]),
    (published.reproduce, {}, "ids", "3.1-eq41-omega1", ["no-such-id"]),
    (published.check, {}, "figure", 1.5, 0),
    (chain_for, {}, "system", [("pivot", "cart")], {"pivot": "cart", "n": 0}),
    (claims.evaluate, {}, "claim_id", 1, "no-such-claim"),
    (claims.check, {}, "ids", 1, ["no-such-claim"]),
    (claims.tilt_middle_mass_rule, {"k": 2}, "n", 2.0, 2),
    (claims.tilt_middle_mass_rule, {"n": 4}, "k", "2", 4),
    # figures and symbolic
    (figures.figure, {}, "ref", 1.5, 99),
    (figures.figure_data, {}, "ref", 2.5, 0),
    (figures.figure_data, {"ref": 12}, "values", "abc", [-1.0, 1.0]),
    (figures.figure_data, {"ref": 12}, "chain", "c", TILT),
    (figures.write_figure_data, {"path": "unwritten.csv"}, "ref", 12.5, 51),
    (figures.fig12, {}, "chain", "chain", FIXED),  # the figures' own arguments, one figure each
    (figures.fig28, {}, "link", 2.0, 0),
    (figures.fig14, {}, "values", "1,2", [1.0, -2.0]),
    (figures.fig08, {}, "values", [0, 1.5], [-1]),
    (draw_chain, {"ax": AXES, "chain": FIXED, "angles": [0.1, 0.2]}, "highlight", "1", [3]),
    (symbolic.chain_symbols, {"pivot": "cart"}, "n", 1.5, 0),
    (symbolic.chain_symbols, {"n": 2}, "pivot", 3, "hinged"),
    *((derivation, {"pivot": "tilt"}, "n", "2", -1) for derivation in (
        symbolic.equations_of_motion, symbolic.kinetic_energy, symbolic.lagrangian, symbolic.linearized_equations,
        symbolic.linearized_matrices, symbolic.positions, symbolic.potential_energy, symbolic.quadratic_lagrangian,
        symbolic.velocities, symbolic.pivot_position, symbolic.gravitational_energy, symbolic.hinge_energy,
        symbolic.linearized_forcing, symbolic.mechanics_matrices)),
    (symbolic.hinge_bending, {}, "n", "2", 0),
    (symbolic.time_derivative, {"chains": symbolic.chain_symbols("fixed", 1).coordinates}, "expr", "x",
     symbolic.chain_symbols("fixed", 1).qdd[0]),
    (symbolic.show, {"expr": Q}, "lhs", 1, None),
    (symbolic.show, {"lhs": "x"}, "expr", "x", None),
    (symbolic.euler_lagrange, {"coordinates": []}, "lagrangian", "L", None),
    (symbolic.euler_lagrange, {"lagrangian": Q ** 2}, "coordinates", "q", [symbolic.chain_symbols("fixed", 1).q]),
    (symbolic.taylor_polynomial, {"expr": Q ** 3, "variables": [Q]}, "degree", 2.0, -1),
]


def entry_id(row: Row) -> str:
    function, _, argument, *_ = row
    return f"{function.__qualname__}:{argument}"


def quotes(message: str, argument: str, value: Any) -> bool:
    """The message quotes the value: whole; or its bad entry with the entry's index or key (``counts[1] ... -1``,
    ``... -1.0 at index 0``, ``system n ... 0``); an array by its shape; a chain by its pivot."""
    if repr(value) in message or (isinstance(value, list | np.ndarray) and str(np.shape(value)) in message):
        return True
    if isinstance(value, pp.Chain):
        return f"pivot={value.pivot!r}" in message
    entries = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else ()
    return any(repr(v) in message and (f"{argument}[{i}]" in message or f"index {i}" in message
                                       or f"{argument} {i}" in message) for i, v in entries)


@pytest.mark.parametrize(("function", "arguments", "argument", "wrong_type", "wrong_value"), ENTRIES,
                         ids=[entry_id(row) for row in ENTRIES])
def test_a_wrong_type_is_a_type_error_and_a_wrong_value_a_value_error(function, arguments, argument, wrong_type,
                                                                      wrong_value):
    cases = [(pp.ArgumentTypeError, wrong_type)] + ([(ValueError, wrong_value)] if wrong_value is not None else [])
    for error, value in cases:
        with pytest.raises(error) as info:
            function(**arguments, **{argument: value})
        message = str(info.value)
        assert error is pp.ArgumentTypeError or not isinstance(info.value, TypeError), message
        assert re.search(rf"\b{re.escape(argument)}\b", message), f"the message does not name {argument}: {message}"
        assert quotes(message, argument, value), f"the message does not quote {value!r}: {message}"


def test_every_public_function_has_a_row():
    """A public function added without a row in :data:`ENTRIES` fails here (``errata.collect`` and ``errata.errors``
    take nothing)."""
    rowed = {id(function) for function, *_ in ENTRIES} | {id(pp.errata.collect), id(pp.errata.errors)}
    namespaces = [pp, *(obj for n in pp.__all__ if isinstance(obj := getattr(pp, n), ModuleType))]
    missing = [f"{namespace.__name__}.{name}" for namespace in namespaces for name in namespace.__all__
               if isinstance(obj := getattr(namespace, name), FunctionType | functools._lru_cache_wrapper)
               and not re.fullmatch(r"fig\d\d", name) and id(obj) not in rowed]
    assert not missing, f"public functions without a row in ENTRIES: {missing}"


# ---------------------------------------------------------------------------------------------- finite in, finite out
@pytest.mark.parametrize(
    ("call", "expected"),
    [  # each used to give a NaN or an error naming no argument
        (lambda: continuum.hanging_chain_shape([1e308, 0.0], 1e308)[1:], [1.0]),
        (lambda: continuum.hanging_chain_frequencies(1, 1e-308), continuum.hanging_chain_frequencies(1, 1.0) * 1e154),
        (lambda: continuum.hanging_chain_roots(2, cart_ratio=1e308), continuum.hanging_chain_roots(2)),
        (lambda: continuum.hanging_chain_roots(2, cart_ratio=1e-308), [3.8317059702075125, 7.015586669815619]),
        (lambda: veering.mac([1e-300, 1e-300], [1e-300, 0.0])[0], [0.5]),
        (lambda: veering.mac([1e300, 1e300], [1e300, 0.0])[0], [0.5]),
    ],
)
def test_finite_input_gives_a_finite_answer(call, expected):
    np.testing.assert_allclose(call(), expected, rtol=1e-14)


def test_an_answer_beyond_the_double_range_is_refused_naming_the_arguments():
    with pytest.raises(ValueError, match=r"length and g must give frequencies within the double range"):
        continuum.hanging_chain_frequencies(3, 1e-308, g=1e308)  # the third: 4.3e308 rad/s


# ---------------------------------------------------------------------------------------------- what used to hang
@pytest.mark.parametrize(
    ("alpha", "error", "message"),
    [
        (lambda t: np.nan, ValueError, r"alpha\(t\) at t = 0\.0 must be finite, got nan"),
        (lambda t: np.inf if t > 0.5 else 0.01 * t, ValueError, r"alpha\(t\) at t = 0\.5\d* must be finite, got inf"),
        (lambda t: "level", TypeError, r"alpha\(t\) at t = 0\.0 must be a real number, got 'level'"),
        (lambda t: np.array([0.0, 0.1]), TypeError, r"alpha\(t\) at t = 0\.0 must be a real number, got array"),
        (lambda t: None, TypeError, r"alpha\(t\) at t = 0\.0 must be a real number, got None"),
    ],
)
def test_a_tilt_function_that_fails_is_refused_at_once(alpha, error, message):
    # the integrator used to shrink its step for ever on a NaN: now the first bad value raises
    with pytest.raises(error, match=message):
        nonlinear.simulate(TILT, [0.1, 0.1], t_end=1.0, samples=11, alpha=alpha)
    with pytest.raises(error, match=message.split(" at t")[0]):
        equations_of_motion(TILT, alpha)(0.0 if "0\\.0" in message else 0.6, np.zeros(4))


def test_a_tilt_function_of_numpy_scalars_is_fine():
    tr = nonlinear.simulate(TILT, [0.1, 0.1], t_end=1.0, samples=11, alpha=lambda t: np.float32(0.01) * np.sin(t))
    assert np.isfinite(tr.q).all() and tr.alpha.dtype == np.float64


def test_a_diverging_state_is_refused_naming_it():
    rhs = equations_of_motion(FIXED)
    with pytest.raises(ValueError, match=r"y must be finite, got array\(\[.*nan.*\]\) at t = 0\.5"):
        rhs(0.5, np.array([0.1, np.nan, 0.0, 0.0]))
    with pytest.raises(ValueError, match=r"q and qdot must keep the accelerations finite, got .*1\.e\+200"):
        nonlinear.simulate(FIXED, [0.1, 0.1], [1e200, 0.0], t_end=1.0, samples=11)
