"""Serving on a port: whether it is free, and the warning every server gives when it binds beyond
this machine (the Rerun viewer, optuna-dashboard: none of them has authentication)."""

from __future__ import annotations

import socket
import sys


def port_free(host: str, port: int) -> bool:
    with socket.socket() as s:
        try:
            s.bind((host, port))
        except OSError:
            return False
    return True


def exposed(host: str, what: str) -> None:
    """One warning line when a server binds beyond this machine: none of them has authentication."""
    if host not in ("127.0.0.1", "localhost", "::1"):
        print(f"warning: {what} listens on {host}, beyond this machine, with no authentication: anyone who "
              f"can reach the port sees it (an ssh tunnel to 127.0.0.1 is the safe way)", file=sys.stderr, flush=True)
