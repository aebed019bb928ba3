"""The trained policies shipped with the suite (``policies/<task>.<algo>/``, installed as ``zoo.policies``).

A policy of a shipped variant folder's config (``hyperparams/demos/expert/sac.yml``: training with
demonstrations) ships as ``policies/<task>.<algo>.<variant>/`` (``adroit-hammer.sac.demos-expert``),
named ``TASK/ALGO/VARIANT``; ``TASK`` and ``TASK/ALGO`` name the shipped configs' policy where there is
one, else the variant's.

Each folder is a run folder cut down to what evaluating, recording, filming, exporting and fine-tuning
need, all read as data (``zoo.runs.weights``): ``config.yml``, ``meta.yml``, ``command.txt``, ``status.yml``,
``evaluations.csv``, ``model.zip`` (the full model, critics included: SB3's archive with its weights
as ``.pth`` entries or, for SBX, msgpack), ``vecnormalize.npz`` where the config normalises, and the
deployable ``policy.onnx`` with its ``policy.json``. ``manifest.yml`` says which record the policy
belongs to, its seed and steps, its result on fresh held-out episodes, and the SHA-256 and size of
every file; a file that does not match is refused before anything reads it.

Commands that write next to a run (``zoo record``, ``show``, ``export``, ``video``) work on a verified
working copy under ``runs/pretrained/<task>.<algo>/``, so the installed package is never written to.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
import statistics
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import tasks
from zoo.config import records
from zoo.config.loading import read_yaml
from zoo.core.atomic import atomic_path
from zoo.core.errors import ZooError, nearest
from zoo.runs import layout

POLICIES_DIR = Path(str(resources.files("zoo.policies")))
POLICIES_DIR_ENV = "ZOO_POLICIES_DIR"  # another folder of policies (made by `make ship`) instead of these
MANIFEST = "manifest.yml"
WORKING_COPIES = Path("runs") / "pretrained"
# the fresh episodes a manifest's number is measured on: seeds no record, evaluation or zoo eval uses
# (records: 100,000 + seed; periodic evaluations 10,000 + seed; zoo eval 20,000 + seed)
MANIFEST_SEED = 200_000
CHECK_SEED = 300_000  # and those tests/test_pretrained.py re-evaluates each policy on
# what all the shipped policies together may take (the wheel carries them): 40 MB, made 48 MB for the
# demonstrations recipes' policies (1.3 MB each), 56 MB for the in-hand tasks' (2.5 MB each: TQC's
# critics ship for fine-tuning); PyPI's default limit for one file is 100 MB
BUDGET_BYTES = 56_000_000
FILES = (layout.CONFIG, layout.META, layout.COMMAND, layout.STATUS, layout.EVALUATIONS, layout.MODEL, layout.VECNORMALIZE,
         "policy.onnx", "policy.json")


@dataclass(frozen=True)
class Policy:
    """A shipped policy: its folder and its manifest, as read (not yet verified)."""

    folder: Path
    manifest: dict[str, Any]

    @property
    def variant(self) -> str | None:
        """The shipped variant folder of its config (``demos/expert``), None for ``hyperparams/<algo>.yml``."""
        return self.manifest.get("variant")

    @property
    def name(self) -> str:
        return policy_name(self.manifest["task"], self.manifest["algo"], self.variant)

    @property
    def fresh(self) -> dict[str, Any]:
        return self.manifest["fresh_evaluation"]

    def result(self) -> str:
        fresh = self.fresh
        text = f"return {fresh['mean_return']:.1f} ± {fresh['std_return']:.1f}"
        if fresh.get("success_rate") is not None:
            text = f"success {fresh['success_rate']:.2f}, " + text
        return f"{text} over {fresh['episodes']} episodes"

    def size(self) -> int:
        return sum(f["bytes"] for f in self.manifest["files"].values())


def policy_name(task: str, algo: str, variant: str | None = None) -> str:
    """``TASK/ALGO``, or ``TASK/ALGO/VARIANT`` with the variant folder's ``/`` as ``-`` (``demos-expert``)."""
    return f"{task}/{algo}" + (f"/{variant.replace('/', '-')}" if variant else "")


def folder_name(task: str, algo: str, variant: str | None = None) -> str:
    """The policy's folder under ``policies/``: ``<task>.<algo>`` or ``<task>.<algo>.<variant>``."""
    return policy_name(task, algo, variant).replace("/", ".")


def _manifest(folder: Path) -> dict[str, Any]:
    data = read_yaml(folder / MANIFEST)
    need = {"task", "algo", "seed", "steps", "record", "fresh_evaluation", "files"}
    if not isinstance(data, dict) or not need <= set(data) or not isinstance(data["files"], dict):
        raise ZooError(f"{folder / MANIFEST}: not a policy manifest (needs {', '.join(sorted(need))})")
    return data


def policies_dir() -> Path:
    """``$ZOO_POLICIES_DIR`` where it is set, else the policies installed with the package."""
    if not os.environ.get(POLICIES_DIR_ENV):
        return POLICIES_DIR
    folder = Path(os.environ[POLICIES_DIR_ENV])
    if not folder.is_dir():
        raise ZooError(f"${POLICIES_DIR_ENV}={folder}: no such folder; point it at a folder of policies "
                       f"(<task>.<algo>/manifest.yml ...) or unset it")
    return folder


def available(directory: Path | None = None) -> list[Policy]:
    """Every shipped policy, in the task table's order."""
    directory = directory or policies_dir()
    order = {task.name: i for i, task in enumerate(tasks.all_tasks())}
    found = [Policy(f.parent, _manifest(f.parent)) for f in sorted(directory.glob(f"*/{MANIFEST}"))]
    return sorted(found, key=lambda p: (order.get(p.manifest["task"], len(order)), p.manifest["algo"]))


def find(wanted: str, directory: Path | None = None) -> Policy:
    """``TASK`` (its default algorithm's policy, else its first), ``TASK/ALGO`` or ``TASK/ALGO/VARIANT``;
    a shipped config's policy before a variant's."""
    task, _, rest = wanted.partition("/")
    algo, _, variant = rest.partition("/")
    shipped = available(directory)
    mine = sorted((p for p in shipped if p.manifest["task"] == task), key=lambda p: p.variant is not None)
    if not mine:
        names = sorted({p.manifest["task"] for p in shipped} | {p.name for p in shipped})
        known = f"{task!r} is a task with no trained policy yet" if task in {t.name for t in tasks.all_tasks()} \
            else f"no task {task!r}"
        raise ZooError(f"no trained policy {wanted!r}: {known}{nearest(wanted, names)}; zoo policies lists them")
    if variant:
        for policy in mine:
            if policy.name == wanted.lower():
                return policy
        raise ZooError(f"no trained policy {wanted!r}; {task} has: {', '.join(p.name for p in mine)}")
    if algo:
        for policy in mine:
            if policy.manifest["algo"] == algo.lower():
                return policy
        raise ZooError(f"no trained {algo} policy for {task}; it has: {', '.join(p.name for p in mine)}")
    default = tasks.get(task).default_algo.lower()
    return next((p for p in mine if p.manifest["algo"] == default), mine[0])


def sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def verify(folder: Path, manifest: dict[str, Any]) -> None:
    """Every file the manifest lists, with its size and SHA-256, and nothing else that a loader reads."""
    for name, entry in manifest["files"].items():
        if name not in FILES:
            raise ZooError(f"{folder / MANIFEST}: lists {name!r}, which is not a policy file ({', '.join(FILES)})")
        path = folder / name
        if not path.is_file():
            raise ZooError(f"{path}: missing; the policy is incomplete (reinstall the package or git checkout it)")
        if path.stat().st_size != entry["bytes"] or sha256(path) != entry["sha256"]:
            raise ZooError(f"{path}: does not match its manifest's SHA-256; refusing a changed policy file "
                           f"(reinstall the package or git checkout policies/)")
    extra = {p.name for p in folder.iterdir() if p.is_file()} - set(manifest["files"]) - {MANIFEST, "__init__.py"}
    if extra & set(FILES):
        raise ZooError(f"{folder}: {', '.join(sorted(extra & set(FILES)))} not in its manifest; refusing it")


def working_copy(policy: Policy, root: Path = WORKING_COPIES) -> Path:
    """A verified, writable run folder of ``policy`` under ``root`` (made or refreshed as needed)."""
    verify(policy.folder, policy.manifest)
    run = root / folder_name(policy.manifest["task"], policy.manifest["algo"], policy.variant)
    run.mkdir(parents=True, exist_ok=True)
    for name, entry in policy.manifest["files"].items():
        target = run / name
        if not (target.is_file() and target.stat().st_size == entry["bytes"] and sha256(target) == entry["sha256"]):
            with atomic_path(target) as tmp:
                shutil.copyfile(policy.folder / name, tmp)
    layout.write_text(run / MANIFEST, (policy.folder / MANIFEST).read_text())
    return run


def resolve_run(run: Path | None, pretrained: str | None) -> Path:
    """The run folder a command works on: ``run``, or the working copy of the ``--pretrained`` policy."""
    if (run is None) == (pretrained is None):
        raise ZooError("give a run folder or --pretrained TASK[/ALGO[/VARIANT]] (see zoo policies), not both")
    return run if run is not None else working_copy(find(str(pretrained)))


def noise(manifest: dict[str, Any], episodes: int) -> dict[str, float]:
    """How far a re-evaluation on ``episodes`` other fresh episodes may fall from the manifest's numbers by
    chance alone: three standard errors of the difference of two means, from the manifest's own spread
    (the episode returns' std; for success, the binomial p(1-p) at the manifest's rate, with p kept
    inside [0.05, 0.95] so a 1.00 still allows one failure in a small sample)."""
    fresh = manifest["fresh_evaluation"]
    both = math.sqrt(1 / fresh["episodes"] + 1 / episodes)
    out = {"mean_return": 3 * fresh["std_return"] * both + 1e-6}
    if fresh.get("success_rate") is not None:
        p = min(max(fresh["success_rate"], 0.05), 0.95)
        out["success_rate"] = 3 * math.sqrt(p * (1 - p)) * both
    return out


def median_seed(record: dict[str, Any]) -> int:
    """The seed a shipped policy should come from: the record's median by fresh success (then return),
    the lower of the two middle ones for an even count, so the policy shows what the record claims."""
    fresh = record["fresh_evaluation"]
    successes = (fresh.get("success_rate") or {}).get("per_seed") or [0.0] * len(record["seeds"])
    ranked = sorted(zip(successes, fresh["return"]["per_seed"], record["seeds"], strict=True))
    return int(ranked[(len(ranked) - 1) // 2][2])


def describe_record(task: str, algo: str, variant: str | None = None) -> str:
    record = records.read(task, algo, records.RECORDS_DIR / (variant or ""))
    if record is None:
        return "no record"
    fresh = record["fresh_evaluation"]
    key = "success_rate" if "success_rate" in fresh else "return"
    seeds = len(record["seeds"])
    return f"record {key.replace('_rate', '')} {statistics.fmean(fresh[key]['per_seed']):.2f} over " \
           f"{seeds} seed{'' if seeds == 1 else 's'}"


def shows_learning(record: dict[str, Any]) -> bool:
    """A record whose seeds learned: some success where the task has a success signal (adroit-hammer
    and adroit-relocate at 0 ship nothing); return-only records are all read against published
    numbers, so each of them shows learning."""
    success = (record["fresh_evaluation"].get("success_rate") or {}).get("per_seed")
    return not success or max(success) > 0


def wanted() -> list[tuple[str, str, str | None]]:
    """(task, algo, variant) of every validated deep config whose record shows learning, the shipped
    configs' and the shipped variant folders' (``records.folders``): what should ship."""
    from zoo.config.algos import ALGOS

    out = []
    for directory in records.folders():
        for path in sorted(directory.glob("*.yml")):
            task, _, algo = path.stem.rpartition(".")
            if algo in ALGOS and not ALGOS[algo].tabular:
                record = records.read(task, algo, directory)
                if record is not None and shows_learning(record):
                    out.append((task, algo, records.variant(directory)))
    return out


def missing(directory: Path | None = None) -> list[str]:
    """The names (``task/algo[/variant]``) of the configs that should ship a policy and do not yet."""
    shipped = {(p.manifest["task"], p.manifest["algo"], p.variant) for p in available(directory)}
    return [policy_name(*key) for key in wanted() if key not in shipped]

