"""Section 5: Figs. 7-12, the direct-lighting study, Table 6 lookup tables, soft shadows."""

from __future__ import annotations

from pathlib import Path

from .._api import points
from .common import write_csv
from .protocol import Preset


def section_lighting(out: Path, preset: Preset, seed: int) -> dict:
    """Section 5: Figs. 7-12 (points on a spherical triangle), the direct-lighting RMSE study
    with the verdict on the > 47% claim, and Table 6 (lookup tables: speed and artifacts)."""
    from ..lighting import lighting_study
    from ..plot import error_scale, plot_spherical_triangle_points, save_error_colorbar, save_error_image, save_image
    from ..rendering import reference, render, rmse
    from ..warps import spherical_triangle

    tri = ([0.0, 0.0, 1.0], [0.9, 0.0, 0.45], [0.2, 0.85, 0.5])
    sizes = (256, 1024) if preset.name != "tiny" else (64,)
    figs = [("Sobol", "sobol", "none"), ("GFSR", "gfsr-set", "none"), ("good lattice", "lattice", "none"),
            ("Hammersley", "hammersley", "none"), ("jittered", "jittered", "none"), ("rand()", "ansi-rand", "none")]
    rows = [(label, {n: spherical_triangle(points(name, n, 2, scramble=scr, seed=seed), *tri) for n in sizes}) for label, name, scr in figs]
    png = plot_spherical_triangle_points(rows, tri, out / "figures" / "spherical_triangle_points.png",
                                         title="Figs. 7-12: points on a spherical triangle (Arvo's map)")
    ns = [16, 64, 256, 1024] if preset.name != "tiny" else [16, 64]
    study = lighting_study(ns=ns, configs=preset.light_configs, image=preset.light_image, seed=seed)
    write_csv(out / "data" / "lighting_rmse.csv", study["rows"])
    if study["image_rows"]:
        write_csv(out / "data" / "lighting_image_rmse.csv", study["image_rows"])
    # Table 6: lookup tables against direct generation, and quality against K
    size = preset.image
    ref = reference("zoneplate", size)
    t6 = []
    table_errors = []  # (K, signed error, rmse) of the GFSR tables
    # direct: each pixel generates its own samples (sequences continue a stream; point sets
    # are rebuilt per pixel, as a renderer without tables would)
    for label, name, strategy, scr in [("GFSR M521", "gfsr", "stream", "none"), ("GFSR full-period set", "gfsr-set", "scramble", "none"),
                                       ("Sobol", "sobol", "stream", "none"), ("Sobol, Owen", "sobol", "scramble", "owen"),
                                       ("good lattice", "lattice", "scramble", "none"), ("Hammersley", "hammersley", "scramble", "none"),
                                       ("jittered", "jittered", "scramble", "none"), ("random", "random", "stream", "none"),
                                       ("Halton", "halton", "stream", "none"), ("rand()", "ansi-rand", "stream", "none")]:
        img, st = render("zoneplate", name, 64, size=size, strategy=strategy, scramble=scr, seed=seed)
        row = {"pattern": label, "direct_seconds": st["render_seconds"], "direct_rmse_255": rmse(img, ref, scale=255)}
        for k in (1, 16, 256):
            timg, tst = render("zoneplate", name, 64, size=size, strategy="table", tables=k, scramble=scr, seed=seed)
            row[f"table{k}_seconds"] = tst["render_seconds"]
            row[f"table{k}_rmse_255"] = rmse(timg, ref, scale=255)
            if name == "gfsr":
                save_image(timg, out / "images" / f"zoneplate_gfsr_table{k}.png")
                table_errors.append((k, timg - ref, rmse(timg, ref)))
        row["speedup_table16"] = row["direct_seconds"] / row["table16_seconds"]
        t6.append(row)
    limit = error_scale([e[2] for e in table_errors])  # one colour scale for the three K
    for k, err, _ in table_errors:
        save_error_image(err, out / "images" / f"zoneplate_gfsr_table{k}_error.png", limit=limit)
    save_error_colorbar(limit, out / "figures" / "zoneplate_gfsr_table_error_scale.png")
    write_csv(out / "data" / "table6_lookup.csv", t6)
    # soft shadows: pixel position and light sample (4 dimensions) through the pixel sampler
    ssize = max(16, preset.image // 2)
    sref, sinfo = reference("light", ssize, spp=max(64, preset.ref_spp // 2), realizations=preset.ref_k, detail=True)
    soft = []
    for label, name, strategy, scr in [("rand()", "ansi-rand", "stream", "none"), ("random", "random", "stream", "none"),
                                       ("jittered", "jittered", "scramble", "none"), ("Sobol", "sobol", "same", "none"),
                                       ("Halton, shifted", "halton", "shift", "none"), ("GFSR M521", "gfsr", "stream", "none"),
                                       ("Sobol, Owen", "sobol", "scramble", "owen")]:
        for spp in (16, 256):
            img, st = render("light", name, spp, size=ssize, strategy=strategy, scramble=scr, seed=seed)
            soft.append({"pattern": label, "strategy": strategy, "spp": spp, "rmse": rmse(img, sref), "render_seconds": st["render_seconds"]})
            if spp == 16:
                save_image(img / max(sref.max(), 1e-12), out / "images" / f"light_{name}-{strategy}_16spp.png")
    save_image(sref / max(sref.max(), 1e-12), out / "images" / "light_reference.png")
    write_csv(out / "data" / "soft_shadow_rmse.csv", soft)
    return {"figure": str(png.relative_to(out)), "lighting": {k: study[k] for k in ("rows", "image_rows", "improvement_vs", "verdict")},
            "table6": t6, "table6_error_scale": limit, "soft_shadows": {"size": ssize, "reference": sinfo, "rows": soft},
            "csv": ["data/lighting_rmse.csv", "data/table6_lookup.csv", "data/soft_shadow_rmse.csv"]}
