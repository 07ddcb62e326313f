"""Hypothesis profiles: ``ci`` (the default, used by ``make test`` and CI) and ``fuzz`` (``make fuzz``).

``ci`` is derandomized: every run draws the same examples, so a green suite stays green and a red one is red
for everybody.  ``fuzz`` draws fresh random examples, twenty times as many, to hunt for new counterexamples;
a failure it finds becomes a regression test (an ``@example`` or a plain test), never a skip.

Each property test states its budget under ``ci`` as ``@settings(max_examples=examples(N))``; :func:`examples`
scales it with the loaded profile.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

CI_EXAMPLES = 100
settings.register_profile("ci", derandomize=True, deadline=None, database=None, max_examples=CI_EXAMPLES,
                          print_blob=True)
settings.register_profile("fuzz", derandomize=False, deadline=None, max_examples=20 * CI_EXAMPLES,
                          print_blob=True, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def examples(n: int) -> int:
    """The number of examples for a test whose ``ci`` budget is ``n``, under the loaded profile."""
    return max(n, n * settings().max_examples // CI_EXAMPLES)
