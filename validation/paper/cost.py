#!/usr/bin/python3
"""What the campaigns of validation/paper/ have cost, from their committed runs' summary.json.

Usage: /usr/bin/python3 validation/paper/cost.py [validation/paper]   (prints cost.md's table)
A run that two campaigns share (copied with `campaign expand --reuse`, so its summary.json is
the same file) is counted once, in the first campaign of CAMPAIGNS that has it. Runs of the
first build recorded no `cpu_seconds` (only wall time, which counts the hours they waited for
other work): they are priced, like the runs still to come, at the mean CPU time of the finished
runs of the same volume fraction, and shown apart as estimates.
"""
import glob
import hashlib
import json
import os
import sys

DIR = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
CAMPAIGNS = ("fig9a", "fig3b", "fig9b", "fig9a_seeds5-8")


def points_of(name):
    """The campaign's points as its aggregated campaign.json lists them (none if not there)."""
    path = os.path.join(DIR, name, "campaign.json")
    return json.load(open(path))["points"] if os.path.exists(path) else []


seen, rows = set(), []
for name in CAMPAIGNS:
    runs = []
    for f in sorted(glob.glob(os.path.join(DIR, name, "runs", "*", "summary.json"))):
        digest = hashlib.sha256(open(f, "rb").read()).hexdigest()
        shared = digest in seen
        seen.add(digest)
        runs.append((json.load(open(f)), shared))
    rows.append((name, points_of(name), runs))

# Mean CPU seconds of a finished run per volume fraction, over every campaign (for the estimate).
by_phi = {}
for _, _, runs in rows:
    for s, shared in runs:
        if not shared and "cpu_seconds" in s:
            by_phi.setdefault(round(s["volume_fraction"], 3), []).append(s["cpu_seconds"])
mean_by_phi = {phi: sum(v) / len(v) for phi, v in by_phi.items()}

print("| campaign | runs planned | finished (shared) | new runs priced | CPU-s per run | CPU-hours measured | "
      "unpriced runs (est. CPU-hours) | CPU-hours to come (est.) |")
print("|---|---|---|---|---|---|---|---|")


def estimate(phi):
    return mean_by_phi.get(round(phi, 3), float("nan")) / 3600.0


total_spent = total_unpriced = total_left = 0.0
for name, points, runs in rows:
    own = [s for s, shared in runs if not shared]
    priced = [s["cpu_seconds"] for s in own if "cpu_seconds" in s]
    spent = sum(priced) / 3600.0
    unpriced = sum(estimate(s["volume_fraction"]) for s in own if "cpu_seconds" not in s)
    # Runs still to come, priced by the volume fraction of this campaign's points.
    left = sum((p["seeds"] - p["finished"]) * estimate(p["parameters"].get("particles.volume_fraction", 0.45))
               for p in points)
    total_spent += spent
    total_unpriced += unpriced
    total_left += left
    span = f"{min(priced):.0f}-{max(priced):.0f}" if priced else "-"
    print(f"| {name} | {sum(p['seeds'] for p in points)} | {len(runs)} ({len(runs) - len(own)}) | {len(priced)} of {len(own)} | {span} | "
          f"{spent:.1f} | {len(own) - len(priced)} ({unpriced:.1f}) | {left:.1f} |")
print(f"| all | | | | | {total_spent:.1f} | ({total_unpriced:.1f}) | {total_left:.1f} |")
print()
print(f"Spent and to come, with the estimates: {total_spent + total_unpriced + total_left:.1f} CPU-hours.")
print()
print("Mean CPU-minutes of a finished run, by volume fraction: "
      + ", ".join(f"phi = {phi:g}: {m / 60:.1f} ({len(by_phi[phi])} runs)" for phi, m in sorted(mean_by_phi.items())))
