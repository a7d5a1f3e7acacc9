"""Errors of the reference solver (subclasses of ValueError, so callers report them as bad input)."""


class StructureError(ValueError):
    """A structure file or model that cannot be used: the message names file, table and key."""


class ConvergenceError(RuntimeError):
    """A solver did not converge; the message says where and what to change."""
