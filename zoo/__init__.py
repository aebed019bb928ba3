"""robot-zoo: train, evaluate, tune, see and deploy robot-control policies with Stable-Baselines3.

The public Python API is ``zoo.api`` (train, evaluate, make a task's env, load a run or a trained
policy); every other module is the application's own and may change between releases."""

__version__ = "0.2.0"  # the one version source: pyproject.toml reads it (tool.setuptools.dynamic)
