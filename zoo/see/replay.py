"""``zoo replay``: open recordings in the Rerun viewer: native where there is a display, else the
web viewer, with the recordings served beside it (``zoo.see.file_server``), on 127.0.0.1 only,
until Ctrl-C, SIGTERM or SIGHUP stops it and every child process with it. A viewer whose
``zoo replay`` was killed outright (SIGKILL) exits by itself, and the file server with it."""

from __future__ import annotations

import os
import signal
import subprocess
import warnings
from pathlib import Path
from urllib.parse import quote

from zoo.core.errors import ZooError
from zoo.core.lifetime import die_with
from zoo.core.network import exposed, port_free
from zoo.runs import layout
from zoo.see import file_server
from zoo.see.rrd import rerun_binary

# WebGPU under a software rasteriser (SwiftShader, headless Chromium) crashes the viewer
# ("createBuffer failed ... too large"); its WebGL renderer draws every panel there
SOFTWARE_RENDERER = "&renderer=webgl"


def check_rrd(path: Path) -> None:
    """A readable, complete ``.rrd`` file, or a ZooError naming what is wrong with it."""
    if not path.is_file():
        raise ZooError(f"recording {str(path)!r} does not exist")
    import rerun.chunk

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a file without its footer was cut short
            reader = rerun.chunk.RrdReader(str(path))
            if not reader.recordings():
                raise ValueError("it holds no recording")
    except Warning:
        raise ZooError(f"{path} is cut short (no footer: the recording did not finish); record it "
                       f"again with zoo record") from None
    except (RuntimeError, ValueError) as exc:
        reason = str(exc).split(": ")[-1] if str(exc) else type(exc).__name__
        raise ZooError(f"{path} is not a complete Rerun recording ({reason}); record it again "
                       f"with zoo record") from None


def recordings_of(run: Path) -> list[Path]:
    """Every recording in a run folder's ``rollouts/``, oldest first."""
    layout.load_run(run)
    files = sorted((run / "rollouts").glob("*.rrd"), key=lambda p: p.stat().st_mtime)
    if not files:
        raise ZooError(f"{run} has no recordings; make one with: zoo record {run}")
    return files


def has_display() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def viewer_command(sources: list[str], web: bool, host: str, port: int, data_port: int) -> list[str]:
    """The native viewer opens the files itself (its data server on ``data_port``: ``--bind`` keeps
    that on ``host`` too, not every interface); the web viewer is given the files' URLs
    (``zoo.see.file_server``) and rerun hosts the viewer alone, on ``port``."""
    if web:
        return [*rerun_binary(), *sources, "--bind", host, "--web-viewer", "--web-viewer-port", str(port)]
    return [*rerun_binary(), *sources, "--bind", host, "--port", str(data_port)]


def viewer_url(host: str, port: int, urls: list[str]) -> str:
    return f"http://{file_server.url_host(host)}:{port}/?" + "&".join(f"url={quote(url, safe='')}" for url in urls)


def replay(files: list[Path], web: bool | None = None, host: str = "127.0.0.1", port: int = 9090,
           data_port: int = 9876) -> int:
    """Open ``files`` in a viewer and wait; on Ctrl-C stop the viewer's whole process group."""
    for path in files:
        check_rrd(path)
    web = (not has_display()) if web is None else web
    exposed(host, "the Rerun viewer")
    sources, server = [str(path) for path in files], None
    if web:
        for p in (port, data_port):
            if not port_free(host, p):
                raise ZooError(f"port {p} on {host} is in use; pick others with --port/--data-port")
        server, sources = file_server.serve(files, host, data_port, port)
        url = viewer_url(host, port, sources)
        print(f"Rerun web viewer: {url}", flush=True)
        print(f"in a browser without a GPU (software rendering): {url}{SOFTWARE_RENDERER}", flush=True)
        if host == "127.0.0.1":
            print(f"from a laptop: ssh -L {port}:127.0.0.1:{port} -L {data_port}:127.0.0.1:{data_port} "
                  f"<this server>, then open the same URL; Ctrl-C stops it", flush=True)
    parent = os.getpid()
    # its own session, so that stop() can end the viewer's whole process group
    proc = subprocess.Popen(viewer_command(sources, web, host, port, data_port), start_new_session=True,
                            preexec_fn=lambda: die_with(parent))
    # SIGTERM (timeout, a service manager) and SIGHUP (a closed ssh session) stop like Ctrl-C
    previous = {sig: signal.signal(sig, signal.default_int_handler) for sig in (signal.SIGTERM, signal.SIGHUP)}
    try:
        return proc.wait()
    except KeyboardInterrupt:
        return 0
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
        stop(proc)
        if server is not None:
            server.shutdown()
            server.server_close()


def stop(proc: subprocess.Popen) -> None:
    """SIGTERM the viewer's process group, then SIGKILL whatever is left after 10 s."""
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass
