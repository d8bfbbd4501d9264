#!/usr/bin/python3
"""Compare the statistics of runs of the same case with different solver settings.

For each run directory: the per-frame observables of trajectory.h5 (contacts per particle
N_c, σ_U² of U_y, σ_Ω² of Ω_z) after `--skip` strain, their mean and the standard error over
`--blocks` consecutive blocks, and the cost from summary.json. Each run after the first (the
reference) is compared to it: |Δmean| / sqrt(se_ref² + se_run²), which should be below ~2–3
when the settings give the same statistics.

    /usr/bin/python3 validation/bench/compare_statistics.py out/target-cholmod out/target-near_contact_1e-6 ...
"""
import argparse
import json
import math
import os

import h5py
import numpy as np

OBSERVABLES = ["contacts_per_particle", "sigma2_Uy", "sigma2_Omega"]


def block_mean_and_stderr(values, blocks):
    """Mean of a time series and its standard error from the means of `blocks` consecutive blocks."""
    means = np.array([b.mean() for b in np.array_split(values, blocks)])
    return {"mean": float(values.mean()), "stderr": float(means.std(ddof=1) / math.sqrt(len(means)))}


def statistics(run, skip, blocks):
    out = {"run": run}
    with h5py.File(os.path.join(run, "trajectory.h5"), "r") as f:
        for name in OBSERVABLES:
            group = f["observables"][name]
            time = group["time"][:]
            value = group["value"][:]
            out[name] = block_mean_and_stderr(value[time >= time[0] + skip], blocks)
    summary = json.load(open(os.path.join(run, "summary.json")))
    for key in ("solver", "seconds_per_strain", "mobility_solves", "cg_iterations", "steps"):
        out[key] = summary.get(key)
    out["solver_config"] = summary.get("config", {}).get("solver") if isinstance(summary.get("config"), dict) else None
    return out


def position_difference(run, reference_run):
    with h5py.File(os.path.join(run, "trajectory.h5"), "r") as f, \
         h5py.File(os.path.join(reference_run, "trajectory.h5"), "r") as g:
        a, b = f["particles/all/position/value"], g["particles/all/position/value"]
        last = min(len(a), len(b)) - 1
        d = np.linalg.norm(a[last] - b[last], axis=1)
        strain = float(f["particles/all/position/time"][last] - f["particles/all/position/time"][0])
        return {"after_strain": strain, "rms": float(np.sqrt((d ** 2).mean())), "max": float(d.max())}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--skip", type=float, default=0.5, help="strain skipped at the start of each run")
    parser.add_argument("--blocks", type=int, default=5)
    parser.add_argument("--json", help="write the table here")
    args = parser.parse_args()
    table = [statistics(r, args.skip, args.blocks) for r in args.runs]
    reference = table[0]
    for row in table[1:]:
        row["position_difference"] = position_difference(row["run"], reference["run"])
    for row in table:
        print(f"{row['run']}: {row['seconds_per_strain']:.1f} s/strain, {row['mobility_solves']} solves, "
              f"{row['cg_iterations']} CG iterations")
        for name in OBSERVABLES:
            s = row[name]
            line = f"  {name:<22} {s['mean']:.5f} ± {s['stderr']:.5f}"
            if row is not reference:
                r = reference[name]
                z = abs(s["mean"] - r["mean"]) / math.hypot(s["stderr"], r["stderr"])
                row[name]["z_vs_reference"] = z
                line += f"   Δ = {s['mean'] - r['mean']:+.5f} ({z:.2f} combined s.e.)"
            print(line)
        if "position_difference" in row:
            p = row["position_difference"]
            print(f"  positions after {p['after_strain']:.2f} strain: RMS difference {p['rms']:.2e}, largest {p['max']:.2e}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"skip_strain": args.skip, "blocks": args.blocks, "runs": table}, f, indent=2)


if __name__ == "__main__":
    main()
