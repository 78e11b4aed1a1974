#!/usr/bin/python3
"""Plots and report.html of a pds_sweep output directory.

Usage: plot_sweep.py DIR   (DIR holds results.csv and summary.json, written by pds_sweep)

Writes DIR/plots/*.png and DIR/report.html: the trim map of the first two grid axes, the
acceptable (low-trim) range of every grid axis, the load envelopes, the combined-stages
comparison, and for Monte Carlo studies the distributions of trim and loads.
"""
import csv
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

OUTCOME_COLOURS = {"low": "tab:green", "high": "tab:red", "diverged": "black", "invalid": "tab:gray"}
LOADS = [("peak_line_load_n", "peak line load (kN)", 1e-3),
         ("peak_line_load_stage1_n", "peak line load in stage 1 (kN)", 1e-3),
         ("peak_q_area_n", "peak q S' (kN)", 1e-3),
         ("peak_load_factor_g", "peak load factor (g)", 1.0)]
MAX_LINES = 10


def number(text):
    if text is None or text == "":
        return math.nan
    return float(text)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def outcome(row):
    if row["status"] != "ok":
        return row["status"]
    return row.get("trim") or "ok"


def fmt(v, digits=4):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


class Report:
    def __init__(self, out_dir):
        self.dir = out_dir
        self.summary = json.load(open(os.path.join(out_dir, "summary.json")))
        self.rows = read_rows(os.path.join(out_dir, "results.csv"))
        self.params = self.summary["parameters"]
        # Axis labels for people, made by pds_sweep from the parameter paths (parameterLabel).
        self.label = self.summary.get("parameter_labels", {})
        self.variants = self.summary["variants"]
        self.split = self.summary["trim_split_alpha_deg"]
        self.trims = self.summary.get("table_trims", [])
        self.has = set(self.rows[0].keys()) if self.rows else set()
        self.sections = []  # (title, [png], [html paragraphs])
        os.makedirs(os.path.join(out_dir, "plots"), exist_ok=True)

    def rows_of(self, variant):
        return [r for r in self.rows if r["variant"] == variant]

    def save(self, fig, name):
        rel = f"plots/{name}.png"
        fig.savefig(os.path.join(self.dir, rel), dpi=110, bbox_inches="tight")
        plt.close(fig)
        return rel

    def trim_lines(self, ax):
        for t in self.trims:
            ax.axhline(t["alpha_deg"], color="0.6", lw=0.8, ls="-" if t["stable"] else ":")
        ax.axhline(self.split, color="tab:purple", lw=0.8, ls="--", label=f"low/high split {self.split:g} deg")

    # ---- 2-D trim map ----
    def trim_map(self):
        axes = self.summary.get("axes", {}).get("base", [])
        if self.summary["kind"] != "grid" or len(axes) < 2 or "settled_alpha_deg" not in self.has:
            return
        px, py = self.params[0], self.params[1]
        xs = sorted({number(r[px]) for r in self.rows})
        ys = sorted({number(r[py]) for r in self.rows})
        pngs = []
        for variant in self.variants:
            rows = self.rows_of(variant)
            # Other axes held at their first value.
            fixed = {p: number(rows[0][p]) for p in self.params[2:]} if rows else {}
            rows = [r for r in rows if all(number(r[p]) == v for p, v in fixed.items())]
            grid = [[math.nan] * len(xs) for _ in ys]
            bad = []
            for r in rows:
                i, j = ys.index(number(r[py])), xs.index(number(r[px]))
                if r["status"] == "ok":
                    grid[i][j] = number(r["settled_alpha_deg"])
                else:
                    bad.append((number(r[px]), number(r[py]), r["status"]))
            fig, ax = plt.subplots(figsize=(7.5, 5.5))
            mesh = ax.pcolormesh(edges(xs), edges(ys), grid, cmap="coolwarm", vmin=0, vmax=60, shading="flat")
            fig.colorbar(mesh, ax=ax, label="settled parafoil alpha (deg)")
            if len(xs) > 1 and len(ys) > 1:
                ax.contour(xs, ys, grid, levels=[self.split], colors="k", linewidths=1.5)
            for status in ("diverged", "invalid"):
                pts = [(x, y) for x, y, s in bad if s == status]
                if pts:
                    ax.scatter([p[0] for p in pts], [p[1] for p in pts], marker="x" if status == "diverged" else "s",
                               color=OUTCOME_COLOURS[status], label=status, zorder=3)
            own = self.scenario_point(variant)
            if own and px in own["values"] and py in own["values"]:
                ax.scatter([own["values"][px]], [own["values"][py]], marker="*", s=220, color="gold",
                           edgecolors="k", zorder=4, label=f"the scenario itself ({self.summary['scenario']}): "
                           f"{own['outcome']}")
            ax.set_xlabel(self.label.get(px, px))
            ax.set_ylabel(self.label.get(py, py))
            title = f"settled trim ({variant}); black line: {self.split:g} deg low/high boundary"
            if fixed:
                title += "\n" + ", ".join(f"{k} = {v:g}" for k, v in fixed.items())
            ax.set_title(title)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(loc="best", fontsize=8)
            pngs.append(self.save(fig, f"trim_map_{variant}"))
        notes = [f"Settled parafoil alpha over {html.escape(px)} and {html.escape(py)}: blue is the "
                 "low trim, red the high trim. Crosses mark runs that diverged, squares invalid runs."]
        notes += [t for t in map(self.scenario_point_text, self.variants) if t]
        self.sections.append(("Trim map", pngs, notes))

    def scenario_point(self, variant):
        """summary.json's scenario_point of a variant (None for Monte Carlo or an axis the scenario has no value for)."""
        return (self.summary.get("scenario_point") or {}).get(variant)

    def scenario_point_text(self, variant):
        """Where the scenario itself sits (the star) and how far each way its trim changes."""
        own = self.scenario_point(variant)
        if not own:
            return ""
        where = ", ".join(f"{html.escape(self.label.get(p, p))} = {fmt(v, 6)}" for p, v in own["values"].items())
        text = (f"The star is the scenario itself ({html.escape(self.summary['scenario'])}, {variant}): {where}"
                f"{'' if own['inside_grid'] else ' (outside the grid)'}; the grid point nearest it settles "
                f"<b>{html.escape(own['outcome'])}</b>.")
        for p, ways in own["boundaries"].items():
            found = [f"turns {html.escape(b['outcome'])} {fmt(b['distance'], 3)} {w} "
                     f"(boundary {fmt(b['boundary'], 6)})" for w, b in ways.items() if b]
            text += (f" Along {html.escape(self.label.get(p, p))}: " +
                     ("; ".join(found) if found else "the same outcome over the whole grid") + ".")
        return text

    # ---- 1-D acceptable ranges ----
    def acceptable_ranges(self):
        if self.summary["kind"] != "grid" or "settled_alpha_deg" not in self.has:
            return
        for a, axis in enumerate(self.summary["axes"]["base"]):
            p = axis["parameter"]
            fig, ax = plt.subplots(figsize=(7.5, 4.5))
            self.trim_lines(ax)
            for variant in self.variants:
                lines = self.lines_along(p, self.rows_of(variant))
                for k, (label, rows) in enumerate(lines):
                    rows = sorted((r for r in rows if r["status"] != "invalid"), key=lambda r: number(r[p]))
                    if not rows:
                        continue
                    x = [number(r[p]) for r in rows]
                    y = [number(r["settled_alpha_deg"]) for r in rows]
                    colour = (plt.cm.viridis(k / max(1, len(lines) - 1)) if len(lines) > 1
                              else "0.3" if variant == "base" else "tab:blue")
                    ax.plot(x, y, "-" if variant == "base" else "--", lw=1, color=colour,
                            label=" ".join(t for t in (variant if len(self.variants) > 1 else "", label) if t) or None)
                    ax.scatter(x, [v if math.isfinite(v) else self.split for v in y],
                               c=[OUTCOME_COLOURS.get(outcome(r), "k") for r in rows], s=18, zorder=3)
            notes = []
            for iv in axis["low_everywhere"]:
                ax.axvspan(iv["from"], iv["to"], color="tab:green", alpha=0.12)
                notes.append(range_text(p, iv))
            ax.set_xlabel(self.label.get(p, p))
            ax.set_ylabel("settled parafoil alpha (deg)")
            ax.set_title(f"low trim along {self.label.get(p, p)}" + ("" if len(self.params) == 1 else " (green: low in every slice)"))
            ax.legend(loc="best", fontsize=8)
            png = self.save(fig, f"range_{a}")
            if not notes:
                notes = [f"No value of {html.escape(p)} gives the low trim everywhere."]
            self.sections.append((f"Acceptable range of {p}", [png], notes))

    def lines_along(self, p, rows):
        """Runs grouped by the values of the other parameters (one curve each, at most MAX_LINES)."""
        others = [q for q in self.params if q != p]
        groups = {}
        for r in rows:
            groups.setdefault(tuple(number(r[q]) for q in others), []).append(r)
        keys = sorted(groups)
        if len(keys) > MAX_LINES:
            step = math.ceil(len(keys) / MAX_LINES)
            keys = keys[::step]
        return [(", ".join(f"{self.label.get(q, q)} = {v:g}" for q, v in zip(others, k)), groups[k]) for k in keys]

    # ---- load envelopes ----
    def load_envelopes(self):
        loads = [l for l in LOADS if l[0] in self.has]
        if not loads:
            return
        if self.summary["kind"] != "grid":
            fig, axs = plt.subplots(1, len(loads), figsize=(4.2 * len(loads), 3.8), squeeze=False)
            for ax, (col, label, scale) in zip(axs[0], loads):
                for variant in self.variants:
                    v = [number(r[col]) * scale for r in self.rows_of(variant) if r["status"] == "ok"]
                    ax.hist(v, bins=30, alpha=0.6, label=variant)
                ax.set_xlabel(label)
                ax.set_ylabel("runs")
                ax.legend(fontsize=8)
            self.sections.append(("Load distributions", [self.save(fig, "loads_hist")], [self.envelope_table()]))
            return
        pngs = []
        for a, p in enumerate(self.params):
            fig, axs = plt.subplots(len(loads), 1, figsize=(7.5, 2.6 * len(loads)), sharex=True, squeeze=False)
            for ax, (col, label, scale) in zip(axs[:, 0], loads):
                for variant in self.variants:
                    by = {}
                    for r in self.rows_of(variant):
                        if r["status"] == "ok":
                            by.setdefault(number(r[p]), []).append(number(r[col]) * scale)
                    x = sorted(by)
                    colour = "0.3" if variant == "base" else "tab:blue"
                    ax.plot(x, [max(by[v]) for v in x], "-o", ms=3, color=colour, label=f"{variant} max")
                    if len(self.params) > 1:
                        ax.fill_between(x, [min(by[v]) for v in x], [max(by[v]) for v in x], color=colour, alpha=0.15)
                ax.set_ylabel(label)
                ax.legend(fontsize=8)
            axs[-1, 0].set_xlabel(self.label.get(p, p))
            axs[0, 0].set_title(f"load envelope along {self.label.get(p, p)}" + (" (band: min..max over the other parameters)"
                                                              if len(self.params) > 1 else ""))
            pngs.append(self.save(fig, f"loads_{a}"))
        self.sections.append(("Load envelopes", pngs, [self.envelope_table()]))

    def envelope_table(self):
        out = ["<table><tr><th>variant</th><th>quantity</th><th>min</th><th>p50</th><th>p95</th><th>max</th>"
               "<th>run of max</th></tr>"]
        for variant, env in self.summary["load_envelope"].items():
            for q, s in env.items():
                if s:
                    out.append(f"<tr><td>{variant}</td><td>{q}</td><td>{fmt(s['min'])}</td><td>{fmt(s['p50'])}</td>"
                               f"<td>{fmt(s['p95'])}</td><td>{fmt(s['max'])}</td><td>{s['max_run']}</td></tr>")
        return "".join(out) + "</table>"

    # ---- combined stages ----
    def combined(self):
        cmp_ = self.summary.get("combined_comparison")
        if not cmp_:
            return
        base, comb = self.rows_of("base"), self.rows_of("combined")
        pairs_of = [(col, label) for col, label in (("peak_line_load_n", "peak line load"),
                                                    ("peak_line_load_stage1_n", "peak line load in stage 1"))
                    if col in self.has]
        fig, axs = plt.subplots(1, 2 + len(pairs_of), figsize=(4.6 * (2 + len(pairs_of)), 4.2))
        outcomes = ["low", "high", "diverged", "invalid"]
        counts = self.summary["counts"]
        for k, variant in enumerate(self.variants):
            axs[0].bar([i + 0.4 * k for i in range(len(outcomes))], [counts[variant][o] for o in outcomes], width=0.4,
                       label=variant)
        axs[0].set_xticks([i + 0.2 for i in range(len(outcomes))], outcomes)
        axs[0].set_ylabel("runs")
        axs[0].set_title("trim outcome")
        axs[0].legend(fontsize=8)
        for ax, (col, label) in zip(axs[1:], pairs_of):
            pairs = [(number(b[col]) / 1e3, number(c[col]) / 1e3, outcome(c))
                     for b, c in zip(base, comb) if b["status"] == "ok" and c["status"] == "ok"]
            if pairs:
                ax.scatter([p[0] for p in pairs], [p[1] for p in pairs], c=[OUTCOME_COLOURS.get(p[2], "k") for p in pairs],
                           s=18)
                lo = min(min(p[0], p[1]) for p in pairs)
                hi = max(max(p[0], p[1]) for p in pairs)
                ax.plot([lo, hi], [lo, hi], "k:", lw=1)
            ax.set_xlabel(f"{label}, separate stages (kN)")
            ax.set_ylabel(f"{label}, combined (kN)")
            ax.set_title(f"{label}\n(per point; colour: combined trim)", fontsize=10)
        if pairs_of:
            data, labels = [], []
            for col, label in pairs_of:
                for v in self.variants:
                    data.append([number(r[col]) / 1e3 for r in self.rows_of(v) if r["status"] == "ok"])
                    labels.append(f"{v}\n{'stage 1' if 'stage1' in col else 'all'}")
            axs[-1].boxplot(data, labels=labels)
            axs[-1].set_ylabel("peak line load (kN)")
            axs[-1].set_title("peak line load")
        stages = ", ".join(str(s) for s in cmp_["combined_stages"])
        notes = [f"Every point run with the scenario's stages (base) and with stage(s) {stages} combined with the next "
                 "(combined).",
                 "Outcomes base -> combined: " + ", ".join(f"{k}: {v}" for k, v in
                                                          cmp_["outcomes_base_to_combined"].items()) + "."]
        for q, p in cmp_["peaks"].items():
            r = p.get("ratio_combined_over_base") or {}
            notes.append(f"{q}: combined higher at {p['points_combined_higher']} of {p['points']} points; ratio "
                         f"combined/base mean {fmt(r.get('mean'))}, min {fmt(r.get('min'))}, max {fmt(r.get('max'))}.")
        self.sections.append(("Combined stages against separate stages", [self.save(fig, "combined")], notes))

    # ---- Monte Carlo ----
    def monte_carlo(self):
        if self.summary["kind"] != "monte_carlo" or "settled_alpha_deg" not in self.has:
            return
        n = len(self.params)
        cols = min(3, n + 1)
        nrows = math.ceil((n + 1) / cols)
        fig, grid = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.8 * nrows), squeeze=False)
        axs = grid.flatten()
        for ax in axs[n + 1:]:
            ax.set_visible(False)
        ok = [r for r in self.rows_of("base") if r["status"] == "ok"]
        axs[0].hist([number(r["settled_alpha_deg"]) for r in ok], bins=40, color="0.4")
        axs[0].axvline(self.split, color="tab:purple", ls="--", lw=0.8)
        axs[0].set_xlabel("settled parafoil alpha (deg)")
        axs[0].set_ylabel("runs")
        for k, p in enumerate(self.params):
            ax = axs[k + 1]
            rows = self.rows_of("base")
            ax.scatter([number(r[p]) for r in rows],
                       [number(r["settled_alpha_deg"]) if r["status"] == "ok" else self.split for r in rows],
                       c=[OUTCOME_COLOURS.get(outcome(r), "k") for r in rows], s=10)
            self.trim_lines(ax)
            ax.set_xlabel(self.label.get(p, p))
            ax.set_ylabel("settled alpha (deg)")
        notes = []
        for variant, mc in self.summary["monte_carlo"].items():
            rows = ["<table><tr><th>parameter</th><th>distribution</th><th>low trim: min</th><th>mean</th><th>max</th>"
                    "<th>high trim: min</th><th>mean</th><th>max</th></tr>"]
            for p, by in mc["parameters"].items():
                cells = []
                for o in ("low", "high"):
                    st = by.get(o) or {}
                    cells += [fmt(st.get("min")), fmt(st.get("mean")), fmt(st.get("max"))]
                rows.append(f"<tr><td>{html.escape(p)}</td><td>{html.escape(by['distribution'])}</td>" +
                            "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
            notes.append("".join(rows) + "</table>")
            if "p_low" in mc:
                lo, hi = mc["p_low_wilson95"]
                notes.append(f"{variant}: low trim in {mc['low']} of {mc['ok']} finished runs: p = {mc['p_low']:.3f} "
                             f"(95% interval {lo:.3f}..{hi:.3f}).")
        self.sections.append(("Monte Carlo: trim against the dispersed parameters", [self.save(fig, "mc_trim")], notes))

    def write_html(self):
        s = self.summary
        parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>pds_sweep {html.escape(s['study'])}</title>",
                 "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
                 "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}img{max-width:100%}</style></head><body>",
                 f"<h1>Sweep {html.escape(s['study'])}</h1>",
                 f"<p>Scenario <code>{html.escape(s['scenario_file'])}</code>, study <code>{html.escape(s['study_file'])}"
                 f"</code>: {s['kind'].replace('_', ' ')}, {s['runs']} runs of {fmt(s['duration_s'])} s over "
                 f"{', '.join(html.escape(p) for p in self.params)}. Low/high trims split at {fmt(s['trim_split_alpha_deg'])} deg; "
                 "the table's trims: " + ", ".join(f"{t['alpha_deg']:.2f} deg ({'stable' if t['stable'] else 'unstable'})"
                                                   for t in self.trims) + ". <a href='index.html'>Every page of this "
                 "run</a>.</p>",
                 "<table><tr><th>variant</th><th>low</th><th>high</th><th>diverged</th><th>invalid</th></tr>"]
        for v, c in s["counts"].items():
            parts.append(f"<tr><td>{v}</td><td>{c['low']}</td><td>{c['high']}</td><td>{c['diverged']}</td>"
                         f"<td>{c['invalid']}</td></tr>")
        parts.append("</table>")
        for title, pngs, notes in self.sections:
            parts.append(f"<h2>{html.escape(title)}</h2>")
            parts += [f"<p>{n}</p>" if not n.startswith("<table") else n for n in notes]
            parts += [f"<p><img src='{p}'></p>" for p in pngs]
        for key, title in (("diverged_examples", "Diverged runs"), ("invalid_examples", "Invalid runs")):
            if s.get(key):
                parts.append(f"<h2>{title} (first {len(s[key])})</h2><ul>")
                parts += [f"<li>run {e['run']}: {html.escape(e['reason'])}</li>" for e in s[key]]
                parts.append("</ul>")
        parts.append("<p>Every number: <a href='results.csv'>results.csv</a>, <a href='summary.json'>summary.json</a>."
                     "</p></body></html>")
        with open(os.path.join(self.dir, "report.html"), "w") as f:
            f.write("\n".join(parts))


def edges(values):
    """Cell edges halfway between sorted grid values (a single value gets a unit cell)."""
    if len(values) == 1:
        return [values[0] - 0.5, values[0] + 0.5]
    mids = [(a + b) / 2 for a, b in zip(values, values[1:])]
    return [values[0] - (mids[0] - values[0])] + mids + [values[-1] + (values[-1] - mids[-1])]


def range_text(p, iv):
    text = f"Low trim for {html.escape(p)} from {iv['from']:g} to {iv['to']:g} ({iv['points']} grid values)"
    bounds = []
    for side, key in (("below", "below"), ("above", "above")):
        n = iv.get(key)
        if n:
            bounds.append(f"{side}: {n['outcome']} at {n['value']:g}")
    return text + ("; " + ", ".join(bounds) if bounds else "") + "."


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    r = Report(sys.argv[1])
    if not r.rows:
        print("plot_sweep.py: results.csv has no runs", file=sys.stderr)
        return 1
    r.trim_map()
    r.acceptable_ranges()
    r.load_envelopes()
    r.combined()
    r.monte_carlo()
    r.write_html()
    return 0


if __name__ == "__main__":
    sys.exit(main())
