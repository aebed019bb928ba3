"""The trained policies shipped with the suite, one folder per validated config (``<task>.<algo>/``:
the policy as ONNX with its ``policy.json``, the weights-only model and statistics, ``manifest.yml``),
as data. This file makes the folder a package, ``zoo.policies`` once installed; it holds no code."""
