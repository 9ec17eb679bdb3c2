"""Generation benchmark: ldsample against scipy.stats.qmc and numpy, measured in one run.

Prints ns per coordinate (best of R repeats) and the ratio peer/ours (> 1: ours is faster).
Run: python bench/generate.py [--n-log2 20] [--repeats 5] [--dims 2 3 32]
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np

import ldsample


def best_time(fn, repeats: int) -> float:
    fn()  # warm up (first touch, lazy tables)
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n-log2", type=int, default=20)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--dims", type=int, nargs="+", default=[2, 3, 32])
    ap.add_argument("--skip-slow-peers", action="store_true", help="skip SciPy Halton at d=32")
    a = ap.parse_args()
    from scipy.stats import qmc
    import scipy

    n = 1 << a.n_log2
    print(f"# n = 2^{a.n_log2}, float64, best of {a.repeats}; cores: {os.cpu_count()}; "
          f"{platform.processor() or platform.machine()}; numpy {np.__version__}, scipy {scipy.__version__}, "
          f"ldsample {ldsample.__version__}")
    print(f"{'case':44s} {'d':>3s} {'ns/coord':>9s}   ratios (peer time / ours)")
    for d in a.dims:
        coords = n * d
        rng = np.random.default_rng(1)
        peers = {
            "numpy.random.random": best_time(lambda: rng.random((n, d)), a.repeats),
            "scipy Sobol(scramble=False)": best_time(lambda: qmc.Sobol(d, scramble=False).random(n), a.repeats),
            "scipy Sobol(scramble=True)": best_time(lambda: qmc.Sobol(d, scramble=True, rng=1).random(n), a.repeats),
            "scipy LatinHypercube": best_time(lambda: qmc.LatinHypercube(d, rng=1).random(n), a.repeats),
        }
        if not (a.skip_slow_peers and d > 3):
            reps = max(1, a.repeats // 2)
            peers["scipy Halton(scramble=False)"] = best_time(lambda: qmc.Halton(d, scramble=False).random(n), reps)
            peers["scipy Halton(scramble=True)"] = best_time(lambda: qmc.Halton(d, scramble=True, rng=1).random(n), reps)
        try:
            import qmcpy

            if d <= 9125:
                peers["qmcpy Lattice(randomize=False)"] = best_time(
                    lambda: qmcpy.Lattice(d, randomize=False, order="RADICAL INVERSE", seed=1)(n, warn=False), a.repeats)
                peers["qmcpy Lattice(randomize=SHIFT)"] = best_time(
                    lambda: qmcpy.Lattice(d, randomize="SHIFT", order="RADICAL INVERSE", seed=1)(n), a.repeats)
        except ImportError:
            print("# qmcpy not installed (pip install '.[bench]'): lattice rows have no peer")
        for name, t in peers.items():
            print(f"{'peer: ' + name:44s} {d:3d} {t / coords * 1e9:9.2f}")
        cases = [
            ("sobol none, 1 thread", "sobol", "none", 1, ["numpy.random.random", "scipy Sobol(scramble=False)"]),
            ("sobol none, all threads", "sobol", "none", None, ["numpy.random.random", "scipy Sobol(scramble=False)"]),
            ("sobol owen, 1 thread", "sobol", "owen", 1, ["scipy Sobol(scramble=True)"]),
            ("sobol owen, all threads", "sobol", "owen", None, ["scipy Sobol(scramble=True)"]),
            ("sobol lms, 1 thread", "sobol", "lms", 1, ["scipy Sobol(scramble=True)"]),
            ("halton none, 1 thread", "halton", "none", 1, ["scipy Halton(scramble=False)"]),
            ("halton none, all threads", "halton", "none", None, ["scipy Halton(scramble=False)"]),
            ("halton digit-permutation, 1 thread", "halton", "digit-permutation", 1, ["scipy Halton(scramble=True)"]),
            ("halton digit-permutation, all threads", "halton", "digit-permutation", None, ["scipy Halton(scramble=True)"]),
            ("halton owen, all threads", "halton", "owen", None, ["scipy Halton(scramble=True)"]),
            ("random (PCG64), 1 thread", "random", "none", 1, ["numpy.random.random"]),
            ("n-rooks, 1 thread", "n-rooks", "none", 1, ["scipy LatinHypercube"]),
            ("gfsr m521 direct, 1 thread", "gfsr", "none", 1, ["numpy.random.random"]),
            ("gfsr m521 direct, all threads", "gfsr", "none", None, ["numpy.random.random"]),
            ("lattice-sequence, 1 thread", "lattice-sequence", "none", 1, ["qmcpy Lattice(randomize=False)"]),
            ("lattice-sequence, all threads", "lattice-sequence", "none", None, ["qmcpy Lattice(randomize=False)"]),
            ("lattice-sequence shift, all threads", "lattice-sequence", "cranley-patterson", None, ["qmcpy Lattice(randomize=SHIFT)"]),
        ]
        own = {}
        for label, name, scr, workers, vs in cases:
            t = best_time(lambda: ldsample.points(name, n, d, scramble=scr, seed=1, workers=workers), a.repeats)
            own[label] = t
            ratios = "  ".join(f"{p}: {peers[p] / t:6.2f}x" for p in vs if p in peers)
            print(f"{label:44s} {d:3d} {t / coords * 1e9:9.2f}   {ratios}")
        # lattice with the same vector as a fixed N-point rule; GFSR served from a lookup table
        from ldsample import _core

        seq = _core.Generator("lattice-sequence", d, "none", None, None, None)
        kuo = np.rint(seq.fill(1 << 19, 1)[0] * 2**20).astype(np.int64)  # point 2^19 is z / 2^20: Kuo's vector
        lat = _core.Generator("lattice", d, "none", None, n, {"z": [int(v) for v in kuo]})
        tab = _core.Generator("gfsr", d, "none", None, None, {"table": n})
        extra = [
            ("lattice N=2^k fixed, all threads", lambda: lat.fill(0, n), ["qmcpy Lattice(randomize=False)"]),
            ("gfsr m521 lookup table, 1 thread", lambda: tab.fill(0, n, workers=1), ["numpy.random.random"]),
        ]
        for label, fn, vs in extra:
            t = best_time(fn, a.repeats)
            own[label] = t
            ratios = "  ".join(f"{p}: {peers[p] / t:6.2f}x" for p in vs if p in peers)
            print(f"{label:44s} {d:3d} {t / coords * 1e9:9.2f}   {ratios}")
        print(f"{'  gfsr direct / table (1 thread)':44s} {d:3d} {own['gfsr m521 direct, 1 thread'] / own['gfsr m521 lookup table, 1 thread']:9.2f}")
        print(f"{'  owen / none (1 thread)':44s} {d:3d} {own['sobol owen, 1 thread'] / own['sobol none, 1 thread']:9.2f}")
        print()


if __name__ == "__main__":
    main()
