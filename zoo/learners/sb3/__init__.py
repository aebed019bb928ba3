"""The deep learner (``learner``: SB3, SB3-contrib, SBX) with what only it uses: envs for a run,
building and loading models, fresh-episode evaluation, its callbacks, the ``record_every`` callback,
and the torch tweaks (optimisers without torch._dynamo, channels-last convolutions)."""
