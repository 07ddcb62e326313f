"""Benchmark of the structured solvers against the paper's dense eigenproblem (issue 7).

Run ``python benchmarks/bench_solvers.py`` (``make benchmark``).  Two tables:

1. every frequency of a uniform chain of ``--n`` links (3000), per pivot: the dense
   ``scipy.linalg.eigh(K, M)`` on the paper's matrices (as called, with the mode
   shapes, and with ``eigvals_only=True``), the structured
   ``pendpaper.natural_frequencies``, the LAPACK routines timed alone on prebuilt
   input (``dsterf``, the call on the fixed and cart chains' critical path, and
   ``dlasq1`` or ``dsbevd``), the speed-ups over both dense calls and the largest
   relative differences over the modes above the rigid zero;
2. the 5 lowest non-zero frequencies of a chain of ``--long`` links (10^6) of unit
   length and mass, each pivot in a fresh process: time, relative error against an
   mpmath reference (:func:`pendpaper.long_chain_reference`), the
   error's O(1/N) law ``N (omega / omega_inf - 1) -> -1/4`` (fixed top), and peak
   memory (``VmHWM``), also at a quarter of the length to show it grows linearly;
3. the time of ``import pendpaper`` in a fresh interpreter (it loads numpy and scipy only; the test suite
   checks which modules it loads, this the time it takes).

Times are the best of a few runs (wall clock); the machine's other load shows in them.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np
import scipy.linalg
import scipy.linalg.lapack as lapack

import pendpaper as pp
from pendpaper._linalg.lapack import bidiagonal_singular_values, tridiagonal_count_below, tridiagonal_eigenvalues
from pendpaper.modal._bidiagonal import spectrum_cut
from pendpaper.modal._forms import bidiagonal, hinged_band, link_gram
from pendpaper.modal._multiprecision import hanging_chain_limit, long_chain_reference, reference_frequencies
from pendpaper.model._chain import ChainArrays

PIVOTS = ("fixed", "cart", "tilt")


def best_time(run: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Shortest wall-clock time of ``repeats`` calls, and the last result."""
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = run()
        best = min(best, time.perf_counter() - start)
    return best, out


def full_spectrum_row(pivot: str, n: int, dense_repeats: int) -> dict[str, Any]:
    chain = pp.Chain.uniform(n, pivot)
    k_mat, m_mat = chain.stiffness_matrix(), chain.mass_matrix()
    t_values, lam = best_time(lambda: scipy.linalg.eigh(k_mat, m_mat, eigvals_only=True), dense_repeats)
    t_vectors, _ = best_time(lambda: scipy.linalg.eigh(k_mat, m_mat), dense_repeats)
    dense = np.sqrt(np.clip(lam, 0.0, None))
    t_struct, omega = best_time(lambda: pp.natural_frequencies(chain, workers=2), 7)
    arrays = ChainArrays.from_chain(chain)
    gram_d, gram_e = (a[0] for a in link_gram(arrays if pivot != "tilt" else ChainArrays.from_chain(
        chain.replace(pivot="fixed"))))
    t_sterf, _ = best_time(lambda: tridiagonal_eigenvalues(gram_d, gram_e), 7)
    elastic = slice(1, None) if pivot == "cart" else slice(None)
    if pivot == "tilt":
        band = hinged_band(arrays)[0]
        routine, (t_lapack, _) = "dsbevd", best_time(lambda: lapack.dsbevd(band, compute_v=0, lower=1), 7)
        own, below = np.nan, ""
    else:
        d, e = bidiagonal(arrays)
        routine, (t_lapack, dqds) = "dlasq1", best_time(lambda: bidiagonal_singular_values(d, e), 7)
        own = np.max(np.abs(omega[elastic] - dqds[0][elastic]) / dqds[0][elastic])
        cut = spectrum_cut(gram_d, gram_e)
        below = f"{tridiagonal_count_below(gram_d, gram_e, cut) / n:.0%}"
    diff = np.max(np.abs(omega[elastic] - dense[elastic]) / omega[elastic])
    return {"pivot": pivot, "vectors": t_vectors, "values": t_values, "structured": t_struct, "routine": routine,
            "lapack": t_lapack, "dsterf": t_sterf, "diff": diff, "own": own, "below": below}


def long_chain(pivot: str, n: int) -> pp.Chain:
    """Unit length, unit bob mass; a cart as heavy as the bobs; hinges of 1e-6 N m/rad."""
    return pp.Chain.uniform(n, pivot, mass=1.0 / n, length=1.0 / n, cart_mass=1.0, stiffness=1e-6)


def peak_rss_mb() -> float:
    with open("/proc/self/status") as status:
        line = next(x for x in status if x.startswith("VmHWM"))
    return int(line.split()[1]) / 1024


def child(pivot: str, n: int, k: int) -> None:
    """In a fresh process: time the ``k`` lowest non-zero frequencies; print JSON."""
    chain = long_chain(pivot, n)
    before = peak_rss_mb()
    count = k + (pivot == "cart")
    start = time.perf_counter()
    omega = pp.natural_frequencies(chain, k=count)
    seconds = time.perf_counter() - start
    print(json.dumps({"time": seconds, "omega": omega[count - k :].tolist(), "rss": peak_rss_mb(),
                      "rss_before": before}))


def run_child(pivot: str, n: int, k: int) -> dict[str, Any]:
    out = subprocess.run([sys.executable, __file__, "--child", pivot, str(n), str(k)], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=3000, help="links for the full spectrum (default 3000)")
    parser.add_argument("--long", type=int, default=10**6, help="links for the lowest modes (default 10^6)")
    parser.add_argument("--k", type=int, default=5, help="lowest non-zero modes of the long chain (default 5)")
    parser.add_argument("--dense-repeats", type=int, default=3)
    parser.add_argument("--child", nargs=3, metavar=("PIVOT", "N", "K"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        child(args.child[0], int(args.child[1]), int(args.child[2]))
        return 0

    env = {v: os.environ.get(v, "(unset)") for v in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE", "OPENBLAS_NUM_THREADS")}
    print(f"numpy {np.__version__}, scipy {scipy.__version__}, {os.cpu_count()} cores, "
          + ", ".join(f"{k}={v}" for k, v in env.items()))
    print(f"\n1. Every frequency, uniform chain of n = {args.n} (times in s, best of several runs)")
    print("   dense eigh(K, M): with mode shapes (as called) / eigvals_only; speed-up of the structured solver")
    print("   fixed, cart: dsterf on C C^T above the cut beside dqds below it (pendpaper.batch_frequencies);")
    print("   'dsterf' is that LAPACK call alone, 'dlasq1' dqds on every mode alone (the fixed chain's C C^T for")
    print("   tilt, a yardstick); 'below cut' the share of modes dqds takes; 'to dlasq1' the largest relative")
    print("   difference from dqds on every mode, 'to dense' from the dense solver (its own error)")
    print("   '/ floor': the structured time over that of the LAPACK call on its critical path alone (dsterf;")
    print("   dsbevd for tilt)")
    head = f"{'pivot':6} {'dense':>6} {'(values)':>8} {'structured':>10} {'dsterf':>7} {'/ floor':>8}"
    head += f" {'LAPACK alone':>15}"
    print(head + f" {'speed-up':>9} {'(values)':>8} {'below cut':>9} {'to dlasq1':>9} {'to dense':>8}")
    for pivot in PIVOTS:
        r = full_spectrum_row(pivot, args.n, args.dense_repeats)
        lapack_col = f"{r['lapack']:.4f} {r['routine']}"
        own = "" if np.isnan(r["own"]) else f"{r['own']:.1e}"
        floor = r["structured"] / (r["lapack"] if pivot == "tilt" else r["dsterf"])
        print(f"{r['pivot']:6} {r['vectors']:6.2f} {r['values']:8.2f} {r['structured']:10.4f} {r['dsterf']:7.4f} "
              f"{floor:8.2f} {lapack_col:>15} {r['vectors'] / r['structured']:8.1f}x "
              f"{r['values'] / r['structured']:7.1f}x {r['below']:>9} {own:>9} {r['diff']:8.1e}")

    print(f"\n2. The {args.k} lowest non-zero frequencies, n = {args.long} links, unit length and mass")
    print("   error: against pendpaper.long_chain_reference (tilt: no regular limit; at 2000 links against")
    print("   reference_frequencies); spread: that reference with one node fewer; peak RSS: VmHWM of a fresh process,")
    print("   its growth during the solve, and the same growth at n/4")
    print(f"{'pivot':6} {'time s':>7} {'max rel error':>14} {'(ref. spread)':>14} {'N(w/w_inf - 1)':>24}"
          f" {'peak RSS MB':>12} {'growth':>7} {'(n/4)':>6}")
    for pivot in PIVOTS:
        r = run_child(pivot, args.long, args.k)
        quarter = run_child(pivot, args.long // 4, args.k)
        omega = np.array(r["omega"])
        if pivot == "tilt":  # hinges: no regular continuum limit to interpolate to; check at 2000 links
            size = 2000
            chain = long_chain(pivot, size)
            ref = reference_frequencies(chain, range(args.k))
            err = max(float(abs(w - x) / x) for w, x in zip(pp.natural_frequencies(chain, k=args.k), ref, strict=True))
            error, spread, law = f"{err:.1e} @2000", "", ""
        else:
            ref = long_chain_reference(args.long, args.k, pivot)
            coarse = long_chain_reference(args.long, args.k, pivot, nodes=(200, 400, 800))
            error = f"{max(float(abs(w - x) / x) for w, x in zip(omega, ref, strict=True)):.1e}"
            spread = f"{max(float(abs(a - b) / a) for a, b in zip(ref, coarse, strict=True)):.0e}"
            limit = hanging_chain_limit(args.k, 1.0 if pivot == "cart" else None)
            law = " ".join(f"{float(args.long * (w / x - 1)):.3f}" for w, x in zip(omega[:3], limit, strict=False))
        print(f"{pivot:6} {r['time']:7.2f} {error:>14} {spread:>14} {law:>24} {r['rss']:12.0f} "
              f"{r['rss'] - r['rss_before']:7.0f} {quarter['rss'] - quarter['rss_before']:6.0f}")
    seconds = import_time()
    print(f"\n3. import pendpaper in a fresh interpreter: {seconds:.2f} s (best of {IMPORT_REPEATS})")
    return 0


IMPORT_REPEATS = 5
IMPORT_PROBE = "import time; t = time.perf_counter(); import pendpaper; print(time.perf_counter() - t)"


def import_time() -> float:
    """The best wall-clock time of ``import pendpaper`` over a few fresh interpreters, in seconds."""
    runs = [subprocess.run([sys.executable, "-c", IMPORT_PROBE], capture_output=True, text=True, check=True)
            for _ in range(IMPORT_REPEATS)]
    return min(float(r.stdout) for r in runs)


if __name__ == "__main__":
    sys.exit(main())
