"""The documentation's commands exist and the short ones run; the generated pages are current; the
README stays a front door; the API page's example runs."""

from __future__ import annotations

import argparse
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from benchmarks import docs_pages
from tests.conftest import ROOT, run_zoo
from zoo import api
from zoo.cli import build_parser

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
FENCE = re.compile(r"```(?:bash|sh|console)?\n(.*?)```", re.S)
INLINE = re.compile(r"`((?:zoo|make) [^`\n]+)`")
# run as the docs show them, each well under a minute (longer ones are covered by their own tests)
SHORT = ("zoo tasks", "zoo policies", "zoo eval --pretrained fetch-reach --episodes 20", "zoo show --pretrained cartpole")


def _commands() -> list[tuple[str, list[str]]]:
    """(page, words) of every `zoo ...` and `make ...` the pages show, in code blocks or inline; quotes
    as the shell reads them, optional parts' brackets dropped. The generated CLI reference is the
    parser itself, and lines such as `zoo train: error: ...` are messages, not commands."""
    found = []
    for page in PAGES:
        if "reference" in page.parts:
            continue
        text = page.read_text()
        blocks = [line for block in FENCE.findall(text) for line in block.splitlines()]
        for line in blocks + INLINE.findall(text):
            line = line.split(" #")[0].strip().rstrip("\\").replace("[", "").replace("]", "")
            for part in re.split(r"\s*(?:&&|;|\|)\s*", line):
                try:
                    words = shlex.split(part)
                except ValueError:
                    words = part.split()
                while words and re.fullmatch(r"[A-Z_]+=.*", words[0]):  # VAR=value before the command
                    words.pop(0)
                if len(words) > 1 and words[0] in ("zoo", "make") and not words[1].endswith(":"):
                    found.append((str(page.relative_to(ROOT)), words))
    return found


def _subcommands() -> dict[str, argparse.ArgumentParser]:
    return docs_pages._subparsers(build_parser())


def _flags(parser: argparse.ArgumentParser) -> set[str]:
    return {flag for action in parser._actions for flag in action.option_strings}


def _make_variables() -> set[str]:
    return set(re.findall(r"\$\(([A-Z_]+)\)", (ROOT / "Makefile").read_text()))


def _make_targets() -> set[str]:
    text = (ROOT / "Makefile").read_text()
    return set(re.findall(r"^([a-z][\w-]*):", text, re.M))


def test_docs_show_many_commands() -> None:
    commands = _commands()
    assert len([w for _, w in commands if w[0] == "zoo"]) > 50
    assert len([w for _, w in commands if w[0] == "make"]) > 10


def _placeholder(word: str) -> bool:
    return "<" in word or word in ("...", "…") or word.isupper()


def test_every_zoo_flag_and_make_target_the_docs_use_exists() -> None:
    subs, targets, variables = _subcommands(), _make_targets(), _make_variables()
    wrong = []
    for page, words in _commands():
        command = " ".join(words)
        if words[0] == "zoo":
            if words[1].startswith("-"):
                if words[1] not in ("--version", "--help", "-h"):
                    wrong.append((page, command, words[1]))
                continue
            if _placeholder(words[1]):
                continue
            sub, rest = subs.get(words[1]), words[2:]
            if rest and f"{words[1]} {rest[0]}" in subs:  # a nested subcommand: zoo campaign run
                sub, rest = subs[f"{words[1]} {rest[0]}"], rest[1:]
            if sub is None:
                wrong.append((page, command, words[1]))
                continue
            known = _flags(sub) | {"--help", "-h"}
            wrong += [(page, command, w.split("=")[0]) for w in rest
                      if w.startswith("--") and w.split("=")[0] not in known]
        else:
            names = [w for w in words[1:] if not w.startswith("-") and "=" not in w and not _placeholder(w)]
            wrong += [(page, command, w) for w in names[:1] if w not in targets]
            wrong += [(page, command, w.split("=")[0]) for w in words[1:]
                      if re.fullmatch(r"[A-Z_]+=.*", w, re.S) and w.split("=")[0] not in variables]
    assert not wrong, "\n".join(f"{page}: `{command}` uses {what!r}, which does not exist" for page, command, what in wrong)


@pytest.mark.parametrize("command", SHORT)
def test_short_commands_of_the_docs_run(command: str, tmp_path: Path) -> None:
    shown = {" ".join(w) for _, w in _commands()}
    assert command in shown, f"{command!r} is no longer in the docs: update SHORT"
    result = run_zoo(*shlex.split(command)[1:], cwd=tmp_path, timeout=300)
    assert result.returncode == 0, result.stderr


def test_the_checks_catch_a_wrong_flag() -> None:
    """The flag check above is not vacuous: a misspelt flag is not among the parser's."""
    assert "--episodes" in _flags(_subcommands()["eval"])
    assert "--episode" not in _flags(_subcommands()["eval"])
    assert "train" in _make_targets() and "trian" not in _make_targets()
    assert "TASK" in _make_variables() and "TAKS" not in _make_variables()


def test_generated_pages_are_current() -> None:
    assert docs_pages.main([]) == 0, "run: python -m benchmarks.docs_pages --write"
    assert docs_pages.cli_page().count("## zoo ") == len(_subcommands())


def test_readme_is_a_front_door() -> None:
    readme = (ROOT / "README.md").read_text()
    assert len(readme.encode()) <= 15_000
    for heading in ("## Two commands", "## Quickstart", "## Results", "## Documentation"):
        assert heading in readme
    assert "make train TASK=cartpole" in readme and "make test" in readme


def test_the_api_example_runs(tmp_path: Path) -> None:
    example = re.search(r"```python\n(.*?)```", api.__doc__, re.S).group(1)
    result = subprocess.run([sys.executable, "-c", example], cwd=tmp_path, capture_output=True, text=True,
                            timeout=600)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("runs/cartpole/ppo/") and float(lines[0].split()[1]) >= 475, lines
    assert "return" in lines[1]
