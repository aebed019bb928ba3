"""The import graph: no circle, tasks below zoo, and behaviour chosen by registry entries."""

from __future__ import annotations

from pathlib import Path

import grimp

from tests.conftest import ROOT


def _cycles(graph: grimp.ImportGraph, modules: set[str]) -> list[list[str]]:
    """Strongly connected groups of more than one module (Tarjan), imports inside functions included."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    groups: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph.find_modules_directly_imported_by(v) & modules:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    for module in sorted(modules):
        if module not in index:
            visit(module)
    return groups


def test_no_import_circle_and_tasks_know_nothing_of_the_application() -> None:
    graph = grimp.build_graph("zoo", "tasks", "benchmarks")
    ours = {m for m in graph.modules if m.split(".")[0] in ("zoo", "tasks", "benchmarks")}
    assert _cycles(graph, ours) == []
    for module in (m for m in ours if m.startswith("tasks")):
        assert not {m for m in graph.find_modules_directly_imported_by(module) if m.startswith("zoo")}, module
    # the learners do not reach back up to the module that dispatches to them
    for module in ("zoo.learners.sb3", "zoo.learners.tabular", "zoo.runs", "zoo.config", "zoo.schema"):
        assert not graph.chain_exists(importer=module, imported="zoo.train"), module


def test_no_module_keeps_its_own_list_of_algorithm_names() -> None:
    """Kinds and capabilities come from ``zoo.algos``' entries; a quoted algorithm name outside
    the registry, the search spaces and the config files is a list kept elsewhere."""
    names = ('"q-learning"', '"value-iteration"', '"sarsa-lambda"', '"crossq"', '"qrdqn"')
    for path in sorted((ROOT / "zoo").rglob("*.py")):
        if path.name in ("algos.py",):
            continue
        text = path.read_text()
        assert not [n for n in names if n in text], Path(path).relative_to(ROOT)
