"""The recordings ``zoo replay --web`` shows, served read-only over HTTP on one port: each file at
``/<n>/<name>`` and nothing else (no listing, no other path), with the CORS header the web viewer's
page needs to fetch them.

Why not Rerun's own server (``rerun FILE --web-viewer`` serves its files over gRPC)? In Rerun 0.41
that server polls its file sources in a loop that never sleeps (rerun-io/rerun#10944): it held 40-65 %
of a core for as long as it ran, with no browser connected, taken from any training beside it. Given
URLs instead of files, rerun hosts the viewer alone and the viewer fetches the files itself."""

from __future__ import annotations

import shutil
import socket
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import quote

LOOPBACK = ("127.0.0.1", "localhost", "[::1]")


class _Files(BaseHTTPRequestHandler):
    routes: dict[str, Path] = {}
    viewer_port = 0
    host = "127.0.0.1"

    def _allowed_origin(self) -> str | None:
        """The viewer's page, however the browser names this machine: the host bound, or loopback by
        any name (``localhost`` through an ssh tunnel); any host when bound to every interface."""
        origin = self.headers.get("Origin", "")
        if self.host in ("0.0.0.0", "::"):
            return origin if origin.endswith(f":{self.viewer_port}") else None
        pages = {f"http://{name}:{self.viewer_port}" for name in (url_host(self.host), *LOOPBACK)}
        return origin if origin in pages else None

    def _head(self) -> Path | None:
        path = self.routes.get(self.path.split("?")[0])
        if path is None or not path.is_file():
            self.send_error(404)
            return None
        self.send_response(200)
        self.send_header("Content-Type", "application/octet-stream")
        self.send_header("Content-Length", str(path.stat().st_size))
        if (origin := self._allowed_origin()) is not None:
            self.send_header("Access-Control-Allow-Origin", origin)
            self.send_header("Vary", "Origin")
        self.end_headers()
        return path

    def do_HEAD(self) -> None:  # noqa: N802 (the name http.server calls)
        self._head()

    def do_GET(self) -> None:  # noqa: N802
        path = self._head()
        if path is not None:
            with path.open("rb") as fh:
                shutil.copyfileobj(fh, self.wfile)

    def log_message(self, format: str, *args: object) -> None:  # noqa: A002 (http.server's name)
        pass  # a request per file and viewer reload: nothing a user needs on the terminal


def url_host(host: str) -> str:
    """``host`` as a URL spells it: an IPv6 address in brackets."""
    return f"[{host}]" if ":" in host else host


class _IPv6Server(ThreadingHTTPServer):
    address_family = socket.AF_INET6


def serve(files: list[Path], host: str, port: int, viewer_port: int) -> tuple[ThreadingHTTPServer, list[str]]:
    """Serve ``files`` on ``host:port`` from a daemon thread of this process (so it ends with it,
    however it ends); returns the server (``shutdown()`` stops it) and each file's URL."""
    routes = {f"/{n}/{quote(path.name)}": path.resolve() for n, path in enumerate(files)}
    handler = type("Files", (_Files,), {"routes": routes, "viewer_port": viewer_port, "host": host})
    server_class = _IPv6Server if ":" in host else ThreadingHTTPServer
    server = server_class((host, port), handler)
    server.daemon_threads = True
    threading.Thread(target=server.serve_forever, name="zoo-replay-files", daemon=True).start()
    return server, [f"http://{url_host(host)}:{port}{route}" for route in routes]
