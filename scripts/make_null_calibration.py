#!/usr/bin/python3
"""The diagnosis' null calibration (issue 15, section 2) from pds_diagnose runs on null pairs.

  make_null_calibration.py OUT_YAML DIAGNOSIS_JSON...

Each DIAGNOSIS_JSON is one null pair's diagnosis (round 1: the model as given, nothing hidden). The
file records, per pair, every candidate's held-out reduction and the largest of any candidate, in
the format src/pds_analysis/identification/null_calibration.hpp reads (pds-null-calibration/1), and each
candidate's presence parameters' offsets from their null values (how far model-form error alone
moves an estimate). Made by
scripts/run_null_calibration.sh on the foreign model's null pairs (test/foreign/null_calibration.yaml).
"""
import json
import sys


def main(out_path, paths):
    domain, window, pitch, per, largest, offsets = None, None, None, {}, [], {}
    for k, p in enumerate(paths):
        d = json.load(open(p))
        r = d["rounds"][0]
        opts, dom = d["options"], d["domain"]
        if domain is None:
            domain, window, pitch = dom, opts.get("segment_window_s"), opts["parafoil_pitch"]
        elif dom != domain:
            sys.exit(f"make_null_calibration: {p}: domain {dom}, the others' {domain}")
        elif opts["parafoil_pitch"] != pitch:
            sys.exit(f"make_null_calibration: {p}: reduced with parafoil_pitch {opts['parafoil_pitch']}, the others with {pitch}")
        gains = {c["label"]: c["held_out_reduction_pct"] for c in r["ranking"] if "failure" not in c}
        if not gains:
            sys.exit(f"make_null_calibration: {p}: no candidate judged")
        for label, g in gains.items():
            per.setdefault(label, [None] * len(paths))[k] = g
        for c in r["ranking"]:
            if "failure" in c:
                continue
            for e in c["estimates"]:
                if e.get("z") is not None:  # a presence parameter (z is null for the others)
                    offsets.setdefault(c["label"], {}).setdefault(e["name"], [None] * len(paths))[k] = e["value"] - e["null_value"]
        largest.append(max(gains.values()))
    labels = sorted(l for l, v in per.items() if None not in v)
    with open(out_path, "w") as f:
        f.write("# The diagnosis' null calibration: held-out gains [%] on flight pairs with no missing effect from a\n"
                "# model that differs from pds_model in form. Made by scripts/run_null_calibration.sh; read by\n"
                "# pds_diagnose (--calibration, src/pds_analysis/identification/null_calibration.hpp).\n")
        f.write("format: pds-null-calibration/1\n")
        f.write(f"domain: {domain}\n")
        if window is not None:
            f.write(f"segment_window_s: {window}\n")
        f.write(f"parafoil_pitch: {pitch}\n")
        f.write(f"generated_by: \"{len(paths)} null pairs of test/foreign/null_calibration.yaml (the foreign model, no effect)\"\n")
        f.write("largest_held_out_pct: [" + ", ".join(f"{g:.4g}" for g in largest) + "]\n")
        f.write("held_out_pct:\n")
        for l in labels:
            f.write(f"  \"{l}\": [" + ", ".join(f"{g:.4g}" for g in per[l]) + "]\n")
        f.write("presence_offsets:  # fitted value - null value of each presence parameter, per null pair\n")
        for l in sorted(offsets):
            params = {n: v for n, v in offsets[l].items() if None not in v}
            if params:
                f.write(f"  \"{l}\": {{" + ", ".join(f"{n}: [" + ", ".join(f"{o:.4g}" for o in v) + "]" for n, v in sorted(params.items())) + "}\n")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
