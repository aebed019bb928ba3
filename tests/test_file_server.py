"""The recordings ``zoo replay --web`` serves (zoo/see/file_server.py): the files asked, whole, to the
viewer's page and nothing else."""

from __future__ import annotations

import urllib.error
import urllib.request
from pathlib import Path

from tests.postgres import free_port
from zoo.see import file_server
from zoo.see.replay import viewer_url


def get(url: str, origin: str | None = None) -> tuple[int, bytes, str | None]:
    request = urllib.request.Request(url, headers={"Origin": origin} if origin else {})
    try:
        with urllib.request.urlopen(request, timeout=10) as response:
            return response.status, response.read(), response.headers.get("Access-Control-Allow-Origin")
    except urllib.error.HTTPError as exc:
        return exc.code, b"", exc.headers.get("Access-Control-Allow-Origin")


def test_the_file_server_gives_the_viewer_its_files_and_nothing_else(tmp_path: Path) -> None:
    first, second = tmp_path / "a b.rrd", tmp_path / "c.rrd"
    first.write_bytes(b"first" * 1000)
    second.write_bytes(b"second")
    (tmp_path / "secret.txt").write_text("not served")
    port, viewer = free_port(), free_port()
    server, urls = file_server.serve([first, second], "127.0.0.1", port, viewer)
    try:
        assert urls == [f"http://127.0.0.1:{port}/0/a%20b.rrd", f"http://127.0.0.1:{port}/1/c.rrd"]
        for name in ("127.0.0.1", "localhost"):  # the page, however the browser names this machine
            assert get(urls[0], f"http://{name}:{viewer}") == (200, first.read_bytes(), f"http://{name}:{viewer}")
        assert get(urls[1])[:2] == (200, b"second")
        # another site open in the same browser may not read them
        assert get(urls[1], "https://example.com")[2] is None
        assert get(urls[1], f"http://127.0.0.1:{viewer + 1}")[2] is None
        for path in ("/", "/2/c.rrd", "/0/secret.txt", "/0/../secret.txt", "/secret.txt"):
            assert get(f"http://127.0.0.1:{port}{path}")[0] == 404, path
    finally:
        server.shutdown()
        server.server_close()


def test_the_viewer_url_names_every_file_quoted() -> None:
    url = viewer_url("127.0.0.1", 9090, ["http://127.0.0.1:9876/0/a.rrd", "http://127.0.0.1:9876/1/b.rrd"])
    assert url == ("http://127.0.0.1:9090/?url=http%3A%2F%2F127.0.0.1%3A9876%2F0%2Fa.rrd"
                   "&url=http%3A%2F%2F127.0.0.1%3A9876%2F1%2Fb.rrd")


def test_bound_to_every_interface_the_viewer_page_of_any_host_name_reads_them(tmp_path: Path) -> None:
    host = "0.0.0.0"
    path = tmp_path / "a.rrd"
    path.write_bytes(b"x")
    port, viewer = free_port(), free_port()
    server, urls = file_server.serve([path], host, port, viewer)
    try:
        local = urls[0].replace(host, "127.0.0.1")
        assert get(local, f"http://server.lan:{viewer}")[2] == f"http://server.lan:{viewer}"
        assert get(local, "http://server.lan:1")[2] is None
    finally:
        server.shutdown()
        server.server_close()
