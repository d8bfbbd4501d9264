#!/usr/bin/python3
"""Tabulate warmup.sh's windows: per window start, the mean ± standard error over the runs of
D_yy, D_zz, N_c, σ_U², σ_Ω² and S_max, into warmup.md next to this script.

Usage: /usr/bin/python3 validation/paper/layering/warmup.py
"""
import json
import math
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
KEYS = [("D_yy", "D_yy", 4), ("D_zz", "D_zz", 4), ("N_c", "N_c", 3), ("σ_U²", "sigma2_Uy", 4),
        ("σ_Ω²", "sigma2_Omega", 4), ("S_max", "S_max", 1)]


def mean_se(values):
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, float("nan")
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1) / len(values))


def main():
    starts = sorted((int(p.name) for p in (HERE / "warmup").iterdir() if p.is_dir()))
    windows = {start: {p.stem: json.loads(p.read_text())["runs"][0]
                       for p in sorted((HERE / "warmup" / str(start)).glob("*.json"))} for start in starts}
    rows, changes = [], []
    first = windows[starts[0]]
    for start in starts:
        runs = windows[start]
        cells, paired = [], []
        for _, key, digits in KEYS:
            m, se = mean_se([r[key] for r in runs.values()])
            cells.append(f"{m:.{digits}f} ± {se:.{digits}f}")
            # The same run's change from the first window: the seeds' spread cancels.
            d, dse = mean_se([100 * (r[key] / first[name][key] - 1) for name, r in runs.items()])
            paired.append(f"{d:+.1f} ± {dse:.1f}")
        rows.append(f"| {start}–{start + 100} | {len(runs)} | " + " | ".join(cells) + " |")
        if start != starts[0]:
            changes.append(f"| {start}–{start + 100} | {len(runs)} | " + " | ".join(paired) + " |")
    head = ("Rough frictionless spheres (ε = 2×10⁻², μ = 0, φ = 0.45, Δγ = 10⁻³), runs from placement: "
            "each observable over a window of 100 strain, by where the window starts (the warm-up it "
            "stands for). Mean ± standard error over the runs. From `warmup.sh`.\n\n")
    table = ("| window (strain) | runs | " + " | ".join(k[0] for k in KEYS) + " |\n|" + "---|" * (len(KEYS) + 2)
             + "\n" + "\n".join(rows) + "\n")
    table += (f"\nThe same, as each run's change from its own {starts[0]}–{starts[0] + 100} window, in per cent "
              "(mean ± standard error over the runs):\n\n| window (strain) | runs | "
              + " | ".join(k[0] for k in KEYS) + " |\n|" + "---|" * (len(KEYS) + 2) + "\n" + "\n".join(changes) + "\n")
    (HERE / "warmup.md").write_text(head + table)
    print(f"warmup: {len(starts)} windows -> warmup.md")


if __name__ == "__main__":
    main()
