"""A real, throw-away PostgreSQL server for the tests: initdb in a temporary folder, a free
loopback port, password authentication over TCP. Started by the tests themselves."""

from __future__ import annotations

import glob
import os
import shutil
import socket
import subprocess
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

PASSWORD = "s3cret-pw"


def _bin(name: str) -> str:
    found = sorted(glob.glob(f"/usr/lib/postgresql/*/bin/{name}")) or [shutil.which(name) or ""]
    if not found[-1]:
        raise RuntimeError(f"PostgreSQL's {name} is not installed: run `apt-get install postgresql` "
                           f"(.ci/run and `make test` do this when run as root)")
    return found[-1]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def postgres_server() -> Iterator[str]:
    """Yield a ``postgresql+psycopg://`` URL of a fresh server; stop it and delete it afterwards.

    The server's folder is a world-traversable temporary folder of its own: as root the server
    runs as the ``postgres`` user, who cannot enter pytest's private ``/tmp/pytest-of-root``.
    """
    tmp = Path(tempfile.mkdtemp(prefix="zoo-pg-"))
    tmp.chmod(0o755)
    data, sock = tmp / "pgdata", tmp / "pgsock"
    sock.mkdir(parents=True)
    (tmp / "pw").write_text(PASSWORD + "\n")
    prefix: list[str] = []
    if os.geteuid() == 0:  # initdb refuses to run as root; Debian's package makes a postgres user
        prefix = ["runuser", "-u", "postgres", "--"]
        shutil.chown(tmp, "postgres")
        shutil.chown(sock, "postgres")
        shutil.chown(tmp / "pw", "postgres")
    port = free_port()
    run = lambda *cmd: subprocess.run([*prefix, *cmd], check=True, capture_output=True, text=True)  # noqa: E731
    run(_bin("initdb"), "-D", str(data), "-U", "zoo", "--pwfile", str(tmp / "pw"),
        "--auth-host=scram-sha-256", "--auth-local=trust")
    run(_bin("pg_ctl"), "-D", str(data), "-l", str(tmp / "pg.log"), "-w", "-o",
        f"-p {port} -k {sock} -c listen_addresses=127.0.0.1 -c max_connections=50", "start")
    try:
        run(_bin("createdb"), "-h", str(sock), "-p", str(port), "-U", "zoo", "optuna")
        yield f"postgresql+psycopg://zoo:{PASSWORD}@127.0.0.1:{port}/optuna"
    finally:
        subprocess.run([*prefix, _bin("pg_ctl"), "-D", str(data), "-m", "immediate", "stop"],
                       capture_output=True)
        shutil.rmtree(tmp, ignore_errors=True)
