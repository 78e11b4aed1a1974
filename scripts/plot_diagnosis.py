#!/usr/bin/python3
"""The candidate charts of a pds_diagnose output directory: for each round, a bar per candidate of
its held-out reduction of the cost (the ranking's order, significant ones green), with the
reduction a candidate needs to be found. Usage: plot_diagnosis.py DIR (reads DIR/diagnosis.json,
writes DIR/plots/candidates_round<k>.png, k = 1, 2, ...)."""
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:  # no silent fallback: the report needs its plots
    sys.stderr.write("plot_diagnosis.py: matplotlib is missing (%s); install python3-matplotlib\n" % e)
    sys.exit(3)

from plot_common import output_dir, percent_text, save  # noqa: E402  (beside this script)

# Reductions below this are drawn to it (a candidate can make the cost many times worse: -2000 %),
# with the value written beside the bar; a reduction is at most 100 %.
FLOOR_PCT = -100.0


COST_NAMES = {"equation_error": "equation-error cost", "segmented": "segmented cost"}


def candidate_chart(round_, need, need_label, out):
    ranking = round_["ranking"]
    labels = [c["label"] + (" (failed)" if "failure" in c else " (not fitted: inert)" if "inert" in c else "")
              for c in ranking]
    # With the views combined the verdict reads the combined gain: it is the bar, each view's gain a mark.
    combined = any(c.get("combined_held_out_reduction_pct") is not None for c in ranking)
    key = "combined_held_out_reduction_pct" if combined else "held_out_reduction_pct"
    values = [c[key] if c.get(key) is not None else math.nan for c in ranking]
    colours = ["tab:green" if c["significant"] else ("tab:gray" if "failure" in c else "tab:blue") for c in ranking]
    fig, ax = plt.subplots(figsize=(9.5, 0.45 * max(len(ranking), 1) + 1.6))
    drawn = [max(v, FLOOR_PCT) if math.isfinite(v) else 0.0 for v in values]
    y = list(range(len(ranking)))
    ax.barh(y, drawn, color=colours)
    for k, (v, d) in enumerate(zip(values, drawn)):
        text = percent_text(v) + " %" if math.isfinite(v) else "n/a"
        ax.text(d + (1.5 if d >= 0 else -1.5), k, text, va="center", ha="left" if d >= 0 else "right", fontsize=8)
    if combined:
        views = round_.get("calibration", {}).get("views", [round_["domain"], "second"])
        for name, field, marker in ((views[0], "held_out_reduction_pct", "o"),
                                    (views[1], "second_view_held_out_reduction_pct", "x")):
            view = [max(c[field], FLOOR_PCT) if c.get(field) is not None else math.nan for c in ranking]
            ax.plot(view, y, marker, color="k", ms=4, ls="none", label="%s view alone" % name)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.axvline(need, color="tab:green", lw=1.0, ls="--", label=need_label)
    ax.set_yticks(y)
    ax.set_yticklabels(labels, fontsize=8)
    ax.invert_yaxis()  # the leader on top
    ax.set_xlim(FLOOR_PCT - 45.0, 135.0)
    cost = COST_NAMES.get(round_["domain"], "trajectory cost")
    what = "combined held-out reduction (the mean of the views', each clamped to 0-100 %)" if combined else \
        "held-out reduction of the %s" % cost
    ax.set_xlabel("%s [%%] (bars end at %g %%)" % (what, FLOOR_PCT))
    ax.set_title("Round %d: %s" % (round_["round"], round_["verdict"].replace("_", " ")), fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(axis="x", alpha=0.3)
    save(fig, out, 80)


def main():
    root, diagnosis = output_dir("plot_diagnosis.py", "pds_diagnose", "diagnosis.json")
    calibration = diagnosis.get("calibration", {})
    if calibration.get("source"):
        need = calibration["held_out_bound_pct"]
        need_label = "needed to be found: %s %% (calibrated, false-alarm rate %g)" % (percent_text(need),
                                                                                       calibration["false_alarm_rate"])
    else:
        need = diagnosis["options"]["min_held_out_reduction_pct"]
        need_label = "needed to be found: %s %% (and z >= %g)" % (percent_text(need), diagnosis["options"]["significance_z"])
    for r in diagnosis["rounds"]:
        candidate_chart(r, need, need_label, os.path.join(root, "plots", "candidates_round%d.png" % r["round"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
