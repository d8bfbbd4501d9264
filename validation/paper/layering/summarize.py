#!/usr/bin/python3
"""How often and when rough spheres at phi = 0.45 layer, and what layering does to D_yy.

Reads the committed runs (summary.json, analysis.json from `lubdyn analyze`) of
  - the layering campaign, validation/paper/layering/placement/runs/ (seeds 5-8, 200 strain from
    placement, frames every 0.1),
  - the start campaign, validation/paper/layering/start/runs/ (200 strain from the last frames
    of fig9a's rough mu = 0.5 runs, numbered as those runs), and
  - fig9a's runs at the same states (eps = 2e-2, mu = 0 and 0.25, seeds 1-4, 100 strain after
    the automatic warm-up), validation/paper/fig9a/runs/,
and writes layering.json, layering.md, layer_order.png and dyy_vs_layering.png next to this
script:

    /usr/bin/python3 validation/paper/layering/summarize.py

The layer order is analyze's series: per frame the largest S(q_y) over 1.6 <= lambda <= 2.4,
averaged over blocks of 5 strain. A block is *layered* when that mean exceeds LAYERED_S = 30.
Why 30: the paper finds the peak "at least an order of magnitude higher" for rough frictionless
spheres than for any other state, whose S_max is 2.5-6 in fig9a; 30 is ten times their typical
3. The largest block in any committed fig9a run at those other states is printed as the
baseline, and the script warns if it reaches the threshold. Smooth frictionless fig9a runs
are summarised too, for comparison. A run is layered if any block is.

D_yy is compared two ways: per run (layered against unlayered runs of a group) and per
quarter of a run (analyze's D_yy_blocks, each against the mean layer order of the same
quarter), which compares the two within a run but is confounded with time when the layers
come early. Where analyze gives N_c over the same blocks (the current lubdyn does), the N_c of
layered and of unlayered blocks is compared too (mean and standard deviation over the pooled
blocks), and drawn next to the layer order.
"""
import json
import math
import pathlib
import re
import sys

HERE = pathlib.Path(__file__).resolve().parent
PAPER = HERE.parent
sys.path.insert(0, str(PAPER))
from run_stats import c_yy_swings, mean_se, read_c_yy  # noqa: E402  (shared with claims.py)

LAYERED_S = 30.0
FIG9A_STATES = {(0.02, 0.0), (0.02, 0.25), (0.002, 0.0)}  # (eps, mu) of fig9a taken in
NAME = re.compile(r"friction-(?P<mu>[0-9.]+)_(?:roughness-(?P<eps>[0-9.]+)|dt-(?P<dt>[0-9.]+))_seed-(?P<seed>\d+)$")
# start_campaign.json's runs (eps = 2e-2, mu = 0), numbered by the start frame they begin from
START = re.compile(r"initial_state-rough-mu-0\.5-run-(?P<seed>\d+)_seed-\d+$")


def whole_blocks(run):
    """(strain, S_peak, N_c or None) of a run's layer-order blocks, without the last entry when
    it starts at the end of the trajectory (it then holds a single frame)."""
    order = run["layer_order"]
    contacts = order.get("N_c") or [None] * len(order["strain"])
    return [(s, S, c) for s, S, c in zip(order["strain"], order["S_peak"], contacts) if s < run["duration"]]


def mean_sd(values):
    """Mean and sample standard deviation: for blocks of the same runs, which are correlated,
    a spread rather than an error."""
    m, se = mean_se(values)
    return m, None if se is None else se * math.sqrt(len(values))


def read_run(folder, source):
    name = folder.name
    match = NAME.match(name) or START.match(name)
    if not match or not (folder / "analysis.json").is_file() or not (folder / "summary.json").is_file():
        return None
    summary = json.loads((folder / "summary.json").read_text())
    analysis = json.loads((folder / "analysis.json").read_text())
    run = analysis["runs"][0]
    # Frames begin after the warm-up, and the analysis after its --skip.
    start = (summary.get("warmup_strain") or 0.0) + (analysis.get("skip_strain") or 0.0)
    duration = run["duration"]
    with_nc = whole_blocks(run)
    blocks = [(s, S) for s, S, _ in with_nc]
    if not blocks or not run["D_yy_blocks"]:
        sys.exit(f"summarize: {folder}: no layer-order blocks or D_yy quarters (run too short?)")
    contacts = [c for _, _, c in with_nc if c is not None]
    nc_layered = [c for _, S, c in with_nc if c is not None and S > LAYERED_S]
    nc_unlayered = [c for _, S, c in with_nc if c is not None and S <= LAYERED_S]
    quarter = duration / len(run["D_yy_blocks"])
    quarters = []
    for q, d_yy in enumerate(run["D_yy_blocks"]):
        inside = [S for s, S in blocks if q * quarter <= s < (q + 1) * quarter]
        quarters.append({"strain": [start + q * quarter, start + (q + 1) * quarter], "D_yy": d_yy,
                         "S_peak_mean": sum(inside) / len(inside) if inside else None})
    layered = [start + s for s, S in blocks if S > LAYERED_S]
    peak = max(blocks, key=lambda b: b[1])
    return {
        # the layering campaign's runs (named by dt) are all at eps = 2e-2
        "name": name, "source": source, "roughness": float(match.groupdict().get("eps") or 0.02),
        "friction": float(match.groupdict().get("mu") or 0.0),
        "seed": int(match["seed"]),
        "dt": summary["integrator_config"]["dt"], "strain": [start, start + duration],
        "S_max": run["S_max"], "S_max_wavelength": run["S_max_wavelength"],
        "peak_block": {"S_peak": peak[1], "strain": start + peak[0]},
        "layered": bool(layered), "layered_fraction": len(layered) / len(blocks),
        "first_layered_strain": layered[0] if layered else None,
        "last_layered_strain": layered[-1] if layered else None,
        "D_yy": run["D_yy"], "D_zz": run["D_zz"], "quarters": quarters,
        "N_c_blocks": {"layered": nc_layered, "unlayered": nc_unlayered} if contacts else None,
        "cpu_seconds": summary.get("cpu_seconds"),
        # C_yy's swings over tau <= 5 (run_stats.c_yy_swings; 3 or more is an oscillation)
        "C_yy_swings": c_yy_swings(read_c_yy(folder / "c_yy.csv")) if (folder / "c_yy.csv").is_file() else None,
    }


def baseline():
    """Largest 5-strain layer-order block over the fig9a runs at every state but rough frictionless."""
    largest = None
    for f in sorted((PAPER / "fig9a" / "runs").glob("*/analysis.json")):
        m = NAME.match(f.parent.name)
        if not m or m["eps"] is None or (float(m["eps"]) == 0.02 and float(m["mu"]) == 0.0):
            continue
        S = max(S for _, S, _ in whole_blocks(json.loads(f.read_text())["runs"][0]))
        if largest is None or S > largest[0]:
            largest = (S, f.parent.name)
    return largest


def group_key(r):
    return (r["roughness"], r["friction"], r["dt"], r["source"])


def summarize(runs):
    groups = {}
    for r in runs:
        groups.setdefault(group_key(r), []).append(r)
    out = []
    for (eps, mu, dt, source), members in sorted(groups.items(), key=lambda kv: (-kv[0][0], kv[0][1:])):
        lay = [r for r in members if r["layered"]]
        quarters = [q for r in members for q in r["quarters"] if q["S_peak_mean"] is not None]
        lq = [q["D_yy"] for q in quarters if q["S_peak_mean"] > LAYERED_S]
        uq = [q["D_yy"] for q in quarters if q["S_peak_mean"] <= LAYERED_S]
        out.append({
            "roughness": eps, "friction": mu, "dt": dt, "source": source, "runs": len(members), "layered_runs": len(lay),
            "seeds": sorted(r["seed"] for r in members),
            "layered_fraction_mean": mean_se([r["layered_fraction"] for r in members]),
            "first_layered_strain": sorted(r["first_layered_strain"] for r in lay),
            "D_yy_layered_runs": mean_se([r["D_yy"] for r in lay]),
            "D_yy_unlayered_runs": mean_se([r["D_yy"] for r in members if not r["layered"]]),
            "D_yy_layered_quarters": mean_se(lq) + (len(lq),),
            "D_yy_unlayered_quarters": mean_se(uq) + (len(uq),),
            # block means pooled over the group's runs: mean ± standard deviation
            "N_c_layered_blocks": mean_sd([c for r in members if r["N_c_blocks"] for c in r["N_c_blocks"]["layered"]]),
            "N_c_unlayered_blocks": mean_sd([c for r in members if r["N_c_blocks"] for c in r["N_c_blocks"]["unlayered"]]),
        })
    return out


def fmt(pair, digits=4):
    m, se = pair[0], pair[1]
    if m is None:
        return "–"
    return f"{m:.{digits}f}" + (f" ± {se:.{digits}f}" if se is not None else "")


def markdown(groups, runs, base):
    lines = [f"Layered: a 5-strain block whose mean layer order (largest S(q_y), 1.6 ≤ λ ≤ 2.4) exceeds {LAYERED_S:g}. "
             f"Baseline, the largest block in any fig9a run at the other states (smooth, or with friction): "
             f"{base[0]:.1f} ({base[1]}). Means ± standard errors over runs or quarters; N_c of blocks "
             f"pooled over a group's runs: mean ± standard deviation.", "",
             "| ε | μ | Δγ | runs (source) | layered runs | time layered | first layered at strain | D_yy, layered runs | D_yy, unlayered runs | D_yy per quarter, layered (n) | unlayered (n) | N_c, layered blocks (± sd) | unlayered blocks (± sd) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for g in groups:
        lines.append(
            f"| {g['roughness']:g} | {g['friction']:g} | {g['dt']:g} | {g['runs']} ({g['source']}, seeds {','.join(map(str, g['seeds']))}) | "
            f"{g['layered_runs']} of {g['runs']} | {fmt(g['layered_fraction_mean'], 2)} | "
            f"{', '.join(f'{s:g}' for s in g['first_layered_strain']) or '–'} | {fmt(g['D_yy_layered_runs'])} | "
            f"{fmt(g['D_yy_unlayered_runs'])} | {fmt(g['D_yy_layered_quarters'])} ({g['D_yy_layered_quarters'][2]}) | "
            f"{fmt(g['D_yy_unlayered_quarters'])} ({g['D_yy_unlayered_quarters'][2]}) | "
            f"{fmt(g['N_c_layered_blocks'], 3)} | {fmt(g['N_c_unlayered_blocks'], 3)} |")
    lines += ["", "C_yy swings: turns of C_yy(τ ≤ 5) by at least 0.02 (2: a decay to one negative lobe and back; "
              "3 or more: an oscillation, claim C15).", "",
              "| run | source | strain | S_max (λ) | largest block (at strain) | time layered | D_yy | D_zz | C_yy swings |",
              "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        lines.append(f"| {r['name']} | {r['source']} | {r['strain'][0]:g}–{r['strain'][1]:g} | "
                     f"{r['S_max']:.1f} ({r['S_max_wavelength']:.2f}) | {r['peak_block']['S_peak']:.1f} "
                     f"({r['peak_block']['strain']:g}) | {r['layered_fraction']:.2f} | {r['D_yy']:.4f} | {r['D_zz']:.4f} | "
                     f"{'–' if r['C_yy_swings'] is None else r['C_yy_swings']} |")
    return "\n".join(lines) + "\n"


def figures(runs, groups):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = [group_key(g) for g in groups]
    fig, axes = plt.subplots(len(keys), 2, figsize=(11, 2.2 * len(keys)), sharex=True, squeeze=False)
    for (ax, ax_nc), key in zip(axes, keys):
        for r in (r for r in runs if group_key(r) == key):
            top = {"layering": HERE / "placement", "start": HERE / "start", "fig9a": PAPER / "fig9a"}[r["source"]]
            folder = top / "runs" / r["name"]
            order = json.loads((folder / "analysis.json").read_text())["runs"][0]["layer_order"]
            kept = [s < r["strain"][1] - r["strain"][0] for s in order["strain"]]
            half = 0.5 * (order["strain"][1] - order["strain"][0]) if len(order["strain"]) > 1 else 0.0
            mid = [r["strain"][0] + s + half for s, k in zip(order["strain"], kept) if k]
            line, = ax.plot(mid, [S for S, k in zip(order["S_peak"], kept) if k], marker=".", label=f"seed {r['seed']}")
            if order.get("N_c"):
                ax_nc.plot(mid, [c for c, k in zip(order["N_c"], kept) if k], marker=".", color=line.get_color())
        ax_nc.set_ylabel("N_c")
        ax.axhline(LAYERED_S, color="grey", linestyle="--", linewidth=0.8)
        ax.set_yscale("log")
        ax.set_ylabel("layer order")
        ax.set_title(f"ε = {key[0]:g}, μ = {key[1]:g}, Δγ = {key[2]:g} ({key[3]})", fontsize=9)
        ax.legend(fontsize=7, ncol=4)
    axes[-1, 0].set_xlabel("strain (each block of 5 at its middle)")
    axes[-1, 1].set_xlabel("strain")
    fig.tight_layout()
    fig.savefig(HERE / "layer_order.png", dpi=110)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for key in keys:
        qs = [q for r in runs if group_key(r) == key for q in r["quarters"] if q["S_peak_mean"] is not None]
        ax.scatter([q["S_peak_mean"] for q in qs], [q["D_yy"] for q in qs], label=f"ε = {key[0]:g}, μ = {key[1]:g}, Δγ = {key[2]:g} ({key[3]})", s=14)
    ax.axvline(LAYERED_S, color="grey", linestyle="--", linewidth=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("mean layer order over the quarter")
    ax.set_ylabel("D_yy of the quarter")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "dyy_vs_layering.png", dpi=110)


def main():
    runs = []
    sources = (("layering", HERE / "placement" / "runs"), ("start", HERE / "start" / "runs"),
               ("fig9a", PAPER / "fig9a" / "runs"))
    for source, folder in sources:
        for run_dir in sorted(folder.glob("*/")) if folder.is_dir() else []:
            r = read_run(run_dir, source)
            if r and (source != "fig9a" or (r["roughness"], r["friction"]) in FIG9A_STATES):
                runs.append(r)
    if not runs:
        sys.exit("summarize: no runs found")
    base = baseline()
    if base and base[0] >= LAYERED_S:
        print(f"summarize: warning: an unlayered state reaches layer order {base[0]:.1f} ({base[1]}), "
              f"above the threshold {LAYERED_S:g}", file=sys.stderr)
    groups = summarize(runs)
    (HERE / "layering.json").write_text(json.dumps(
        {"layered_threshold": LAYERED_S, "baseline": {"S_peak": base[0], "run": base[1]} if base else None,
         "groups": groups, "runs": runs}, indent=1) + "\n")
    (HERE / "layering.md").write_text(markdown(groups, runs, base))
    figures(runs, groups)
    print(f"summarize: {len(runs)} runs in {len(groups)} groups -> layering.json, layering.md, layer_order.png, dyy_vs_layering.png")


if __name__ == "__main__":
    main()
