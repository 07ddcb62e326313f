"""Krein signatures: which multipliers on the unit circle can collide and leave it.

The reference is a closed form.  Two oscillators, ``H = w1 (q1^2 + p1^2) / 2 + s w2 (q2^2 + p2^2) / 2 + e q1 q2``
(``s = +1``: both of positive energy; ``s = -1``: the second of negative energy), have the characteristic
equation ``(x + w1^2)(x + w2^2) - s e^2 w1 w2 = 0`` in ``x = (d/dt)^2``.  For ``s = -1`` the roots are complex,
and the motion unstable, exactly when ``(w1^2 - w2^2)^2 < 4 e^2 w1 w2``: a Krein collision as ``w1`` sweeps
past ``w2``.  For ``s = +1`` they stay real: the multipliers pass through each other.
"""

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize

import pendpaper as pp
from pendpaper import nonlinear as nl
from pendpaper.nonlinear._floquet import _Orbits
from pendpaper.nonlinear._krein import _krein_order, krein_gap

J = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.eye(2), np.zeros((2, 2))]])
W2, COUPLING, PERIOD = 2.0, 0.05, 1.3


def monodromy(w1, sign, coupling=COUPLING):
    """The flow of the two coupled oscillators over PERIOD, in (q1, q2, p1, p2)."""
    h = np.array([[w1, coupling, 0, 0], [coupling, sign * W2, 0, 0], [0, 0, w1, 0], [0, 0, 0, sign * W2]])
    return scipy.linalg.expm(PERIOD * J @ h)


def unstable_closed_form(w1, sign):
    return sign < 0 and (w1**2 - W2**2) ** 2 < 4 * COUPLING**2 * w1 * W2


def test_signature_of_a_single_oscillator_follows_its_energy():
    for w, sign in ((1.0, 1), (1.0, -1), (2.5, 1)):
        h = sign * w * np.eye(2)  # H = sign w (q^2 + p^2) / 2: frequency w, energy of sign `sign`
        lam, sig = nl.krein_signatures(scipy.linalg.expm(0.7 * np.array([[0, 1], [-1, 0]]) @ h),
                                       np.array([[0, 1], [-1, 0]]))
        plus = int(np.argmin(np.abs(lam - np.exp(1j * w * 0.7))))  # the multiplier exp(+i w t)
        assert sig[plus] == sign and sig[1 - plus] == -sign


@pytest.mark.parametrize("sign", [1, -1])
def test_krein_collision_only_between_opposite_signatures(sign):
    sweep = np.linspace(1.8, 2.2, 81)
    for w1 in sweep:
        lam, sig = nl.krein_signatures(monodromy(w1, sign), J)
        off = np.abs(np.abs(lam) - 1).max() > 1e-9
        assert off == unstable_closed_form(w1, sign), w1
        if off:  # the quadruple lambda, conj, 1/lambda, 1/conj: no signature
            assert (sig == 0).all() and np.prod(lam).real == pytest.approx(1.0)
        else:
            upper = lam.imag > 0
            assert sorted(sig[upper]) == ([-1, 1] if sign < 0 else [1, 1])
    inside = [w1 for w1 in sweep if unstable_closed_form(w1, sign)]
    assert (len(inside) > 3) == (sign < 0)  # the opposite-energy family has a band, the other none


def test_krein_gap_shrinks_to_the_collision_and_is_infinite_for_equal_signatures():
    collision = scipy.optimize.brentq(lambda w1: (w1**2 - W2**2) ** 2 - 4 * COUPLING**2 * w1 * W2, 1.5, W2)
    gaps = [krein_gap(*nl.krein_signatures(monodromy(collision - d, -1), J)) for d in (0.1, 0.01, 1e-4)]
    assert gaps[0] > gaps[1] > gaps[2] > 0  # approaching the collision ...
    assert 0.05 < gaps[2] / gaps[1] < 0.2  # ... and shrinking to it like the square root of the distance
    assert not unstable_closed_form(collision - 1e-4, -1) and unstable_closed_form(collision + 1e-4, -1)
    for w1 in (1.8, 2.0, 2.2):
        assert krein_gap(*nl.krein_signatures(monodromy(w1, 1), J)) == np.inf


def test_signatures_of_a_backbone_agree_with_the_linear_modes():
    """Near rest a perturbation of the fixed triple's mode 1 is a linear mode j: positive energy, so signature +1 at
    the multiplier exp(+2 pi i w_j / w_1) (and the backbone's form is symplectic for its monodromy)."""
    chain = pp.Chain.uniform(3, "fixed")
    w = pp.natural_frequencies(chain)
    b = nl.backbone(chain, 1, [1e-3])
    for j in (1, 2):
        k = int(np.argmin(np.abs(b.multipliers[0] - np.exp(2j * np.pi * w[j] / w[0]))))
        assert abs(b.multipliers[0, k] - np.exp(2j * np.pi * w[j] / w[0])) < 1e-4
        assert b.signatures[0, k] == 1


def test_the_form_is_preserved_by_the_monodromy_of_a_moving_cart_orbit():
    """The symplectic form in (q, qdot) at a state that is not at rest (cart triple), against the monodromy
    integrated from there: Phi^T Omega(y(T)) Phi = Omega(y(0)) along any motion, here over 0.7 s."""
    chain = pp.Chain.cart([1.0, 0.7, 1.2], [0.8, 1.0, 0.6], cart_mass=0.9)
    orbits = _Orbits(chain, 1.0, 1e-12, 1e-14)
    y0 = np.r_[0.1, 0.3, -0.2, 0.4, 0.2, 0.5, -0.3, 0.1]
    y, phi, _ = orbits.flow(y0, 0.7)
    np.testing.assert_allclose(phi.T @ orbits.form(y) @ phi, orbits.form(y0), atol=1e-8)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((np.eye(3), np.eye(3)), r"monodromy must be a real square matrix of even size, got shape \(3, 3\)"),
        ((np.eye(2), np.eye(2)), r"form must be antisymmetric and invertible"),
        ((np.eye(2), np.eye(4)), r"form must have the shape of monodromy \(2, 2\), got \(4, 4\)"),
        ((np.diag([2.0, 1.0]), np.array([[0.0, 1.0], [-1.0, 0.0]])), r"monodromy must preserve form"),
        ((np.array([[np.nan, 0], [0, 1]]), np.array([[0.0, 1.0], [-1.0, 0.0]])), r"monodromy must be finite"),
    ],
)
def test_bad_input(args, match):
    with pytest.raises(ValueError, match=match):
        nl.krein_signatures(*args)


def test_bad_tolerance():
    with pytest.raises(ValueError, match=r"tol must be > 0, got 0"):
        nl.krein_signatures(np.eye(2), np.array([[0.0, 1.0], [-1.0, 0.0]]), tol=0)


@pytest.mark.slow
def test_a_backbone_finds_and_locates_a_krein_collision():
    """An uneven fixed triple whose mode 2 meets a Krein collision near 6.8 degrees: the two multiplier pairs leave
    the unit circle as a complex quadruple and return to it, with no multiplier at +-1.

    The edges are checked by another algorithm, the whole-period multipliers (``floquet_multipliers``: the
    variational equations over the whole period, no symmetry used), ``EPS = 1e-7`` rad either side of each: the
    backbone locates them to about 1e-10 rad.  Outside, every multiplier is on the circle to 1e-8 (the whole-period
    integration's accuracy); inside, the quadruple's modulus, which grows as the square root of the distance
    into the band (about ``0.08 sqrt(EPS)`` here), is beyond the stability test's ``1 + 1e-6``."""
    chain = pp.Chain.fixed([0.7357069929601607, 0.4283473286178356, 2.5946355280037965],
                           [1.7641819435020363, 1.7901130639081868, 1.1022465229099434])
    b = nl.backbone(chain, 2, [np.radians(8.0)])
    krein = [p for p in b.branch_points if p.kind == 0]
    assert [p.family for p in krein] == ["Krein", "Krein"]
    lo, hi = (p.amplitude for p in krein)
    assert np.degrees([lo, hi]).round(1).tolist() == [6.8, 6.8]
    # asked for 1e-5 rad either side, the continuation steps over the whole band: the signatures' order finds it
    over = nl.backbone(chain, 2, [lo - 1e-5, hi + 1e-5])
    np.testing.assert_allclose([p.amplitude for p in over.branch_points if p.kind == 0], [lo, hi], atol=1e-9)
    eps = 1e-7
    points = nl.backbone(chain, 2, [lo - eps, lo + eps, 0.5 * (lo + hi), hi - eps, hi + eps])
    assert list(points.stable) == [True, False, False, False, True]
    for i, inside in enumerate([False, True, True, True, False]):
        whole = nl.floquet_multipliers(chain, points.q0[i], points.frequency[i])
        assert np.prod(np.abs(whole)) == pytest.approx(1.0, abs=1e-8)
        if inside:  # a complex quadruple off the circle
            assert (np.abs(whole.imag) > 1e-3).all() and np.abs(whole).max() > 1 + 1e-6, i
        else:
            np.testing.assert_allclose(np.abs(whole), 1, atol=1e-8, err_msg=str(i))
    # just before the band two multipliers in one half-plane are near each other, of opposite signatures
    before = points.multipliers[0]
    up = before.imag > 0
    lam, sig = before[up], points.signatures[0][up]
    assert lam.size == 2 and abs(lam[0] - lam[1]) < 0.1 and sig[0] == -sig[1]


def test_a_krein_band_reverses_the_order_of_the_signatures():
    """Across the closed form's band the two multipliers in the upper half-plane come back to the circle in the
    other order of their signatures (they passed each other off it), which brackets the band however narrow;
    two of equal signature keep theirs."""
    before, after = (_krein_order(*nl.krein_signatures(monodromy(w1, -1), J)) for w1 in (1.8, 2.2))
    assert sorted(before) == sorted(after) == [-1, 1] and before == after[::-1]
    assert len({_krein_order(*nl.krein_signatures(monodromy(w1, 1), J)) for w1 in (1.8, 2.0, 2.2)}) == 1


# ---------------------------------------------------------------- the edges of KREIN_TOL
def hyperbolic_quadruple(excess):
    """A symplectic matrix with the complex quadruple ``exp(+-excess +- 1.1 i)`` (moduli ``1 +- excess``), in a
    generic symplectic basis: the flow of the Hamiltonian matrix ``diag(B, -B^T)``, ``B = [[e, -1.1], [1.1, e]]``."""
    b = np.array([[excess, -1.1], [1.1, excess]])
    rng = np.random.default_rng(0)
    s = rng.normal(size=(4, 4))
    basis = scipy.linalg.expm(J @ (s + s.T) / 4)  # symplectic: the flow of a quadratic Hamiltonian
    return basis @ scipy.linalg.expm(scipy.linalg.block_diag(b, -b.T)) @ np.linalg.inv(basis)


def test_the_unit_circle_is_a_millionth_wide():
    """The documented width of the unit circle is 1e-6 (``KREIN_TOL``, that of the stability test ``STABILITY_TOL``:
    a multiplier the backbone calls unstable is off the circle).  The literal values are the test: two oscillators
    of positive energy whose flow is scaled by ``1 + 3e-7`` (moduli off 1 by that; the form kept to the checked
    1e-6) keep their signatures +1 at ``exp(+i w T)``; a Krein quadruple ``1e-5`` off the circle has none (its
    eigenvectors are isotropic: ``xi^H Omega xi`` is rounding, whose sign is noise).  Passing ``tol`` moves the
    edge either way."""
    from pendpaper.nonlinear._floquet import STABILITY_TOL

    elliptic = (1 + 3e-7) * monodromy(1.5, 1)
    lam, sig = nl.krein_signatures(elliptic, J)
    np.testing.assert_allclose(np.abs(lam), 1 + 3e-7, rtol=1e-12)
    assert sorted(sig[lam.imag > 0]) == [1, 1] and sorted(sig[lam.imag < 0]) == [-1, -1]
    assert (nl.krein_signatures(elliptic, J, tol=1e-7)[1] == 0).all()
    quadruple = hyperbolic_quadruple(1e-5)
    lam, sig = nl.krein_signatures(quadruple, J)
    np.testing.assert_allclose(np.sort(np.abs(lam)), np.exp([-1e-5, -1e-5, 1e-5, 1e-5]), rtol=1e-9)
    assert (sig == 0).all() and np.abs(lam).max() > 1 + STABILITY_TOL
    assert (nl.krein_signatures(quadruple, J, tol=1e-4)[1] != 0).all()


@pytest.mark.parametrize(("angle", "signed"), [(3e-7, False), (3e-6, True)])
def test_a_pair_within_a_millionth_of_plus_one_has_no_signature(angle, signed):
    """At +-1 a multiplier's eigenvector is real and carries no signature; the documented rule counts a pair
    ``exp(+-i angle)`` as there while its imaginary part is within the width (1e-6), although its eigenvectors
    (those of a slow oscillator, ``(1, +-i) / sqrt 2``) still carry +-1: signatures 0 at 3e-7 rad, +-1 at 3e-6."""
    form = np.array([[0.0, 1.0], [-1.0, 0.0]])
    lam, sig = nl.krein_signatures(scipy.linalg.expm(angle * form), form)
    np.testing.assert_allclose(np.angle(lam), [angle, -angle], rtol=1e-9)
    assert sig.tolist() == ([1, -1] if signed else [0, 0])
