"""Seeing what a policy does: Rerun recordings (``record``, its ``record_worker``, the MuJoCo
``scene``), ``zoo replay``, ``zoo show`` (tabular policies and curves), ``zoo video``, and the task
catalogue ``zoo tasks`` prints (``catalog``)."""
