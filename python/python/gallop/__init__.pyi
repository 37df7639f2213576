from ._errors import AnalysisError as AnalysisError
from ._errors import CaseError as CaseError
from ._errors import GallopError as GallopError
from ._gallop import Case as Case
from ._gallop import KernelInputs as KernelInputs
from ._gallop import parameters as parameters
from . import kernels as kernels
from ._columns import columns as columns

__version__: str
