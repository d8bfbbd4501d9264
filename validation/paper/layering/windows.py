#!/usr/bin/python3
"""Tabulate windows.sh's windows into windows.md next to this script.

- warmup/: per window start, the mean ± standard error over the runs of D_yy, D_zz, N_c,
  σ_U², σ_Ω² and S_max, and each run's change from its own first window (paired: the seeds'
  spread cancels).
- stretches/: each 25-strain window's mean layer order, D_yy, D_zz and N_c, and the means of
  the layered (mean layer order above 30, as summarize.py) and unlayered windows.

Usage: /usr/bin/python3 validation/paper/layering/windows.py
"""
import json
import pathlib

from summarize import LAYERED_S as LAYERED, mean_se  # the same threshold and errors as layering.md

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
    return ("## A longer warm-up\n\nEach observable over a window of 100 strain, by where the window starts "
            "(the warm-up it stands for). Mean ± standard error over the runs.\n\n" + table(header, absolute)
            + f"\nThe same, as each run's change from its own {starts[0]}–{starts[0] + 100} window, in per cent:\n\n"
            + table(header, paired))


def stretches_section():
    w = windows("stretches")
    rows, layered, unlayered = [], [], []
    for start in sorted(w):
        for name, r in w[start].items():
            order = r["layer_order"]["S_peak"]
            mean_order = sum(order) / len(order)
            window = (name, mean_order, r["D_yy"], r["D_zz"], r["N_c"])
            (layered if mean_order > LAYERED else unlayered).append(window)
            rows.append(f"| {name} | {start}–{start + 25} | {mean_order:.1f} | {r['D_yy']:.4f} | {r['D_zz']:.4f} | {r['N_c']:.3f} |")

    def summary(group, label):
        if not group:
            return f"| {label} | 0 | – | – | – | – |"
        runs = sorted({g[0].rsplit("-", 1)[1] for g in group})
        d_yy, d_zz, nc = (mean_se([g[k] for g in group]) for k in (2, 3, 4))
        return f"| {label} | {len(group)} | {', '.join(runs)} | {pm(*d_yy, 4)} | {pm(*d_zz, 4)} | {pm(*nc, 3)} |"

    return ("\n## Layered and unlayered stretches\n\nWindows of 25 strain from strain 50, past the early "
            "transient in which every run diffuses fastest. A window is layered when its mean layer order "
            f"exceeds {LAYERED:g}. Means ± standard errors over windows; windows of one run are not independent, "
            "so the seeds behind each group are listed.\n\n"
            + table(["windows", "n", "seeds", "D_yy", "D_zz", "N_c"],
                    [summary(layered, "layered"), summary(unlayered, "unlayered")])
            + "\n" + table(["run", "strain", "layer order", "D_yy", "D_zz", "N_c"], rows))


def main():
    head = ("Rough frictionless spheres (ε = 2×10⁻², μ = 0, φ = 0.45, Δγ = 10⁻³): windows of strain inside "
            "the 200-strain runs from placement, each analysed alone. From `windows.sh`, tabulated by "
            "`windows.py`.\n\n")
    (HERE / "windows.md").write_text(head + warmup_section() + stretches_section())
    print("windows: windows.md")


if __name__ == "__main__":
    main()
