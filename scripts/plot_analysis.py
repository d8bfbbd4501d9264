#!/usr/bin/python3
"""Draw the plots of `lubdyn analyze` from the tables it wrote in DIR (the paper's figures
in parentheses): msd.png (Fig. 3a), pair_correlation.png (Fig. 5), structure_factor.png
(Figs. 6a, 7), velocity_autocorrelation.png (Fig. 8), omega_histogram.png (Fig. 11a),
slip_map.png (Fig. 12), snapshot.png (a slab |z - L/2| < 1 of the last frame in the x-y plane,
Fig. 4), layer_order.png (each frame's largest S(q_y) over 1.6 <= lambda <= 2.4 against
strain: when layers form and break), rheology.png (eta_r, N1, N2 and Pi per frame against strain,
reversed stretches shaded). Tables that are absent (e.g. no velocities) give no plot."""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def table(directory, name):
    path = os.path.join(directory, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else None


def save(fig, directory, name, written):
    fig.tight_layout()
    fig.savefig(os.path.join(directory, name), dpi=120)
    plt.close(fig)
    written.append(name)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("directory")
    args = parser.parse_args()
    d = args.directory
    with open(os.path.join(d, "analysis.json")) as f:
        summary = json.load(f)
    written = []

    msd = table(d, "msd.csv")
    if msd is not None:
        fig, ax = plt.subplots(figsize=(5, 4))
        for run in np.unique(msd["run"]):
            m = msd["run"] == run
            ax.loglog(msd["lag"][m], msd["msd_y"][m], "C0-", lw=1, alpha=0.6, label="⟨Δy²⟩" if run == 0 else None)
            ax.loglog(msd["lag"][m], msd["msd_z"][m], "C1-", lw=1, alpha=0.6, label="⟨Δz²⟩" if run == 0 else None)
        lag = msd["lag"][msd["run"] == 0]
        ax.loglog(lag, 2 * summary["D_yy"] * lag, "k--", lw=0.8, label=f"2 D_yy γ, D_yy = {summary['D_yy']:.3g}")
        ax.axvline(summary["gamma0"], color="0.5", lw=0.8)
        ax.set_xlabel("strain γ")
        ax.set_ylabel("mean-squared displacement")
        ax.legend(fontsize=8)
        save(fig, d, "msd.png", written)

    g = table(d, "pair_correlation.csv")
    if g is not None:
        r = np.unique(g["r_lo"])
        t = np.unique(g["theta_lo_deg"])
        grid = g["g"].reshape(len(r), len(t))
        fig, ax = plt.subplots(figsize=(5.5, 4))
        mesh = ax.pcolormesh(np.append(t, g["theta_hi_deg"].max()), np.append(r, g["r_hi"].max()), grid,
                             shading="flat", cmap="viridis", vmin=0, vmax=min(np.nanmax(grid), 4))
        fig.colorbar(mesh, ax=ax, label="ḡ(r, θ)")
        ax.set_xlabel("θ about y (degrees)")
        ax.set_ylabel("r")
        ax.set_ylim(1.8, g["r_hi"].max())
        save(fig, d, "pair_correlation.png", written)

    s = table(d, "structure_factor.csv")
    if s is not None:
        fig, ax = plt.subplots(figsize=(5, 4))
        ax.plot(s["wavelength"], s["S"], "o-")
        ax.axvspan(1.6, 2.4, color="0.9", zorder=0)
        ax.set_xscale("log")
        ax.set_xlabel("λ = 2π/q_y")
        ax.set_ylabel("S(q_y)")
        if summary.get("S_max") is not None:
            ax.set_title(f"S_max = {summary['S_max']:.3g} at λ = {summary['S_max_wavelength']:.3g}")
        save(fig, d, "structure_factor.png", written)

    c = table(d, "velocity_autocorrelation.csv")
    if c is not None:
        fig, ax = plt.subplots(figsize=(5, 4))
        for run in np.unique(c["run"]):
            m = c["run"] == run
            ax.plot(c["lag"][m], c["C_yy"][m], lw=1)
        ax.axhline(0, color="0.5", lw=0.8)
        ax.set_xlim(0, min(5, c["lag"].max()))
        ax.set_xlabel("τ (strain)")
        ax.set_ylabel("C_yy(τ)")
        save(fig, d, "velocity_autocorrelation.png", written)

    h = table(d, "omega_histogram.csv")
    if h is not None:
        fig, ax = plt.subplots(figsize=(5, 4))
        centres = 0.5 * (h["omega_lo"] + h["omega_hi"])
        ax.plot(centres, h["density"])
        ax.set_xlabel("Ω_z − Ω∞_z")
        ax.set_ylabel("probability density")
        if summary.get("sigma2_Omega") is not None:
            ax.set_title(f"σ_Ω² = {summary['sigma2_Omega']:.3g}")
        save(fig, d, "omega_histogram.png", written)

    m = table(d, "slip_map.csv")
    if m is not None and np.any(m["count"] > 0):
        hs = np.unique(m["h_lo"])
        ts = np.unique(m["theta_lo_deg"])
        grid = m["mean_dUt"].reshape(len(hs), len(ts))
        fig, ax = plt.subplots(figsize=(5.5, 4))
        mesh = ax.pcolormesh(np.append(ts, m["theta_hi_deg"].max()), np.append(hs, m["h_hi"].max()), grid,
                             shading="flat", cmap="magma")
        fig.colorbar(mesh, ax=ax, label="mean |ΔU_t|")
        ax.set_xlabel("in-plane angle of r_αβ (degrees)")
        ax.set_ylabel("gap h")
        save(fig, d, "slip_map.png", written)

    snap = table(d, "snapshot.csv")
    if snap is not None and summary.get("box_length"):
        box = summary["box_length"]
        slab = np.abs(snap["z"] - box / 2) < 1.0
        fig, ax = plt.subplots(figsize=(5, 5))
        radii = snap["r"] if "r" in snap else np.ones(len(snap["x"]))  # column r: unequal radii
        for x, y, a in zip(snap["x"][slab], snap["y"][slab], radii[slab]):
            ax.add_patch(plt.Circle((x, y), a, fill=False, lw=0.8))
        ax.set_xlim(0, box)
        ax.set_ylim(0, box)
        ax.set_aspect("equal")
        ax.set_xlabel("x (flow)")
        ax.set_ylabel("y (gradient)")
        ax.set_title("last frame, |z − L/2| < 1")
        save(fig, d, "snapshot.png", written)

    lo = table(d, "layer_order.csv")
    if lo is not None:
        fig, ax = plt.subplots(figsize=(5, 4))
        for run in np.unique(lo["run"]):
            m = lo["run"] == run
            ax.plot(lo["strain"][m], lo["S_peak"][m], lw=0.8)
        ax.set_yscale("log")
        ax.set_xlabel("strain since the first analysed frame")
        ax.set_ylabel("max S(q_y), 1.6 ≤ λ ≤ 2.4, per frame")
        save(fig, d, "layer_order.png", written)

    rh = table(d, "rheology.csv")
    if rh is not None:
        fig, axes = plt.subplots(2, 2, figsize=(8, 6), sharex=True)
        panels = [("eta_r", "η_r = 1 + σ_p,xy"), ("N1", "N1 = σ_xx − σ_yy"), ("N2", "N2 = σ_yy − σ_zz"),
                  ("particle_pressure", "Π = −tr σ_p / 3")]
        for ax, (key, label) in zip(axes.flat, panels):
            for run in np.unique(rh["run"]):
                m = rh["run"] == run
                ax.plot(rh["strain"][m], rh[key][m], lw=0.6, alpha=0.8)
                # Stretches of reversed shear, shaded (the stress is in the frame of forward shear).
                reversed_ = m & (rh["shear_direction"] < 0)
                if reversed_.any():
                    ax.fill_between(rh["strain"], 0, 1, where=reversed_, color="0.9", transform=ax.get_xaxis_transform())
            ax.set_ylabel(label)
        for ax in axes[1]:
            ax.set_xlabel("accumulated strain")
        save(fig, d, "rheology.png", written)

    print("wrote " + ", ".join(os.path.join(d, w) for w in written))


if __name__ == "__main__":
    main()
