#!/usr/bin/python3
"""README's figure of the physics switches: the parafoil alpha of each drop (one panel each) as
shipped and with each of the two switched the other way (the default drop has neither, the study
drops have both: the enclosed air's momentum and the apparent-mass tensor), from the
NAME_parafoil.csv and NAME_summary.json files scripts/make_physics_figure.sh has pds_sim write
(NAME: SCENARIO__SWITCH).
Usage: plot_physics_switches.py DIR OUT_PNG"""
import json
import os

from plot_common import dir_and_png_args, read_columns, save

SCENARIOS = [("v132", "default drop (config/v132.yaml)"),
             ("p3d5_study", "P3D5 study drop (config/p3d5_study.yaml)"),
             ("p3d3_study", "P3D3 study drop (config/p3d3_study.yaml)")]
SWITCHES = [("shipped", "k", "-"), ("enclosed_air", "tab:blue", "--"), ("tensor", "tab:red", ":")]
LABELS = {"v132": {"shipped": "as shipped", "enclosed_air": "+ enclosed-air momentum",
                   "tensor": "+ Lissaman-Brown apparent-mass tensor"},
          "study": {"shipped": "as shipped (both, the tensor at 0.35)", "enclosed_air": "- enclosed-air momentum",
                    "tensor": "- apparent-mass tensor"}}


def settled_alpha_deg(work, name):
    """Where pds_sim says the run settles (NAME_summary.json)."""
    with open(os.path.join(work, f"{name}_summary.json")) as f:
        return json.load(f)["settled"]["alpha_deg"]


def alpha_series(path):
    data = read_columns(path, ["time_s", "alpha_deg"])
    return data["time_s"], data["alpha_deg"]


def main(work, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(SCENARIOS), 1, figsize=(9, 8.5), sharex=True)
    for ax, (scenario, title) in zip(axes, SCENARIOS):
        labels = LABELS["v132" if scenario == "v132" else "study"]
        for key, color, style in SWITCHES:
            name = f"{scenario}__{key}"
            label = labels[key]
            t, a = alpha_series(os.path.join(work, f"{name}_parafoil.csv"))
            t = [x - t[0] for x in t]  # the runs start at deployment start
            ax.plot(t, a, color=color, linestyle=style, linewidth=1.2,
                    label=f"{label}: settles at {settled_alpha_deg(work, name):.1f}°")
        ax.set_title(title, fontsize=10)
        ax.set_ylabel("parafoil alpha [deg]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel("time since deployment start [s] (the study drops start 104 s after release)")
    save(fig, out_png, 110)


if __name__ == "__main__":
    main(*dir_and_png_args(__doc__))
