#!/usr/bin/python3
"""Joins the two study drops' sweeps of one study (same draws, run by run) and lists the draws that
give the study's outcome: P3D5 settles at the low trim, P3D3 at the high trim after first swinging
below the low one (its lowest alpha under --low-trim-deg), and of those the ones that settle (both
drops' alpha within --settled-spread-deg over the last 10 s, as pds_sweep's summary counts). Ranked by the distance of the two
settled trims from the study's bands (P3D5 8.5-9 deg, P3D3 49-50 deg), the draw's values beside.
Glue for scripts/study_model_search.sh."""
import argparse
import csv
import sys


def results(sweep_dir):
    with open(f"{sweep_dir}/results.csv", newline="") as f:
        return {r["run"]: r for r in csv.DictReader(line for line in f if not line.startswith("#"))}


def outside(x, lo, hi):
    return max(0.0, lo - x) + max(0.0, x - hi)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("p3d5_sweep")
    ap.add_argument("p3d3_sweep")
    ap.add_argument("--out", required=True, help="candidates.csv to write")
    ap.add_argument("--low-trim-deg", type=float, default=9.0)
    ap.add_argument("--settled-spread-deg", type=float, default=2.0)
    args = ap.parse_args()
    low, high = results(args.p3d5_sweep), results(args.p3d3_sweep)
    if set(low) != set(high):
        sys.exit("study_model_candidates: the two sweeps hold different runs (not the same study?)")
    params = [c for c in next(iter(low.values())) if "." in c or "@" in c]
    rows, both, by_path, settled = [], 0, 0, 0
    for run, a in low.items():
        b = high[run]
        if a["status"] != "ok" or b["status"] != "ok" or a["trim"] != "low" or b["trim"] != "high":
            continue
        both += 1
        if float(b["min_alpha_deg"]) >= args.low_trim_deg:
            continue
        by_path += 1
        x, y = float(a["settled_alpha_deg"]), float(b["settled_alpha_deg"])
        spread = max(float(a["alpha_spread_deg"]), float(b["alpha_spread_deg"]))
        settled += spread <= args.settled_spread_deg
        rows.append((outside(x, 8.5, 9.0) + outside(y, 49.0, 50.0), run, x, y, float(b["min_alpha_deg"]), spread,
                     [a[p] for p in params]))
    rows.sort()
    with open(args.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "band_distance_deg", "p3d5_settled_deg", "p3d3_settled_deg", "p3d3_lowest_deg",
                    "alpha_spread_deg"] + params)
        for d, run, x, y, m, spread, values in rows:
            w.writerow([run, f"{d:.4f}", f"{x:.4f}", f"{y:.4f}", f"{m:.3f}", f"{spread:.3f}"] + values)
    print(f"{len(low)} draws: {both} settle P3D5 low and P3D3 high, {by_path} of them with P3D3 below "
          f"{args.low_trim_deg} deg first (the study's path), {settled} of those within "
          f"{args.settled_spread_deg} deg over the last 10 s; ranked in {args.out}")
    for d, run, x, y, m, spread, _ in rows[:5]:
        print(f"  run {run}: P3D5 {x:.2f} deg, P3D3 {y:.2f} deg (lowest {m:.1f}, spread {spread:.2f}), "
              f"{d:.2f} deg outside the study's bands")


if __name__ == "__main__":
    main()
