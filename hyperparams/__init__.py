"""The tuned configs (``<algo>.yml``), their validation records (``records/``) and the configs not yet
validated (``unvalidated/``), as data. This file makes the folder a package, ``zoo.hyperparams`` once
installed, so ``importlib.resources`` finds it in a wheel as in a checkout; it holds no code."""
