"""The import graph: no circle, tasks below zoo, and behaviour chosen by registry entries."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import grimp
from grimp import Layer

from tests.conftest import ROOT

# zoo's packages from the top down (docs/architecture.md says why each sits where it does): a
# module imports only from its own layer's package or from those below it, never from one above,
# not even inside a function; search, see, deploy and campaign are siblings that do not import each other
LAYERS = ["cli", "api", Layer("search", "see", "deploy", "campaign"), Layer("train", "convert"), "learners",
          Layer("runs", "demos"), "config",
          "core"]


def _graph() -> grimp.ImportGraph:
    return grimp.build_graph("zoo", "tasks", "benchmarks")


def test_zoo_keeps_its_layers() -> None:
    illegal = _graph().find_illegal_dependencies_for_layers(layers=LAYERS, containers={"zoo"})
    assert not illegal, "; ".join(f"{d.importer} imports {d.imported} ({', '.join(sorted(h for r in d.routes for h in r.heads))})"
                                  for d in illegal)


def test_no_import_circle_inside_any_package_and_tasks_know_nothing_of_the_application() -> None:
    graph = _graph()
    packages = sorted(m for m in graph.modules if m.split(".")[0] in ("zoo", "tasks", "benchmarks")
                      and graph.find_children(m))
    # grimp's own answer: the imports to remove to make each package's children acyclic (none)
    breakers = {p: graph.nominate_cycle_breakers(p) for p in packages}
    assert {p: b for p, b in breakers.items() if b} == {}
    for module in (m for m in graph.modules if m.startswith("tasks")):
        assert not {m for m in graph.find_modules_directly_imported_by(module) if m.startswith("zoo")}, module


def test_zoo_uses_only_the_public_task_api() -> None:
    """zoo imports from ``tasks`` and its public modules, never a ``tasks._private`` one."""
    graph = _graph()
    private = {(m, i) for m in graph.modules if m.startswith("zoo")
               for i in graph.find_modules_directly_imported_by(m) if i.startswith("tasks._")}
    assert not private, sorted(private)


def test_the_top_level_is_a_dozen_names() -> None:
    """A new engineer reads the architecture from the folder tree: a few modules at the top of
    zoo/, the rest in the packages the layers name."""
    top = sorted(p.stem if p.is_file() else p.name for p in (ROOT / "zoo").iterdir()
                 if (p.suffix == ".py" and p.stem != "__init__") or (p / "__init__.py").is_file())
    assert len(top) <= 13, top  # "about a dozen": the layers' packages and api, train and convert
    packages = {p.name for p in (ROOT / "zoo").iterdir() if (p / "__init__.py").is_file()}
    named = {name for layer in LAYERS for name in (layer.module_tails if isinstance(layer, Layer) else [layer])}
    assert packages <= named, packages - named


def test_no_module_keeps_its_own_list_of_algorithm_names() -> None:
    """Kinds and capabilities come from ``zoo.config.algos``' entries; a quoted algorithm name outside
    the registry, the search spaces and the config files is a list kept elsewhere."""
    names = ('"q-learning"', '"value-iteration"', '"sarsa-lambda"', '"crossq"', '"qrdqn"')
    for path in sorted((ROOT / "zoo").rglob("*.py")):
        if path.name in ("algos.py",):
            continue
        text = path.read_text()
        assert not [n for n in names if n in text], Path(path).relative_to(ROOT)


def test_ruff_is_clean() -> None:
    """The rule set of pyproject.toml over everything the package and its tests hold (make lint)."""
    result = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "zoo", "tasks", "tests", "benchmarks",
                             "scripts", "examples"], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout[-3000:]
