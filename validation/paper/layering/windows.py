#!/usr/bin/python3
"""Tabulate windows.sh's windows into windows.md next to this script.

- warmup/: per window start, the mean ± standard error over the runs of D_yy, D_zz, N_c,
  σ_U², σ_Ω² and S_max, and each run's change from its own first window (paired: the seeds'
  spread cancels).
- stretches/: each 25-strain window's mean layer order, D_yy, D_zz and N_c, and per state the
  means of the layered (mean layer order above 30, as summarize.py) and unlayered windows.

Usage: /usr/bin/python3 validation/paper/layering/windows.py
"""
import json
import pathlib

from summarize import LAYERED_S as LAYERED, NAME, START, mean_se  # the same threshold, names and errors as layering.md

HERE = pathlib.Path(__file__).resolve().parent
KEYS = [("D_yy", "D_yy", 4), ("D_zz", "D_zz", 4), ("N_c", "N_c", 3), ("σ_U²", "sigma2_Uy", 4),
        ("σ_Ω²", "sigma2_Omega", 4), ("S_max", "S_max", 1)]


def pm(m, se, digits):
    """mean ± standard error (the mean alone where one value gives no error)."""
    return f"{m:.{digits}f}" if se is None else f"{m:.{digits}f} ± {se:.{digits}f}"


def windows(kind):
    """{start: {run name: the run's analysis}} for warmup/ or stretches/."""
    folder = HERE / kind
    starts = sorted(int(p.name) for p in folder.iterdir() if p.is_dir())
    return {s: {p.stem: json.loads(p.read_text())["runs"][0] for p in sorted((folder / str(s)).glob("*.json"))}
            for s in starts}


def table(header, rows):
    return "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n" + "\n".join(rows) + "\n"


def warmup_section():
    w = windows("warmup")
    starts = sorted(w)
    first = w[starts[0]]
    absolute, paired = [], []
    for start in starts:
        runs = w[start]
        cells, changes = [], []
        for _, key, digits in KEYS:
            cells.append(pm(*mean_se([r[key] for r in runs.values()]), digits))
            d, dse = mean_se([100 * (r[key] / first[name][key] - 1) for name, r in runs.items()])
            changes.append(f"{d:+.1f}" if dse is None else f"{d:+.1f} ± {dse:.1f}")
        span = f"| {start}–{start + 100} | {len(runs)} | "
        absolute.append(span + " | ".join(cells) + " |")
        if start != starts[0]:
            paired.append(span + " | ".join(changes) + " |")
    header = ["window (strain)", "runs"] + [k[0] for k in KEYS]
    return ("## A longer warm-up\n\nThe rough frictionless runs from placement (μ = 0, Δγ = 10⁻³): each "
            "observable over a window of 100 strain, by where the window starts (the warm-up it stands for). "
            "Mean ± standard error over the runs.\n\n" + table(header, absolute)
            + f"\nThe same, as each run's change from its own {starts[0]}–{starts[0] + 100} window, in per cent:\n\n"
            + table(header, paired))


def state_of(name):
    """(state, run label) of a window's run: the layering campaign's runs by mu and step, the
    start campaign's (from sheared frictional states, mu = 0, step 1e-3) by their start frame."""
    m = NAME.match(name)
    if m:
        return f"μ = {float(m['mu']):g}, Δγ = {float(m['dt']):g}, from placement", f"seed {m['seed']}"
    m = START.match(name)
    if m:
        return "μ = 0, Δγ = 0.001, from sheared starts", f"start {m['seed']}"
    return name, name


def stretches_section():
    w = windows("stretches")
    rows, groups = [], {}
    for start in sorted(w):
        for name, r in w[start].items():
            order = r["layer_order"]["S_peak"]
            mean_order = sum(order) / len(order)
            state, label = state_of(name)
            groups.setdefault((state, mean_order > LAYERED), []).append((label, r["D_yy"], r["D_zz"], r["N_c"]))
            rows.append((state, label, start, f"| {state} | {label} | {start}–{start + 25} | {mean_order:.1f} | "
                                              f"{r['D_yy']:.4f} | {r['D_zz']:.4f} | {r['N_c']:.3f} |"))

    def summary(state, layered):
        group = groups.get((state, layered), [])
        label = "layered" if layered else "unlayered"
        if not group:
            return f"| {state} | {label} | 0 | – | – | – | – |"
        runs = sorted({g[0] for g in group})
        d_yy, d_zz, nc = (mean_se([g[k] for g in group]) for k in (1, 2, 3))
        return f"| {state} | {label} | {len(group)} | {', '.join(runs)} | {pm(*d_yy, 4)} | {pm(*d_zz, 4)} | {pm(*nc, 3)} |"

    states = sorted({state for state, _ in groups})
    return ("\n## Layered and unlayered stretches\n\nWindows of 25 strain from strain 50, past the early "
            "transient in which every run diffuses fastest, in every 200-strain run that layers at all (ε = 2×10⁻², "
            f"φ = 0.45). A window is layered when its mean layer order exceeds {LAYERED:g}. Means ± standard errors "
            "over windows; windows of one run are not independent, so the runs behind each group are listed.\n\n"
            + table(["state", "windows", "n", "runs", "D_yy", "D_zz", "N_c"],
                    [summary(state, layered) for state in states for layered in (True, False)])
            + "\n" + table(["state", "run", "strain", "layer order", "D_yy", "D_zz", "N_c"],
                            [row for *_, row in sorted(rows)]))


def main():
    head = ("Windows of strain inside the 200-strain runs of rough spheres (ε = 2×10⁻², φ = 0.45), each "
            "analysed alone. From `windows.sh`, tabulated by `windows.py`.\n\n")
    (HERE / "windows.md").write_text(head + warmup_section() + stretches_section())
    print("windows: windows.md")


if __name__ == "__main__":
    main()
