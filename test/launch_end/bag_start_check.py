#!/usr/bin/python3
"""A bag of a deployment starts with the drop: the bag's start (rosbag info's "start") is within one
output period of the first /pds/state sample and of the scenario's start (release_time_s, in time
since vehicle release), and no message is stamped before it. `rosbag info` (the command-line tool)
reads the bag and reports the same start and /pds/state as pds/PdsState.
Usage: bag_start_check.py BAG RELEASE_TIME_S OUTPUT_RATE_HZ"""
import subprocess
import sys

import rosbag
import yaml


def main():
    path, release_s, rate_hz = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    period_s = 1.0 / rate_hz
    with rosbag.Bag(path) as bag:
        start_s = bag.get_start_time()
        first_state_s = next(t.to_sec() for _, _, t in bag.read_messages(topics=["/pds/state"]))
        earliest = min((t.to_sec(), topic) for topic, _, t in bag.read_messages())
    problems = []
    info = subprocess.run(["rosbag", "info", "--yaml", path], capture_output=True, text=True)
    if info.returncode != 0:
        problems.append("rosbag info %s failed: %s" % (path, info.stderr.strip()))
    else:
        described = yaml.safe_load(info.stdout)
        if abs(float(described["start"]) - start_s) > 1e-6:
            problems.append("rosbag info gives the start %s s, the bag API %.6f s" % (described["start"], start_s))
        types = {t["topic"]: t["type"] for t in described.get("topics", [])}
        if types.get("/pds/state") != "pds/PdsState":
            problems.append("rosbag info lists /pds/state as %r" % types.get("/pds/state"))
    if abs(first_state_s - start_s) > period_s:
        problems.append("the first /pds/state is at %.6f s, the bag starts at %.6f s" % (first_state_s, start_s))
    if abs(start_s - release_s) > period_s:
        problems.append("the bag starts at %.6f s, the scenario at %.6f s" % (start_s, release_s))
    if earliest[0] < release_s - period_s:
        problems.append("%s has a message at %.6f s, before the scenario's start" % (earliest[1], earliest[0]))
    for p in problems:
        print("FAIL: " + p)
    print("bag start %.6f s, first /pds/state %.6f s, scenario start %.6f s" % (start_s, first_state_s, release_s))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
