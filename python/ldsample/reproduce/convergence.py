"""Section 6 (beyond the paper): RMSE against samples per pixel with fitted slopes."""

from __future__ import annotations

from pathlib import Path

from .. import _core
from .common import write_csv
from .protocol import Preset


def section_convergence(out: Path, preset: Preset, seed: int) -> dict:
    """RMSE against spp (1 .. conv_max) over independent randomizations, with 95% intervals and
    fitted slopes, for both images."""
    from ..plot import plot_convergence
    from ..rendering import convergence, reference

    size = max(16, min(128, preset.image // 2))
    spps = [1 << k for k in range(0, preset.conv_max.bit_length())]
    squares = [s for s in spps if _core.check_size("jittered", s, 2) is None]
    runs = [("sobol", "scramble", "owen", spps), ("random", "stream", "none", spps), ("jittered", "scramble", "none", squares),
            ("halton", "shift", "none", spps), ("lattice-sequence", "shift", "none", spps)]
    result: dict = {"size": size, "figures": {}, "slopes": {}, "csv": []}
    for scene in ("zoneplate", "scene"):
        ref = reference(scene, size, spp=preset.ref_spp, realizations=preset.ref_k)
        res = []
        for name, strategy, scr, sp in runs:
            r = convergence(scene, name, sp, size=size, strategy=strategy, scramble=scr, realizations=preset.conv_k, ref=ref)
            res.append(r)
            result["slopes"][f"{scene}/{name}"] = r["slope"]
        png = plot_convergence(res, out / "figures" / f"convergence_{scene}.png", title=f"{scene} {size}^2: RMSE vs spp")
        result["figures"][scene] = str(png.relative_to(out))
        write_csv(out / "data" / f"convergence_{scene}.csv", _rows(res))
        result["csv"].append(f"data/convergence_{scene}.csv")
    from ..rendering import INTEGRANDS, integrand_convergence

    for name in INTEGRANDS:
        res = [integrand_convergence(name, g, spps, scramble=scr, realizations=max(8, preset.conv_k * 4))
               for g, scr in (("sobol", "owen"), ("random", "none"), ("halton", "digit-permutation"))]
        for r in res:
            result["slopes"][f"integrand {name}/{r['sampler']}"] = r["slope"]
        png = plot_convergence(res, out / "figures" / f"convergence_integrand_{name}.png", title=f"{name}: RMSE of the estimate vs N")
        result["figures"][f"integrand {name}"] = str(png.relative_to(out))
        # one CSV per integrand (each loop writes its own file: no stale names)
        write_csv(out / "data" / f"convergence_integrand_{name}.csv", _rows(res))
        result["csv"].append(f"data/convergence_integrand_{name}.csv")
    return result


def _rows(res: list[dict]) -> list[dict]:
    """The CSV rows of a list of convergence runs: one per (generator, spp)."""
    return [{"generator": r["sampler"], "strategy": r["strategy"], "scramble": r["scramble"], "spp": row["spp"],
             "rmse": row["rmse"], "ci95": row["ci95"]} for r in res for row in r["rows"]]
