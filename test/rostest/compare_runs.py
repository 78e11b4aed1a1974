#!/usr/bin/python3
"""Compares two runs written as drop records (STEM.csv + STEM.yaml, optionally STEM_parafoil.csv):
same columns, same samples, every value within --tolerance (NaN only where the other is NaN), and
the same metadata numbers (stage fire times among them). Exit 0 when equal, 1 with the
differences otherwise."""
import argparse
import csv
import math
import os
import sys

import yaml


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(l for l in f if not l.startswith("#"))]
    header, data = rows[0], rows[1:]
    cols = {name: [float(r[i]) if r[i] != "" else math.nan for r in data] for i, name in enumerate(header)}
    return header, cols


def compare_csv(a_path, b_path, tol, problems):
    a_header, a = read_csv(a_path)
    b_header, b = read_csv(b_path)
    if a_header != b_header:
        problems.append("%s vs %s: columns differ: %s vs %s" % (a_path, b_path, a_header, b_header))
        return 0
    n = len(a[a_header[0]])
    if n != len(b[b_header[0]]):
        problems.append("%s: %d samples, %s: %d" % (a_path, n, b_path, len(b[b_header[0]])))
        return n
    for name in a_header:
        worst, where = 0.0, None
        for i, (x, y) in enumerate(zip(a[name], b[name])):
            if math.isnan(x) or math.isnan(y):
                if math.isnan(x) != math.isnan(y):
                    problems.append("%s row %d: %r vs %r" % (name, i, x, y))
                continue
            d = abs(x - y)
            if d > worst:
                worst, where = d, i
        if worst > tol:
            problems.append("%s: max |difference| %.3g at row %d (%r vs %r) exceeds %g"
                            % (name, worst, where, a[name][where], b[name][where], tol))
    return n


def numbers(node, path=""):
    """Every number of a YAML tree by its key path."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from numbers(v, path + "." + str(k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from numbers(v, "%s[%d]" % (path, i))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield path, float(node)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("a", help="first run's stem (e.g. batch/drop)")
    p.add_argument("b", help="second run's stem")
    p.add_argument("--tolerance", type=float, default=1e-9)
    args = p.parse_args()
    problems = []
    n = compare_csv(args.a + ".csv", args.b + ".csv", args.tolerance, problems)
    with open(args.a + ".yaml") as f:
        a_meta = dict(numbers(yaml.safe_load(f)))
    with open(args.b + ".yaml") as f:
        b_meta = dict(numbers(yaml.safe_load(f)))
    if a_meta.keys() != b_meta.keys():
        problems.append("metadata keys differ: %s" % sorted(set(a_meta) ^ set(b_meta)))
    for key in sorted(set(a_meta) & set(b_meta)):
        if abs(a_meta[key] - b_meta[key]) > args.tolerance:
            problems.append("metadata %s: %r vs %r" % (key, a_meta[key], b_meta[key]))
    parafoil = [s + "_parafoil.csv" for s in (args.a, args.b)]
    have = [os.path.exists(x) for x in parafoil]
    if any(have) and not all(have):
        problems.append("only one run has parafoil states: %s" % parafoil[have.index(True)])
    elif all(have):
        # pds_sim prints these to 9 significant digits: both sides print the same doubles.
        compare_csv(parafoil[0], parafoil[1], args.tolerance, problems)
    if n == 0:
        problems.append("no samples")
    if problems:
        print("runs differ:\n  " + "\n  ".join(problems))
        return 1
    print("runs equal: %d samples, %d metadata numbers%s, tolerance %g"
          % (n, len(a_meta), ", parafoil states" if all(have) else "", args.tolerance))
    return 0


if __name__ == "__main__":
    sys.exit(main())
