#!/usr/bin/python3
"""Why the near-contact CG takes more iterations per solve at larger N (docs/performance.md,
"Scaling with N"): groups the solves of a run by how many pairs crossed the
lubrication cutoff h = h_c since the previous assembly (a jump of A, docs/model.md §2) and prints,
per group, the median of ‖r₀‖/‖b‖ from CG's first guess and the mean iterations; then the
solves with no crossing split into those with none at the two assemblies before either
("clean") and those after one ("after"): the extrapolated first guess, made from the last
two solutions, carries a jump into the next two solves.

Reads the stderr of a lubdyn built with -DLUBDYN_TRACE_CG=ON run on one thread
("lubrication-crossings K" per assembly, K = −1 after a new neighbour list; "cg-start R",
"cg-end ITERATIONS" per solve). Usage: cg_start_residual.py LABEL=TRACE ...
"""
import sys

import numpy as np


def solves(path):
    """Rows (crossings, crossings at the two assemblies before, r0/b, iterations); the
    middle column is −1 where one of those two is unknown (a new neighbour list)."""
    rows, crossings, start, history = [], None, None, []
    for line in open(path):
        parts = line.split()
        if len(parts) != 2:
            continue
        if parts[0] == "lubrication-crossings":
            crossings = int(parts[1])
        elif parts[0] == "cg-start":
            start = float(parts[1])
        elif parts[0] == "cg-end" and crossings is not None and start is not None:
            before = history[-2:]
            if crossings >= 0:
                earlier = sum(before) if len(before) == 2 and min(before) >= 0 else -1
                rows.append((crossings, earlier, start, int(parts[1])))
            history.append(crossings)
            crossings = start = None
    return np.array(rows, dtype=float).reshape(-1, 4)


def main(cases):
    print(f"{'case':<40} {'crossings':>9} {'solves':>7} {'median r0/b':>12} {'mean iterations':>16}")
    for case in cases:
        label, path = case.rsplit("=", 1)
        d = solves(path)
        if len(d) == 0:
            sys.exit(f"cg_start_residual.py: no traced solves in {path} (a -DLUBDYN_TRACE_CG=ON build, one thread?)")
        groups = [("0", d[:, 0] == 0), ("  clean", (d[:, 0] == 0) & (d[:, 1] == 0)),
                  ("  after", (d[:, 0] == 0) & (d[:, 1] > 0)), ("1", d[:, 0] == 1),
                  ("2-3", (d[:, 0] >= 2) & (d[:, 0] <= 3)), ("4+", d[:, 0] >= 4), ("all", d[:, 0] >= 0)]
        for name, m in groups:
            if m.sum():
                print(f"{label:<40} {name:>9} {int(m.sum()):>7} {np.median(d[m, 2]):>12.2e} {d[m, 3].mean():>16.1f}")
        print(f"{label:<40} mean crossings per solve {d[:, 0].mean():.2f}")


if __name__ == "__main__":
    main(sys.argv[1:])
