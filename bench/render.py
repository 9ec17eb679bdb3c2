"""Render benchmark: the 512^2 zone plate at 16 / 64 / 256 spp for every generator, times and
RMSE against the exact reference, with each time as a ratio to the `random` generator measured
in the same run (the paper's Tables 1-2 are ratios in spirit). Then the test scene at 16 spp.
Run: python bench/render.py [--size 512] [--spps 16 64 256]
"""

from __future__ import annotations

import argparse
import os
import platform

import ldsample

# (label, generator, strategy, randomization, params): the paper's generators first
ROWS = [
    ("random (PCG64), stream", "random", "stream", "none", {}),
    ("rand() (ANSI C), stream", "ansi-rand", "stream", "none", {}),
    ("jittered, per-pixel seed", "jittered", "scramble", "none", {}),
    ("Sobol, same pattern", "sobol", "same", "none", {}),
    ("GFSR full-period set, same", "gfsr-set", "same", "none", {}),
    ("GFSR M521, stream", "gfsr", "stream", "none", {}),
    ("good lattice, same", "lattice", "same", "none", {}),
    ("Hammersley, same", "hammersley", "same", "none", {}),
    ("Sobol, Owen per pixel", "sobol", "scramble", "owen", {}),
    ("Sobol, shift per pixel", "sobol", "shift", "none", {}),
    ("Halton, shift per pixel", "halton", "shift", "none", {}),
    ("Sobol, global", "sobol", "global", "none", {}),
    ("GFSR M521, lookup table K=16", "gfsr", "table", "none", {"tables": 16}),
    ("Sobol, lookup table K=16", "sobol", "table", "none", {"tables": 16}),
    ("rand(), lookup table K=16", "ansi-rand", "table", "none", {"tables": 16}),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--size", type=int, default=512)
    ap.add_argument("--spps", type=int, nargs="+", default=[16, 64, 256])
    a = ap.parse_args()
    print(f"# zone plate {a.size}^2; cores: {os.cpu_count()}; {platform.processor() or platform.machine()}; ldsample {ldsample.__version__}")
    ref = ldsample.reference("zoneplate", a.size)
    print(f"{'generator':32s} {'spp':>4s} {'render s':>9s} {'vs random':>9s} {'1 thread s':>10s} {'sampling s':>10s} {'ns/sample':>9s} {'rmse':>10s} {'rmse 0-255':>10s}")
    for spp in a.spps:
        base = None
        for label, name, strategy, scr, params in ROWS:
            if name == "jittered" and round(spp**0.5) ** 2 != spp:
                continue
            ldsample.render("zoneplate", name, spp, size=64, strategy=strategy, scramble=scr, seed=1, **params)  # warm up
            img, st = ldsample.render("zoneplate", name, spp, size=a.size, strategy=strategy, scramble=scr, seed=1, **params)
            t = st["render_seconds"]
            t1 = ldsample.render("zoneplate", name, spp, size=a.size, strategy=strategy, scramble=scr, seed=1, workers=1,
                                 time_sampling=False, **params)[1]["render_seconds"]
            base = t if base is None else base
            e = ldsample.rmse(img, ref)
            ss = st["sampling_seconds"]
            ns = st["ns_per_sample"]
            print(f"{label:32s} {spp:4d} {t:9.3f} {t / base:8.2f}x {t1:10.3f} {ss if ss is not None else float('nan'):10.3f} "
                  f"{ns if ns is not None else float('nan'):9.2f} {e:10.3e} {255 * e:10.4f}")
        print()
    img, st = ldsample.render("scene", "sobol", 16, size=a.size, strategy="scramble", scramble="owen", seed=1)
    print(f"scene {a.size}^2 x 16 spp, Sobol Owen per pixel: {st['render_seconds']:.3f} s (target <= 2 s)")
    img, st = ldsample.render("zoneplate", "sobol", 256, size=a.size, strategy="scramble", scramble="owen", seed=1)
    print(f"zone plate {a.size}^2 x 256 spp, Sobol Owen per pixel: {st['render_seconds']:.3f} s (target <= 0.5 s)")


if __name__ == "__main__":
    main()
