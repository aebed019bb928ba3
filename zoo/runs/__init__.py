"""Run folders: their layout and the one writer (``layout``), data-only weights and statistics
(``weights``), checkpoints (``checkpoint``) and the run lock (``lock``).
``zoo convert`` (old folders into this format) is ``zoo.convert``, above the learners whose envs it
builds."""
