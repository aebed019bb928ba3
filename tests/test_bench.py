"""The benchmarks run on a tiny budget and write their CSVs with the expected columns (the figures
themselves are measured with ``make bench`` and reported in README.md, not asserted here)."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT


def bench(module: str, *args: str, results: Path, timeout: float = 900) -> subprocess.CompletedProcess:
    env = {**os.environ, "BENCH_RESULTS": str(results), "PYTHONUNBUFFERED": "1"}
    result = subprocess.run([sys.executable, "-m", f"benchmarks.{module}", *args], cwd=ROOT, env=env,
                            capture_output=True, text=True, timeout=timeout, check=False)
    assert result.returncode == 0, result.stderr[-3000:]
    return result


def rows(path: Path) -> list[dict]:
    with path.open() as fh:
        return list(csv.DictReader(fh))


def test_time_to_solve_against_rl_zoo_and_plain_sb3(tmp_path: Path) -> None:
    # builds RL Zoo's own virtual environment on first use (~/.cache/robot-zoo/venvs/rlzoo-2.9.0)
    bench("versus", "--tasks", "cartpole", "--seeds", "1", "--max-steps", "1000", "--out", "tiny",
          results=tmp_path)
    found = rows(tmp_path / "tiny.csv")
    assert [r["system"] for r in found] == ["suite", "rlzoo", "plain"]
    assert set(found[0]) >= {"task", "system", "seed", "threshold", "solved", "seconds", "steps"}
    assert all(int(r["steps"]) >= 1000 and float(r["seconds"]) > 0 for r in found)  # each reached an evaluation
    summary = rows(tmp_path / "tiny_summary.csv")
    assert set(summary[0]) >= {"median_s", "min_s", "max_s", "ratio_vs_rlzoo", "ratio_vs_plain"}
    assert "| cartpole | return ≥ 500 | rlzoo |" in (tmp_path / "tiny.md").read_text()


def test_update_rate_and_machinery(tmp_path: Path) -> None:
    bench("update_rate", "--steps", "64", "--envs", "half-cheetah", "--variants", "sb3-default", "sbx",
          "--peak-seconds", "0.05", "--peaks", "torch-2-threads", "jax", results=tmp_path)
    rates = rows(tmp_path / "update_rate.csv")
    assert [r["variant"] for r in rates] == ["sb3-default", "sbx"]
    assert all(float(r["updates_per_s"]) > 0 for r in rates) and rates[0]["vs_sb3_default"] == "1.0"
    # one SB3 update of 256x256 SAC on HalfCheetah (17 obs, 6 actions), batch 256, counted by hand: the
    # critic loss runs the actor and both target critics forward, both critics forward and backward
    # (about 3x a forward), the actor loss the actor and both critics forward and backward
    batch, hidden = 256, 256
    critic = 2 * batch * ((17 + 6) * hidden + hidden * hidden + hidden)
    actor = 2 * batch * (17 * hidden + hidden * hidden + hidden * 2 * 6)
    assert abs(float(rates[0]["gflop_per_update"]) * 1e9 / (4 * actor + 14 * critic) - 1) < 0.05
    assert 0.5 < float(rates[1]["gflop_per_update"]) / float(rates[0]["gflop_per_update"]) < 1.0  # XLA: fewer grads
    assert all(float(r["of_peak"]) > 0 and float(r["of_layer"]) > 0 for r in rates)
    peaks = rows(tmp_path / "matmul_peak.csv")
    assert {(r["setting"], r["shape"]) for r in peaks} >= {("torch-2-threads", "2048x2048x2048"),
                                                          ("jax", "256x256x256")}
    assert all(float(r["gflops"]) > 0 for r in peaks)
    bench("machinery", "--scale", "0.02", "--repeats", "1", "--tasks", "cartpole", results=tmp_path)
    overheads = rows(tmp_path / "machinery.csv")
    assert {r["machinery"] for r in overheads} >= {"bare", "progress bar", "evaluation (shipped cadence)"}
    assert all(set(r) >= {"task", "wall_s", "overhead_pct"} for r in overheads)


def test_startup(tmp_path: Path) -> None:
    bench("startup", "--repeats", "1", results=tmp_path)
    timings = rows(tmp_path / "startup.csv")
    assert [r["command"] for r in timings] == ["zoo --help", "zoo tasks (cold cache)", "zoo tasks (warm cache)"]
    assert all(float(r["median_s"]) > 0 for r in timings)


def test_joint_reads(tmp_path: Path) -> None:
    bench("joint_reads", "--tasks", "fetch-push", "--rounds", "1", "--seconds", "0.2", results=tmp_path)
    (row,) = rows(tmp_path / "joint_reads.csv")
    assert row["task"] == "fetch-push" and float(row["indexed_steps_per_s"]) > 0
    assert float(row["speedup"]) == pytest.approx(float(row["indexed_steps_per_s"]) / float(row["by_name_steps_per_s"]), rel=0.01)


def test_conv_layout(tmp_path: Path) -> None:
    bench("conv_layout", "--steps", "1024", "--rounds", "1", "--threads", "1", results=tmp_path)
    contiguous, channels_last = rows(tmp_path / "conv_layout.csv")
    assert (contiguous["layout"], channels_last["layout"]) == ("contiguous", "channels-last")
    assert float(contiguous["update_speedup"]) == 1.0
    assert float(channels_last["train_steps_per_s"]) > 0 and float(channels_last["update_ms"]) > 0


def test_a_system_that_never_solves_gives_a_bound_not_a_ratio() -> None:
    from benchmarks import versus

    base = {"task": "fetch-push", "metric": "success", "threshold": 0.5, "seed": 0}
    rows = [{**base, "system": "suite", "solved": True, "seconds": 2200.0, "steps": 300000, "best_eval_seen": 0.5},
            {**base, "system": "rlzoo", "solved": False, "seconds": 3000.0, "steps": 40000, "best_eval_seen": 0.05}]
    suite, rlzoo = versus.summarise(rows)
    assert suite["ratio_vs_rlzoo"] == "<0.73" and rlzoo["best_seen"] == 0.05
    table = versus.markdown([suite, rlzoo], "this machine")
    assert "| fetch-push | success ≥ 0.5 | rlzoo | 0/1 | unsolved (unsolved–unsolved) | 40,000 | 0.05 | <0.73 |" in table
    # too slow to reach even its first evaluation: how far SB3's log table got is what it reached
    assert versus.SB3_STEPS.search("|    total_timesteps    | 4400     |").group(1) == "4400"
    rows[1].update(steps=4400, best_eval_seen="")
    table = versus.markdown(versus.summarise(rows), "this machine")
    assert "| rlzoo | 0/1 | unsolved (unsolved–unsolved) | 4,400 | no evaluation | <0.73 |" in table


def test_the_default_job_table_reads_the_suites_phases_and_its_final_line() -> None:
    from benchmarks import default_job

    line = "final: return -12.40 ± 3.10 over 10 episodes, success 0.85 at 5,000 steps"
    found = default_job.FINAL.search(line)
    assert found and (found.group(1), found.group(2)) == ("-12.40", "0.85")
    assert default_job.FINAL.search("final: return 500.00 ± 0.00 over 10 episodes at 70,000 steps").group(2) is None
    phases = dict.fromkeys(default_job.PHASES, 1.0)
    rows = [{"task": "cartpole", "system": "suite", "seed": s, "seconds": t, "steps": 60000, **phases, "exit": 0.5}
            for s, t in ((0, 20.0), (1, 24.0), (2, 22.0))]
    rows += [{"task": "cartpole", "system": "rlzoo", "seed": s, "seconds": t} for s, t in ((0, 40.0), (1, 44.0))]
    (summary,) = default_job.summarise(rows)
    assert summary["suite_median_s"] == 22.0 and summary["rlzoo_median_s"] == 42.0 and summary["ratio"] == 0.52
    assert summary["suite_range_s"] == "20.0-24.0" and summary["suite_steps"] == "60,000"
    assert "| cartpole | 3 | 22.0 (20.0-24.0) | 42.0 (40.0-44.0) | 0.52 | 60,000 | 1.0, 1.0, 1.0, 2.0, 1.0, 0.5 |" \
        in default_job.markdown([summary], "this machine")


def test_the_default_job_can_give_both_systems_one_shorter_budget(tmp_path: Path) -> None:
    from benchmarks import default_job
    from zoo.runs import layout

    suite = default_job.command("suite", "half-cheetah", 1, Path("/tmp/x"), steps=100_000)
    rlzoo = default_job.command("rlzoo", "half-cheetah", 1, Path("/tmp/x"), steps=100_000)
    assert suite[-2:] == ["--steps", "100000"] and rlzoo[-2:] == ["-n", "100000"]
    assert "--steps" not in default_job.command("suite", "cartpole", 0, Path("/tmp/x"))
    assert "-n" not in default_job.command("rlzoo", "cartpole", 0, Path("/tmp/x"))
    phases = dict.fromkeys(default_job.PHASES, 1.0)
    made = [{"task": "half-cheetah", "budget": 100_000, "system": "suite", "seed": 0, "seconds": 600.0,
             "steps": 100_000, **phases, "exit": 0.5},
            {"task": "half-cheetah", "budget": 100_000, "system": "rlzoo", "seed": 0, "seconds": 1000.0},
            {"task": "cartpole", "system": "suite", "seed": 0, "seconds": 20.0, "steps": 60_000, **phases, "exit": 0.5}]
    short, whole = default_job.summarise(made)
    assert (short["budget"], short["ratio"], whole["budget"], whole["ratio"]) == (100_000, 0.6, "default", "")
    table = default_job.markdown([short, whole], "this machine")
    assert "| half-cheetah (100,000 steps each) | 1 | 600.0" in table and "| cartpole | 1 | 20.0" in table
    # --combine: a CSV from before --steps (no budget column) merges with one that has it
    old = default_job._typed({"task": "cartpole", "system": "rlzoo", "seed": "0", "seconds": "30.0"})
    new = default_job._typed({"task": "half-cheetah", "budget": "100000", "system": "rlzoo", "seed": "0",
                              "seconds": "1000.0"})
    assert (old["budget"], new["budget"]) == ("default", 100_000)
    layout.write_csv(tmp_path / "merged.csv", [old, new])
    assert [r["budget"] for r in rows(tmp_path / "merged.csv")] == ["default", "100000"]


def test_fault_injection_kills_where_it_says_and_the_resume_loses_nothing(tmp_path: Path) -> None:
    """One point of ``make bench-faults`` (the whole matrix takes minutes): SIGKILL between a
    checkpoint's rename and its ``latest`` pointer, then resume to the end."""
    from benchmarks import faults

    row = faults.run_point(faults.BY_NAME["checkpoint-latest"], tmp_path)
    assert row["killed"] and faults.ok(row), row
    assert row["resumed_from"] == 3 * faults.EVERY  # the renamed checkpoint counts, whatever latest says


def test_loop_against_the_simulator(tmp_path: Path) -> None:
    bench("loop", "--task", "fetch-reach", "--steps", "400", "--rounds", "1", "--variants", "dummy", "overlap",
          "--set", "n_envs=2", "--set", "learning_starts=100", "--sim-seconds", "0.3", results=tmp_path)
    found = rows(tmp_path / "loop.csv")
    assert [r["variant"] for r in found][-2:] == ["dummy", "overlap"]
    assert found[0]["variant"].startswith("simulator, 1 core") and float(found[0]["env_steps_per_s"]) > 0
    assert all(int(r["steps"]) == 400 and float(r["env_steps_per_s"]) > 0 for r in found[-2:])


def test_record_curves_draw_each_records_seeds_side_by_side(tmp_path: Path) -> None:
    from benchmarks import record_curves

    for name, figure in record_curves.FIGURES.items():
        seeds = sum(len(record_curves.curves(figure.curve(label, task)))
                    for task in figure.tasks for label in figure.sources)
        out = tmp_path / f"{name}.png"
        assert record_curves.draw(figure, out) == seeds > 0
        assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
