r"""The continuum limit: a uniform chain of many links tends to the hanging chain.

A heavy uniform chain (flexible rope) of length :math:`L` hanging from a fixed point
swings, at small amplitude, in the modes :math:`u(x) = J_0(2 \omega \sqrt{x / g})` with
:math:`x` the height above its free lower end; the top :math:`x = L` is fixed, so

.. math::

   \omega_k = \frac{j_{0,k}}{2} \sqrt{g / L},

with :math:`j_{0,k}` the k-th zero of the Bessel function :math:`J_0` (D. Bernoulli 1733,
Euler).  Hung from a free cart of mass :math:`m_0` instead, the top moves: the cart's
equation :math:`m_0 u_{tt}(L) = -\rho g L\, u_x(L)` turns the condition into

.. math::

   \frac{\mu z}{2} J_0(z) + J_1(z) = 0, \qquad z = 2 \omega \sqrt{L / g}, \qquad \mu = \frac{m_0}{\rho L},

whose roots run from the zeros of :math:`J_1` (a weightless cart, a free top) to those of
:math:`J_0` (an infinitely heavy one: the fixed top).

A uniform chain of :math:`N` point masses :math:`M / N` on links :math:`L / N` approaches these
frequencies with an error of order :math:`1 / N`; :func:`convergence` measures it.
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
