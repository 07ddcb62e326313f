"""The memory estimate of the modal solvers (``pendpaper._memory``, ``modal._solve._check``), term by term.

``natural_frequencies`` and ``modes`` refuse, before allocating anything, a solve whose estimate exceeds the memory
available.  The estimate is a sum of terms, each documented as a measurement with ``tracemalloc`` (NumPy reports its
allocations to it): about 320 bytes a link for the frequencies of a fixed or cart chain, 1,800 for a tilt chain's
(the banded solver beside Lanczos), 40 more a link per mode shape, and ``6 x 8 n^2`` for the ``n x n`` matrices of
the dense method and of many shapes of a tilt chain.  The oracle here is that measurement itself: the peak traced
while each method runs, on a chain large enough that the term under test dominates.  "About" is taken as: the
estimate is at least 0.8 of the peak (the documented figures are rounded measurements; an estimate below that
would let through a solve that does not fit) and at most 3 times it (a conservative estimate refuses too early,
never wrongly solves; the ``n^2`` term counts six copies where LAPACK keeps about three).  A term dropped or
mis-scaled (``8 n`` for ``8 n^2``, bytes for kilobytes) leaves the estimate far outside that band.
"""

import tracemalloc

import pytest

import pendpaper as pp
import pendpaper.modal._solve as solve


def estimate_and_peak(monkeypatch, chain, k, method, vectors):
    """The bytes the solve was estimated to need, and the peak the solve allocated (tracemalloc), measured on a
    second run (the first imports what the method needs, which tracemalloc would trace slowly)."""
    call = pp.modes if vectors else pp.natural_frequencies
    call(chain, k, method)
    estimates = []
    honest = solve.affordable
    monkeypatch.setattr(solve, "affordable", lambda what, needed: (estimates.append(needed), honest(what, needed)))
    tracing = tracemalloc.is_tracing()
    if not tracing:
        tracemalloc.start()
    tracemalloc.reset_peak()
    base = tracemalloc.get_traced_memory()[0]
    try:
        call(chain, k, method)
        peak = tracemalloc.get_traced_memory()[1] - base
    finally:
        if not tracing:
            tracemalloc.stop()
    (estimate,) = estimates
    return estimate, peak


CASES = {  # the term each case isolates: (pivot, links, k, method, vectors)
    "320 n: the k lowest of a fixed chain": ("fixed", 20000, 5, "auto", False),
    "320 n: every frequency of a cart chain": ("cart", 5000, None, "auto", False),
    "1800 n: every frequency of a long tilt chain": ("tilt", 2000, None, "auto", False),
    "40 n k: shapes of a fixed chain": ("fixed", 2000, 40, "auto", True),
    "40 n k: shapes of a long tilt chain by Lanczos": ("tilt", 2000, 20, "auto", True),
    "48 n^2: the dense frequencies": ("fixed", 400, None, "dense", False),
    "48 n^2: the dense shapes of a cart chain": ("cart", 300, None, "dense", True),
    "48 n^2: more tilt shapes than inverse iteration takes": ("tilt", 400, 65, "auto", True),
    "8 n^2: a few tilt shapes by the banded solver": ("tilt", 1000, 5, "auto", True),
}


@pytest.mark.parametrize(("pivot", "n", "k", "method", "vectors"), CASES.values(), ids=CASES.keys())
def test_the_estimate_is_the_measured_peak(monkeypatch, pivot, n, k, method, vectors):
    estimate, peak = estimate_and_peak(monkeypatch, pp.Chain.uniform(n, pivot), k, method, vectors)
    assert 0.8 * peak <= estimate <= 3 * peak, (estimate, peak)


def test_the_shape_term_grows_with_the_number_of_shapes(monkeypatch):
    """Doubling the shapes of a fixed chain adds ``40 n k`` to the estimate and about that to the peak: the
    increments agree to a factor of two (the term alone, the frequencies' share cancelling)."""
    chain = pp.Chain.uniform(2000, "fixed")
    (e1, p1), (e2, p2) = (estimate_and_peak(monkeypatch, chain, k, "auto", True) for k in (20, 40))
    assert e2 - e1 == 40 * chain.n * 20
    assert 0.5 * (p2 - p1) <= e2 - e1 <= 2 * (p2 - p1), (e2 - e1, p2 - p1)


@pytest.mark.slow
def test_the_dense_term_grows_as_n_squared(monkeypatch):
    """Doubling the links of a dense solve multiplies its peak by about four, as the estimate's ``n^2`` term."""
    (e1, p1), (e2, p2) = (estimate_and_peak(monkeypatch, pp.Chain.uniform(n, "fixed"), None, "dense", False)
                          for n in (200, 400))
    assert 3.5 < e2 / e1 < 4.0 and 3.0 < p2 / p1 < 4.5, (e2 / e1, p2 / p1)


def test_work_under_16_mib_is_not_checked_and_work_above_it_is(monkeypatch):
    """The memory is read only for work of at least UNCHECKED_BYTES: a machine reporting 1 byte free still solves a
    3-link chain, and refuses 16 MiB."""
    import pendpaper._memory as memory

    reads = []
    monkeypatch.setattr(memory, "available", lambda: reads.append(1) or 1)
    memory.affordable("a small solve", memory.UNCHECKED_BYTES - 1)
    assert reads == []
    refused = r"a large solve would need about 16\.8 MB of memory; this machine has 1 bytes"
    with pytest.raises(MemoryError, match=refused):
        memory.affordable("a large solve", memory.UNCHECKED_BYTES)
    assert reads == [1]
