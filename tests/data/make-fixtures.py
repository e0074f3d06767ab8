#!/usr/bin/env python3
"""Writes the maze fixtures of tests/data (run once; the files are committed, nothing in the
build or the tests runs this). Each maze is a depth-first (perfect) maze from a fixed seed, so
every cell reaches every other unless a fixture walls some off on purpose; see README.md.

  python3 tests/data/make-fixtures.py   # from the repository root
"""
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


class Grid:
    """Cells (x, y), y from the south; walls as sets of unit edges: h[(x, y)] the edge from
    corner (x, y) to (x + 1, y), v[(x, y)] from (x, y) to (x, y + 1)."""

    def __init__(self, columns, rows, closed=True):
        self.columns, self.rows = columns, rows
        self.h, self.v = set(), set()
        if closed:
            for x in range(columns):
                for y in range(rows + 1):
                    self.h.add((x, y))
            for x in range(columns + 1):
                for y in range(rows):
                    self.v.add((x, y))
        else:
            self.box(0, 0, columns, rows)
        self.marks = {}

    def box(self, x0, y0, x1, y1):
        """Walls around the cells x0 <= x < x1, y0 <= y < y1."""
        for x in range(x0, x1):
            self.h.add((x, y0))
            self.h.add((x, y1))
        for y in range(y0, y1):
            self.v.add((x0, y))
            self.v.add((x1, y))

    def open_between(self, a, b):
        (ax, ay), (bx, by) = a, b
        if ax == bx:
            self.h.discard((ax, max(ay, by)))
        else:
            self.v.discard((max(ax, bx), ay))

    def carve(self, seed, x0=0, y0=0, x1=None, y1=None):
        """A depth-first maze over the cells x0 <= x < x1, y0 <= y < y1 (all walls up first)."""
        x1 = self.columns if x1 is None else x1
        y1 = self.rows if y1 is None else y1
        for x in range(x0, x1):
            for y in range(y0, y1):
                if y > y0:
                    self.h.add((x, y))
                if x > x0:
                    self.v.add((x, y))
        self.box(x0, y0, x1, y1)
        rng = random.Random(seed)
        seen = {(x0, y0)}
        stack = [(x0, y0)]
        while stack:
            x, y = stack[-1]
            nexts = [(x + dx, y + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
                     if x0 <= x + dx < x1 and y0 <= y + dy < y1 and (x + dx, y + dy) not in seen]
            if not nexts:
                stack.pop()
                continue
            n = rng.choice(nexts)
            self.open_between((x, y), n)
            seen.add(n)
            stack.append(n)

    def text(self):
        lines = []
        for row in range(self.rows, -1, -1):
            lines.append("o" + "o".join("---" if (x, row) in self.h else "   "
                                        for x in range(self.columns)) + "o")
            if row == 0:
                break
            y = row - 1
            line = ""
            for x in range(self.columns + 1):
                line += "|" if (x, y) in self.v else " "
                if x < self.columns:
                    line += " %s " % self.marks.get((x, y), " ")
            lines.append(line)
        return "\n".join(lines) + "\n"

    def maz(self):
        """256 bytes, cell (x, y) at x * 16 + y, bits N 1, E 2, S 4, W 8."""
        assert self.columns == 16 and self.rows == 16
        out = bytearray(256)
        for x in range(16):
            for y in range(16):
                out[x * 16 + y] = ((1 if (x, y + 1) in self.h else 0) |
                                   (2 if (x + 1, y) in self.v else 0) |
                                   (4 if (x, y) in self.h else 0) |
                                   (8 if (x, y) in self.v else 0))
        return bytes(out)


def centre_room(grid):
    """Opens the walls between the four centre cells and marks them G."""
    cx, cy = grid.columns // 2, grid.rows // 2
    cells = [(cx - 1, cy - 1), (cx, cy - 1), (cx - 1, cy), (cx, cy)]
    grid.open_between(cells[0], cells[1])
    grid.open_between(cells[2], cells[3])
    grid.open_between(cells[0], cells[2])
    grid.open_between(cells[1], cells[3])
    for c in cells:
        grid.marks[c] = "G"


def write(name, data):
    path = os.path.join(HERE, name)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


# A 16 x 16 competition maze: S in the bottom-left corner, the 2 x 2 centre room the goal.
competition = Grid(16, 16)
competition.carve(seed=16)
centre_room(competition)
competition.marks[(0, 0)] = "S"
write("micromouse/competition-16x16.txt", competition.text())
write("maz/competition-16x16.maz", competition.maz())

# A 32 x 32 half-size maze, the same marks.
half = Grid(32, 32)
half.carve(seed=32)
centre_room(half)
half.marks[(0, 0)] = "S"
write("micromouse/half-size-32x32.txt", half.text())

# An odd 7 x 5 grid: S in the middle of the bottom row, one G cell in the top-right corner.
odd = Grid(7, 5)
odd.carve(seed=75)
odd.marks[(3, 0)] = "S"
odd.marks[(6, 4)] = "G"
write("micromouse/odd-7x5.txt", odd.text())

# A 16 x 16 field with only its border, an 8 x 8 maze in the bottom-left corner opening north
# into the field; no S, no G: the start is the bottom-left cell and the goal the centre cells,
# which the start reaches.
training = Grid(16, 16, closed=False)
training.carve(seed=8, x1=8, y1=8)
training.h.discard((5, 8))
write("micromouse/training-no-marks-16x16.txt", training.text())

# The same field with a 10 x 5 maze closed in its bottom-left corner, no S, no G: the start is
# inside the closed maze, the default centre goal outside it, so it cannot be reached.
closed = Grid(16, 16, closed=False)
closed.carve(seed=105, x1=10, y1=5)
write("micromouse/closed-corner-no-marks-16x16.txt", closed.text())

# A 6 x 3 maze whose only G cell (top-right) is walled in on all four sides.
walled = Grid(6, 3)
walled.carve(seed=63)
walled.marks[(0, 0)] = "S"
walled.marks[(5, 2)] = "G"
walled.box(5, 2, 6, 3)
write("micromouse/unreachable-goal-6x3.txt", walled.text())
