r"""The continuum limit: a uniform chain of many links tends to the hanging chain.

A heavy uniform chain (flexible rope) of length ``L`` hanging from a fixed point
swings, at small amplitude, in the modes ``u(x) = J0(2 omega sqrt(x / g))`` with
``x`` the height above its free lower end; the top ``x = L`` is fixed, so

    omega_k = (j_{0,k} / 2) sqrt(g / L),

with :math:`j_{0,k}` the k-th zero of the Bessel function ``J0`` (D. Bernoulli 1733,
Euler).  Hung from a free cart of mass ``m_0`` instead, the top moves: the cart's
equation :math:`m_0 u_{tt}(L) = -\rho g L\, u_x(L)` turns the condition into

    (mu z / 2) J0(z) + J1(z) = 0,  z = 2 omega sqrt(L / g),  mu = m_0 / (rho L),

whose roots run from the zeros of ``J1`` (a weightless cart, a free top) to those of
``J0`` (an infinitely heavy one: the fixed top).

A uniform chain of ``N`` point masses ``M / N`` on links ``L / N`` approaches these
frequencies with an error of order ``1 / N``; :func:`convergence` measures it.
"""


from ._hanging_chain import (
    convergence,
    hanging_chain_frequencies,
    hanging_chain_roots,
    hanging_chain_shape,
    uniform_chain,
)

__all__ = [
    "convergence",
    "hanging_chain_frequencies",
    "hanging_chain_roots",
    "hanging_chain_shape",
    "uniform_chain",
]
