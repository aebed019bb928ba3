"""``zoo dashboard``: optuna-dashboard on a study, bound to 127.0.0.1 unless told otherwise."""

from __future__ import annotations

from pathlib import Path

from zoo.core.errors import ZooError
from zoo.core.network import exposed
from zoo.search.storage import JOURNAL, open_storage


def serve(study: str | None, storage_url: str | None, host: str, port: int,
          runs_dir: Path = Path("runs")) -> int:
    """Serve until Ctrl-C. ``study`` is a study folder or a study name under ``runs/tune/``."""
    folder = Path(".")
    if storage_url is None:
        if study is None:
            raise ZooError("give a study (a name or runs/tune/<study>) or --storage URL")
        folder = Path(study) if Path(study).is_dir() else runs_dir / "tune" / study
        if not (folder / JOURNAL).is_file():
            raise ZooError(f"{folder} has no {JOURNAL}; pass a study folder printed by zoo tune")
    storage = open_storage(storage_url, folder)
    from optuna_dashboard import run_server

    exposed(host, "optuna-dashboard")
    print(f"optuna-dashboard on http://{host}:{port}/ (Ctrl-C stops it)", flush=True)
    try:
        run_server(storage, host=host, port=port)
    except OSError as exc:
        raise ZooError(f"cannot serve on {host}:{port}: {exc.strerror or exc}; pick another --port") from None
    except KeyboardInterrupt:
        pass
    return 0
