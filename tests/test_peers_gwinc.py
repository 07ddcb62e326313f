"""pygwinc (gwinc 0.6.2, the ``peers`` extra) on its aLIGO quadruple suspension: its own model, not pendpaper's.

pygwinc's ``suspQuad`` (steel stages as diluted point-mass links, the bottom stage a continuum fibre, blades and the
fibres' stretch vertically) against :func:`pendpaper.response.from_gwinc`'s chain and :class:`~pendpaper.response.
Suspension`, each computed by its own code:

* the transfer functions from the top to the test mass, horizontal and vertical (``hTable``, ``vTable``);
* the whole ``SuspensionThermal`` (its four horizontal and three vertical terms, returned for four test masses, in
  displacement: divided by 4 for one) against :func:`~pendpaper.response.thermal_noise`, term by term and in total;
* the peaks (the bounce mode, the violin modes) against pendpaper's vertical chain and fibre;
* the point-mass quad against pygwinc's, which differs by the flexure and the fibre's mass.
"""

import numpy as np
import pytest
from scipy import optimize
from scipy.signal import find_peaks

import pendpaper as pp
from pendpaper import response

gwinc = pytest.importorskip("gwinc")
suspension_module = pytest.importorskip("gwinc.suspension")
thermal_module = pytest.importorskip("gwinc.noise.suspensionthermal")

F = np.geomspace(0.1, 1000.0, 301)  # Hz
BAND = np.geomspace(5.0, 1000.0, 2001)  # Hz: the detection band of the comparison
WINDOW = 0.01
"""The half-width of the window left out around each peak, relative.  pygwinc sums the thermal noise of its joints
one loss at a time; pendpaper turns every loss on at once.  The two agree to first order in the loss, except within
a few half-widths ``f / 2Q`` of a resonance (``Q ~ 5e3`` for the bounce mode, ``> 1e7`` for the violin modes): a
window of 1 % is a hundred half-widths of the broadest peak, outside which the difference is second order."""


@pytest.fixture(scope="module")
def ifo():
    return gwinc.load_budget("aLIGO").ifo


@pytest.fixture(scope="module")
def model(ifo):
    return response.from_gwinc(ifo)


def test_the_converted_chain_is_the_quad_top_first(ifo, model):
    chain, loss = model
    assert chain.masses.tolist() == [22.1, 21.8, 39.6, 39.6]
    assert chain.lengths.tolist() == [0.416, 0.277, 0.341, 0.59]
    assert chain.g == gwinc.const.g
    assert pp.natural_frequencies(chain, unit="Hz").round(4).tolist() == [0.4396, 0.9905, 1.9768, 3.3827]
    # pygwinc's own dilution for the steel stages; the fibre's from its 400 um ends
    assert np.allclose(loss.horizontal.eta[:3], [2e-4 / 87, 2e-4 / 80, 2e-4 / 106], rtol=1e-15)
    assert loss.vertical[:3].tolist() == [3400.0, 3900.0, 5200.0]  # the blades, top first
    assert loss.coupling == ifo.Infrastructure.Length / gwinc.const.R_earth
    assert np.isnan(response.from_gwinc(ifo.Suspension)[1].coupling)  # a bare Suspension struct has no arm length
    assert response.from_gwinc(ifo.Suspension, coupling=1e-3)[1].coupling == 1e-3
    same = response.from_gwinc(ifo.to_dict())[1]
    assert repr(same) == repr(loss)


def _gwinc(f, ifo):
    """pygwinc's whole SuspensionThermal for ONE test mass, m^2/Hz: its budget's total over its 4 test masses / 4,
    and its horizontal and vertical terms apart (each with pygwinc's own factor 4 taken out)."""
    trace = thermal_module.SuspensionThermal(freq=f, ifo=ifo).run()
    horizontal = sum(t.psd for t in trace if t.name.startswith("Horiz")) / 4
    vertical = sum(t.psd for t in trace if t.name.startswith("Vert")) / 4
    return trace.psd / 4, horizontal, vertical


def _ours(f, model, direction):
    chain, loss = model
    return response.thermal_noise(chain, f, loss, temperature=290.0, unit="Hz", direction=direction)


def _away_from_peaks(f, spectrum):
    peaks = f[find_peaks(np.log(spectrum), prominence=0.5)[0]]
    keep = np.ones(f.size, dtype=bool)
    for p in peaks:
        keep &= np.abs(f / p - 1) > WINDOW
    return keep, peaks


def test_the_whole_thermal_noise_is_pygwincs_within_2_percent_away_from_the_peaks(ifo, model):
    """5 Hz to 1 kHz, one test mass, m/sqrt(Hz): the total (the beam-line motion, horizontal plus theta^2 times the
    vertical), the horizontal and the vertical term (times the coupling angle) each within 2 % of pygwinc's, outside
    :data:`WINDOW` around the peaks.  The vertical dominates near the 9.7 Hz bounce mode, which a point-mass
    horizontal model misses by an order of magnitude there; the violin modes dominate near 500 Hz."""
    total, horizontal, vertical = _gwinc(BAND, ifo)
    assert np.allclose(total, horizontal + vertical, rtol=1e-12)
    keep, peaks = _away_from_peaks(BAND, total)
    assert peaks.size == 3, peaks  # the bounce mode and the first two violin modes
    theta = model[1].coupling
    for direction, theirs, scale in (("total", total, 1.0), ("horizontal", horizontal, 1.0),
                                     ("vertical", vertical, theta)):
        ratio = scale * _ours(BAND, model, direction) / np.sqrt(theirs)
        assert np.all(np.abs(ratio[keep] - 1) < 0.02), (direction, ratio[keep].min(), ratio[keep].max())
    # the vertical term is what a horizontal model misses: at 10 Hz it is the most of the total
    at10 = np.argmin(np.abs(BAND - 10.0))
    assert vertical[at10] > 10 * horizontal[at10]


def _peak(f0, fn):
    """The frequency of the highest value of ``fn`` within 2 % of ``f0``, to 1e-6 of ``f0``: bounded Brent
    (``scipy.optimize.minimize_scalar``) on ``-log fn``, a resonance having one top in its window.  (The book's
    isolation chapter locates the same peaks on a grid: an independent search.)"""
    found = optimize.minimize_scalar(lambda f: -np.log(fn(np.array([f]))[0]), bounds=(0.98 * f0, 1.02 * f0),
                                     method="bounded", options={"xatol": 1e-6 * f0})
    assert found.success, found
    return found.x


def test_the_peaks_are_pygwincs_within_half_a_percent(ifo, model):
    """Each peak of pygwinc's total in the band against pendpaper's own: its bounce mode (the vertical chain's top
    natural frequency) and its violin modes (:meth:`~pendpaper.response.Fiber.violin_frequencies`, the fibre's
    ends held), and the peaks of both spectra located on the same fine grid."""
    chain, loss = model
    _, peaks = _away_from_peaks(BAND, _gwinc(BAND, ifo)[0])
    theirs = np.array([_peak(p, lambda f: _gwinc(f, ifo)[0]) for p in peaks])
    ours = np.array([_peak(p, lambda f: _ours(f, model, "total")) for p in peaks])
    assert np.all(np.abs(ours / theirs - 1) < 0.005), (ours, theirs)
    bounce = pp.natural_frequencies(loss.vertical_chain(chain)[0], unit="Hz")[-1]
    tension = gwinc.const.g * chain.masses[-1] / loss.fiber.wires
    violins = loss.fiber.violin_frequencies(tension, chain.lengths[-1], 2)
    assert np.all(np.abs(np.concatenate(([bounce], violins)) / theirs - 1) < 0.005), (bounce, violins, theirs)


def test_the_transfer_functions_are_pygwincs(ifo, model):
    """``suspQuad``'s ``hTable`` and ``vTable`` (top to test mass, every loss on) against
    :func:`~pendpaper.response.ground_transmissibility` of the chain with the fibre and of the vertical chain.
    Horizontally the same spring for the fibre (GG eq. 9), so to round-off (1e-12, twenty-odd operations on
    numbers of the response's size); vertically pygwinc stretches the fibre as a continuum,
    ``k kappa l cot(kappa l)``, pendpaper as a massless spring, so they differ by ``(kappa l)^2 / 3``, the fibre's
    longitudinal wavenumber ``kappa = omega sqrt(rho / Y)`` (11 % at 1 kHz; the fibres weigh ``1e-5`` of the test
    mass, so the thermal noise, a driving-point response, does not see it), times the transfer function's
    sensitivity to the bottom spring (large near the bounce mode, whose peak the spring moves)."""
    chain, loss = model
    _, _, h_table, v_table, _ = suspension_module.suspQuad(F, ifo.Suspension)
    ours = response.ground_transmissibility(chain, F, loss, unit="Hz")
    assert np.max(np.abs(ours / h_table - 1)) < 1e-12
    vertical, vertical_loss = loss.vertical_chain(chain)
    z = response.ground_transmissibility(vertical, F, vertical_loss, unit="Hz")
    silica = ifo.Suspension.Silica
    kl = 2 * np.pi * F * np.sqrt(silica.Rho / silica.Y) * chain.lengths[-1]
    # how much a relative change of the bottom spring moves the transfer function (1 above the bounce mode, more
    # near it), by a finite difference of pendpaper's own
    stiffer = response.Suspension(loss.horizontal, vertical=loss.vertical * [1, 1, 1, 1 + 1e-7],
                                  vertical_loss=vertical_loss).vertical_chain(chain)[0]
    sensitivity = np.abs(np.log(response.ground_transmissibility(stiffer, F, vertical_loss, unit="Hz") / z)) / 1e-7
    error = np.abs(z / v_table - 1)
    assert np.all(error <= sensitivity * kl**2 / 3 + 1e-9), np.max(error / (sensitivity * kl**2 / 3))


def test_the_point_mass_quad_differs_from_pygwincs_by_the_flexure_and_the_fibres_mass(ifo, model):
    """The point-mass chain (``loss.horizontal`` alone) against pygwinc's ``hTable``: in band (5-30 Hz, above the
    pendulum modes, the transmission ``~ prod k_j / (m_j omega^2)``) pygwinc's is larger by the fibre's flexure, its
    static stiffness ``N T / (l - 2 d)`` over ``N T / l``, less the fibres' mass ``m_f = N mu l`` moving with a third
    of the test mass's motion, ``1 - omega^2 m_f / (3 k)`` (GG eq. 9 to second order in ``kappa l``); the next terms
    (``(kappa l)^4``, and the pendulum modes' share) are below 1e-3 from 5 to 30 Hz.  At 100 Hz and above the fibre's
    mass makes them part."""
    chain, loss = model
    f = np.array([5.0, 10.0, 30.0, 100.0, 300.0])
    _, _, h_table, _, _ = suspension_module.suspQuad(f, ifo.Suspension)
    point_mass = response.ground_transmissibility(chain, f, loss.horizontal, unit="Hz")
    tension = gwinc.const.g * chain.masses[-1] / loss.fiber.wires
    flexure = np.real(loss.fiber.stiffness(0.0, tension, chain.lengths[-1])[0]) / (tension * loss.fiber.wires
                                                                                  / chain.lengths[-1])
    ratio = np.abs(h_table / point_mass)
    k = tension * loss.fiber.wires / chain.lengths[-1]
    mass = loss.fiber.wires * loss.fiber.linear_density * chain.lengths[-1]
    expected = flexure * (1 - (2 * np.pi * f[:3]) ** 2 * mass / (3 * k))
    assert np.all(np.abs(ratio[:3] / expected - 1) < 1e-3), (ratio, expected)
    assert ratio[3] < 0.9 and ratio[4] < 0.7  # -13 % and -32 %: the fibre's mass, near its first violin mode


# ---------------------------------------------------------------------------- every branch of from_gwinc
def textbook_inertia(fiber_type, sus):
    """The bending moment of area of the bottom stage's fibre: ``pi r^4 / 4`` for a round section of radius ``r``
    (a tapered fibre bends at its ends, of radius ``EndRadius``), ``w t^3 / 12`` for a ribbon bending through its
    thickness ``t``."""
    if fiber_type == "Ribbon":
        return sus.Ribbon.Width * sus.Ribbon.Thickness**3 / 12
    radius = sus.Fiber.EndRadius if fiber_type == "Tapered" else sus.Fiber.Radius
    return np.pi * radius**4 / 4


def expected_eta(sus, j, inertia, frequency):
    """``eta = phi / D`` of stage ``j`` (top first) built from independent pieces: the tension ``g M_below / N``,
    the dilution ``l / sqrt(Y I / T)`` (or the stage's own), and pygwinc's ``wireGeometry`` (surface loss factor
    ``mu_h``) and ``wireTELoss`` (thermoelastic loss) for the loss angle ``phi (1 + mu_h d_s) + phi_TE``."""
    stages = sus.Stage[::-1]
    stage, last = stages[j], j == len(stages) - 1
    masses = np.array([s.Mass for s in stages])
    tension = gwinc.const.g * masses[j:].sum() / stage.NWires
    material = sus[stage.get("WireMaterial") or ("Silica" if last else "C70Steel")]
    shape = {}
    if last and sus.FiberType == "Ribbon":
        shape["RibbonThickness"] = sus.Ribbon.Thickness
    elif last and sus.FiberType == "Tapered":
        shape["TaperedEndRadius"] = sus.Fiber.EndRadius
    radius = stage.WireRadius
    if np.isnan(radius):
        radius = sus.Ribbon.Width if sus.FiberType == "Ribbon" else sus.Fiber.Radius
    _, end_area, _, _, mu_h = suspension_module.wireGeometry(radius, stage.NWires, **shape)
    phi = material.Phi * (1 + mu_h * material.get("Dissdepth", 0.0))
    if frequency is not None:
        phi += suspension_module.wireTELoss(2 * np.pi * frequency, tension, end_area, inertia, sus.Temp,
                                            material.Alpha, material.dlnEdT, material.Rho, material.C, material.K,
                                            material.Y, **shape)
    dilution = stage.Dilution
    if np.isnan(dilution):
        dilution = stage.Length / np.sqrt(material.Y * inertia / tension)
    return phi / dilution


@pytest.mark.parametrize("frequency", [None, 30.0])
@pytest.mark.parametrize("fiber_type", ["Round", "Ribbon", "Tapered"])
def test_each_fibre_type_against_the_textbook_bending_stiffness(ifo, fiber_type, frequency):
    """The bottom stage of each fibre type (aLIGO's fibre data), and above it steel wires: one with aLIGO's own
    dilution, one whose dilution is computed (round wire, ``pi r^4 / 4``), one of another material.  Each stage's
    ``eta`` against :func:`expected_eta`: the same formulas in another order, so to 1e-13 (tens of roundings)."""
    sus = gwinc.Struct(ifo.Suspension.to_dict())  # a copy
    sus.FiberType = fiber_type
    sus.Stage[2].Dilution = float("nan")  # the second stage from the top: dilution from its wire
    sus.Stage[3].WireMaterial = "MaragingSteel"  # the top stage: another material
    chain, suspension = response.from_gwinc(sus)
    loss = suspension.horizontal.loss(np.atleast_1d(2 * np.pi * (frequency or 0.0)), chain.n)[0]
    last = chain.n - 1
    for j in range(chain.n):
        stage = sus.Stage[::-1][j]
        inertia = textbook_inertia(fiber_type, sus) if j == last else np.pi * stage.WireRadius**4 / 4
        assert loss[j] == pytest.approx(expected_eta(sus, j, inertia, frequency), rel=1e-13), j
    # the round fibre's surface loss factor is the textbook 4 / r (surface to volume 2 / r, times 2 in bending)
    if fiber_type == "Round" and frequency is None:
        silica = sus.Silica
        d = chain.lengths[last] / np.sqrt(silica.Y * textbook_inertia("Round", sus)
                                          / (gwinc.const.g * chain.masses[last] / 4))
        assert loss[last] == pytest.approx(silica.Phi * (1 + 4 / sus.Fiber.Radius * silica.Dissdepth) / d,
                                               rel=1e-13)


def test_the_fibre_types_differ_as_their_geometry():
    """The bottom stage's dilution ``l sqrt(T / (Y I))`` scales as ``I^{-1/2}``: without surface or thermoelastic
    loss (``Dissdepth`` 0, no frequency) the ratio of two fibre types' ``eta`` is the square root of their
    moments of area, ``(r_end / r)^2`` from round to tapered, ``sqrt(w t^3 / 3 pi r^4)`` from round to ribbon."""
    ifo = gwinc.load_budget("aLIGO").ifo
    eta = {}
    for fiber_type in ("Round", "Ribbon", "Tapered"):
        sus = gwinc.Struct(ifo.Suspension.to_dict())
        sus.FiberType = fiber_type
        sus.Silica.Dissdepth = 0.0
        eta[fiber_type] = response.from_gwinc(sus)[1].horizontal.eta[-1]
    fibre, ribbon = ifo.Suspension.Fiber, ifo.Suspension.Ribbon
    assert eta["Tapered"] / eta["Round"] == pytest.approx((fibre.EndRadius / fibre.Radius) ** 2, rel=1e-13)
    assert eta["Ribbon"] / eta["Round"] == pytest.approx(
        np.sqrt(ribbon.Width * ribbon.Thickness**3 / 12 / (np.pi * fibre.Radius**4 / 4)), rel=1e-13)


def test_the_thermoelastic_loss_is_pygwincs(ifo):
    """``_thermoelastic``'s relaxation, as an :class:`~pendpaper.response.Anelastic` loss, against
    ``gwinc.suspension.wireTELoss`` for a round wire and a ribbon, across its peak (1 Hz to 10 kHz): the same
    formula, to 1e-13."""
    from pendpaper.response._gwinc import _thermoelastic

    silica, ribbon = ifo.Suspension.Silica, ifo.Suspension.Ribbon
    area = ribbon.Width * ribbon.Thickness
    for f in (1.0, 30.0, 1e3, 1e4):
        w = 2 * np.pi * f
        for end_area, inertia, thickness in ((np.pi * 4e-4**2, np.pi * 4e-4**4 / 4, None),
                                             (area, ribbon.Width * ribbon.Thickness**3 / 12, ribbon.Thickness)):
            shape = {} if thickness is None else {"RibbonThickness": thickness}
            theirs = suspension_module.wireTELoss(w, 97.0, end_area, inertia, 290.0, silica.Alpha, silica.dlnEdT,
                                                  silica.Rho, silica.C, silica.K, silica.Y, **shape)
            delta, tau = _thermoelastic(97.0, end_area, 290.0, silica, thickness)
            ours = response.Anelastic(0.0, delta, tau).loss(w, 1)[0, 0]
            assert ours == pytest.approx(theirs, rel=1e-13)


def test_a_struct_read_by_attribute_and_a_struct_without_stages(ifo):
    """Any object with the fields as attributes reads as the struct (``_get``'s fallback), with the same result;
    a struct with no stages is refused, naming the key."""
    from types import SimpleNamespace

    def namespace(value):
        if isinstance(value, dict):
            return SimpleNamespace(**{k: namespace(v) for k, v in value.items()})
        return [namespace(v) for v in value] if isinstance(value, list) else value

    as_attributes = namespace(ifo.Suspension.to_dict())
    chain, loss = response.from_gwinc(as_attributes)
    reference_chain, reference = response.from_gwinc(ifo.Suspension)
    assert chain == reference_chain and repr(loss) == repr(reference)
    with pytest.raises(ValueError, match="suspension must list its stages under 'Stage'"):
        response.from_gwinc({"Stage": []})


@pytest.mark.parametrize("fiber_type", ["Round", "Ribbon", "Tapered"])
def test_every_fibre_type_is_pygwincs(ifo, fiber_type):
    """Each bottom-stage geometry of pygwinc (round, ribbon, tapered fibres) read by ``from_gwinc``: the horizontal
    transfer function to round-off (1e-12), and the whole thermal noise within 2 % from 5 Hz to 1 kHz outside
    :data:`WINDOW` of its peaks (the same argument as for aLIGO's tapered fibres)."""
    other = gwinc.Struct(ifo.to_dict())
    other.Suspension.FiberType = fiber_type
    chain, loss = response.from_gwinc(other)
    f = np.geomspace(5.0, 1000.0, 400)
    h_table = suspension_module.suspQuad(f, other.Suspension)[2]
    assert np.max(np.abs(response.ground_transmissibility(chain, f, loss, unit="Hz") / h_table - 1)) < 1e-12
    theirs = _gwinc(f, other)[0]
    keep, _ = _away_from_peaks(f, theirs)
    ratio = _ours(f, (chain, loss), "total")[keep] / np.sqrt(theirs[keep])
    assert np.all(np.abs(ratio - 1) < 0.02), (ratio.min(), ratio.max())
