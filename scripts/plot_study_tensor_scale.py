#!/usr/bin/python3
"""README's figure of the study model's apparent-mass scale: where each study drop settles against
the scale k on Lissaman and Brown's tensor (the sweeps DIR/p3d5_study/, DIR/p3d3_study/, with the
spread over the last 10 s as a band), and P3D3's parafoil alpha at four scales
(DIR/p3d3_study__kK_parafoil.csv), as scripts/make_study_tensor_figure.sh has pds_sweep and pds_sim
write them.
Usage: plot_study_tensor_scale.py DIR OUT_PNG"""
import os

from plot_common import dir_and_png_args, read_columns, save

SHIPPED_K = 0.35  # config/v132_study.yaml
DROPS = [("p3d5_study", "P3D5 (the study: 8.5-9°)", "tab:blue"),
         ("p3d3_study", "P3D3 (the study: 49-50°)", "tab:red")]
RUNS = [("0", "k = 0", "tab:gray"), ("0.35", "k = 0.35 (shipped)", "k"),
        ("0.7", "k = 0.7", "tab:orange"), ("1.0", "k = 1 (Lissaman-Brown)", "tab:purple")]


def main(work, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 8))
    for drop, label, color in DROPS:
        d = read_columns(os.path.join(work, drop, "results.csv"),
                         ["effects.apparent_mass.k", "settled_alpha_deg", "alpha_spread_deg"])
        k, a, s = d["effects.apparent_mass.k"], d["settled_alpha_deg"], d["alpha_spread_deg"]
        top.plot(k, a, "o-", color=color, markersize=3, linewidth=1, label=label)
        top.fill_between(k, [x - y / 2 for x, y in zip(a, s)], [x + y / 2 for x, y in zip(a, s)],
                         color=color, alpha=0.25, linewidth=0)
    for lo, hi in ((8.5, 9.0), (49.0, 50.0)):
        top.axhspan(lo, hi, color="tab:green", alpha=0.15, linewidth=0)
    top.axvline(SHIPPED_K, color="k", linestyle=":", linewidth=1)
    top.set_xlabel("k: scale on Lissaman and Brown's apparent-mass tensor (effects.apparent_mass.k)")
    top.set_ylabel("settled parafoil alpha [deg]\n(band: spread over the last 10 s)")
    top.set_title("Where the study drops settle (green: the study's bands; dotted: shipped)", fontsize=10)
    top.grid(alpha=0.3)
    top.legend(fontsize=8, loc="center right")
    for key, label, color in RUNS:
        d = read_columns(os.path.join(work, f"p3d3_study__k{key}_parafoil.csv"), ["time_s", "alpha_deg"])
        t0 = d["time_s"][0]
        bottom.plot([t - t0 for t in d["time_s"]], d["alpha_deg"], color=color, linewidth=1, label=label)
    bottom.set_xlabel("time since deployment start [s]")
    bottom.set_ylabel("parafoil alpha [deg]")
    bottom.set_title("P3D3 study drop", fontsize=10)
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize=8, loc="upper right")
    save(fig, out_png, 110)


if __name__ == "__main__":
    main(*dir_and_png_args(__doc__))
