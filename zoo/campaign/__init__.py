"""Campaigns: many ``zoo train`` runs (tasks x algorithms x seeds) from one file, as Ray tasks on this
machine or a cluster, resumable across lost nodes and restarts (``zoo campaign run`` / ``status``)."""
