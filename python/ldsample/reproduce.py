"""`ldsample reproduce`: the paper's experiments re-run on this machine.

Each section is a pure function of its parameters that writes into the output folder and
returns a short summary; the report collects them. Sections land as their issues do:
today the point-set figures (the paper's Figs. 1-5).
"""

from __future__ import annotations

import json
import platform
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from . import __version__
from ._api import points
from .plot import plot_point_sets

# The paper's Figs. 1-5 and the baselines it names. "GFSR" has two readings (NOTES 1.5.3-1.5.4):
# the full-period set of all overlapping pairs (searched preset) and consecutive pairs of the
# classic M-sequence generator; both are shown. Good lattice points use the P_2-optimal g.
FIGURE_GENERATORS = [
    ("Fig. 1 jittered", "jittered", "none", {}),
    ("Fig. 2 Sobol", "sobol", "none", {}),
    ("Fig. 3 GFSR (full-period set)", "gfsr-set", "none", {}),
    ("GFSR M521 (pairs)", "gfsr", "none", {}),
    ("Fig. 4 good lattice (P2)", "lattice", "none", {}),
    ("Fig. 5 Hammersley", "hammersley", "none", {}),
    ("Halton", "halton", "none", {}),
    ("Sobol, Owen-scrambled", "sobol", "owen", {}),
    ("rand() (ANSI C)", "ansi-rand", "none", {}),
    ("N-rooks", "n-rooks", "none", {}),
    ("Poisson disk (dart)", "poisson-disk", "none", {}),
]


@dataclass(frozen=True)
class Preset:
    name: str
    figure_sizes: tuple[int, ...]


PRESETS = {
    "tiny": Preset("tiny", (16,)),
    "quick": Preset("quick", (16, 64)),
    "full": Preset("full", (16, 64, 256)),
}


def section_figures(out: Path, preset: Preset, seed: int) -> dict:
    """Figs. 1-5: each generator's 2D points at the preset's sizes."""
    from ._core import star_discrepancy_exact

    rows = []
    star: dict[str, dict[int, float]] = {}
    for label, name, scramble, params in FIGURE_GENERATORS:
        sets = {n: points(name, n, 2, scramble=scramble, seed=seed, **params) for n in preset.figure_sizes}
        rows.append((label, sets))
        star[label] = {n: star_discrepancy_exact(p)[0] for n, p in sets.items()}
    png = plot_point_sets(rows, out / "figures" / "point_sets.png", title="Point sets in the unit square (paper Figs. 1-5)")
    return {
        "figure": str(png.relative_to(out)),
        "generators": [r[0] for r in rows],
        "sizes": list(preset.figure_sizes),
        "star_discrepancy": star,
    }


SECTIONS: dict[str, Callable[[Path, Preset, int], dict]] = {"figures": section_figures}


def run(out: str | Path, preset: str = "quick", seed: int = 1, only: list[str] | None = None,
        log: Callable[[str], None] = print) -> Path:
    """Runs the sections into `out` and writes `summary.json`; returns the folder."""
    if preset not in PRESETS:
        raise ValueError(f"unknown preset '{preset}'; allowed: {', '.join(PRESETS)}")
    chosen = only or list(SECTIONS)
    for s in chosen:
        if s not in SECTIONS:
            raise ValueError(f"unknown section '{s}'; allowed: {', '.join(SECTIONS)}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summary = {
        "ldsample": __version__,
        "preset": preset,
        "seed": seed,
        "machine": {"cpu": platform.processor() or platform.machine(), "python": platform.python_version()},
        "date": time.strftime("%Y-%m-%d %H:%M:%S"),
        "sections": {},
    }
    for s in chosen:
        t0 = time.perf_counter()
        result = SECTIONS[s](out, PRESETS[preset], seed)
        result["seconds"] = round(time.perf_counter() - t0, 3)
        summary["sections"][s] = result
        log(f"[{s}] done in {result['seconds']:.2f} s")
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return out
