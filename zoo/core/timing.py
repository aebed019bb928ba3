"""Where a run's wall-clock goes: seconds per phase, written beside the status in ``status.yml``,
with how much of the machine other processes used meanwhile (a wall-clock means "alone" only when
they used next to none of it) and how fast one of its cores multiplied matrices while it trained
(machines of one kind have differed by 2x from one day to the next, so a wall-clock is read beside
the speed of the machine that made it).

A command-line run's start-up counts from its process's creation (``process_started``: the
interpreter, imports, env and model construction), whatever imported this module when; a second run
in the same process (a tuning trial) counts its start-up from its own ``train`` call.
"""

from __future__ import annotations

import contextlib
import functools
import os
import statistics
import time
from collections import defaultdict
from collections.abc import Callable, Iterator

import psutil  # maintained, cross-platform CPU counters (Linux /proc/stat, macOS, Windows)

# the phases ``Phases`` knows, in the order status.yml lists them; training is what is left
PHASES = ("start_up", "training", "evaluation", "checkpoints", "model_saves", "tensorboard")


def process_started() -> float:
    """When this process was created, on the ``time.monotonic`` clock: a command's start-up
    counts from there (the interpreter and every import included), with no clock set at import."""
    return time.monotonic() - (time.time() - psutil.Process().create_time())


# a run counts as having had the machine to itself when other processes kept, on average, less
# than this many CPUs busy (an idle desktop or a shell: a few hundredths)
ALONE_BELOW_CPUS = 0.25


def alone(others_busy_cpus: float | None) -> bool | None:
    """Whether a run whose other processes kept ``others_busy_cpus`` busy had the machine to itself;
    None when it was not measured (runs made before runs measured it)."""
    return None if others_busy_cpus is None else others_busy_cpus < ALONE_BELOW_CPUS


def _machine_busy_s() -> float:
    """CPU-seconds every process on the machine has been busy since boot (idle and I/O wait excluded;
    Linux counts guest time inside user time, so it is left out once)."""
    t = psutil.cpu_times()
    fields = t._asdict()
    for skip in ("idle", "iowait", "guest", "guest_nice"):
        fields.pop(skip, None)
    return sum(fields.values())


def _own_busy_s() -> float:
    """CPU-seconds of this process and its children: living ones (subprocess envs) and reaped ones."""
    me = psutil.Process()
    with me.oneshot():
        t = me.cpu_times()
        own = t.user + t.system + t.children_user + t.children_system
    for child in me.children(recursive=True):
        with contextlib.suppress(psutil.Error):  # a child may end between the listing and the read
            c = child.cpu_times()
            own += c.user + c.system
    return own


# the core-speed probe: a float32 matmul of this size on one thread (tens of milliseconds a call), at
# most once per PROBE_EVERY_S of a run, so runs of a few minutes never pay for it
PROBE_SIZE = 1024
PROBE_EVERY_S = 300.0


def fastest_call_s(call: Callable[[], object], seconds: float) -> float:
    """Seconds per call of ``call``: the fastest of 5 rounds of repeated calls, ``seconds`` in all
    (one warm-up call first, outside the timing)."""
    call()
    best = float("inf")
    for _ in range(5):
        calls, start = 0, time.perf_counter()
        while (elapsed := time.perf_counter() - start) < seconds / 5 or calls < 1:
            call()
            calls += 1
        best = min(best, elapsed / calls)
    return best


def core_gflops(seconds: float = 0.2) -> float:
    """GFLOP/s of one core: a ``PROBE_SIZE``-square float32 matmul in torch on one thread (the
    process's thread count is restored after)."""
    import torch  # already imported by every learner that trains long enough to be probed

    threads, n = torch.get_num_threads(), PROBE_SIZE
    # its own generator: drawing from torch's global one would change the run's next actions, and
    # so its learning, depending on when the clock called for a probe
    rng = torch.Generator().manual_seed(0)
    a, b = torch.randn(n, n, generator=rng), torch.randn(n, n, generator=rng)
    torch.set_num_threads(1)
    try:
        return 2 * n**3 / fastest_call_s(lambda: torch.mm(a, b), seconds) / 1e9
    finally:
        torch.set_num_threads(threads)


@functools.cache  # the CPU does not change under a running process: /proc/cpuinfo is read once
def cpu_model() -> str:
    """The CPU a run trained on, as Linux names it: "AMD EPYC (family 25, model 1; avx2)". The widest
    vector unit is named because it sets a matmul's speed: machines of one kind here came with and
    without AVX-512, and their cores differed by 2x. Other systems: ``platform.processor()``."""
    import platform
    from pathlib import Path

    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or "unknown"
    fields = (line.split(":", 1) for line in text.split("\n\n")[0].splitlines() if ":" in line)
    info = {key.strip(): value.strip() for key, value in fields}  # the first CPU's entry
    flags = set(info.get("flags", "").split())
    vector = "avx512f" if "avx512f" in flags else "avx2" if "avx2" in flags else "no avx2"
    return (f"{info.get('model name', 'unknown')} (family {info.get('cpu family', '?')}, "
            f"model {info.get('model', '?')}; {vector})")


class MachineShare:
    """How many CPUs, on average, processes other than this one (and its children) kept busy since
    it was made: 0 when the run had the machine to itself, about 1 beside another one-core job."""

    def __init__(self) -> None:
        self.start = (time.monotonic(), _machine_busy_s(), _own_busy_s())
        self.core_readings: list[float] = []
        self.last_probe = self.start[0]

    def probe(self) -> None:
        """Read the core speed (``core_gflops``) if ``PROBE_EVERY_S`` have passed since the last
        reading (or the start); called between learning steps, so the run's own work is paused."""
        if time.monotonic() - self.last_probe >= PROBE_EVERY_S:
            self.core_readings.append(core_gflops())
            self.last_probe = time.monotonic()

    def others_busy_cpus(self) -> float:
        wall, machine, own = (now - then for now, then in
                              zip((time.monotonic(), _machine_busy_s(), _own_busy_s()), self.start, strict=True))
        return round(max(0.0, (machine - own) / wall), 2) if wall > 0 else 0.0

    def summary(self) -> dict[str, float | int | bool | str | None]:
        """``core_gflops``: the median core-speed reading, None when the run was too short for one."""
        others, readings = self.others_busy_cpus(), self.core_readings
        core = round(statistics.median_high(readings), 1) if readings else None
        return {"cpus": os.cpu_count() or 1, "others_busy_cpus": others, "alone": alone(others),
                "core_gflops": core, "cpu": cpu_model()}


class Phases:
    """Seconds spent in named phases of one run; ``seconds()`` adds training (the rest of the
    learning loop: env steps and gradient updates) and the total."""

    def __init__(self, started: float) -> None:
        self.started = started
        self.spent: defaultdict[str, float] = defaultdict(float)
        self.loop_start: float | None = None
        self.loop_seconds: float | None = None  # the learning loop less the phases timed inside it
        self.share = MachineShare()

    @contextlib.contextmanager
    def __call__(self, phase: str) -> Iterator[None]:
        start = time.monotonic()
        try:
            yield
        finally:
            self.spent[phase] += time.monotonic() - start

    def loop_started(self) -> None:
        self.loop_start = time.monotonic()
        self.spent["start_up"] = self.loop_start - self.started

    def loop_ended(self) -> None:
        if self.loop_start is not None:
            inside = sum(v for k, v in self.spent.items() if k != "start_up")
            self.loop_seconds = max(0.0, time.monotonic() - self.loop_start - inside)

    def seconds(self) -> dict[str, float]:
        """Every phase in seconds (rounded to ms) and the total so far."""
        out = {**self.spent, "total": time.monotonic() - self.started}
        if self.loop_seconds is not None:
            out["training"] = self.loop_seconds
        return {k: round(out[k], 3) for k in (*PHASES, "total") if k in out}
