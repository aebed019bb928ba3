"""``zoo dashboard``: optuna-dashboard on a study, bound to 127.0.0.1 unless told otherwise."""

from __future__ import annotations

from pathlib import Path

from zoo.errors import ZooError
from zoo.storage import JOURNAL, open_storage


def serve(study_folder: str | None, storage_url: str | None, host: str, port: int) -> int:
    if storage_url is None:
        if study_folder is None:
            raise ZooError("give a study folder (runs/tune/<study>) or --storage URL")
        if not (Path(study_folder) / JOURNAL).is_file():
            raise ZooError(f"{study_folder} has no {JOURNAL}; pass a folder printed by zoo tune")
    storage = open_storage(storage_url, Path(study_folder or "."))
    from optuna_dashboard import run_server

    print(f"optuna-dashboard on http://{host}:{port}/ (Ctrl-C stops it)", flush=True)
    try:
        run_server(storage, host=host, port=port)
    except OSError as exc:
        raise ZooError(f"cannot serve on {host}:{port}: {exc.strerror or exc}; pick another --port") from None
    except KeyboardInterrupt:
        pass
    return 0
