#!/usr/bin/python3
"""Time-step study table: each (eps, mu, dt, CG tolerance) run against the paper step's run.

Usage: /usr/bin/python3 validation/paper/timestep/make_table.py CAMPAIGN_DIR > table.csv
       /usr/bin/python3 validation/paper/timestep/make_table.py --markdown table.csv  (README table)

CAMPAIGN_DIR is the study's campaign directory (validation/paper/timestep/campaign.json run by
`lubdyn campaign`). Per run: the production means of N_c, sigma2_Uy and sigma2_Omega from the
per-frame series of trajectory.h5 with standard errors over 5 consecutive blocks, D_yy and its
4-block error from analysis/analysis.json, the smallest gap in production (summary.json) and
the cost (CPU-s per strain on one core). For each quantity, z = (value - paper-step value) /
sqrt(err^2 + err_paper^2): |z| < 2 is "within the statistical error".
"""
import csv
import json
import math
import os
import sys

import h5py
import numpy as np

PAPER_DT = {0.002: 2e-4, 0.0038: 2e-4, 0.02: 5e-4}


def block_mean_error(series, blocks=5):
    series = np.asarray(series, dtype=float)
    usable = len(series) - len(series) % blocks
    means = series[:usable].reshape(blocks, -1).mean(axis=1)
    return float(series.mean()), float(means.std(ddof=1) / math.sqrt(blocks))


def run_record(run_dir, parameters):
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    analysis = json.load(open(os.path.join(run_dir, "analysis", "analysis.json")))
    rec = {
        "roughness": parameters["contact.roughness"],
        "friction": parameters["contact.friction"],
        "dt": parameters["integrator.dt"],
        "tolerance": parameters["solver.tolerance"],
        "steady_state_strain": summary["steady_state_strain"],
        "min_gap_production": summary["min_gap_production"],
        "gap_floor_uses": summary["gap_floor_uses"],
        "cpu_s_per_strain": summary["seconds_per_strain"],
        "D_yy": analysis["D_yy"],
        "D_yy_err": analysis["D_yy_stderr"],
    }
    with h5py.File(os.path.join(run_dir, "trajectory.h5"), "r") as f:
        for name, key in (("contacts_per_particle", "N_c"), ("sigma2_Uy", "sigma2_Uy"),
                          ("sigma2_Omega", "sigma2_Omega")):
            rec[key], rec[key + "_err"] = block_mean_error(f[f"/observables/{name}/value"][1:])
    return rec


def main(directory):
    manifest = json.load(open(os.path.join(directory, "manifest.json")))
    records = []
    for run in manifest["runs"]:
        run_dir = os.path.join(directory, "runs", run["name"])
        if os.path.exists(os.path.join(run_dir, "analysis", "analysis.json")):
            records.append(run_record(run_dir, run["parameters"]))
    reference = {(r["roughness"], r["friction"]): r for r in records
                 if r["dt"] == PAPER_DT[r["roughness"]] and r["tolerance"] == 1e-6}
    keys = ["N_c", "sigma2_Uy", "sigma2_Omega", "D_yy"]
    columns = ["roughness", "friction", "dt", "tolerance", "steady_state_strain", "min_gap_production",
               "gap_floor_uses", "cpu_s_per_strain"]
    for k in keys:
        columns += [k, k + "_err", k + "_z"]
    out = csv.DictWriter(sys.stdout, fieldnames=columns, lineterminator="\n")
    out.writeheader()
    for r in sorted(records, key=lambda r: (r["roughness"], r["friction"], r["dt"], -r["tolerance"])):
        ref = reference.get((r["roughness"], r["friction"]))
        row = {c: r[c] for c in columns if c in r}
        for k in keys:
            if ref is None:  # the paper step's run of this corner is not finished yet
                row[k + "_z"] = "-"
                continue
            err = math.hypot(r[k + "_err"], ref[k + "_err"]) if ref is not r else 0.0
            row[k + "_z"] = "" if ref is r else f"{(r[k] - ref[k]) / err:.2f}"
        for c in columns:
            if isinstance(row.get(c), float) and not c.endswith("_z"):
                row[c] = f"{row[c]:.6g}"
        out.writerow(row)


def markdown(table):
    rows = list(csv.DictReader(open(table)))
    print("| eps | mu | dt | CG tol | N_c (z) | sigma2_Uy (z) | sigma2_Omega (z) | D_yy (z) | min gap | CPU-s/strain |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        cell = lambda k: f"{float(r[k]):.4g} ± {float(r[k + '_err']):.2g}" + (f" ({r[k + '_z']})" if r[k + "_z"] else " (ref.)")
        print(f"| {r['roughness']} | {r['friction']} | {r['dt']} | {r['tolerance']} | {cell('N_c')} | {cell('sigma2_Uy')} | "
              f"{cell('sigma2_Omega')} | {cell('D_yy')} | {float(r['min_gap_production']):.2g} | {float(r['cpu_s_per_strain']):.1f} |")


if __name__ == "__main__":
    if sys.argv[1] == "--markdown":
        markdown(sys.argv[2])
    else:
        main(sys.argv[1])
