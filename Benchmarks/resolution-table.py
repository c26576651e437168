#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The benchmark's scores per category on the same shapes under three
triangulations, as a Markdown table: the models as published, their
isotropically remeshed copies and their copies split 1-to-4 twice.

Each input is the output of
    MeshSegEvaluatePSB [--data DIR | --subdivide 2] --quiet --config default --config default,k=model
(the automatic count, then the humans' count by model). Usage:
    resolution-table.py ORIGINALS.txt REMESHED.txt SUBDIVIDED.txt
"""
import sys


def categories(path):
    """{category: (automatic, by model)} and the means, from one output."""
    rows, means = {}, None
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("category"))
    for line in lines[start + 1:]:
        cells = line.split()
        if len(cells) < 3:
            break
        values = (float(cells[1]), float(cells[2]))
        if cells[0] == "MEAN":
            means = values
            break
        rows[cells[0]] = values
    return rows, means


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sets = [categories(p) for p in sys.argv[1:]]
    print("| category | published: auto | k by model | remeshed: auto | k by model | "
          "split 1-to-4 twice: auto | k by model |")
    print("|---|---|---|---|---|---|---|")
    for name in sets[0][0]:
        cells = []
        for rows, _ in sets:
            cells += ["%.3f" % v for v in rows.get(name, (float("nan"),) * 2)]
        print("| %s | %s |" % (name, " | ".join(cells)))
    cells = []
    for _, means in sets:
        cells += ["**%.3f**" % v for v in means]
    print("| mean | %s |" % " | ".join(cells))


if __name__ == "__main__":
    main()
