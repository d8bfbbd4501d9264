#!/usr/bin/python3
"""Long-run statistics of groups of runs (one group per step size), compared with the first group.

Each run is given as DIR:SKIP (strain left out at its start). Per run: D_yy, D_zz from
`lubdyn analyze DIR --skip SKIP` (error over 4 blocks of the run), and the block means (5
blocks) of the per-frame N_c, σ_U², σ_Ω² after SKIP. Per group: the mean over its runs and
the standard error sqrt(Σ e²)/n. Each later group is compared with the first: |Δ| over the
combined standard error, which should stay below ~2–3 when the settings give the same
statistics.

    /usr/bin/python3 validation/bench/longrun_compare.py \\
        --group dt2e-4 out/longrun-dt2e-4:10 out/longrun2-dt2e-4:0 \\
        --group dt8e-4 out/longrun-dt8e-4:10 out/longrun2-dt8e-4:0 --json results.json
"""
import argparse
import json
import math
import os
import subprocess

import h5py
import numpy as np

from compare_statistics import OBSERVABLES, block_mean_and_stderr  # same directory

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--group", nargs="+", action="append", required=True, metavar=("LABEL", "DIR:SKIP"))
parser.add_argument("--lubdyn", default="build/src/lubdyn")
parser.add_argument("--blocks", type=int, default=5)
parser.add_argument("--json", help="write the table here")
args = parser.parse_args()

def run_statistics(spec):
    run, skip = spec.rsplit(":", 1)
    skip = float(skip)
    out_dir = os.path.join(run, f"analysis-skip{skip:g}")
    subprocess.run([args.lubdyn, "analyze", run, "--skip", str(skip), "--no-plots", "--quiet", "--force",
                    "--out", out_dir], check=True)
    analysis = json.load(open(os.path.join(out_dir, "analysis.json")))
    stats = {"run": run, "skip_strain": skip}
    for key in ("D_yy", "D_zz"):
        stats[key] = {"mean": analysis[key], "stderr": analysis[key + "_stderr"]}
    with h5py.File(os.path.join(run, "trajectory.h5"), "r") as f:
        for name in OBSERVABLES:
            time = f["observables"][name]["time"][:]
            value = f["observables"][name]["value"][:]
            stats[name] = block_mean_and_stderr(value[time >= time[0] + skip - 1e-9], args.blocks)
        stats["strain_analysed"] = float(f["particles/all/position/time"][-1] - f["particles/all/position/time"][0] - skip)
    summary = json.load(open(os.path.join(run, "summary.json")))
    stats["seconds_per_strain"] = summary["seconds_per_strain"]
    stats["dt"] = summary["integrator_config"]["dt"]
    return stats


QUANTITIES = ["D_yy", "D_zz"] + OBSERVABLES
groups = []
for label, *specs in args.group:
    runs = [run_statistics(s) for s in specs]
    group = {"label": label, "runs": runs, "strain_analysed": sum(r["strain_analysed"] for r in runs)}
    for q in QUANTITIES:
        group[q] = {"mean": float(np.mean([r[q]["mean"] for r in runs])),
                    "stderr": math.sqrt(sum(r[q]["stderr"] ** 2 for r in runs)) / len(runs)}
    groups.append(group)

reference = groups[0]
for g in groups:
    print(f"{g['label']}: {len(g['runs'])} runs, {g['strain_analysed']:.0f} strain analysed")
    for q in QUANTITIES:
        s = g[q]
        line = f"  {q:<22} {s['mean']:.5f} ± {s['stderr']:.5f}"
        if g is not reference:
            r = reference[q]
            z = abs(s["mean"] - r["mean"]) / math.hypot(s["stderr"], r["stderr"])
            s["z_vs_reference"] = z
            s["relative_difference"] = (s["mean"] - r["mean"]) / r["mean"]
            line += f"   Δ = {s['mean'] - r['mean']:+.5f} ({100 * s['relative_difference']:+.1f}%, {z:.2f} combined s.e.)"
        print(line)
if args.json:
    with open(args.json, "w") as f:
        json.dump({"groups": groups}, f, indent=2)
