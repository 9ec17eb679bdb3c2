"""Section 6 (beyond the paper): periodograms, radial power and anisotropy."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from .._api import points
from .protocol import Preset


def section_spectra(out: Path, preset: Preset, seed: int) -> dict:
    """Beyond the paper: periodograms (averaged over realizations), radial power and anisotropy."""
    from ..plot import plot_spectrum
    from ..stats import periodogram, radial_spectrum

    n = 1024 if preset.name != "tiny" else 256
    k = max(2, preset.conv_k * 2)
    size = 64 if preset.name != "tiny" else 32
    figs, stats = {}, {}
    for label, name, scr in [("Sobol, Owen", "sobol", "owen"), ("random", "random", "none"), ("jittered", "jittered", "none"),
                             ("Halton, permuted", "halton", "digit-permutation"), ("Poisson disk", "poisson-disk", "none")]:
        sets = [points(name, n, 2, scramble=scr, seed=seed + r) for r in range(k)]
        p = periodogram(sets, size)
        rad = radial_spectrum(p)
        slug = name + ("-" + scr if scr != "none" else "")
        png = plot_spectrum(p, rad, out / "figures" / f"spectrum_{slug}.png", title=f"{label}: N = {n}, {k} realizations")
        figs[label] = str(png.relative_to(out))
        low = rad["mean"][: max(1, len(rad["mean"]) // 8)]
        stats[label] = {"low_frequency_power": float(np.mean(low)), "mean_anisotropy_db": float(np.nanmean(rad["anisotropy_db"]))}
    return {"n": n, "realizations": k, "size": size, "figures": figs, "stats": stats}
