#!/usr/bin/python3
"""D_yy of the bidisperse 1 : 1.4 mixture against the monodisperse suspension (issue table).

Reads the committed per-run results (runs/NAME/analysis.json, as validation/paper/collect.sh
copies them) of the bidisperse campaign and of the monodisperse fig9a points with the same
(ε, μ), and writes dyy_table.json and dyy_table.md next to this script:

    /usr/bin/python3 validation/polydisperse/dyy_table.py

Per (ε, μ): the mean over seeds and its standard error (sample standard deviation / √n) of
D_yy (all spheres; for the mixture also the small and large spheres alone), the ratio
mixture / monodisperse with its propagated error, and the mixture's D_yy over ā², ā the
number-mean radius, and over a₃₂², a₃₂ = <a³>/<a²> the Sauter mean radius. Lengths are in
units of the small sphere's radius, which is the monodisperse spheres' radius: D_yy is in
γ̇ a₁². A point with fewer than 4 finished seeds on either side is marked provisional.
"""
import argparse
import json
import math
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
POINTS = [(eps, mu) for eps in (0.002, 0.02) for mu in (0.0, 0.5)]
NAME = re.compile(r"friction-([0-9.eE+-]+)_roughness-([0-9.eE+-]+)_seed-(\d+)$")
MIN_SEEDS = 4


def runs_by_point(runs_dir):
    """{(eps, mu): [(seed, analysis), ...]} for every run directory with an analysis.json."""
    out = {}
    if not runs_dir.is_dir():
        return out
    for d in sorted(runs_dir.iterdir()):
        m = NAME.match(d.name)
        f = d / "analysis.json"
        if not m or not f.is_file():
            continue
        mu, eps, seed = float(m.group(1)), float(m.group(2)), int(m.group(3))
        out.setdefault((eps, mu), []).append((seed, json.loads(f.read_text())))
    return out


def mean_se(values):
    n = len(values)
    if n == 0:
        return None, None
    mean = sum(values) / n
    if n < 2:
        return mean, None
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, math.sqrt(var / n)


def radius_moment(analysis, k):
    """<a^k> over the spheres, from each species' count and mean radius (exact for two sizes)."""
    species = analysis.get("species") or {}
    count = sum(s["count"] for s in species.values())
    return sum(s["count"] * s["mean_radius"] ** k for s in species.values()) / count if count else 1.0


def number_mean_radius(analysis):
    return radius_moment(analysis, 1)


def sauter_mean_radius(analysis):
    """a_32 = <a^3>/<a^2>: the radius of the monodisperse spheres with the same volume per surface."""
    return radius_moment(analysis, 3) / radius_moment(analysis, 2)


def entry(values, seeds):
    mean, se = mean_se(values)
    return {"mean": mean, "stderr": se, "seeds": seeds}


def table(mono_dir, bi_dir):
    mono, bi = runs_by_point(mono_dir), runs_by_point(bi_dir)
    rows = []
    for eps, mu in POINTS:
        m_runs, b_runs = mono.get((eps, mu), []), bi.get((eps, mu), [])
        row = {"roughness": eps, "friction": mu,
               "mono_D_yy": entry([a["D_yy"] for _, a in m_runs], [s for s, _ in m_runs]),
               "bi_D_yy": entry([a["D_yy"] for _, a in b_runs], [s for s, _ in b_runs])}
        for k, label in (("0", "small"), ("1", "large")):
            runs = [(s, a) for s, a in b_runs if k in (a.get("species") or {})]
            row[f"bi_D_yy_{label}"] = entry([a["species"][k]["D_yy"] for _, a in runs], [s for s, _ in runs])
        row["bi_D_yy_over_mean_radius_squared"] = entry(
            [a["D_yy"] / number_mean_radius(a) ** 2 for _, a in b_runs], [s for s, _ in b_runs])
        row["bi_D_yy_over_sauter_radius_squared"] = entry(
            [a["D_yy"] / sauter_mean_radius(a) ** 2 for _, a in b_runs], [s for s, _ in b_runs])
        m, b = row["mono_D_yy"], row["bi_D_yy"]
        if m["mean"] and b["mean"] is not None:
            r = b["mean"] / m["mean"]
            se = None
            if m["stderr"] is not None and b["stderr"] is not None:
                se = abs(r) * math.hypot(b["stderr"] / b["mean"], m["stderr"] / m["mean"])
            row["ratio_bi_over_mono"] = {"mean": r, "stderr": se}
        else:
            row["ratio_bi_over_mono"] = {"mean": None, "stderr": None}
        row["provisional"] = len(m_runs) < MIN_SEEDS or len(b_runs) < MIN_SEEDS
        rows.append(row)
    return rows


def fmt(e, digits=4):
    if e["mean"] is None:
        return "—"
    s = f"{e['mean']:.{digits}f}"
    if e.get("stderr") is not None:
        s += f" ± {e['stderr']:.{digits}f}"
    return s


def markdown(rows):
    lines = ["| ε | μ | monodisperse D_yy (seeds) | mixture D_yy (seeds) | small | large | mixture / mono | mixture D_yy / ā² | mixture D_yy / a₃₂² |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        mark = " (provisional)" if r["provisional"] else ""
        lines.append(
            f"| {r['roughness']:g} | {r['friction']:g}{mark} | {fmt(r['mono_D_yy'])} ({len(r['mono_D_yy']['seeds'])}) | "
            f"{fmt(r['bi_D_yy'])} ({len(r['bi_D_yy']['seeds'])}) | {fmt(r['bi_D_yy_small'])} | {fmt(r['bi_D_yy_large'])} | "
            f"{fmt(r['ratio_bi_over_mono'], 3)} | {fmt(r['bi_D_yy_over_mean_radius_squared'])} | "
            f"{fmt(r['bi_D_yy_over_sauter_radius_squared'])} |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mono", type=pathlib.Path, default=REPO / "validation/paper/fig9a/runs")
    p.add_argument("--bi", type=pathlib.Path, default=HERE / "bidisperse/runs")
    p.add_argument("--out", type=pathlib.Path, default=HERE, help="folder for dyy_table.json and .md")
    args = p.parse_args()
    for d in (args.mono, args.bi):
        if not d.is_dir():
            print(f"dyy_table: {d}: no such folder (no finished runs collected yet?)", file=sys.stderr)
    rows = table(args.mono, args.bi)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "dyy_table.json").write_text(json.dumps({"points": rows}, indent=1) + "\n")
    md = markdown(rows)
    (args.out / "dyy_table.md").write_text(md)
    sys.stdout.write(md)


if __name__ == "__main__":
    main()
