"""pendpaper: the multiple pendulum on a fixed, translating or tilting pivot.

The reproducible companion of Bondada & Nair, "Dynamics of multiple pendulum
system under a translating and tilting pivot", Arch. Appl. Mech. 93, 3699-3740
(2023).  Frequencies are angular frequencies in rad/s (the paper labels them
"Hz").

>>> import pendpaper as pp
>>> c = pp.Chain.uniform(2, pivot="cart")
>>> pp.natural_frequencies(c).round(3)
array([0.   , 3.527, 6.813])
"""

from . import errata, matrices, published, sweep
from .chain import Chain
from .modal import Modes, modes, natural_frequencies

__all__ = ["Chain", "Modes", "errata", "matrices", "modes", "natural_frequencies", "published", "sweep"]
__version__ = "0.1.0"
