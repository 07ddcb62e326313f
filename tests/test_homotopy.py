"""The homotopy path tracker of ``pendpaper.design._homotopy``: its predictor, its corrector, its ends.

For ``n = 2`` the paths are known in closed form.  With ``x = H_11 d_1`` and ``y = H_22 d_2`` the scaled system
``F / e_k(lambda) = 1`` reads ``x + y = e_1``, ``x y = e_2 H_11 H_22 / (H_11 H_22 - u H_12^2)``: ``x`` and ``y`` are
the two roots of ``z^2 - e_1 z + Q(u)``, at ``u = 0`` the targets themselves (the two permutations), at ``u = 1``
the two solutions.  For any ``n`` the tracker's own record shows what its predictor does: an Euler (tangent) step
``d' du`` leaves a second-order error, ``O(step^2)``, so the corrector starts much nearer to where it ends than
the path's last point was; a step along anything but the tangent (a sign, a factor) leaves a first-order error.
"""

import math

import numpy as np
import pytest

import pendpaper as pp
from pendpaper.design import _homotopy
from pendpaper.design._stages import coupling_matrix


def tracked(monkeypatch, h, lam):
    """``all_solutions(h, lam)`` and the record of every corrector call: ``(u before, u after, last point,
    predicted point, corrected point, converged)``, the last point being the one the predictor stepped from."""
    calls, now = [], {"inside": False, "u": [None]}
    honest_correct, honest_system, honest_minors = _homotopy._correct, _homotopy._system, _homotopy._minors

    def system(d, *args):
        if not now["inside"]:
            now["d"] = d.copy()  # the predictor's Jacobian is taken at the path's current points
        return honest_system(d, *args)

    def minors(h, member, u):
        now["u"].append(u)
        return honest_minors(h, member, u)

    def correct(guess, *args):
        now["inside"] = True
        try:
            ok, found = honest_correct(guess, *args)
        finally:
            now["inside"] = False
        calls.append((now["u"][-2], now["u"][-1], now["d"], guess.copy(), found.copy(), ok.copy()))
        return ok, found

    monkeypatch.setattr(_homotopy, "_system", system)
    monkeypatch.setattr(_homotopy, "_minors", minors)
    monkeypatch.setattr(_homotopy, "_correct", correct)
    ends, lost = _homotopy.all_solutions(h, lam)
    return ends, lost, calls


def closed_form(h, lam, u):
    """The two paths of ``n = 2`` at ``u`` and their derivatives in ``u``: ``d = (x / H_11, y / H_22)``, rows the
    two roots ``x`` of ``z^2 - e_1 z + Q(u)`` (``y = e_1 - x``), and ``dx/du = -Q'(u) / (2 x - e_1)``."""
    e1, e2, det, b2 = lam.sum(), lam.prod(), h[0, 0] * h[1, 1], h[0, 1] ** 2
    q = e2 * det / (det - u * b2)
    dq = q * b2 / (det - u * b2)
    root = np.sqrt(complex(e1**2 - 4 * q))
    x = np.array([(e1 - root) / 2, (e1 + root) / 2])
    dx = -dq / (2 * x - e1)
    scale = np.array([h[0, 0], h[1, 1]])
    return np.column_stack((x, e1 - x)) / scale, np.column_stack((dx, -dx)) / scale


def nearest(rows, d):
    """The row of ``rows`` nearest to ``d`` (which closed-form branch a path is on)."""
    return int(np.argmin(np.abs(rows - d).max(axis=1)))


CASES = [([1.0, 1.0], [0.5, 4.0]), ([2.0, 0.5], [0.3, 3.0]), ([1.0, 3.0, 0.7], [0.21291899, 1.15551539, 4.06452564])]


@pytest.mark.parametrize(("masses", "lam"), CASES[:2], ids=["equal", "uneven"])
def test_the_predictor_is_the_tangent_step_of_the_closed_form(monkeypatch, masses, lam):
    """``n = 2``: every predicted point is the last one plus the tangent ``d'(u) u'(tau) step`` of the closed form
    (``u(tau) = tau + i BETA tau (1 - tau)``, so ``tau = Re u``), to 1e-9 relative: the last point is on the path to
    the corrector's 1e-11 (relative step), and the tangent there is the path's to that times the path's curvature.
    Every corrected point lies on a closed-form path at its ``u`` (to 1e-9), and the ends are the closed form's two
    solutions at ``u = 1``, which the forward solver confirms (to 1e-12 in ``omega^2``, its own accuracy)."""
    h, lam = coupling_matrix(masses), np.array(lam)
    ends, lost, calls = tracked(monkeypatch, h, lam)
    assert lost == 0 and len(calls) > 10
    for before, after, last, guess, found, ok in calls:
        assert ok.all()
        tau, step = before.real, after.real - before.real
        du = (1 + 1j * _homotopy.BETA * (1 - 2 * tau)) * step
        paths, slopes = closed_form(h, lam, before)
        for d, g in zip(last, guess, strict=True):
            k = nearest(paths, d)
            np.testing.assert_allclose(g, d + slopes[k] * du, rtol=1e-9, atol=0)
        for d in found:
            exact = closed_form(h, lam, after)[0]
            np.testing.assert_allclose(d, exact[nearest(exact, d)], rtol=1e-9, atol=0)
    exact = closed_form(h, lam, 1.0)[0]
    np.testing.assert_allclose(np.sort_complex(ends[:, 0]), np.sort_complex(exact[:, 0]), rtol=1e-12, atol=0)
    for d in ends.real:  # d_j = g T_j / (m_j l_j) (design._inverse): the chain, whose omega^2 are lam
        lengths = 9.81 * np.cumsum(np.array(masses)[::-1])[::-1] / (d * np.array(masses))
        np.testing.assert_allclose(pp.natural_frequencies(pp.Chain.fixed(masses, lengths)) ** 2, lam, rtol=1e-12)


@pytest.mark.parametrize(("masses", "lam"), CASES, ids=["equal", "uneven", "three"])
def test_the_predictor_leaves_a_second_order_error(monkeypatch, masses, lam):
    """Any ``n``: every step is accepted at the first try (the step only grows, 0.02 to 0.05), and on every path
    the predicted point is at most half as far from the corrected one as the last point was.  A tangent step's
    error is ``step^2 |d''| / 2`` against the step's ``step |d'|``, a ratio of the order of the step (measured at
    most 0.40, on the three-stage case); a first-order error leaves a ratio near 1 (no predictor: 0.98-1.01; the
    real step in place of the complex ``du``: 0.57-0.71) or 2 (the opposite sign: 1.99-2.00)."""
    h, lam = coupling_matrix(masses), np.array(lam)
    ends, lost, calls = tracked(monkeypatch, h, lam)
    assert lost == 0 and len(ends) == math.factorial(len(masses))
    for _, _, last, guess, found, ok in calls:
        assert ok.all()
        ratio = np.abs(found - guess).max(axis=1) / np.abs(found - last).max(axis=1)
        assert ratio.max() <= 0.5, ratio


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_the_minors_are_the_principal_minors_and_their_derivatives(n):
    """``det H(u)[S, S]`` for every subset ``S``, ``H(u) = diag(H) + sqrt(u) offdiag(H)``, against numpy's dense
    determinant (to ``n eps`` times the product of the row norms, Hadamard's bound on its rounding), and the
    derivative in ``u`` against a central difference, which is exact for these polynomials of degree
    ``<= n / 2 <= 2`` in ``u`` (to the rounding of the difference, ``eps |det| / step``)."""
    rng = np.random.default_rng(n)
    h = coupling_matrix(rng.uniform(0.3, 3.0, n))
    member = _homotopy._subsets(n)
    u, step = 0.37 + 0.21j, 1e-3
    det, ddet = _homotopy._minors(h, member, u)
    off = np.diag(np.diag(h, 1), 1)
    full = np.diag(np.diag(h)) + np.sqrt(u) * (off + off.T)
    eps = np.finfo(float).eps
    for k, rows in enumerate(member):
        sub = full[np.ix_(rows, rows)]
        scale = np.prod(np.linalg.norm(sub, axis=1))
        assert abs(det[k] - np.linalg.det(sub)) <= 4 * n * eps * scale, rows
    plus, minus = _homotopy._minors(h, member, u + step)[0], _homotopy._minors(h, member, u - step)[0]
    np.testing.assert_allclose(ddet, (plus - minus) / (2 * step), rtol=0,
                               atol=8 * eps * np.abs(det).max() / step)


@pytest.mark.parametrize("n", [2, 3])
def test_at_a_double_root_every_path_ends(n):
    """Equal links of equal masses are a double root of the design equations (the realizability boundary): the
    paths stop short of ``u = 1`` (``ENDGAME``) and Newton's method ends them there, so none is lost (a path
    followed into the double root meets a singular Jacobian); the ends are the equal-links chain's stages
    ``d_j = g T_j / (m_j l)`` (scaled as the targets), to ``sqrt(eps)``, the accuracy of a double root."""
    chain = pp.Chain.uniform(n, "fixed")
    lam = pp.natural_frequencies(chain) ** 2
    scale = np.exp(np.log(lam).mean())
    ends, lost = _homotopy.all_solutions(coupling_matrix(chain.masses), lam / scale)
    assert lost == 0 and len(ends) == math.factorial(n)
    stages = chain.g * np.arange(n, 0, -1) / chain.lengths / scale
    assert min(np.abs(d - stages).max() for d in ends) < 1e-7 * stages.max()


def test_paths_that_end_on_one_simple_root_are_followed_again():
    """The aLIGO quad's frequencies rounded to 1 mHz, the lowest less 1 mHz (0.439, 0.990, 1.977, 3.383 Hz; a
    case near a fold): at the full step two of the 24 paths end on one simple complex root (one jumped), which
    ``_collided`` finds; ``all_solutions`` follows them again with shorter steps, and then all 24 ends are
    distinct (farther apart than 1e-6, relative), so none is lost."""
    masses = [22.1, 21.8, 39.6, 39.6]
    lam = (2 * np.pi * np.array([0.439, 0.990, 1.977, 3.383])) ** 2
    lam = lam / np.exp(np.log(lam).mean())
    h = coupling_matrix(masses)
    member = _homotopy._subsets(4)
    by_size = (member.sum(axis=1)[:, None] == np.arange(1, 5)[None, :]).astype(float)
    e = np.poly(-lam)[1:]  # e_k(lam): prod (x + lam_j)
    system = (member, by_size, e)
    starts = (np.array([lam[list(p)] for p in _homotopy.permutations(range(4))]) / np.diag(h)).astype(complex)
    ends, ok = _homotopy._follow(h, starts, system, 1e-11, _homotopy.MAX_STEP)
    assert ok.all() and _homotopy._collided(h, ends, ok, system).sum() == 2
    ends, lost = _homotopy.all_solutions(h, lam)
    assert lost == 0 and len(ends) == 24
    gaps = [np.abs(a - b).max() / np.abs(a).max() for i, a in enumerate(ends) for b in ends[:i]]
    assert min(gaps) > 1e-6
