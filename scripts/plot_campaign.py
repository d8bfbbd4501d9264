#!/usr/bin/python3
"""Plot a campaign's campaign.json: each observable (D_yy, D_zz, σ_Ω², σ_U², S_max, N_c) against
the first swept key, one line per combination of the other swept keys, with the standard error
over seeds as error bars — the layout of the paper's Figs. 3b (D_yy vs φ), 9a (D_yy vs μ),
10 (S_max), 11b (σ_Ω²) and 13 (σ_U²). Usage: plot_campaign.py DIR [--x KEY]."""
import argparse
import json
import os
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

LABELS = {"D_yy": "D_yy", "D_zz": "D_zz", "sigma2_Omega": "σ_Ω²", "sigma2_Uy": "σ_U²", "S_max": "S_max", "N_c": "N_c"}

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("directory")
parser.add_argument("--x", help="swept key for the horizontal axis (default: the first axis)")
args = parser.parse_args()
with open(os.path.join(args.directory, "campaign.json")) as f:
    campaign = json.load(f)
axes = campaign["axes"]
if not axes:
    raise SystemExit("campaign has no swept keys: nothing to plot against")
x_key = args.x or axes[0]
others = [a for a in axes if a != x_key]
finished = sum(p.get("finished", 0) for p in campaign["points"])
planned = sum(p.get("seeds", 0) for p in campaign["points"])
written = []
for key, label in LABELS.items():
    lines = defaultdict(list)
    for point in campaign["points"]:
        if point.get(key) is None:
            continue
        group = tuple((o, point["parameters"].get(o)) for o in others)
        lines[group].append((point["parameters"][x_key], point[key], point.get(key + "_stderr") or 0.0))
    if not lines:
        continue
    fig, ax = plt.subplots(figsize=(5, 4))
    for group, values in sorted(lines.items(), key=lambda kv: str(kv[0])):
        values.sort()
        ax.errorbar([v[0] for v in values], [v[1] for v in values], yerr=[v[2] for v in values], marker="o",
                    capsize=3, label=", ".join(f"{o.split('.')[-1]} = {v}" for o, v in group) or None)
    ax.set_xlabel(x_key.split(".")[-1])
    ax.set_ylabel(label)
    if finished < planned:  # a table of the runs finished so far (aggregate_committed.sh)
        ax.set_title(f"provisional: {finished} of {planned} runs finished", fontsize=9)
    if others:
        ax.legend(fontsize=7)
    fig.tight_layout()
    name = f"campaign_{key}.png"
    fig.savefig(os.path.join(args.directory, name), dpi=120)
    plt.close(fig)
    written.append(name)
print("wrote " + ", ".join(written))
