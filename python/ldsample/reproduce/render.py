"""Sections 2 and 4: the paper's Tables 1-2 (render times) and 4-5 (RMS errors)."""

from __future__ import annotations

from pathlib import Path

from .. import _core
from .common import kendall_tau, write_csv
from .paper import PAPER_RMSE, PAPER_TIMES
from .protocol import RENDER_ROWS, Preset


# The zoom crop of each scene, as fractions (x, y, width, height) of the image: the zone
# plate's corner, where its rings alias, and the scene's band of edges below the horizon.
ZOOM = {"zoneplate": (0.75, 0.75, 0.25, 0.25), "scene": (0.35, 0.5, 0.3, 0.3)}


def zoom(img, scene: str):
    """The scene's zoom crop of an image (at least 4 x 4 pixels)."""
    h, w = img.shape[:2]
    fx, fy, fw, fh = ZOOM[scene]
    cw, ch = max(4, round(w * fw)), max(4, round(h * fh))
    x0, y0 = min(w - cw, round(w * fx)), min(h - ch, round(h * fy))
    return img[y0:y0 + ch, x0:x0 + cw]


def section_render(out: Path, preset: Preset, seed: int) -> dict:
    """Tables 1, 2, 4, 5: render time and RMS error of every generator on both images, against
    the exact (zone plate) or converged (scene) reference and against the paper's jittered-256."""
    from ..plot import error_scale, plot_ranking, save_error_colorbar, save_error_image, save_image
    from ..rendering import reference, render, rmse

    size = preset.image
    result: dict = {"size": size, "tables": {}}
    for scene in ("scene", "zoneplate"):
        ref, info = reference(scene, size, spp=preset.ref_spp, realizations=preset.ref_k, detail=True)
        jit = reference(scene, size, kind="jittered-256")
        scale = 255.0 if scene == "zoneplate" else 1.0
        rows = []
        errors = []  # (file, signed error, rmse) of the first spp: one colour scale for all of them
        for label, name, strategy, scr in RENDER_ROWS:
            for spp in preset.spp:
                if _core.check_size(name, spp, 2) is not None:
                    continue
                img, st = render(scene, name, spp, size=size, strategy=strategy, scramble=scr, seed=seed)
                if spp == preset.spp[0]:
                    slug = name + ("-" + scr if scr != "none" else "") + "-" + strategy
                    save_image(img, out / "images" / f"{scene}_{slug}_{spp}spp.png")
                    save_image(zoom(img, scene), out / "images" / f"{scene}_{slug}_{spp}spp_zoom.png")
                    errors.append((f"images/{scene}_{slug}_{spp}spp_error.png", img - ref, rmse(img, ref), label))
                k = (16, 64, 256).index(spp) if spp in (16, 64, 256) else None
                rows.append({
                    "pattern": label, "generator": name, "strategy": strategy, "scramble": scr, "spp": spp,
                    "render_seconds": st["render_seconds"], "sampling_ns_per_sample": st["ns_per_sample"],
                    "rmse": rmse(img, ref, scale=scale), "rmse_vs_jittered256": rmse(img, jit, scale=scale),
                    "paper_seconds": PAPER_TIMES[scene].get(label, (None,) * 3)[k] if k is not None else None,
                    "paper_rmse": PAPER_RMSE[scene].get(label, (None,) * 3)[k] if k is not None else None,
                })
        limit = error_scale([e[2] for e in errors])
        for f, err, _, _ in errors:
            save_error_image(err, out / f, limit=limit)
        bar = f"figures/{scene}_error_scale.png"
        save_error_colorbar(limit, out / bar)
        grid = [{"pattern": lab, "image": f.replace("_error.png", ".png"), "error": f, "zoom": f.replace("_error.png", "_zoom.png")}
                for f, _, _, lab in errors]
        # each time relative to Sobol at the same spp, so that the two machines compare
        for r in rows:
            sob = next(x for x in rows if x["pattern"] == "Sobol" and x["spp"] == r["spp"])
            r["time_vs_sobol"] = r["render_seconds"] / sob["render_seconds"]
            r["paper_time_vs_sobol"] = (r["paper_seconds"] / sob["paper_seconds"]) if r["paper_seconds"] else None
        name = {"scene": ("table1_scene_times_table4_scene_rmse", "Tables 1 and 4"),
                "zoneplate": ("table2_zoneplate_times_table5_zoneplate_rmse", "Tables 2 and 5")}[scene]
        write_csv(out / "data" / f"{name[0]}.csv", rows)
        numbers = {"scene": (1, 4), "zoneplate": (2, 5)}[scene]
        charts = {
            "rmse": str(plot_ranking(rows, "rmse", out / "figures" / f"ranking_{scene}_rmse.png", paper_key="paper_rmse",
                                     title=f"Table {numbers[1]}: RMSE, ours (dots) and the paper's (circles)",
                                     xlabel="RMSE").relative_to(out)),
            "time": str(plot_ranking(rows, "time_vs_sobol", out / "figures" / f"ranking_{scene}_time.png",
                                     paper_key="paper_time_vs_sobol", xlabel="render time relative to Sobol",
                                     title=f"Table {numbers[0]}: time vs Sobol, ours (dots) and the paper's (circles)").relative_to(out)),
        }
        tau = {}
        for spp in preset.spp:
            both = [r for r in rows if r["spp"] == spp and r["paper_rmse"] is not None and r["paper_rmse"] > 0]
            if len(both) >= 3:
                tau[spp] = {"rmse": kendall_tau([r["paper_rmse"] for r in both], [r["rmse"] for r in both]),
                            "rmse_vs_jittered256": kendall_tau([r["paper_rmse"] for r in both], [r["rmse_vs_jittered256"] for r in both])}
        result["tables"][scene] = {"csv": f"data/{name[0]}.csv", "paper": name[1], "reference": info, "rows": rows,
                                   "kendall_tau_vs_paper": tau, "error_scale": limit, "error_colorbar": bar,
                                   "grid": grid, "grid_spp": preset.spp[0], "charts": charts, "zoom": ZOOM[scene]}
    return result
