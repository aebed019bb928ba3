"""``python -m zoo.cli``: the ``zoo`` program."""

from zoo.cli import console

console()
