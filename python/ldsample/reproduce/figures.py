"""Section 1: the paper's Figs. 1-5, every generator's 2D points with their exact D*."""

from __future__ import annotations

import re
from pathlib import Path

from .._api import points
from ..plot import plot_point_sets
from .protocol import FIGURE_GENERATORS, Preset


def section_figures(out: Path, preset: Preset, seed: int) -> dict:
    """Figs. 1-5: each generator's 2D points at the preset's sizes."""
    from ..metrics import discrepancy

    rows = []
    star: dict[str, dict[int, float]] = {}
    for label, name, scramble, params in FIGURE_GENERATORS:
        sets = {n: points(name, n, 2, scramble=scramble, seed=seed, **params) for n in preset.figure_sizes}
        rows.append((label, sets))
        star[label] = {n: discrepancy(p) for n, p in sets.items()}
    png = plot_point_sets(rows, out / "figures" / "point_sets.png", title="Point sets in the unit square (paper Figs. 1-5)",
                          star=star)
    # one legible figure per generator (panels of about 290 px), for the report's grid
    panels = []
    for label, sets in rows:
        slug = re.sub(r"[^a-z0-9]+", "-", label.lower()).strip("-")
        f = plot_point_sets([(label, sets)], out / "figures" / f"points_{slug}.png", star=star, panel_inches=2.6)
        panels.append({"label": label, "figure": str(f.relative_to(out))})
    return {
        "figure": str(png.relative_to(out)),
        "panels": panels,
        "generators": [r[0] for r in rows],
        "sizes": list(preset.figure_sizes),
        "star_discrepancy": star,
    }
