"""Helpers shared by the scripts of validation/paper/ and its subfolders (post-processing only).

- mean_se: mean and standard error over independent values (seeds, or windows of one run).
- c_yy_swings: how often a velocity autocorrelation C_yy(tau) turns, counting only moves of at
  least `delta`. A decay to a single negative lobe and back is 2 swings; an oscillation, as the
  paper's Fig. 8 shows for rough frictionless spheres, is 3 or more.
- read_c_yy: a run's C_yy(tau) for tau <= 5, as collect.sh commits it (runs/NAME/c_yy.csv).
"""
import csv
import math

SWING = 0.02  # 10x the spread of C_yy over seeds at tau = 3-5 (fig9a, rough frictionless)
C_YY_LAG_MAX = 5.0


def mean_se(values):
    """(mean, standard error); (None, None) without values, (mean, None) with one."""
    n = len(values)
    if n == 0:
        return None, None
    m = sum(values) / n
    if n < 2:
        return m, None
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1) / n)


def c_yy_swings(values, delta=SWING):
    trend, start, ext, count = 0, values[0], values[0], 0
    for v in values[1:]:
        if trend == 0:
            if abs(v - start) >= delta:
                trend, ext, count = (1 if v > start else -1), v, 1
        elif (v - ext) * trend > 0:
            ext = v
        elif (ext - v) * trend >= delta:
            trend, start, ext, count = -trend, ext, v, count + 1
    return count


def read_c_yy(path):
    """C_yy at lags <= C_YY_LAG_MAX from a CSV with columns lag, C_yy (any others ignored)."""
    with open(path) as f:
        return [float(row["C_yy"]) for row in csv.DictReader(f) if float(row["lag"]) <= C_YY_LAG_MAX + 1e-9]
