"""A drop-in for `scipy.stats.qmc`: change ``from scipy.stats import qmc`` to
``import ldsample.scipy as qmc``.

`Sobol`, `Halton`, `LatinHypercube`, `discrepancy` and `update_discrepancy` are ldsample's, with SciPy's
signatures, defaults, warnings, exception types and messages: SciPy's own test suite
(`scipy/stats/tests/test_qmc.py`) passes against this module except the tests that compare
with SciPy's scrambled random streams (see the README, "Drop-in for SciPy"). The other names
(`scale`, `geometric_discrepancy`, `PoissonDisk`, `MultinomialQMC`, `MultivariateNormalQMC`,
`QMCEngine`) are SciPy's, re-exported so the module is complete; they
accept our engines (``MultivariateNormalQMC(mean, engine=Sobol(d))``). SciPy is an optional
dependency: this module imports it; the rest of ldsample does not.

`seed` and `rng` mean the same here (an int, a numpy Generator or RandomState, or None).

>>> import ldsample.scipy as qmc
>>> qmc.Sobol(2, scramble=False).random_base2(2)
array([[0.  , 0.  ],
       [0.5 , 0.5 ],
       [0.75, 0.25],
       [0.25, 0.75]])
>>> round(float(qmc.discrepancy(qmc.Sobol(2, scramble=False).random(16))), 6) > 0
True
"""

from __future__ import annotations

import os
import warnings
from typing import Any

import numpy as np
from scipy.stats import qmc as _qmc

from . import _core, engines
from .metrics import discrepancy as _discrepancy

# SciPy's names we do not reimplement: theirs, so the module is complete
scale = _qmc.scale
geometric_discrepancy = _qmc.geometric_discrepancy
QMCEngine = _qmc.QMCEngine
PoissonDisk = _qmc.PoissonDisk
MultinomialQMC = _qmc.MultinomialQMC
MultivariateNormalQMC = _qmc.MultivariateNormalQMC

__all__ = list(_qmc.__all__)

_MAX_DIM = {e["name"]: e["max_dim"] for e in _core.catalogue()}


def _int_seed(rng: Any) -> int:
    """One 63-bit seed from the engine's generator (a Generator or a legacy RandomState)."""
    if isinstance(rng, np.random.RandomState):
        return int(rng.randint(0, 2**63 - 1, dtype=np.int64))
    return int(rng.integers(0, 2**63, dtype=np.int64))


class _Adapter(_qmc.QMCEngine):
    """A SciPy engine drawing from an ldsample engine; d = 0 gives (n, 0) arrays, as SciPy."""

    _engine_cls: type = engines.Engine

    def __init__(self, d: int, *, scramble: bool = True, optimization: str | None = None, rng: Any = None,
                 seed: Any = None, **params: Any) -> None:
        if rng is not None and seed is not None:
            raise TypeError(f"{type(self).__name__}() got multiple values for argument now known as `rng`")
        rng = rng if rng is not None else seed  # one meaning for both (SciPy's legacy seed=int differs)
        if rng is not None and not isinstance(rng, (np.random.Generator, np.random.RandomState)):
            rng = np.random.default_rng(rng)  # SciPy's `rng=int` is a Generator, spawned like any other
        self._initialize(d, optimization=optimization, rng=rng)
        self.scramble = scramble
        self._engine = self._make_engine(d, scramble, params) if d > 0 else None
        self._init_quad = {"d": d, "scramble": scramble, "optimization": optimization, **params}

    def _make_engine(self, d: int, scramble: bool, params: dict) -> Any:
        return self._engine_cls(d, scramble=scramble, seed=_int_seed(self.rng), **params)

    def _draw(self, n: int, workers: int) -> np.ndarray:
        if self._engine is None or n == 0:
            return np.empty((n, self.d))
        self._engine.num_generated = self.num_generated
        return engines.Engine.random(self._engine, n, workers=workers)

    def _random(self, n: int = 1, *, workers: int = 1) -> np.ndarray:
        return self._draw(n, workers)

    def reset(self) -> "_Adapter":
        self.num_generated = 0
        return self

    def fast_forward(self, n: int) -> "_Adapter":
        self.num_generated += int(n)
        return self


class Sobol(_Adapter):
    """Sobol' sequence with SciPy's interface: `scramble=True` is LMS + digital shift (as
    SciPy's), `bits` (default 30, at most 64) bounds the points to 2^bits and their precision,
    and the same balance warnings. Joe-Kuo direction numbers, so unscrambled points equal
    SciPy's bit for bit.

    Parameters
    ----------
    d : int
        Dimensions, 1..21201.
    scramble : bool, default True
        LMS + digital shift (SciPy's), or none.
    bits : int, optional
        Bits per coordinate, 1..64 (default 30, as SciPy).
    rng, seed : int, numpy.random.Generator or SeedSequence, optional
        The randomization's seed (SciPy's `rng`; `seed` its older name).
    optimization : str, optional
        SciPy's post-processing ("random-cd", "lloyd").

    Raises
    ------
    ValueError
        d or bits out of range, or an unknown optimization.

    Examples
    --------
    >>> from ldsample.scipy import Sobol
    >>> Sobol(2, scramble=False).random_base2(2)
    array([[0.  , 0.  ],
           [0.5 , 0.5 ],
           [0.75, 0.25],
           [0.25, 0.75]])"""

    MAXDIM = _MAX_DIM["sobol"]
    _engine_cls = engines.Sobol

    def __init__(self, d: int, *, scramble: bool = True, bits: int | None = None, rng: Any = None,
                 optimization: str | None = None, seed: Any = None) -> None:
        if d > self.MAXDIM:
            raise ValueError(f"Maximum supported dimensionality is {self.MAXDIM}.")
        self.bits = 30 if bits is None else bits
        if self.bits > 64:
            raise ValueError("Maximum supported 'bits' is 64")
        if self.bits < 1:
            raise ValueError(f"'bits' must be at least 1; got {self.bits}")
        self.maxn = 2**self.bits
        # words of 32 or 64 bits, cut to `bits`: the leading bits of a Sobol' point are the
        # points of the shorter construction (and of its LMS scramble), so values agree
        self._word_bits = 32 if self.bits <= 32 else 64
        super().__init__(d, scramble=scramble, optimization=optimization, rng=rng, seed=seed, bits=self._word_bits)

    def _random(self, n: int = 1, *, workers: int = 1) -> np.ndarray:
        total = self.num_generated + n
        if total > self.maxn:
            msg = (f"At most 2**{self.bits}={self.maxn} distinct points can be generated. "
                   f"{self.num_generated} points have been previously generated, then: n={self.num_generated}+{n}={total}. ")
            if self.bits != 64:
                msg += "Consider increasing `bits`."
            raise ValueError(msg)
        if n and total & (total - 1):
            if self.num_generated == 0:
                warnings.warn("The balance properties of Sobol' points require n to be a power of 2.", stacklevel=3)
            else:
                warnings.warn(f"The balance properties of Sobol' points require n to be a power of 2. {self.num_generated} "
                              f"points have been previously generated, then: n={self.num_generated}+{n}={total}. If you "
                              "still want to do this, the function 'Sobol.fast_forward()' can be used.", stacklevel=3)
        x = self._draw(n, workers)
        if self.bits not in (32, 64) and x.size:
            x = np.floor(x * float(self.maxn)) / float(self.maxn)
        return x

    def random_base2(self, m: int) -> np.ndarray:
        """The next 2^m points; the running total must stay a power of 2 (as SciPy).

        Parameters
        ----------
        m : int
            log2 of the number of points.

        Returns
        -------
        numpy.ndarray
            Shape (2^m, d).

        Raises
        ------
        ValueError
            A running total that would not be a power of two, or past 2^bits points.

        Examples
        --------
        >>> from ldsample.scipy import Sobol
        >>> Sobol(1, scramble=False).random_base2(1).ravel().tolist()
        [0.0, 0.5]
        """
        n = 2 ** int(m)
        total = self.num_generated + n
        if total & (total - 1):
            raise ValueError(
                "The balance properties of Sobol' points require n to be a power of 2. "
                f"{self.num_generated} points have been previously generated, then: "
                f"n={self.num_generated}+2**{m}={total}. If you still want to do this, "
                "the function 'Sobol.random()' can be used."
            )
        return self.random(n)

class Halton(_Adapter):
    """Halton sequence with SciPy's interface (`scramble=True` is random digit permutations,
    as SciPy's).

    Parameters
    ----------
    d : int
        Dimensions, 1..100000.
    scramble : bool, default True
        Random digit permutations, or none.
    optimization : str, optional
        SciPy's post-processing.
    rng, seed : int, numpy.random.Generator or SeedSequence, optional
        The randomization's seed.
    **params
        ldsample's Halton parameters.

    Raises
    ------
    ValueError
        d out of range or an unknown optimization.

    Examples
    --------
    >>> from ldsample.scipy import Halton
    >>> Halton(2, scramble=False).random(3)
    array([[0.        , 0.        ],
           [0.5       , 0.33333333],
           [0.25      , 0.66666667]])"""

    _engine_cls = engines.Halton


class LatinHypercube(_Adapter):
    """Latin hypercube with SciPy's interface, from ldsample's `n-rooks`: every `random(n)` is
    a new set of n points, one per 1/n stratum in every dimension; ``scramble=False`` puts
    each at its stratum's centre; ``strength=2`` (n = p^2, p prime, d <= p + 1) adds one
    point per cell of every 2D p x p grid (Tang's orthogonal-array construction on Bose's
    array). `optimization` ("random-cd", "lloyd") is SciPy's post-processing.

    Parameters
    ----------
    d : int
        Dimensions.
    scramble : bool, default True
        Random positions inside the strata (False: their centres).
    strength : {1, 2}
        2: an orthogonal-array Latin hypercube (n = p^2, p prime, d <= p + 1).
    optimization : str, optional
        SciPy's post-processing.
    rng, seed : int, numpy.random.Generator or SeedSequence, optional
        The seed.

    Raises
    ------
    ValueError
        strength other than 1 or 2, or (strength 2) n or d the construction cannot give.

    Examples
    --------
    >>> import numpy as np
    >>> from ldsample.scipy import LatinHypercube
    >>> x = LatinHypercube(2, rng=1).random(4)
    >>> np.sort((x * 4).astype(int), axis=0).T.tolist()   # one point per quarter, per axis
    [[0, 1, 2, 3], [0, 1, 2, 3]]"""

    def __init__(self, d: int, *, scramble: bool = True, strength: int = 1, optimization: str | None = None,
                 rng: Any = None, seed: Any = None) -> None:
        if strength not in (1, 2):
            raise ValueError(f"{strength!r} is not a valid strength. It must be one of {{1, 2}}")
        self.strength = strength
        super().__init__(d, scramble=scramble, optimization=optimization, rng=rng, seed=seed)
        self._init_quad["strength"] = strength

    def _make_engine(self, d: int, scramble: bool, params: dict) -> Any:
        return None  # not a sequence: each draw builds its own set

    def _random(self, n: int = 1, *, workers: int = 1) -> np.ndarray:
        if self.d == 0 or n == 0:
            return np.empty((n, self.d))
        g = _core.Generator("n-rooks", self.d, "none", _int_seed(self.rng), n,
                            {"strength": self.strength, "centered": not self.scramble})
        return g.fill(0, n, "float64", workers)

    def reset(self) -> "LatinHypercube":
        """Back to the first draw: the same sets again (as SciPy).

        Returns
        -------
        LatinHypercube
            The engine itself.

        Raises
        ------
        Nothing.

        Examples
        --------
        >>> from ldsample.scipy import LatinHypercube
        >>> e = LatinHypercube(2, rng=1)
        >>> a = e.random(4)
        >>> bool((e.reset().random(4) == a).all())
        True
        """
        _qmc.QMCEngine.reset(self)
        return self


def _check_workers(workers: Any) -> int | None:
    """SciPy's worker rule: -1 is every CPU, else a positive count."""
    workers = int(workers)
    if workers == -1:
        if os.cpu_count() is None:
            raise NotImplementedError("Cannot determine the number of cpus using os.cpu_count(), "
                                      "cannot use -1 for the number of workers")
        return None
    if workers <= 0:
        raise ValueError(f"Invalid number of workers: {workers}, must be -1 or > 0")
    return workers


# SciPy's method names (its signature); the core maps them to its kinds
_METHODS = ("CD", "WD", "MD", "L2-star")


def _check_sample(sample: Any) -> np.ndarray:
    sample = np.asarray(sample, dtype=np.float64, order="C")
    if not sample.ndim == 2:
        raise ValueError("Sample is not a 2D array")
    if sample.size and ((sample.max() > 1.0) or (sample.min() < 0.0)):
        raise ValueError("Sample is not in unit hypercube")
    return sample


def _centered_first_sum(sample: np.ndarray) -> float:
    """sum_i prod_k (1 + |x_ik - 1/2| / 2 - |x_ik - 1/2|^2 / 2), the centered L2 cross term."""
    a = np.abs(sample - 0.5)
    return float(np.prod(1.0 + 0.5 * a - 0.5 * a * a, axis=1).sum())


def discrepancy(sample: Any, *, iterative: bool = False, method: str = "CD", workers: int = 1) -> float:
    """SciPy's `qmc.discrepancy` computed by ldsample (exact to about 1e-25 relative: double-
    double sums, all cores): CD, WD, MD squared, L2-star as its root, as SciPy returns them.
    `iterative=True` normalises by n + 1 (the form `update_discrepancy` extends), for every
    method as SciPy does.

    Parameters
    ----------
    sample : array_like, shape (n, d)
        Points in [0, 1]^d.
    iterative : bool, default False
        Normalise by n + 1, as SciPy.
    method : {"CD", "WD", "MD", "L2-star"}
        Centered, wrap-around, mixture (squared, as SciPy), or L2-star.
    workers : int, default 1
        Threads (-1: all cores); the value does not depend on it.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        Points outside [0, 1], a sample that is not 2D, or an unknown method.

    Examples
    --------
    >>> from ldsample.scipy import Sobol, discrepancy
    >>> round(discrepancy(Sobol(2, scramble=False).random_base2(3)), 6)
    0.013882"""
    sample = _check_sample(sample)
    w = _check_workers(workers)
    if method not in _METHODS:
        raise ValueError(f"{method!r} is not a valid method. It must be one of {set(_METHODS)!r}")
    return float(_discrepancy(sample, method, iterative=iterative, workers=w))


def update_discrepancy(x_new: Any, sample: Any, initial_disc: float) -> float:
    """The centered discrepancy after appending `x_new` to `sample`, from the value of `sample`
    computed with ``iterative=True``, in O(n d) (SciPy's `qmc.update_discrepancy`).

    Parameters
    ----------
    x_new : array_like, shape (d,) or (1, d)
        The appended point.
    sample : array_like, shape (n, d)
        The points before it.
    initial_disc : float
        ``discrepancy(sample, iterative=True)``.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        Points outside [0, 1] or dimensions that differ.

    Examples
    --------
    >>> import numpy as np
    >>> from ldsample.scipy import Sobol, discrepancy, update_discrepancy
    >>> s = Sobol(2, scramble=False).random_base2(3)
    >>> round(update_discrepancy(np.array([0.1, 0.2]), s, discrepancy(s, iterative=True)), 5)
    0.02659"""
    sample = _check_sample(sample)
    x_new = np.asarray(x_new, dtype=np.float64, order="C")
    if not x_new.ndim == 1:
        raise ValueError("x_new is not a 1D array")
    if not (np.all(x_new >= 0) and np.all(x_new <= 1)):
        raise ValueError("x_new is not in unit hypercube")
    if x_new.shape[0] != sample.shape[1]:
        raise ValueError("x_new and sample must be broadcastable")
    m = sample.shape[0] + 1
    a_new, a = np.abs(x_new - 0.5), np.abs(sample - 0.5)
    first = _centered_first_sum(x_new[None, :])
    cross = np.prod(1.0 + 0.5 * a_new + 0.5 * a - 0.5 * np.abs(x_new - sample), axis=1).sum()
    own = np.prod(1.0 + a_new)
    return float(initial_disc - 2.0 / m * first + (2.0 * cross + own) / m**2)
