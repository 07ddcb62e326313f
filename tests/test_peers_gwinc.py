"""pygwinc (gwinc 0.6.2, the ``peers`` extra) on its aLIGO quadruple suspension, against pendpaper's chain.

* the lossless ground-to-test-mass transfer function against ``gwinc.suspension.top_displ_to_tst_displ`` (its
  closed form for four stages, with its stage springs ``k = g M_below / l``);
* the horizontal suspension thermal noise against ``gwinc.noise.suspensionthermal.susptherm_stage`` with the
  same loss (bulk, surface and thermoelastic, from :func:`pendpaper.response.from_gwinc`).  pygwinc's bottom
  stage is a continuum fibre (violin modes; the pendulum shortened by twice the bending length): the two agree
  at the percent level in the detection band below the first violin mode and part near it.
"""

import numpy as np
import pytest

import pendpaper as pp
from pendpaper import response

gwinc = pytest.importorskip("gwinc")
suspension_module = pytest.importorskip("gwinc.suspension")
thermal_module = pytest.importorskip("gwinc.noise.suspensionthermal")

F = np.geomspace(0.1, 1000.0, 301)  # Hz


@pytest.fixture(scope="module")
def ifo():
    return gwinc.load_budget("aLIGO").ifo


def test_the_converted_chain_is_the_quad_top_first(ifo):
    chain, loss = response.from_gwinc(ifo.Suspension)
    assert chain.masses.tolist() == [22.1, 21.8, 39.6, 39.6]
    assert chain.lengths.tolist() == [0.416, 0.277, 0.341, 0.59]
    assert chain.g == gwinc.const.g
    assert pp.natural_frequencies(chain, unit="Hz").round(4).tolist() == [0.4396, 0.9905, 1.9768, 3.3827]
    # pygwinc's own dilution for the steel stages; the fibre's from its 400 um ends
    assert np.allclose(loss.eta[:3], [2e-4 / 87, 2e-4 / 80, 2e-4 / 106], rtol=1e-15)
    same = response.from_gwinc(ifo.Suspension.to_dict())[1]
    assert np.array_equal(same.eta, loss.eta)


def test_lossless_transfer_function_matches_gwincs_closed_form(ifo):
    chain, _ = response.from_gwinc(ifo.Suspension)
    masses = np.array([s.Mass for s in ifo.Suspension.Stage[::-1]])
    lengths = np.array([s.Length for s in ifo.Suspension.Stage[::-1]])
    k = gwinc.const.g * np.cumsum(masses[::-1])[::-1] / lengths
    theirs = suspension_module.top_displ_to_tst_displ(k, masses, F)
    ours = response.ground_transmissibility(chain, F, response.Structural(0.0), unit="Hz")
    error = np.max(np.abs(ours - theirs) / np.abs(theirs))
    assert error < 1e-12, error


def _gwinc_horizontal(f, ifo):
    sus = ifo.Suspension
    sustf = suspension_module.precomp_suspension(f, ifo)
    return sum(thermal_module.susptherm_stage(f, sus, sustf, n, "horiz") for n in range(len(sus.Stage)))


def test_thermal_noise_agrees_with_gwinc_below_the_violin_modes(ifo):
    band = F[(F >= 5.0) & (F <= 200.0)]
    theirs = np.sqrt(_gwinc_horizontal(band, ifo))
    ours = np.empty(band.size)
    for i, f in enumerate(band):
        chain, loss = response.from_gwinc(ifo.Suspension, frequency=f)
        ours[i] = response.thermal_noise(chain, f, loss, temperature=ifo.Suspension.Temp, unit="Hz")[0]
    ratio = ours / theirs
    assert np.all(np.abs(ratio - 1) < 0.05), (ratio.min(), ratio.max())
