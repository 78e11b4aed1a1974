"""What the pds plot scripts share (imported from beside them): reading the output directory they
draw into, axis labels that fit (the labels come from the JSON the tools write, made from the C++
tables), and saving a figure."""
import csv
import json
import os
import sys
import textwrap


def wrapped(label, width=34):
    """An axis label on as many lines as it needs to fit beside the axis."""
    return "\n".join(textwrap.wrap(label, width))


def percent_text(v):
    """A percentage as the pages print it (pds_common/readable_number.hpp, percentText): one decimal,
    never "-0.0"."""
    s = "%.1f" % v
    return "0.0" if s == "-0.0" else s


def output_dir(script, tool, json_name):
    """The directory argument (its plots/ made) and its JSON, or exits 2 with the usage."""
    if len(sys.argv) != 2:
        sys.stderr.write("usage: %s DIR (a %s output directory)\n" % (script, tool))
        sys.exit(2)
    root = sys.argv[1]
    with open(os.path.join(root, json_name)) as f:
        data = json.load(f)
    os.makedirs(os.path.join(root, "plots"), exist_ok=True)
    return root, data


def dir_and_png_args(usage):
    """The DIR and OUT_PNG arguments of a figure script, or exits 2 with its usage."""
    if len(sys.argv) != 3:
        sys.stderr.write(usage + "\n")
        sys.exit(2)
    return sys.argv[1], sys.argv[2]


def read_columns(path, names):
    """Named columns of a pds CSV (its '#' comment lines skipped), each as a list of floats."""
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        out = {n: [] for n in names}
        for r in rows:
            for n in names:
                out[n].append(float(r[n]))
    return out


def save(fig, out, dpi):
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
