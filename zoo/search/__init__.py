"""Optuna searches: ``zoo tune`` (``tune``), the search spaces (``spaces``), storage (``storage``:
journal file or PostgreSQL), dead workers' trials (``stale``), the report and export (``report``) and
``zoo dashboard`` (``dashboard``)."""
