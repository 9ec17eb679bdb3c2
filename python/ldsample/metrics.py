"""Quality metrics of point sets: star, extreme and L2 discrepancies.

>>> import ldsample
>>> x = ldsample.points("gfsr-set", 16, 2)
>>> ldsample.discrepancy(x)                  # exact star discrepancy D*_N
0.125
>>> ldsample.discrepancy(x, normalized=False)  # the paper's count form N * D*_N
2.0
>>> round(ldsample.discrepancy(x, "l2-star"), 12)    # SciPy's convention: L2-star as a root
0.045159490074
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from . import _core
from ._api import check_workers
from ._progress import reporter

# the method lists come from the core: (name, "sup" or "l2"), and the other accepted names
_ALL, PIXEL_METHODS, _ALIASES = _core.methods()
ALIASES = dict(_ALIASES)
STAR_METHODS = tuple(m for m, fam in _ALL if fam == "sup")
L2_METHODS = tuple(m for m, fam in _ALL if fam == "l2")
METHODS = tuple(m for m, _ in _ALL)


def as_points(x: Any, what: str = "x") -> np.ndarray:
    """An (n, d) float64 C array in [0, 1], or a ValueError that says what is wrong. Boolean
    and complex arrays are refused, not converted; so is a 1-D array, which ldsample reads
    as one point (the last axis holds coordinates), with the reshape that was meant."""
    kind = getattr(getattr(x, "dtype", None), "kind", None)
    if kind == "b":
        raise ValueError(f"{what} is a boolean array; points must be real numbers in [0, 1]")
    if kind == "c":
        raise ValueError(f"{what} is a complex array; points must be real numbers in [0, 1]")
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{what} must be a numeric (n, d) array: {exc}") from None
    if a.ndim == 1:
        # one rule for 1-D arrays in ldsample: the last axis holds a point's coordinates, so
        # (k,) is one point; a metric of a single point is almost surely a shape mistake
        raise ValueError(f"{what} has shape {a.shape}, one point; a point set is an (n, d) array: "
                         f"{what}[:, None] for {a.shape[0]} points in 1D, {what}[None, :] for one point in {a.shape[0]}D")
    if a.ndim != 2:
        raise ValueError(f"{what} must have shape (n, d); got shape {a.shape}")
    if a.shape[0] == 0 or a.shape[1] == 0:
        raise ValueError(f"{what} must hold at least one point of dimension >= 1; got shape {a.shape}")
    bad = ~np.isfinite(a)
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise ValueError(f"{what}[{i}, {j}] is {a[i, j]}; points must be finite and in [0, 1]")
    out = (a < 0) | (a > 1)
    if out.any():
        i, j = np.argwhere(out)[0]
        raise ValueError(f"{what}[{i}, {j}] = {a[i, j]!r} is outside [0, 1]; scale the points into the unit cube first")
    return np.ascontiguousarray(a)


def discrepancy(
    x: Any,
    method: str = "star",
    *,
    normalized: bool = True,
    squared: bool | None = None,
    detail: bool = False,
    iterations: int | None = None,
    trials: int | None = None,
    budget: float | None = None,
    iterative: bool = False,
    seed: int = 0,
    workers: int | None = None,
    progress: Any = False,
) -> float | dict[str, Any]:
    """The discrepancy of the points `x` (shape (n, d), in [0, 1]).

    Parameters
    ----------
    x : array_like, shape (n, d)
        The points. A 1-D array is one point and is refused (pass ``x[:, None]``).
    method : str
        ``star``: exact star discrepancy, the supremum over anchored boxes [0, t) of the
        local discrepancy (d = 1 closed form; d = 2 O(N^1.5); d >= 3 O(N^(d - 1/2))).
        ``star-ta``: for any d, threshold accepting (Gnewuch, Wahlstrom, Winzen 2012) for a
        lower bound attained by a reported box, then bracketing for a certified upper bound;
        the value is the lower bound, ``detail`` gives both (``exact`` is True when they meet).
        ``extreme``: exact unanchored-box discrepancy in 2D. ``l2-star``, ``centered``,
        ``wraparound``, ``mixture``, ``symmetric``: L2 discrepancies, exact to about 1e-25
        relative (double-double sums; O(N log^(d-1) N) in d = 2..5). SciPy's names ``CD``,
        ``WD``, ``MD``, ``L2-star`` are accepted too (and ``star-bound`` for ``star-ta``).
    normalized : bool
        False gives the count form N * D (the paper's), for the star-type methods.
    squared : bool or None
        For the L2 methods: as in ``scipy.stats.qmc.discrepancy``, L2-star is returned as a
        root and the others squared unless this chooses.
    detail : bool
        Return a dict with the value, whether it is exact, and the extremal box (``star-ta``:
        also ``lower``, ``upper`` and ``gap``).
    iterations, trials : int or None
        ``star-ta``: box evaluations per trial (default 1e5, Gnewuch et al.'s, up to N d = 200
        and 2e8 / (N d trials) above, so that a default call takes seconds) and independent
        trials (default 10).
    budget : float or None
        ``star-ta``: seconds for the search, half for each bound; the interval stays certified.
    iterative : bool
        L2 methods: SciPy's ``iterative`` form, normalised by n + 1 (what
        ``update_discrepancy`` extends).
    seed : int
        The random stream of ``star-ta``.
    workers : int or None
        Threads (None or -1: all cores); the result does not depend on it.
    progress : bool or callable
        True shows a bar on stderr for a long call; a callable f(done, total) receives the
        counts instead. Ctrl-C stops any call (KeyboardInterrupt).

    Returns
    -------
    float or dict

    Raises
    ------
    ValueError
        Points outside [0, 1], non-finite, of the wrong shape, an unknown method, or a
        computation above the cost guard (it names the alternative).

    Examples
    --------
    >>> import ldsample
    >>> ldsample.discrepancy([[0.25], [0.75]])
    0.25
    >>> r = ldsample.discrepancy([[0.2, 0.7], [0.6, 0.1]], "star-ta", detail=True)
    >>> r["lower"] <= r["upper"]
    True
    """
    if not isinstance(method, str):
        raise ValueError(f"method must be a string; got {method!r}")
    name = _core.canonical_method(method)  # ours, or SciPy's name: the core knows both
    a = as_points(x)
    n, d = a.shape
    w = check_workers(workers)
    for label, v in (("iterations", iterations), ("trials", trials)):
        if v is not None and (not isinstance(v, int) or isinstance(v, bool) or v < 1):
            raise ValueError(f"{label} must be an integer >= 1; got {v!r}")
    if budget is not None and (isinstance(budget, bool) or not isinstance(budget, (int, float)) or not math.isfinite(budget) or budget <= 0):
        raise ValueError(f"budget must be a positive number of seconds; got {budget!r}")
    if name != "star-ta" and (trials is not None or budget is not None or iterations is not None):
        raise ValueError(f"iterations, trials and budget apply to method 'star-ta'; got method {method!r}")
    with reporter(progress, f"{name} discrepancy, {n} points in {d}D") as cb:
        raw, exact, corner, closed, upper = _core.discrepancy(
            a, name, iterations, int(seed), w, cb, trials, None if budget is None else float(budget), bool(iterative))
    info: dict[str, Any] = {"method": name, "n": n, "d": d, "exact": exact}
    if name in STAR_METHODS:
        if squared is not None:
            raise ValueError(f"squared= applies to the L2 methods; {method} is a sup-norm discrepancy")
        scale = 1.0 if normalized else float(n)
        value = raw * scale
        info["normalized"] = normalized
        if name == "extreme":
            info["box"] = {"lower": corner[0::2], "upper": corner[1::2], "closed": closed}
        else:
            info["box"] = {"corner": corner, "closed": closed}
        if upper is not None:
            info.update(lower=value, upper=upper * scale, gap=(upper - raw) * scale)
    else:
        if not normalized:
            raise ValueError("normalized=False (the count form) applies to the star-type methods, not to L2 discrepancies")
        sq = (name != "l2-star") if squared is None else bool(squared)
        if iterative and not sq and raw < 0:
            raise ValueError(f"the iterative {method} value is negative ({raw}), so it has no square root; pass squared=True")
        value = raw if sq else math.sqrt(max(raw, 0.0))
        info["squared"] = sq
        info["iterative"] = bool(iterative)
    if detail:
        info["value"] = value
        return info
    return value
