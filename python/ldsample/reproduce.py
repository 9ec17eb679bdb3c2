"""`ldsample reproduce`: the paper's experiments re-run on this machine.

Each section is a pure function of its parameters that writes into the output folder and
returns a short summary; the report collects them. Sections land as their issues do:
today the point-set figures (the paper's Figs. 1-5), the per-pixel discrepancy (Table 3), the
render times and RMS errors (Tables 1, 2, 4, 5) and convergence plots.
"""

from __future__ import annotations

import json
import platform
import time

import numpy as np
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from . import __version__, _core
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
    image: int  # rendered images are image x image (the paper: 512)
    ref_spp: int  # converged scene reference: spp per render
    ref_k: int  # ... and independent renders averaged
    conv_max: int  # convergence up to this spp
    conv_k: int  # randomizations per convergence point
    light_configs: int = 100  # lighting study configurations
    light_image: int = 16  # lighting image study grid


PRESETS = {
    "tiny": Preset("tiny", (16,), 4, (16, 64), 16, 64, 2, 16, 2, 20, 4),
    "quick": Preset("quick", (16, 64), 32, (16, 64, 256), 256, 1024, 4, 256, 4, 300, 32),
    "full": Preset("full", (16, 64, 256), 256, (16, 64, 256), 512, 4096, 4, 4096, 8, 1000, 64),
}

# SEED.md Tables 1, 2 (CPU seconds on the HP9000/770) and 4, 5 (RMS error; Table 5 reads as
# the 0-255 scale, Table 4 as 0-1), for 16 / 64 / 256 samples per pixel.
PAPER_TIMES = {
    "scene": {"Sobol": (29.60, 117.77, 470.07), "GFSR": (84.12, 348.82, 1445.78), "Good Lattice Points": (34.92, 138.88, 555.27),
              "Hammersley": (48.82, 193.94, 773.92), "rand() (HP-UX)": (43.56, 173.43, 693.82), "Jittered": (82.67, 327.87, 1308.39)},
    "zoneplate": {"Sobol": (7.95, 31.08, 123.49), "GFSR": (62.45, 258.95, 1080.48), "Good Lattice Points": (13.41, 52.91, 210.78),
                  "Hammersley": (33.95, 220.47, 1223.81), "rand() (HP-UX)": (22.05, 101.43, 349.52), "Jittered": (27.25, 107.89, 428.11)},
}
PAPER_RMSE = {
    "scene": {"Sobol": (0.045855, 0.020917, 0.008507), "GFSR": (0.037369, 0.012186, 0.005494),
              "Good Lattice Points": (0.051985, 0.023824, 0.013595), "Hammersley": (0.046697, 0.019056, 0.008477),
              "rand() (HP-UX)": (0.067935, 0.034250, 0.017520), "Jittered": (0.036483, 0.013496, 0.0)},
    "zoneplate": {"Sobol": (2.687021, 0.814257, 0.521840), "GFSR": (2.778503, 0.543694, 0.317586),
                  "Good Lattice Points": (3.417050, 0.666778, 0.355223), "Hammersley": (6.493344, 2.045505, 0.697995),
                  "rand() (HP-UX)": (12.397014, 6.184352, 3.117691), "Jittered": (4.009379, 1.069483, 0.0)},
}

# The paper's generators as we read its protocol (one pattern per pixel for the deterministic
# sets, rand() as a stream, jittered with fresh random numbers per pixel), then modern rows.
RENDER_ROWS = [
    ("Sobol", "sobol", "same", "none"),
    ("GFSR", "gfsr-set", "same", "none"),
    ("Good Lattice Points", "lattice", "same", "none"),
    ("Hammersley", "hammersley", "same", "none"),
    ("rand() (HP-UX)", "ansi-rand", "stream", "none"),
    ("Jittered", "jittered", "scramble", "none"),
    ("GFSR M521 stream", "gfsr", "stream", "none"),
    ("Sobol, Owen-scrambled per pixel", "sobol", "scramble", "owen"),
    ("Halton, shifted per pixel", "halton", "shift", "none"),
]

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
    from .metrics import discrepancy

    rows = []
    star: dict[str, dict[int, float]] = {}
    for label, name, scramble, params in FIGURE_GENERATORS:
        sets = {n: points(name, n, 2, scramble=scramble, seed=seed, **params) for n in preset.figure_sizes}
        rows.append((label, sets))
        star[label] = {n: discrepancy(p) for n, p in sets.items()}
    png = plot_point_sets(rows, out / "figures" / "point_sets.png", title="Point sets in the unit square (paper Figs. 1-5)")
    return {
        "figure": str(png.relative_to(out)),
        "generators": [r[0] for r in rows],
        "sizes": list(preset.figure_sizes),
        "star_discrepancy": star,
    }


def _write_csv(path: Path, rows: list[dict]) -> None:
    import csv

    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def section_render(out: Path, preset: Preset, seed: int) -> dict:
    """Tables 1, 2, 4, 5: render time and RMS error of every generator on both images, against
    the exact (zone plate) or converged (scene) reference and against the paper's jittered-256."""
    from .plot import save_error_image, save_image
    from .rendering import reference, render, rmse

    size = preset.image
    result: dict = {"size": size, "tables": {}}
    for scene in ("scene", "zoneplate"):
        ref, info = reference(scene, size, spp=preset.ref_spp, realizations=preset.ref_k, detail=True)
        jit = reference(scene, size, kind="jittered-256")
        scale = 255.0 if scene == "zoneplate" else 1.0
        rows = []
        for label, name, strategy, scr in RENDER_ROWS:
            for spp in preset.spp:
                if _core.check_size(name, spp, 2) is not None:
                    continue
                img, st = render(scene, name, spp, size=size, strategy=strategy, scramble=scr, seed=seed)
                if spp == preset.spp[0]:
                    slug = name + ("-" + scr if scr != "none" else "") + "-" + strategy
                    save_image(img, out / "images" / f"{scene}_{slug}_{spp}spp.png")
                    save_error_image(img - ref, out / "images" / f"{scene}_{slug}_{spp}spp_error.png", limit=0.25)
                k = (16, 64, 256).index(spp) if spp in (16, 64, 256) else None
                rows.append({
                    "pattern": label, "generator": name, "strategy": strategy, "scramble": scr, "spp": spp,
                    "render_seconds": st["render_seconds"], "sampling_ns_per_sample": st["ns_per_sample"],
                    "rmse": rmse(img, ref, scale=scale), "rmse_vs_jittered256": rmse(img, jit, scale=scale),
                    "paper_seconds": PAPER_TIMES[scene].get(label, (None,) * 3)[k] if k is not None else None,
                    "paper_rmse": PAPER_RMSE[scene].get(label, (None,) * 3)[k] if k is not None else None,
                })
        # each time relative to Sobol at the same spp, so that the two machines compare
        for r in rows:
            sob = next(x for x in rows if x["pattern"] == "Sobol" and x["spp"] == r["spp"])
            r["time_vs_sobol"] = r["render_seconds"] / sob["render_seconds"]
            r["paper_time_vs_sobol"] = (r["paper_seconds"] / sob["paper_seconds"]) if r["paper_seconds"] else None
        name = {"scene": ("table1_scene_times_table4_scene_rmse", "Tables 1 and 4"),
                "zoneplate": ("table2_zoneplate_times_table5_zoneplate_rmse", "Tables 2 and 5")}[scene]
        _write_csv(out / "data" / f"{name[0]}.csv", rows)
        tau = {}
        for spp in preset.spp:
            both = [r for r in rows if r["spp"] == spp and r["paper_rmse"] is not None and r["paper_rmse"] > 0]
            if len(both) >= 3:
                tau[spp] = {"rmse": kendall_tau([r["paper_rmse"] for r in both], [r["rmse"] for r in both]),
                            "rmse_vs_jittered256": kendall_tau([r["paper_rmse"] for r in both], [r["rmse_vs_jittered256"] for r in both])}
        result["tables"][scene] = {"csv": f"data/{name[0]}.csv", "paper": name[1], "reference": info, "rows": rows,
                                   "kendall_tau_vs_paper": tau}
    return result


def section_convergence(out: Path, preset: Preset, seed: int) -> dict:
    """RMSE against spp (1 .. conv_max) over independent randomizations, with 95% intervals and
    fitted slopes, for both images."""
    from .plot import plot_convergence
    from .rendering import convergence, reference

    size = max(16, min(128, preset.image // 2))
    spps = [1 << k for k in range(0, preset.conv_max.bit_length())]
    squares = [s for s in spps if _core.check_size("jittered", s, 2) is None]
    runs = [("sobol", "scramble", "owen", spps), ("random", "stream", "none", spps), ("jittered", "scramble", "none", squares),
            ("halton", "shift", "none", spps), ("lattice-sequence", "shift", "none", spps)]
    result: dict = {"size": size, "figures": {}, "slopes": {}}
    for scene in ("zoneplate", "scene"):
        ref = reference(scene, size, spp=preset.ref_spp, realizations=preset.ref_k)
        res = []
        for name, strategy, scr, sp in runs:
            r = convergence(scene, name, sp, size=size, strategy=strategy, scramble=scr, realizations=preset.conv_k, ref=ref)
            res.append(r)
            result["slopes"][f"{scene}/{name}"] = r["slope"]
        png = plot_convergence(res, out / "figures" / f"convergence_{scene}.png", title=f"{scene} {size}^2: RMSE vs spp")
        result["figures"][scene] = str(png.relative_to(out))
    from .rendering import INTEGRANDS, integrand_convergence

    for name in INTEGRANDS:
        res = [integrand_convergence(name, g, spps, scramble=scr, realizations=max(8, preset.conv_k * 4))
               for g, scr in (("sobol", "owen"), ("random", "none"), ("halton", "digit-permutation"))]
        for r in res:
            result["slopes"][f"integrand {name}/{r['sampler']}"] = r["slope"]
        png = plot_convergence(res, out / "figures" / f"convergence_integrand_{name}.png", title=f"{name}: RMSE of the estimate vs N")
        result["figures"][f"integrand {name}"] = str(png.relative_to(out))
        _write_csv(out / "data" / f"convergence_{scene}.csv",
                   [{"generator": r["sampler"], "strategy": r["strategy"], "scramble": r["scramble"], "spp": row["spp"],
                     "rmse": row["rmse"], "ci95": row["ci95"]} for r in res for row in r["rows"]])
    return result


def section_lighting(out: Path, preset: Preset, seed: int) -> dict:
    """Section 5: Figs. 7-12 (points on a spherical triangle), the direct-lighting RMSE study
    with the verdict on the > 47% claim, and Table 6 (lookup tables: speed and artifacts)."""
    from .lighting import lighting_study
    from .plot import plot_spherical_triangle_points, save_error_image, save_image
    from .rendering import reference, render, rmse
    from .warps import spherical_triangle

    tri = ([0.0, 0.0, 1.0], [0.9, 0.0, 0.45], [0.2, 0.85, 0.5])
    sizes = (256, 1024) if preset.name != "tiny" else (64,)
    figs = [("Sobol", "sobol", "none"), ("GFSR", "gfsr-set", "none"), ("good lattice", "lattice", "none"),
            ("Hammersley", "hammersley", "none"), ("jittered", "jittered", "none"), ("rand()", "ansi-rand", "none")]
    rows = [(label, {n: spherical_triangle(points(name, n, 2, scramble=scr, seed=seed), *tri) for n in sizes}) for label, name, scr in figs]
    png = plot_spherical_triangle_points(rows, tri, out / "figures" / "spherical_triangle_points.png",
                                         title="Figs. 7-12: points on a spherical triangle (Arvo's map)")
    ns = [16, 64, 256, 1024] if preset.name != "tiny" else [16, 64]
    study = lighting_study(ns=ns, configs=preset.light_configs, image=preset.light_image, seed=seed)
    _write_csv(out / "data" / "lighting_rmse.csv", study["rows"])
    if study["image_rows"]:
        _write_csv(out / "data" / "lighting_image_rmse.csv", study["image_rows"])
    # Table 6: lookup tables against direct generation, and quality against K
    size = preset.image
    ref = reference("zoneplate", size)
    t6 = []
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
                save_error_image(timg - ref, out / "images" / f"zoneplate_gfsr_table{k}_error.png", limit=0.25)
        row["speedup_table16"] = row["direct_seconds"] / row["table16_seconds"]
        t6.append(row)
    _write_csv(out / "data" / "table6_lookup.csv", t6)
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
    _write_csv(out / "data" / "soft_shadow_rmse.csv", soft)
    return {"figure": str(png.relative_to(out)), "lighting": {k: study[k] for k in ("rows", "image_rows", "improvement_vs", "verdict")},
            "table6": t6, "soft_shadows": {"size": ssize, "reference": sinfo, "rows": soft},
            "csv": ["data/lighting_rmse.csv", "data/table6_lookup.csv", "data/soft_shadow_rmse.csv"]}


SECTIONS: dict[str, Callable[[Path, Preset, int], dict]] = {
    "figures": section_figures,
    "discrepancy": section_discrepancy,
    "render": section_render,
    "convergence": section_convergence,
    "lighting": section_lighting,
}


def section_spectra(out: Path, preset: Preset, seed: int) -> dict:
    """Beyond the paper: periodograms (averaged over realizations), radial power and anisotropy."""
    from .plot import plot_spectrum
    from .stats import periodogram, radial_spectrum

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


SECTIONS["spectra"] = section_spectra

def _headline(name: str, r: dict) -> str:
    """The one-line summary printed when a section finishes."""
    try:
        if name == "figures":
            return f"{len(r['generators'])} generators at N = {', '.join(map(str, r['sizes']))}"
        if name == "discrepancy":
            t = r.get("kendall_tau_vs_paper", {})
            last = t[max(t, key=lambda k: int(k))] if t else {}
            return f"{len(r['rows'])} cells; rank agreement with the paper (tau, largest spp): {', '.join(f'{k} {v:.2f}' for k, v in last.items())}"
        if name == "render":
            z = [x for x in r["tables"]["zoneplate"]["rows"] if x["pattern"].startswith("Sobol, Owen")]
            return f"{sum(len(t['rows']) for t in r['tables'].values())} renders; zone plate Owen-Sobol RMSE (0-255) {z[-1]['rmse']:.3g} at {z[-1]['spp']} spp"
        if name == "convergence":
            sl = r["slopes"]
            return "slopes: " + ", ".join(f"{k} {v:.2f}" for k, v in list(sl.items())[:3]) + ", ..."
        if name == "lighting":
            v = r["lighting"]["verdict"]["vs_random"]
            return f"'> 47%' against random numbers {'holds' if v['holds_for_every_paper_lds_at_every_n'] else 'does not hold'} for every paper generator and N"
        if name == "spectra":
            return f"{len(r['figures'])} spectra of N = {r['n']} points"
    except (KeyError, ValueError, IndexError, TypeError):
        pass
    return "done"


# Rough seconds per section on this 2-core machine (quick preset), for the progress bar's ETA.
WEIGHTS = {"figures": 1, "discrepancy": 1, "render": 9, "convergence": 8, "lighting": 11, "spectra": 2}


def _machine() -> dict:
    import os

    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import numpy

    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "numpy": numpy.__version__,
            "platform": platform.platform()}


def _cache_key(section: str, preset: str, seed: int) -> str:
    import hashlib

    return hashlib.sha1(f"{__version__}|{section}|{preset}|{seed}|{PRESETS[preset]}".encode()).hexdigest()[:16]


def run(out: str | Path, preset: str = "quick", seed: int = 1, only: list[str] | None = None,
        log: Callable[[str], None] = print, resume: bool = False, progress: bool = True) -> Path:
    """Runs the sections into `out`, writes `summary.json`, `index.html` and `report.md`, and
    returns the folder. `resume` reuses sections finished earlier with the same package version
    and parameters. Ctrl-C stops after writing a valid partial report, then re-raises."""
    from .report import write_report

    if preset not in PRESETS:
        raise ValueError(f"unknown preset '{preset}'; allowed: {', '.join(PRESETS)}")
    chosen = only or list(SECTIONS)
    for s in chosen:
        if s not in SECTIONS:
            raise ValueError(f"unknown section '{s}'; allowed: {', '.join(SECTIONS)}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    cache = out / ".cache"
    cache.mkdir(exist_ok=True)
    summary = {
        "ldsample": __version__,
        "preset": preset,
        "seed": seed,
        "command": "ldsample reproduce --" + preset + (f" --seed {seed}" if seed != 1 else "") + (f" --only {' '.join(only)}" if only else ""),
        "machine": _machine(),
        "date": time.strftime("%Y-%m-%d %H:%M:%S"),
        "sections": {},
        "complete": False,
    }
    bar = None
    if progress:
        try:
            from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

            bar = Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                           TimeElapsedColumn(), TimeRemainingColumn(), transient=False)
        except ImportError:
            bar = None
    total = sum(WEIGHTS.get(s, 1) for s in chosen)
    try:
        if bar:
            bar.start()
            overall = bar.add_task("reproduce", total=total)
        for s in chosen:
            key = _cache_key(s, preset, seed)
            hit = cache / f"{s}-{key}.json"
            t0 = time.perf_counter()
            if resume and hit.exists():
                result = json.loads(hit.read_text())
                result["resumed"] = True
            else:
                if bar:
                    bar.update(overall, description=f"reproduce: {s}")
                result = SECTIONS[s](out, PRESETS[preset], seed)
                result["seconds"] = round(time.perf_counter() - t0, 3)
                hit.write_text(json.dumps(result, default=float))
            summary["sections"][s] = json.loads(json.dumps(result, default=float))
            if bar:
                bar.advance(overall, WEIGHTS.get(s, 1))
            log(f"[{s}] {'reused' if result.get('resumed') else 'done'} in {result.get('seconds', 0):.2f} s: {_headline(s, summary['sections'][s])}")
        summary["complete"] = True
    except KeyboardInterrupt:
        summary["interrupted"] = True
        log("interrupted: writing the partial report")
        raise
    finally:
        if bar:
            bar.stop()
        (out / "summary.json").write_text(json.dumps(summary, indent=2, default=float))
        write_report(out, summary)
    return out
