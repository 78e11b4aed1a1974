#!/usr/bin/python3
"""The report pages, looked at in a browser: pds_compare, pds_fit and pds_diagnose run as processes
on the sample drops (test/data/shared_records), and pds_sweep on a small study (test/sweep/report.yaml),
into a temporary folder, then every run's index.html
and every page it links are opened in headless Chromium (a screenshot each) and checked:

- the index links every page of its run, and each of its links resolves;
- every page links back to its run's index;
- no table cell shows rounding noise (1e-10 and below) or a negative zero;
- the comparison plots' y labels are for people ("true parafoil pitch [deg]"), not channel ids;
- every <img> on a page names a file that exists and decodes as a PNG (a broken image);
- no image is an empty plot: nearly one colour, or without a single pixel in colour (every pds plot
  draws its data in colour, its axes and text in grey);
- the screenshot of each page decodes and is not blank (the page rendered).

The checker is first run on a page made to fail (a missing image, a blank PNG, raw numbers): it
must report each.
Usage: test_report_pages.py --bin DIR_OF_TOOLS --source SOURCE_DIR [--keep DIR]."""
import argparse
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

# A plot is "nearly one colour" when this share of its pixels has the most common colour: a blank
# figure is 100 %; the emptiest real plot (a frame, ticks and labels) stays below it.
ONE_COLOUR_SHARE = 0.995
# A pixel is "in colour" when its channels spread by this much (0..1): tab:blue spreads 0.59, the
# greys of axes, text and stage shading spread 0.
COLOUR_SPREAD = 0.25
SCREEN_W, SCREEN_H = 1300, 3000


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.links, self.cells = [], [], []
        self.in_cell = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img" and "src" in a:
            self.images.append(a["src"])
        if tag == "a" and "href" in a:
            self.links.append(a["href"])
        if tag == "td":
            self.in_cell = True
            self.cells.append("")

    def handle_endtag(self, tag):
        if tag == "td":
            self.in_cell = False

    def handle_data(self, data):
        if self.in_cell:
            self.cells[-1] += data


# A table cell showing rounding noise (1e-10 and below) or a negative zero: the numbers were not
# put through the pages' formatter.
RAW_NUMBER = re.compile(r"\d[eE]-(1\d|[2-9]\d|\d{3})\b|(^|[^\d.])-0(\.0+)?(?![\d.])")


def parse(page):
    p = Links()
    with open(page, encoding="utf-8") as f:
        p.feed(f.read())
    return p


def load_png(path):
    """The image as an (h, w, 3) float array, or an error text."""
    try:
        with open(path, "rb") as f:
            if f.read(8) != b"\x89PNG\r\n\x1a\n":
                return None, "not a PNG"
        img = matplotlib.image.imread(path)
    except Exception as e:  # unreadable or truncated: a broken image
        return None, "unreadable (%s)" % e
    if img.ndim == 2:
        img = numpy.stack([img] * 3, axis=-1)
    if img.dtype != numpy.float32 and img.dtype != numpy.float64:
        img = img.astype(numpy.float64) / 255.0
    return img[:, :, :3], None


def one_colour_share(img):
    q = numpy.round(img * 255).astype(numpy.int32)
    codes = (q[:, :, 0] << 16) | (q[:, :, 1] << 8) | q[:, :, 2]
    _, counts = numpy.unique(codes, return_counts=True)
    return counts.max() / codes.size


def image_problems(path):
    img, err = load_png(path)
    if err:
        return [err]
    if img.shape[0] < 2 or img.shape[1] < 2:
        return ["%dx%d pixels" % (img.shape[1], img.shape[0])]
    problems = []
    share = one_colour_share(img)
    if share >= ONE_COLOUR_SHARE:
        problems.append("nearly one colour (%.2f %% of its pixels)" % (100 * share))
    spread = img.max(axis=2) - img.min(axis=2)
    if not (spread > COLOUR_SPREAD).any():
        problems.append("an empty plot: not one pixel in colour")
    return problems


def page_problems(page, index):
    """What is wrong with one page: its images, its link back to the index."""
    problems = []
    parsed = parse(page)
    base = os.path.dirname(page)
    for src in parsed.images:
        path = os.path.normpath(os.path.join(base, src))
        if not os.path.isfile(path):
            problems.append("<img src=%s>: no such file" % src)
            continue
        problems += ["<img src=%s>: %s" % (src, p) for p in image_problems(path)]
    for cell in parsed.cells:
        if RAW_NUMBER.search(cell):
            problems.append("a table cell shows an unformatted number: %r" % cell.strip())
    if index and os.path.abspath(page) != os.path.abspath(index):
        back = [h for h in parsed.links if os.path.normpath(os.path.join(base, h)) == os.path.normpath(index)]
        if not back:
            problems.append("no link back to %s" % os.path.relpath(index, base))
    return problems, len(parsed.images)


def screenshot(chromium, page, out, profile):
    cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--user-data-dir=" + profile,
           "--window-size=%d,%d" % (SCREEN_W, SCREEN_H), "--screenshot=" + out, "file://" + os.path.abspath(page)]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
    if r.returncode != 0 or not os.path.isfile(out):
        return ["chromium made no screenshot (exit %d): %s" % (r.returncode, r.stdout.decode()[-400:])]
    img, err = load_png(out)
    if err:
        return ["screenshot " + err]
    if one_colour_share(img) == 1.0:  # a short page is mostly background: only a blank one fails
        return ["the screenshot is blank: the page did not render"]
    return []


def label_problems(run_dir):
    """Every comparison's plots carry axis labels for people, not the channels' ids."""
    problems = []
    for root, _, files in os.walk(run_dir):
        if "comparison.json" not in files:
            continue
        with open(os.path.join(root, "comparison.json")) as f:
            run = json.load(f)
        ids = {c["name"] for c in run["channels"]}
        for flight in run["flights"]:
            for spec in flight["plots"]:
                y = spec.get("y_label", "")
                if not y or y.split(" [")[0] in ids or " " not in y:
                    problems.append("%s: y label %r is not for people" % (spec["file"], y))
    return problems


def run_problems(run_dir, chromium, shots, profile):
    """Every problem of one run directory, and how many pages and images were checked."""
    index = os.path.join(run_dir, "index.html")
    if not os.path.isfile(index):
        return ["%s: no index.html" % run_dir], 0, 0
    problems = []
    pages = []
    for href in parse(index).links:
        path = os.path.normpath(os.path.join(run_dir, href))
        if not os.path.exists(path):
            problems.append("index.html links %s: no such file" % href)
        elif path.endswith(".html"):
            pages.append(path)
    for root, _, files in os.walk(run_dir):
        for f in files:
            p = os.path.normpath(os.path.join(root, f))
            if f.endswith(".html") and p != os.path.normpath(index) and p not in pages:
                problems.append("index.html does not link %s" % os.path.relpath(p, run_dir))
    problems += label_problems(run_dir)
    images = 0
    for page in [index] + pages:
        name = os.path.relpath(page, run_dir)
        found, n = page_problems(page, index)
        images += n
        problems += ["%s: %s" % (name, p) for p in found]
        shot = os.path.join(shots, os.path.basename(run_dir) + "_" + name.replace(os.sep, "_") + ".png")
        problems += ["%s: %s" % (name, p) for p in screenshot(chromium, page, shot, profile)]
    return ["%s/%s" % (os.path.basename(run_dir), p) for p in problems], len(pages) + 1, images


def negative_control(tmp, chromium, shots, profile):
    """A run made to fail: the checker must find its missing image, its blank plot and its two raw numbers."""
    d = os.path.join(tmp, "broken_run")
    os.makedirs(os.path.join(d, "plots"))
    fig = plt.figure(figsize=(3, 2))
    fig.savefig(os.path.join(d, "plots", "blank.png"))
    plt.close(fig)
    with open(os.path.join(d, "report.html"), "w") as f:
        f.write('<html><head><title>broken</title></head><body><h1>broken</h1><a href="index.html">index</a>'
                '<img src="plots/missing.png"><img src="plots/blank.png">'
                '<table><tr><td>-4.446e-14</td><td>-0.0</td></tr></table></body></html>')
    with open(os.path.join(d, "index.html"), "w") as f:
        f.write('<html><body><h1>index</h1><a href="report.html">report</a></body></html>')
    problems, _, _ = run_problems(d, chromium, shots, profile)
    missing = any("missing.png>: no such file" in p for p in problems)
    blank = any("blank.png>" in p and ("one colour" in p or "empty plot" in p) for p in problems)
    raw = sum("unformatted number" in p for p in problems) == 2
    return missing and blank and raw, problems


def run_tool(bin_dir, tool, args, log):
    t0 = time.time()
    with open(log, "w") as f:
        r = subprocess.run([os.path.join(bin_dir, tool)] + args, stdout=f, stderr=subprocess.STDOUT)
    print("%s: exit %d in %.0f s" % (tool, r.returncode, time.time() - t0), flush=True)
    if r.returncode != 0:
        with open(log) as f:
            sys.stderr.write(f.read()[-3000:])
    return r.returncode == 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--keep", help="copy the runs and screenshots here")
    a = ap.parse_args()
    chromium = shutil.which("chromium")
    if not chromium:
        sys.stderr.write("chromium is missing: apt-get install chromium (scripts/debian_packages.txt)\n")
        return 1
    tmp = tempfile.mkdtemp(prefix="pds_report_pages_")
    try:
        shots = os.path.join(tmp, "screenshots")
        profile = os.path.join(tmp, "chromium_profile")
        os.makedirs(shots)
        caught, control = negative_control(tmp, chromium, shots, profile)
        if not caught:
            sys.stderr.write("the checker missed the broken page's faults; it reported: %s\n" % control)
            return 1
        records = os.path.join(a.source, "test", "data", "shared_records")
        model = os.path.join(a.source, "config", "v132.yaml")
        flights = ["--flight", os.path.join(records, "p3d5_like"), "--flight", os.path.join(records, "p3d3_like")]
        runs = {
            "compare": ("pds_compare", ["--model", model] + flights),
            "fit": ("pds_fit", ["--model", model, "--coefficients", "CL@10deg", "CD@10deg", "--max-iterations", "1",
                                "--flight", os.path.join(records, "p3d5_like")]),
            "diagnose": ("pds_diagnose", ["--model", model] + flights +
                         ["--effects", "inflation_lag", "stage_lift_loss", "--max-rounds", "1", "--max-iterations", "2",
                          "--domain", "trajectory", "--calibration", "none"]),  # the fastest view: under 2 min in all
            "sweep": ("pds_sweep", ["--model", model, "--study", os.path.join(a.source, "test", "sweep", "report.yaml"),
                                    "--quiet"]),
        }
        failures = []
        for name, (tool, args) in runs.items():
            out = os.path.join(tmp, name)
            if not run_tool(a.bin, tool, args + ["--out", out], os.path.join(tmp, name + ".log")):
                failures.append("%s failed" % tool)
                continue
            problems, pages, images = run_problems(out, chromium, shots, profile)
            print("%s: %d pages, %d images, %d problems" % (name, pages, images, len(problems)), flush=True)
            failures += problems
        if a.keep:
            shutil.rmtree(a.keep, ignore_errors=True)
            shutil.copytree(tmp, a.keep, ignore=shutil.ignore_patterns("chromium_profile"))
        for f in failures:
            sys.stderr.write("FAIL: %s\n" % f)
        return 1 if failures else 0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
