#!/usr/bin/python3
"""The plot of a pds_yaw_fit output directory: each flight's relative yaw over the swing's window,
the flight against the model as given and the model with the fitted weathercock and twist.
Usage: plot_vehicle_yaw.py DIR (reads DIR/vehicle_yaw.json and DIR/vehicle_yaw.csv, writes
DIR/plots/relative_yaw.png)."""
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import output_dir, save  # noqa: E402  (beside this script)


def main():
    root, fit = output_dir("plot_vehicle_yaw.py", "pds_yaw_fit", "vehicle_yaw.json")
    rows = {}
    with open(os.path.join(root, "vehicle_yaw.csv")) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows.setdefault(r["flight"], []).append(r)
    flights = fit["flights"]
    fig, axes = plt.subplots(len(flights), 1, figsize=(9, 3.2 * len(flights)), squeeze=False)
    for ax, fl in zip(axes[:, 0], flights):
        rs = rows.get(fl["id"], [])
        t = [float(r["t_rel_s"]) for r in rs]
        for key, style, label in [("flight_deg", "k-", "flight"),
                                  ("before_deg", "--", "model as given (RMS error %.1f deg)" % fl["rms_before_deg"]),
                                  ("after_deg", "-", "model fitted (RMS error %.1f deg)" % fl["rms_after_deg"])]:
            ax.plot(t, [float(r[key]) for r in rs], style, label=label, lw=1.2)
        ax.set_title("%s: twist %.0f deg, %.0f deg/s at release" % (
            fl["name"], fl["twist_deg"]["fitted"], fl["twist_rate_dps"]["fitted"]), fontsize=10)
        ax.set_ylabel("relative yaw [deg]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("time since deployment start [s]")
    k = fit["yaw_moment_m3_per_rad"]
    fig.suptitle("vehicle weathercock %.1f m^3/rad (C_n_beta S l), yaw damping %.0f m^4" % (
        k["fitted"], fit["yaw_damping_m4"]["fitted"]), fontsize=11)
    save(fig, os.path.join(root, "plots", "relative_yaw.png"), 90)


if __name__ == "__main__":
    main()
