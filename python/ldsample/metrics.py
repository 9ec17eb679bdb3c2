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

# the method lists come from the core: (name, "sup" or "l2")
_ALL, PIXEL_METHODS = _core.methods()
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
        ``star-bound``: threshold accepting (Gnewuch, Wahlstrom, Winzen 2012), a certified
        lower bound on D* for any d (``exact`` is False in the detail). ``extreme``: exact
        unanchored-box discrepancy in 2D. ``l2-star``, ``centered``, ``wraparound``,
        ``mixture``, ``symmetric``: L2 discrepancies, exact to about 1e-25 relative
        (double-double sums).
    normalized : bool
        False gives the count form N * D (the paper's), for the star-type methods.
    squared : bool or None
        For the L2 methods: as in ``scipy.stats.qmc.discrepancy``, L2-star is returned as a
        root and the others squared unless this chooses.
    detail : bool
        Return a dict with the value, whether it is exact, and the extremal box.
    iterations, seed : int
        The threshold-accepting walk of ``star-bound``.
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
    """
    if method not in METHODS:
        raise ValueError(f"unknown discrepancy method '{method}'; allowed: {', '.join(METHODS)}")
    a = as_points(x)
    n, d = a.shape
    w = check_workers(workers)
    if iterations is not None and (not isinstance(iterations, int) or iterations < 1):
        raise ValueError(f"iterations must be an integer >= 1; got {iterations!r}")
    with reporter(progress, f"{method} discrepancy, {n} points in {d}D") as cb:
        raw, exact, corner, closed = _core.discrepancy(a, method, iterations, int(seed), w, cb)
    info: dict[str, Any] = {"method": method, "n": n, "d": d, "exact": exact}
    if method in STAR_METHODS:
        if squared is not None:
            raise ValueError(f"squared= applies to the L2 methods; {method} is a sup-norm discrepancy")
        value = raw if normalized else raw * n
        info["normalized"] = normalized
        if method == "extreme":
            info["box"] = {"lower": corner[0::2], "upper": corner[1::2], "closed": closed}
        else:
            info["box"] = {"corner": corner, "closed": closed}
    else:
        if not normalized:
            raise ValueError("normalized=False (the count form) applies to the star-type methods, not to L2 discrepancies")
        sq = (method != "l2-star") if squared is None else bool(squared)
        value = raw if sq else math.sqrt(max(raw, 0.0))
        info["squared"] = sq
    if detail:
        info["value"] = value
        return info
    return value
