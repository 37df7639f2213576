"""gallop: at which wind speeds an iced, sagged cable starts (and stops) galloping.

The linear curved-beam model of A. Luongo, D. Zulli, G. Piccardo, "A linear curved-beam
model for the analysis of galloping in suspended cables", J. Mech. Mater. Struct. 2(4),
2007, from Python (docs/python.md). Every result is the document the command line prints
(``gallop critical --format json`` and the like), with the same numbers to the last bit;
arrays come as numpy arrays; errors are :class:`CaseError` (a ``ValueError``) or
:class:`AnalysisError` (a ``RuntimeError``), both :class:`GallopError`, with the command
line's one-sentence message. Computations release the interpreter, so threads run in
parallel.

>>> import gallop
>>> case = gallop.Case.from_toml("examples/cs2-d3.toml")
>>> [c["wind"] for c in case.critical()["with_circulatory"]]
[6.291088226077012, 10.90157916786118]
"""

from ._errors import AnalysisError, CaseError, GallopError
from ._gallop import Case, KernelInputs, parameters
from . import kernels
from ._columns import columns

__all__ = [
    "Case",
    "KernelInputs",
    "GallopError",
    "CaseError",
    "AnalysisError",
    "kernels",
    "parameters",
    "columns",
]
__version__ = "0.1.0"
