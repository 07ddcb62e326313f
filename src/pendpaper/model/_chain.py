"""The pendulum chain: masses, link lengths, the pivot, and validation.

A :class:`Chain` describes the systems of the paper: ``n`` point masses hung one
below the other on massless rigid links from a pivot that is

* ``"fixed"`` -- a fixed point (the classical n-pendulum);
* ``"cart"`` -- a cart of mass ``cart_mass`` free to translate horizontally
  (paper Sects. 2-3);
* ``"tilt"`` -- a platform that can tilt, the links joined by flexible hinges of
  rotational stiffness ``stiffness`` (paper Sects. 4-5).  The first hinge joins
  the top link to the platform.

Every parameter is checked on construction; a bad one raises a
:class:`ValueError` naming the parameter and the value.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Literal, NamedTuple, get_args

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._memory import CHAIN_BYTES_PER_LINK, affordable
from .._validation import chain as check_chain
from .._validation import integer, one_of, positive, positive_array

Array = NDArray[np.float64]
Pivot = Literal["fixed", "cart", "tilt"]
Pivot.__doc__ = """What a chain hangs from: ``"fixed"``, a translating ``"cart"`` (Sects. 2-3) or a tilting platform,
``"tilt"``, with hinge springs (Sects. 4-5).  The type of every ``pivot`` argument; ``typing.get_args(Pivot)``
lists them."""
PIVOTS: tuple[str, ...] = get_args(Pivot)
"""The pivots, ``("fixed", "cart", "tilt")``: the values of :data:`Pivot`."""
STANDARD_GRAVITY = 9.81
"""The paper's value of g, 9.81 m/s² (Sect. 7): every chain's default ``g``."""


def _readonly(arr: NDArray[np.float64]) -> NDArray[np.float64]:
    arr = arr.copy()
    arr.flags.writeable = False
    return arr


@dataclass(frozen=True, eq=False)
class Chain:
    r"""A chain of point masses on rigid massless links below a pivot.

    Build one with :meth:`fixed`, :meth:`cart`, :meth:`tilt` or :meth:`uniform`
    rather than calling the class directly.

    Parameters
    ----------
    pivot : {"fixed", "cart", "tilt"}
        What the top link hangs from.
    masses : array_like, shape (n,)
        Bob masses :math:`m_1 \ldots m_n` in kg, top first; each > 0.
    lengths : array_like, shape (n,)
        Link lengths :math:`l_1 \ldots l_n` in m, top first; each > 0.
    cart_mass : float, optional
        Cart mass ``m_0`` in kg (> 0); required for, and only for, ``pivot="cart"``.
    stiffness : float or array_like, shape (n,), optional
        Hinge stiffnesses :math:`k_{r1} \ldots k_{rn}` in N m/rad (>= 0; a scalar applies to
        every hinge); required for, and only for, ``pivot="tilt"``.
    g : float, default 9.81
        Gravitational acceleration in m/s² (> 0).

    Examples
    --------
    >>> import pendpaper as pp
    >>> c = pp.Chain.cart([1, 1], [1, 1], cart_mass=1)
    >>> c.n, c.ndof
    (2, 3)
    """

    pivot: Pivot
    masses: NDArray[np.float64]
    lengths: NDArray[np.float64]
    cart_mass: float | None = None
    stiffness: NDArray[np.float64] | None = None
    g: float = STANDARD_GRAVITY
    _is_chain: ClassVar[bool] = True  # what the argument checks (pendpaper._validation.chain) recognize

    def __post_init__(self) -> None:
        one_of("pivot", self.pivot, PIVOTS)
        masses = positive_array("masses", self.masses)
        lengths = positive_array("lengths", self.lengths)
        if masses.size == 0:
            raise ValueError(f"masses must hold at least one link, got {self.masses!r}")
        if lengths.size != masses.size:
            raise ValueError(
                f"lengths must have one value per mass: masses has {masses.size}, "
                f"lengths has {lengths.size} ({self.lengths!r})"
            )
        g = positive("g", self.g)
        cart_mass = self.cart_mass
        if self.pivot == "cart":
            if cart_mass is None:
                raise ValueError("cart_mass is required for pivot='cart', got None")
            cart_mass = positive("cart_mass", cart_mass)
        elif cart_mass is not None:
            raise ValueError(f"cart_mass applies only to pivot='cart', got {cart_mass!r} for pivot={self.pivot!r}")
        stiffness = self.stiffness
        if self.pivot == "tilt":
            if stiffness is None:
                raise ValueError("stiffness is required for pivot='tilt', got None")
            if np.ndim(stiffness) == 0 and not isinstance(stiffness, (str, bytes)):
                stiffness = np.full(masses.size, positive("stiffness", stiffness, allow_zero=True))
            else:
                stiffness = positive_array("stiffness", stiffness, allow_zero=True)
                if stiffness.size != masses.size:
                    raise ValueError(
                        f"stiffness must be a scalar or have one value per link: masses has "
                        f"{masses.size}, stiffness has {stiffness.size} ({self.stiffness!r})"
                    )
            stiffness = _readonly(stiffness)
        elif stiffness is not None:
            raise ValueError(f"stiffness applies only to pivot='tilt', got {stiffness!r} for pivot={self.pivot!r}")
        object.__setattr__(self, "masses", _readonly(masses))
        object.__setattr__(self, "lengths", _readonly(lengths))
        object.__setattr__(self, "cart_mass", cart_mass)
        object.__setattr__(self, "stiffness", stiffness)
        object.__setattr__(self, "g", g)

    # ------------------------------------------------------------------ constructors
    @classmethod
    def fixed(cls, masses: ArrayLike, lengths: ArrayLike, g: float = STANDARD_GRAVITY) -> Chain:
        """A chain hanging from a fixed pivot."""
        return cls("fixed", masses, lengths, g=g)  # type: ignore[arg-type]

    @classmethod
    def cart(
        cls, masses: ArrayLike, lengths: ArrayLike, cart_mass: float, g: float = STANDARD_GRAVITY
    ) -> Chain:
        """A chain hanging from a cart of mass ``cart_mass`` free to move horizontally."""
        return cls("cart", masses, lengths, cart_mass=cart_mass, g=g)  # type: ignore[arg-type]

    @classmethod
    def tilt(
        cls, masses: ArrayLike, lengths: ArrayLike, stiffness: ArrayLike, g: float = STANDARD_GRAVITY
    ) -> Chain:
        """A chain hanging from a tilting platform, with hinge stiffness ``stiffness``."""
        return cls("tilt", masses, lengths, stiffness=stiffness, g=g)  # type: ignore[arg-type]

    @classmethod
    def uniform(
        cls,
        n: int,
        pivot: Pivot,
        *,
        mass: float = 1.0,
        length: float = 1.0,
        cart_mass: float = 1.0,
        stiffness: float = 1.0,
        g: float = STANDARD_GRAVITY,
    ) -> Chain:
        """The paper's baseline: ``n`` equal links (1 kg, 1 m; cart 1 kg; k_r = 1).

        Parameters
        ----------
        n : int
            Number of links, >= 1.
        pivot : {"fixed", "cart", "tilt"}
            The pivot (required: the paper's baseline exists for each). ``cart_mass`` is used
            only for ``"cart"`` and ``stiffness`` only for ``"tilt"``.

        Raises
        ------
        MemoryError
            Before anything is allocated, if the chain would not fit in the memory
            available (about 50 bytes a link), naming what it would need.
        """
        n = integer("n", n, low=1)
        one_of("pivot", pivot, PIVOTS)
        mass = positive("mass", mass)
        length = positive("length", length)
        affordable(f"a chain of {n:,} links", CHAIN_BYTES_PER_LINK * n)
        masses, lengths = np.full(n, mass), np.full(n, length)
        if pivot == "cart":
            return cls.cart(masses, lengths, cart_mass, g=g)
        if pivot == "tilt":
            return cls.tilt(masses, lengths, stiffness, g=g)
        return cls(pivot, masses, lengths, g=g)  # type: ignore[arg-type]

    # ------------------------------------------------------------------ derived data
    @property
    def n(self) -> int:
        """Number of links (pendulums)."""
        return int(self.masses.size)

    @property
    def ndof(self) -> int:
        """Degrees of freedom: ``n``, plus one for the cart."""
        return self.n + (self.pivot == "cart")

    @property
    def hanging_mass(self) -> NDArray[np.float64]:
        r""":math:`T_j = m_j + \ldots + m_n`: the mass below (and at) bob ``j``; link ``j`` carries :math:`g T_j`."""
        return np.cumsum(self.masses[::-1])[::-1]

    @property
    def total_mass(self) -> float:
        """Mass of the bobs (the cart excluded)."""
        return float(self.masses.sum())

    @property
    def total_length(self) -> float:
        """Sum of the link lengths."""
        return float(self.lengths.sum())

    def mass_matrix(self) -> NDArray[np.float64]:
        """The paper's linearized mass matrix, eqs. (40)/(45) or (78); see :mod:`pendpaper.model`."""
        from ._matrices import mass_matrix

        return mass_matrix(self)

    def stiffness_matrix(self) -> NDArray[np.float64]:
        """The paper's linearized stiffness matrix, eqs. (40)/(44) or (77); see :mod:`pendpaper.model`."""
        from ._matrices import stiffness_matrix

        return stiffness_matrix(self)

    # ------------------------------------------------------------------ variants
    def replace(self, **changes: object) -> Chain:
        """A copy with some fields changed (validated again).

        ``chain.replace(pivot="fixed")`` drops the cart and the hinges; switching to
        ``"cart"`` or ``"tilt"`` needs ``cart_mass`` or ``stiffness``.
        """
        fields = {
            "pivot": self.pivot,
            "masses": self.masses,
            "lengths": self.lengths,
            "cart_mass": self.cart_mass,
            "stiffness": self.stiffness,
            "g": self.g,
        }
        unknown = set(changes) - set(fields)
        if unknown:
            raise ValueError(f"replace() got unknown field(s) {sorted(unknown)}; fields are {sorted(fields)}")
        new_pivot = changes.get("pivot", self.pivot)
        if new_pivot != self.pivot:
            if new_pivot != "cart":
                fields["cart_mass"] = None
            if new_pivot != "tilt":
                fields["stiffness"] = None
        fields.update(changes)
        return Chain(**fields)  # type: ignore[arg-type]

    def with_link(
        self,
        link: int,
        *,
        mass: float | None = None,
        length: float | None = None,
        stiffness: float | None = None,
    ) -> Chain:
        """A copy with link ``link`` (1-based, top = 1, as in the paper) changed."""
        link = integer("link", link, low=1, high=self.n, what="a link number")
        changes: dict[str, object] = {}
        for field_name, arg, value, current in (
            ("masses", "mass", mass, self.masses),
            ("lengths", "length", length, self.lengths),
            ("stiffness", "stiffness", stiffness, self.stiffness),
        ):
            if value is None:
                continue
            if current is None:
                raise ValueError(f"stiffness applies only to pivot='tilt', got {value!r} for pivot={self.pivot!r}")
            arr = np.array(current, dtype=float)
            arr[link - 1] = positive(arg, value, allow_zero=arg == "stiffness")
            changes[field_name] = arr
        return self.replace(**changes)

    def add_links(self, count: int, where: str = "below", *, mass: float = 1.0, length: float = 1.0,
                  stiffness: float = 1.0) -> Chain:
        """A copy with ``count`` links added ``"below"`` the bottom bob or ``"above"`` the top link.

        Links added above go between the pivot and the old top link; the old links
        keep their parameters.  New hinges (tilt pivot) get ``stiffness``.
        """
        count = integer("count", count, low=0)
        one_of("where", where, ("below", "above"))
        mass = positive("mass", mass)
        length = positive("length", length)
        new_m, new_l = np.full(count, mass), np.full(count, length)
        parts = [(self.masses, new_m), (self.lengths, new_l)]
        if self.stiffness is not None:
            parts.append((self.stiffness, np.full(count, positive("stiffness", stiffness, allow_zero=True))))
        joined = [np.concatenate((old, new) if where == "below" else (new, old)) for old, new in parts]
        changes: dict[str, object] = {"masses": joined[0], "lengths": joined[1]}
        if self.stiffness is not None:
            changes["stiffness"] = joined[2]
        return self.replace(**changes)

    def __repr__(self) -> str:
        def fmt(a: NDArray[np.float64]) -> str:
            return np.array2string(a, separator=", ", threshold=8, edgeitems=3)

        parts = [f"pivot={self.pivot!r}", f"masses={fmt(self.masses)}", f"lengths={fmt(self.lengths)}"]
        if self.cart_mass is not None:
            parts.append(f"cart_mass={self.cart_mass!r}")
        if self.stiffness is not None:
            parts.append(f"stiffness={fmt(self.stiffness)}")
        parts.append(f"g={self.g!r}")
        return f"Chain({', '.join(parts)})"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Chain):
            return NotImplemented
        return (
            self.pivot == other.pivot
            and np.array_equal(self.masses, other.masses)
            and np.array_equal(self.lengths, other.lengths)
            and self.cart_mass == other.cart_mass
            and (self.stiffness is None) == (other.stiffness is None)
            and (self.stiffness is None or np.array_equal(self.stiffness, other.stiffness))
            and self.g == other.g
        )

    __hash__ = None  # type: ignore[assignment]


class ChainArrays(NamedTuple):
    """The parameters of ``p`` chains of one pivot and one length ``n``, one row per chain.

    Attributes
    ----------
    pivot : str
        ``"fixed"``, ``"cart"`` or ``"tilt"``.
    masses, lengths : ndarray, shape (p, n)
    cart_mass : ndarray, shape (p,), or None
    stiffness : ndarray, shape (p, n), or None
        Hinge stiffnesses (tilt pivot).
    g : ndarray, shape (p,)

    Examples
    --------
    >>> import pendpaper as pp
    >>> batch = pp.model.ChainArrays.from_chain(pp.Chain.uniform(2, "cart"), 3)
    >>> batch.masses.shape, batch.chain(2)
    ((3, 2), Chain(pivot='cart', masses=[1., 1.], lengths=[1., 1.], cart_mass=1.0, g=9.81))
    """

    pivot: Pivot
    masses: Array
    lengths: Array
    cart_mass: Array | None
    stiffness: Array | None
    g: Array

    @classmethod
    def from_chain(cls, chain: Chain, points: int = 1) -> ChainArrays:
        """``points`` copies of ``chain`` (rows are writable, to be varied).

        Examples
        --------
        >>> import pendpaper as pp
        >>> pp.model.ChainArrays.from_chain(pp.Chain.uniform(2, "cart"), 3).cart_mass
        array([1., 1., 1.])
        """
        check_chain("chain", chain)
        points = integer("points", points, low=0)

        def rows(a: Array) -> Array:
            return np.tile(a, (points, 1))

        cart = None if chain.cart_mass is None else np.full(points, chain.cart_mass)
        stiffness = None if chain.stiffness is None else rows(chain.stiffness)
        return cls(chain.pivot, rows(chain.masses), rows(chain.lengths), cart, stiffness, np.full(points, chain.g))

    def chain(self, row: int = 0) -> Chain:
        """Chain ``row`` as a :class:`Chain`."""
        cart = None if self.cart_mass is None else float(self.cart_mass[row])
        stiffness = None if self.stiffness is None else self.stiffness[row]
        return Chain(self.pivot, self.masses[row], self.lengths[row], cart, stiffness, float(self.g[row]))

    @property
    def hanging_mass(self) -> Array:
        r""":math:`T_j = m_j + \ldots + m_n`, shape (p, n)."""
        return np.cumsum(self.masses[:, ::-1], axis=1)[:, ::-1]
