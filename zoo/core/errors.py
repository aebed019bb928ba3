"""The one error type the CLI turns into a single line for people."""

from tasks.registry import TaskError, nearest


class ZooError(Exception):
    """A mistake in what the user asked for; the message says what was wrong and what to do."""


KNOWN_ERRORS = (ZooError, TaskError)



class Diverged(ZooError):
    """Training produced NaN or inf (loss, parameters, action or reward)."""


class DiskFull(ZooError):
    """A write ran out of space (ENOSPC); what was there before it is intact."""


__all__ = ["KNOWN_ERRORS", "DiskFull", "Diverged", "TaskError", "ZooError", "nearest"]
