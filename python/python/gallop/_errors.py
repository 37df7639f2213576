"""The exceptions of gallop: every error is one sentence naming the field or value at fault,
the same sentence the command line prints."""


class GallopError(Exception):
    """Every error of gallop."""


class CaseError(GallopError, ValueError):
    """A case, a case file or an argument is invalid: the message names the field or value."""


class AnalysisError(GallopError, RuntimeError):
    """A valid case whose computation failed: the message names the step and the value."""
