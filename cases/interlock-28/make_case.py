#!/usr/bin/env python3
"""Writes case.toml of interlock-28: the harness board and heddle assignment described in README.md.

8 warp columns alternating 4 and 3 layers (28 heddles, column order: column 1 layers 1-4, column 2
layers 1-3, ...). Board: one row of holes in depth x per layer, 10 mm apart, centred on the 158 mm
from the fabric end to the eyelets that the paper's angles give (seed section 6.1); in y, each column's
heddles alternate between two hole lines 2.25 mm either side of the column's yarn y (10 mm pitch),
so that no heddle top is at its yarn's y and layers 1 and 3 (2 and 4) of a column share a hole line:
their yarns start out through each other's heddles (seed section 5.3.1), on either side of the line
(board.line_sides = "front_column"), so that they are not wound round each other.
"""
import pathlib

LAYERS = [4, 3, 4, 3, 4, 3, 4, 3]
COLUMN_PITCH = 0.010
ROW_PITCH = 0.010
X_CENTRE = 0.158
Y_OFFSET = 0.00225

holes, heddles = [], []
for column, layers in enumerate(LAYERS):
    for layer in range(layers):
        x = X_CENTRE + (layer - 1.5) * ROW_PITCH
        y = column * COLUMN_PITCH + (-Y_OFFSET if layer % 2 == 0 else Y_OFFSET)
        holes.append((x, y))
        heddles.append((column, layer, len(holes) - 1))

here = pathlib.Path(__file__).parent
text = (here / "case-head.toml").read_text()
text += (
    "\n[board]\n"
    "# Layers 1 and 3 (2 and 4) share a hole line; their yarns start on either side of it, the front\n"
    "# heddle's (smaller x) on the column's side. With both on the column's side (\"column\") the two\n"
    "# yarns are wound round each other, and where their heddles cross (pick 34 for column 4) they\n"
    "# cannot pass: column 4 stopped there, and completes with these sides (docs/harness-model.md,\n"
    "# fourteenth session).\n"
    'line_sides = "front_column"\n'
    "# [x, y] of each hole [m], written by make_case.py\nholes = [\n"
)
text += "".join(f"  [{x:.4f}, {y:.5f}],\n" for x, y in holes) + "]\n"
for i, (column, layer, hole) in enumerate(heddles):
    text += f"\n[[heddles]]  # heddle {i + 1}: warp column {column + 1}, layer {layer + 1}\n"
    text += f"column = {column}\nlayer = {layer}\nhole = {hole}\n"
(here / "case.toml").write_text(text)
