"""Type stubs of the extension module of gallop (docs/python.md)."""

from os import PathLike
from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, PathLike[str]]
_Json = dict[str, Any]

class Case:
    """A case of gallop (docs/case-files.md), validated by the same rules as a case file."""

    def __init__(
        self,
        cable: dict[str, Any],
        section: dict[str, Any],
        galerkin: Optional[dict[str, Any]] = None,
        wind: Optional[dict[str, Any]] = None,
        air: Optional[dict[str, Any]] = None,
    ) -> None:
        """A case from its tables, each a dict with the keys of the case file; a section
        table's path is relative to the current folder. Raises CaseError."""

    @staticmethod
    def from_toml(path: _Path) -> "Case":
        """Reads and validates the case file at `path`. Raises CaseError."""

    def replace(self, **parameters: float) -> "Case":
        """The case with parameters changed (sag, damping, theta0_deg, mass, span, EA, EI,
        GJ, diameter, density), validated as a case file would be. Raises CaseError."""

    def value(self, name: str) -> float:
        """The value of parameter `name`, in the units of the case file."""

    @property
    def trial(self) -> list[str]:
        """The trial functions, in matrix order."""

    def state(self, wind: float) -> _Json:
        """The reference state at `wind` (m/s): `gallop state --format json`."""

    def assemble(self, wind: float, assembler: Optional[str] = None) -> _Json:
        """The Galerkin matrices at `wind` (m/s): keys wind, assembler, trial and the numpy
        arrays M, C, K, H."""

    def sweep(self, circulatory: bool = True, assembler: Optional[str] = None) -> dict[str, npt.NDArray[Any]]:
        """The spectrum along the wind grid: numpy arrays wind, phi_deg, tension, max_re
        (float) and eigenvalues (complex, one row per wind)."""

    def critical(self, sensitivities: bool = False, assembler: Optional[str] = None) -> _Json:
        """The critical speeds with and without H: `gallop critical --format json`."""

    def study(
        self,
        sag: Optional[Sequence[float]] = None,
        damping: Optional[Sequence[float]] = None,
        theta0: Optional[Sequence[float]] = None,
        assembler: Optional[str] = None,
    ) -> dict[str, Any]:
        """The first critical speeds over a grid, as columns for pandas.DataFrame."""

    def study_row(self, assembler: Optional[str] = None) -> dict[str, Any]:
        """The row of `gallop study` for this case as it is (error in the row, not raised)."""

    def map(
        self,
        vary: str,
        start: float,
        stop: float,
        points: int = 100,
        seeds: int = 5,
        assembler: Optional[str] = None,
    ) -> _Json:
        """The critical speeds continued in one parameter: `gallop map --format json`."""

    def complete(self, wind: float = 0.0, load: Optional[float] = None) -> _Json:
        """The complete model against the reduced one: `gallop complete --format json`."""

    def kernel_inputs(self, wind: float) -> "KernelInputs":
        """The kernel inputs at `wind` (m/s), for gallop.kernels."""

class KernelInputs:
    """The inputs of every Galerkin kernel (docs/model.md §6)."""

    def __init__(self, **inputs: Union[float, Sequence[float]]) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...

def parameters() -> list[str]:
    """The parameters a study or a map may vary."""

def kernel_names() -> list[str]: ...
def kernel_trial(name: str) -> list[str]: ...
def kernel_assemble(name: str, inputs: KernelInputs) -> dict[str, npt.NDArray[np.float64]]: ...
