#!/usr/bin/python3
"""The paper's example figures at phi = 0.45 for rough (eps = 2e-2) and smooth (2e-3) spheres
at mu = 0 and 0.25, from the tables validation/paper/examples.sh keeps in
validation/paper/fig9a/examples/eps-E_mu-M/ (`lubdyn analyze` over each state's seeds):

    /usr/bin/python3 validation/paper/plot_examples.py

writes, next to the fig9a campaign's figures, examples_msd.png (<Δy²> against strain, mean
over seeds, as Fig. 3a), examples_pair_correlation.png (ḡ(r, θ) about y, Fig. 5),
examples_structure_factor.png (S(q_y) against λ, Fig. 6a) and examples_C_yy.png (C_yy(τ),
mean over seeds, Fig. 8). A state not there yet is left out and named.
"""
import csv
import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

FIG9A = pathlib.Path(__file__).resolve().parent / "fig9a"
STATES = [(0.02, 0.0), (0.002, 0.0), (0.02, 0.25), (0.002, 0.25)]


def table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def per_lag_mean(t, column):
    """Mean over the runs of a per-run table, on the lags every run has."""
    runs = np.unique(t["run"])
    n = min(np.count_nonzero(t["run"] == r) for r in runs)
    values = np.array([t[column][t["run"] == r][:n] for r in runs])
    return t["lag"][t["run"] == runs[0]][:n], values.mean(axis=0)


def label(eps, mu, summary):
    return f"ε = {eps:g}, μ = {mu:g} ({summary['n_runs']} seeds)"


def main():
    present = []
    for eps, mu in STATES:
        d = FIG9A / "examples" / f"eps-{eps:g}_mu-{mu:g}"
        if (d / "analysis.json").is_file():
            present.append((eps, mu, d, json.loads((d / "analysis.json").read_text())))
        else:
            print(f"plot_examples: eps = {eps:g}, mu = {mu:g} not there yet")
    if not present:
        raise SystemExit("plot_examples: no example tables")

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for eps, mu, d, s in present:
        lag, msd = per_lag_mean(table(d / "msd.csv"), "msd_y")
        ax.loglog(lag, msd, label=label(eps, mu, s) + f", D_yy = {s['D_yy']:.3g}")
    ax.set_xlabel("strain γ")
    ax.set_ylabel("⟨Δy²⟩")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIG9A / "examples_msd.png", dpi=110)

    fig, axes = plt.subplots(1, len(present), figsize=(3.6 * len(present), 3.4), squeeze=False)
    for ax, (eps, mu, d, s) in zip(axes[0], present):
        g = table(d / "pair_correlation.csv")
        r, t = np.unique(g["r_lo"]), np.unique(g["theta_lo_deg"])
        mesh = ax.pcolormesh(np.append(t, g["theta_hi_deg"].max()), np.append(r, g["r_hi"].max()),
                             g["g"].reshape(len(r), len(t)), shading="flat", cmap="viridis", vmin=0, vmax=4)
        ax.set_ylim(1.8, g["r_hi"].max())
        ax.set_xlabel("θ about y (degrees)")
        ax.set_title(label(eps, mu, s), fontsize=8)
    axes[0, 0].set_ylabel("r")
    fig.colorbar(mesh, ax=axes[0, -1], label="ḡ(r, θ)")
    fig.tight_layout()
    fig.savefig(FIG9A / "examples_pair_correlation.png", dpi=110)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for eps, mu, d, s in present:
        sq = table(d / "structure_factor.csv")
        ax.plot(sq["wavelength"], sq["S"], "o-", ms=3, label=label(eps, mu, s) + f", S_max = {s['S_max']:.3g}")
    ax.axvspan(1.6, 2.4, color="0.9", zorder=0)
    ax.set_xscale("log")
    ax.set_xlabel("λ = 2π/q_y")
    ax.set_ylabel("S(q_y), mean over frames and seeds")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIG9A / "examples_structure_factor.png", dpi=110)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for eps, mu, d, s in present:
        lag, c = per_lag_mean(table(d / "velocity_autocorrelation.csv"), "C_yy")
        keep = lag <= 5
        ax.plot(lag[keep], c[keep], label=label(eps, mu, s))
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xlabel("τ (strain)")
    ax.set_ylabel("C_yy(τ)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIG9A / "examples_C_yy.png", dpi=110)
    print(f"plot_examples: {len(present)} states -> fig9a/examples_*.png")


if __name__ == "__main__":
    main()
