"""The one exception the tasks package raises for a user's mistake, kept apart so that every module of
the package (the registry, the optional-package loader) can raise it without importing the others."""


class TaskError(ValueError):
    """A task name or task option that does not exist, or a missing extra; the message says what to do."""
