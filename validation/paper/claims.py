#!/usr/bin/python3
"""The paper's section-4 claims tested on the committed campaign tables.

Usage: /usr/bin/python3 validation/paper/claims.py [validation/paper]
Reads DIR/{fig3b,fig9a,fig9b}/campaign.json (as `lubdyn campaign aggregate` writes them) and
the per-run DIR/*/runs/*/analysis.json, writes DIR/claims.json (id, the paper's statement,
the numbers with standard errors and seeds, holds: true / false / null when the data are not
there yet, and provisional when a verdict rests on fewer than 4 seeds at some point) and
prints the table for DIR/README.md. "Significant" means a difference of more
than twice the combined standard error over seeds.
"""
import glob
import json
import math
import os
import statistics
import sys

from run_stats import c_yy_swings, mean_se, read_c_yy

DIR = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
SMOOTH, ROUGH = 0.002, 0.02


def load(name):
    path = os.path.join(DIR, name, "campaign.json")
    return json.load(open(path)) if os.path.exists(path) else {"points": []}


CAMPAIGNS = {name: load(name) for name in ("fig3b", "fig9a", "fig9b", "fig9a_seeds5-8")}
# fig9a_seeds5-8 holds seeds 5-8 of three fig9a points (rough and smooth at mu = 0.25, rough at
# mu = 0): every claim reads fig9a's runs at a point together with these, once they are there.
POOLED = {"fig9a": ("fig9a", "fig9a_seeds5-8")}


def point(campaign, **wanted):
    """The aggregated point whose parameters match (phi defaults to 0.45 where not swept)."""
    for p in CAMPAIGNS[campaign]["points"]:
        params = dict(p["parameters"])
        params.setdefault("particles.volume_fraction", 0.45)
        keys = {"phi": "particles.volume_fraction", "eps": "contact.roughness", "mu": "contact.friction"}
        if all(abs(params.get(keys[k], float("nan")) - v) < 1e-9 for k, v in wanted.items()):
            return p
    return None


def run_files(folder, pattern, filename):
    """DIR/folder/runs/PATTERN/filename of the committed runs whose names match PATTERN, sorted
    (with the runs of the folders POOLED with it)."""
    return sorted(f for each in POOLED.get(folder, (folder,))
                  for f in glob.glob(os.path.join(DIR, each, "runs", pattern, filename)))


def run_analyses(folder, pattern):
    """The per-run entries of those runs' analysis.json."""
    return [json.load(open(f))["runs"][0] for f in run_files(folder, pattern, "analysis.json")]


def runs_of(campaign, **wanted):
    """The per-run analyses of a campaign's point."""
    p = point(campaign, **wanted)
    if p is None:
        return []
    return run_analyses(campaign, p["point"] + "_seed-*")


def table_value(campaign, key, **wanted):
    """Mean, standard error and seeds of a point as its campaign.csv has them."""
    p = point(campaign, **wanted)
    if p is None or p.get(key) is None or p["finished"] < 2 or p.get(key + "_stderr") is None:
        return None
    return {"mean": p[key], "stderr": p[key + "_stderr"], "seeds": p["finished"]}


def value(campaign, key, **wanted):
    """table_value, or where other campaigns' seeds are POOLED with this point, the mean and
    standard error over all its runs (each run's analysis.json, or summary.json for keys that
    only it has), computed as `lubdyn campaign aggregate` does."""
    p = point(campaign, **wanted)
    if p is None or not any(run_files(other, p["point"] + "_seed-*", "summary.json")
                            for other in POOLED.get(campaign, (campaign,))[1:]):
        return table_value(campaign, key, **wanted)
    values = []
    for f in run_files(campaign, p["point"] + "_seed-*", "summary.json"):
        run = json.load(open(os.path.join(os.path.dirname(f), "analysis.json")))["runs"][0]
        values.append(run[key] if key in run else json.load(open(f))[key])
    return mean_stderr(values)


def mean_stderr(values):
    m, se = mean_se(values)
    return {"mean": m, "stderr": se, "seeds": len(values)}


def greater(a, b):
    """a significantly above b: True / False, None without data."""
    if a is None or b is None:
        return None
    return a["mean"] - b["mean"] > 2.0 * math.hypot(a["stderr"], b["stderr"])


def all_of(values):
    return None if any(v is None for v in values) else all(values)


def series(campaign, key, axis, values, **fixed):
    return {f"{axis}={v:g}": value(campaign, key, **{axis: v}, **fixed) for v in values}


PHIS = [0.25, 0.3, 0.35, 0.4, 0.45]
MUS = [0.0, 0.1, 0.18, 0.25, 0.5, 0.75, 1.0]
claims = []


MIN_SEEDS = 4  # the least number of seeds per state point


def thinnest(numbers, where=""):
    """(seeds, where) of the point with the fewest seeds behind a claim's numbers: a value's
    "seeds", or the length of a list of per-run values, with the key path that leads to it;
    None where nothing counts seeds."""
    if isinstance(numbers, dict):
        if isinstance(numbers.get("seeds"), int):
            return numbers["seeds"], where
        found = [t for k, v in numbers.items() if (t := thinnest(v, f"{where}/{k}" if where else k)) is not None]
        return min(found, key=lambda t: t[0]) if found else None
    if isinstance(numbers, list):
        return len(numbers), where
    return None


def claim(cid, statement, numbers, holds, how):
    seeds, where = thinnest(numbers) or (None, None)
    where = where or "the claim's numbers"
    claims.append({"id": cid, "statement": statement, "numbers": numbers, "holds": holds, "test": how,
                   "fewest_seeds": seeds, "thinnest_point": where,
                   "provisional": holds is not None and (seeds is None or seeds < MIN_SEEDS)})


# C1 / C3: D_yy against phi.
for cid, mu, text in (("C1", 0.0, "mu = 0: D_yy is non-monotonic in phi (rises, then falls at large phi), both eps"),
                      ("C3", 0.5, "mu = 0.5: D_yy rises monotonically with phi, both eps")):
    numbers, verdicts = {}, []
    for eps in (SMOOTH, ROUGH):
        s = series("fig3b", "D_yy", "phi", PHIS, eps=eps, mu=mu)
        numbers[f"eps={eps:g}"] = s
        d = [s[f"phi={p:g}"] for p in PHIS]
        if any(x is None for x in d):
            verdicts.append(None)
        elif mu == 0.0:
            top = max(range(len(d)), key=lambda k: d[k]["mean"])
            verdicts.append(top < len(d) - 1 and greater(d[top], d[-1]))
        else:
            verdicts.append(greater(d[-1], d[0]) and not any(greater(d[k], d[k + 1]) for k in range(len(d) - 1)))
    how = ("interior maximum significantly above D_yy(0.45)" if mu == 0.0
           else "D_yy(0.45) significantly above D_yy(0.25) and no significant decrease between neighbours")
    claim(cid, text, numbers, all_of(verdicts), how)

# C4: rough below smooth at phi = 0.45, mu = 0.
r, s = value("fig9a", "D_yy", eps=ROUGH, mu=0.0), value("fig9a", "D_yy", eps=SMOOTH, mu=0.0)
claim("C4", "phi = 0.45, mu = 0: rough (eps = 2e-2) spheres diffuse less than smooth (2e-3)",
      {"rough": r, "smooth": s}, greater(s, r), "D_yy(smooth) significantly above D_yy(rough)")

# C5 / C7, C9, C10: rise with mu, faster for rough.
for cid, key, text in (("C5", "D_yy", "D_yy rises with mu at phi = 0.45, faster for rough spheres (C7)"),
                       ("C9", "sigma2_Omega", "sigma_Omega^2 rises with mu, faster for rough spheres"),
                       ("C10", "sigma2_Uy", "sigma_U^2 rises with mu, faster for rough spheres")):
    numbers = {f"eps={e:g}": series("fig9a", key, "mu", MUS, eps=e) for e in (SMOOTH, ROUGH)}
    rises = all_of([greater(numbers[f"eps={e:g}"]["mu=1"], numbers[f"eps={e:g}"]["mu=0"]) for e in (SMOOTH, ROUGH)])
    faster = None
    ends = [numbers[f"eps={e:g}"][k] for e in (SMOOTH, ROUGH) for k in ("mu=0", "mu=0.25")]
    if all(x is not None for x in ends):
        faster = (ends[3]["mean"] - ends[2]["mean"]) > (ends[1]["mean"] - ends[0]["mean"])
    claim(cid, text, numbers, all_of([rises, faster]),
          "value(mu = 1) significantly above value(mu = 0) for both eps, and the rise from mu = 0 to 0.25 larger for rough")

# C6: rough above smooth for mu >= 0.25. At mu = 0.25, where the two curves meet, fig9a's 4
# seeds leave them 1.8 standard errors apart, so 8 seeds decide there (POOLED); fig9a's own
# 4-seed numbers are kept beside them.
pairs = {f"mu={m:g}": {"rough": value("fig9a", "D_yy", eps=ROUGH, mu=m), "smooth": value("fig9a", "D_yy", eps=SMOOTH, mu=m)}
         for m in (0.25, 0.5, 0.75, 1.0)}
seeds_1_4 = {"rough": table_value("fig9a", "D_yy", eps=ROUGH, mu=0.25), "smooth": table_value("fig9a", "D_yy", eps=SMOOTH, mu=0.25)}
holds = all_of([greater(v["rough"], v["smooth"]) for v in pairs.values()])
pairs["mu=0.25"]["fig9a_seeds_1-4"] = seeds_1_4
claim("C6", "rough spheres diffuse more than smooth for mu >= 0.25", pairs, holds, "D_yy(rough) significantly above D_yy(smooth) at each mu >= 0.25")

# C8: S_max of rough spheres falls by more than 10x from mu = 0 to 0.25, then levels off.
def ratio_of(a, b):
    """a / b with its standard error propagated from both means' (None without data). S_max at
    mu = 0 is dominated by the runs that stay layered, so this error is large."""
    if not a or not b or a["stderr"] is None or b["stderr"] is None:
        return None
    ratio = a["mean"] / b["mean"]
    return {"mean": ratio, "stderr": ratio * math.hypot(a["stderr"] / a["mean"], b["stderr"] / b["mean"]),
            "seeds": min(a["seeds"], b["seeds"])}


s_max = series("fig9a", "S_max", "mu", MUS, eps=ROUGH)
holds = None
if all(v is not None for v in s_max.values()):
    drop = s_max["mu=0"]["mean"] / s_max["mu=0.25"]["mean"]
    level = all(0.5 < s_max[f"mu={m:g}"]["mean"] / s_max["mu=0.25"]["mean"] < 2.0 for m in (0.5, 0.75, 1.0))
    holds = drop > 10.0 and level
s_max["ratio_mu0_to_mu0.25"] = ratio_of(s_max["mu=0"], s_max["mu=0.25"])
# S_max at mu = 0 is heavy-tailed (a run that stays layered gives several times the others' peak),
# so each run's value and the ratio of the medians, which one such run cannot carry, go beside the
# verdict on the means.
s_max_runs = {f"mu={m:g}": sorted(r["S_max"] for r in runs_of("fig9a", eps=ROUGH, mu=m)) for m in (0.0, 0.25)}
s_max["per_run"] = s_max_runs
if all(s_max_runs.values()):
    s_max["median_ratio_mu0_to_mu0.25"] = statistics.median(s_max_runs["mu=0"]) / statistics.median(s_max_runs["mu=0.25"])


# The same fall on layering/'s 200-strain runs from placement (seeds 5-8, the same placements at
# each mu), beside the verdict, which rests on fig9a.
def s_max_of(folder, pattern):
    values = [r["S_max"] for r in run_analyses(folder, pattern)]
    return mean_stderr(values) if values else None


layering_s_max = {f"mu={m:g}": s_max_of("layering/placement", f"friction-{m:g}_dt-0.001_seed-*") for m in (0.0, 0.1, 0.25)}
if (ratio := ratio_of(layering_s_max["mu=0"], layering_s_max["mu=0.25"])) is not None:
    layering_s_max["ratio_mu0_to_mu0.25"] = ratio
s_max["layering_runs_200_strain"] = layering_s_max
claim("C8", "S_max of rough spheres falls by more than 10x from mu = 0 to 0.25, then levels off", s_max, holds,
      "S_max(0)/S_max(0.25) > 10 and S_max(mu >= 0.5) within a factor 2 of S_max(0.25); S_max = the S(q_y) peak over 1.6 <= lambda <= 2.4")

# C11: rough frictionless spheres have more contacts per particle than smooth.
r, s = value("fig9a", "N_c", eps=ROUGH, mu=0.0), value("fig9a", "N_c", eps=SMOOTH, mu=0.0)
claim("C11", "rough frictionless spheres have more contacts per particle than smooth (Fig. 6b)", {"rough": r, "smooth": s},
      greater(r, s), "N_c(rough) significantly above N_c(smooth) at mu = 0")

# C12: at mu = 0.18, D_yy changes little with eps.
at = {f"eps={e:g}": value("fig9b", "D_yy", eps=e, mu=0.18) for e in (0.002, 0.0038, 0.01, 0.02)}
holds = None
if all(v is not None for v in at.values()):
    means = [v["mean"] for v in at.values()]
    holds = (max(means) - min(means)) / (sum(means) / len(means)) < 0.2
claim("C12", "at mu = 0.18, D_yy changes little with eps (Fig. 9b)", at, holds, "spread (max - min) / mean below 20%")

# C13: steady state by strain ~20, except rough frictionless at phi = 0.45 (~80). The automatic
# criterion's warm-up is reported, but the test is whether N_c is still drifting after it: the
# relative change of N_c from the first to the last 20 strain of each run's data (its 5-strain
# blocks in analysis.json), mean and standard error over the seeds of each point.
def nc_drift(run):
    blocks = run["layer_order"].get("N_c") or []
    starts = run["layer_order"]["strain"]
    width = starts[1] - starts[0] if len(starts) > 1 else 0.0
    full = [b for b, t in zip(blocks, starts) if t + width <= run["duration"] + 1e-6]  # whole blocks only
    k = int(round(20.0 / width)) if width else 0
    if k == 0 or len(full) < 2 * k:
        return None
    return 100.0 * (sum(full[-k:]) / sum(full[:k]) - 1.0)


drift = {}
for p in CAMPAIGNS["fig9a"]["points"]:
    runs = run_analyses("fig9a", p["point"] + "_seed-*")
    values = [d for d in map(nc_drift, runs) if d is not None]
    # A point without runs yet stays in the numbers with 0 seeds, so the verdict is provisional.
    drift[p["point"]] = mean_stderr(values) if values else {"mean": None, "stderr": None, "seeds": 0}
ROUGH_FREE = "friction-0_roughness-0.02"
holds = None
rf = drift.get(ROUGH_FREE)
if rf and rf["stderr"] is not None:
    holds = (abs(rf["mean"]) - 2.0 > 2.0 * rf["stderr"]
             and all(abs(v["mean"]) < 2.0 for k, v in drift.items() if k != ROUGH_FREE and v["mean"] is not None))
warmups = {"rough_frictionless": value("fig9a", "steady_state_strain", eps=ROUGH, mu=0.0),
           "largest_other": max((p["steady_state_strain"] for p in CAMPAIGNS["fig9a"]["points"]
                                 if p["point"] != ROUGH_FREE and p.get("steady_state_strain") is not None), default=None)}
claim("C13", "steady state by strain ~20, except rough frictionless spheres at phi = 0.45 (~80)",
      {"N_c_drift_percent": drift, "automatic_warmup": warmups}, holds,
      "after the automatic warm-up (15-25 strain), N_c changes by more than 2% (significantly) from the first to the last "
      "20 strain of the data at the rough frictionless point, and by less than 2% at every other fig9a point")

gamma0 = {f"eps={e:g},mu={m:g}": [r["gamma0_y"] for r in runs_of("fig9a", eps=e, mu=m)] for e in (SMOOTH, ROUGH) for m in (0.0, 0.25)}
flat = [g for v in gamma0.values() for g in v]
claim("C14", "the diffusive regime starts gamma0 = 30-70 strain after steady state (MSD linear after)", gamma0,
      None if not flat else all(30.0 <= g <= 70.0 for g in flat),
      "every run's gamma0 (analysis.json: where the MSD's local log-slope stays within 0.85-1.15) in [30, 70]")
# C15: does C_yy(tau) oscillate? The rough frictionless curve ripples with a period of ~1
# strain below zero (minima at tau ~0.8, 1.7, 2.9), so sign changes (analysis.json's
# lobe_alternations, kept in the numbers) miss it. Counted instead: the swings of the curve
# over tau <= 5 (run_stats.c_yy_swings: moves of at least 0.02, 10x the seeds' spread of C_yy
# at tau = 3-5, before it turns). A decay to a single negative lobe and back is 2 swings; an
# oscillation is 3 or more. Per run, from runs/NAME/c_yy.csv (collect.sh).
def c_yy_swings_of(folder, pattern):
    return [c_yy_swings(read_c_yy(f)) for f in run_files(folder, pattern, "c_yy.csv")]


def fig9a_swings(eps, mu):
    p = point("fig9a", eps=eps, mu=mu)
    return c_yy_swings_of("fig9a", p["point"] + "_seed-*") if p else []


shape = {f"eps={e:g},mu={m:g}": {"swings": fig9a_swings(e, m),
                                 "sign_alternations": [(r.get("C_yy_shape") or {}).get("lobe_alternations")
                                                       for r in runs_of("fig9a", eps=e, mu=m)]}
         for e, m in ((ROUGH, 0.0), (ROUGH, 0.25), (SMOOTH, 0.0))}
# The same count on layering/'s 200-strain runs at eps = 2e-2 (seeds 5-8 from placement, and the
# runs from sheared starts), with how much of each run was layered: whether the ripple follows
# the layers. Reported beside the verdict, which rests on fig9a's runs.
LAYERING_RUNS = {"mu=0,from_placement": ("layering/placement", "friction-0_dt-0.001_seed-*"),
                 "mu=0,from_sheared_starts": ("layering/start", "initial_state-*"),
                 "mu=0.1,from_placement": ("layering/placement", "friction-0.1_dt-0.001_seed-*"),
                 "mu=0.25,from_placement": ("layering/placement", "friction-0.25_dt-0.001_seed-*")}
shape["layering_runs_200_strain"] = {k: c_yy_swings_of(*v) for k, v in LAYERING_RUNS.items()}
holds = None
rough_free, rough_25 = shape["eps=0.02,mu=0"]["swings"], shape["eps=0.02,mu=0.25"]["swings"]
if rough_free and rough_25:
    osc = lambda counts: sum(c >= 3 for c in counts) > len(counts) / 2
    holds = osc(rough_free) and not osc(rough_25)
claim("C15", "C_yy oscillates for rough frictionless spheres and not at mu = 0.25 (Fig. 8)", shape, holds,
      "most seeds' C_yy(tau <= 5) swing 3 or more times by at least 0.02 at mu = 0 (an oscillation), and not at mu = 0.25 "
      "(a decay to one negative lobe and back is 2 swings)")

json.dump({"claims": claims}, open(os.path.join(DIR, "claims.json"), "w"), indent=1)
print("| claim | the paper | holds | test |")
print("|---|---|---|---|")
for c in claims:
    verdict = {True: "yes", False: "**no**", None: "not yet (data missing)"}[c["holds"]]
    if c["provisional"]:
        verdict += f" (provisional: {c['fewest_seeds']} of the {MIN_SEEDS} seeds needed at {c['thinnest_point']})"
    print(f"| {c['id']} | {c['statement']} | {verdict} | {c['test']} |")
