#!/usr/bin/python3
"""Draw the paper's Fig. 1 (trajectories; h/2ε against θ for several δ) and Fig. 2 (|ΔU_t|,
relative speed, Ω_r, k_t|ξ| with μ|F_n| against strain for several m) from the pair.csv files
that make_figures.sh writes, one subdirectory per config."""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(directory):
    with open(os.path.join(directory, "pair.csv")) as f:
        rows = list(csv.DictReader(f))
    data = {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "regime"}
    data["regime"] = np.array([r["regime"] for r in rows])
    with open(os.path.join(directory, "summary.json")) as f:
        data["summary"] = json.load(f)
    return data


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("directory", help="output directory of make_figures.sh")
    args = parser.parse_args()
    d = lambda name: load(os.path.join(args.directory, name))

    # Fig. 1
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for tag, eps, style in [("smooth", 2e-3, "--"), ("rough", 2e-2, "-")]:
        for k, y0 in enumerate([1.0, 0.3, 0.1]):
            r = d(f"fig1a_{tag}_y{y0}")
            ax_a.plot(r["x"], r["y"], style, color="C0" if tag == "smooth" else "C3",
                      lw=1.2, label=f"ε = {eps:g}" if k == 0 else None)
        for k, dod in enumerate([0.01, 0.05, 0.15]):
            r = d(f"fig1b_{tag}_delta{dod}")
            near = r["h"] < 6 * eps
            ax_b.plot(r["theta_deg"][near], r["h"][near] / (2 * eps), style, color=f"C{k}",
                      label=f"ε = {eps:g}, δ/ε = {dod:g}")
    ax_a.set_xlabel("x (relative position)")
    ax_a.set_ylabel("y")
    ax_a.set_title("(a) relative trajectories, μ = 0")
    ax_a.legend()
    ax_b.axhline(1.0, color="m", ls="--", lw=1)
    ax_b.set_xlabel("θ (degrees)")
    ax_b.set_ylabel("h / 2ε")
    ax_b.set_ylim(0, 3)
    ax_b.set_title("(b) gap near contact for several δ")
    ax_b.legend(fontsize=7)
    fig.tight_layout()
    out1 = os.path.join(args.directory, "fig1_pair_trajectories.png")
    fig.savefig(out1, dpi=130)

    # Fig. 2
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    frictionless, frictional = d("fig2_mu0.0"), d("fig2_mu0.5")
    onset = frictional["summary"]["contact_onset_strain"]
    loss = frictional["summary"]["contact_loss_strain"]
    window = lambda r: (r["strain"] > onset - 0.3) & (r["strain"] < loss + 0.3)
    for r, label in [(frictionless, "μ = 0"), (frictional, "μ = 0.5")]:
        w = window(r)
        axes[0, 0].plot(r["strain"][w], r["dUt"][w], label=label)
        axes[0, 1].plot(r["strain"][w], r["rel_speed"][w], label=label)
        axes[1, 0].plot(r["strain"][w], r["Omega_r"][w], label=label)
    for m, tag in [(0.01, "0.01"), (2 / 7, "2_7"), (2.0, "2")]:
        r = d(f"fig2d_m{tag}")
        w = window(r)
        axes[1, 1].plot(r["strain"][w], r["kt_xi"][w], label=f"k_t|ξ|, m = {m:.3g}")
    w = window(frictional)
    axes[1, 1].plot(frictional["strain"][w], frictional["mu_Fn"][w], "k--", label="μ|F_n|")
    titles = ["(a) |ΔU_t|", "(b) |U_β − U_α|", "(c) Ω_r = Ω_α,z + Ω_β,z − 2Ω∞_z", "(d) spring and Coulomb limit"]
    for ax, title in zip(axes.flat, titles):
        ax.axvline(onset, color="0.6", lw=0.8)
        ax.axvline(loss, color="0.6", lw=0.8)
        ax.set_title(title)
        ax.set_xlabel("strain")
        ax.legend(fontsize=7)
    fig.suptitle("ε = 2×10⁻³ pair collision; contact between the grey lines")
    fig.tight_layout()
    out2 = os.path.join(args.directory, "fig2_pair_friction.png")
    fig.savefig(out2, dpi=130)
    print(f"wrote {out1} and {out2}")


if __name__ == "__main__":
    main()
