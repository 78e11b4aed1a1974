#!/usr/bin/python3
"""Writes README.md here from cases.yaml (run it after editing the manifest):
test/bad_inputs/make_readme.py"""
import os

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = {  # the tools test_bad_input_corpus.cpp runs on each kind
    "record_csv": "pds_compare, pds_fit, pds_diagnose, pds_yaw_fit (`--flight`), pds_record_to_bag",
    "record_yaml": "pds_compare, pds_fit, pds_diagnose, pds_yaw_fit (`--flight`), pds_record_to_bag",
    "record_flight": "pds_compare, pds_fit, pds_diagnose (`--flight`): faults seen when the flight is simulated",
    "scenario": "pds_sim, pds_compare, pds_fit, pds_diagnose, pds_yaw_fit, pds_sweep (`--model`)",
    "aero_table": "as scenario, through a scenario whose `aero.table` is the file",
    "overlay": "pds_sim, pds_compare, pds_diagnose (`--overlay`)",
    "study": "pds_sweep (`--study`)",
    "fit_bounds": "pds_fit (`--bounds`)",
    "weights": "pds_compare, pds_fit, pds_diagnose (`--weights`)",
    "calibration": "pds_diagnose (`--calibration`)",
    "cli": "the case's own tool and arguments (`tool`, `args`); `names` is the option",
}

with open(os.path.join(HERE, "cases.yaml")) as f:
    cases = yaml.safe_load(f)["cases"]

out = ["# Bad-input corpus", "",
       "Malformed inputs of every kind the tools read, each with the message it must produce.",
       "`cases.yaml` is the manifest (kind, file, what is wrong, message fragments); this table is",
       "generated from it by `make_readme.py`. `test/unit/test_bad_input_corpus.cpp` runs every tool",
       "that reads a case's kind on it, each as a real process in a fresh empty working directory with",
       "`--out` inside it, and asserts: a normal non-zero exit within 30 s (no signal), stderr naming the",
       "file and holding every fragment, no crash or sanitizer text, nothing left in the directory.",
       "The drop-record cases `csv_*`/`yaml_*` without a folder are `test/bad_records/` (checked against",
       "the reader alone by `test_drop_record.cpp`); stage indices in keys are 0-based, CSV lines count",
       "every line from 1. Kind `cli` cases are bad command lines (a usage error: exit status 2 in every",
       "tool): `{model}`, `{flight}`, `{study}` and",
       "`{out}` in their arguments stand for config/v132.yaml, data/synthetic/p3d5_like_flight, a small",
       "study and the output directory. Inputs too large to commit (a 10 MB field, a 2-million-row record)",
       "and a directory, FIFO or device given as a record are `test/unit/test_input_files.cpp`.", "",
       "| kind | tools that read it |", "|---|---|"]
for kind, tools in TOOLS.items():
    n = sum(1 for c in cases if c["kind"] == kind)
    out.append(f"| {kind} ({n} cases) | {tools} |")
out += ["", f"{len(cases)} cases.", "",
        "| case | kind | what is wrong | file named | message contains |", "|---|---|---|---|---|"]
for c in cases:
    frags = ", ".join(f"`{m}`" for m in c["message"])
    where = " (whole file)" if c.get("where") == "whole file" else ""
    named = c.get("names", c.get("input"))
    wrong = c["wrong"] if c["kind"] != "cli" else f"{c['wrong']} ({c['tool']})"
    out.append(f"| `{c['case']}` | {c['kind']} | {wrong} | `{named}`{where} | {frags} |")
with open(os.path.join(HERE, "README.md"), "w") as f:
    f.write("\n".join(out) + "\n")
