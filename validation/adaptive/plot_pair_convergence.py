#!/usr/bin/python3
"""Plot |y_final − reference| against mobility solves for CVODE (rtol sweep) and AB4 (Δγ sweep),
one panel per (ε, μ), from pair_convergence.csv written by the validation test."""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("csv", help="pair_convergence.csv")
parser.add_argument("--out", default="pair_convergence.png")
args = parser.parse_args()

cases = defaultdict(lambda: defaultdict(list))
for row in csv.DictReader(open(args.csv)):
    key = (float(row["eps"]), float(row["mu"]))
    cases[key][row["integrator"]].append(row)

fig, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 3.8), squeeze=False)
for ax, (key, runs) in zip(axes[0], sorted(cases.items())):
    for kind, style in [("cvode", "o-"), ("ab4", "s-")]:
        rows = runs.get(kind, [])
        solves = [float(r["mobility_solves"]) for r in rows]
        errors = [max(float(r["y_error"]), 1e-12) for r in rows]
        ax.loglog(solves, errors, style, label=f"{kind} ({'rtol' if kind == 'cvode' else 'Δγ'} sweep)")
        for r, s, e in zip(rows, solves, errors):
            ax.annotate(f"{float(r['parameter']):.0e}", (s, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_title(f"ε = {key[0]:g}, μ = {key[1]:g}")
    ax.set_xlabel("mobility solves per collision")
    ax.set_ylabel("|y_final − reference|")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(args.out, dpi=130)
print(f"wrote {args.out}")
