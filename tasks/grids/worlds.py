"""The grid worlds of the course notes (``shared/seeds``), built as tabular MDPs.

A board is a list of strings; each letter is a cell kind with its reward on entering, whether
it ends the episode, and whether it pays only on the first visit (then the state records which
such cells were visited, so the problem stays Markov). Moving into a wall (``#``) or off the
board leaves the agent where it is, and staying put pays no cell reward.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from tasks.grids.mdp import MDP, MOVES, check


@dataclass(frozen=True)
class Cell:
    reward: float = 0.0
    terminal: bool = False
    once: bool = False  # pays on the first visit only
    term: str | None = None  # reported as a named reward term (1 on entering), not in R


def build(board: list[str], kinds: dict[str, Cell], step: float, gamma: float, max_steps: int,
          actions: tuple[str, ...] = ("up", "right", "down", "left")) -> MDP:
    cells = [(r, c) for r, row in enumerate(board) for c, ch in enumerate(row) if ch != "#"]
    walls = tuple((r, c) for r, row in enumerate(board) for c, ch in enumerate(row) if ch == "#")
    kind = {(r, c): board[r][c] for r, c in cells}
    once_cells = [rc for rc in cells if kinds.get(kind[rc], Cell()).once]
    masks = list(itertools.product((0, 1), repeat=len(once_cells)))
    index = {(rc, m): i for i, (rc, m) in enumerate(itertools.product(cells, masks))}
    n, na = len(index), len(actions)
    P, R = np.zeros((n, na, n)), np.zeros((n, na, n))
    terms = {c.term: np.zeros((n, na, n)) for c in kinds.values() if c.term}
    terminal = np.zeros(n, dtype=bool)
    for (rc, mask), s in index.items():
        terminal[s] = kinds.get(kind[rc], Cell()).terminal
        for a, name in enumerate(actions):
            if terminal[s]:
                P[s, a, s] = 1.0  # absorbing, worth nothing
                continue
            dr, dc = MOVES[name]
            nxt = (rc[0] + dr, rc[1] + dc)
            nxt = nxt if nxt in kind else rc
            # a cell pays when entered; bumping into a wall and staying put enters nothing
            cell = kinds.get(kind[nxt], Cell()) if nxt != rc else Cell()
            new_mask = list(mask)
            reward = step
            if cell.once:
                j = once_cells.index(nxt)
                reward += cell.reward if not mask[j] else 0.0
                new_mask[j] = 1
            else:
                reward += cell.reward
            s2 = index[(nxt, tuple(new_mask))]
            P[s, a, s2], R[s, a, s2] = 1.0, reward
            if cell.term:
                terms[cell.term][s, a, s2] = 1.0
    start = next(rc for rc in cells if kind[rc] == "S")
    goal = next((rc for rc in cells if kind[rc] in "EF"), start)
    labels = {rc: kind[rc] for rc in cells if kind[rc] != "."}
    return check(MDP(P=P, R=R, terminal=terminal, start=index[(start, masks[0])], gamma=gamma,
                     actions=actions, cells=tuple(rc for rc, _ in index), goal=goal,
                     max_steps=max_steps, shape=(len(board), max(map(len, board))), terms=terms,
                     walls=walls, labels=labels))


def mine_field() -> MDP:
    """The robot of the Q-learning notes on this 5x5 board (S start, E end, M mine, P power)::

        S . . M .
        . M . . P
        . . P M .
        M . . . .
        . . M . E

    -1 every step; a mine costs -100 more and ends the episode; +1 for each power tile on its first
    visit (the state includes which were visited); +100 on reaching E; at most 50 steps; gamma 0.99.
    The best route takes the power tile at (2, 2): 8 steps, return 93.
    """
    board = ["S..M.", ".M..P", "..PM.", "M....", "..M.E"]
    kinds = {"M": Cell(-100.0, terminal=True), "P": Cell(1.0, once=True), "E": Cell(100.0, terminal=True)}
    return build(board, kinds, step=-1.0, gamma=0.99, max_steps=50)


def grid_2x2() -> MDP:
    """The 2x2 world of the MDP notes: start top-left, +1 on reaching bottom-right; gamma 0.9."""
    return build(["S.", ".E"], {"E": Cell(1.0, terminal=True)}, step=0.0, gamma=0.9, max_steps=20)


def chain() -> MDP:
    """Five states in a row, left/right: +2 on first entering the third, +5 on entering the fifth
    (terminal); gamma 1. Going right from the start returns +7; from t = 3 (the fourth state), +5."""
    kinds = {"B": Cell(2.0, once=True), "E": Cell(5.0, terminal=True)}
    return build(["S.B.E"], kinds, step=0.0, gamma=1.0, max_steps=20, actions=("left", "right"))


def maze() -> MDP:
    """A 5x5 maze: -1 per step until E; gamma 1; at most 100 steps. The shortest path is 8 steps::

        S . # . .
        # . # . #
        . . . . .
        . # # # .
        . . . # E
    """
    board = ["S.#..", "#.#.#", ".....", ".###.", "...#E"]
    return build(board, {"E": Cell(0.0, terminal=True)}, step=-1.0, gamma=1.0, max_steps=100)


def coin_loop() -> MDP:
    """The coin addict of the reward-shaping notes: a corridor to a flag worth +1 (terminal), and
    below its second cell a coin that respawns (the ``coin`` term; no true reward)::

        S . . F
        # C # #

    gamma 0.9, at most 50 steps. With a shaping bonus of +0.5 per coin, looping between the
    corridor and the coin (0.5 every 2 steps, worth 0.5 / (1 - 0.81) = 2.6) beats the flag (0.81).
    """
    kinds = {"F": Cell(1.0, terminal=True), "C": Cell(0.0, term="coin")}
    return build(["S..F", "#C##"], kinds, step=0.0, gamma=0.9, max_steps=50)
