"""One package per kind of algorithm, each implementing ``zoo.learners.base.Learner``: ``sb3`` for
the deep learners (SB3, SB3-contrib, SBX), ``tabular`` for the grid worlds' learners and solvers;
``alarm`` (the reward-hacking alarm) serves both. ``zoo.train`` picks the package from the
algorithm's registry entry (``Algo.kind``)."""
