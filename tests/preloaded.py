"""``python -m zoo.cli ARGS`` in a process forked from a server that has already imported torch, SB3,
Gymnasium and the zoo: the standard library's forkserver with preloaded modules
(``multiprocessing.set_forkserver_preload``). Each call is still its own process, with its own exit
code, stdout and stderr, started as the CLI's ``__main__``; what it saves is the ~3 CPU-seconds of
imports a fresh interpreter pays, the largest single cost of a suite that calls the CLI some 250 times.

A module that reads the environment or the working folder at import time would see the server's, so
the server is used only for calls whose environment and folder are exactly those it started with;
any other call (an ``env=`` override, another ``cwd``) runs a fresh interpreter. The server starts
the first time it is used, so it holds the environment the test process had before any test
changed it; where something else had started the forkserver first, nothing is known of its
environment and every call runs a fresh interpreter."""

from __future__ import annotations

import atexit
import multiprocessing
import os
import runpy
import subprocess
import sys
import tempfile
import threading
import traceback
from multiprocessing import forkserver
from pathlib import Path
from typing import Any

# what the CLI's commands import (not zoo.cli itself, which each call runs as __main__; and only
# modules that start no thread when imported: JAX, whose backend may, is left to each call)
PRELOAD = ["torch", "stable_baselines3", "sb3_contrib", "gymnasium", "mujoco", "tasks", "zoo.train",
           "zoo.learners.sb3", "zoo.deploy.pretrained"]
# variables no preloaded module reads when imported: set per call (pytest's, PYTHONUNBUFFERED), read
# by the zoo only inside functions (ZOO_*), or by JAX, which each call imports itself (JAX_*, XLA_*)
IGNORED = ("PYTHONUNBUFFERED", "PYTEST_CURRENT_TEST", "ZOO_", "JAX_", "XLA_")
_STARTED: dict[str, str] | None = None  # the environment the server started with; {}: not ours
_LOCK = threading.Lock()  # tests call the CLI from threads too


def _server_environment() -> dict[str, str] | None:
    """The environment of the server this module started, or None where it cannot be used."""
    global _STARTED
    with _LOCK:
        if _STARTED is None:
            if getattr(forkserver._forkserver, "_forkserver_pid", None) is not None:
                _STARTED = {}  # started by someone else, with an environment we do not know
            else:
                multiprocessing.set_forkserver_preload(PRELOAD)
                forkserver.ensure_running()
                _STARTED = dict(os.environ)
        return _STARTED or None


def _main(argv: list[str], cwd: str, env: dict[str, str], out: str, err: str) -> None:
    """In the forked process: the call's folder, environment and output files, then the CLI as
    ``python -m zoo.cli`` runs it; atexit functions run as at a normal interpreter exit."""
    os.chdir(cwd)
    os.environ.clear()
    os.environ.update(env)
    for fd, path in ((1, out), (2, err)):
        os.dup2(os.open(path, os.O_WRONLY | os.O_TRUNC), fd)
    sys.stdout.reconfigure(line_buffering=True)
    sys.stderr.reconfigure(line_buffering=True)
    sys.argv = ["zoo.cli", *argv]
    code: Any = 0
    try:
        runpy.run_module("zoo.cli", run_name="__main__", alter_sys=True)
    except SystemExit as e:
        code = e.code
    except BaseException:  # what the interpreter does with an uncaught exception
        traceback.print_exc()
        code = 1
    finally:
        atexit._run_exitfuncs()
    raise SystemExit(code)


def _relevant(env: dict[str, str]) -> dict[str, str]:
    return {k: v for k, v in env.items() if not k.startswith(IGNORED)}


def run(cmd: list[str], args: tuple[str, ...], cwd: Path, env: dict[str, str], timeout: float,
        root: Path) -> subprocess.CompletedProcess:
    """``subprocess.run(cmd + args, cwd, env, capture_output, text, timeout)``, forked from the
    preloaded server where that gives the same process."""
    known = _server_environment() if Path(cwd) == root else None
    if known is None or _relevant(env) != _relevant(known):
        return subprocess.run([*cmd, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    with tempfile.TemporaryDirectory(prefix="zoo-call-") as d:
        out, err = Path(d, "stdout"), Path(d, "stderr")
        out.touch()
        err.touch()
        process = multiprocessing.get_context("forkserver").Process(
            target=_main, args=(list(args), str(cwd), env, str(out), str(err)))
        process.start()
        process.join(timeout)
        if process.exitcode is None:
            process.kill()
            process.join()
            raise subprocess.TimeoutExpired([*cmd, *args], timeout, out.read_text(), err.read_text())
        return subprocess.CompletedProcess([*cmd, *args], process.exitcode, out.read_text(), err.read_text())
