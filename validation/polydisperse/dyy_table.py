#!/usr/bin/python3
"""D_yy of the bidisperse 1 : 1.4 mixture against the monodisperse suspension (issue table).

Reads the tables `lubdyn campaign aggregate` wrote of the committed runs (campaign.json, as
validation/paper/aggregate_committed.sh or the campaign itself leaves them) of the bidisperse
campaign and of the monodisperse fig9a points with the same (ε, μ), and writes dyy_table.json
and dyy_table.md next to this script:

    /usr/bin/python3 validation/polydisperse/dyy_table.py

Per (ε, μ): the aggregate's mean over seeds and standard error (sample standard deviation /
√n) of D_yy (all spheres; for the mixture also the small and large spheres alone), the ratio
mixture / monodisperse with its propagated error, and the mixture's D_yy over ā², ā the
number-mean radius, and over a₃₂², a₃₂ = <a³>/<a²> the Sauter mean radius (from the
species' counts and radii of the committed runs, which every run shares). Lengths are in
units of the small sphere's radius, which is the monodisperse spheres' radius: D_yy is in
γ̇ a₁². A point with fewer than 4 finished seeds on either side is marked provisional.
"""
import argparse
import json
import math
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent.parent
POINTS = [(eps, mu) for eps in (0.002, 0.02) for mu in (0.0, 0.5)]
MIN_SEEDS = 4


def points_of(campaign_json):
    """{(eps, mu): aggregated point} of a campaign table; empty if it is not there yet."""
    if not campaign_json.is_file():
        return {}
    points = json.loads(campaign_json.read_text())["points"]
    return {(p["parameters"]["contact.roughness"], p["parameters"]["contact.friction"]): p for p in points}


def radius_moments(runs_dir):
    """(<a>, <a²>, <a³>) of the mixture from its runs' species (count, mean radius: exact for
    two sizes); every run must have the same, or a single rescaling would not hold."""
    compositions = set()
    for f in sorted(runs_dir.glob("*/analysis.json")):
        species = json.loads(f.read_text()).get("species") or {}
        compositions.add(tuple(sorted((k, s["count"], s["mean_radius"]) for k, s in species.items())))
    if len(compositions) != 1:
        sys.exit(f"dyy_table: {runs_dir}: expected one composition shared by every run, found {len(compositions)}")
    species = next(iter(compositions))
    count = sum(n for _, n, _ in species)
    return tuple(sum(n * r ** k for _, n, r in species) / count for k in (1, 2, 3))


def entry(point, key, scale=1.0):
    if point is None or point.get(key) is None:
        return {"mean": None, "stderr": None, "seeds": point["finished"] if point else 0}
    se = point.get(key + "_stderr")
    return {"mean": point[key] / scale, "stderr": None if se is None else se / scale, "seeds": point["finished"]}


def table(mono_json, bi_json, bi_runs):
    mono, bi = points_of(mono_json), points_of(bi_json)
    a1, a2, a3 = radius_moments(bi_runs) if bi else (1.0, 1.0, 1.0)
    rows = []
    for eps, mu in POINTS:
        m_point, b_point = mono.get((eps, mu)), bi.get((eps, mu))
        row = {"roughness": eps, "friction": mu, "mono_D_yy": entry(m_point, "D_yy"), "bi_D_yy": entry(b_point, "D_yy"),
               "bi_D_yy_small": entry(b_point, "D_yy_species_0"), "bi_D_yy_large": entry(b_point, "D_yy_species_1"),
               "bi_D_yy_over_mean_radius_squared": entry(b_point, "D_yy", a1 ** 2),
               "bi_D_yy_over_sauter_radius_squared": entry(b_point, "D_yy", (a3 / a2) ** 2)}
        m, b = row["mono_D_yy"], row["bi_D_yy"]
        if m["mean"] and b["mean"] is not None:
            r = b["mean"] / m["mean"]
            se = None
            if m["stderr"] is not None and b["stderr"] is not None:
                se = abs(r) * math.hypot(b["stderr"] / b["mean"], m["stderr"] / m["mean"])
            row["ratio_bi_over_mono"] = {"mean": r, "stderr": se}
        else:
            row["ratio_bi_over_mono"] = {"mean": None, "stderr": None}
        row["provisional"] = m["seeds"] < MIN_SEEDS or b["seeds"] < MIN_SEEDS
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
            f"| {r['roughness']:g} | {r['friction']:g}{mark} | {fmt(r['mono_D_yy'])} ({r['mono_D_yy']['seeds']}) | "
            f"{fmt(r['bi_D_yy'])} ({r['bi_D_yy']['seeds']}) | {fmt(r['bi_D_yy_small'])} | {fmt(r['bi_D_yy_large'])} | "
            f"{fmt(r['ratio_bi_over_mono'], 3)} | {fmt(r['bi_D_yy_over_mean_radius_squared'])} | "
            f"{fmt(r['bi_D_yy_over_sauter_radius_squared'])} |")
    return "\n".join(lines) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mono", type=pathlib.Path, default=REPO / "validation/paper/fig9a",
                   help="folder of the monodisperse campaign.json")
    p.add_argument("--bi", type=pathlib.Path, default=HERE / "bidisperse",
                   help="folder of the bidisperse campaign.json and runs/")
    p.add_argument("--out", type=pathlib.Path, default=HERE, help="folder for dyy_table.json and .md")
    args = p.parse_args()
    for d in (args.mono, args.bi):
        if not (d / "campaign.json").is_file():
            print(f"dyy_table: {d}/campaign.json: not there (no runs aggregated yet?)", file=sys.stderr)
    rows = table(args.mono / "campaign.json", args.bi / "campaign.json", args.bi / "runs")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "dyy_table.json").write_text(json.dumps({"points": rows}, indent=1) + "\n")
    md = markdown(rows)
    (args.out / "dyy_table.md").write_text(md)
    sys.stdout.write(md)


if __name__ == "__main__":
    main()
