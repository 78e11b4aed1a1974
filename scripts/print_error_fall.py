#!/usr/bin/python3
"""Prints the error before and after adding the diagnosed effects, per flight, channel and stage,
from a pds_compare comparison.json made with --overlay (models[0] = before, models[1] = after)."""
import json
import sys


def fmt(value, spec=".4g"):
    return "n/a" if value is None else format(value, spec)


def main(comparison_path, diagnosis_path):
    with open(comparison_path) as f:
        comp = json.load(f)
    with open(diagnosis_path) as f:
        diag = json.load(f)
    for found in diag["found"]:
        params = ", ".join(f"{k} = {v:.4g}" for k, v in found["params"].items())
        print(f"[pds] diagnosis round {found['round']}: {found['label']} ({params})")
    print(f"[pds] last round ({len(diag['rounds'])}): {diag['verdict']}")
    total = comp["total_cost"]
    print(f"[pds] weighted error (cost) over all flights: before {total[0]:.4g}  after {total[1]:.4g}"
          f"  ({100.0 * (total[0] - total[1]) / total[0]:.1f}% removed)")
    for fl in comp["flights"]:
        before, after = fl["models"][0], fl["models"][1]
        print(f"  flight {fl['name']}: cost {before['cost']:.4g} -> {after['cost']:.4g}")
        weights = comp.get("options", {}).get("weights", {})
        for name, ch in before["channels"].items():
            if name not in after["channels"] or (weights and weights.get(name, 0) <= 0):
                continue
            b, a = ch["all"], after["channels"][name]["all"]
            if b.get("rmse") is None or a.get("rmse") is None:  # no usable sample on this channel
                continue
            print(f"    {name:<20} RMSE {fmt(b['rmse'])} -> {fmt(a['rmse'])}   fit {fmt(b.get('fit_percent'), '.1f')}%"
                  f" -> {fmt(a.get('fit_percent'), '.1f')}%")
        for sb, sa in zip(before["stages"], after["stages"]):
            if sb["cost"] > 0:
                print(f"    {sb['stage']:<20} cost {sb['cost']:.4g} -> {sa['cost']:.4g}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: print_error_fall.py COMPARISON.json DIAGNOSIS.json")
    main(sys.argv[1], sys.argv[2])
