"""The exceptions of the package indentlab, raised for the solver's errors."""


class Error(RuntimeError):
    """Base of every error the solver reports."""


class SceneError(Error, ValueError):
    """Bad input: a scene value out of range, an unknown key, a malformed
    scene or sweep SPEC. The message is indentlab-batch's one line (without
    the program's name), naming the key and its allowed range; ``key`` is
    that dotted key ("" when none applies)."""

    key = ""


class RunFileError(Error, OSError):
    """A run file (or a sweep's table) could not be written or read."""


class RunError(Error):
    """A run failed while in progress (a diverging solution, naming step and
    cell); the run file keeps the steps done before it."""


for _error in (Error, SceneError, RunFileError, RunError):
    _error.__module__ = "indentlab"
