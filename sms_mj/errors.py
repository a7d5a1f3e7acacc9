"""Errors that the command line reports with exit code 2."""


class InputError(ValueError):
    """Bad input: the message names the parameter, file or line and the accepted range."""


class InstabilityError(RuntimeError):
    """The simulation blew up (NaN, MuJoCo warning); the message gives a step that works."""
