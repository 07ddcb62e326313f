r"""The whole suspension: a massive fibre at the bottom, vertical springs, and the vertical motion seen by the beam.

Two additions to the point-mass chain, both as pygwinc models its quadruple suspension
(``gwinc.suspension.suspQuad``; Gonzalez, Class. Quantum Grav. 17, 4409 (2000), "GG"):

**A massive fibre** (:class:`Fiber`).  The bottom link's :math:`N` fibres, each of linear density
:math:`\mu`, tension :math:`T` and bending stiffness :math:`E I` (complex, :math:`E (1 + i \phi)`), are a string
stiffened near its clamps.  Seen from the test mass, with the mass above held, the stage is
the frequency-dependent spring (GG eq. 9)

.. math::

    k(\omega) = N T \kappa\, \frac{\cos \kappa l + \kappa d \sin \kappa l}{\sin \kappa l - 2 \kappa d \cos \kappa l},

:math:`\kappa = \omega \sqrt{\mu / T}` the string's wavenumber and :math:`d = \sqrt{E I / T}` the bending
length.  Its limits are the physics the point-mass link lacks:

* :math:`\omega \to 0`: :math:`k = N T / (l - 2 d)`, the pendulum shortened by the bending length at each
  end (the *flexure*: 1.3 % stiffer for aLIGO's fibres), and, since :math:`d` grows as
  :math:`\sqrt{1 + i \phi} \approx 1 + i \phi / 2`,
  :math:`\operatorname{Im} k / \operatorname{Re} k = \phi d / (l - 2 d)`: the dissipation dilution
  :math:`D = (l - 2 d) / d \approx l / d` follows from the continuum (pygwinc's :math:`l / d` above);
* its poles, :math:`\tan \kappa l = 2 \kappa d`: the **violin modes**, near
  :math:`f_p = \frac{p}{2 l} \sqrt{T / \mu}`, where the fibre's own mass resonates (:math:`|k|` through
  infinity, the test mass nearly held).

The fibre enters the chain as link :math:`n`'s spring :math:`a_n k_n` with :math:`a_n = k(\omega) / k_n`, and
couples the mass above through the same spring: pygwinc's approximation.  For the test mass's own
response (its thermal noise) it is exact where the mass above is still, as it is at these
frequencies (40 kg against grams of fibre); a string held at both ends passes the motion of one end
to the other with :math:`N T \kappa / \sin \kappa l` instead (without the bending terms), so transmission
through the fibres differs from it by :math:`\cos \kappa l` (the peers chapter).

**Vertical springs** (:class:`Suspension`, ``vertical=``).  Each link may carry a vertical spring
:math:`k_{vj}` (blades; the fibres' stretch :math:`N E A / l`) with its own loss (the blades' bulk and
thermoelastic loss, :class:`~pendpaper.response.Anelastic`).  The vertical motion is a chain of
the same masses and these springs: :meth:`Suspension.vertical_chain` returns it as a
:class:`~pendpaper.model.Chain` whose link springs are the :math:`k_{vj}`, so every function of
:mod:`pendpaper.response` and :mod:`pendpaper.modal` applies to it (the bounce modes, the vertical
transmissibility, the vertical thermal noise).  The beam line is not quite horizontal at the two
ends of a km-long arm -- the local verticals differ by :math:`\theta = L / R_\text{earth}` -- so a vertical
motion :math:`z` moves the test mass along the beam by :math:`\theta z`, and the thermal noise seen by the
beam is :math:`S_x + \theta^2 S_z` (pygwinc's ``VHCoupling.theta``).
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validation import ArgumentTypeError, finite, positive, positive_array
from ..model import Chain
from ._damping import DAMPING_MODELS, Anelastic, Damping, Structural


@dataclass(frozen=True, repr=False)
class Fiber:
    r"""The bottom link's fibres (or wires) as massive strings with bending stiffness: violin modes and flexure.

    The :math:`N` fibres, each of linear density :math:`\mu`, tension :math:`T` and bending stiffness
    :math:`E I` (complex, :math:`E (1 + i \phi)`), are a string stiffened near its clamps.  Seen from the
    test mass, with the mass above held, the stage is the frequency-dependent spring (Gonzalez, Class.
    Quantum Grav. 17, 4409 (2000), eq. 9; pygwinc's ``suspQuad``)

    .. math::

        k(\omega) = N T \kappa \frac{\cos \kappa l + \kappa d \sin \kappa l}{\sin \kappa l - 2 \kappa d \cos \kappa l},
        \qquad \kappa = \omega \sqrt{\mu / T}, \quad d = \sqrt{E I / T},

    :math:`\kappa` the string's wavenumber and :math:`d` the bending length.  At :math:`\omega \to 0`,
    :math:`k = N T / (l - 2 d)`: the pendulum shortened by the bending length at each end (the flexure),
    whose loss gives the dilution :math:`D \approx l / d`; its poles,
    :math:`\tan \kappa l = 2 \kappa d`, are the violin modes, near
    :math:`f_p = \frac{p}{2 l} \sqrt{T / \mu}`.

    Parameters
    ----------
    wires : float
        How many fibres share the load, > 0.
    linear_density : float
        Each fibre's mass per length :math:`\mu`, kg/m, > 0 (:math:`\rho A`, the middle of a tapered fibre).
    bending_stiffness : float
        Each fibre's :math:`E I` at its clamps, N m^2, > 0 (a tapered fibre bends at its thicker ends).
    loss : Anelastic or Structural
        The fibre material's bending loss angle :math:`\phi` (one value; not diluted: the dilution follows
        from the continuum), e.g. bulk and surface loss with the thermoelastic peak.

    Examples
    --------
    >>> import numpy as np
    >>> import pendpaper as pp
    >>> fiber = pp.response.Fiber(4, 2.9e-4, 72e9 * np.pi * 4e-4**4 / 4, pp.response.Structural(4e-10))
    >>> d = np.sqrt(fiber.bending_stiffness / 97.1)  # the bending length, m
    >>> k = fiber.stiffness(0.0, tension=97.1, length=0.59)[0]  # static: the pendulum shortened by 2 d
    >>> f"{k.real:.6g}", f"{4 * 97.1 / (0.59 - 2 * d):.6g}"
    ('667.036', '667.036')
    >>> fiber.violin_frequencies(97.1, 0.59, 2).round(1)  # Hz; the string's p / (2 l) sqrt(T / mu): 490.4, 980.8
    array([496.9, 993.7])
    """

    wires: float
    linear_density: float
    bending_stiffness: float
    loss: Anelastic | Structural

    def __post_init__(self) -> None:
        for name in ("wires", "linear_density", "bending_stiffness"):
            object.__setattr__(self, name, positive(name, getattr(self, name)))
        if not isinstance(self.loss, (Anelastic, Structural)) or np.ndim(self.loss.eta) != 0:
            raise ArgumentTypeError(f"loss must be one Anelastic or Structural loss angle, got {self.loss!r}")

    def __repr__(self) -> str:
        return (f"Fiber(wires={self.wires!r}, linear_density={self.linear_density!r}, "
                f"bending_stiffness={self.bending_stiffness!r}, loss={self.loss!r})")

    def stiffness(self, omega: ArrayLike, tension: float, length: float) -> NDArray[np.complex128]:
        r"""The stage's horizontal spring :math:`k(\omega)` in N/m (the class's formula), at ``omega`` in rad/s (>= 0).

        ``tension`` is each fibre's (N, > 0), ``length`` the fibres' (m, > 0).
        """
        t, length = positive("tension", tension), positive("length", length)
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        phi = self.loss.factors(w, np.ones(1))[0][:, 0]  # 1 + i phi(omega)
        kappa = w * np.sqrt(self.linear_density / t)
        d = np.sqrt(self.bending_stiffness * phi / t)  # complex bending length
        x = kappa * length
        sinc = np.sinc(x / np.pi)  # sin(x) / x, 1 at x = 0
        return self.wires * t * (np.cos(x) + kappa * d * np.sin(x)) / (length * sinc - 2 * d * np.cos(x))

    def violin_frequencies(self, tension: float, length: float, count: int = 3) -> NDArray[np.float64]:
        r"""The first ``count`` violin modes in Hz, lossless, with the fibres' ends held: the poles of
        :meth:`stiffness`, :math:`\sin \kappa l = 2 \kappa d \cos \kappa l`, by Newton's method from the string's
        :math:`\kappa l = p \pi` (the bending lengths shorten the vibrating string to about :math:`l - 2 d`)."""
        t, length = positive("tension", tension), positive("length", length)
        c, d = np.sqrt(t / self.linear_density), np.sqrt(self.bending_stiffness / t)
        out = []
        for p in range(1, int(count) + 1):
            x = p * np.pi  # sin x - 2 (x / l) d cos x = 0, by Newton from the string's p pi
            for _ in range(50):
                f = np.sin(x) - 2 * x * d / length * np.cos(x)
                df = np.cos(x) - 2 * d / length * (np.cos(x) - x * np.sin(x))
                x -= f / df
            out.append(x / length * c / (2 * np.pi))
        return np.array(out)


NO_LOSS = Structural(0.0)
"""A lossless spring: :class:`Suspension`'s default ``vertical_loss``."""


@dataclass(frozen=True, repr=False)
class Suspension:
    r"""A suspension's whole loss model: the horizontal links, a massive fibre at the bottom, vertical springs.

    As a damping model (every function of :mod:`pendpaper.response` takes it) it is the
    horizontal chain: ``horizontal``'s loss on every link, the bottom link replaced by
    ``fiber``'s spring when one is given.  The vertical motion is the chain of
    :meth:`vertical_chain`; :func:`~pendpaper.response.thermal_noise` combines the two by
    ``direction``: the beam, tilted by the ``coupling`` angle :math:`\theta` (at the ends of a km-long arm the
    local verticals differ by :math:`\theta = L / R_\text{earth}`), sees :math:`S_x + \theta^2 S_z`.

    Parameters
    ----------
    horizontal : ViscousLinks, Structural, Dashpots or Anelastic
        The links' horizontal loss (the point-mass chain's; with a ``fiber``, its bottom entry is the
        point-mass model's and unused here).
    fiber : Fiber, optional
        The bottom link as massive fibres.
    vertical : array_like, optional
        Each link's vertical stiffness in N/m, > 0, top first (blades and wire stretch in series).
    vertical_loss : Structural or Anelastic
        The vertical springs' loss (default none).
    coupling : float
        The vertical-to-beam-line coupling angle :math:`\theta` in rad (default 0; NaN when unknown).

    Examples
    --------
    >>> import pendpaper as pp
    >>> quad = pp.Chain.fixed([22.1, 21.8, 39.6, 39.6], [0.416, 0.277, 0.341, 0.59], g=9.80665)
    >>> sus = pp.response.Suspension(pp.response.Structural(1e-6), vertical=[3400, 3900, 5200, 1.6e5],
    ...                              vertical_loss=pp.response.Structural(1e-4), coupling=6.3e-4)
    >>> chain, loss = sus.vertical_chain(quad)
    >>> pp.natural_frequencies(chain, unit="Hz").round(2)  # the bounce modes
    array([ 0.6 ,  2.37,  3.82, 14.37])
    """

    horizontal: Damping
    fiber: Fiber | None = None
    vertical: NDArray[np.float64] | None = None
    vertical_loss: Anelastic | Structural = NO_LOSS
    coupling: float = 0.0

    def __post_init__(self) -> None:
        if not isinstance(self.horizontal, DAMPING_MODELS):
            raise ArgumentTypeError(f"horizontal must be a damping model, got {self.horizontal!r}")
        if self.fiber is not None and not isinstance(self.fiber, Fiber):
            raise ArgumentTypeError(f"fiber must be a Fiber or None, got {self.fiber!r}")
        if not isinstance(self.vertical_loss, (Anelastic, Structural)):
            raise ArgumentTypeError(f"vertical_loss must be an Anelastic or Structural loss, got "
                                    f"{self.vertical_loss!r}")
        if self.vertical is not None:
            kv = positive_array("vertical", self.vertical)
            kv.setflags(write=False)
            object.__setattr__(self, "vertical", kv)
        theta = self.coupling
        unknown = isinstance(theta, numbers.Real) and np.isnan(theta)
        object.__setattr__(self, "coupling", float("nan") if unknown else finite("coupling", theta))

    def __repr__(self) -> str:
        vertical = None if self.vertical is None else self.vertical.tolist()
        return (f"Suspension({self.horizontal!r}, fiber={self.fiber!r}, vertical={vertical!r}, "
                f"vertical_loss={self.vertical_loss!r}, coupling={self.coupling!r})")

    def factors(self, omega: NDArray[np.float64], springs: NDArray[np.float64],
                lengths: NDArray[np.float64] | None = None) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
        r"""``(a, b)`` of ``horizontal``, the bottom link's :math:`a_n = k(\omega) / k_n` from the fibre (``lengths``:
        the chain's, to give the fibres' length and tension :math:`k_n l_n / N`)."""
        a, b = self.horizontal.factors(omega, springs, lengths)
        if self.fiber is not None:
            if lengths is None:
                raise ValueError("lengths must be given for a suspension with a fiber, got None")
            length = float(lengths[-1])
            k = self.fiber.stiffness(omega, springs[-1] * length / self.fiber.wires, length)
            a = a.copy()
            a[:, -1] = k / springs[-1]
        return a, b

    def uniform(self) -> bool:
        """Never (the model's loss differs from link to link, or with frequency)."""
        return False

    def vertical_chain(self, chain: Chain) -> tuple[Chain, Anelastic | Structural]:
        r"""The vertical motion of ``chain`` as a chain: the same masses on a fixed pivot, link :math:`j`'s spring
        :math:`k_{vj}` (its length :math:`g T_j / k_{vj}`), and ``vertical_loss``.

        A ValueError when the model has no vertical springs, or not one per link of ``chain``.
        """
        if self.vertical is None:
            raise ValueError("vertical must be given (one stiffness per link) for the vertical motion, got None")
        if self.vertical.size != chain.n:
            raise ValueError(f"vertical must hold one stiffness per link ({chain.n}), got {self.vertical.size}")
        hanging = np.cumsum(chain.masses[::-1])[::-1]
        return Chain.fixed(chain.masses, chain.g * hanging / self.vertical, g=chain.g), self.vertical_loss


MODELS = (*DAMPING_MODELS, Suspension)
"""Every damping model, for ``isinstance`` checks."""
