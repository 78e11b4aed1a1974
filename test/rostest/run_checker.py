#!/usr/bin/python3
"""A run that failed fails a test: roslaunch exits 0 whatever its nodes did, so add this test node
to a launch (as a rostest) to make a failed run visible. It waits for the final RunStatus of each
topic in ~status_topics (default [/pds/run_status]) and fails naming the topic and the cause when a
run reports "failed" (a replay whose record cannot be read does, naming the file) or "stopped" by a
shutdown, or when no final status comes within ~timeout_s (default 60 s) of wall time.

  <test test-name="run_ok" pkg="pds" type="run_checker.py" time-limit="120">
    <rosparam param="status_topics">[/pds/run_status, /flight/run_status]</rosparam>
  </test>"""
import threading
import time
import unittest

import rospy
import rostest
from pds.msg import RunStatus

FINAL = ("ended", "stopped", "failed")


def ended_well(m):
    """"ended", or "stopped" by the end of what it ran beside (a replay stops with the simulation),
    not by a shutdown."""
    return m.state == "ended" or (m.state == "stopped" and m.ended_by != "shutdown")


class RunChecker(unittest.TestCase):
    def test_every_run_ended(self):
        topics = rospy.get_param("~status_topics", ["/pds/run_status"])
        timeout_s = float(rospy.get_param("~timeout_s", 60.0))
        finals = {}
        lock = threading.Lock()

        def on_status(msg, topic):
            if msg.state in FINAL:
                with lock:
                    finals.setdefault(topic, msg)

        subs = [rospy.Subscriber(t, RunStatus, on_status, callback_args=t) for t in topics]
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with lock:
                failed = [t for t, m in finals.items() if not ended_well(m)]
                if failed or len(finals) == len(topics):
                    break
            time.sleep(0.05)
        for s in subs:
            s.unregister()
        with lock:
            got = dict(finals)
        bad = ["%s: the run %s: %s" % (t, m.state, m.ended_by) for t, m in sorted(got.items()) if not ended_well(m)]
        self.assertEqual(bad, [], "\n".join(bad))
        missing = [t for t in topics if t not in got]
        self.assertEqual(missing, [], "no final run status within %.0f s on %s (are their nodes up?)"
                         % (timeout_s, ", ".join(missing)))


if __name__ == "__main__":
    rospy.init_node("run_checker")
    rostest.rosrun("pds", "run_checker", RunChecker)
