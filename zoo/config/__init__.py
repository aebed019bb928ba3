"""What a run is asked to be: the algorithm registry (``algos``), the schema of a config
(``schema``), reading ``hyperparams/`` into it (``loading``), and the validation records (``records``)."""
