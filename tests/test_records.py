"""Validation records (``hyperparams/records/``): every record names a shipped config that still
loads, was made from that config as it is now (same hash), and carries its curve; and
``benchmarks/learn.py`` writes a complete record on a tiny budget."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from benchmarks.learn import RECORDS, config_hash
from tests.conftest import ROOT

RECORD_FILES = sorted(RECORDS.glob("*.yml"))


@pytest.mark.parametrize("path", RECORD_FILES, ids=[p.stem for p in RECORD_FILES])
def test_each_record_matches_a_shipped_config(path: Path) -> None:
    record = yaml.safe_load(path.read_text())
    _, digest = config_hash(record["task"], record["algo"])  # raises if the config is gone or invalid
    assert record["config_sha"] == digest, f"{path.name} is stale: rerun {record['command']}"
    assert (path.parent / f"{path.stem}.csv").is_file() and (path.parent / f"{path.stem}.png").is_file()
    assert len(record["fresh_evaluation"]["return"]["per_seed"]) == len(record["seeds"])


def test_bench_learn_writes_a_complete_record(tmp_path: Path) -> None:
    env = {**os.environ, "RECORDS_DIR": str(tmp_path / "records")}
    result = subprocess.run([sys.executable, "-m", "benchmarks.learn", "cartpole", "ppo", "--seeds", "2",
                             "--steps", "1024", "--episodes", "2", "--runs-dir", str(tmp_path / "runs")],
                            cwd=ROOT, env=env, capture_output=True, text=True, timeout=600, check=False)
    assert result.returncode == 0, result.stderr[-2000:]
    record = yaml.safe_load((tmp_path / "records" / "cartpole.ppo.yml").read_text())
    assert record["seeds"] == [0, 1] and record["budget_steps"] == 1024 and record["full_budget"] is False
    assert set(record["fresh_evaluation"]["return"]) == {"mean", "std", "min", "max", "per_seed"}
    assert record["config_sha"] == config_hash("cartpole", "ppo")[1]
    with (tmp_path / "records" / "cartpole.ppo.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert {r["seed"] for r in rows} == {"0", "1"} and "mean_return" in rows[0]
    assert (tmp_path / "records" / "cartpole.ppo.png").read_bytes()[:4] == b"\x89PNG"
