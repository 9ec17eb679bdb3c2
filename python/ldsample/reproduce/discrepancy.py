"""Section 3: the paper's Table 3, mean per-pixel discrepancy."""

from __future__ import annotations

from pathlib import Path

from .. import _core
from .common import kendall_tau, write_csv
from .paper import PAPER_TABLE3
from .protocol import TABLE3_ROWS, Preset


def section_discrepancy(out: Path, preset: Preset, seed: int) -> dict:
    """Table 3: mean per-pixel discrepancy (exact D* and L2-star) of every generator."""
    from ..stats import pixel_discrepancy

    rows = []
    for label, name, scramble, strategy, params in TABLE3_ROWS:
        for spp in preset.spp:
            if _core.check_size(name, spp, 2) is not None:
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
    write_csv(out / "data" / "table3_discrepancy.csv", rows)
    from ..plot import plot_ranking

    chart = plot_ranking(rows, "l2-star_mean", out / "figures" / "ranking_table3_l2star.png", paper_key="paper",
                         title="Table 3: mean L2-star per pixel, ours (dots) and the paper's (circles)", xlabel="discrepancy")
    agreement = {}
    for spp in preset.spp:
        both = [r for r in rows if r["spp"] == spp and r["paper"] is not None]
        if len(both) >= 3:
            agreement[spp] = {m: kendall_tau([r["paper"] for r in both], [r[f"{m}_mean"] for r in both])
                              for m in ("star", "l2-star")}
    return {"csv": "data/table3_discrepancy.csv", "pixels": preset.pixels, "rows": rows, "kendall_tau_vs_paper": agreement,
            "chart": str(chart.relative_to(out))}
