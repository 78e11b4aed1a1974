#!/usr/bin/python3
"""README's figure of the elastic lines and the vehicle's roll: the default drop's line tension and
stretch over its first 30 s with rigid and elastic lines, and the relative roll of P3D5's config
with its fitted weathercock and twist, from the NAME_parafoil.csv files scripts/make_lines_figure.sh
has pds_sim write (NAME: DROP__VARIANT).
Usage: plot_lines_and_roll.py DIR OUT_PNG"""
import os

from plot_common import dir_and_png_args, read_columns, save

LINES = [("rigid", "rigid lines", "k", "-"),
         ("k1e6", "elastic, 10⁶ N/m", "tab:blue", "--"),
         ("k2e5", "elastic, 2·10⁵ N/m", "tab:red", ":")]
ROLL = [("roll2e5", "roll free, 2·10⁵ N m/rad", "tab:blue", "--"),
        ("roll0", "roll free, no roll spring", "tab:red", ":")]
WINDOW_S = 30.0


def kilo_text(v_n):
    """A force in kN with two decimals, never "-0.00" (slack lines' zero)."""
    s = "%.2f" % (v_n / 1e3)
    return "0.00" if s == "-0.00" else s


def series(work, name, columns):
    """The columns of NAME_parafoil.csv, time since the run's start (deployment start) first, over
    WINDOW_S."""
    data = read_columns(os.path.join(work, f"{name}_parafoil.csv"), ["time_s"] + columns)
    t0 = data["time_s"][0]
    keep = [i for i, t in enumerate(data["time_s"]) if t - t0 <= WINDOW_S]
    return [[data["time_s"][i] - t0 for i in keep]] + [[data[c][i] for i in keep] for c in columns]


def main(work, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (tension, stretch, roll) = plt.subplots(3, 1, figsize=(9, 8.5), sharex=True)
    for key, label, color, style in LINES:
        t, T, s = series(work, f"v132__{key}", ["line_tension_n", "line_stretch_m"])
        tension.plot(t, [x / 1e3 for x in T], color=color, linestyle=style, linewidth=1.2,
                     label=f"{label}: peak {max(T) / 1e3:.1f} kN, least {kilo_text(min(T))} kN")
        if key != "rigid":
            stretch.plot(t, s, color=color, linestyle=style, linewidth=1.2, label=label)
    tension.axhline(0.0, color="0.5", linewidth=0.8)
    tension.set_title("default drop (config/v132.yaml): line tension (rigid lines push below 0)", fontsize=10)
    tension.set_ylabel("line tension [kN]")
    stretch.set_title("default drop: stretch of the elastic lines (below 0: slack)", fontsize=10)
    stretch.set_ylabel("stretch [m]")
    for key, label, color, style in ROLL:
        t, r = series(work, f"p3d5__{key}", ["rel_roll_deg"])
        roll.plot(t, r, color=color, linestyle=style, linewidth=1.2,
                  label=f"{label}: largest {max(abs(x) for x in r):.1f}°")
    t, y = series(work, "p3d5__locked", ["rel_yaw_deg"])
    roll.plot(t, [x / 10.0 for x in y], color="0.6", linewidth=1.0, label="relative yaw / 10 (roll locked)")
    roll.set_title("P3D5 config with its fitted weathercock and 68° twist at release: relative roll", fontsize=10)
    roll.set_ylabel("relative roll [deg]")
    roll.set_xlabel("time since deployment start [s] (both drops' runs start there)")
    for ax in (tension, stretch, roll):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    save(fig, out_png, 110)


if __name__ == "__main__":
    main(*dir_and_png_args(__doc__))
