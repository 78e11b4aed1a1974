#!/usr/bin/python3
"""Plots of a pds_fit output directory: CL, CD, CM and Cm_conf against alpha (prior, fitted with a
+-2 sigma band, the alpha ranges each flight visited shaded, fitted breakpoints marked) and the
cost history. Usage: plot_fit.py DIR (reads DIR/fit.json and DIR/curves.csv, writes DIR/plots/)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import save, wrapped  # noqa: E402  (beside this script)

COLORS = ["tab:green", "tab:orange", "tab:purple", "tab:brown"]


def main(out):
    with open(os.path.join(out, "fit.json")) as f:
        fit = json.load(f)
    with open(os.path.join(out, "curves.csv")) as f:
        rows = list(csv.DictReader(f))
    alpha = [float(r["alpha_deg"]) for r in rows]

    def col(name):
        return [float(r[name]) if r[name] != "" else float("nan") for r in rows]

    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    for name in ["CL", "CD", "CM", "Cm_conf"]:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for k, fr in enumerate(fit["visited_alpha_ranges"]):
            for i, (lo, hi) in enumerate(fr["alpha_deg"]):
                ax.axvspan(lo, hi, color=COLORS[k % len(COLORS)], alpha=0.15,
                           label=("visited: " + fr["flight"]) if i == 0 else None)
        prior, fitted, sigma = col(name + "_prior"), col(name + "_fitted"), col(name + "_sigma")
        ax.plot(alpha, prior, "k--", label="prior")
        ax.plot(alpha, fitted, "b-", label="fitted (" + fit["method"] + ")")
        if any(s == s for s in sigma):
            lo = [v - 2 * s for v, s in zip(fitted, sigma)]
            hi = [v + 2 * s for v, s in zip(fitted, sigma)]
            ax.fill_between(alpha, lo, hi, color="b", alpha=0.2, label="+-2 sigma")
        if name != "Cm_conf":
            pts = [c for c in fit["coefficients"] if c["name"].startswith(name + "@")]
            fx = [c["alpha_deg"] for c in pts if c["fitted_flag"]]
            fy = [c["fitted"] for c in pts if c["fitted_flag"]]
            ux = [c["alpha_deg"] for c in pts if c["selected"] and not c["visited"]]
            uy = [c["prior"] for c in pts if c["selected"] and not c["visited"]]
            ax.plot(fx, fy, "bo", ms=4, label="fitted breakpoints")
            if ux:
                ax.plot(ux, uy, "x", color="gray", label="unvisited (prior kept)")
        else:
            ax.axhline(0.0, color="gray", lw=0.5)
            for t in fit["trims"]["fitted"]:
                ax.plot([t["alpha_deg"]], [0.0], "bo" if t["stable"] else "bs", mfc="b" if t["stable"] else "none")
        ax.set_xlabel(fit["plot_labels"]["alpha"])
        ax.set_ylabel(wrapped(fit["plot_labels"]["y"][name]))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, os.path.join(out, "plots", name + ".png"), 90)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    h = fit["cost_history"]
    ax.plot([p["simulations"] for p in h], [p["cost"] for p in h], "o-", ms=3)
    ax.set_xlabel("simulations")
    ax.set_ylabel("trajectory cost, sum over the flights")
    ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    save(fig, os.path.join(out, "plots", "cost.png"), 90)


if __name__ == "__main__":
    main(sys.argv[1])
