#!/usr/bin/python3
"""Draws the plots of a pds_compare run: reads DIR/comparison.json and the aligned-channel CSVs it
names, writes every PNG listed under flights[i].plots. Called by pds_compare with the (staging) DIR.

Channel plots: model against flight with the stages shaded, residual (model - flight) below.
Coefficient plots: C_L, C_D and Cm_conf against parafoil alpha, flight-derived against the model's
(reduced from the simulated drop, and the aero table).
Alpha sources: the flight's parafoil alpha from the true parafoil pitch and from the vehicle pitch (the
study's formula as written) together, the relative yaw that parts them below, gaps in the wind shaded."""
import array
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # no silent fallback: the report needs its plots
    sys.stderr.write("plot_comparison.py: matplotlib is missing (%s); install python3-matplotlib\n" % e)
    sys.exit(3)

from plot_common import output_dir, save, wrapped  # noqa: E402  (beside this script)

MODEL_COLOURS = ["tab:blue", "tab:red"]
STAGE_COLOURS = ["tab:gray", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive",
                 "tab:cyan", "tab:blue", "tab:red"]


def read_csv(path):
    with open(path, newline="") as f:
        rows = [line for line in f if not line.startswith("#")]
    reader = csv.reader(rows)
    header = next(reader)
    # Packed doubles, not lists of float objects: a long record's columns cost 8 bytes a value, not 32.
    cols = {h: array.array("d") for h in header}
    for row in reader:
        for h, v in zip(header, row):
            cols[h].append(float(v) if v != "" else math.nan)
    return cols


DEPLOYMENT_WINDOW_S = 30.0  # the right-hand panels: the first seconds after deployment start, where the stages happen


def shade_stages(ax, starts, t_end):
    """The stages shaded and numbered; `starts` and the axis are in record time (since vehicle release)."""
    for k, t0 in enumerate(starts):
        t1 = starts[k + 1] if k + 1 < len(starts) else t_end
        if k % 2 == 0:
            ax.axvspan(t0, t1, color="0.92", zorder=0)
        ax.text(t0, 1.0, " %d" % (k + 1), transform=ax.get_xaxis_transform(), va="top", fontsize=8, color="0.4",
                clip_on=True)


def channel_plot(spec, flight, data, channels, out):
    """The whole drop on the left, the deployment window (the first DEPLOYMENT_WINDOW_S after deployment
    start) on the right; the time axis is the records' time_s (since vehicle release)."""
    name = spec["channel"]
    info = channels[name]
    t = data["time_s"]
    deployment = flight["deployment_start_s"]
    fig, axes = plt.subplots(2, 2, sharex="col", sharey="row", figsize=(12, 5.2),
                             gridspec_kw={"height_ratios": [3, 1.3], "width_ratios": [1.5, 1]})
    used = data[name + "_used"]
    fl = data[name + "_flight"]
    for col in (0, 1):
        top, bottom = axes[0][col], axes[1][col]
        for ax in (top, bottom):
            shade_stages(ax, flight["stage_starts_s"], t[-1])
            ax.axvline(deployment, color="0.3", lw=0.8, ls="--", zorder=1,
                       label="deployment start" if ax is top else None)
        top.plot(t, fl, color="0.6", lw=0.8, label="flight (not compared)" if 0 in used else "flight")
        if 0 in used and 1 in used:
            top.plot(t, [v if u == 1 else math.nan for v, u in zip(fl, used)], color="k", lw=0.9,
                     label="flight (compared)")
        for m, model in enumerate(flight["models"]):
            colour = MODEL_COLOURS[m % len(MODEL_COLOURS)]
            top.plot(t, data["%s_model%d" % (name, m)], color=colour, lw=1.1, label=model["label"])
            bottom.plot(t, data["%s_residual%d" % (name, m)], color=colour, lw=0.8)
        bottom.axhline(0.0, color="k", lw=0.6)
        if not any(v == v for m in range(len(flight["models"])) for v in data["%s_residual%d" % (name, m)]):
            bottom.set_ylim(-1.0, 1.0)  # no residual at all: say so rather than scale an empty axis
            bottom.text(0.5, 0.75, "no sample compared (see the channel table)", transform=bottom.transAxes,
                        ha="center", va="center", fontsize=8, color="0.3")
        bottom.set_xlabel(spec["x_label"])
    window_end = deployment + DEPLOYMENT_WINDOW_S
    axes[0][0].set_title("whole drop", fontsize=9)
    axes[0][1].set_title("deployment window: the first %g s after deployment start (t = %g s)"
                         % (DEPLOYMENT_WINDOW_S, deployment), fontsize=9)
    axes[0][1].set_xlim(deployment, min(window_end, t[-1]) if len(t) and t[-1] > deployment else window_end)
    axes[0][0].set_ylabel(wrapped(spec["y_label"]))
    axes[1][0].set_ylabel("model \u2212 flight" + ("" if info["unit"] == "-" else " [%s]" % info["unit"]))
    axes[0][0].legend(fontsize=8, loc="best")
    fig.suptitle(spec["title"], fontsize=10)
    save(fig, out, 80)


def by_stage(data, x, y, mask=None):
    groups = {}
    for i, (a, b, s) in enumerate(zip(data[x], data[y], data["stage"])):
        if math.isnan(a) or math.isnan(b) or (mask is not None and data[mask][i] != 1):
            continue
        groups.setdefault(int(s), ([], []))
        groups[int(s)][0].append(a)
        groups[int(s)][1].append(b)
    return groups


def coefficient_plot(spec, flight, data, table, out):
    coeff = spec["channel"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for m, model in enumerate(flight["models"]):
        pts = by_stage(data, "alpha_parafoil_model%d" % m, "%s_model%d" % (coeff, m))
        xs = [a for g in pts.values() for a in g[0]]
        ys = [b for g in pts.values() for b in g[1]]
        ax.plot(xs, ys, ".", ms=1.5, color=MODEL_COLOURS[m % 2], alpha=0.5, label="%s (reduced)" % model["label"])
    for s, (xs, ys) in sorted(by_stage(data, "alpha_parafoil_flight", coeff + "_flight", coeff + "_used").items()):
        ax.plot(xs, ys, "o", ms=2.2, color=STAGE_COLOURS[s % len(STAGE_COLOURS)],
                label="flight, " + ("pre-deployment" if s == 0 else "stage %d" % s))
    if table:
        ax.plot(table["alpha_deg"], table[coeff], "k-", lw=1.6, label="model table")
    ax.set_xlabel(spec["x_label"])
    ax.set_ylabel(wrapped(spec["y_label"]))
    ax.set_title(spec["title"], fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, markerscale=3, loc="best")
    save(fig, out, 90)


def cm_conf_plot(spec, flight, data, table, out):
    fig, ax = plt.subplots(figsize=(8, 5))
    for s, (xs, ys) in sorted(by_stage(data, "alpha_parafoil_flight", "flight_cm_conf").items()):
        ax.plot(xs, ys, "o", ms=2.2, color=STAGE_COLOURS[s % len(STAGE_COLOURS)],
                label="flight C_L, C_D with table C_M, " + ("pre-deployment" if s == 0 else "stage %d" % s))
    if table:
        ax.plot(table["alpha_deg"], table["cm_conf"], "k-", lw=1.6, label="model table")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(spec["x_label"])
    ax.set_ylabel(wrapped(spec["y_label"]))
    ax.set_title(spec["title"], fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, markerscale=3, loc="best")
    save(fig, out, 90)


def shade_flagged(ax, t, flags, colour, label):
    """Shades the runs of samples where flags == 1."""
    start = None
    for k, f in enumerate(list(flags) + [0]):
        if f == 1 and start is None:
            start = k
        elif f != 1 and start is not None:
            ax.axvspan(t[start], t[min(k, len(t) - 1)], color=colour, alpha=0.35, lw=0, zorder=0,
                       label=label if label else None)
            label = None
            start = None


def alpha_sources_plot(spec, flight, data, channels, pitch_source, out):
    """The flight's parafoil alpha from the vehicle pitch (the study's formula as written) and from the
    true parafoil pitch (-gamma + true pitch - rigging - hanging, the same offsets), plus the one in use
    when it is neither; whole drop and deployment window; relative yaw below."""
    t = data["time_s"]
    deployment = flight["deployment_start_s"]
    literal = data["alpha_parafoil_vehicle_pitch_flight"]
    # Both alphas subtract the same rigging and hanging angles from -gamma + a pitch.
    corrected = [a - p + q for a, p, q in zip(literal, data["vehicle_pitch_flight"], data["true_parafoil_pitch_flight"])]
    fig, axes = plt.subplots(2, 2, sharex="col", sharey="row", figsize=(12, 5.2),
                             gridspec_kw={"height_ratios": [3, 1.3], "width_ratios": [1.5, 1]})
    in_use = " (in use)"
    for col in (0, 1):
        top, bottom = axes[0][col], axes[1][col]
        for ax in (top, bottom):
            shade_stages(ax, flight["stage_starts_s"], t[-1])
            ax.axvline(deployment, color="0.3", lw=0.8, ls="--", zorder=1)
        shade_flagged(top, t, data["wind_filled"], "tab:cyan", "wind interpolated or held" if col == 0 else None)
        top.plot(t, literal, color="tab:orange", lw=0.9, label="from the vehicle pitch (the study's formula)" +
                 (in_use if pitch_source == "vehicle_pitch" else ""))
        top.plot(t, corrected, color="k", lw=0.9, label="from the true parafoil pitch" +
                 (in_use if pitch_source == "true_parafoil_pitch" else ""))
        if pitch_source not in ("vehicle_pitch", "true_parafoil_pitch"):
            top.plot(t, data["alpha_parafoil_flight"], color="tab:blue", lw=0.9, label="%s%s" % (pitch_source, in_use))
        bottom.plot(t, data["relative_yaw_flight"], color="tab:purple", lw=0.8)
        bottom.axhline(0.0, color="k", lw=0.6)
        bottom.set_xlabel(spec["x_label"])
    axes[0][0].set_title("whole drop", fontsize=9)
    axes[0][1].set_title("deployment window: the first %g s after deployment start" % DEPLOYMENT_WINDOW_S, fontsize=9)
    axes[0][1].set_xlim(deployment, min(deployment + DEPLOYMENT_WINDOW_S, t[-1]) if len(t) and t[-1] > deployment
                        else deployment + DEPLOYMENT_WINDOW_S)
    axes[0][0].set_ylabel(wrapped(spec["y_label"]))
    axes[1][0].set_ylabel(wrapped(channels["relative_yaw"]["axis_label"]))
    axes[0][0].legend(fontsize=8, loc="best")
    fig.suptitle(spec["title"], fontsize=10)
    save(fig, out, 80)


def main():
    root, run = output_dir("plot_comparison.py", "pds_compare", "comparison.json")
    channels = {c["name"]: c for c in run["channels"]}
    for flight in run["flights"]:
        data = read_csv(os.path.join(root, flight["aligned_csv"]))
        table = read_csv(os.path.join(root, flight["table_csv"])) if flight["table_csv"] else None
        for spec in flight["plots"]:
            out = os.path.join(root, spec["file"])
            if spec["kind"] == "channel":
                channel_plot(spec, flight, data, channels, out)
            elif spec["kind"] == "coefficient":
                coefficient_plot(spec, flight, data, table, out)
            elif spec["kind"] == "alpha_sources":
                alpha_sources_plot(spec, flight, data, channels, run["options"]["parafoil_pitch"], out)
            else:
                cm_conf_plot(spec, flight, data, table, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
