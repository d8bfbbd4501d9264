#!/usr/bin/python3
"""Extreme eigenvalues of the preconditioned resistance matrix P⁻¹A, from a CG trace.

Reads the stderr of a lubdyn built with -DLUBDYN_TRACE_CG=ON ("cg alpha|beta ITERATION
VALUE" per CG step, a solve starting at alpha 0). CG on P⁻¹A is the Lanczos process: its
step lengths give the tridiagonal Lanczos matrix T (Saad, Iterative Methods for Sparse
Linear Systems, 2nd ed., §6.7.3: T_jj = 1/α_j + β_{j−1}/α_{j−1}, T_j,j+1 = √β_j / α_j),
whose extreme eigenvalues (Ritz values) converge to those of P⁻¹A first. Run to a tight
tolerance (1e-12) so that they have. Prints, for the last solve in each trace: its
iterations, the smallest and largest Ritz values and their ratio κ, which sets CG's
iterations (~√κ).
Usage: cg_spectrum.py LABEL=TRACE [LABEL=TRACE ...]
"""
import sys

import numpy as np


def solves(path):
    out, current = [], None
    for line in open(path):
        parts = line.split()
        if len(parts) != 4 or parts[0] != "cg":
            continue
        what, iteration, value = parts[1], int(parts[2]), float(parts[3])
        if what == "alpha":
            if iteration == 0:
                current = {"alpha": [], "beta": []}
                out.append(current)
            current["alpha"].append(value)
        elif current is not None:
            current["beta"].append(value)
    return out


def ritz_values(solve):
    a, b = np.array(solve["alpha"]), np.array(solve["beta"])
    m = len(a)
    t = np.zeros((m, m))
    for j in range(m):
        t[j, j] = 1.0 / a[j] + (b[j - 1] / a[j - 1] if j > 0 else 0.0)
        if j + 1 < m:
            t[j, j + 1] = t[j + 1, j] = np.sqrt(b[j]) / a[j]
    return np.linalg.eigvalsh(t)


def main(args):
    if not args:
        sys.exit(__doc__)
    print(f"{'case':<64} {'iterations':>10} {'lambda_min':>10} {'lambda_max':>10} {'kappa':>7}")
    for arg in args:
        label, _, path = arg.rpartition("=")
        found = solves(path)
        if not found:
            sys.exit(f"cg_spectrum.py: no CG trace in {path} (built with -DLUBDYN_TRACE_CG=ON?)")
        last = found[-1]
        if len(last["beta"]) < len(last["alpha"]) - 1:
            sys.exit(f"cg_spectrum.py: {path}: the last solve's trace is cut short")
        r = ritz_values(last)
        print(f"{label:<64} {len(last['alpha']):>10} {r[0]:>10.4f} {r[-1]:>10.3f} {r[-1] / r[0]:>7.1f}")


if __name__ == "__main__":
    main(sys.argv[1:])
