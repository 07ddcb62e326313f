"""Every transfer function keeps its relative accuracy however small it gets: against a 40-digit solve.

Random chains (hypothesis, derandomized under the ``ci`` profile), fixed, tilting and cart pivots, with per-link
losses of every model, at frequencies from a thousandth of the lowest mode to 100 times the highest, where the
deepest roll-off is ``(omega_1 / omega)^(2 n)`` and the tilt's is the hinges' skipping of stages.  The reference
(``mp_dynamics``) rebuilds the damped dynamic stiffness from the chain's energies in mpmath and solves it densely.

Hinges far stiffer than gravity are the hard case: a hinge of stiffness ``k_r`` bends by a fraction ``~ g T l /
k_r`` of the link angles it joins, so in double precision its bend, and the torque ``k_r`` times it, carry the
rounding ``eps k_r / (g T l)`` into the soft, gravity-held motion (``2e-11`` at ``10^4`` times the link's gravity
stiffness ``g T_j l_j``, ``1e-5`` at ``10^8``, from the banded LU alone).  The solver refines the LU's solution
against the residual formed element by element in double-double arithmetic
(``pendpaper.response._compensated``), so the hinges drawn here go from 0 to ``10^12`` times ``g T_j l_j``
(beyond about ``10^15`` the chain's natural frequencies themselves leave the double range of the modal solver),
and :func:`test_stiff_hinges_decade_by_decade` walks the decades one by one.
"""

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mp_dynamics import reference
from profiles import examples

import pendpaper as pp
from pendpaper import response
from pendpaper.response import Dashpots, Structural, ViscousLinks
from pendpaper.response._force import BOLTZMANN
from pendpaper.response._tilt import tilt_apparent_acceleration

TOLERANCE = 1e-12
POINTS = 12


@st.composite
def cases(draw):
    n = draw(st.integers(1, 5))
    real = lambda lo, hi: st.floats(lo, hi, allow_nan=False)  # noqa: E731
    masses = [10 ** draw(real(-1.5, 1.5)) for _ in range(n)]
    lengths = [10 ** draw(real(-1.5, 0.5)) for _ in range(n)]
    pivot = draw(st.sampled_from(["fixed", "tilt", "cart"]))
    if pivot == "fixed":
        chain = pp.Chain.fixed(masses, lengths)
    elif pivot == "cart":
        chain = pp.Chain.cart(masses, lengths, cart_mass=10 ** draw(real(-1, 1)))
    else:
        # hinges from 0 to 10^12 times the link's gravity stiffness g T_j l_j (see the module docstring)
        gravity = 9.81 * np.cumsum(masses[::-1])[::-1] * np.array(lengths)
        stiffness = [draw(st.sampled_from([0.0, 1.0])) * 10 ** draw(real(-2, 12)) * gravity[j] for j in range(n)]
        stiffness[0] = 10 ** draw(real(-2, 12)) * gravity[0]  # the tilt enters through the first hinge
        chain = pp.Chain.tilt(masses, lengths, stiffness=stiffness)
    w = pp.natural_frequencies(chain)
    w = w[w > 0]
    kind = draw(st.sampled_from(["structural", "viscous", "dashpots"]))
    loss = [10 ** draw(real(-4, -1)) for _ in range(n)]
    if kind == "structural":
        damping = Structural(loss)
    elif kind == "viscous":
        damping = ViscousLinks(np.array(loss) / w[-1])
    else:
        springs = chain.g * np.cumsum(chain.masses[::-1])[::-1] / chain.lengths
        damping = Dashpots(np.array(loss) * springs / w[-1])
    omega = np.geomspace(1e-3 * w[0], 100 * w[-1], POINTS) * (1 + draw(real(0, 0.1)))
    bob = draw(st.integers(1, n))
    at = draw(st.integers(1, n))
    return chain, damping, omega, bob, at


def _check(name, ours, ref):
    error = np.max(np.abs(ours - ref) / np.abs(ref))
    assert error <= TOLERANCE, (name, error)
    return error


@pytest.mark.slow
@settings(max_examples=examples(60))
@given(cases())
def test_every_transfer_function_against_40_digits(case):
    chain, damping, omega, bob, at = case
    solved = {}

    def ref(kind, **kw):
        """The 40-digit reference of ``kind`` at every frequency, solved once per case (the tilt's sensor reference
        is asked for twice, the force's twice when ``at == bob``)."""
        key = (kind, *sorted(kw.items()))
        if key not in solved:
            solved[key] = np.array([reference(kind, chain, w, damping, bob, **kw) for w in omega])
        return solved[key]

    if chain.pivot == "cart":
        got = response.cart_force_response(chain, omega, damping)
        _check("cart", got[:, 0], np.array([reference("cart", chain, w, damping, 0) for w in omega]))
        _check("cart bob", got[:, bob], ref("cart"))
        return
    _check("ground", response.ground_transmissibility(chain, omega, damping, bob=bob), ref("ground"))
    _check("sensor", response.inertial_sensor_response(chain, omega, damping, bob=bob), ref("sensor"))
    force = ref("force", at=at)
    _check("force", response.force_response(chain, omega, damping, at=at, bob=bob), force)
    same = ref("force", at=bob)
    noise = np.sqrt(4 * BOLTZMANN * 293.15 * np.abs(same.imag) / omega)
    _check("thermal noise", response.thermal_noise(chain, omega, damping, bob=bob), noise)
    if chain.pivot == "fixed":
        _check("ground tilt reading", response.ground_tilt_sensor_reading(chain, omega, damping, height=0.7, bob=bob),
               ref("ground_tilt_reading", height=0.7))
    else:
        _check_tilt(chain, damping, omega, bob, ref)


def _check_tilt(chain, damping, omega, bob, ref):
    _check("tilt", response.tilt_transmissibility(chain, omega, damping, bob=bob), ref("tilt"))
    reading = ref("tilt_reading")
    _check("tilt reading", response.tilt_sensor_reading(chain, omega, damping, bob=bob), reading)
    _check("tilt apparent acceleration", tilt_apparent_acceleration(chain, omega, damping, bob=bob),
           -reading / ref("sensor"))


def stiff_chain(decade):
    """A four-link tilt chain whose hinges are ``10^(decade +- 0.5)`` times their links' gravity stiffness
    ``g T_j l_j`` (the third slack), and the generator that drew it (for the losses)."""
    rng = np.random.default_rng(decade)
    masses, lengths = 10 ** rng.uniform(-1.5, 1.5, 4), 10 ** rng.uniform(-1.5, 0.5, 4)
    gravity = 9.81 * np.cumsum(masses[::-1])[::-1] * lengths
    stiffness = 10.0 ** (decade + rng.uniform(-0.5, 0.5, 4)) * gravity * np.array([1, 1, 0, 1])
    return pp.Chain.tilt(list(masses), list(lengths), stiffness=list(stiffness)), rng


@pytest.mark.parametrize("decade", [0, 2, 4, 6, 8, 10, 12])
@pytest.mark.parametrize("kind", ["structural", "viscous", "dashpots"])
@pytest.mark.parametrize("bob", [1, 4])
def test_stiff_hinges_decade_by_decade(decade, kind, bob):
    """Four-link tilt chains whose hinges are ``10^decade`` times their links' gravity stiffness (one slack)."""
    chain, rng = stiff_chain(decade)
    masses, lengths = chain.masses, chain.lengths
    gravity = 9.81 * np.cumsum(masses[::-1])[::-1] * lengths
    w = pp.natural_frequencies(chain)
    loss = 10 ** rng.uniform(-4, -1, 4)
    damping = {"structural": Structural(loss), "viscous": ViscousLinks(loss / w[-1]),
               "dashpots": Dashpots(loss * gravity / lengths**2 / w[-1])}[kind]
    omega = np.geomspace(1e-3 * w[0], 100 * w[-1], POINTS)
    ref = lambda kind, **kw: np.array([reference(kind, chain, x, damping, bob, **kw) for x in omega])  # noqa: E731
    _check("ground", response.ground_transmissibility(chain, omega, damping, bob=bob), ref("ground"))
    _check("sensor", response.inertial_sensor_response(chain, omega, damping, bob=bob), ref("sensor"))
    _check("force", response.force_response(chain, omega, damping, at=2, bob=bob), ref("force", at=2))
    same = ref("force", at=bob)
    _check("thermal noise", response.thermal_noise(chain, omega, damping, bob=bob),
           np.sqrt(4 * BOLTZMANN * 293.15 * np.abs(same.imag) / omega))
    _check_tilt(chain, damping, omega, bob, ref)


@pytest.mark.parametrize("decade", [0, 1, 8, 12])
def test_the_refinement_stops_at_the_rounding_of_the_response(monkeypatch, decade):
    """The documented contract of the refinement (``_dynamics.refined``, ``REFINEMENTS``), from its record of
    corrections: each multiplies the error by about the leak ``eps k_r / (g T l)`` (asserted: the largest
    correction relative to the response falls by at most ten times the largest leak per step, until it reaches
    rounding), the refinement stops when no correction exceeds ``eps`` times the response it corrects (the last,
    returned as the unevaluated ``tail``, does not; every earlier one did somewhere), and a dozen steps reach
    hinges ``10^12`` times stiffer than gravity.  Decade 0 takes one correction of a few ``1e-15`` relative (the
    LU's rounding), above ``eps`` but below ``100 eps``, then one below ``eps``; decade 12 takes six."""
    from pendpaper.response import _dynamics

    chain, _ = stiff_chain(decade)
    w = pp.natural_frequencies(chain)
    omega = np.geomspace(1e-3 * w[0], 100 * w[-1], POINTS)
    d = _dynamics.dynamics(chain, omega, Structural(1e-3))
    rhs = np.zeros((omega.size, chain.n), complex)
    rhs[:, 1] = 1.0  # a force on bob 2
    record, honest = [], _dynamics._substituted
    monkeypatch.setattr(_dynamics, "_substituted", lambda *args: record.append(honest(*args)) or record[-1])
    x, tail = _dynamics.refined(d, rhs)
    eps = np.finfo(float).eps
    gravity = chain.g * chain.hanging_mass * chain.lengths
    leak = eps * np.max(chain.stiffness / gravity)
    first, *steps = record
    assert tail is steps[-1] and len(steps) <= _dynamics.REFINEMENTS
    current, sizes = first, []
    for i, step in enumerate(steps):
        if i:
            current = current + steps[i - 1]  # the response each correction was measured against
        beyond = np.abs(step) > eps * np.abs(current)
        assert beyond.any() == (i < len(steps) - 1), (i, np.max(np.abs(step) / np.abs(current)))
        sizes.append(np.max(np.abs(step) / np.abs(current)))
    assert np.array_equal(current, x)
    for before, after in itertools.pairwise(sizes):
        assert after <= max(10 * leak * before, eps), (sizes, leak)
