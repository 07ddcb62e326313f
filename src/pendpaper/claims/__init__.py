"""The paper's conclusions as executable checks.

Every qualitative conclusion of Sect. 7 of the paper -- and the summary claims of
Sects. 6.1-6.2 it repeats, plus the tilting-pivot claims of Sect. 6.2 -- is a
claim, read from ``data/claims.toml`` (the claims as data, :data:`CLAIMS`, each naming the test it
runs): the paper's words, where they are, and a test run over a range
of systems (the paper's equal-link baseline for ``n = 1 ... 25`` and chains with
random masses, lengths, cart masses and hinge stiffnesses drawn with a fixed
seed).  :func:`evaluate` returns a :class:`ClaimResult` with the verdict and the
first counterexample found (``ClaimResult.counterexample``: the chain before and after the change, the
mode and which way it moved) that anyone can recompute.

Words are read the way the paper uses them: "the frequency of the k-th pendulum"
is the k-th lowest non-zero natural frequency (mode ``k``); a mass "increase"
is a tenfold one for every mass claim (1 to 10 kg: the book's
assumption, the paper states no range for its mass sweeps) and a frequency "increases" when it
ends above where it started.  Where the paper says a change of lengths or of
stiffness moves *every* frequency one way, the sweep (lengths 0.1 ... 3 m,
stiffness times 1 ... 10) is tested step by step.  A change smaller than
:math:`10^{-9}` times the largest frequency is rounding: it contradicts nothing.

Verdicts (``ClaimResult.verdict``, one of :data:`VERDICTS`): ``"holds"`` -- no system tested contradicts it;
``"holds for the paper's chains, not in general"`` -- none of the paper's own
equal-link chains does, but other chains do (counted apart from the errors);
``"does not hold"`` -- at least half of the systems tested do; ``"holds only
partly"`` -- in between.

>>> import pendpaper as pp
>>> r = pp.claims.evaluate("stiffness-raises-frequencies")
>>> r.verdict, r.failed
('holds', 0)
"""


from ._checks import tilt_middle_mass_rule
from ._claims import CLAIMS, check, evaluate
from ._framework import N_MAX, VERDICTS, ClaimResult

__all__ = [
    "CLAIMS",
    "N_MAX",
    "VERDICTS",
    "ClaimResult",
    "check",
    "evaluate",
    "tilt_middle_mass_rule",
]
