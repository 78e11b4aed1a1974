#!/usr/bin/python3
"""Node faults: a node of the recording deployment (deployment.launch record:=true, with a flight
replayed beside the simulation) is killed in turn while the drop runs.

  required  (the launch as shipped: every node required) each node in turn is killed with SIGKILL.
            roslaunch must end within a bound with a message naming the killed node, no process of
            the launch may remain, and the bag must hold the drop up to the kill, closed and
            readable: BAG.partial, or BAG when the dynamics ended the run first and the recorder
            then held all of it (its final run_status must then be "failed", naming the node). A
            recorder that is itself killed leaves an unindexed BAG.partial that `rosbag reindex`
            recovers. Then the full scenario is launched again on the same port and must run to
            completion with the full bag.
  watchdog  (required:=false, so roslaunch does not end anything) the nodes themselves must notice:
            a killed staging or aero node ends the dynamics (ROS_FATAL naming it, exit 1, the failed
            run recorded whole); a killed dynamics ends the replay and the recorder (each naming it,
            exit 1, the bag closed as BAG.partial); a recorder sent SIGTERM closes its bag.

Usage: node_fault.py required|watchdog WORK_DIR SCENARIO FLIGHT_RECORD   (run by node_fault.sh with
the devel space sourced)."""
import os
import re
import signal
import subprocess
import sys
import threading
import time
import xmlrpc.client

import rosbag

from ros_process_support import free_port, running

RELEASE_S, DURATION_S, RATE_HZ = 104.0, 30.0, 50.0  # test/rostest/scenarios/short_p3d5.yaml
KILL_AT_S = RELEASE_S + 1.5  # sim time at which the victim is killed
REALTIME_FACTOR = 2  # so the drop would end 14 s of wall time after the kill, beyond EXIT_BOUND_S
EXIT_BOUND_S = 10.0  # kill -> roslaunch exit (required) or -> the detecting node's exit (watchdog)
START_BOUND_S = 60.0  # launch -> KILL_AT_S (startup on a loaded machine)
FULL_BOUND_S = 120.0  # the relaunch, as fast as possible
# SIGKILLed, the recorder loses its open chunk (~chunk_threshold_bytes, 64 KiB: ~0.4 s of drop).
RECORDER_LOSS_BOUND_S = 1.0

WAITER = """
import sys, rospy
from rosgraph_msgs.msg import Clock
started, kill_at = float(sys.argv[1]), float(sys.argv[2])
rospy.init_node('node_fault_waiter', anonymous=True, disable_signals=True)
seen = [0.0]
sub = rospy.Subscriber('/clock', Clock, lambda c: seen.__setitem__(0, c.clock.to_sec()))
while seen[0] < started and not rospy.is_shutdown():
    rospy.rostime.wallsleep(0.005)
print('running', flush=True)
while seen[0] < kill_at and not rospy.is_shutdown():
    rospy.rostime.wallsleep(0.005)
print('kill', flush=True)
"""


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


def node_pids(master_uri):
    """Every node the master knows, with its pid (asked through the node's own XML-RPC server)."""
    master = xmlrpc.client.ServerProxy(master_uri)
    _, _, state = master.getSystemState("/node_fault")
    names = {n for kind in state for _, nodes in kind for n in nodes}
    pids = {}
    for name in names:
        code, _, uri = master.lookupNode("/node_fault", name)
        try:
            code, _, pid = xmlrpc.client.ServerProxy(uri.replace("localhost", "127.0.0.1")).getPid("/node_fault")
        except OSError:
            continue
        if code == 1:
            pids[name] = pid
    return pids


def wait_gone(pid, bound_s):
    end = time.monotonic() + bound_s
    while running(pid) and time.monotonic() < end:
        time.sleep(0.02)
    return not running(pid)


def leftover(work):
    """Processes of this test's launches (their command lines carry the test's log directory)."""
    r = subprocess.run(["pgrep", "-af", os.path.join(work, "log")], capture_output=True, text=True)
    return [l for l in r.stdout.splitlines() if "pgrep" not in l]


def kill_leftovers(work):
    """After a failed check: this test's processes, by pid (roslaunch starts each node in a session
    of its own, so they are not in roslaunch's process group)."""
    for line in leftover(work):
        try:
            os.kill(int(line.split()[0]), signal.SIGKILL)
        except ProcessLookupError:
            pass


class Launch:
    def __init__(self, env, work, case, scenario, flight, realtime_factor, required=True):
        self.env, self.dir = env, os.path.join(work, case)
        os.makedirs(self.dir, exist_ok=True)
        self.bag = os.path.join(self.dir, "drop.bag")
        self.log_path = os.path.join(self.dir, "roslaunch.log")
        args = ["roslaunch", "-p", env["ROS_MASTER_URI"].rsplit(":", 1)[1], "pds", "deployment.launch",
                "scenario:=" + scenario, "record:=true", "bag:=" + self.bag, "flight:=" + flight,
                "realtime_factor:=%g" % realtime_factor, "required:=%s" % str(required).lower()]
        self.log = open(self.log_path, "w")
        self.t0 = time.monotonic()
        self.proc = subprocess.Popen(args, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)

    def under_way(self):
        """Waits for the drop to run and returns every node's pid, once the drop is at KILL_AT_S."""
        w = subprocess.Popen([sys.executable, "-c", WAITER, str(RELEASE_S + 0.5), str(KILL_AT_S)], env=self.env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        bound = threading.Timer(START_BOUND_S, w.kill)
        bound.start()
        try:
            # rospy says on stdout too that the master is not up yet.
            lines = []
            while not lines or lines[-1] not in ("running\n", ""):
                lines.append(w.stdout.readline())
            check(lines[-1] == "running\n", "the drop did not start: %s%s" % ("".join(lines), w.stderr.read()[-2000:]))
            self.running_s = time.monotonic() - self.t0
            pids = node_pids(self.env["ROS_MASTER_URI"])
            self.pids_s = time.monotonic() - self.t0 - self.running_s
            check(w.stdout.readline() == "kill\n", "the drop did not reach t = %.1f s within %.0f s of the launch"
                  % (KILL_AT_S, START_BOUND_S))
        finally:
            bound.cancel()
            if w.poll() is None:
                w.kill()
            w.wait()
        check(self.proc.poll() is None, "roslaunch ended before the kill")
        return pids

    def output(self):
        self.log.flush()
        with open(self.log_path) as f:
            return f.read()

    def stop(self, sig=signal.SIGINT, bound_s=EXIT_BOUND_S):
        """Stops roslaunch (and whatever it still runs); True if it ended within bound_s."""
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, sig)
        try:
            self.proc.wait(timeout=bound_s)
            return True
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()
            return False


def state_times(bag_path):
    with rosbag.Bag(bag_path) as b:
        return [m.t_s for _, m, _ in b.read_messages(topics=["/pds/state"])]


def final_status(bag_path):
    with rosbag.Bag(bag_path) as b:
        statuses = [m for _, m, _ in b.read_messages(topics=["/pds/run_status"])]
    return statuses[-1] if statuses else None


def check_drop_prefix(times, what, earliest_end_s=KILL_AT_S):
    """The samples are the drop's first outputs, none missing, ending after earliest_end_s and
    before the drop's end."""
    check(len(times) > 0, "%s: no /pds/state sample" % what)
    for i, t in enumerate(times):
        check(abs(t - (RELEASE_S + i / RATE_HZ)) < 1e-9,
              "%s: sample %d at t = %.6f s, expected %.6f s" % (what, i, t, RELEASE_S + i / RATE_HZ))
    check(times[-1] >= earliest_end_s - 1e-9,
          "%s: last sample t = %.3f s, before %.2f s" % (what, times[-1], earliest_end_s))
    check(times[-1] < RELEASE_S + DURATION_S - 1e-9,
          "%s: the samples reach the drop's end (t = %.3f s) although a node was killed at %.1f s"
          % (what, times[-1], KILL_AT_S))


def died_line(out, node):
    """roslaunch's line for a process that died: 'process has died [pid N, exit code C, cmd ... __name:=NAME'."""
    name = node.rsplit("/", 1)[1]
    ns = node.rsplit("/", 1)[0].strip("/")
    label = (ns + "/" if ns else "") + name
    m = re.search(r"\[%s-\d+\] process has died \[pid \d+, exit code (-?\d+)" % re.escape(label), out)
    return int(m.group(1)) if m else None


# ---- required: the launch as shipped ----

def required_case(env, work, scenario, flight, victim, sig=signal.SIGKILL):
    case = "required_" + victim.strip("/").replace("/", "_")
    la = Launch(env, work, case, scenario, flight, REALTIME_FACTOR)
    try:
        pids = la.under_way()
        check(victim in pids, "%s: %s is not running (nodes: %s)" % (case, victim, sorted(pids)))
        os.kill(pids[victim], sig)
        killed = time.monotonic()
        try:
            la.proc.wait(timeout=EXIT_BOUND_S)
        except subprocess.TimeoutExpired:
            raise Failure("%s: roslaunch still runs %.0f s after %s was killed" % (case, EXIT_BOUND_S, victim))
        exit_s = time.monotonic() - killed
    finally:
        la.stop(signal.SIGKILL, 5.0)
    out = la.output()
    label = victim.lstrip("/")
    named = re.search(r"REQUIRED process \[%s-\d+\] has died" % re.escape(label), out)
    check(named, "%s: roslaunch's output does not name %s as the node that died:\n%s" % (case, victim, out[-3000:]))
    still = [n for n, p in pids.items() if running(p)]
    check(not still, "%s: still running after the launch ended: %s" % (case, still))
    check(not leftover(work), "%s: processes left: %s" % (case, leftover(work)))

    partial = la.bag + ".partial"
    earliest = KILL_AT_S
    if os.path.exists(la.bag):
        # The dynamics noticed first and ended the run, and the recorder then held all of it before
        # roslaunch stopped it: a whole record of a failed run, which must say so.
        final = final_status(la.bag)
        check(final.state == "failed" and victim in final.ended_by,
              "%s: %s is named as a complete drop, final run_status %s '%s'"
              % (case, la.bag, final.state, final.ended_by))
        partial = la.bag
    else:
        check(os.path.exists(partial), "%s: no %s" % (case, partial))
    if victim == "/recorder":
        # Killed, the recorder could not write the bag's index: rosbag sees an unindexed bag...
        try:
            rosbag.Bag(partial).close()
            raise Failure("%s: the killed recorder's bag opens without a reindex" % case)
        except rosbag.ROSBagUnindexedException:
            pass
        # ... and `rosbag reindex` recovers every chunk but the open one.
        out_dir = os.path.join(la.dir, "reindexed")
        os.makedirs(out_dir)
        r = subprocess.run(["rosbag", "reindex", "--output-dir", out_dir, partial], env=env, capture_output=True,
                           text=True)
        check(r.returncode == 0, "%s: rosbag reindex failed: %s" % (case, r.stderr))
        partial = os.path.join(out_dir, os.path.basename(partial))
        earliest = KILL_AT_S - RECORDER_LOSS_BOUND_S
    times = state_times(partial)
    check_drop_prefix(times, case, earliest)
    print("required: %-15s SIGKILL at t >= %.1f s: roslaunch ended %.2f s later; %s%s: %d samples, t = %.2f .. %.2f s"
          " (drop running %.1f s after the launch, pids in %.2f s, case %.1f s)"
          % (victim, KILL_AT_S, exit_s, os.path.basename(partial), " (reindexed)" if victim == "/recorder" else "",
             len(times), times[0], times[-1], la.running_s, la.pids_s, time.monotonic() - la.t0), flush=True)
    return exit_s


def relaunch(env, work, scenario, flight):
    la = Launch(env, work, "required_pds_staging", scenario, flight, 0)  # the first case's bag path again
    try:
        code = la.proc.wait(timeout=FULL_BOUND_S)
    except subprocess.TimeoutExpired:
        la.stop(signal.SIGKILL, 5.0)
        raise Failure("relaunch: not done within %.0f s" % FULL_BOUND_S)
    out = la.output()
    check(code == 0, "relaunch: roslaunch exited %d:\n%s" % (code, out[-3000:]))
    check(os.path.exists(la.bag), "relaunch: no complete bag %s:\n%s" % (la.bag, out[-3000:]))
    times = state_times(la.bag)
    n = int(round(DURATION_S * RATE_HZ)) + 1
    check(len(times) == n, "relaunch: %d samples, expected %d" % (len(times), n))
    check(abs(times[-1] - (RELEASE_S + DURATION_S)) < 1e-9, "relaunch: last sample t = %.6f s" % times[-1])
    final = final_status(la.bag)
    check(final.state == "ended", "relaunch: final run_status '%s'" % final.state)
    check(not leftover(work), "relaunch: processes left: %s" % leftover(work))
    print("required: relaunch on the same port: complete bag, %d samples, t = %.2f .. %.2f s, run %s"
          % (len(times), times[0], times[-1], final.state), flush=True)


# ---- watchdog: no node required, the nodes must notice ----

def watchdog_case(env, work, scenario, flight, victim, sig, detectors, messages, bag_complete):
    """Kills `victim` with `sig`; each node of `detectors` must exit with code 1 within the bound and
    the output must match each of `messages`. bag_complete: the failed run is recorded whole (BAG,
    final status 'failed') rather than cut (BAG.partial)."""
    case = "watchdog_" + victim.strip("/").replace("/", "_")
    la = Launch(env, work, case, scenario, flight, REALTIME_FACTOR, required=False)
    try:
        pids = la.under_way()
        check(victim in pids, "%s: %s is not running (nodes: %s)" % (case, victim, sorted(pids)))
        os.kill(pids[victim], sig)
        killed = time.monotonic()
        exits = {}
        for node in detectors:
            check(wait_gone(pids[node], EXIT_BOUND_S - (time.monotonic() - killed)),
                  "%s: %s still runs %.0f s after %s was killed" % (case, node, EXIT_BOUND_S, victim))
            exits[node] = time.monotonic() - killed
        # The detectors have exited: roslaunch has reported them by now or within a poll.
        end = time.monotonic() + 5.0
        while any(died_line(la.output(), n) is None for n in detectors) and time.monotonic() < end:
            time.sleep(0.1)
        out = la.output()
    finally:
        stopped = la.stop(signal.SIGINT, EXIT_BOUND_S)
    check(stopped, "%s: roslaunch did not end within %.0f s of SIGINT" % (case, EXIT_BOUND_S))
    for node in detectors:
        check(died_line(out, node) == 1, "%s: %s exit code %s, expected 1" % (case, node, died_line(out, node)))
    for message in messages:
        check(re.search(message, out), "%s: no '%s' in the output:\n%s" % (case, message, out[-3000:]))
    still = [n for n, p in pids.items() if running(p)]
    check(not still, "%s: still running after the launch ended: %s" % (case, still))
    check(not leftover(work), "%s: processes left: %s" % (case, leftover(work)))
    if bag_complete:
        check(os.path.exists(la.bag), "%s: the failed run's bag %s is not complete:\n%s" % (case, la.bag, out[-3000:]))
        path = la.bag
        final = final_status(path)
        check(final.state == "failed" and victim in final.ended_by,
              "%s: final run_status %s '%s', expected failed naming %s" % (case, final.state, final.ended_by, victim))
    else:
        check(not os.path.exists(la.bag), "%s: %s is named as a complete drop" % (case, la.bag))
        path = la.bag + ".partial"
        check(os.path.exists(path), "%s: no %s" % (case, path))
    times = state_times(path)  # opens without a reindex: the bag was closed
    check_drop_prefix(times, case)
    print("watchdog: %-15s %s at t >= %.1f s: %s; %s: %d samples, t = %.2f .. %.2f s (case %.1f s)"
          % (victim, signal.Signals(sig).name, KILL_AT_S,
             ", ".join("%s exited 1 after %.2f s" % (n, s) for n, s in exits.items()), os.path.basename(path),
             len(times), times[0], times[-1], time.monotonic() - la.t0), flush=True)


def main():
    mode, work, scenario, flight = sys.argv[1:5]
    env = dict(os.environ)
    env.update(ROS_MASTER_URI="http://localhost:%d" % free_port(), ROS_HOSTNAME="localhost",
               ROS_HOME=os.path.join(work, "ros_home"), ROS_LOG_DIR=os.path.join(work, "log"))
    os.makedirs(env["ROS_HOME"], exist_ok=True)
    if mode == "required":
        checks = [lambda v=v: required_case(env, work, scenario, flight, v)
                  for v in ["/pds/staging", "/pds/aero", "/pds/dynamics", "/flight/replay", "/recorder"]]
        checks.append(lambda: relaunch(env, work, scenario, flight))
    elif mode == "watchdog":
        at = r"stopped answering at t = 1\d\d(\.\d+)? s"
        checks = [
            lambda: watchdog_case(env, work, scenario, flight, "/pds/staging", signal.SIGKILL, ["/pds/dynamics"],
                                  [r"pds_dynamics: error: node /pds/staging " + at + r" \(its process is gone"],
                                  True),
            lambda: watchdog_case(env, work, scenario, flight, "/pds/aero", signal.SIGKILL, ["/pds/dynamics"],
                                  [r"pds_dynamics: error: node /pds/aero \(the aero table's owner, /pds/aero_table\) "
                                   + at + r" \(its process is gone"], True),
            lambda: watchdog_case(env, work, scenario, flight, "/pds/dynamics", signal.SIGKILL,
                                  ["/flight/replay", "/recorder"],
                                  [r"pds_replay: error: node /pds/dynamics, which drives /clock, " + at,
                                   r"pds_bag_recorder: error: node /pds/dynamics stopped answering before "
                                   r"/pds/run_status reported the end of its run \(its process is gone"], False),
            lambda: watchdog_case(env, work, scenario, flight, "/recorder", signal.SIGTERM, ["/recorder"],
                                  [r"shut down before the watched runs were complete: the bag so far"], False),
        ]
    else:
        sys.exit("usage: node_fault.py required|watchdog WORK_DIR SCENARIO FLIGHT_RECORD")
    failures = 0
    for c in checks:
        try:
            c()
        except Failure as e:
            print("FAIL %s" % e, flush=True)
            failures += 1
        kill_leftovers(work)
    print("%s: %d of %d checks failed" % (mode, failures, len(checks)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
