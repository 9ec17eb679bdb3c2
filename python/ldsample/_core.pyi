"""Type stubs for the compiled extension (crates/ldsample-py)."""

from typing import Any, Literal

import numpy as np
import numpy.typing as npt

__version__: str

_DType = Literal["float64", "float32", "uint32", "uint64"]

class Generator:
    """A built generator; rows of its point stream are filled on demand."""

    def __init__(
        self,
        name: str,
        d: int,
        scramble: str = "none",
        seed: int | None = None,
        size: int | None = None,
        params: dict[str, bool | int | float | str | list[int]] | None = None,
    ) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def d(self) -> int: ...
    @property
    def capacity(self) -> int: ...
    def fill(self, start: int, n: int, dtype: _DType = "float64", workers: int | None = None) -> npt.NDArray[Any]: ...
    def k_distribution(self, v: int) -> int: ...

def catalogue() -> list[dict[str, Any]]: ...
def max_output_bytes() -> int: ...
def search_lattice(
    n: int, criterion: str = "p2", d: int = 2, keep: int = 10, method: str | None = None, progress: Any = None
) -> list[tuple[list[int], float]]: ...
def search_gfsr(
    m: int, mode: str = "gfsr", bits: int | None = None, keep: int = 10, progress: Any = None
) -> list[tuple[int, str, int, float]]: ...
def discrepancy(
    x: npt.NDArray[np.float64], method: str, iterations: int | None = None, seed: int = 0, workers: int | None = None
) -> tuple[float, bool, list[float], bool | None]: ...
def pixel_discrepancy(
    name: str,
    spp: int,
    width: int,
    height: int,
    strategy: str = "seed",
    scramble: str = "none",
    seed: int = 0,
    method: str = "star",
    params: dict[str, Any] | None = None,
    workers: int | None = None,
) -> npt.NDArray[np.float64]: ...
def periodogram(x: npt.NDArray[np.float64], size: int, workers: int | None = None) -> npt.NDArray[np.float64]: ...
def t_value(words: npt.NDArray[np.uint32], m: int) -> int: ...
def min_distance(x: npt.NDArray[np.float64]) -> float: ...
def cap_discrepancy(x: npt.NDArray[np.float64], workers: int | None = None) -> float: ...
