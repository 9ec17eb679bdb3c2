"""The runner: every section in order, with progress, the resume cache, Ctrl-C handling and
the report."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Callable

from .. import __version__
from .common import machine
from .protocol import PRESETS, WEIGHTS
from .sections import SECTIONS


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


def _cache_key(section: str, preset: str, seed: int) -> str:
    import hashlib

    return hashlib.sha1(f"{__version__}|{section}|{preset}|{seed}|{PRESETS[preset]}".encode()).hexdigest()[:16]


def run(out: str | Path, preset: str = "quick", seed: int = 1, only: list[str] | None = None,
        log: Callable[[str], None] = print, resume: bool = False, progress: bool = True) -> Path:
    """Runs the sections into `out`, writes `summary.json`, `index.html` and `report.md`, and
    returns the folder. `resume` reuses sections finished earlier with the same package version
    and parameters. Ctrl-C stops after writing a valid partial report, then re-raises."""
    from ..report import write_report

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
        "machine": machine(),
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
