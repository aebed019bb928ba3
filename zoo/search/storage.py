"""Optuna storages: a journal file inside the study folder by default, or a database URL.

Database URLs get Optuna's heartbeat and a retry callback, so a worker killed mid-trial has that
trial failed after the grace period and re-queued for a surviving worker.
"""

from __future__ import annotations

from pathlib import Path

import optuna
from optuna.storages import (
    BaseStorage,
    JournalStorage,
    RDBStorage,
    RetryHeartbeatStaleTrialCallback,
)
from optuna.storages.journal import JournalFileBackend

from tasks.extras import need
from zoo.core.errors import ZooError

DB_SCHEMES = ("sqlite", "postgresql", "mysql")
JOURNAL = "journal.log"


def masked(url: str) -> str:
    """A storage URL safe to print or write down: the password replaced by ``***``."""
    try:
        from sqlalchemy.engine import make_url

        return make_url(url).render_as_string(hide_password=True)
    except Exception:
        return url.split("@")[-1] if "@" in url else url


def _scrub(text: str, url: str) -> str:
    try:
        from sqlalchemy.engine import make_url

        password = make_url(url).password
    except Exception:
        password = None
    return text.replace(password, "***") if password else text


def open_storage(url: str | None, study_dir: Path, heartbeat: int = 60) -> BaseStorage:
    """The storage for a study: ``None`` is ``<study_dir>/journal.log``; a path ending ``.log`` is
    a journal file; ``sqlite:///``, ``postgresql+psycopg://`` and ``mysql://`` URLs are databases."""
    if url is None or url.endswith(".log"):
        path = study_dir / JOURNAL if url is None else Path(url)
        path.parent.mkdir(parents=True, exist_ok=True)
        return JournalStorage(JournalFileBackend(str(path)))
    if not url.startswith(DB_SCHEMES):
        raise ZooError(f"storage {masked(url)!r} is not a database URL or a .log journal file; use e.g. "
                       f"postgresql+psycopg://user:pw@host/db, sqlite:///study.db or runs/tune/x.log")
    import sqlalchemy.exc

    if url.startswith("postgresql+psycopg"):
        need("psycopg", "PostgreSQL studies")
    try:
        return RDBStorage(url, heartbeat_interval=heartbeat, grace_period=2 * heartbeat,
                          heartbeat_stale_trial_callback=RetryHeartbeatStaleTrialCallback(max_retry=3),
                          engine_kwargs={"pool_pre_ping": True} if not url.startswith("sqlite") else None)
    except (sqlalchemy.exc.SQLAlchemyError, ImportError, ValueError) as exc:
        reason = _scrub(str(getattr(exc, "orig", None) or exc).strip().splitlines()[0], url)
        raise ZooError(f"cannot open storage {masked(url)}: {reason}") from None


def existing_studies(storage: BaseStorage) -> list[str]:
    return [s.study_name for s in optuna.get_all_study_summaries(storage, include_best_trial=False)]
