"""Per-pixel strategies: the cost of handing each pixel its own randomized pattern, measured
as the sampling pass of a render (samples drawn, no shading), ns per sample.

    python bench/pixel_strategies.py                      # this build
    python bench/pixel_strategies.py --against DIR        # and the build importable from DIR,
                                                          # interleaved in the same run: ratios
Before the architecture change every `scramble` pixel built its generator by name (catalogue,
parameter parsing, tables); now the generator is built once and each pixel gets new keys.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys

# (label, generator, strategy, randomization, tables)
ROWS = [
    ("Sobol, Owen per pixel", "sobol", "scramble", "owen", 16),
    ("Halton, digit permutation per pixel", "halton", "scramble", "digit-permutation", 16),
    ("Halton, Owen per pixel", "halton", "scramble", "owen", 16),
    ("Halton, Cranley-Patterson per pixel", "halton", "scramble", "cranley-patterson", 16),
    ("Hammersley, Owen per pixel", "hammersley", "scramble", "owen", 16),
    ("Hammersley, digit permutation per pixel", "hammersley", "scramble", "digit-permutation", 16),
    ("GFSR set, Owen per pixel", "gfsr-set", "scramble", "owen", 16),
    ("GFSR set, digital shift per pixel", "gfsr-set", "scramble", "digital-shift", 16),
    ("lattice, Cranley-Patterson per pixel", "lattice", "scramble", "cranley-patterson", 16),
    ("jittered per pixel", "jittered", "scramble", "none", 16),
    ("Sobol Owen, table K=256", "sobol", "table", "owen", 256),
    ("Halton digit permutation, table K=256", "halton", "table", "digit-permutation", 256),
    ("GFSR M521, table K=16", "gfsr", "table", "none", 16),
]


def measure(size: int, spp: int, repeats: int) -> dict:
    from ldsample import _core

    out = {}
    for label, name, strategy, scr, k in ROWS:
        _core.render("zoneplate", name, spp, 32, 32, strategy, scr, 1, None, None, True, k, False)  # warm up
        best = float("inf")
        for _ in range(repeats):
            _, rs, ss, n, th = _core.render("zoneplate", name, spp, size, size, strategy, scr, 1, None, None, True, k, False)
            best = min(best, ss / n * 1e9)
        out[label] = best
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--spp", type=int, default=16)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--against", help="a folder holding another ldsample build (its package importable from there)")
    ap.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.json:
        print(json.dumps(measure(a.size, a.spp, a.repeats)))
        return
    import ldsample

    runs = {"this": [], "other": []}
    for _ in range(2):  # interleaved, best of both rounds
        runs["this"].append(measure(a.size, a.spp, a.repeats))
        if a.against:
            env = dict(os.environ, PYTHONPATH=a.against)
            r = subprocess.run([sys.executable, __file__, "--json", "--size", str(a.size), "--spp", str(a.spp), "--repeats", str(a.repeats)],
                               env=env, capture_output=True, text=True, check=True, cwd="/")
            runs["other"].append(json.loads(r.stdout))
    best = {k: {lab: min(r[lab] for r in v) for lab in v[0]} for k, v in runs.items() if v}
    print(f"# sampling pass of a {a.size}^2 zone plate render, {a.spp} spp, ns per sample (best of {2 * a.repeats}); "
          f"cores: {os.cpu_count()}; ldsample {ldsample.__version__}")
    head = f"{'strategy':42s} {'this build':>11s}"
    if a.against:
        head += f" {'other build':>12s} {'speedup':>8s}"
    print(head)
    for label, *_ in ROWS:
        line = f"{label:42s} {best['this'][label]:11.2f}"
        if a.against:
            o = best["other"][label]
            line += f" {o:12.2f} {o / best['this'][label]:7.2f}x"
        print(line)


if __name__ == "__main__":
    main()
