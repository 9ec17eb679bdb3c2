"""Warps from [0,1]^2 to disks, spheres, triangles and spherical polygons, each with its
inverse and density, vectorised over (n, 2) arrays (the Rust core does the work in parallel).

>>> import numpy as np, ldsample
>>> u = ldsample.points("sobol", 4, 2)
>>> d = ldsample.warps.uniform_sphere(u)
>>> np.allclose(ldsample.warps.uniform_sphere.inverse(d), u)
True
>>> float(ldsample.warps.uniform_sphere.pdf(d)[0]) == 1 / (4 * np.pi)
True
>>> a, b, c = [0, 0, 1], [1, 0, 1], [0, 1, 1]
>>> p = ldsample.warps.spherical_triangle(u, a, b, c)       # Arvo 1995
>>> np.allclose(ldsample.warps.spherical_triangle.inverse(p, a, b, c), u)
True
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core


def _params(name: str, args: tuple) -> list[float]:
    flat: list[float] = []
    for a in args:
        v = np.asarray(a, dtype=np.float64).ravel()
        flat.extend(v.tolist())
    return flat


def _rows(x: Any, d: int, what: str) -> np.ndarray:
    a = np.ascontiguousarray(np.asarray(x, dtype=np.float64))
    if a.ndim == 1 and a.shape[0] == d:
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != d:
        raise ValueError(f"{what} must have shape (n, {d}); got {a.shape}")
    return a


class Warp:
    """A warp: call it on (n, 2) points in [0,1]^2; `.inverse` maps back; `.pdf` is the density
    with respect to area (disk, triangle) or solid angle (the spherical maps), from the core."""

    def __init__(self, name: str, out_dim: int, doc: str):
        self.name = name
        self.out_dim = out_dim
        self.__doc__ = doc

    def __call__(self, u: Any, *params: Any, workers: int | None = None) -> np.ndarray:
        return _core.warp(self.name, _rows(u, 2, "u"), _params(self.name, params), False, workers)

    def inverse(self, p: Any, *params: Any, workers: int | None = None) -> np.ndarray:
        return _core.warp(self.name, _rows(p, self.out_dim, "p"), _params(self.name, params), True, workers)

    def measure(self, *params: Any) -> float:
        """Area or solid angle of the domain."""
        return _core.warp_measure(self.name, _params(self.name, params))

    def pdf(self, p: Any, *params: Any) -> np.ndarray:
        """The density at each row of `p` (0 off the domain)."""
        return _core.warp_pdf(self.name, _rows(p, self.out_dim, "p"), _params(self.name, params))

    def __repr__(self) -> str:
        return f"<warp {self.name}>"


# one Warp per core warp, named as the core names it (with underscores)
ALL = [Warp(name, out_dim, doc) for name, _, out_dim, doc in _core.warps()]
_BY_NAME = {w.name.replace("-", "_"): w for w in ALL}
concentric_disk = _BY_NAME["concentric_disk"]
uniform_sphere = _BY_NAME["uniform_sphere"]
uniform_hemisphere = _BY_NAME["uniform_hemisphere"]
cosine_hemisphere = _BY_NAME["cosine_hemisphere"]
cone = _BY_NAME["cone"]
triangle = _BY_NAME["triangle"]
spherical_triangle = _BY_NAME["spherical_triangle"]
spherical_rectangle = _BY_NAME["spherical_rectangle"]
spherical_polygon = _BY_NAME["spherical_polygon"]


def polygon_irradiance(vertices: Any, point: Any, normal: Any, radiance: float = 1.0) -> float:
    """Exact irradiance at `point` with `normal` from a uniformly emitting convex polygon
    (Lambert's formula, clipped to the upper hemisphere)."""
    v = np.asarray(vertices, dtype=np.float64) - np.asarray(point, dtype=np.float64)
    n = np.asarray(normal, dtype=np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):  # a zero vector becomes NaN: the core refuses it
        d = v / np.linalg.norm(v, axis=1, keepdims=True)
        n = n / np.linalg.norm(n)
    return _core.polygon_irradiance([tuple(r) for r in d], tuple(n), float(radiance))
