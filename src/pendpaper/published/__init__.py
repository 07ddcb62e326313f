"""The published-number registry: every number the paper prints, recomputed.

The paper's printed values live in ``pendpaper/data/published.toml`` as the *reference*
a computation is compared against.  :func:`reproduce` recomputes each from the
model now and calls it ``"reproduced"`` when it agrees within one unit of the
last printed digit (the paper truncates as often as it rounds), otherwise
``"discrepancy"``; each expected discrepancy carries a note explaining it.

Where the paper prints a frequency but not the parameter value it belongs to
(the end of a sweep it does not state), the record's quantity is
``"parameter"``: the value of that parameter which reproduces the printed
frequency, found by root finding.  Alone, any such record would be reproduced
by its own parameter; the records read at the same unstated value form a
``group``, and one is reproduced only when a single value of the parameter
reproduces it and another record of its group, each to its printed digits
(:meth:`Record.interval`: their intervals overlap).

>>> import pendpaper as pp
>>> r = pp.published.reproduce(ids=["3.1-eq41-omega1"])[0]
>>> r.printed, f"{r.computed:.3f}", r.status
('3.527', '3.527', 'reproduced')
"""


from ._registry import Record, Reproduction, check, records, reproduce

__all__ = [
    "Record",
    "Reproduction",
    "check",
    "records",
    "reproduce",
]
