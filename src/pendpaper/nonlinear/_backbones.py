"""Backbone curves: the frequency of a nonlinear normal mode against its amplitude, by shooting."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.integrate
import scipy.optimize
import scipy.special
from numpy.typing import ArrayLike, NDArray

from .._validation import angles, integer, positive
from .._validation import chain as check_chain
from ..modal import modes as linear_modes
from ..model import Chain
from ._integration import _mode_index
from ._model import bob_positions, equations_of_motion


def simple_pendulum_ratio(amplitude: ArrayLike) -> NDArray[np.float64]:
    """Exact ``omega(A) / omega_0 = pi / (2 K(sin^2(A/2)))`` of a single pendulum on a fixed pivot.

    ``K`` is the complete elliptic integral of the first kind (parameter ``m``);
    for small ``A`` the ratio is ``1 - A^2/16 + ...``.  ``amplitude`` in rad, in [0, pi).
    """
    a = angles("amplitude", amplitude)
    return np.pi / (2.0 * scipy.special.ellipk(np.sin(a / 2.0) ** 2))


class Backbone(NamedTuple):
    """Frequency of a nonlinear normal mode against amplitude, from :func:`backbone`."""

    amplitude: NDArray[np.float64]
    """Amplitude in rad: the largest link angle, or the chosen link's angle."""
    frequency: NDArray[np.float64]
    """Angular frequency of the periodic motion, rad/s."""
    q0: NDArray[np.float64]
    """Shape (len(amplitude), ndof): the turning-point configuration of each periodic motion.

    For the cart pivot the cart is placed so that the centre of mass is at ``x = 0``;
    half a period later the configuration is then exactly ``-q0``."""


MAX_STEP = 0.1
"""Largest amplitude step (rad) of the backbone continuation."""


@dataclass(frozen=True)
class _Shooting:
    """Periodic motions from rest: the angles at the turning point and the half period ``tau pi / omega``."""

    chain: Chain
    omega: float
    rtol: float
    atol: float

    def orbit(self, a: float, pin: int, guess: NDArray[np.float64], tau: float) -> tuple[NDArray, float] | None:
        """Solve for the periodic motion with ``|angle[pin]| = a`` near ``guess``; ``None`` if not found."""
        chain, cart = self.chain, int(self.chain.pivot == "cart")
        rhs, nd = equations_of_motion(chain), chain.ndof
        free, sign = np.delete(np.arange(chain.n), pin), np.sign(guess[pin])

        def angles(z: NDArray[np.float64]) -> NDArray[np.float64]:
            out = np.empty(chain.n)
            out[pin], out[free] = sign * a, a * z[:-1]
            return out

        def residual(z: NDArray[np.float64]) -> NDArray[np.float64]:
            y0 = np.zeros(2 * nd)
            y0[cart:nd] = angles(z)
            sol = scipy.integrate.solve_ivp(rhs, (0.0, z[-1] * np.pi / self.omega), y0, method="DOP853",
                                            rtol=self.rtol, atol=self.atol)
            return sol.y[nd + cart :, -1] / (a * self.omega)

        sol = scipy.optimize.root(residual, np.append(guess[free] / a, tau), method="hybr", options={"xtol": 1e-10})
        if np.abs(sol.fun).max() > 1e-8 or sol.x[-1] <= 0:
            return None
        return angles(sol.x), float(sol.x[-1])


def backbone(
    chain: Chain,
    mode: int,
    amplitudes: ArrayLike,
    *,
    link: int | None = None,
    rtol: float = 1e-11,
    atol: float = 1e-13,
) -> Backbone:
    """Backbone curve: the frequency of mode ``mode`` against its amplitude.

    For each amplitude ``A`` the periodic motion (nonlinear normal mode) that
    continues the linear mode is found by shooting: released from rest in a
    configuration of amplitude ``A`` (first guess: the linear mode shape scaled
    to ``A``), the angles and the half period ``T/2`` are adjusted until every
    velocity vanishes again at ``T/2``.  By time reversibility the motion is
    then periodic with period ``T``; the frequency is ``2 pi / T``.  The branch
    is followed from ``A = 0`` in steps of at most :data:`MAX_STEP` rad, each
    predicted from the previous two.

    Parameters
    ----------
    chain : Chain
    mode : int
        Mode number, 1 ... n (the non-zero modes, ascending).
    amplitudes : array_like
        Amplitudes in rad, each in [0, pi); 0 gives the linear frequency.
    link : int, optional
        Link whose angle at the turning point is the amplitude (1-based).  Default:
        the largest link angle (a link's own amplitude can reach a maximum along
        the branch, where the largest angle keeps growing).
    rtol, atol : float
        Integrator tolerances.

    Returns
    -------
    Backbone
        In the order of ``amplitudes``.

    Raises
    ------
    RuntimeError
        If the continuation cannot follow the branch (it may end or fold back).

    Examples
    --------
    >>> import numpy as np, pendpaper as pp
    >>> from pendpaper.nonlinear import backbone
    >>> b = backbone(pp.Chain.fixed([1], [1]), 1, [np.pi / 2])
    >>> (b.frequency / np.sqrt(9.81)).round(4)   # 1 - A^2/16 + ... : the simple pendulum at 90 degrees
    array([0.8472])
    """
    chain = check_chain("chain", chain)
    column = _mode_index(chain, mode)
    if link is not None:
        link = integer("link", link, low=1, high=chain.n)
    amps = np.atleast_1d(angles("amplitudes", amplitudes))
    if amps.ndim != 1:
        raise ValueError(f"amplitudes must be one-dimensional, got shape {amps.shape}: {amplitudes!r}")
    lin = linear_modes(chain)
    cart = int(chain.pivot == "cart")
    omega, phi = lin.frequencies[column], lin.shapes[cart:, column]
    if link is not None and abs(phi[link - 1]) < 1e-9 * np.abs(phi).max():
        raise ValueError(f"link {link} does not move in mode {mode}; measure the amplitude on another link")
    shooting = _Shooting(chain, omega, positive("rtol", rtol), positive("atol", atol))

    def measure(angles: NDArray[np.float64]) -> float:
        return float(np.abs(angles).max() if link is None else abs(angles[link - 1]))

    # branch points (amplitude, angles / amplitude, tau); the first is the linear mode
    branch = [(0.0, phi / measure(phi), 1.0)]
    freq, q0s = np.empty(amps.size), np.zeros((amps.size, chain.ndof))
    step = MAX_STEP
    for i in np.argsort(amps):
        while branch[-1][0] < amps[i]:
            a = min(amps[i], branch[-1][0] + step)
            (a1, u1, t1), (a0, u0, t0) = branch[-1], branch[max(len(branch) - 2, 0)]
            slope = 0.0 if a1 == a0 else (a - a1) / (a1 - a0)
            u, tau = u1 + slope * (u1 - u0), t1 + slope * (t1 - t0)
            pin = int(np.argmax(np.abs(u))) if link is None else link - 1
            found = shooting.orbit(a, pin, a * u, tau)
            if found is not None and abs(measure(found[0]) - a) > 1e-9 * a:  # another link outgrew the pinned one
                pin = int(np.argmax(np.abs(found[0])))
                found = shooting.orbit(a, pin, found[0] * a / measure(found[0]), found[1])
            near = found is not None and max(np.abs(found[0] / a - u).max(), abs(found[1] - tau)) < 0.05
            if not near:
                step /= 2
                if step < 1e-4:
                    raise RuntimeError(f"backbone of mode {mode} cannot be continued beyond amplitude "
                                       f"{branch[-1][0]:.6g} rad (asked for {amps[i]:.6g} rad)")
                continue
            branch.append((a, found[0] / a, found[1]))
            step = min(MAX_STEP, 1.5 * step)
        a, u, tau = branch[-1] if amps[i] > 0 else (0.0, branch[0][1], 1.0)
        freq[i] = omega / tau
        q0s[i, cart:] = a * u
        if cart:
            x = bob_positions(chain, q0s[i])[0][1:]
            q0s[i, 0] = -chain.masses @ x / (chain.cart_mass + chain.total_mass)
    return Backbone(amps, freq, q0s)
