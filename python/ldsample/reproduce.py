"""`ldsample reproduce`: the paper's experiments re-run on this machine.

Each section is a pure function of its parameters that writes into the output folder and
returns a short summary; the report collects them. Sections land as their issues do:
today the point-set figures (the paper's Figs. 1-5) and the per-pixel discrepancy (Table 3).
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
    pixels: int  # the per-pixel discrepancy image is pixels x pixels
    spp: tuple[int, ...]


PRESETS = {
    "tiny": Preset("tiny", (16,), 4, (16, 64)),
    "quick": Preset("quick", (16, 64), 32, (16, 64, 256)),
    "full": Preset("full", (16, 64, 256), 256, (16, 64, 256)),
}

# Table 3 of the paper (SEED.md): per-pixel discrepancy over 256 x 256 pixels. The paper does
# not say which discrepancy; its values sit below our L2-star and far below our D*, so both
# are reported beside it.
PAPER_TABLE3 = {
    "Sobol": (0.027519, 0.007785, 0.002139),
    "GFSR": (0.027524, 0.007887, 0.002575),
    "Good Lattice Points": (0.042400, 0.011252, 0.003330),
    "Hammersley": (0.043744, 0.013054, 0.003513),
    "rand() (HP-UX)": (0.087642, 0.060689, 0.053967),
    "Jittered": (0.041541, 0.015237, 0.005717),
}

# (row label, generator, randomization, pixel strategy, params): the paper's rows first.
TABLE3_ROWS = [
    ("Sobol", "sobol", "none", "same", {}),
    ("GFSR", "gfsr-set", "none", "same", {}),
    ("Good Lattice Points", "lattice", "none", "same", {}),
    ("Hammersley", "hammersley", "none", "same", {}),
    ("rand() (HP-UX)", "ansi-rand", "none", "stream", {}),
    ("Jittered", "jittered", "none", "seed", {}),
    ("GFSR M521 stream", "gfsr", "none", "stream", {}),
    ("Sobol, Owen-scrambled", "sobol", "owen", "seed", {}),
    ("N-rooks", "n-rooks", "none", "seed", {}),
]


def kendall_tau(a: list[float], b: list[float]) -> float:
    """Kendall's tau-a between two rankings (no external dependency)."""
    n = len(a)
    s = 0
    for i in range(n):
        for j in range(i + 1, n):
            s += (1 if (a[i] - a[j]) * (b[i] - b[j]) > 0 else -1 if (a[i] - a[j]) * (b[i] - b[j]) < 0 else 0)
    return 2 * s / (n * (n - 1)) if n > 1 else float("nan")


def section_discrepancy(out: Path, preset: Preset, seed: int) -> dict:
    """Table 3: mean per-pixel discrepancy (exact D* and L2-star) of every generator."""
    from .stats import pixel_discrepancy

    rows = []
    for label, name, scramble, strategy, params in TABLE3_ROWS:
        for spp in preset.spp:
            if name == "jittered" and round(spp ** 0.5) ** 2 != spp:
                continue
            cell = {"pattern": label, "generator": name, "scramble": scramble, "strategy": strategy, "spp": spp}
            for method in ("star", "l2-star"):
                r = pixel_discrepancy(name, spp, preset.pixels, preset.pixels, strategy=strategy, scramble=scramble,
                                      seed=seed, method=method, **params)
                v = r["values"] if method == "star" else r["values"] ** 0.5
                cell[f"{method}_mean"] = float(v.mean())
                cell[f"{method}_max"] = float(v.max())
            paper = PAPER_TABLE3.get(label)
            cell["paper"] = paper[(16, 64, 256).index(spp)] if paper and spp in (16, 64, 256) else None
            rows.append(cell)
    data = out / "data"
    data.mkdir(parents=True, exist_ok=True)
    import csv

    with open(data / "table3_discrepancy.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    agreement = {}
    for spp in preset.spp:
        both = [r for r in rows if r["spp"] == spp and r["paper"] is not None]
        if len(both) >= 3:
            agreement[spp] = {m: kendall_tau([r["paper"] for r in both], [r[f"{m}_mean"] for r in both])
                              for m in ("star", "l2-star")}
    return {"csv": "data/table3_discrepancy.csv", "pixels": preset.pixels, "rows": rows, "kendall_tau_vs_paper": agreement}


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


SECTIONS: dict[str, Callable[[Path, Preset, int], dict]] = {
    "figures": section_figures,
    "discrepancy": section_discrepancy,
}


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
