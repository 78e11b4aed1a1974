#!/usr/bin/python3
"""The ROS command-line tools on every topic: `rostopic echo -n 1 TOPIC` (a real rostopic process
per topic, started together before the drop) must print one message of each topic in ~topics, and
every topic the suite publishes (the master's list under ~namespaces) must be one of ~topics, so a
new topic cannot go unchecked. "Cannot load message class" (a message package without its Python
module) fails here.
With ~layout (a PlotJuggler layout), each curve's field path (/topic/field/subfield, the names
rqt_plot takes and resolves as `rostopic echo /topic/field` does) is echoed too and must print one
finite number. With ~ready_topic, once every echo has subscribed (the master lists it) a latched
message there starts the drop (the dynamics' ~wait_for_topics)."""
import math
import os
import subprocess
import time
import unittest
import xml.etree.ElementTree as ET

import rosgraph
import rospy
import rostest
from std_msgs.msg import Empty


def layout_curves(path):
    return [c.get("name") for c in ET.parse(path).getroot().iter("curve")]


def wait_until_subscribed(master, count, deadline):
    """Until the master lists `count` rostopic subscriptions (each echo is one rostopic node)."""
    while time.monotonic() < deadline:
        subscriptions = master.getSystemState()[1]
        if sum(1 for _, nodes in subscriptions for n in nodes if n.startswith("/rostopic_")) >= count:
            return
        time.sleep(0.2)


def one_number(out):
    """The number a field echo printed, or None: the line before its message's '---' (rostopic may
    print warnings first, e.g. "no messages received and simulated time is active" on a slow start)."""
    lines = out.split("\n")
    end = lines.index("---") if "---" in lines else 0
    if end == 0:
        return None
    try:
        value = float(lines[end - 1])
    except ValueError:
        return None
    return value if math.isfinite(value) else None


class TopicEcho(unittest.TestCase):
    def test_rostopic_echo_prints_a_message_on_every_topic(self):
        topics = rospy.get_param("~topics", [])
        namespaces = rospy.get_param("~namespaces", [])
        fields = layout_curves(rospy.get_param("~layout")) if rospy.has_param("~layout") else []
        timeout_s = float(rospy.get_param("~timeout_s"))
        self.assertGreater(len(topics) + len(fields), 0)
        echoes = {t: subprocess.Popen(["rostopic", "echo", "-n", "1", "--noarr", t], stdout=subprocess.PIPE,
                                      stderr=subprocess.STDOUT, text=True, env=os.environ) for t in topics + fields}
        published = set()
        deadline = time.monotonic() + timeout_s
        master = rosgraph.Master(rospy.get_name())
        if rospy.has_param("~ready_topic"):
            wait_until_subscribed(master, len(echoes), deadline)
            ready = rospy.Publisher(rospy.get_param("~ready_topic"), Empty, queue_size=1, latch=True)
            ready.publish(Empty())
        outputs = {}
        for topic, proc in echoes.items():
            try:
                out, _ = proc.communicate(timeout=max(1.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                out, _ = proc.communicate()
                out = "(no message within %.0f s) %s" % (timeout_s, out)
            outputs[topic] = (proc.returncode, out)
            published.update(name for name, _ in master.getPublishedTopics("/"))
        # One assertion over all topics, so a failure prints every echo's output (rosunit's results
        # keep no subTest messages).
        failed = []
        for topic, (code, out) in sorted(outputs.items()):
            # one message: YAML fields, then the '---' rostopic ends each message with
            if code != 0 or "Cannot load message class" in out or "\n---" not in "\n" + out:
                failed.append("rostopic echo %s (exit %s):\n%s" % (topic, code, out))
            elif topic in fields and one_number(out) is None:
                failed.append("rostopic echo %s: not one finite number:\n%s" % (topic, out))
        self.assertEqual(failed, [], "\n".join(failed))
        ours = sorted(t for t in published if any(t == ns or t.startswith(ns + "/") for ns in namespaces))
        unchecked = [t for t in ours if t not in topics]
        self.assertEqual(unchecked, [], "topics the suite publishes that this test does not echo")


if __name__ == "__main__":
    rospy.init_node("topic_echo_checker")
    rostest.rosrun("pds", "topic_echo", TopicEcho)
