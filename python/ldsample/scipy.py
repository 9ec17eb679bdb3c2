"""Engines that subclass `scipy.stats.qmc.QMCEngine`, so `qmc.scale`, `qmc.discrepancy` and
`scipy.integrate.qmc_quad` accept them. SciPy is an optional dependency: this module imports
it; the rest of ldsample does not.

`seed` and `rng` mean the same here (an int, a numpy Generator, or None): SciPy's own Sobol
gives different scrambles for ``seed=0`` and ``rng=0``; ours does not.

>>> from ldsample.scipy import Sobol
>>> from scipy.stats import qmc
>>> round(float(qmc.discrepancy(Sobol(2, scramble=False).random(16))), 6) > 0
True
"""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.stats import qmc

from . import engines


def _int_seed(rng: np.random.Generator) -> int:
    return int(rng.integers(0, 2**63, dtype=np.int64))


class _Adapter(qmc.QMCEngine):
    _engine_cls: type = engines.Engine

    def __init__(self, d: int, *, scramble: bool | str = True, seed: Any = None, rng: Any = None,
                 optimization: str | None = None, **params: Any) -> None:
        rng = rng if rng is not None else seed
        self._initialize(d, optimization=optimization, rng=rng)
        self._engine = self._engine_cls(d, scramble=scramble, seed=_int_seed(self.rng), **params)
        self._init_quad = {"d": d, "scramble": scramble, "optimization": optimization, **params}

    def _random(self, n: int = 1, *, workers: int = 1) -> np.ndarray:
        self._engine.num_generated = self.num_generated
        return engines.Engine.random(self._engine, n, workers=workers)

    def reset(self) -> "_Adapter":
        self.num_generated = 0
        return self

    def fast_forward(self, n: int) -> "_Adapter":
        self.num_generated += int(n)
        return self


class Sobol(_Adapter):
    """ldsample's Sobol behind SciPy's interface (`scramble=True` is LMS + shift, as SciPy)."""

    _engine_cls = engines.Sobol

    def random_base2(self, m: int) -> np.ndarray:
        n = 2**int(m)
        total = self.num_generated + n
        if total & (total - 1):
            raise ValueError(
                "The balance properties of Sobol' points require n to be a power of 2. "
                f"{self.num_generated} points have been previously generated, then: "
                f"{self.num_generated} + {n} = {total}."
            )
        return self.random(n)


class Halton(_Adapter):
    """ldsample's Halton behind SciPy's interface (`scramble=True` is digit permutation)."""

    _engine_cls = engines.Halton
