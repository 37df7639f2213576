"""The catalogue kernels of gallop (docs/generator.md): the generated, exact Galerkin
assemblers, each a function of the kernel inputs.

>>> import gallop
>>> inputs = gallop.Case.from_toml("examples/cs2-d3.toml").kernel_inputs(10.0)
>>> m = gallop.kernels.sym1_w1(inputs)      # {"M", "C", "K", "H"}: numpy arrays
>>> gallop.kernels.trial("sym1_w1")
['sym1', 'w1']
"""

from . import _gallop

KernelInputs = _gallop.KernelInputs


def names():
    """The names of the catalogue kernels."""
    return _gallop.kernel_names()


def trial(name):
    """The trial functions of kernel ``name``, in matrix order."""
    return _gallop.kernel_trial(name)


def assemble(name, inputs):
    """The matrices ``{"M", "C", "K", "H"}`` (numpy arrays) of kernel ``name`` at ``inputs``
    (a :class:`KernelInputs`), checked as every assembler checks them."""
    return _gallop.kernel_assemble(name, inputs)


def _kernel(name):
    def kernel(inputs):
        return _gallop.kernel_assemble(name, inputs)

    kernel.__name__ = name
    kernel.__doc__ = (
        f"The matrices of the catalogue kernel {name} ({', '.join(trial(name))}) at ``inputs``."
    )
    return kernel


for _name in names():
    globals()[_name] = _kernel(_name)
del _name

__all__ = ["KernelInputs", "names", "trial", "assemble", *names()]
