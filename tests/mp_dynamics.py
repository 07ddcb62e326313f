"""A 40-digit reference for the forced response: the damped dynamic stiffness rebuilt in mpmath, solved densely.

Independent of ``pendpaper.response``: the chain's energies in the bob positions ``u_0 (pivot) ... u_n`` --
kinetic ``sum m_i u_i'^2 / 2``, link springs ``g T_j / l_j`` on ``u_j - u_{j-1}`` and hinges ``k_rj (theta_j -
theta_{j-1})^2 / 2`` with ``theta_j = (u_j - u_{j-1}) / l_j``, ``theta_0 = 0`` -- with each damping model's loss
written out from its definition, then ``mpmath.lu_solve`` on the dense matrix.
"""

from __future__ import annotations

import mpmath

import pendpaper as pp
from pendpaper.response import Dashpots, Structural, ViscousLinks

DIGITS = 40


def _values(x, n):
    return [mpmath.mpf(float(v)) for v in (list(x) if hasattr(x, "__len__") else [x] * n)]


def dynamic_stiffness(chain: pp.Chain, omega: float, damping) -> mpmath.matrix:
    """``Z(omega)`` over ``u_0 ... u_n`` (the pivot's row and column included)."""
    n, w = chain.n, mpmath.mpf(float(omega))
    m = [mpmath.mpf(float(chain.cart_mass or 0.0))] + [mpmath.mpf(float(x)) for x in chain.masses]
    lengths = [mpmath.mpf(float(x)) for x in chain.lengths]
    g = mpmath.mpf(float(chain.g))
    z = mpmath.matrix(n + 1, n + 1)
    for i in range(n + 1):
        z[i, i] = -(w**2) * m[i]

    def add(weight, combo):
        for a, ca in combo.items():
            for b, cb in combo.items():
                z[a, b] += weight * ca * cb

    if isinstance(damping, Structural):
        link = [1 + 1j * e for e in _values(damping.eta, n)]
        hinge = link
    elif isinstance(damping, ViscousLinks):
        link = [1 + 1j * w * b for b in _values(damping.beta, n)]
        hinge = link
    else:
        assert isinstance(damping, Dashpots)
        link, hinge, dash = [mpmath.mpf(1)] * n, [mpmath.mpf(1)] * n, _values(damping.c, n)
    for j in range(1, n + 1):
        hanging = sum(m[j:], mpmath.mpf(0))
        k = g * hanging / lengths[j - 1]
        add(link[j - 1] * k, {j - 1: -1, j: 1})
        if isinstance(damping, Dashpots):
            add(1j * w * dash[j - 1], {j - 1: -1, j: 1})
        if chain.stiffness is not None and chain.stiffness[j - 1] != 0:
            bend = {j - 1: -1 / lengths[j - 1], j: 1 / lengths[j - 1]}
            if j > 1:
                bend[j - 2] = bend.get(j - 2, 0) + 1 / lengths[j - 2]
                bend[j - 1] -= 1 / lengths[j - 2]
            add(hinge[j - 1] * mpmath.mpf(float(chain.stiffness[j - 1])), bend)
    return z


def _bobs(z: mpmath.matrix, rhs: list) -> mpmath.matrix:
    n = z.rows - 1
    sub = mpmath.matrix(n, n)
    for i in range(n):
        for j in range(n):
            sub[i, j] = z[i + 1, j + 1]
    return mpmath.lu_solve(sub, mpmath.matrix(rhs))


def reference(kind: str, chain: pp.Chain, omega: float, damping, bob: int, **extra) -> complex:
    """The transfer function ``kind`` at one frequency, to ``DIGITS`` digits, rounded to a complex double.

    ``kind``: ``"ground"`` (x_b / x_0), ``"sensor"`` ((x_0 - x_b) / a_0), ``"tilt"`` (x_b / alpha),
    ``"tilt_reading"`` (x_b / alpha - Lambda_b), ``"force"`` (x_b / F_at, ``at=``), ``"cart"`` (x_b / F_cart,
    ``bob=0`` the cart), ``"ground_tilt_reading"`` ((x_b - x_0) / alpha + Lambda_b with x_0 = h alpha, ``height=``).
    """
    with mpmath.workdps(DIGITS + 10):
        z = dynamic_stiffness(chain, omega, damping)
        n, w = chain.n, mpmath.mpf(float(omega))
        depth = sum((mpmath.mpf(float(x)) for x in chain.lengths[:bob]), mpmath.mpf(0))
        if kind in ("ground", "sensor", "ground_tilt_reading"):
            x = _bobs(z, [-z[i, 0] for i in range(1, n + 1)])[bob - 1]
            if kind == "ground":
                out = x
            elif kind == "sensor":
                out = (1 - x) / (-(w**2))
            else:
                h = mpmath.mpf(float(extra["height"]))
                out = h * (x - 1) + depth
        elif kind in ("tilt", "tilt_reading"):
            hinge = _hinge_factor(damping, w)  # the hinge torque b_1 k_r1 (theta_1 - alpha) forces bob 1
            rhs = [hinge * mpmath.mpf(float(chain.stiffness[0])) / mpmath.mpf(float(chain.lengths[0]))] + [0] * (n - 1)
            x = _bobs(z, rhs)[bob - 1]
            out = x if kind == "tilt" else x - depth
        elif kind == "force":
            rhs = [0] * n
            rhs[extra["at"] - 1] = 1
            out = _bobs(z, rhs)[bob - 1]
        elif kind == "cart":
            rhs = [1] + [0] * n
            out = mpmath.lu_solve(z, mpmath.matrix(rhs))[bob]
        else:
            raise ValueError(kind)
        return complex(out)


def _hinge_factor(damping, w):
    """``b_1``, the first hinge's complex factor."""
    if isinstance(damping, Structural):
        return 1 + 1j * _values(damping.eta, 1)[0]
    if isinstance(damping, ViscousLinks):
        return 1 + 1j * w * _values(damping.beta, 1)[0]
    return mpmath.mpf(1)
