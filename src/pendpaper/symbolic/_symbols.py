r"""The sympy symbols of a chain: coordinates, their rates, and the parameters.

Coordinates follow the paper.  The cart displacement is :math:`\theta_0` (a length,
the paper's name for it; the symbol ``theta_0``), the link angles from the downward vertical are
:math:`\theta_1, \dots, \theta_n`.  For the tilting platform (Sect. 4.2) the angles are the
absolute angles *after* the tilt, :math:`\theta'_1, \dots, \theta'_n` (the symbols ``thetaprime_j``), and the
platform angle :math:`\alpha` with its rates is a prescribed input, not a coordinate.  A rate
is a separate symbol (``thetadot_1`` prints as a dotted theta); the time
derivative is taken by the chain rule in :func:`pendpaper.symbolic.time_derivative`.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

import sympy as sp

from .._namespace import set_module
from .._validation import integer, one_of
from ..model import PIVOTS, Pivot

if TYPE_CHECKING:
    from ..model import Chain

Triple = tuple[sp.Symbol, sp.Symbol, sp.Symbol]
"""A quantity, its first and its second time derivative."""


@dataclass(frozen=True)
class ChainSymbols:
    """The symbols of one chain (``pivot``, ``n`` links); build it with :func:`chain_symbols`.

    Attributes
    ----------
    pivot : str
        ``"fixed"``, ``"cart"`` or ``"tilt"``.
    n : int
        Number of links.
    q, qd, qdd : tuple of sympy.Symbol
        Generalized coordinates (``theta_0`` first for the cart), their rates and accelerations.
    masses, lengths : tuple of sympy.Symbol
        ``m_1 ... m_n`` and ``l_1 ... l_n`` (positive).
    g : sympy.Symbol
        Gravitational acceleration (positive).
    cart_mass : sympy.Symbol or None
        ``m_0`` for the cart, else None.
    stiffness : tuple of sympy.Symbol or None
        Hinge stiffnesses ``k_r1 ... k_rn`` for the tilt pivot, else None.
    tilt : tuple of sympy.Symbol or None
        ``(alpha, alphadot, alphaddot)``, the prescribed platform tilt, for the tilt pivot, else None.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> s = pendpaper.symbolic.chain_symbols("cart", 2)
    >>> isinstance(s, pendpaper.symbolic.ChainSymbols)
    True
    >>> s.q, s.angles, s.cart_mass
    ((theta_0, theta_1, theta_2), (theta_1, theta_2), m_0)
    """

    pivot: Pivot
    n: int
    q: tuple[sp.Symbol, ...]
    qd: tuple[sp.Symbol, ...]
    qdd: tuple[sp.Symbol, ...]
    masses: tuple[sp.Symbol, ...]
    lengths: tuple[sp.Symbol, ...]
    g: sp.Symbol
    cart_mass: sp.Symbol | None
    stiffness: tuple[sp.Symbol, ...] | None
    tilt: Triple | None

    @property
    def angles(self) -> tuple[sp.Symbol, ...]:
        """The link angles (the coordinates without the cart's ``theta_0``)."""
        return self.q[1:] if self.pivot == "cart" else self.q

    @property
    def coordinates(self) -> tuple[Triple, ...]:
        """``(q, qdot, qddot)`` for every generalized coordinate."""
        return tuple(zip(self.q, self.qd, self.qdd, strict=True))

    @property
    def prescribed(self) -> tuple[Triple, ...]:
        """``(alpha, alphadot, alphaddot)`` for the tilt pivot; empty otherwise."""
        return () if self.tilt is None else (self.tilt,)

    @property
    def at_rest(self) -> dict[sp.Symbol, int]:
        """Substitution putting every coordinate, rate, acceleration and the tilt to zero."""
        return {s: 0 for triple in self.coordinates + self.prescribed for s in triple}

    def parameters(self) -> dict[str, object]:
        """The ``symbols`` dict of :func:`~pendpaper.symbolic.linearized_matrices`.

        Keys ``"masses"``, ``"lengths"``, ``"g"``, ``"coordinates"``, and ``"cart_mass"`` (cart)
        or ``"stiffness"`` and ``"tilt"`` (tilt pivot).
        """
        out: dict[str, object] = {"masses": self.masses, "lengths": self.lengths, "g": self.g, "coordinates": self.q}
        if self.cart_mass is not None:
            out["cart_mass"] = self.cart_mass
        if self.stiffness is not None:
            out["stiffness"] = self.stiffness
            out["tilt"] = self.tilt
        return out

    def values(self, chain: Chain) -> dict[sp.Symbol, float]:
        """Substitution giving the parameters the values of ``chain`` (same pivot and ``n``)."""
        if (chain.pivot, chain.n) != (self.pivot, self.n):
            raise ValueError(f"chain must have pivot={self.pivot!r} and n={self.n}, got {chain!r}")
        values = {self.g: chain.g, **dict(zip(self.masses, chain.masses, strict=True)),
                  **dict(zip(self.lengths, chain.lengths, strict=True))}
        if self.cart_mass is not None:
            values[self.cart_mass] = chain.cart_mass
        if self.stiffness is not None:
            values.update(zip(self.stiffness, chain.stiffness, strict=True))
        return {symbol: float(value) for symbol, value in values.items()}


def check_arguments(pivot: object, n: object) -> tuple[str, int]:
    """Validate ``pivot`` and ``n``; return them normalized or raise :class:`ValueError`."""
    return one_of("pivot", pivot, PIVOTS), integer("n", n, low=1)  # type: ignore[arg-type]


class PrimedAngle(sp.Symbol):
    r"""A tilt-pivot angle ``theta'_j`` or one of its rates, printed ``{\theta'_{j}}`` (braced).

    Sympy prints a plain symbol named ``thetaprime_1`` as ``{\theta}'_{1}``, whose
    square ``{\theta}'_{1}^{2}`` is a double exponent that MathJax rejects; the
    braces keep every power of the angle valid LaTeX.
    """

    def _latex(self, printer: object) -> str:
        stem, _, index = self.name.partition("_")
        accent = {"thetaprime": "", "thetaprimedot": r"\dot", "thetaprimeddot": r"\ddot"}[stem]
        body = rf"{accent}{{\theta}}'" if accent else r"\theta'"
        return rf"{{{body}_{{{index}}}}}"


def _triple(base: str, index: int | None = None) -> Triple:
    suffix = "" if index is None else f"_{index}"
    kind = PrimedAngle if base == "thetaprime" else sp.Symbol
    return tuple(kind(f"{base}{dots}{suffix}", real=True) for dots in ("", "dot", "ddot"))  # type: ignore[return-value]


@set_module("pendpaper.symbolic")
def chain_symbols(pivot: Pivot, n: int) -> ChainSymbols:
    """The symbols for a chain of ``n`` links on ``pivot`` (cached; equal calls return the same object).

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        The pivot.
    n : int
        Number of links, >= 1.

    Returns
    -------
    ChainSymbols
        The coordinates, their rates and accelerations, and the parameter symbols.

    Raises
    ------
    ValueError
        If ``pivot`` is not ``"fixed"``, ``"cart"`` or ``"tilt"``, or ``n`` is not an integer >= 1.

    Examples
    --------
    >>> import pendpaper.symbolic
    >>> s = pendpaper.symbolic.chain_symbols("tilt", 2)
    >>> s.q, s.stiffness, s.tilt
    ((thetaprime_1, thetaprime_2), (k_r1, k_r2), (alpha, alphadot, alphaddot))
    >>> s is pendpaper.symbolic.chain_symbols("tilt", 2)
    True
    """
    return _chain_symbols(*check_arguments(pivot, n))


@cache
def _chain_symbols(pivot: str, n: int) -> ChainSymbols:
    angle = "thetaprime" if pivot == "tilt" else "theta"
    triples = [_triple("theta", 0)] if pivot == "cart" else []
    triples += [_triple(angle, j) for j in range(1, n + 1)]
    q, qd, qdd = (tuple(t[i] for t in triples) for i in range(3))
    positive = {"positive": True}
    return ChainSymbols(
        pivot=pivot,
        n=n,
        q=q,
        qd=qd,
        qdd=qdd,
        masses=sp.symbols(f"m_1:{n + 1}", **positive),
        lengths=sp.symbols(f"l_1:{n + 1}", **positive),
        g=sp.Symbol("g", **positive),
        cart_mass=sp.Symbol("m_0", **positive) if pivot == "cart" else None,
        stiffness=sp.symbols(f"k_r1:{n + 1}", nonnegative=True) if pivot == "tilt" else None,
        tilt=_triple("alpha") if pivot == "tilt" else None,
    )
