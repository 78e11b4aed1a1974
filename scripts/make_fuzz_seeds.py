#!/usr/bin/python3
"""Builds the seed corpus of the fuzz targets (fuzz/fuzz_inputs.hpp says how an input becomes files).

Usage: make_fuzz_seeds.py OUT_DIR [--record-to-bag PDS_RECORD_TO_BAG]
Writes OUT_DIR/drop_record, OUT_DIR/scenario and (with --record-to-bag) OUT_DIR/bag from the shared
sample records (test/data/shared_records), the bad-record corpus (test/bad_records), the
bad-input corpus (test/bad_inputs, when it exists), the configs and the rostest scenarios.
Large records are cut to their first rows: a fuzzer mutates small inputs much faster.
"""
import argparse
import hashlib
import pathlib
import re
import subprocess
import sys

SEPARATOR = b"\n#@@pds-fuzz-next-file@@\n"  # fuzz_inputs.hpp kPartSeparator
RECORD_ROWS = 60  # CSV lines kept of a long record
BAG_ROWS = 8

root = pathlib.Path(__file__).resolve().parent.parent
shared_records = root / "test/data/shared_records"


def head_lines(data: bytes, n: int) -> bytes:
    return b"".join(data.splitlines(keepends=True)[:n])


def save(out: pathlib.Path, name: str, data: bytes) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{name}-{hashlib.sha1(data).hexdigest()[:10]}").write_bytes(data)


def record_pairs():
    """(name, yaml bytes, csv bytes) of every record pair in the corpora."""
    dirs = [shared_records, root / "test/bad_records", root / "test/bad_inputs/record"]
    for d in dirs:
        if not d.is_dir():
            continue
        for yaml in sorted(d.glob("*.yaml")):
            csv = yaml.with_suffix(".csv")
            csv_bytes = head_lines(csv.read_bytes(), RECORD_ROWS) if csv.exists() else b""
            yield yaml.stem, yaml.read_bytes(), csv_bytes
        for csv in sorted(d.glob("*.csv")):
            if not csv.with_suffix(".yaml").exists():
                yield csv.stem, b"", head_lines(csv.read_bytes(), RECORD_ROWS)


def local_names(text: bytes) -> bytes:
    """Points a scenario's aero table and base at the files the scenario entry writes."""
    text = re.sub(rb"(?m)^(\s*table:\s*)\S+", rb"\1aero.yaml", text)
    return re.sub(rb"(?m)^(\s*base:\s*)\S+", rb"\1base.yaml", text)


def scenario_seeds(out: pathlib.Path) -> int:
    aero = (root / "config/v132_aero.yaml").read_bytes()
    base = local_names((root / "config/v132.yaml").read_bytes())
    scenarios = [root / "config/v132.yaml", root / "config/p3d5_like.yaml", root / "config/p3d3_like.yaml"]
    scenarios += sorted((root / "test/rostest/scenarios").glob("*.yaml")) + sorted((root / "test/rostest/bad").glob("*.yaml"))
    for kind in ("scenario", "overlay"):
        scenarios += sorted((root / "test/bad_inputs" / kind).glob("*.yaml"))
    tables = [root / "config/v132_aero.yaml", root / "test/rostest/bad/unordered_aero.yaml"]
    tables += sorted((root / "test/bad_inputs/aero_table").glob("*.yaml"))
    count = 0
    for s in scenarios:
        text = s.read_bytes()
        if b"pds-aero-table/1" in text:
            continue
        save(out, s.stem, local_names(text) + SEPARATOR + aero + SEPARATOR + base)
        count += 1
    for t in tables:  # each table under the default scenario
        save(out, "table_" + t.stem, base + SEPARATOR + t.read_bytes())
        count += 1
    return count


def bag_seeds(out: pathlib.Path, scratch: pathlib.Path, record_to_bag: str) -> int:
    scratch.mkdir(parents=True, exist_ok=True)
    count = 0
    # The shared sample, and a tiny record (a CSV bad record's YAML is valid) with every optional
    # column. Its samples start after t = 0: rosbag cannot store a message stamped 0.
    tiny_csv = (b"time_s,alt_m,vel_n_mps,vel_e_mps,vel_d_mps,roll_deg,pitch_deg,yaw_deg,wind_n_mps,wind_e_mps,"
                b"ax_mps2,ay_mps2,az_mps2,p_dps,q_dps,r_dps,rho_kgpm3\n")
    for i in range(4):
        tiny_csv += f"{1 + 0.02 * i:.2f},{3000 - i:.1f},10,0.5,40,0.1,{5 + i},1,1,,0.1,0,-9.8,0,0.5,0,0.9\n".encode()
    sources = [("p3d5_like", (shared_records / "p3d5_like.yaml").read_bytes(),
                head_lines((shared_records / "p3d5_like.csv").read_bytes(), BAG_ROWS)),
               ("tiny", (root / "test/bad_records/csv_not_a_number.yaml").read_bytes(), tiny_csv)]
    for name, yaml, csv in sources:
        if yaml is None:
            continue
        small = scratch / name
        small.with_suffix(".yaml").write_bytes(yaml)
        small.with_suffix(".csv").write_bytes(csv)
        bag = scratch / (name + ".bag")
        subprocess.run([record_to_bag, str(small), str(bag)], check=True, stdout=subprocess.DEVNULL)
        save(out, name, bag.read_bytes())
        count += 1
        for method in ("--bz2", "--lz4"):  # compressed chunks reach the decompressors
            packed = scratch / (name + method[2:] + ".bag")
            packed.write_bytes(bag.read_bytes())
            if subprocess.run(["rosbag", "compress", "-q", method, "--force", str(packed)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0:
                save(out, name + "_" + method[2:], packed.read_bytes())
                count += 1
    return count


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=pathlib.Path)
    ap.add_argument("--record-to-bag")
    args = ap.parse_args()
    n_records = 0
    for name, yaml, csv in record_pairs():
        save(args.out / "drop_record", name, yaml + SEPARATOR + csv)
        n_records += 1
    n_scenarios = scenario_seeds(args.out / "scenario")
    n_bags = bag_seeds(args.out / "bag", args.out / "bag_sources", args.record_to_bag) if args.record_to_bag else 0
    print(f"[pds] fuzz seeds in {args.out}: drop_record {n_records}, scenario {n_scenarios}, bag {n_bags}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
